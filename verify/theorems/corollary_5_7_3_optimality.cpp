#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

// Corollary 5.7.3 with section 5.8's ζ(θ*): the input fed to a γ-augmenter (γ >= 3), its output
// to the Adaptive Delaunay Refinement Algorithm at κ̂ <= arcsin 2^(-7/6).
CheckResult corollary_5_7_3_optimality(const TheoremInput& in, Check& check) {
  const std::string& aug = in.options.augmenter;
  // γ of the augmenter (theorem-4.1.2 / 4.2.2 check it): 5 for Algorithms 1-2 (§4.1), and for
  // Algorithms 3-4 (5 + √13)/2, not Claim 4.2.3's (3 + √13)/2, which is false
  // (verify/hypotheses/constants.h gives the derivation); both >= 3.
  const double gamma = aug.rfind("bra", 0) == 0 ? 5.0 : K::gamma_algorithms_3_4();
  const Json a = input_assumptions(in);
  const double theta = std::min(K::rad(a.at("theta_star_deg").get<double>()), K::kPi / 3);
  const double kappa_hat = K::rad(*in.options.kappa_hat_deg);
  check.details["augmenter"] = aug;
  check.details["gamma"] = gamma;
  check.details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  check.details["theta_star_deg"] = a.at("theta_star_deg");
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
  // kappa-hat <= arcsin 2^(-7/6) is the row's hypothesis, decided exactly before the check.
  const std::optional<double> mu = K::mu_augmented(theta, kappa_hat, gamma);
  const double alpha = K::min_output_angle(theta, kappa_hat);
  if (!mu || !(alpha > 0)) return not_applicable(check, "mu of Lemma 5.7.1 / 5.7.2 finite and alpha > 0");
  check.details["mu"] = *mu;
  Zetas z;
  z.zeta_m = K::zeta_m_5_8(*mu, alpha);
  z.zeta_t = K::zeta_t_5_8(*mu, alpha);
  z.zeta = 1 + z.zeta_m + z.zeta_t;
  z.zeta_prime = K::zeta_prime_5_8(*mu, theta, alpha);
  CheckResult r = optimality_ratio(in, check, alpha, z);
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
    r.verdict = Verdict::Measured;  // the ratio, without the input's shape hypotheses
  }
  return r;
}

}  // namespace drlab::verify
