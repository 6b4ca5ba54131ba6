// What the count, angle and optimality checks of this folder share (internal to
// verify/theorems/): the integrals' JSON and decisions, the angle scan, the optimality ratio.
#pragma once

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <unordered_set>

#include "verify/mesh/angle_bound.h"
#include "verify/hypotheses/assumptions.h"
#include "verify/hypotheses/constants.h"
#include "verify/hypotheses/constants_enclosed.h"
#include "verify/lfs/outward.h"
#include "verify/lfs/rounded.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/theorems_counts.h"

namespace drlab::verify::counts {


namespace K = constants;

inline bool assumption_holds(const Json& a, const char* name) {
  for (const Json& x : a.at("assumptions")) {
    if (x.at("name") == name) return x.at("holds").get<bool>();
  }
  return false;
}

inline Json integral_json(const CertifiedIntegral& r) {
  return {{"lower", r.lower}, {"upper", r.upper}, {"status", r.status}, {"cells", r.cells}, {"seconds", r.seconds},
          {"gap", r.lower > 0 ? (r.upper - r.lower) / r.lower : 0.0}};
}

// count <= factor × I for I in [lo, hi]: "holds" when count <= factor × lo (rounded down),
// "fails" when count > factor × hi (rounded up), otherwise "undecided".
// `factor` an enclosure of the thesis's factor (verify/hypotheses/constants_enclosed.h): holds
// against its lower end and the integral's lower end, fails against both upper ends.
inline const char* decide_at_most(double count, outward::Interval factor, const CertifiedIntegral& i) {
  if (factor.lo >= 0 && count <= outward::down(factor.lo * i.lower)) return "holds";
  if (std::isfinite(i.upper) && std::isfinite(factor.hi) && count > outward::up(factor.hi * i.upper)) return "fails";
  return "undecided";
}

// Whether some part's decision is "fails" / "undecided".
inline void tally(const std::vector<const char*>& verdicts, bool& fails, bool& undecided) {
  fails = undecided = false;
  for (const char* v : verdicts) {
    fails |= std::string_view(v) == "fails";
    undecided |= std::string_view(v) == "undecided";
  }
}

inline void finish(CheckResult& r, const std::vector<const char*>& verdicts, const std::string& text) {
  bool fails = false, undecided = false;
  tally(verdicts, fails, undecided);
  set_decided(r, fails ? 1 : 0, undecided ? 1 : 0);
  r.summary = std::string(fails ? "FAILS" : undecided ? "UNDECIDED (the integral's interval is too wide)" : "holds") +
              "; " + text;
}

// The same for a check whose row may have found a measure-when-unmet hypothesis false (the count
// corollaries on an engine they are not stated for): the decision is made as usual, and
// run_check (verify/registry.cpp, demote_to_measured) turns it into `measured`, keeping it as
// details.verdict_if_applicable. No field of a measured check may read as a verdict, so the
// parts' decisions are renamed here, where their names are known.
inline void finish(CheckResult& r, const Check& check, const std::vector<const char*>& verdicts,
                   const std::string& text) {
  finish(r, verdicts, text);
  if (!check.measured_only) return;
  for (const char* part : {"midpoints", "circumcenters"}) {
    if (r.details.contains(part) && r.details[part].contains("verdict")) {
      r.details[part]["inequality_if_applicable"] = r.details[part]["verdict"];
      r.details[part].erase("verdict");
    }
  }
}

// The gaps the segment-integral check tries in turn, coarse first (8: the upper bound 9x the
// lower; the thesis's factors are so loose that this usually decides), down to
// Options::integral_gap. (The area integral refines until the verdict is decided instead:
// IntegralCache::area_until.)
inline std::vector<double> gap_ladder(const TheoremInput& in) {
  std::vector<double> g;
  for (double x = 8; x > in.options.integral_gap; x /= 4) g.push_back(x);
  g.push_back(in.options.integral_gap);
  return g;
}



// The lower bound of Corollaries 5.6.1, 5.7.3, 6.1.6 and 6.2.4, exactly: alpha = min{kappa-hat,
// arctan(sin theta / (2 - cos theta))}, theta = min{theta*, 60 degrees}. An angle is below alpha
// when it is below both terms; kappa-hat is a number of degrees (AngleBound), and the arctan term
// is compared exactly from the points that make theta* (compare_arctan_bound), or is 30 degrees
// exactly when theta* >= 60 degrees (then cos theta <= 1/2 and the term is arctan(1/sqrt 3)).
struct AlphaBound {
  AngleBound kappa_hat;
  std::optional<AngleBound> thirty;      // theta* >= 60 degrees
  Point2 x, u, v;                        // theta*'s vertex and its two segments' far ends, otherwise
  double degrees = 0;                    // alpha's reading, for reports
  // Below, Above (or equal), Undecided.
  // The fast path: Above when a rigorous double enclosure of the corner's cosine already puts it
  // above kappa-hat (AngleBound::compare_enclosure, the decision compare() would take); nullopt
  // when the exact comparison below is needed.
  [[nodiscard]] std::optional<AngleBound::Order> quick(double cos_lo, double cos_hi) const {
    const std::optional<AngleBound::Order> k = kappa_hat.compare_enclosure(cos_lo, cos_hi);
    if (k == AngleBound::Order::Above) return k;
    return std::nullopt;
  }
  [[nodiscard]] AngleBound::Order compare(const Point2& r, const Point2& p, const Point2& q, const Rational& dot,
                                          const Rational& len2) const {
    const AngleBound::Order k = kappa_hat.compare(dot, len2);
    if (k == AngleBound::Order::Above || k == AngleBound::Order::Equal) return AngleBound::Order::Above;
    AngleBound::Order t;
    if (thirty) {
      t = thirty->compare(dot, len2);
      if (t == AngleBound::Order::Equal) t = AngleBound::Order::Above;
    } else {
      t = compare_arctan_bound(r, p, q, x, u, v) < 0 ? AngleBound::Order::Below : AngleBound::Order::Above;
    }
    if (t == AngleBound::Order::Above) return t;
    return k == AngleBound::Order::Undecided || t == AngleBound::Order::Undecided ? AngleBound::Order::Undecided
                                                                                   : AngleBound::Order::Below;
  }
};

// alpha of the input (theta* and its witness from the classification) at the run's kappa-hat.
inline AlphaBound alpha_bound(const TheoremInput& in, double kappa_hat_deg) {
  const Json a = input_assumptions(in);
  const Json& w = a.at("theta_star");
  const auto point = [&](long long id) { return in.input.points.at(static_cast<std::size_t>(id - in.input.first_index)); };
  const Point2 x = point(w.at("vertex").get<long long>());
  const auto far_end = [&](long long sid) {
    const Segment& sg = in.input.segments.at(static_cast<std::size_t>(sid - in.input.first_index));
    return in.input.points[sg.a] == x ? in.input.points[sg.b] : in.input.points[sg.a];
  };
  const Point2 u = far_end(w.at("segments")[0].get<long long>()), v = far_end(w.at("segments")[1].get<long long>());
  // theta* >= 60 degrees  <=>  dot <= 0 or 4 dot^2 <= |u|^2 |v|^2 (exact).
  Rational d, lu, lv;
  exact::dot(x, u, v, d);
  exact::squared_distance(x, u, lu);
  exact::squared_distance(x, v, lv);
  const bool wide = d.sign() <= 0 || 4 * d * d <= lu * lv;
  AlphaBound b{AngleBound(kappa_hat_deg), std::nullopt, x, u, v, 0};
  if (wide) b.thirty.emplace(30.0);
  const double theta = std::min(K::rad(a.at("theta_star_deg").get<double>()), K::kPi / 3);
  b.degrees = K::deg(K::min_output_angle(theta, K::rad(kappa_hat_deg)));
  return b;
}

// The upper bound of the same corollaries and of Corollary 5.5.4, exactly: max{180 - 2 kappa-hat,
// 180 - 2 arcsin((sqrt 3 - 1)/2)}; an angle is above it when above both.
struct LargestAngleBound {
  AngleBound twice_kappa_hat, constant;
  double degrees = 0;
  // The fast path, as AlphaBound::quick: Below when an enclosure puts the corner below either term,
  // Above when below neither; nullopt otherwise.
  [[nodiscard]] std::optional<AngleBound::Order> quick(double cos_lo, double cos_hi) const {
    const std::optional<AngleBound::Order> a = twice_kappa_hat.compare_enclosure(cos_lo, cos_hi);
    const std::optional<AngleBound::Order> b = constant.compare_enclosure(cos_lo, cos_hi);
    if (a == AngleBound::Order::Below || b == AngleBound::Order::Below) return AngleBound::Order::Below;
    if (a == AngleBound::Order::Above && b == AngleBound::Order::Above) return AngleBound::Order::Above;
    return std::nullopt;
  }
  [[nodiscard]] AngleBound::Order compare(const Rational& dot, const Rational& len2) const {
    const AngleBound::Order a = twice_kappa_hat.compare(dot, len2);
    if (a == AngleBound::Order::Below || a == AngleBound::Order::Equal) return AngleBound::Order::Below;
    const AngleBound::Order b = constant.compare(dot, len2);
    if (b == AngleBound::Order::Below || b == AngleBound::Order::Equal) return AngleBound::Order::Below;
    return a == AngleBound::Order::Undecided || b == AngleBound::Order::Undecided ? AngleBound::Order::Undecided
                                                                                   : AngleBound::Order::Above;
  }
};
inline LargestAngleBound largest_angle_bound_at(double kappa_hat_deg) {
  LargestAngleBound b{supplement_of_twice(kappa_hat_deg), largest_angle_bound(), 0};
  b.degrees = K::deg(K::max_output_angle(K::rad(kappa_hat_deg)));
  return b;
}

// Every corner of every mesh triangle against the bounds, exactly: no slack for the double value
// of a transcendental bound (issue 22). One exception is an exact hypothesis, not a slack: the
// lower bound alpha is tight where Lemma 5.5.1's configuration is (two midpoints on adjoining
// segments), and its proof places the midpoints exactly on their segments; an engine's midpoint
// is rounded to doubles, and a corner below alpha opposite two split points of which one is not
// exactly on its input segment (exact orientation) is outside the corollary. Such corners are
// counted apart (details.below_min_off_segment), never as holding.
struct AngleScan {
  std::size_t corners = 0, below = 0, above = 0, undecided = 0, below_off_segment = 0;
  double min_deg = 180, max_deg = 0;
  Json min_witness, max_witness, off_segment_witness;
};

// Is mesh vertex v a split point lying exactly on the input segment whose chain it is in?
inline bool exactly_on_its_segment(const TheoremInput& in, Index v) {
  if (v >= in.on_segment.size() || in.on_segment[v] == kNoIndex) return false;
  const Segment& s = in.input.segments[in.on_segment[v]];
  return exact::orient(in.input.points[s.a], in.input.points[s.b], in.mesh.points[v]) == 0;
}
inline bool on_a_segment(const TheoremInput& in, Index v) {
  return v < in.on_segment.size() && in.on_segment[v] != kNoIndex;
}

inline AngleScan scan_angles(const TheoremInput& in, const AlphaBound* lo, const LargestAngleBound* hi) {
  AngleScan s;
  const auto& P = in.mesh.points;
  Rational dot, la, lb, len2;
  for (std::size_t t = 0; t < in.mesh.triangles.size(); ++t) {
    const auto& tri = in.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Index r = tri.v[k], p = tri.v[(k + 1) % 3], q = tri.v[(k + 2) % 3];
      ++s.corners;
      // Decided from a rigorous double enclosure of the cosine where it clears the bounds (hot
      // path: most corners), else exactly in rationals.
      std::optional<AngleBound::Order> q_lo, q_hi;
      if (lo || hi) {
        double c_lo, c_hi;
        if (rounded::cosine_enclosure(P[r], P[p], P[q], c_lo, c_hi)) {
          if (lo) q_lo = lo->quick(c_lo, c_hi);
          if (hi) q_hi = hi->quick(c_lo, c_hi);
        }
      }
      if ((lo && !q_lo) || (hi && !q_hi)) {
        exact::dot(P[r], P[p], P[q], dot);
        exact::squared_distance(P[r], P[p], la);
        exact::squared_distance(P[r], P[q], lb);
        len2 = la * lb;
      }
      if (lo) {
        const AngleBound::Order o = q_lo ? *q_lo : lo->compare(P[r], P[p], P[q], dot, len2);
        if (o == AngleBound::Order::Below) {
          // Opposite two split points, one of them rounded off its segment: outside the corollary.
          if (on_a_segment(in, p) && on_a_segment(in, q) &&
              !(exactly_on_its_segment(in, p) && exactly_on_its_segment(in, q))) {
            ++s.below_off_segment;
            if (s.off_segment_witness.is_null()) {
              s.off_segment_witness = Json{{"triangle", static_cast<long long>(t) + in.mesh.first_index},
                                           {"corner", static_cast<long long>(r) + in.mesh.first_index}};
            }
          } else {
            ++s.below;
          }
        }
        if (o == AngleBound::Order::Undecided) ++s.undecided;
      }
      if (hi) {
        const AngleBound::Order o = q_hi ? *q_hi : hi->compare(dot, len2);
        if (o == AngleBound::Order::Above) ++s.above;
        if (o == AngleBound::Order::Undecided) ++s.undecided;
      }
      // atan2(|approx(cross)|, approx(dot)) bit for bit (verify/lfs/rounded.h: the exact values
      // correctly rounded, as exact::approx rounds them). A reading; no decision is taken on it.
      const double deg = rounded::corner_angle(P[r], P[p], P[q]) * 180 / K::kPi;
      if (deg < s.min_deg || deg > s.max_deg) {
        const Json w{{"triangle", static_cast<long long>(t) + in.mesh.first_index},
                     {"corner", static_cast<long long>(r) + in.mesh.first_index},
                     {"at", {P[r].x, P[r].y}},
                     {"angle_deg", deg}};
        if (deg < s.min_deg) s.min_deg = deg, s.min_witness = w;
        if (deg > s.max_deg) s.max_deg = deg, s.max_witness = w;
      }
    }
  }
  return s;
}

