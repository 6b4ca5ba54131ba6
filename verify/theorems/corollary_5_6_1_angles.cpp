#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

// The angle bounds of Corollary 5.6.1, stated alike by Corollaries 5.7.3, 6.1.6 and 6.2.4 (the
// row's gate has chosen which one the run is under: details.corollary).
CheckResult corollary_5_6_1_angles(const TheoremInput& in, Check& check) {
  corollary_5_6_1_angles_of(in, check.details);
  const AlphaBound alpha = alpha_bound(in, *in.options.kappa_hat_deg);
  return angle_check(in, check, &alpha, largest_angle_bound_at(*in.options.kappa_hat_deg));
}

}  // namespace drlab::verify
