#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

CheckResult corollary_5_5_4(const TheoremInput& in, Check& check) {
  check.details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  return angle_check(in, check, std::nullopt,
                     K::deg(K::max_output_angle(K::rad(*in.options.kappa_hat_deg))));
}

}  // namespace drlab::verify
