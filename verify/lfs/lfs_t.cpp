#include "verify/lfs/lfs_t.h"

#include "verify/lfs/feature_pairs.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <utility>

#include "verify/lfs/outward.h"
#include "verify/lfs/rtree.h"

namespace drlab::verify {

namespace bg = rtree::bg;
namespace bgi = rtree::bgi;
using rtree::BBox;
using rtree::BPoint;
using rtree::box_of;
using Entry = std::pair<BBox, TFeature>;
using VertexEntry = std::pair<BPoint, Index>;

struct LfsT::Tree {
  bgi::rtree<Entry, bgi::rstar<16>> features;
  bgi::rtree<VertexEntry, bgi::rstar<16>> vertices;
};

LfsT::LfsT(const TriMesh& mesh) : mesh_(mesh), tree_(std::make_unique<Tree>()) {
  std::vector<char> used(mesh.points.size(), 0);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      used[t.v[k]] = 1;
      Index a = t.v[k], b = t.v[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      edges_.emplace_back(a, b);
    }
  }
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  for (Index v = 0; v < used.size(); ++v) {
    if (used[v]) vertices_.push_back(v);
  }
  std::vector<Entry> entries;
  std::vector<VertexEntry> vertex_entries;
  for (Index v : vertices_) {
    entries.emplace_back(box_of(mesh.points[v], mesh.points[v]), TFeature{false, v});
    vertex_entries.emplace_back(BPoint(mesh.points[v].x, mesh.points[v].y), v);
  }
  for (Index e = 0; e < edges_.size(); ++e) {
    entries.emplace_back(box_of(mesh.points[edges_[e].first], mesh.points[edges_[e].second]), TFeature{true, e});
  }
  tree_->features = bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end());
  tree_->vertices = bgi::rtree<VertexEntry, bgi::rstar<16>>(vertex_entries.begin(), vertex_entries.end());
}

LfsT::~LfsT() = default;

RationalPoint LfsT::on_segment(Index p, Index q, const Rational& t) const {
  const Point2& a = mesh_.points[p];
  const Point2& b = mesh_.points[q];
  const Rational ax(a.x), ay(a.y);
  return RationalPoint{ax + t * (Rational(b.x) - ax), ay + t * (Rational(b.y) - ay)};
}

namespace {
void sq_dist(const RationalPoint& z, const Point2& a, Rational& out) {
  const Rational dx = z.x - Rational(a.x), dy = z.y - Rational(a.y);
  out = dx * dx + dy * dy;
}
}  // namespace

void LfsT::squared_distance(const RationalPoint& z, const TFeature& f, Rational& out) const {
  if (!f.edge) {
    sq_dist(z, mesh_.points[f.index], out);
    return;
  }
  const Point2& a = mesh_.points[edges_[f.index].first];
  const Point2& b = mesh_.points[edges_[f.index].second];
  // The nearest point of the closed edge: an endpoint, or the foot of the perpendicular when
  // the projection parameter (z - a).(b - a) / |b - a|^2 lies in (0, 1).
  const Rational ux = Rational(b.x) - Rational(a.x), uy = Rational(b.y) - Rational(a.y);
  const Rational wx = z.x - Rational(a.x), wy = z.y - Rational(a.y);
  const Rational t = wx * ux + wy * uy;
  if (t.sign() <= 0) {
    out = wx * wx + wy * wy;
    return;
  }
  const Rational len2 = ux * ux + uy * uy;
  if (t >= len2) {
    sq_dist(z, b, out);
    return;
  }
  const Rational c = ux * wy - uy * wx;
  out = c * c / len2;
}

namespace {
// A coordinate a relative to the origin o, enclosed: exact when o is 0 (no rounding to widen),
// else outward (exact too, in the value, when a and o are within a factor 2: Sterbenz).
outward::Interval offset(double a, double o) {
  return o == 0 ? outward::point(a) : outward::point(a) - outward::point(o);
}
// The window's bounds in absolute coordinates, rounded outward: o + (v -/+ r).
double window_down(double o, double v, double r) {
  const double w = std::nextafter(v - r, -HUGE_VAL);
  return o == 0 ? w : outward::down(o + w);
}
double window_up(double o, double v, double r) {
  const double w = std::nextafter(v + r, HUGE_VAL);
  return o == 0 ? w : outward::up(o + w);
}
}  // namespace

