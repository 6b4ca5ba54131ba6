#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

CheckResult corollary_5_5_4(const TheoremInput& in) {
  const char* name = "corollary-5.5.4";
  const char* what = "no angle above max{180 - 2 kappa-hat, 180 - 2 arcsin((sqrt 3 - 1)/2)} degrees (Corollary 5.5.4)";
  Json details{{"theorem", "Corollary 5.5.4"}};
  if (auto na = gate(name, in, details)) return *na;  // the registry row's hypotheses (verify/registry.cpp)
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  return angle_check(in, name, what, details, std::nullopt,
                     K::deg(K::max_output_angle(K::rad(*in.options.kappa_hat_deg))));
}

}  // namespace drlab::verify
