#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

CheckResult corollary_5_5_4(const TheoremInput& in, Check& check) {
  check.details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  return angle_check(in, check, nullptr, largest_angle_bound_at(*in.options.kappa_hat_deg));
}

}  // namespace drlab::verify