outward::Interval LfsT::squared_distance_enclosure(const ZBox& z, const TFeature& f) const {
  using outward::Interval;
  using outward::point;
  using outward::square;
  if (!f.edge) {
    const Point2& a = mesh_.points[f.index];
    return square(z.x - offset(a.x, z.ox)) + square(z.y - offset(a.y, z.oy));
  }
  const Point2& a = mesh_.points[edges_[f.index].first];
  const Point2& b = mesh_.points[edges_[f.index].second];
  const Interval ax = offset(a.x, z.ox), ay = offset(a.y, z.oy);
  const Interval wx = z.x - ax, wy = z.y - ay;
  const Interval ux = point(b.x) - point(a.x), uy = point(b.y) - point(a.y);
  // |z - a|^2 and |z - b|^2, each computed only where its case needs it.
  const auto A = [&] { return square(wx) + square(wy); };
  const auto B = [&] { return square(z.x - offset(b.x, z.ox)) + square(z.y - offset(b.y, z.oy)); };
  const Interval t = wx * ux + wy * uy, len2 = square(ux) + square(uy);
  // squared_distance's cases: t <= 0 (A), t >= |b - a|^2 (B), else the perpendicular c^2/len2.
  if (t.hi <= 0) return A();
  if (t.lo >= len2.hi) return B();
  const Interval c = ux * wy - uy * wx;
  const Interval P = outward::divide_by_positive(square(c), len2);
  if (t.lo > 0 && t.hi < len2.lo) return {std::max(0.0, P.lo), P.hi};
  // Case undecided: the distance to the closed edge is at least the distance to its line and
  // at most the distance to either endpoint.
  return {std::max(0.0, P.lo), std::min(A().hi, B().hi)};
}

bool LfsT::disjoint(const TFeature& f, const TFeature& g) const {
  const auto ends = [&](const TFeature& h, Index& a, Index& b) {
    if (h.edge) {
      a = edges_[h.index].first;
      b = edges_[h.index].second;
    } else {
      a = b = h.index;
    }
  };
  Index fa, fb, ga, gb;
  ends(f, fa, fb);
  ends(g, ga, gb);
  return fa != ga && fa != gb && fb != ga && fb != gb;
}

double LfsT::first_radius(double zx, double zy, double start_radius) const {
  double r = start_radius;
  if (!(r > 0)) {
    // Two distinct vertices are disjoint features, so lfs_T(z) is at most the distance to the
    // second nearest vertex: a first radius that usually needs no doubling.
    std::vector<VertexEntry> near;
    const BPoint at(zx, zy);
    tree_->vertices.query(bgi::nearest(at, 2), std::back_inserter(near));
    for (const auto& e : near) r = std::max(r, std::sqrt(bg::comparable_distance(at, e.first)));
    r *= 1 + 0x1p-20;
  }
  const double scale = std::max({std::fabs(zx), std::fabs(zy), 1e-300});
  return std::max(r, scale * 0x1p-40);
}

