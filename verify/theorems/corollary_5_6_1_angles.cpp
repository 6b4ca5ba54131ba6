#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

CheckResult corollary_5_6_1_angles(const TheoremInput& in) {
  const char* name = "corollary-5.6.1-angles";
  const char* what = "every angle in [alpha, max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)}], alpha = "
                     "min{kappa-hat, arctan(sin theta* / (2 - cos theta*))} (Corollary 5.6.1)";
  Json details{{"theorem", "Corollary 5.6.1"}};
  if (auto na = gate(name, in, details)) return *na;  // the registry row's hypotheses (verify/registry.cpp)
  double theta = 0, kappa_hat = 0;
  if (auto na = corollary_5_6_1_unmet(in, name, what, details, theta, kappa_hat)) return *na;
  return angle_check(in, name, what, details, K::deg(K::min_output_angle(std::min(theta, K::kPi / 3), kappa_hat)),
                     K::deg(K::max_output_angle(kappa_hat)));
}

}  // namespace drlab::verify
