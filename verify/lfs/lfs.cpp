#include "verify/lfs/lfs.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <utility>

#include "verify/lfs/feature_pairs.h"
#include "verify/lfs/outward.h"
#include "verify/lfs/rtree.h"

namespace drlab::verify {

namespace bg = rtree::bg;
namespace bgi = rtree::bgi;
using rtree::BBox;
using rtree::BPoint;
using rtree::box_of;
using Entry = std::pair<BBox, Feature>;

struct LfsIndex::Tree {
  bgi::rtree<Entry, bgi::rstar<16>> rtree;
};


LfsIndex::LfsIndex(const Pslg& input) : input_(input), tree_(std::make_unique<Tree>()) {
  std::vector<Entry> entries;
  entries.reserve(feature_count());
  for (Index i = 0; i < input.points.size(); ++i) {
    entries.emplace_back(box_of(input.points[i], input.points[i]), Feature{false, i});
  }
  for (Index s = 0; s < input.segments.size(); ++s) {
    entries.emplace_back(box_of(input.points[input.segments[s].a], input.points[input.segments[s].b]), Feature{true, s});
  }
  tree_->rtree = bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end());  // bulk loading
}

LfsIndex::~LfsIndex() = default;

void LfsIndex::squared_distance(const Point2& x, const Feature& f, Rational& out) const {
  if (!f.segment) {
    exact::squared_distance(x, input_.points[f.index], out);
    return;
  }
  const Point2& a = input_.points[input_.segments[f.index].a];
  const Point2& b = input_.points[input_.segments[f.index].b];
  // The nearest point of the closed segment: an endpoint, or the foot of the perpendicular
  // when the projection parameter t = (x - a).(b - a) / |b - a|^2 lies in (0, 1).
  Rational t, len2;
  exact::dot(a, b, x, t);
  if (t.sign() <= 0) {
    exact::squared_distance(x, a, out);
    return;
  }
  exact::squared_distance(a, b, len2);
  if (t >= len2) {
    exact::squared_distance(x, b, out);
    return;
  }
  Rational c;
  exact::cross(a, b, x, c);
  out = c * c / len2;
}

bool LfsIndex::disjoint(const Feature& f, const Feature& g) const {
  if (!f.segment && !g.segment) return f.index != g.index;
  if (f.segment && g.segment) {
    if (f.index == g.index) return false;
    const Segment& s = input_.segments[f.index];
    const Segment& t = input_.segments[g.index];
    return s.a != t.a && s.a != t.b && s.b != t.a && s.b != t.b;
  }
  const Feature& p = f.segment ? g : f;
  const Segment& s = input_.segments[(f.segment ? f : g).index];
  return p.index != s.a && p.index != s.b;
}