std::optional<outward::Interval> LfsT::enclose_squared(const ZBox& z, double start_radius) const {
  thread_local std::vector<Entry> candidates;
  thread_local std::vector<std::pair<TFeature, outward::Interval>> enc;
  thread_local std::vector<std::size_t> order;
  double r = first_radius(z.ox + 0.5 * (z.x.lo + z.x.hi), z.oy + 0.5 * (z.y.lo + z.y.hi), start_radius);
  // The least over disjoint pairs of max(v_f, v_g), v the lower or the upper ends, in O(k)
  // (as LfsIndex::enclose_lfs): with f1 a feature of least v, every g disjoint from f1 gives
  // max = v_g, so A = the least such v_g is attained; a pair below A has neither member
  // disjoint from f1, so only the features touching f1 with v < A remain to pair up.
  const auto least_max = [&](bool upper) -> std::optional<double> {
    const auto v = [&](std::size_t i) { return upper ? enc[i].second.hi : enc[i].second.lo; };
    if (enc.empty()) return std::nullopt;
    std::size_t f1 = 0;
    for (std::size_t i = 1; i < enc.size(); ++i) {
      if (v(i) < v(f1)) f1 = i;
    }
    std::optional<double> a;
    order.clear();
    for (std::size_t i = 0; i < enc.size(); ++i) {
      if (disjoint(enc[f1].first, enc[i].first)) {
        if (!a || v(i) < *a) a = v(i);
      } else {
        order.push_back(i);
      }
    }
    for (std::size_t i : order) {
      if (a && !(v(i) < *a)) continue;
      for (std::size_t k : order) {
        if ((!a || v(k) < *a) && disjoint(enc[i].first, enc[k].first)) {
          const double m = std::max(v(i), v(k));
          if (!a || m < *a) a = m;
        }
      }
    }
    return a;
  };
  for (;;) {
    const BBox window(BPoint(window_down(z.ox, z.x.lo, r), window_down(z.oy, z.y.lo, r)),
                      BPoint(window_up(z.ox, z.x.hi, r), window_up(z.oy, z.y.hi, r)));
    candidates.clear();
    tree_->features.query(bgi::intersects(window), std::back_inserter(candidates));
    enc.clear();
    for (const Entry& e : candidates) {
      const outward::Interval d = squared_distance_enclosure(z, e.second);
      if (std::isnan(d.lo) || std::isnan(d.hi)) return std::nullopt;  // the caller's exact query decides
      enc.emplace_back(e.second, d);
    }
    const std::optional<double> hi = least_max(true);
    const bool all_inside = candidates.size() == feature_count();
    // Every feature outside the window is farther than r from every point of the box: with
    // hi <= r^2 (rounded down, so surely) no pair with such a feature is below the value.
    if (all_inside || (hi && *hi <= outward::down(r * r))) {
      if (!hi) return std::nullopt;
      return outward::Interval{*least_max(false), *hi};
    }
    r *= 2;
    if (!std::isfinite(r)) r = HUGE_VAL;
  }
}

