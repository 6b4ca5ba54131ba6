#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

// Section 7.4: Ruppert's algorithm (midpoints) on non-acute input at κ = α < arcsin(1/(2√2)).
CheckResult section_7_4_optimality(const TheoremInput& in, Check& check) {
  const Json a = input_assumptions(in);
  const double alpha = K::rad(*in.options.kappa_deg);
  check.details["kappa_deg"] = *in.options.kappa_deg;
  check.details["theta_star_deg"] = a.at("theta_star_deg");  // a reading (null: no two segments meet)
  // Decided exactly (verify/hypotheses/assumptions.cpp: the smallest angle's dot product <= 0),
  // not from the reading in degrees.
  if (!a.at("theta_star_non_acute").get<bool>()) return not_applicable(check, "non-acute input (theta* >= 90 degrees)");
  // 0 < kappa < arcsin(1/(2 sqrt 2)), decided exactly (cosines bracketed with directed rounding
  // until they separate), not by the sign of the double 1 - 2 sqrt 2 sin kappa.
  const char* kappa_range = "0 < kappa < arcsin(1/(2 sqrt 2)) (about 20.7 degrees)";
  const double kappa_deg = *in.options.kappa_deg;
  if (!(kappa_deg > 0) || !(kappa_deg <= 180)) return not_applicable(check, kappa_range);
  const AngleBound::Order below = compare_bounds(AngleBound(kappa_deg), ruppert_kappa_limit_bound());
  const auto undecided = [&check](const char* why) {
    CheckResult r = check.result();
    r.details = check.details;
    r.summary = std::string("undecided: ") + why;
    set_decided(r, 0, 1);
    return r;
  };
  if (below == AngleBound::Order::Undecided) {
    return undecided("kappa against arcsin(1/(2 sqrt 2)) not separated at 16384 bits");
  }
  if (below != AngleBound::Order::Below) return not_applicable(check, kappa_range);
  const std::optional<double> zm = K::zeta_m_ruppert(alpha), zt = K::zeta_t_ruppert(alpha),
                              zp = K::zeta_prime_ruppert(alpha);
  if (!zm || !zt || !zp) {
    // Below the limit exactly, but the double constants' denominator 1 - 2 sqrt 2 sin kappa
    // rounds to <= 0: kappa within ~1e-16 of the limit, where zeta is beyond double range.
    return undecided("kappa is below arcsin(1/(2 sqrt 2)) but too near it for zeta in double");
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
