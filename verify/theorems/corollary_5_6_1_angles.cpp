#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

CheckResult corollary_5_6_1_angles(const TheoremInput& in, Check& check) {
  const RunAngles k = corollary_5_6_1_angles_of(in, check.details);
  return angle_check(in, check, K::deg(K::min_output_angle(std::min(k.theta, K::kPi / 3), k.kappa_hat)),
                     K::deg(K::max_output_angle(k.kappa_hat)));
}

}  // namespace drlab::verify