LfsTValue LfsT::query(const RationalPoint& z, double start_radius) const {
  // The double box [zx_lo, zx_hi] x [zy_lo, zy_hi] contains z (one ulp either side of the
  // correctly rounded approximation); windows are that box grown by r, rounded outward.
  const double zx = exact::approx(z.x), zy = exact::approx(z.y);
  const double zx_lo = std::nextafter(zx, -HUGE_VAL), zx_hi = std::nextafter(zx, HUGE_VAL);
  const double zy_lo = std::nextafter(zy, -HUGE_VAL), zy_hi = std::nextafter(zy, HUGE_VAL);
  double r = first_radius(zx, zy, start_radius);
  // Scratch reused across the calls of a thread (theorem-7.2.2 makes a million queries).
  thread_local std::vector<Entry> candidates;
  thread_local std::vector<std::pair<TFeature, outward::Interval>> enclosures;
  thread_local std::vector<std::pair<TFeature, double>> by_hi;
  thread_local std::vector<TFeature> near_;
  std::vector<std::pair<TFeature, Rational>> visited;
  const ZBox zbox{{zx_lo, zx_hi}, {zy_lo, zy_hi}};
  Rational d2, r2;
  for (;;) {
    const BBox window(BPoint(std::nextafter(zx_lo - r, -HUGE_VAL), std::nextafter(zy_lo - r, -HUGE_VAL)),
                      BPoint(std::nextafter(zx_hi + r, HUGE_VAL), std::nextafter(zy_hi + r, HUGE_VAL)));
    candidates.clear();
    tree_->features.query(bgi::intersects(window), std::back_inserter(candidates));
    // Float filter (the exact answer, fewer rationals): every candidate's d_f(z)^2 enclosed
    // in an outward-rounded interval [lo_f, hi_f]; U, the least over disjoint pairs of the
    // larger hi (a value: the order of ties does not change it), bounds lfs_T(z)^2 from above,
    // so both features of the nearest disjoint pair have lo_f <= d_f <= lfs_T(z)^2 <= U. The
    // exact search below runs on those features only, in the deterministic order (vertices,
    // then edges, by index, so witnesses do not depend on the R-tree's internal order): the
    // sorted prefix it scans up to its answer is the full search's (every feature before the
    // answer has d_f <= lfs_T(z)^2), so the value, the pair and its order are the full
    // search's, bit for bit (tests: LfsT.FilteredQuery*).
    enclosures.clear();
    by_hi.clear();
    for (const Entry& e : candidates) {
      const outward::Interval d = squared_distance_enclosure(zbox, e.second);
      enclosures.emplace_back(e.second, d);
      by_hi.emplace_back(e.second, std::isnan(d.hi) ? HUGE_VAL : d.hi);
    }
    std::sort(by_hi.begin(), by_hi.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    std::optional<double> U;
    for (std::size_t i = 0; i < by_hi.size() && !U; ++i) {
      for (std::size_t k = 0; k < i; ++k) {
        if (disjoint(by_hi[k].first, by_hi[i].first)) {
          U = by_hi[i].second;
          break;
        }
      }
    }
    std::vector<TFeature>& near = near_;
    near.clear();
    if (U) {
      for (const auto& [f, enc] : enclosures) {
        if (!(enc.lo > *U)) near.push_back(f);  // (a NaN bound never excludes)
      }
    }
    std::sort(near.begin(), near.end(), [](const TFeature& a, const TFeature& b) {
      return a.edge != b.edge ? !a.edge : a.index < b.index;
    });
    visited.clear();
    for (const TFeature& f : near) {
      squared_distance(z, f, d2);
      visited.emplace_back(f, d2);
    }
    LfsTValue v;
    std::optional<Rational> lfs2;
    const auto pair =
        nearest_disjoint_pair(visited, [&](const TFeature& f, const TFeature& g) { return disjoint(f, g); });
    if (pair) {
      lfs2 = visited[pair->second].second;
      v.pair[0] = visited[pair->first].first;
      v.pair[1] = visited[pair->second].first;
    }
    v.features_visited = candidates.size();
    r2 = Rational(r) * Rational(r);
    const bool all_inside = candidates.size() == feature_count();
    if (all_inside || (lfs2 && *lfs2 <= r2)) {
      v.has_lfs = lfs2.has_value();
      if (lfs2) v.lfs2 = *lfs2;
      return v;
    }
    r *= 2;
    if (!std::isfinite(r)) r = HUGE_VAL;
  }
}

LfsTValue lfs_t_brute_force(const LfsT& index, const RationalPoint& z) {
  std::vector<std::pair<TFeature, Rational>> all;
  for (Index v : index.vertices()) all.emplace_back(TFeature{false, v}, Rational());
  for (Index e = 0; e < index.edges().size(); ++e) all.emplace_back(TFeature{true, e}, Rational());
  for (auto& [f, d2] : all) index.squared_distance(z, f, d2);
  LfsTValue v;
  std::optional<Rational> lfs2;
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (!index.disjoint(all[i].first, all[j].first)) continue;
      const Rational& m = all[i].second > all[j].second ? all[i].second : all[j].second;
      if (!lfs2 || m < *lfs2) {
        lfs2 = m;
        v.pair[0] = all[i].first;
        v.pair[1] = all[j].first;
      }
    }
  }
  v.features_visited = all.size();
  v.has_lfs = lfs2.has_value();
  if (lfs2) v.lfs2 = *lfs2;
  return v;
}

void sqrt_bounds(const Rational& r, double& lo, double& hi) {
  const double s = std::sqrt(std::max(0.0, exact::approx(r)));
  lo = s;
  hi = s;
  while (lo > 0 && Rational(lo) * Rational(lo) > r) lo = std::nextafter(lo, 0.0);
  while (Rational(hi) * Rational(hi) < r) hi = std::nextafter(hi, HUGE_VAL);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Knuth's TwoSum: for s = fl(a + b), the exact a + b - s (round to nearest, no overflow); zero
// exactly when the double sum is exact.
double two_sum_error(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}
using outward::down;
using outward::rational_down;
using outward::rational_up;
using outward::up;

}  // namespace

// ---- the integral of 1/lfs_T along an edge ------------------------------------------------

