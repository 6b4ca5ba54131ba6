// The thesis's constants that the per-event grading checks compare against, enclosed: each an
// outward-rounded interval that contains the constant of the true θ* and κ (κ̂), where
// verify/hypotheses/constants.h gives the same formula's plain double. A check decides an
// event "holds" against the lower end and "FAILS" against the upper end, and between the two
// says undecided (verify/events/support.h, Case): a verdict never rests on where libm's
// rounding put a constant (issue 22: no slack; decide exactly or say undecided).
//
// How. The arithmetic is verify/lfs/outward.h's (each operation rounded to nearest, then one
// ulp outward). The elementary functions are glibc's, whose manual documents at most 1 ulp of
// error for sin, cos and sqrt on x86_64 (sqrt is correctly rounded): each result is widened by
// two ulps each way, as verify/events/support.cpp's sin_enclosure and the integrals' log1p do,
// and taken on an interval's ends where the function is monotone there (sin on each half of [0, π], cos on
// [0, π]: the ranges the formulas use). Angles come in degrees, as the options and the input's
// assumptions state them:
//  * κ, κ̂ as the user gave them (a double, exact): κ = deg × π / 180 with π enclosed;
//  * θ* from the assumptions' `theta_star_deg`: the exact dot and cross of the smallest input
//    angle (verify/hypotheses/assumptions.cpp) each rounded to double, their long-double atan2
//    in degrees, rounded to double. The two roundings move the angle by at most 2^-53 |sin 2θ|
//    rad (2^-52 relative), the last by half an ulp: within 2.5 ulps of the exact degrees (4.5
//    were a conversion to truncate); enclosed as ±8 ulps of it before the conversion.
// A denominator whose enclosure reaches 0 (κ within rounding of the limit where the thesis's
// bound becomes infinite) gives an unbounded interval: the caller says undecided there.
// constants_enclosed.cpp; tests/verify/test_constants.cpp compares every enclosure with the
// double and with MPFR at 256 bits.
#pragma once

#include "verify/lfs/outward.h"

namespace drlab::verify::constants::enclosed {

using outward::Interval;

// [lo, hi] contains every value of the interval argument's image (monotone functions).
Interval pi();
Interval from_degrees(double deg);           // deg exact
Interval theta_star_from_degrees(double deg);  // the assumptions' reading, within an ulp
Interval sin(Interval x);                      // x within [0, π]
Interval cos(Interval x);                      // x within [0, π]
Interval min(Interval a, Interval b);
Interval max(Interval a, Interval b);
// a / b for b > 0; [-inf, inf] when b's enclosure reaches 0 or below.
Interval divide(Interval a, Interval b);
[[nodiscard]] inline bool bounded(Interval x) { return x.lo > -outward::kInf && x.hi < outward::kInf; }

// The formulas of constants.h, same names, same places in the thesis.
Interval rho_cosines(Interval theta_star, int degree);  // (2 cos(θ* ∧ π/3))^(d−1)
Interval rho_lengths(Interval theta_star);              // 1/(2 sin((θ* ∧ π/3)/2))
Interval beta_lengths(Interval theta_star);             // 1 + ρ(1 + 4/sin(θ* ∧ π/3))
Interval c2_generic(Interval beta, Interval rho, Interval kappa);  // (1 + 2(β+ρ) sin κ)/(1 − 2ρ√2 sin κ)
// 1 − 2ρ√2 sin κ: positive exactly when κ < arcsin(1/(2ρ√2)), Lemma 2.5.4's hypothesis.
Interval c2_denominator(Interval rho, Interval kappa);
Interval c1_generic(Interval beta, Interval rho, Interval kappa);  // ρ(1 + √2 C₂)
Interval eta(Interval kappa_hat);                                 // 1 + √2/(1 − 2 sin κ̂)
Interval mu_5_4_3(Interval theta_star, Interval kappa_hat);       // 4η(1 + 1/sin θ*)
Interval mu_augmented(Interval theta_star, Interval kappa_hat, Interval gamma);  // (2γ+1)(η + 3η/sin θ*)
Interval c_5_4_4(Interval kappa_hat, Interval mu);  // max{1/(1 − 2 sin κ̂), 1 + 2 sin κ̂ (1 + μ)}
Interval c_6_2_3(Interval kappa_hat, Interval mu);  // 1 + 2 sin κ̂ (1 + μ), as Theorem 6.2.3 states it
Interval adjoining_5_4_4(Interval theta_star, Interval mu);  // 1 + μ/(2 sin(θ*/2)), Theorem 5.4.4's first case
// The count checks' factors: Corollary 2.5.7 (1) 2(2(β + C₁) + 3)²/π, Corollary 5.6.1 (7) 1.02(μ + 1)
// and (8) (2μ + 3)²/π.
Interval cardinality_2_5_7(Interval beta, Interval rho, Interval kappa);
Interval midpoint_packing_5_6_1(Interval mu);
Interval circumcenter_packing_5_6_1(Interval mu);

}  // namespace drlab::verify::constants::enclosed