LfsValue LfsIndex::query(const Point2& x, const Feature* on) const {
  // Search boxes about x of half-width r, doubled until both answers are at most r: a
  // feature whose bounding box misses the square [x - r, x + r]^2 is farther than r in the
  // maximum norm, so farther than r, and cannot change an lfs or a d1 that is <= r. The
  // square's corners are rounded outward (one ulp), so it contains the exact one. The
  // first r comes from the 8 nearest boxes (their distances in double are only a start).
  const BPoint at(x.x, x.y);
  double r = 0;
  {
    std::vector<Entry> near;
    tree_->rtree.query(bgi::nearest(at, 8), std::back_inserter(near));
    for (const Entry& e : near) r = std::max(r, std::sqrt(bg::comparable_distance(at, e.first)));
  }
  const double scale = std::max({std::fabs(x.x), std::fabs(x.y), 1e-300});
  r = std::max(r, scale * 0x1p-30);
  std::vector<Entry> candidates;
  std::vector<std::pair<Feature, Rational>> visited;
  Rational d2, r2;
  for (;;) {
    LfsValue v;
    std::optional<Rational> lfs2, d1_2;
    const BBox window = rtree::outward_window(x, r);
    candidates.clear();
    tree_->rtree.query(bgi::intersects(window), std::back_inserter(candidates));
    // A deterministic order (points, then segments, by index): the witnesses do not depend
    // on the R-tree's internal order.
    std::sort(candidates.begin(), candidates.end(), [](const Entry& a, const Entry& b) {
      return a.second.segment != b.second.segment ? !a.second.segment : a.second.index < b.second.index;
    });
    // Exact distances; lfs by verify/lfs/feature_pairs.h (in increasing distance, ties in the
    // order above), and d1 the first nonzero distance in the same order.
    visited.clear();
    bool on_seen = false;
    for (const Entry& e : candidates) {
      if (on != nullptr && e.second == *on) {
        visited.emplace_back(e.second, Rational(0));
        on_seen = true;
        continue;
      }
      squared_distance(x, e.second, d2);
      visited.emplace_back(e.second, d2);
    }
    if (on != nullptr && !on_seen) visited.emplace_back(*on, Rational(0));
    const auto pair = nearest_disjoint_pair(visited, [&](const Feature& f, const Feature& g) { return disjoint(f, g); });
    if (pair) {
      lfs2 = visited[pair->second].second;
      v.lfs_pair[0] = visited[pair->first].first;
      v.lfs_pair[1] = visited[pair->second].first;
    }
    for (const auto& [f, df2] : visited) {
      if (df2.sign() > 0) {  // d = 0: f contains x
        d1_2 = df2;
        v.d1_feature = f;
        break;
      }
    }
    v.features_visited = candidates.size();
    r2 = Rational(r) * Rational(r);
    const bool all_inside = candidates.size() == feature_count();
    if (all_inside || (lfs2 && d1_2 && *lfs2 <= r2 && *d1_2 <= r2)) {
      v.has_lfs = lfs2.has_value();
      v.has_d1 = d1_2.has_value();
      if (lfs2) v.lfs2 = *lfs2;
      if (d1_2) v.d1_2 = *d1_2;
      return v;
    }
    r *= 2;
    if (!std::isfinite(r)) r = HUGE_VAL;  // the whole plane: the next window holds everything
  }
}

bool LfsIndex::surely_contains(const Feature& f, const Point2& x, const Feature* on) const {
  if (on != nullptr && f == *on) return true;  // by the mesh's claim
  if (!f.segment) return input_.points[f.index] == x;
  const Segment& s = input_.segments[f.index];
  return input_.points[s.a] == x || input_.points[s.b] == x;
}

bool LfsIndex::exact_d1_squared(const Point2& x, const Feature* on, Rational& d1_2) const {
  thread_local std::vector<Entry> candidates;
  thread_local std::vector<std::pair<Feature, outward::Interval>> near;
  Rational d2, r2;
  double r = first_window(x, 0);
  for (;;) {
    candidates.clear();
    tree_->rtree.query(bgi::intersects(rtree::outward_window(x, r)), std::back_inserter(candidates));
    // The enclosures; the features that surely contain x (on, x itself, a segment at x) are
    // skipped, as query() skips them (distance 0); one whose enclosure reaches 0 may contain x
    // and is decided exactly below.
    near.clear();
    double best_hi = outward::kInf;
    for (const Entry& e : candidates) {
      const Feature& f = e.second;
      if (surely_contains(f, x, on)) continue;
      const outward::Interval d = enclose_squared_distance(x, f);
      near.emplace_back(f, d);
      if (d.lo > 0) best_hi = std::min(best_hi, d.hi);
    }
    // Exactly: every feature that may be the nearest one not containing x.
    bool found = false;
    for (const auto& [f, d] : near) {
      if (d.lo > best_hi) continue;
      squared_distance(x, f, d2);
      if (d2.sign() == 0) continue;  // f contains x
      if (!found || d2 < d1_2) d1_2 = d2;
      found = true;
    }
    const bool all_inside = candidates.size() == feature_count();
    if (all_inside) return found;
    r2 = Rational(r) * Rational(r);
    if (found && d1_2 <= r2) return true;  // a feature outside the window is farther than r
    r *= 2;
    if (!std::isfinite(r)) r = HUGE_VAL;  // the whole plane: the next window holds everything
  }
}

namespace {

using outward::Interval;

Interval point_d2(const Point2& x, const Point2& p) { return outward::squared_distance(x.x, x.y, p.x, p.y); }

}  // namespace