inline CheckResult angle_check(const TheoremInput& in, Check check, const AlphaBound* lo, const LargestAngleBound& hi) {
  Json& details = check.details;
  const AngleScan s = scan_angles(in, lo, &hi);
  details["applicable"] = true;
  details["items"] = s.corners;
  details["bound"] = Json{{"min_angle_deg", lo ? Json(lo->degrees) : Json(nullptr)}, {"max_angle_deg", hi.degrees}};
  details["decided"] = "exactly: MPFR brackets of the closed forms' cosines, exact arctan comparison";
  details["below_min"] = s.below;
  details["above_max"] = s.above;
  details["undecided"] = s.undecided;
  if (lo) {
    details["below_min_off_segment"] = s.below_off_segment;
    if (!s.off_segment_witness.is_null()) details["below_min_off_segment_witness"] = s.off_segment_witness;
  }
  CheckResult r = check.result();
  r.details = details;
  r.worst = Json{{"min_angle_deg", s.min_deg}, {"max_angle_deg", s.max_deg}};
  r.witness = Json{{"smallest", s.min_witness}, {"largest", s.max_witness}};
  set_decided(r, s.below + s.above, s.undecided);
  char buf[300];
  std::snprintf(buf, sizeof buf, "%s; angles in [%.6g, %.6g] degrees against [%s, %.6g] over %zu corners%s",
                r.verdict == Verdict::Fails ? "FAILS" : r.verdict == Verdict::Undecided ? "UNDECIDED" : "holds",
                s.min_deg, s.max_deg, lo ? std::to_string(lo->degrees).c_str() : "-", hi.degrees, s.corners,
                s.below_off_segment > 0
                    ? (" (" + std::to_string(s.below_off_segment) +
                       " below alpha opposite a split point rounded off its segment: outside the corollary)")
                          .c_str()
                    : "");
  r.summary = buf;
  return r;
}