EdgeIntegral integrate_inverse_lfs_t(const LfsT& lfs, Index p, Index q, const Rational& t0, const Rational& t1,
                                     const std::function<bool(double, double)>& stop, std::size_t max_cells,
                                     LfsTKnotCache* cache) {
  // A knot's parameter t is a double when it is exactly one (dyadic: every knot of Theorem
  // 7.2.2's [0, 1/2] and 7.3.2's [0, 1], the midpoints of dyadic knots included), else a
  // rational kept beside the knots (`rational`, an index into `rationals`). Theorem 7.2.2 calls
  // this for each of the millions of half-edges of a large mesh: no rational, and no
  // allocation (the buffers are the thread's, reused), is made for a dyadic knot.
  struct Knot {
    double td;      // t as a double; equal to t when exact_t
    bool exact_t;
    std::size_t rational;  // rationals[rational] == t when !exact_t
    double mu_lo, mu_hi;
  };
  struct Cell {
    std::size_t a, b;  // knots
    double lo, hi;
  };
  thread_local std::vector<Knot> knots;
  thread_local std::vector<Rational> rationals;
  thread_local std::vector<Cell> cells;
  thread_local std::vector<std::size_t> order;
  knots.clear();
  rationals.clear();
  cells.clear();
  EdgeIntegral out;
  Rational L2;
  exact::squared_distance(lfs.mesh().points[p], lfs.mesh().points[q], L2);
  double L_lo, L_hi;
  sqrt_bounds(L2, L_lo, L_hi);
  const double L2_lo = outward::rational_down(L2), L2_hi = outward::rational_up(L2);
  const auto t_of = [&](const Knot& k) { return k.exact_t ? Rational(k.td) : rationals[k.rational]; };
  // `t` is read only when !exact_t (td then only approximates it).
  const auto knot = [&](const Rational* t, double td, bool exact_t, double hint) {
    // A vertex or the edge's midpoint: the cache's exact value when it has one.
    Index ca = kNoIndex, cb = kNoIndex;
    if (cache != nullptr) {
      const bool zero = exact_t ? td == 0 : t->sign() == 0, at_one = exact_t ? td == 1 : *t == 1,
                 at_half = exact_t ? td == 0.5 : *t == Rational(1, 2);
      if (zero) ca = cb = p;
      else if (at_one) ca = cb = q;
      else if (at_half) ca = p, cb = q;
    }
    const LfsTKnot* cached = ca != kNoIndex ? cache->find(ca, cb) : nullptr;
    ++out.queries;
    Knot k{td, exact_t, 0, 0, kInf};
    if (!exact_t) {
      k.rational = rationals.size();
      rationals.push_back(*t);
    }
    const auto mu_from_enclosure = [&](double lo2, double hi2) {
      const outward::Interval mu2 = outward::divide_by_positive({lo2, hi2}, outward::Interval{L2_lo, L2_hi});
      const outward::Interval mu = outward::sqrt(mu2);
      k.mu_lo = mu.lo;
      k.mu_hi = mu.hi;
    };
    const auto mu_from_exact = [&](const LfsTValue& v) {
      if (v.has_lfs) sqrt_bounds(Rational(v.lfs2 / L2), k.mu_lo, k.mu_hi);
    };
    if (cached != nullptr) {
      if (cached->has_lfs && cached->exact) sqrt_bounds(Rational(cached->lfs2 / L2), k.mu_lo, k.mu_hi);
      else if (cached->has_lfs) mu_from_enclosure(cached->lo2, cached->hi2);
      knots.push_back(k);
      return knots.size() - 1;
    }
    // lfs_T(z)^2 enclosed in doubles over a box about z (LfsT::enclose_squared) -- a tenth of
    // the exact query's cost -- and mu = lfs_T(z) / L from it with outward rounding. The box
    // is of z - o about a vertex o (ZBox's origin): its width and the features' offsets from o
    // are ulps of |q - p| and of the distances to o, not of the coordinates, so the enclosure
    // is as narrow far from (0, 0) as near it (before, on the precision-floor runs of the main
    // job -- lfs_T near 1e-10 at coordinates near 5 -- almost every knot fell through to the
    // exact query: theorem-7.2.2 took 32 s of a 33 s verify). Where the enclosure is still
    // wider than 1e-12 relative (features it cannot tell apart), the exact query below. Either
    // way [mu_lo, mu_hi] holds mu. Skipped where it cannot be that narrow: d^2 about
    // lfs_T(z) ~ hint is known to about ulp(|q - p| + hint) / hint relative. A vertex (the
    // cache's p == q) is the box's origin itself, a box of width 0; an edge's midpoint is
    // taken about the edge's lower-numbered end, so both of its half-edges ask the same box.
    const Point2& P = lfs.mesh().points[p];
    const Point2& Q = lfs.mesh().points[q];
    const bool vertex = ca != kNoIndex && ca == cb;
    const auto narrow_enough = [&] {
      const double scale = std::max(std::fabs(Q.x - P.x), std::fabs(Q.y - P.y)) + hint;
      return hint > 0 && scale * 0x1p-52 <= 1e-14 * hint;
    };
    if (exact_t && (vertex || narrow_enough())) {
      LfsT::ZBox box;
      if (vertex) {
        const Point2& V = lfs.mesh().points[ca];
        box = LfsT::ZBox{outward::point(0), outward::point(0), V.x, V.y};
      } else {
        const bool flip = ca != kNoIndex && q < p;  // a midpoint: about min(p, q), at t = 1/2 from it
        const Point2& O = flip ? Q : P;
        const Point2& D = flip ? P : Q;
        const outward::Interval T = outward::point(td);
        box = LfsT::ZBox{T * (outward::point(D.x) - outward::point(O.x)), T * (outward::point(D.y) - outward::point(O.y)),
                         O.x, O.y};
      }
      if (const auto e = lfs.enclose_squared(box, hint);
          e && L2_lo > 0 && e->lo > 0 && e->hi - e->lo <= 1e-12 * e->lo) {
        mu_from_enclosure(e->lo, e->hi);
        if (ca != kNoIndex) cache->put(ca, cb, LfsTKnot{true, false, Rational(), e->lo, e->hi});
        knots.push_back(k);
        return knots.size() - 1;
      }
    }
    const LfsTValue v = lfs.query(lfs.on_segment(p, q, exact_t ? Rational(td) : *t), hint);
    if (ca != kNoIndex) cache->put(ca, cb, LfsTKnot{v.has_lfs, true, v.lfs2, 0, 0});
    mu_from_exact(v);
    knots.push_back(k);
    return knots.size() - 1;
  };
  // Bounds h_lo <= t_b - t_a <= h_hi: the double difference when it is exact (TwoSum's error
  // term zero: dyadic knots, the usual case), else from the exact rationals.
  const auto t_width = [&](const Knot& A, const Knot& B, double& h_lo, double& h_hi) {
    if (A.exact_t && B.exact_t) {
      const double d = B.td - A.td;
      if (two_sum_error(B.td, -A.td, d) == 0) {
        h_lo = h_hi = d;
        return;
      }
    }
    const Rational h = t_of(B) - t_of(A);
    h_lo = rational_down(h);
    h_hi = rational_up(h);
  };
  const auto bound_cell = [&](Cell& c) {
    const Knot& A = knots[c.a];
    const Knot& B = knots[c.b];
    double h_lo, h_hi;
    t_width(A, B, h_lo, h_hi);
    // mu >= (A- + B- - h)/2 and mu <= (A+ + B+ + h)/2 on the cell (1-Lipschitz), rounded
    // outward (down for the lower bound m, up for M; halving is exact or rounded the same way).
    const double m = down(down(down(A.mu_lo + B.mu_lo) - h_hi) * 0.5);
    const double M = up(up(up(A.mu_hi + B.mu_hi) + h_hi) * 0.5);
    c.lo = std::isfinite(A.mu_hi + B.mu_hi) ? std::max(0.0, down(h_lo / M)) : 0.0;
    c.hi = m > 0 ? up(h_hi / m) : kInf;
    if (c.hi == 0) c.hi = kInf;  // m rounded to 0
  };
  // The first search radius of a new knot at distance h (in t) from a knot whose mu is at most
  // mu_hi: mu is 1-Lipschitz in t, so lfs_T there is at most (mu_hi + h) L, and a window of that
  // radius (a hair more, for the rounding of the enclosure it must contain) holds the answer at
  // the first try, while no larger than it needs to be. (Before: twice the neighbour's lfs_T,
  // four times the area where lfs_T varies slowly, and doublings where it grows fast; the
  // windows of the precision-floor runs' clusters held 140 features on average.) It changes
  // the work, never the answer: a window is only ever grown until it holds it.
  const auto lipschitz_hint = [&](double mu_hi, double h_hi) {
    return std::isfinite(mu_hi) ? up(up(mu_hi + h_hi) * L_hi) * (1 + 0x1p-20) : 0.0;
  };
  const auto rational_knot = [&](const Rational& t, double hint) {
    const double td = exact::approx(t);
    return Rational(td) == t ? knot(nullptr, td, true, hint) : knot(&t, td, false, hint);
  };
  constexpr int kInitial = 4;
  // The initial knots t0 + (t1 - t0) i / 4 in doubles when t0 and t1 are and every step is
  // exact (the difference by TwoSum, its quarters by a power of two without underflow, each
  // sum by TwoSum); else in rationals. The same knots either way.
  const double t0d = exact::approx(t0), t1d = exact::approx(t1), dd = t1d - t0d;
  bool dyadic = Rational(t0d) == t0 && Rational(t1d) == t1 && two_sum_error(t1d, -t0d, dd) == 0 &&
                (dd == 0 || std::fabs(dd) >= 0x1p-1000);
  double td[kInitial + 1];
  for (int i = 0; dyadic && i <= kInitial; ++i) {
    const double step = dd * (i / static_cast<double>(kInitial));  // i/4 and its product: exact unless 3dd rounds
    dyadic = std::fma(dd, i / static_cast<double>(kInitial), -step) == 0;
    td[i] = t0d + step;
    dyadic = dyadic && two_sum_error(t0d, step, td[i]) == 0;
  }
  std::size_t prev = dyadic ? knot(nullptr, t0d, true, 0) : rational_knot(t0, 0);
  const double step_hi = dyadic ? dd / kInitial : rational_up(Rational(t1 - t0) / kInitial);
  for (int i = 1; i <= kInitial; ++i) {
    const double hint = lipschitz_hint(knots[prev].mu_hi, step_hi);
    const std::size_t k =
        dyadic ? knot(nullptr, td[i], true, hint) : rational_knot(t0 + (t1 - t0) * Rational(i, kInitial), hint);
    Cell c{prev, k, 0, 0};
    bound_cell(c);
    cells.push_back(c);
    prev = k;
  }
  for (;;) {
    double lo = 0, hi = 0;
    for (const Cell& c : cells) {
      lo = down(lo + c.lo);
      hi = up(hi + c.hi);
    }
    out.lo = std::max(0.0, lo);
    out.hi = hi;
    out.cells = cells.size();
    if (stop(out.lo, out.hi) || cells.size() >= max_cells) return out;
    // Bisect the cells that dominate the enclosure's width: every cell with no lower bound on
    // mu yet if there is one (near a vertex whose lfs_T is tiny: one cell per halving), else
    // every cell at least as wide as the mean. Deterministic (index order).
    order.clear();
    bool unresolved = false;
    double width = 0;
    for (const Cell& c : cells) {
      unresolved = unresolved || !std::isfinite(c.hi);
      width += c.hi - c.lo;
    }
    const double mean = width / static_cast<double>(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const bool split = unresolved ? !std::isfinite(cells[i].hi) : cells[i].hi - cells[i].lo >= mean;
      if (split) order.push_back(i);
    }
    if (order.empty()) {  // equal widths whose rounded mean exceeds them all: split the widest
      std::size_t w = 0;
      for (std::size_t i = 1; i < cells.size(); ++i) {
        if (cells[i].hi - cells[i].lo > cells[w].hi - cells[w].lo) w = i;
      }
      order.push_back(w);
    }
    const std::size_t batch = std::min(order.size(), max_cells - cells.size());
    for (std::size_t j = 0; j < batch; ++j) {
      // Copies: knot() below may grow `knots`.
      const Knot A = knots[cells[order[j]].a];
      const Knot B = knots[cells[order[j]].b];
      double h_lo, h_hi;
      t_width(A, B, h_lo, h_hi);
      const double hint = lipschitz_hint(std::min(A.mu_hi, B.mu_hi), up(h_hi * 0.5));
      // The midpoint in doubles when the sum is exact and halving it too (no subnormal), else
      // in rationals.
      std::size_t k;
      const double sum = A.td + B.td, mid = sum * 0.5;
      if (A.exact_t && B.exact_t && two_sum_error(A.td, B.td, sum) == 0 && mid * 2 == sum) {
        k = knot(nullptr, mid, true, hint);
      } else {
        k = rational_knot((t_of(A) + t_of(B)) / 2, hint);
      }
      Cell& c = cells[order[j]];
      Cell right{k, c.b, 0, 0};
      c.b = k;
      bound_cell(c);
      bound_cell(right);
      cells.push_back(right);
    }
  }
}

}  // namespace drlab::verify
