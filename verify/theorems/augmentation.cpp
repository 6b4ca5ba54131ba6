#include "verify/theorems/augmentation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "verify/hypotheses/constants.h"
#include "verify/lfs/outward.h"
#include "verify/theorems/theorem_support.h"

namespace drlab::verify {

namespace {

// The spacing of doubles at |x| (as verify.cpp's, which the conformality check uses: the same
// tolerance rule for a chain vertex off its segment).
double ulp_of(double x) {
  if (!(x >= std::numeric_limits<double>::min())) return std::numeric_limits<double>::denorm_min();
  int e = 0;
  std::frexp(x, &e);
  return std::ldexp(1.0, e - 53);
}

// Rational bounds on sqrt(r), r >= 0: a double q moved ulp by ulp until q^2 is on the right
// side of r, decided exactly. Every square root below goes through these, so every bound
// built from them is rigorous.
Rational sqrt_upper(const Rational& r) {
  double q = std::sqrt(exact::approx(r));
  while (Rational(q) * Rational(q) < r) q = std::nextafter(q, std::numeric_limits<double>::infinity());
  return Rational(q);
}
Rational sqrt_lower(const Rational& r) {
  double q = std::sqrt(exact::approx(r));
  while (q > 0 && Rational(q) * Rational(q) > r) q = std::nextafter(q, 0.0);
  return Rational(q);
}

Json pt(const Point2& p) { return Json::array({p.x, p.y}); }

std::uint64_t point_key_bits(double v) {
  v += 0.0;  // -0 and +0 are the same coordinate
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

bool known_augmenter(const std::string& name) {
  return name.empty() || name == "bra" || name == "bra-all" || name == "fsa" || name == "fsa-all";
}

// (0) Definition 4.1.1 (a)-(c), shared by Definition 4.2.1. Each input segment (A, B) is
// walked from A along segments of S' whose far end lies on (A, B) (within the tolerance) and
// strictly farther along it, taking the nearest such end: the walk reaches B exactly when the
// segment is a union of a chain of S' (the projections increase, so it ends).
Unmet rounded_augmentation(const AugmentationMatch& m) {
  return Unmet{"augmented: points exact", "every augmenting point exactly on its input segment",
               std::to_string(m.points_off_segment) + " augmenting point(s) off their input segment (rounded to doubles)",
               nullptr};
}

AugmentationMatch match_augmentation(const Pslg& in, const Pslg& aug, double segment_tol, double segment_ulps) {
  AugmentationMatch m;
  const auto vid = [&](const Pslg& g, Index i) { return static_cast<long long>(i) + g.first_index; };
  std::map<std::pair<std::uint64_t, std::uint64_t>, Index> where;
  for (Index i = 0; i < aug.points.size(); ++i) {
    where.emplace(std::make_pair(point_key_bits(aug.points[i].x), point_key_bits(aug.points[i].y)), i);
  }
  m.point_at.assign(in.points.size(), kNoIndex);
  std::vector<char> is_input(aug.points.size(), 0);
  for (Index i = 0; i < in.points.size(); ++i) {
    const auto it = where.find({point_key_bits(in.points[i].x), point_key_bits(in.points[i].y)});
    if (it == where.end()) {
      m.problem = "(a) input point " + std::to_string(vid(in, i)) + " is not a point of the augmented PSLG";
      m.witness = Json{{"input_point", vid(in, i)}, {"at", pt(in.points[i])}};
      return m;
    }
    m.point_at[i] = it->second;
    is_input[it->second] = 1;
  }
  std::vector<std::vector<std::pair<Index, Index>>> adj(aug.points.size());  // (neighbour, segment)
  for (Index j = 0; j < aug.segments.size(); ++j) {
    adj[aug.segments[j].a].push_back({aug.segments[j].b, j});
    adj[aug.segments[j].b].push_back({aug.segments[j].a, j});
  }
  m.piece_on.assign(aug.segments.size(), kNoIndex);
  m.point_on.assign(aug.points.size(), kNoIndex);
  const Rational tol2 = Rational(segment_tol) * Rational(segment_tol);
  Rational len2, c, t, t_cur, best_t, c2;
  for (Index s = 0; s < in.segments.size(); ++s) {
    const Index A = m.point_at[in.segments[s].a], B = m.point_at[in.segments[s].b];
    const Point2& a = aug.points[A];
    const Point2& b = aug.points[B];
    exact::squared_distance(a, b, len2);
    const auto fail = [&](const std::string& why, Index at) {
      m.problem = "(b) input segment " + std::to_string(vid(in, s)) + " (vertices " +
                  std::to_string(vid(in, in.segments[s].a)) + "-" + std::to_string(vid(in, in.segments[s].b)) +
                  ") is not a union of segments of the augmented PSLG: " + why;
      m.witness = Json{{"input_segment", vid(in, s)}, {"stuck_at", Json{{"point", vid(aug, at)}, {"at", pt(aug.points[at])}}}};
    };
    Index cur = A;
    t_cur = 0;
    while (cur != B) {
      Index next = kNoIndex, via = kNoIndex;
      for (const auto& [w, j] : adj[cur]) {
        if (m.piece_on[j] != kNoIndex) continue;
        if (w == B) {
          next = w;
          via = j;
          break;
        }
        if (is_input[w]) continue;  // a point of P inside an input segment: not a valid PSLG
        exact::dot(a, b, aug.points[w], t);  // |s| times the projection's distance from a
        if (!(t > t_cur && t < len2)) continue;
        exact::cross(a, b, aug.points[w], c);
        c2 = c * c;  // (distance * |s|)^2
        if (c2 > tol2 * len2 * len2) {
          const Point2& p = aug.points[w];
          const Rational u(segment_ulps * ulp_of(std::max(std::fabs(p.x), std::fabs(p.y))));
          if (c2 > u * u * len2) continue;  // farther than segment_tol |s| and segment_ulps ulps
        }
        if (next == kNoIndex || t < best_t) {
          next = w;
          via = j;
          best_t = t;
        }
      }
      if (next == kNoIndex) {
        fail(cur == A ? "no segment of S' leaves its first endpoint along it" : "the chain along it stops", cur);
        return m;
      }
      m.piece_on[via] = s;
      if (next != B) {
        m.point_on[next] = s;
        if (exact::orient(a, b, aug.points[next]) != 0) ++m.points_off_segment;
        t_cur = best_t;
      }
      cur = next;
    }
  }
  for (Index j = 0; j < aug.segments.size(); ++j) {
    if (m.piece_on[j] == kNoIndex) {
      m.problem = "(c) segment " + std::to_string(vid(aug, j)) + " of the augmented PSLG is on no input segment";
      m.witness = Json{{"augmented_segment", vid(aug, j)},
                       {"from", pt(aug.points[aug.segments[j].a])},
                       {"to", pt(aug.points[aug.segments[j].b])}};
      return m;
    }
  }
  for (Index i = 0; i < aug.points.size(); ++i) {
    if (!is_input[i] && m.point_on[i] == kNoIndex) {
      m.problem = "(c) point " + std::to_string(vid(aug, i)) + " of the augmented PSLG is in P' \\ P but on no input segment";
      m.witness = Json{{"augmented_point", vid(aug, i)}, {"at", pt(aug.points[i])}};
      return m;
    }
    if (!is_input[i]) ++m.augmenting_points;
  }
  m.ok = true;
  return m;
}

namespace {

struct Sample {
  Point2 x;
  const char* kind;
  Feature on_input{true, kNoIndex};  // an input segment x lies on by construction (LfsIndex::query's `on`)
};

// The deterministic hull sample: points of the bounding box from a fixed-seed mt19937_64
// (its output sequence is specified by the standard; the conversion to [0, 1) is ours, not a
// library distribution's, so the sample is the same everywhere), kept when inside or on the
// convex hull of the input points (exact orientation).
std::vector<Point2> hull_sample(const Pslg& in) {
  std::vector<Point2> pts = in.points;
  std::sort(pts.begin(), pts.end(), [](const Point2& p, const Point2& q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
  if (pts.size() < 3) return {};
  std::vector<Point2> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && exact::orient(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lo = k + 1; i-- > 0;) {
    while (k >= lo && exact::orient(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);  // counter-clockwise, first point not repeated
  if (h.size() < 3) return {};
  double x0 = pts.front().x, x1 = pts.back().x, y0 = pts.front().y, y1 = y0;
  for (const Point2& p : pts) y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  std::mt19937_64 rng(kHullSeed);
  const auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
  std::vector<Point2> out;
  for (std::size_t n = 0; n < kHullSamples; ++n) {
    const Point2 x{x0 + (x1 - x0) * unit(), y0 + (y1 - y0) * unit()};
    bool inside = true;
    for (std::size_t i = 0; i < h.size() && inside; ++i) inside = exact::orient(h[i], h[(i + 1) % h.size()], x) >= 0;
    if (inside) out.push_back(x);
  }
  return out;
}

std::vector<Sample> sample_points(const Pslg& in, const Pslg& aug, const AugmentationMatch& m) {
  std::vector<Sample> out;
  for (const Point2& p : in.points) out.push_back({p, "input_vertex"});
  for (Index i = 0; i < aug.points.size(); ++i) {
    if (m.point_on[i] != kNoIndex) out.push_back({aug.points[i], "augmenting_point", {true, m.point_on[i]}});
  }
  const auto mid = [](const Point2& p, const Point2& q) { return Point2{0.5 * (p.x + q.x), 0.5 * (p.y + q.y)}; };
  for (const Segment& s : in.segments) out.push_back({mid(in.points[s.a], in.points[s.b]), "segment_midpoint"});
  // The X = Y case of both proofs: lfs' is smallest between two points of one input segment.
  for (const Segment& s : aug.segments) out.push_back({mid(aug.points[s.a], aug.points[s.b]), "piece_midpoint"});
  // The segment-segment case (Figures 15, 17): p on (a, b), the ball touching p and (a, c).
  std::vector<std::vector<Index>> at(in.points.size());
  for (Index s = 0; s < in.segments.size(); ++s) {
    at[in.segments[s].a].push_back(s);
    at[in.segments[s].b].push_back(s);
  }
  std::vector<std::vector<Index>> on(in.segments.size());
  for (Index i = 0; i < aug.points.size(); ++i) {
    if (m.point_on[i] != kNoIndex) on[m.point_on[i]].push_back(i);
  }
  for (Index i = 0; i < aug.points.size(); ++i) {
    const Index s = m.point_on[i];
    if (s == kNoIndex) continue;
    const Point2& p = aug.points[i];
    for (const Index e : {in.segments[s].a, in.segments[s].b}) {
      for (const Index t : at[e]) {
        if (t == s) continue;
        const Point2& a = in.points[in.segments[t].a];
        const Point2& b = in.points[in.segments[t].b];
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double u = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
        out.push_back({mid(p, Point2{a.x + u * dx, a.y + u * dy}), "proof_candidate"});
        for (const Index q : on[t]) out.push_back({mid(p, aug.points[q]), "proof_candidate"});
      }
    }
  }
  for (const Point2& x : hull_sample(in)) out.push_back({x, "hull_sample"});
  return out;
}

// sin^2(θ* ∧ π/2), exactly: over every two input segments with a common endpoint x, with
// u, v their directions from x, cross^2/(|u|^2 |v|^2) when the angle is acute, else 1.
struct ThetaStar {
  Rational sin2 = 1;
  Json witness;
};
ThetaStar theta_star(const Pslg& in) {
  ThetaStar out;
  std::vector<std::vector<Index>> at(in.points.size());
  for (Index s = 0; s < in.segments.size(); ++s) {
    at[in.segments[s].a].push_back(s);
    at[in.segments[s].b].push_back(s);
  }
  Rational d, c, lu, lv, v;
  for (Index x = 0; x < at.size(); ++x) {
    for (std::size_t i = 0; i < at[x].size(); ++i) {
      for (std::size_t j = i + 1; j < at[x].size(); ++j) {
        const Segment& s = in.segments[at[x][i]];
        const Segment& t = in.segments[at[x][j]];
        const Point2& X = in.points[x];
        const Point2& U = in.points[s.a == x ? s.b : s.a];
        const Point2& V = in.points[t.a == x ? t.b : t.a];
        exact::dot(X, U, V, d);
        if (d.sign() <= 0) continue;  // θ >= π/2: sin(θ ∧ π/2) = 1
        exact::cross(X, U, V, c);
        exact::squared_distance(X, U, lu);
        exact::squared_distance(X, V, lv);
        v = c * c / (lu * lv);
        if (v < out.sin2) {
          out.sin2 = v;
          out.witness = Json{{"at_point", static_cast<long long>(x) + in.first_index},
                             {"segments", {static_cast<long long>(at[x][i]) + in.first_index,
                                           static_cast<long long>(at[x][j]) + in.first_index}},
                             {"degrees", std::asin(std::sqrt(exact::approx(v))) * 180 / M_PI}};
        }
      }
    }
  }
  return out;
}

// Definition 4.2.1 (d) on one piece S' = (u, v), n subdivisions: exact lfs at the doubles
// x~_k nearest x_k = u + (k/n)(v − u); for x on S' between x_k and x_k+1, the nearer of the
// two is within h/2 (h = |S'|/n), so by the Lipschitz property (Lemma 2.5.2)
// lfs(x) <= lfs(x~_k) + |x~_k − x_k| + h/2, and lfs(x~_k) − |x~_k − x_k| <= lfs(x_k) <= γ|S'|.
std::pair<Rational, Rational> fsa_piece(const LfsIndex& lfs, const Point2& u, const Point2& v, int n,
                                        bool every_sample = false) {
  Rational len2;
  exact::squared_distance(u, v, len2);
  const Rational len_lo = sqrt_lower(len2), len_hi = sqrt_upper(len2);
  Rational hi_max = 0, lo_max = 0, ex, ey, e2;
  const Rational ux(u.x), uy(u.y), dx = Rational(v.x) - ux, dy = Rational(v.y) - uy;
  // The exact sample k, as before: its contribution to the two maxima.
  const auto exact_sample = [&](int k) {
    const Rational f(k, n);
    const Rational X = ux + f * dx, Y = uy + f * dy;
    const Point2 xt{exact::approx(X), exact::approx(Y)};
    ex = Rational(xt.x) - X;
    ey = Rational(xt.y) - Y;
    e2 = ex * ex + ey * ey;
    const LfsValue q = lfs.query(xt);
    if (!q.has_lfs) return;
    const Rational e_hi = sqrt_upper(e2);
    const Rational hi = sqrt_upper(q.lfs2) + e_hi;
    const Rational lo = sqrt_lower(q.lfs2) - e_hi;
    if (hi > hi_max) hi_max = hi;
    if (lo > lo_max) lo_max = lo;
  };
  // The maxima over the samples do not depend on their order, and a sample whose exact
  // contribution is surely at most lo_max (<= hi_max) cannot raise either: so the samples go
  // in decreasing order of a double upper bound B_k of their contribution, and the exact query
  // runs only until B_k <= lo_max, the rest being skipped -- the same two maxima, bit for bit,
  // from the few samples near the piece's largest lfs (before: an exact query at every one of
  // up to 4,097 samples per piece, 8.4 s of the main job's lake/cdt+fsa-all verify).
  // B_k: z_k = u + (k/n)(v - u) in doubles is within 3U of x_k (U the spacing of doubles at
  // twice the largest coordinate: three roundings of at most U/2 per coordinate, times sqrt 2),
  // and the exact sample's x~_k within U of x_k; with lfs 1-Lipschitz (Lemma 2.5.2),
  // lfs(x~_k) <= hi(z_k) + 4U for hi(z_k) LfsIndex::enclose_lfs's rigorous upper end, so the
  // sample's hi = sqrt_upper(lfs^2) + e_hi is at most hi(z_k) + 5U plus an ulp of the square
  // root (sqrt_upper starts within an ulp and steps up): B_k = b + 2 ulp(2b), b = hi(z_k) + 6U,
  // rounded up, which is more than that.
  if (every_sample) {
    for (int k = 0; k <= n; ++k) exact_sample(k);
    return {lo_max / len_hi, (hi_max + len_hi / (2 * n)) / len_lo};
  }
  const double m = std::max({std::fabs(u.x), std::fabs(u.y), std::fabs(v.x), std::fabs(v.y)});
  const double U = ulp_of(2 * m);
  std::vector<std::pair<double, int>> order;
  order.reserve(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    // k/n exact for the callers' n (powers of two); were it rounded, its error would add at
    // most U/2 a coordinate, still within the 3U.
    const double f = static_cast<double>(k) / n;
    const Point2 z{u.x + f * (v.x - u.x), u.y + f * (v.y - u.y)};
    const double hi = lfs.enclose_lfs(z).second;
    const double b = outward::up(hi + 6 * U);
    const double bound = std::isfinite(b) ? outward::up(b + 2 * ulp_of(2 * b)) : outward::kInf;
    order.emplace_back(bound, k);
  }
  // Decreasing bound, ties by k: deterministic (the maxima are the same in any order).
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  for (const auto& [bound, k] : order) {
    if (bound != outward::kInf && Rational(bound) <= lo_max) break;
    exact_sample(k);
  }
  return {lo_max / len_hi, (hi_max + len_hi / (2 * n)) / len_lo};
}

// γ <= (k + √13)/2  <=>  2γ − k <= √13, exactly: k = 5 for Algorithms 3-4's γ (Claim 4.2.3
// corrected, verify/hypotheses/constants.h), k = 3 for Claim 4.2.3 as stated.
bool at_most_half_sqrt13_plus(const Rational& g, int k) {
  const Rational t = 2 * g - k;
  return t.sign() <= 0 || t * t <= 13;
}

}  // namespace

CheckResult augment_theorem_check(AugmentTheorem which, Check check, const Pslg& in, const Pslg* aug,
                                  const LfsIndex& lfs, const Options& o) {
  const bool bra = which == AugmentTheorem::BoundedReduction;
  if (!known_augmenter(o.augmenter)) {
    throw std::invalid_argument("unknown augmenter '" + o.augmenter + "' (bra, bra-all, fsa, fsa-all)");
  }
  CheckResult r = check.result();
  Json& details = check.details;
  details["bound"] = bra ? "lfs'/lfs >= sin(theta* ^ pi/2) / (2 max{2, gamma} - 1)"
                         : "lfs'/lfs >= sin(theta* ^ pi/2) / (2 gamma_upper + 3)";
  if (aug == nullptr) {
    set_not_applicable(r, details, "the augmented PSLG (P', S') is given (drlab verify --augmented AUG.poly)",
                       "no augmented PSLG (--augmented)");
    return r;
  }
  details["applicable"] = true;
  details["augmenter"] = o.augmenter.empty() ? Json(nullptr) : Json(o.augmenter);
  const AugmentationMatch m = match_augmentation(in, *aug, o.segment_tol, o.segment_ulps);
  details["augmentation"] = Json{{"is_augmentation", m.ok},
                                 {"input_points", in.points.size()},
                                 {"input_segments", in.segments.size()},
                                 {"augmented_points", aug->points.size()},
                                 {"augmented_segments", aug->segments.size()},
                                 {"augmenting_points", m.augmenting_points}};
  details["augmentation"]["augmenting_points_off_segment"] = m.points_off_segment;
  if (!m.ok) {
    // The theorems are about augmentations; of anything else they say nothing (n/a, not FAILS).
    details["augmentation"]["problem"] = m.problem;
    set_not_applicable(r, details,
                       Unmet{"augmented: an augmentation", "(P', S') an augmentation of the input", m.problem, m.witness},
                       "not an augmentation of the input: " + m.problem);
    return r;
  }
  const ThetaStar th = theta_star(in);
  details["theta_star"] = Json{{"sin2_exact", exact::str(th.sin2)},
                               {"degrees", std::asin(std::sqrt(exact::approx(th.sin2))) * 180 / M_PI},
                               {"witness", th.witness}};

  // (a) γ of the definition, and the claimed γ of the named algorithm.
  // failures: the check fails (not an augmentation is handled above; here the theorem's
  // inequality at the measured γ, or the thesis's stated σ for the named algorithm).
  // findings: the named algorithm's claimed γ exceeded. That γ is the hypothesis of the
  // stated σ, not the theorem's conclusion (the table's rule: a hypothesis not met is not a
  // failure), so it is reported, in the summary too, and the stated σ is still tested.
  std::vector<std::string> failures, findings;
  Rational gamma_hi;  // the γ σ is evaluated at (for 4.1.2 its square, see below)
  Rational g2_eff;
  Json gamma_json;
  std::optional<double> claimed;
  const bool alg_bra = o.augmenter == "bra" || o.augmenter == "bra-all";
  const bool alg_fsa = o.augmenter == "fsa" || o.augmenter == "fsa-all";
  if (bra) {
    Index wj = kNoIndex;
    const Rational g2 = bounded_reduction_gamma_squared(in, *aug, m, &wj);
    g2_eff = g2 < 4 ? Rational(4) : g2;  // the theorem asks γ >= 2 (Definition 4.1.1's note)
    gamma_json = Json{{"definition", "Definition 4.1.1 (d): max over S' on S of |S| / |S'|"},
                      {"gamma", std::sqrt(exact::approx(g2))},
                      {"gamma_squared_exact", exact::str(g2)},
                      {"gamma_used", std::sqrt(exact::approx(g2_eff))}};
    if (wj != kNoIndex) {
      const Segment& p = aug->segments[wj];
      gamma_json["witness"] = Json{{"augmented_segment", static_cast<long long>(wj) + aug->first_index},
                                   {"from", pt(aug->points[p.a])}, {"to", pt(aug->points[p.b])},
                                   {"input_segment", static_cast<long long>(m.piece_on[wj]) + in.first_index}};
    }
    if (alg_bra) {
      claimed = 5;
      const bool holds = g2 <= 25;
      gamma_json["claim"] = "Algorithms 1 and 2 are 5-Bounded Reduction Augmenters (section 4.1)";
      gamma_json["claim_holds"] = holds;
      if (!holds) findings.push_back("the claimed gamma 5 of " + o.augmenter + " is exceeded: gamma = " +
                                     std::to_string(std::sqrt(exact::approx(g2))));
    } else if (alg_fsa) {
      gamma_json["claim"] = "none: Algorithms 3 and 4 are not claimed to be bounded reduction augmenters";
    }
  } else {
    // The enclosure per piece at kFsaSubdivisions; pieces whose enclosure straddles the
    // claimed γ (or, for Algorithms 3-4, Claim 4.2.3's) are refined (64, 512, then 4096
    // subdivisions) before any verdict. Algorithms 3-4 are claimed at (5 + √13)/2, Claim 4.2.3
    // corrected (verify/hypotheses/constants.h): Claim 4.2.3's own (3 + √13)/2 is false, and
    // exceeding it is reported as the known finding.
    const double claim_d = alg_fsa ? constants::gamma_algorithms_3_4() : 5;
    const auto above = [&](const Rational& g) { return alg_fsa ? !at_most_half_sqrt13_plus(g, 5) : g > 5; };
    const auto above_4_2_3 = [&](const Rational& g) { return !at_most_half_sqrt13_plus(g, 3); };
    const auto straddles = [](const auto& over, const Rational& lo, const Rational& hi) { return over(hi) && !over(lo); };
    Rational lo_max = 0, hi_max = 0;
    Index wj = kNoIndex, wj_lo = kNoIndex;
    std::size_t refined = 0, undecided = 0, exceeding = 0, undecided_4_2_3 = 0, exceeding_4_2_3 = 0;
    for (Index j = 0; j < aug->segments.size(); ++j) {
      const Point2& u = aug->points[aug->segments[j].a];
      const Point2& v = aug->points[aug->segments[j].b];
      auto [lo, hi] = fsa_piece(lfs, u, v, kFsaSubdivisions);
      if (!o.augmenter.empty()) {
        for (int n : {64, 512, 4096}) {
          if (!straddles(above, lo, hi) && !(alg_fsa && straddles(above_4_2_3, lo, hi))) break;
          ++refined;
          std::tie(lo, hi) = fsa_piece(lfs, u, v, n);
        }
        if (above(lo)) ++exceeding;
        else if (above(hi)) ++undecided;
        if (alg_fsa && above_4_2_3(lo)) ++exceeding_4_2_3;
        else if (alg_fsa && above_4_2_3(hi)) ++undecided_4_2_3;
      }
      if (wj == kNoIndex || hi > hi_max) hi_max = hi, wj = j;
      if (wj_lo == kNoIndex || lo > lo_max) lo_max = lo, wj_lo = j;
    }
    gamma_hi = hi_max;
    gamma_json = Json{{"definition", "Definition 4.2.1 (d): max over S' and x on S' of lfs(x) / |S'|"},
                      {"gamma_lower", exact::approx(lo_max)},
                      {"gamma_upper", exact::approx(hi_max)},
                      {"gamma_upper_exact", exact::str(hi_max)},
                      {"subdivisions", kFsaSubdivisions}};
    if (wj != kNoIndex) {
      const Segment& p = aug->segments[wj];
      gamma_json["witness"] = Json{{"augmented_segment", static_cast<long long>(wj) + aug->first_index},
                                   {"from", pt(aug->points[p.a])}, {"to", pt(aug->points[p.b])},
                                   {"input_segment", static_cast<long long>(m.piece_on[wj]) + in.first_index}};
    }
    if (wj_lo != kNoIndex) {  // the piece certifying the lower end: lfs there is at least gamma_lower |S'|
      const Segment& p = aug->segments[wj_lo];
      gamma_json["witness_lower"] = Json{{"augmented_segment", static_cast<long long>(wj_lo) + aug->first_index},
                                         {"from", pt(aug->points[p.a])}, {"to", pt(aug->points[p.b])},
                                         {"input_segment", static_cast<long long>(m.piece_on[wj_lo]) + in.first_index}};
    }
    if (!o.augmenter.empty()) {
      claimed = claim_d;
      gamma_json["claim"] = alg_fsa ? "Algorithms 3 and 4 are (5 + sqrt 13)/2-Feature Size Augmenters (Claim 4.2.3 "
                                      "corrected: verify/hypotheses/constants.h)"
                                    : "Algorithms 1 and 2 are 5-Bounded Reduction, hence 5-Feature Size Augmenters";
      gamma_json["claimed_gamma"] = claim_d;
      gamma_json["pieces_refined"] = refined;
      gamma_json["pieces_exceeding_claim"] = exceeding;
      gamma_json["pieces_undecided"] = undecided;
      gamma_json["claim_holds"] = exceeding == 0 && undecided == 0;
      if (alg_fsa) {
        // Claim 4.2.3 as stated: its third case bounds |x - a| v |x - b| on a middle piece by
        // 2|a - b|/(1 + sqrt 13), which no point of (a, b) meets.
        gamma_json["claim_4_2_3"] = Json{{"claim", "Algorithms 3 and 4 are (3 + sqrt 13)/2-Feature Size Augmenters"},
                                         {"gamma", constants::gamma_claim_4_2_3()},
                                         {"pieces_exceeding", exceeding_4_2_3},
                                         {"pieces_undecided", undecided_4_2_3},
                                         {"holds", exceeding_4_2_3 == 0 && undecided_4_2_3 == 0}};
        if (exceeding_4_2_3 > 0) {
          findings.push_back("Claim 4.2.3 does not hold: " + std::to_string(exceeding_4_2_3) +
                             " pieces exceed its gamma (3 + sqrt 13)/2 = " +
                             std::to_string(constants::gamma_claim_4_2_3()) + " (gamma >= " +
                             std::to_string(exact::approx(lo_max)) + ")");
        }
      }
      // The claimed γ itself (for Algorithms 3-4 the corrected one, which their exact
      // construction attains: an output rounded to doubles may exceed it by an ulp or so, and
      // the excess is printed in full).
      if (exceeding > 0) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "the claimed gamma %.17g of %s is exceeded by %zu pieces (gamma >= %.17g, %.3g above it)",
                      claim_d, o.augmenter.c_str(), exceeding, exact::approx(lo_max), exact::approx(lo_max) - claim_d);
        findings.push_back(buf);
      } else if (undecided > 0) {
        findings.push_back(std::to_string(undecided) + " pieces not decided against the claimed gamma after 4096 "
                           "subdivisions");
      }
    }
  }
  details["gamma"] = gamma_json;

  // (b) lfs' >= σ lfs at the samples, exactly. R = lfs'^2 / lfs^2, s = sin^2 θ*:
  //  4.1.2: √R (2γ − 1) >= √s with γ = √g  <=>  L := R(4g + 1) − s >= 4R√g  <=>  L >= 0 and
  //         L^2 >= 16 R^2 g;
  //  4.2.2: √R (2γ + 3) >= √s, γ rational  <=>  R (2γ + 3)^2 >= s.
  const LfsIndex lfs_prime(*aug);
  const std::vector<Sample> samples = sample_points(in, *aug, m);
  const auto holds_at = [&](const Rational& R) {
    if (bra) {
      const Rational L = R * (4 * g2_eff + 1) - th.sin2;
      return L.sign() >= 0 && L * L >= 16 * R * R * g2_eff;
    }
    const Rational t = 2 * gamma_hi + 3;
    return R * t * t >= th.sin2;
  };
  // With a named augmenter, also the thesis's corollary at the claimed γ ("By Theorem 4.1.2,
  // it follows that lfs' >= sin θ*/9 lfs" for Algorithm 1; for Algorithm 3 the thesis's
  // sin θ*/(6 + √13) rests on Claim 4.2.3, which is false: at the corrected γ = (5 + √13)/2
  // Theorem 4.2.2 gives sin θ*/(8 + √13)):
  //  2γ − 1 = 9: 81 R >= s;  2γ + 3 = 8 + √13: R(77 + 16√13) >= s  <=>  s − 77R <= 0 or
  //  3328 R^2 >= (s − 77R)^2 (16^2 · 13 = 3328).
  const auto holds_claimed = [&](const Rational& R) {
    if (!claimed) return true;
    if (*claimed == 5 && (bra || alg_bra)) return bra ? 81 * R >= th.sin2 : R * 169 >= th.sin2;
    const Rational t = th.sin2 - 77 * R;
    return t.sign() <= 0 || 3328 * R * R >= t * t;
  };
  std::size_t items = 0, below = 0, below_claimed = 0;
  Json first_below_claimed;
  Rational worst = -1, R;
  Json worst_witness, first_below;
  std::map<std::string, std::size_t> by_kind;
  for (const Sample& s : samples) {
    const LfsValue a = lfs.query(s.x, s.on_input.index == kNoIndex ? nullptr : &s.on_input);
    const LfsValue b = lfs_prime.query(s.x);
    if (!a.has_lfs || !b.has_lfs || a.lfs2.sign() == 0) continue;
    ++items;
    ++by_kind[s.kind];
    R = b.lfs2 / a.lfs2;
    const bool ok = holds_at(R);
    const auto witness = [&] {
      return Json{{"at", pt(s.x)}, {"kind", s.kind}, {"lfs_prime", sqrt_approx(b.lfs2)},
                  {"lfs_prime_squared", exact::str(b.lfs2)}, {"lfs", sqrt_approx(a.lfs2)},
                  {"lfs_squared", exact::str(a.lfs2)}};
    };
    if (!ok && below++ == 0) first_below = witness();
    if (!holds_claimed(R) && below_claimed++ == 0) first_below_claimed = witness();
    if (worst < 0 || R < worst) {
      worst = R;
      worst_witness = witness();
    }
  }
  const double sin_t = std::sqrt(exact::approx(th.sin2));
  const double sigma = bra ? sin_t / (2 * std::sqrt(exact::approx(g2_eff)) - 1) : sin_t / (2 * exact::approx(gamma_hi) + 3);
  details["sigma"] = sigma;
  if (claimed) {
    details["sigma_at_claimed_gamma"] = bra ? sin_t / (2 * *claimed - 1) : sin_t / (2 * *claimed + 3);
    details["points_below_sigma_at_claimed_gamma"] = below_claimed;
    if (below_claimed > 0) {
      details["first_below_sigma_at_claimed_gamma"] = first_below_claimed;
      failures.push_back(std::to_string(below_claimed) + " points with lfs'/lfs below sigma at the claimed gamma (" +
                         std::to_string(details["sigma_at_claimed_gamma"].get<double>()) + ")");
    }
  }
  details["items"] = items;
  details["samples"] = by_kind;
  details["hull_seed"] = kHullSeed;
  details["points_below_bound"] = below;
  if (below > 0) failures.push_back(std::to_string(below) + " points with lfs'/lfs below sigma");
  if (worst >= 0) {
    r.worst = Json{{"ratio", std::sqrt(exact::approx(worst))}, {"ratio_squared_exact", exact::str(worst)},
                   {"sigma", sigma}};
  }
  r.witness = below > 0 ? first_below : below_claimed > 0 ? first_below_claimed : worst_witness;
  if (!failures.empty()) details["failures"] = failures;
  if (!findings.empty()) details["findings"] = findings;
  r.details = details;
  set_decided(r, failures.size(), 0);
  char buf[240];
  std::snprintf(buf, sizeof buf, "%s; worst lfs'/lfs = %.6g vs sigma = %.6g (theta* %.4g deg, gamma %s%.6g) over %zu points",
                r.passed ? "holds" : "FAILS", worst < 0 ? 0.0 : std::sqrt(exact::approx(worst)), sigma,
                std::asin(sin_t) * 180 / M_PI, bra ? "" : "<= ",
                bra ? std::sqrt(exact::approx(g2_eff)) : exact::approx(gamma_hi), items);
  r.summary = buf;
  if (!failures.empty()) r.summary += ": " + failures.front();
  for (const std::string& f : findings) r.summary += "; finding: " + f;
  // Measured, never decided, on points rounded off their segments (augmentation.h, (0)).
  if (m.points_off_segment > 0) demote_to_measured(r, rounded_augmentation(m));
  return r;
}

Rational bounded_reduction_gamma_squared(const Pslg& in, const Pslg& aug, const AugmentationMatch& m, Index* witness) {
  Rational g2 = 0, ls, lp, v;
  Index wj = kNoIndex;
  for (Index j = 0; j < aug.segments.size(); ++j) {
    const Segment& S = in.segments[m.piece_on[j]];
    exact::squared_distance(in.points[S.a], in.points[S.b], ls);
    exact::squared_distance(aug.points[aug.segments[j].a], aug.points[aug.segments[j].b], lp);
    v = ls / lp;
    if (wj == kNoIndex || v > g2) g2 = v, wj = j;
  }
  if (witness != nullptr) *witness = wj;
  return g2;
}

std::pair<Rational, Rational> feature_size_piece(const LfsIndex& lfs, const Point2& u, const Point2& v, int n,
                                                 bool every_sample) {
  return fsa_piece(lfs, u, v, n, every_sample);
}

Rational feature_size_gamma_upper(const LfsIndex& lfs, const Pslg& aug, int subdivisions) {
  Rational hi_max = 0;
  for (const Segment& sg : aug.segments) {
    const Rational hi = fsa_piece(lfs, aug.points[sg.a], aug.points[sg.b], subdivisions).second;
    if (hi > hi_max) hi_max = hi;
  }
  return hi_max;
}

}  // namespace drlab::verify