// θ* and κ̂ (radians) of Corollary 5.6.1's two checks, reported in `details`; their rows' gate
// has decided θ* defined, Assumption 5.4.1 and κ̂ <= arcsin 2^(-7/6).
struct RunAngles {
  double theta = 0, kappa_hat = 0;
};
inline RunAngles corollary_5_6_1_angles_of(const TheoremInput& in, Json& details) {
  RunAngles k;
  k.theta = K::rad(input_assumptions(in).at("theta_star_deg").get<double>());
  k.kappa_hat = K::rad(*in.options.kappa_hat_deg);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  details["theta_star_deg"] = K::deg(k.theta);
  return k;
}

// ---- Sections 5.8 and 7.4: the optimality constants, measured -------------------------------
//
// ζ bounds |P'| / |P''| over every triangulation P'' that conforms to the input and has no
// angle below α. |P''| itself is unknown (no program finds the smallest such mesh), but three
// lower bounds on it are certified from the input alone:
//   |P|                         P'' conforms to the input, so holds its points;
//   ∫_S lfs⁻¹ / (6 W(α))        Corollary 7.2.3's proof: every edge e of P'' has ∫_e lfs_T⁻¹ <
//                               2 W(α), W the bound (18) of Theorem 7.2.2, |E''| <= 3|P''|, and on
//                               the input segments S ⊂ E'' lfs_T <= lfs (P'' refines the input);
//   ∫_Ω lfs⁻² / (21.5/α + 11.9) Mitchell's Theorem 11, as Corollary 2.5.7's proof quotes it.
// With L the largest, |P'| / L is at least |P'| / |P''| for every such P'': the theorem is then
// certified for this input when |P'| / L <= ζ (the same chain the thesis's ζ_m and ζ_t are
// built from, now with our counts and integrals in it). Above ζ nothing is refuted, L being
// only a lower bound on |P''| (the smallest conforming mesh may be far larger than L): the
// check is then `undecided`, never FAILS, its summary saying why (details.verdict "not
// certified"). The per-kind ratios |P_m| / L and |P_t| / L stand beside ζ_m and ζ_t (Figures 28
// and 37).

