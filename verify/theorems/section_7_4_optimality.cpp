#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

// Section 7.4: Ruppert's algorithm (midpoints) on non-acute input at κ = α < arcsin(1/(2√2)).
CheckResult section_7_4_optimality(const TheoremInput& in, Check& check) {
  const Json a = input_assumptions(in);
  const double theta_deg = a.at("theta_star_deg").get<double>();
  const double alpha = K::rad(*in.options.kappa_deg);
  check.details["kappa_deg"] = *in.options.kappa_deg;
  check.details["theta_star_deg"] = theta_deg;
  if (!(theta_deg >= 90)) return not_applicable(check, "non-acute input (theta* >= 90 degrees)");
  const std::optional<double> zm = K::zeta_m_ruppert(alpha), zt = K::zeta_t_ruppert(alpha),
                              zp = K::zeta_prime_ruppert(alpha);
  if (!zm || !zt || !zp) {
    return not_applicable(check, "0 < kappa < arcsin(1/(2 sqrt 2)) (about 20.7 degrees)");
  }
  check.details["C_S"] = *K::ruppert_cs(alpha);
  check.details["C_T"] = *K::ruppert_ct(alpha);
  Zetas z;
  z.zeta_m = *zm;
  z.zeta_t = *zt;
  z.zeta = 1 + *zm + *zt;
  z.zeta_prime = *zp;
  return optimality_ratio(in, check, alpha, z);
}

}  // namespace drlab::verify
