#include "verify/theorems_counts.h"

#include <cmath>
#include <cstdio>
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

}  // namespace drlab::verify