// The squared distance to a feature as an interval. To a segment ab: the distance to its line
// is a lower bound always and exact when the projection falls inside; the endpoints'
// distances are upper bounds always and exact otherwise. When the enclosure of the
// projection parameter does not decide the branch, the bound is the hull of both.
outward::Interval LfsIndex::enclose_squared_distance(const Point2& x, const Feature& f) const {
  if (!f.segment) return point_d2(x, input_.points[f.index]);
  const Point2& a = input_.points[input_.segments[f.index].a];
  const Point2& b = input_.points[input_.segments[f.index].b];
  const Interval ux = Interval{b.x, b.x} - Interval{a.x, a.x}, uy = Interval{b.y, b.y} - Interval{a.y, a.y};
  const Interval vx = Interval{x.x, x.x} - Interval{a.x, a.x}, vy = Interval{x.y, x.y} - Interval{a.y, a.y};
  const Interval t = ux * vx + uy * vy;
  const Interval len2 = outward::square(ux) + outward::square(uy);
  // The endpoints' distances only where a case reads them.
  if (t.hi <= 0) return point_d2(x, a);
  if (t.lo >= len2.hi) return point_d2(x, b);
  const Interval c = ux * vy - uy * vx;
  const Interval line = outward::divide_by_positive(outward::square(c), len2);
  if (t.lo > 0 && t.hi < len2.lo) return {std::max(0.0, line.lo), line.hi};
  return {std::max(0.0, line.lo), std::min(point_d2(x, a).hi, point_d2(x, b).hi)};
}

double LfsIndex::first_window(const Point2& x, double r_start) const {
  double r = r_start > 0 && std::isfinite(r_start) ? r_start : 0;
  if (r == 0) {
    thread_local std::vector<Entry> near;
    near.clear();
    const BPoint at(x.x, x.y);
    tree_->rtree.query(bgi::nearest(at, 8), std::back_inserter(near));
    for (const Entry& e : near) r = std::max(r, std::sqrt(bg::comparable_distance(at, e.first)));
  }
  const double scale = std::max({std::fabs(x.x), std::fabs(x.y), 1e-300});
  return std::max(r, scale * 0x1p-30);
}

std::pair<double, double> LfsIndex::enclose_lfs(const Point2& x, double r_start) const {
  // Reused across calls (the integrals make millions): no allocation per query.
  thread_local std::vector<Entry> candidates;
  thread_local std::vector<std::pair<Feature, Interval>> d2;
  thread_local std::vector<std::size_t> near_first;
  double r = first_window(x, r_start);
  // min over disjoint pairs of max(d_f^2, d_g^2), on the lower ends and on the upper ends
  // separately (min and max are monotone, so the two bracket the exact value). In O(k), not
  // by sorting: with f1 the nearest feature, every g disjoint from f1 gives max = d_g, so A =
  // min over such g of d_g is attained; a pair that beats A has neither member disjoint from
  // f1 (that member alone would be >= A), so only the few features incident to f1 (its
  // endpoints, the segments at them) with d < A remain to pair among themselves.
  const auto min_max = [&](bool upper) {
    const auto v = [&](std::size_t i) { return upper ? d2[i].second.hi : d2[i].second.lo; };
    if (d2.empty()) return outward::kInf;
    std::size_t f1 = 0;
    for (std::size_t i = 1; i < d2.size(); ++i) {
      if (v(i) < v(f1)) f1 = i;
    }
    double a = outward::kInf;
    near_first.clear();
    for (std::size_t i = 0; i < d2.size(); ++i) {
      if (disjoint(d2[f1].first, d2[i].first)) a = std::min(a, v(i));
      else near_first.push_back(i);
    }
    for (std::size_t i : near_first) {
      if (!(v(i) < a)) continue;
      for (std::size_t k : near_first) {
        if (v(k) < a && disjoint(d2[i].first, d2[k].first)) a = std::min(a, std::max(v(i), v(k)));
      }
    }
    return a;
  };
  for (;;) {
    candidates.clear();
    tree_->rtree.query(bgi::intersects(rtree::outward_window(x, r)), std::back_inserter(candidates));
    d2.clear();
    for (const Entry& e : candidates) d2.emplace_back(e.second, enclose_squared_distance(x, e.second));
    const double hi2 = min_max(true);
    const bool all_inside = candidates.size() == feature_count();
    // Every feature outside the window is farther than r: when the upper end is <= r^2 (in
    // round-down, so surely), no pair with such a feature can be below the exact value.
    if (all_inside || hi2 <= outward::down(r * r)) {
      const double lo2 = min_max(false);
      if (hi2 == outward::kInf) return {outward::kInf, outward::kInf};
      const outward::Interval l = outward::sqrt({lo2, hi2});
      return {l.lo, l.hi};
    }
    r = next_window(x, r, hi2, candidates.size());
  }
}

