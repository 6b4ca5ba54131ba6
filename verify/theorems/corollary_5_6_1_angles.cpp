#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

CheckResult corollary_5_6_1_angles(const TheoremInput& in) {
  const char* name = "corollary-5.6.1-angles";
  const char* what = "every angle in [alpha, max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)}], alpha = "
                     "min{kappa-hat, arctan(sin theta* / (2 - cos theta*))} (Corollary 5.6.1)";
  Json details{{"theorem", "Corollary 5.6.1"}};
  if (auto na = gate(name, in, details)) return *na;  // the registry row's hypotheses (verify/registry.cpp)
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

}  // namespace drlab::verify