struct Zetas {
  double zeta = 0, zeta_m = 0, zeta_t = 0, zeta_prime = 0;
};

inline CheckResult optimality_ratio(const TheoremInput& in, Check check, double alpha, const Zetas& z) {
  Json& details = check.details;
  const SteinerCounts c = steiner_counts(in);
  const double n = static_cast<double>(c.vertices);
  const double slack = 1 + 1e-12;  // W(α) and Mitchell's factor are libm doubles: rounded up
  const double w6 = 6 * K::whirl_bound_18(alpha) * slack;
  const double mitchell = (21.5 / alpha + 11.9) * slack;
  const auto best_lower = [&](const CertifiedIntegral& seg, const CertifiedIntegral& area) {
    return std::max({static_cast<double>(c.input), outward::down(seg.lower / w6), outward::down(area.lower / mitchell)});
  };
  const auto certified = [&](double lower) { return lower > 0 && n <= outward::down(z.zeta * lower); };
  // The coarsest segment integral that certifies, as the count checks do (gap_ladder); to the
  // options' gap with --integral-to-gap, for the tightest ratio the figures can show.
  const CertifiedIntegral* sp = nullptr;
  std::vector<double> ladder = gap_ladder(in);
  if (in.options.integral_to_gap) ladder = {in.options.integral_gap};
  for (double g : ladder) {
    sp = &in.integrals.segments(g).total;
    if (certified(best_lower(*sp, CertifiedIntegral{})) || !sp->converged()) break;
  }
  const CertifiedIntegral& seg = *sp;
  const CertifiedIntegral& area =
      in.integrals.area_until([&](const CertifiedIntegral& i) { return certified(best_lower(seg, i)); });
  const double lower = best_lower(seg, area);
  const bool ok = certified(lower);
  const double on_segment = static_cast<double>(c.midpoints), circumcenters = static_cast<double>(c.circumcenters);
  details["applicable"] = true;
  details["alpha_deg"] = K::deg(alpha);
  details["counts"] = Json{{"vertices", c.vertices},
                           {"input", c.input},
                           {"on_segments", c.midpoints},
                           {"circumcenters", c.circumcenters}};
  details["integral_lfs_inverse_along_segments"] = integral_json(seg);
  details["integral_lfs_inverse_squared"] = integral_json(area);
  details["lower_bounds_on_any_conforming_mesh"] =
      Json{{"input_points", c.input},
           {"segments_corollary_7_2_3", outward::down(seg.lower / w6)},
           {"area_mitchell_11", outward::down(area.lower / mitchell)},
           {"best", lower}};
  details["thesis"] = Json{{"zeta", z.zeta}, {"zeta_m", z.zeta_m}, {"zeta_t", z.zeta_t}, {"zeta_prime", z.zeta_prime}};
  details["verdict"] = ok ? "holds" : "not certified";
  CheckResult r = check.result();
  // Upper bounds on |P'|/|P''|, |P_m|/|P''|, |P_t|/|P''| for every conforming P'' with angles >= α.
  const double total = lower > 0 ? n / lower : 0.0;
  r.worst = Json{{"ratio", z.zeta > 0 ? total / z.zeta : 0.0},
                 {"empirical_constant", total},
                 {"thesis_constant", z.zeta},
                 {"on_segments_upper", lower > 0 ? on_segment / lower : 0.0},
                 {"circumcenters_upper", lower > 0 ? circumcenters / lower : 0.0},
                 {"zeta_m", z.zeta_m},
                 {"zeta_t", z.zeta_t},
                 {"zeta_prime", z.zeta_prime},
                 {"alpha_deg", K::deg(alpha)}};
  r.details = details;
  // Not certified refutes nothing: |P'| > zeta L with L <= |P''| says nothing about |P'| / |P''|.
  set_decided(r, 0, ok ? 0 : 1);
  char buf[260];
  std::snprintf(buf, sizeof buf, "|P'| = %zu, every conforming mesh with angles >= %.4g deg has >= %.4g points: "
                "|P'|/|P''| <= %.4g against zeta = %.4g", c.vertices, K::deg(alpha), lower, total, z.zeta);
  r.summary = std::string(ok ? "holds" : "undecided: not certified (|P'| exceeds zeta times L, the certified lower "
                                         "bound on |P''|; L is only a lower bound, so nothing is refuted)") +
              "; " + buf;
  return r;
}

inline bool one_of(const std::string& s, std::initializer_list<const char*> names) {
  for (const char* x : names) {
    if (s == x) return true;
  }
  return false;
}

}  // namespace drlab::verify::counts