// The next window after one too small: at least twice as wide, and at once as wide as the
// answer needs when that is more -- the upper end hi2 of the pairs already seen bounds the
// value, so a window of radius sqrt(hi2) (a hair more, for the rounding) is the last one; with
// no disjoint pair yet (hi2 infinite), wide enough to hold twice as many features (the nearest
// 2k + 8 by their boxes' distance). Before, only doubling: about x near a vertex where many
// segments meet (all touching, so no disjoint pair among them) the windows grew from the
// first one's |x - vertex| to the far features' distance, fifty doublings on the
// precision-floor runs of recursion-1, where lemma-3.2.5 spent 17 s in them. It changes the
// work, never the answer: a window is only ever grown until it holds it.
double LfsIndex::next_window(const Point2& x, double r, double hi2, std::size_t k) const {
  double next = 2 * r;
  if (hi2 < outward::kInf) {
    next = std::max(next, outward::up(std::sqrt(hi2)) * (1 + 0x1p-20));
  } else {
    thread_local std::vector<Entry> near;
    near.clear();
    const BPoint at(x.x, x.y);
    tree_->rtree.query(bgi::nearest(at, static_cast<unsigned>(std::min<std::size_t>(2 * k + 8, feature_count()))),
                       std::back_inserter(near));
    for (const Entry& e : near) next = std::max(next, std::sqrt(bg::comparable_distance(at, e.first)) * (1 + 0x1p-20));
  }
  return std::isfinite(next) ? next : HUGE_VAL;
}

D1Enclosure LfsIndex::enclose_d1_squared(const Point2& x, const Feature* on, double r_start) const {
  thread_local std::vector<Entry> candidates;
  double r = first_window(x, r_start);
  for (;;) {
    candidates.clear();
    tree_->rtree.query(bgi::intersects(rtree::outward_window(x, r)), std::back_inserter(candidates));
    D1Enclosure e;
    e.lo2 = e.hi2 = outward::kInf;
    for (const Entry& c : candidates) {
      const Feature& f = c.second;
      // Whether f contains x: surely_contains, or, with the distance not bounded away from 0,
      // the exact query (the caller's fallback).
      if (surely_contains(f, x, on)) continue;
      const Interval d = enclose_squared_distance(x, f);
      if (!(d.lo > 0)) {
        e.undecided = true;
        return e;
      }
      e.has_d1 = true;
      e.lo2 = std::min(e.lo2, d.lo);
      e.hi2 = std::min(e.hi2, d.hi);
    }
    if (candidates.size() == feature_count() || (e.has_d1 && e.hi2 <= outward::down(r * r))) return e;
    r *= 2;
    if (!std::isfinite(r)) r = HUGE_VAL;
  }
}

LfsValue lfs_brute_force(const LfsIndex& index, const Pslg& input, const Point2& x) {
  std::vector<std::pair<Feature, Rational>> all;
  for (Index i = 0; i < input.points.size(); ++i) all.emplace_back(Feature{false, i}, Rational());
  for (Index s = 0; s < input.segments.size(); ++s) all.emplace_back(Feature{true, s}, Rational());
  for (auto& [f, d2] : all) index.squared_distance(x, f, d2);
  LfsValue v;
  std::optional<Rational> lfs2, d1_2;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i].second.sign() > 0 && (!d1_2 || all[i].second < *d1_2)) {
      d1_2 = all[i].second;
      v.d1_feature = all[i].first;
    }
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (!index.disjoint(all[i].first, all[j].first)) continue;
      const Rational& m = all[i].second > all[j].second ? all[i].second : all[j].second;
      if (!lfs2 || m < *lfs2) {
        lfs2 = m;
        v.lfs_pair[0] = all[i].first;
        v.lfs_pair[1] = all[j].first;
      }
    }
  }
  v.features_visited = all.size();
  v.has_lfs = lfs2.has_value();
  v.has_d1 = d1_2.has_value();
  if (lfs2) v.lfs2 = *lfs2;
  if (d1_2) v.d1_2 = *d1_2;
  return v;
}

double sqrt_approx(const Rational& r) { return std::sqrt(exact::approx(r)); }

}  // namespace drlab::verify
