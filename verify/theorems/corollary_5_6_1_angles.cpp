#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

CheckResult corollary_5_6_1_angles(const TheoremInput& in, Check& check) {
  double theta = 0, kappa_hat = 0;
  if (auto na = corollary_5_6_1_unmet(in, check, theta, kappa_hat)) return *na;
  return angle_check(in, check, K::deg(K::min_output_angle(std::min(theta, K::kPi / 3), kappa_hat)),
                     K::deg(K::max_output_angle(kappa_hat)));
}

}  // namespace drlab::verify
