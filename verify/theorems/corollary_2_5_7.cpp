#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

// Corollary 2.5.7 (1), with ρ and β from whichever of Theorem 3.2.7 (Assumption 3.2.1) and
// Theorem 3.3.8 (Assumption 3.3.3) applies to the input at the run's κ (the smaller bound when
// both do): every Steiner point of the output of the Delaunay Refinement Algorithm counts.
CheckResult corollary_2_5_7(const TheoremInput& in, Check& check) {
  const Json a = input_assumptions(in);
  const double theta = K::rad(a.at("theta_star_deg").get<double>());
  const int degree = a.at("max_degree").at("degree").get<int>();
  const double kappa = K::rad(*in.options.kappa_deg);
  // The factor is decided against its enclosure (verify/hypotheses/constants_enclosed.h), and
  // kappa < arcsin(1/(2 rho sqrt 2)) on the enclosure of C2's denominator, as lemma-2.5.4 does.
  namespace E = K::enclosed;
  const outward::Interval theta_e = E::theta_star_from_degrees(a.at("theta_star_deg").get<double>());
  const outward::Interval kappa_e = E::from_degrees(*in.options.kappa_deg);
  std::optional<double> factor;
  std::optional<outward::Interval> factor_e;
  bool limit_undecided = false;
  Json routes = Json::array();
  const auto route = [&](const char* theorem, const char* assumption, double rho, double beta, outward::Interval rho_e,
                         outward::Interval beta_e) {
    const bool holds = assumption_holds(a, assumption);
    const outward::Interval den = E::c2_denominator(rho_e, kappa_e);
    const bool below_limit = den.lo > 0, above_limit = den.hi <= 0;
    limit_undecided = limit_undecided || (holds && !below_limit && !above_limit);
    const std::optional<double> f0 = holds && below_limit ? K::cardinality_2_5_7(beta, rho, kappa) : std::nullopt;
    const outward::Interval fe = E::cardinality_2_5_7(beta_e, rho_e, kappa_e);
    const std::optional<double> f = holds && below_limit ? std::optional<double>(f0.value_or(0.5 * (fe.lo + fe.hi))) : std::nullopt;
    if (f) factor_e = factor_e ? E::min(*factor_e, fe) : fe;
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
  const outward::Interval rho_ce = E::rho_cosines(theta_e, std::max(1, degree));
  route("Theorem 3.2.7", "Assumption 3.2.1", rho_c, 3 + 2 * rho_c, rho_ce, outward::point(3) + outward::point(2) * rho_ce);
  route("Theorem 3.3.8", "Assumption 3.3.3", K::rho_lengths(theta), K::beta_lengths(theta), E::rho_lengths(theta_e),
        E::beta_lengths(theta_e));
  check.details["routes"] = routes;
  check.details["kappa_deg"] = *in.options.kappa_deg;
  check.details["theta_star_deg"] = K::deg(theta);
  if (!factor && limit_undecided) {
    return undecided_hypothesis(check, "kappa < arcsin(1/(2 rho sqrt 2)) (the Encroachment Sequence Bound Hypothesis)");
  }
  if (!factor) {
    return not_applicable(check,
                          "Assumption 3.2.1 or 3.3.3 with kappa < arcsin(1/(2 rho sqrt 2)) (the Encroachment Sequence "
                          "Bound Hypothesis through Theorem 3.2.7 or 3.3.8)");
  }
  const SteinerCounts c = steiner_counts(in);
  const double steiner = static_cast<double>(c.midpoints + c.circumcenters);
  const CertifiedIntegral& area = in.integrals.area_until(
      [&](const CertifiedIntegral& i) { return std::string_view(decide_at_most(steiner, *factor_e, i)) != "undecided"; });
  // A route whose hypothesis is within rounding of its limit: the count can still FAIL the
  // decided routes' bound, never hold for the undecided one.
  const char* v = decide_at_most(steiner, *factor_e, area);
  if (limit_undecided && std::string_view(v) == "holds") v = "undecided";
  check.details["applicable"] = true;
  check.details["items"] = c.vertices;
  check.details["steiner_points"] = c.midpoints + c.circumcenters;
  check.details["factor"] = *factor;
  check.details["factor_enclosure"] = {factor_e->lo, factor_e->hi};
  check.details["integral_lfs_inverse_squared"] = integral_json(area);
  check.details["bound"] = Json{{"lower", *factor * area.lower}, {"upper", *factor * area.upper}};
  check.details["verdict"] = v;
  CheckResult r = check.result();
  r.worst = Json{{"count_over_bound", area.lower > 0 ? steiner / (*factor * area.lower) : 0.0}};
  r.details = check.details;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%zu Steiner points <= %.4g x [%.4g, %.4g] (count / bound <= %.3g)",
                c.midpoints + c.circumcenters, *factor, area.lower, area.upper,
                area.lower > 0 ? steiner / (*factor * area.lower) : 0.0);
  finish(r, check, {v}, buf);
  return r;
}

}  // namespace drlab::verify
