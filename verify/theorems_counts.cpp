#include "verify/theorems_counts.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <unordered_set>

#include "verify/angle_bound.h"
#include "verify/assumptions.h"
#include "verify/constants.h"
#include "verify/outward.h"
#include "verify/rounded.h"
#include "verify/theorem_support.h"

namespace drlab::verify {

namespace {


namespace K = constants;

bool assumption_holds(const Json& a, const char* name) {
  for (const Json& x : a.at("assumptions")) {
    if (x.at("name") == name) return x.at("holds").get<bool>();
  }
  return false;
}

Json integral_json(const CertifiedIntegral& r) {
  return {{"lower", r.lower}, {"upper", r.upper}, {"status", r.status}, {"cells", r.cells}, {"seconds", r.seconds},
          {"gap", r.lower > 0 ? (r.upper - r.lower) / r.lower : 0.0}};
}

// count <= factor × I for I in [lo, hi]: "holds" when count <= factor × lo (rounded down),
// "fails" when count > factor × hi (rounded up), otherwise "undecided".
const char* decide_at_most(double count, double factor, const CertifiedIntegral& i) {
  if (count <= outward::down(factor * i.lower)) return "holds";
  if (std::isfinite(i.upper) && count > outward::up(factor * i.upper)) return "fails";
  return "undecided";
}

void finish(CheckResult& r, const std::vector<const char*>& verdicts, const std::string& text) {
  bool fails = false, undecided = false;
  for (const char* v : verdicts) {
    fails |= std::string_view(v) == "fails";
    undecided |= std::string_view(v) == "undecided";
  }
  r.passed = !fails && !undecided;
  r.summary = std::string(fails ? "FAILS" : undecided ? "UNDECIDED (the integral's interval is too wide)" : "holds") +
              "; " + text;
}

// The gaps the segment-integral check tries in turn, coarse first (8: the upper bound 9x the
// lower; the thesis's factors are so loose that this usually decides), down to
// Options::integral_gap. (The area integral refines until the verdict is decided instead:
// IntegralCache::area_until.)
std::vector<double> gap_ladder(const TheoremInput& in) {
  std::vector<double> g;
  for (double x = 8; x > in.options.integral_gap; x /= 4) g.push_back(x);
  g.push_back(in.options.integral_gap);
  return g;
}

}  // namespace

SteinerCounts steiner_counts(const TheoremInput& in) {
  const auto key = [](const Point2& p) {
    return std::pair<double, double>(p.x == 0 ? 0.0 : p.x, p.y == 0 ? 0.0 : p.y);
  };
  struct Hash {
    std::size_t operator()(const std::pair<double, double>& k) const {
      return std::hash<double>()(k.first) * 0x9E3779B97F4A7C15ull ^ std::hash<double>()(k.second);
    }
  };
  std::unordered_set<std::pair<double, double>, Hash> inputs;
  for (const Point2& p : in.input.points) inputs.insert(key(p));
  SteinerCounts c;
  c.vertices = in.mesh.points.size();
  for (Index v = 0; v < in.mesh.points.size(); ++v) {
    if (inputs.count(key(in.mesh.points[v])) > 0) ++c.input;
    else if (v < in.on_segment.size() && in.on_segment[v] != kNoIndex) ++c.midpoints;
    else ++c.circumcenters;
  }
  return c;
}

// Corollary 2.5.7 (1), with ρ and β from whichever of Theorem 3.2.7 (Assumption 3.2.1) and
// Theorem 3.3.8 (Assumption 3.3.3) applies to the input at the run's κ (the smaller bound when
// both do): every Steiner point of the output of the Delaunay Refinement Algorithm counts.
CheckResult corollary_2_5_7(const TheoremInput& in) {
  const char* name = "corollary-2.5.7";
  const char* what = "|P' \\ P| <= 2(2(beta + C1) + 3)^2 / pi * integral over the domain of lfs^-2 (Corollary 2.5.7 (1))";
  Json details{{"theorem", "Corollary 2.5.7 (1)"}};
  if (!in.options.kappa_deg) {
    return not_applicable(name, what, details,
                          "the mesh is the output of the Delaunay Refinement Algorithm at a known kappa (give --kappa)");
  }
  if (const std::string b = basic_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  const Json a = input_assumptions(in);
  const double theta = K::rad(a.at("theta_star_deg").get<double>());
  const int degree = a.at("max_degree").at("degree").get<int>();
  const double kappa = K::rad(*in.options.kappa_deg);
  std::optional<double> factor;
  Json routes = Json::array();
  const auto route = [&](const char* theorem, const char* assumption, double rho, double beta) {
    const bool holds = assumption_holds(a, assumption);
    const std::optional<double> f = holds ? K::cardinality_2_5_7(beta, rho, kappa) : std::nullopt;
    routes.push_back(Json{{"theorem", theorem},
                          {"assumption", assumption},
                          {"assumption_holds", holds},
                          {"rho", rho},
                          {"beta", beta},
                          // arcsin(1/(2 rho sqrt 2)) is undefined for rho < 1/(2 sqrt 2): no bound on kappa
                          {"kappa_max_deg", std::isfinite(K::kappa_max_generic(rho))
                                                ? Json(K::deg(K::kappa_max_generic(rho)))
                                                : Json(nullptr)},
                          {"factor", f ? Json(*f) : Json(nullptr)}});
    if (f && (!factor || *f < *factor)) factor = f;
  };
  const double rho_c = K::rho_cosines(theta, std::max(1, degree));
  route("Theorem 3.2.7", "Assumption 3.2.1", rho_c, 3 + 2 * rho_c);
  route("Theorem 3.3.8", "Assumption 3.3.3", K::rho_lengths(theta), K::beta_lengths(theta));
  details["routes"] = routes;
  details["kappa_deg"] = *in.options.kappa_deg;
  details["theta_star_deg"] = K::deg(theta);
  if (!factor) {
    return not_applicable(name, what, details,
                          "Assumption 3.2.1 or 3.3.3 with kappa < arcsin(1/(2 rho sqrt 2)) (the Encroachment Sequence "
                          "Bound Hypothesis through Theorem 3.2.7 or 3.3.8)");
  }
  const SteinerCounts c = steiner_counts(in);
  const double steiner = static_cast<double>(c.midpoints + c.circumcenters);
  const CertifiedIntegral& area = in.integrals.area_until(
      [&](const CertifiedIntegral& i) { return std::string_view(decide_at_most(steiner, *factor, i)) != "undecided"; });
  const char* v = decide_at_most(steiner, *factor, area);
  details["applicable"] = true;
  details["items"] = c.vertices;
  details["steiner_points"] = c.midpoints + c.circumcenters;
  details["factor"] = *factor;
  details["integral_lfs_inverse_squared"] = integral_json(area);
  details["bound"] = Json{{"lower", *factor * area.lower}, {"upper", *factor * area.upper}};
  details["verdict"] = v;
  CheckResult r;
  r.name = name;
  r.what = what;
  r.worst = Json{{"count_over_bound", area.lower > 0 ? steiner / (*factor * area.lower) : 0.0}};
  r.details = details;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%zu Steiner points <= %.4g x [%.4g, %.4g] (count / bound <= %.3g)",
                c.midpoints + c.circumcenters, *factor, area.lower, area.upper,
                area.lower > 0 ? steiner / (*factor * area.lower) : 0.0);
  finish(r, {v}, buf);
  return r;
}

// Corollary 5.6.1 (7) and (8) on an adaptive run's output (Assumption 5.4.1, κ̂ <= arcsin 2^(-7/6)).
CheckResult corollary_5_6_1_counts(const TheoremInput& in) {
  const char* name = "corollary-5.6.1-counts";
  const char* what = "|P_m| <= 1.02(mu+1) * integral over S of 1/lfs (7) and |P_t| <= (2mu+3)^2/pi * integral over "
                     "the domain of lfs^-2 (8) (Corollary 5.6.1)";
  Json details{{"theorem", "Corollary 5.6.1 (7), (8)"}};
  if (!in.options.kappa_hat_deg) {
    return not_applicable(name, what, details,
                          "the mesh is the output of an adaptive run with a known kappa-hat (give --kappa-hat)");
  }
  if (const std::string b = basic_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  const Json a = input_assumptions(in);
  const double theta = K::rad(a.at("theta_star_deg").get<double>());
  const double kappa_hat = K::rad(*in.options.kappa_hat_deg);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  details["theta_star_deg"] = K::deg(theta);
  if (!assumption_holds(a, "Assumption 5.4.1")) return not_applicable(name, what, details, "Assumption 5.4.1");
  if (!(kappa_hat <= std::asin(std::pow(2.0, -7.0 / 6)))) {
    return not_applicable(name, what, details, "kappa-hat <= arcsin 2^(-7/6) (about 26.45 degrees)");
  }
  const std::optional<double> mu = K::mu_5_4_3(std::min(theta, K::kPi / 3), kappa_hat);
  if (!mu) return not_applicable(name, what, details, "mu of Lemma 5.4.3 finite (kappa-hat < 30 degrees)");
  const double fm = K::midpoint_packing_5_6_1(*mu), ft = K::circumcenter_packing_5_6_1(*mu);
  const SteinerCounts c = steiner_counts(in);
  const CertifiedIntegral* sp = nullptr;
  const CertifiedIntegral* ap = nullptr;
  const char* vm = "undecided";
  const char* vt = "undecided";
  for (double g : gap_ladder(in)) {
    sp = &in.integrals.segments(g).total;
    vm = decide_at_most(static_cast<double>(c.midpoints), fm, *sp);
    if (std::string_view(vm) != "undecided" || !sp->converged()) break;
  }
  ap = &in.integrals.area_until([&](const CertifiedIntegral& i) {
    return std::string_view(decide_at_most(static_cast<double>(c.circumcenters), ft, i)) != "undecided";
  });
  vt = decide_at_most(static_cast<double>(c.circumcenters), ft, *ap);
  const CertifiedIntegral& seg = *sp;
  const CertifiedIntegral& area = *ap;
  details["applicable"] = true;
  details["items"] = c.vertices;
  details["mu"] = *mu;
  details["midpoints"] = Json{{"count", c.midpoints},
                              {"factor", fm},
                              {"integral_lfs_inverse_along_segments", integral_json(seg)},
                              {"verdict", vm}};
  details["circumcenters"] = Json{{"count", c.circumcenters},
                                  {"factor", ft},
                                  {"integral_lfs_inverse_squared", integral_json(area)},
                                  {"verdict", vt}};
  CheckResult r;
  r.name = name;
  r.what = what;
  const double qm = seg.lower > 0 ? c.midpoints / (fm * seg.lower) : 0.0;
  const double qt = area.lower > 0 ? c.circumcenters / (ft * area.lower) : 0.0;
  r.worst = Json{{"midpoints_over_bound", qm}, {"circumcenters_over_bound", qt}};
  r.details = details;
  char buf[240];
  std::snprintf(buf, sizeof buf, "midpoints %zu / bound >= %.4g: %s (<= %.3g); circumcenters %zu / bound >= %.4g: %s "
                "(<= %.3g); mu = %.4g", c.midpoints, fm * seg.lower, vm, qm, c.circumcenters, ft * area.lower, vt, qt, *mu);
  finish(r, {vm, vt}, buf);
  return r;
}

namespace {

// Every corner of every mesh triangle against [lo, hi] degrees, exactly (verify/angle_bound.h),
// with kRoundingSlackDeg of slack for the double value of the transcendental bound itself.
constexpr double kSlackDeg = 1e-9;

struct AngleScan {
  std::size_t corners = 0, below = 0, above = 0, undecided = 0;
  double min_deg = 180, max_deg = 0;
  Json min_witness, max_witness;
};

AngleScan scan_angles(const TheoremInput& in, std::optional<double> lo_deg, std::optional<double> hi_deg) {
  AngleScan s;
  std::optional<AngleBound> lo, hi;
  if (lo_deg) lo.emplace(std::max(0.0, *lo_deg - kSlackDeg));
  if (hi_deg) hi.emplace(std::min(180.0, *hi_deg + kSlackDeg));
  const auto& P = in.mesh.points;
  Rational dot, la, lb, len2;
  for (std::size_t t = 0; t < in.mesh.triangles.size(); ++t) {
    const auto& tri = in.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Index r = tri.v[k], p = tri.v[(k + 1) % 3], q = tri.v[(k + 2) % 3];
      ++s.corners;
      // The bounds: decided from a rigorous double enclosure of the cosine when it clears the
      // bound (AngleBound::compare_enclosure: the same Order compare() gives), else exactly.
      std::optional<AngleBound::Order> o_lo, o_hi;
      if (lo || hi) {
        double c_lo, c_hi;
        if (rounded::cosine_enclosure(P[r], P[p], P[q], c_lo, c_hi)) {
          if (lo) o_lo = lo->compare_enclosure(c_lo, c_hi);
          if (hi) o_hi = hi->compare_enclosure(c_lo, c_hi);
        }
        if ((lo && !o_lo) || (hi && !o_hi)) {
          exact::dot(P[r], P[p], P[q], dot);
          exact::squared_distance(P[r], P[p], la);
          exact::squared_distance(P[r], P[q], lb);
          len2 = la * lb;
          if (lo && !o_lo) o_lo = lo->compare(dot, len2);
          if (hi && !o_hi) o_hi = hi->compare(dot, len2);
        }
      }
      if (lo) {
        if (*o_lo == AngleBound::Order::Below) ++s.below;
        if (*o_lo == AngleBound::Order::Undecided) ++s.undecided;
      }
      if (hi) {
        if (*o_hi == AngleBound::Order::Above) ++s.above;
        if (*o_hi == AngleBound::Order::Undecided) ++s.undecided;
      }
      // atan2(|approx(cross)|, approx(dot)) bit for bit (verify/rounded.h: the exact values
      // correctly rounded, as exact::approx rounds them).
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

CheckResult angle_check(const TheoremInput& in, const char* name, const char* what, Json details,
                        std::optional<double> lo_deg, double hi_deg) {
  const AngleScan s = scan_angles(in, lo_deg, hi_deg);
  details["applicable"] = true;
  details["items"] = s.corners;
  details["bound"] = Json{{"min_angle_deg", lo_deg ? Json(*lo_deg) : Json(nullptr)}, {"max_angle_deg", hi_deg}};
  details["rounding_slack_deg"] = kSlackDeg;
  details["below_min"] = s.below;
  details["above_max"] = s.above;
  details["undecided"] = s.undecided;
  CheckResult r;
  r.name = name;
  r.what = what;
  r.details = details;
  r.worst = Json{{"min_angle_deg", s.min_deg}, {"max_angle_deg", s.max_deg}};
  r.witness = Json{{"smallest", s.min_witness}, {"largest", s.max_witness}};
  r.passed = s.below == 0 && s.above == 0 && s.undecided == 0;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s; angles in [%.6g, %.6g] degrees against [%s, %.6g] over %zu corners",
                r.passed ? "holds" : "FAILS", s.min_deg, s.max_deg,
                lo_deg ? std::to_string(*lo_deg).c_str() : "-", hi_deg, s.corners);
  r.summary = buf;
  return r;
}

}  // namespace

CheckResult corollary_5_5_4(const TheoremInput& in) {
  const char* name = "corollary-5.5.4";
  const char* what = "no angle above max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)} degrees (Corollary 5.5.4)";
  Json details{{"theorem", "Corollary 5.5.4"}};
  if (!in.options.kappa_hat_deg) {
    return not_applicable(name, what, details,
                          "the mesh is the output of an adaptive run with a known kappa-hat (give --kappa-hat)");
  }
  if (const std::string b = basic_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  return angle_check(in, name, what, details, std::nullopt,
                     K::deg(K::max_output_angle(K::rad(*in.options.kappa_hat_deg))));
}

CheckResult corollary_5_6_1_angles(const TheoremInput& in) {
  const char* name = "corollary-5.6.1-angles";
  const char* what = "every angle in [alpha, max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)}], alpha = "
                     "min{kappa-hat, arctan(sin theta* / (2 - cos theta*))} (Corollary 5.6.1)";
  Json details{{"theorem", "Corollary 5.6.1"}};
  if (!in.options.kappa_hat_deg) {
    return not_applicable(name, what, details,
                          "the mesh is the output of an adaptive run with a known kappa-hat (give --kappa-hat)");
  }
  if (const std::string b = basic_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  const Json a = input_assumptions(in);
  const double theta = K::rad(a.at("theta_star_deg").get<double>());
  const double kappa_hat = K::rad(*in.options.kappa_hat_deg);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  details["theta_star_deg"] = K::deg(theta);
  if (!assumption_holds(a, "Assumption 5.4.1")) return not_applicable(name, what, details, "Assumption 5.4.1");
  if (!(kappa_hat <= std::asin(std::pow(2.0, -7.0 / 6)))) {
    return not_applicable(name, what, details, "kappa-hat <= arcsin 2^(-7/6) (about 26.45 degrees)");
  }
  return angle_check(in, name, what, details, K::deg(K::min_output_angle(std::min(theta, K::kPi / 3), kappa_hat)),
                     K::deg(K::max_output_angle(kappa_hat)));
}

// Mitchell's Theorem 11 as the proof of Corollary 2.5.7 quotes it, on our own output: a
// triangulation of the domain respecting the input with smallest angle α (radians) has
// |P'|(21.5/α + 11.9) >= ∫_Ω lfs⁻². A consistency check of the integral and the mesh.
CheckResult mitchell_11(const TheoremInput& in) {
  const char* name = "mitchell-11";
  const char* what = "|P'| (21.5 / alpha + 11.9) >= integral over the domain of lfs^-2, alpha the mesh's smallest angle "
                     "in radians (Mitchell's Theorem 11, quoted in Corollary 2.5.7's proof)";
  Json details{{"theorem", "Mitchell [31] Theorem 11"}};
  if (const std::string b = basic_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  const AngleScan s = scan_angles(in, std::nullopt, std::nullopt);
  if (s.corners == 0) return not_applicable(name, what, details, "a mesh with at least one triangle");
  // α read in double, then rounded down by a relative 1e-12: a smaller α only raises the
  // left side, so the check never passes on the rounding of α.
  const double alpha = s.min_deg * K::kPi / 180 * (1 - 1e-12);
  const double n = static_cast<double>(in.mesh.points.size());
  const double lhs = outward::down(outward::down(n * outward::down(outward::down(21.5 / alpha) + 11.9)));
  const double rhs = outward::up(n * (21.5 / alpha + 11.9)) * (1 + 1e-12);
  const auto verdict = [&](const CertifiedIntegral& i) {
    return i.upper <= lhs ? "holds" : i.lower > rhs ? "fails" : "undecided";
  };
  const CertifiedIntegral& area =
      in.integrals.area_until([&](const CertifiedIntegral& i) { return std::string_view(verdict(i)) != "undecided"; });
  const char* v = verdict(area);
  details["applicable"] = true;
  details["items"] = in.mesh.points.size();
  details["alpha_deg"] = s.min_deg;
  details["left_side"] = lhs;
  details["integral_lfs_inverse_squared"] = integral_json(area);
  details["verdict"] = v;
  CheckResult r;
  r.name = name;
  r.what = what;
  r.details = details;
  r.worst = Json{{"integral_over_left_side", area.upper / lhs}};
  r.witness = Json{{"smallest_angle", s.min_witness}};
  char buf[200];
  std::snprintf(buf, sizeof buf, "integral <= %.4g against |P'|(21.5/alpha + 11.9) = %.4g (ratio <= %.3g), alpha = %.4g deg",
                area.upper, lhs, area.upper / lhs, s.min_deg);
  finish(r, {v}, buf);
  return r;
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
// only a lower bound, and the check reports "not certified" (and fails: a ζ computed wrong, or
// an engine that inserts far more points than the proof allows, shows there). The per-kind
// ratios |P_m| / L and |P_t| / L stand beside ζ_m and ζ_t (Figures 28 and 37).
namespace {

struct Zetas {
  double zeta = 0, zeta_m = 0, zeta_t = 0, zeta_prime = 0;
};

CheckResult optimality_ratio(const TheoremInput& in, const char* name, const char* what, Json details,
                             double alpha, const Zetas& z) {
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
  CheckResult r;
  r.name = name;
  r.what = what;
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
  r.passed = ok;
  char buf[260];
  std::snprintf(buf, sizeof buf, "|P'| = %zu, every conforming mesh with angles >= %.4g deg has >= %.4g points: "
                "|P'|/|P''| <= %.4g against zeta = %.4g", c.vertices, K::deg(alpha), lower, total, z.zeta);
  r.summary = std::string(ok ? "holds" : "NOT CERTIFIED (|P'| exceeds zeta times the certified lower bound)") + "; " + buf;
  return r;
}

bool one_of(const std::string& s, std::initializer_list<const char*> names) {
  for (const char* x : names) {
    if (s == x) return true;
  }
  return false;
}

}  // namespace

// Corollary 5.7.3 with section 5.8's ζ(θ*): the input fed to a γ-augmenter (γ >= 3), its output
// to the Adaptive Delaunay Refinement Algorithm at κ̂ <= arcsin 2^(-7/6).
CheckResult corollary_5_7_3_optimality(const TheoremInput& in) {
  const char* name = "corollary-5.7.3-optimality";
  const char* what = "|P'| <= zeta(theta*) |P''| for every mesh P'' conforming to the input with no angle below alpha "
                     "(Corollary 5.7.3, section 5.8's zeta = 1 + zeta_m + zeta_t), certified with lower bounds on |P''|";
  Json details{{"theorem", "Corollary 5.7.3 (section 5.8)"}};
  if (in.options.engine != "adaptive") {
    return not_applicable(name, what, details,
                          "the mesh is the output of the Adaptive Delaunay Refinement Algorithm (engine adaptive; give "
                          "--engine or --run)");
  }
  if (!in.options.kappa_hat_deg) return not_applicable(name, what, details, "a known kappa-hat (give --kappa-hat)");
  const std::string& aug = in.options.augmenter;
  if (in.options.augmented == nullptr || !one_of(aug, {"bra", "bra-all", "fsa", "fsa-all"})) {
    return not_applicable(name, what, details,
                          "the input fed to a gamma-Bounded Reduction or gamma-Feature Size Augmenter first (give "
                          "--augmented and --augmenter)");
  }
  if (const std::string b = basic_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  // γ as Claims 4.1.3 / 4.2.3 give it for the augmenter (theorem-4.1.2 / 4.2.2 check it): both >= 3.
  const double gamma = aug.rfind("bra", 0) == 0 ? 5.0 : (3 + std::sqrt(13.0)) / 2;
  const Json a = input_assumptions(in);
  const double theta = std::min(K::rad(a.at("theta_star_deg").get<double>()), K::kPi / 3);
  const double kappa_hat = K::rad(*in.options.kappa_hat_deg);
  details["augmenter"] = aug;
  details["gamma"] = gamma;
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  details["theta_star_deg"] = a.at("theta_star_deg");
  // The input's shape hypotheses: Assumption 2.2.1 (its convex hull's boundary made of
  // segments, part (d), is the one random polygons break) and Assumption 5.4.1 on the augmented
  // input (equal lengths that the augmenters' rounded points break: README, "Per-event
  // checks"). Where only these fail the ratio is still measured, without a verdict
  // (details.measured_without_hypothesis), so the figures can show how far ζ is from it.
  std::string shape_not_met;
  if (!assumption_holds(a, "Assumption 2.2.1")) shape_not_met = "Assumption 2.2.1";
  if (!assumption_holds(classify_assumptions(*in.options.augmented), "Assumption 5.4.1")) {
    shape_not_met += std::string(shape_not_met.empty() ? "" : "; ") + "the augmented input conforms to Assumption 5.4.1";
  }
  if (!(kappa_hat <= std::asin(std::pow(2.0, -7.0 / 6)))) {
    return not_applicable(name, what, details, "kappa-hat <= arcsin 2^(-7/6) (about 26.45 degrees)");
  }
  const std::optional<double> mu = K::mu_augmented(theta, kappa_hat, gamma);
  const double alpha = K::min_output_angle(theta, kappa_hat);
  if (!mu || !(alpha > 0)) return not_applicable(name, what, details, "mu of Lemma 5.7.1 / 5.7.2 finite and alpha > 0");
  details["mu"] = *mu;
  Zetas z;
  z.zeta_m = K::zeta_m_5_8(*mu, alpha);
  z.zeta_t = K::zeta_t_5_8(*mu, alpha);
  z.zeta = 1 + z.zeta_m + z.zeta_t;
  z.zeta_prime = K::zeta_prime_5_8(*mu, theta, alpha);
  CheckResult r = optimality_ratio(in, name, what, details, alpha, z);
  if (!shape_not_met.empty()) {
    Json d = r.details;
    Json measured = r.worst;
    measured["verdict_if_it_applied"] = d.at("verdict");
    measured["lower_bound"] = d.at("lower_bounds_on_any_conforming_mesh").at("best");
    d.erase("verdict");
    d["measured_without_hypothesis"] = measured;
    r.worst = Json();
    char buf[120];
    std::snprintf(buf, sizeof buf, " (measured without it: |P'|/|P''| <= %.4g against zeta = %.4g)",
                  measured.at("empirical_constant").get<double>(), z.zeta);
    set_not_applicable(r, d, shape_not_met, shape_not_met + buf);
  }
  return r;
}

// Section 7.4: Ruppert's algorithm (midpoints) on non-acute input at κ = α < arcsin(1/(2√2)).
CheckResult section_7_4_optimality(const TheoremInput& in) {
  const char* name = "section-7.4-optimality";
  const char* what = "|P'| <= zeta(alpha) |P''| for every mesh P'' conforming to the input with no angle below alpha = "
                     "kappa (section 7.4's zeta for Ruppert's algorithm on non-acute input), certified with lower "
                     "bounds on |P''|";
  Json details{{"theorem", "Section 7.4"}};
  if (in.options.engine != "ruppert") {
    return not_applicable(name, what, details,
                          "the mesh is the output of Ruppert's algorithm (engine ruppert; give --engine or --run)");
  }
  if (!in.options.kappa_deg) return not_applicable(name, what, details, "a known kappa (give --kappa)");
  if (in.options.augmented != nullptr) return not_applicable(name, what, details, "the input itself, not augmented");
  if (const std::string b = basic_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  const Json a = input_assumptions(in);
  const double theta_deg = a.at("theta_star_deg").get<double>();
  const double alpha = K::rad(*in.options.kappa_deg);
  details["kappa_deg"] = *in.options.kappa_deg;
  details["theta_star_deg"] = theta_deg;
  if (!(theta_deg >= 90)) return not_applicable(name, what, details, "non-acute input (theta* >= 90 degrees)");
  const std::optional<double> zm = K::zeta_m_ruppert(alpha), zt = K::zeta_t_ruppert(alpha),
                              zp = K::zeta_prime_ruppert(alpha);
  if (!zm || !zt || !zp) {
    return not_applicable(name, what, details, "0 < kappa < arcsin(1/(2 sqrt 2)) (about 20.7 degrees)");
  }
  details["C_S"] = *K::ruppert_cs(alpha);
  details["C_T"] = *K::ruppert_ct(alpha);
  Zetas z;
  z.zeta_m = *zm;
  z.zeta_t = *zt;
  z.zeta = 1 + *zm + *zt;
  z.zeta_prime = *zp;
  return optimality_ratio(in, name, what, details, alpha, z);
}

}  // namespace drlab::verify
