// verify/constants against every value S. Pav's thesis states in its text
// (/work/shared/thesis/delaunay-refinement-algorithms.md; "l. N" is the line there). Each
// tolerance is half a unit in the last digit the thesis prints. Where a stated value does
// not come out of the formula, the test asserts what the formula gives and says so (README,
// "Constants", Findings). Also: the boxed constraints of the grading proofs hold for the
// constants the thesis chooses, the output angles agree with engine/core/guarantees.h (a
// second opinion), and the JSON never carries a NaN or a null without a reason.
#include "verify/hypotheses/constants.h"

#include <gtest/gtest.h>

#include <mpfr.h>

#include <cmath>
#include <set>

#include "engine/core/guarantees.h"
#include "verify/events/support.h"
#include "verify/hypotheses/constants_enclosed.h"
#include "verify/lfs/lfs.h"

namespace c = drlab::verify::constants;
using c::deg;
using c::kPi;
using c::rad;

namespace {
const double kSqrt2 = std::sqrt(2.0);
const double kKhatMax = std::asin(std::pow(2.0, -7.0 / 6.0));

double value(const std::vector<c::Constant>& cs, const std::string& name) {
  const auto& k = c::find(cs, name);
  EXPECT_TRUE(k.value.has_value()) << name << ": " << k.why_not;
  return k.value.value_or(std::nan(""));
}
std::vector<c::Constant> at(double theta_deg, double kappa_deg) {
  c::Params p;
  p.theta_star_deg = theta_deg;
  p.kappa_deg = kappa_deg;
  return c::all_constants(p);
}
}  // namespace

// l. 143 (§1.3) and l. 1485 (§5.5): "arcsin 2^{-7/6} ≈ 26.45°".
TEST(Constants, KappaHatMaxIs26_45) {
  const auto cs = at(30, 20);
  EXPECT_NEAR(value(cs, "kappa_hat_max"), 26.45, 0.005);
  // l. 1138 (Lemma 5.3.2's remark): the proof "only requires that (2 sin κ̂)³ ≤ 1/√2" — the
  // κ̂ solving it by bisection is the same number.
  EXPECT_NEAR(value(cs, "kappa_hat_max_solved"), value(cs, "kappa_hat_max"), 1e-9);
}

// l. 1485 (before Corollary 5.5.4) and l. 1523: "π − 2 arcsin((√3 − 1)/2) ≈ 137.1°".
TEST(Constants, MaxOutputAngleIs137_1) {
  const auto cs = at(15.02, 26.45);
  EXPECT_NEAR(value(cs, "max_output_angle_bound"), 137.1, 0.05);
  EXPECT_NEAR(value(cs, "max_output_angle"), 137.1, 0.05);  // κ̂ = 26.45° is above the crossover
}

// l. 1523 (Corollary 5.5.4's proof): the two bounds "cross when κ = arcsin((√3 − 1)/2)", "≈ 21.47°".
TEST(Constants, MaxAngleCrossoverIs21_47AndSolvesTheEquation) {
  const auto cs = at(30, 10);
  EXPECT_NEAR(value(cs, "max_angle_crossover"), 21.47, 0.005);
  EXPECT_NEAR(value(cs, "max_angle_crossover_solved"), value(cs, "max_angle_crossover"), 1e-9);
}

// l. 143 (§1.3) and l. 1077–1079 (§5.2): the adaptive variant is unnecessary when θ* is
// "greater than about 36.53°" (there arctan(sin θ*/(2 − cos θ*)) = κ̂ = 26.45°).
TEST(Constants, AdaptiveThresholdIs36_53) {
  const auto cs = at(30, deg(kKhatMax));
  EXPECT_NEAR(value(cs, "theta_star_adaptive_unnecessary"), 36.53, 0.005);
  // At θ* = 36.53° Lemma 5.5.3's bound is κ̂ to the printed digits.
  EXPECT_NEAR(deg(c::lemma_553(rad(36.53))), 26.45, 0.005);
}

// l. 274 (§2.4) and l. 665: "κ ... no greater than arcsin(1/√73) ≈ 6.72°" for Figure 7.
TEST(Constants, Figure7KappaIs6_72) { EXPECT_NEAR(value(at(45, 5), "kappa_figure7"), 6.72, 0.005); }

// l. 665 (after Theorem 3.2.7): "ρ ≤ 8, by the conditions on θ* and d", and then κ must be
// below "arcsin(1/(16√2)) ≈ 2.53°".
TEST(Constants, CosinesRhoAtMost8AndKappa2_53) {
  const auto cs = at(45, 1);
  EXPECT_NEAR(value(cs, "rho_cosines_max"), 8.0, 1e-12);
  EXPECT_NEAR(value(cs, "kappa_max_cosines_worst"), 2.53, 0.005);
  EXPECT_NEAR(value(cs, "rho_cosines"), 8.0, 1e-12);  // θ* = π/4, default d = 7
  EXPECT_NEAR(value(cs, "kappa_max_cosines"), 2.53, 0.005);
  // Every θ* in [π/4, π/3] and d ≤ min{7, ⌊2π/θ*⌋} (Assumption 3.2.1) gives ρ ≤ 8.
  double worst = 0;
  for (int i = 0; i <= 150; ++i) {
    const double t = rad(45.0 + 15.0 * i / 150);
    const int dmax = std::min(7, static_cast<int>(std::floor(2 * kPi / t)));
    for (int d = 1; d <= dmax; ++d) worst = std::max(worst, c::rho_cosines(t, d));
  }
  EXPECT_LE(worst, 8.0 + 1e-12);
  EXPECT_GE(worst, 8.0 - 1e-12);
}

// l. 93 and §1.1: Ruppert's bound arcsin(1/(2√2)) ≈ 20.7°.
TEST(Constants, RuppertKappaIs20_7) { EXPECT_NEAR(value(at(60, 10), "kappa_max_ruppert"), 20.7, 0.05); }

// l. 795 (after Theorem 3.3.8): κ < arcsin(1/(2ρ√2)) is "κ < arcsin[sin(θ*/2)/√2]", the
// Terminator's bound.
TEST(Constants, LengthsThresholdIsTheTerminatorBound) {
  for (double td : {1.0, 5.0, 15.02, 30.0, 45.0, 60.0}) {
    const auto cs = at(td, 1);
    EXPECT_NEAR(value(cs, "kappa_max_lengths"), deg(std::asin(std::sin(rad(td) / 2) / kSqrt2)), 1e-9) << td;
  }
}

// Definition 2.5.3 needs rho >= 1: above pi/3 both formulas are read at theta* = pi/3, where
// each is 1 (not the negative (2 cos 140.5 deg)^2-ish values an obtuse theta* would give).
TEST(Constants, RhoIsReadAtThetaStarAtMostPiOver3) {
  for (double td : {60.0, 75.0, 90.0, 140.5, 179.0}) {
    for (int d = 1; d <= 7; ++d) EXPECT_NEAR(c::rho_cosines(rad(td), d), 1.0, 1e-12) << td << " " << d;
    EXPECT_NEAR(c::rho_lengths(rad(td)), 1.0, 1e-12) << td;
  }
  EXPECT_GT(c::rho_lengths(rad(50)), 1.0);
  EXPECT_NEAR(c::rho_cosines(rad(50), 3), std::pow(2 * std::cos(rad(50)), 2), 1e-12);
}

// l. 434 (Corollary 2.5.7's proof): "β + C₁ ≤ (β + ρ(1 + √2))/(1 − 2ρ√2 sin κ)" (it is an
// equality for the C₁, C₂ of Lemma 2.5.4) and l. 372/418: max{β + C₁, 1 + √2 C₂, C₂} = β + C₁.
TEST(Constants, Corollary257Algebra) {
  for (double td : {45.0, 50.0, 60.0, 10.0, 30.0}) {
    for (double kd : {0.5, 1.0, 2.0, 2.5}) {
      const double t = rad(td), k = rad(kd);
      for (int which = 0; which < 2; ++which) {
        const double rho = which == 0 ? c::rho_cosines(t, 7) : c::rho_lengths(t);
        const double beta = which == 0 ? 3 + 2 * rho : c::beta_lengths(t);
        auto c1 = c::c1_generic(beta, rho, k);
        auto c2 = c::c2_generic(beta, rho, k);
        if (!c1) {
          EXPECT_GE(k, c::kappa_max_generic(rho));
          continue;
        }
        const double closed = (beta + rho * (1 + kSqrt2)) / (1 - 2 * rho * kSqrt2 * std::sin(k));
        EXPECT_NEAR(beta + *c1, closed, 1e-9 * closed) << td << " " << kd;
        EXPECT_GE(beta + *c1, 1 + kSqrt2 * *c2);
        EXPECT_GE(beta + *c1, *c2);
        // The boxed constraints of Lemma 2.5.4 hold (with equality).
        EXPECT_LE(rho * (1 + kSqrt2 * *c2), *c1 * (1 + 1e-12));
        EXPECT_LE(1 + 2 * (beta + *c1) * std::sin(k), *c2 * (1 + 1e-12));
      }
    }
  }
}

// Lemma 2.5.4: above the threshold the constants are undefined — null with the reason.
TEST(Constants, AboveTheThresholdC2IsNullWithReason) {
  const auto cs = at(45, 5);  // ρ = 8: threshold 2.53°
  const auto& c2 = c::find(cs, "C2_cosines");
  EXPECT_FALSE(c2.value.has_value());
  EXPECT_FALSE(c2.applies);
  EXPECT_NE(c2.why_not.find("arcsin(1/(2 rho sqrt 2))"), std::string::npos) << c2.why_not;
}

// l. 874 (after Theorem 4.1.2): a 5-Bounded Reduction Augmenter gives lfs' ≥ (sin θ*/9) lfs;
// l. 965 (after Theorem 4.2.2): Algorithm 3 gives lfs' ≥ sin θ*/(6 + √13) lfs -- from Claim
// 4.2.3's γ = (3 + √13)/2, which is false: at the corrected γ = (5 + √13)/2
// (verify/hypotheses/constants.h) Theorem 4.2.2 gives sin θ*/(8 + √13), and that is the default.
// Claim 4.2.3's own γ is listed, not applying, with the reason.
TEST(Constants, SigmaOfTheAugmenters) {
  for (double td : {5.0, 15.02, 45.0, 60.0}) {
    const auto cs = at(td, 20);
    EXPECT_NEAR(value(cs, "sigma_bounded_reduction"), std::sin(rad(td)) / 9, 1e-15) << td;
    EXPECT_NEAR(value(cs, "sigma_feature_size"), std::sin(rad(td)) / (8 + std::sqrt(13.0)), 1e-15) << td;
    EXPECT_NEAR(value(cs, "gamma_feature_size_algorithm"), (5 + std::sqrt(13.0)) / 2, 1e-15);
    const auto& claimed = c::find(cs, "gamma_claim_4_2_3");
    EXPECT_NEAR(claimed.value.value(), (3 + std::sqrt(13.0)) / 2, 1e-15);
    EXPECT_FALSE(claimed.applies);
    EXPECT_NE(claimed.why_not.find("Claim 4.2.3 is false"), std::string::npos) << claimed.why_not;
  }
}

// l. 1379 (§5.4): "for κ̂ ≤ arcsin 2^{-7/6}, simple calculation shows that η < 14".
TEST(Constants, EtaBelow14) {
  const auto cs = at(30, 26.45);
  EXPECT_LT(value(cs, "eta_at_kappa_hat_max"), 14.0);
  for (int i = 0; i <= 100; ++i) EXPECT_LT(c::eta(kKhatMax * i / 100).value(), 14.0);
  // and (l. 1379) μ ≤ 56(1 + 1/sin θ*)
  for (double td : {1.0, 15.02, 60.0}) {
    EXPECT_LE(c::mu_5_4_3(rad(td), kKhatMax).value(), 56 * (1 + 1 / std::sin(rad(td))));
  }
}

// l. 1555 (Corollary 5.6.1's proof): "μ ≥ 4(1 + √2)(1 + 2/√3) > 20"; l. 1557:
// "C = 1 + 2 sin κ̂(1 + μ) < 1.9 + 0.9μ < 2.0 + 0.9μ < μ".
TEST(Constants, MuAbove20AndCBelowMu) {
  EXPECT_GT(value(at(30, 20), "mu_lower_bound"), 20.0);
  for (double td = 0.5; td <= 60.0; td += 0.5) {
    for (double kd = 0; kd <= deg(kKhatMax); kd += 1.0) {
      const double mu = c::mu_5_4_3(rad(td), rad(kd)).value();
      EXPECT_GE(mu, 4 * (1 + kSqrt2) * (1 + 2 / std::sqrt(3.0)) - 1e-9);
      const double cc = c::c_5_4_4(rad(kd), mu);
      EXPECT_LT(cc, 1.9 + 0.9 * mu);
      EXPECT_LT(2.0 + 0.9 * mu, mu);
    }
  }
}

// l. 1571 (Corollary 5.6.1 (7)): "using the fact that μ > 20, ... < 1.02(μ + 1)".
TEST(Constants, MidpointPackingBelow1_02) {
  for (double mu = 20; mu < 1e7; mu *= 1.1) {
    EXPECT_LT(c::midpoint_packing_exact(mu), c::midpoint_packing_5_6_1(mu)) << mu;
  }
}

// l. 1330 (Lemma 5.4.3), l. 1377 (Theorem 5.4.4), l. 1658 (Lemma 5.7.1, γ ≥ 2), l. 1674
// (Lemma 5.7.2, γ ≥ 3), Lemma 6.1.4, and l. 2030 (Theorem 6.2.3): "simple analysis shows
// that μ = ... suffices to satisfy the boxed constraints" — checked on a grid.
TEST(Constants, BoxedConstraintsHold) {
  for (double td = 0.5; td <= 60.0; td += 0.5) {
    for (double kd = 0; kd <= deg(kKhatMax); kd += 0.5) {
      const double s = std::sin(rad(td)), k = rad(kd);
      const double e = c::eta(k).value();
      const double mu = c::mu_5_4_3(rad(td), k).value();
      EXPECT_LE(kSqrt2 + 2 * e + 2 * e / s, mu);
      EXPECT_LE(e + 3 * e / s, mu);
      EXPECT_LE(4 * e + 4 * e / s, mu * (1 + 1e-12));
      EXPECT_GE(mu, 1.0);
      // Theorem 5.4.4: the max is its second term; both boxed constraints of Theorem 6.2.3.
      const double cc = c::c_5_4_4(k, mu);
      EXPECT_DOUBLE_EQ(cc, 1 + 2 * std::sin(k) * (1 + mu));
      EXPECT_LE(1 + cc, mu);
      EXPECT_LE(1 + 2 * std::sin(k) * std::max(1 + mu, cc), cc * (1 + 1e-12));
      for (double g : {2.0, 2.5, 3.0, (3 + std::sqrt(13.0)) / 2, (5 + std::sqrt(13.0)) / 2, 5.0, 10.0}) {
        const double m = c::mu_augmented(rad(td), k, g).value();
        // Lemma 5.7.1's four boxed constraints (γ ≥ 2).
        EXPECT_LE((2 * g - 1) / s, m);
        EXPECT_LE(e + (2 * e + (2 * g - 1) * (kSqrt2 + e)) / s, m);
        EXPECT_LE(4 * e + 4 * e / s, m);
        if (g < 3) continue;
        // Lemma 5.7.2's (γ ≥ 3).
        EXPECT_LE((2 * g + 3) / s, m);
        EXPECT_LE(e + (2 * e + (2 * g + 3) * (kSqrt2 + e)) / s, m);
        // Lemma 6.1.4: Lemma 6.1.3's alternatives are within (2γ+3)η/sin θ*, the head
        // (a) of the hybrid sequence, and an off-center point's γ, are within μ.
        EXPECT_LE(e + kSqrt2 * g, (2 * g + 3) * e / s);
        EXPECT_LE(e + (2 * g + 3) * kSqrt2 / s, (2 * g + 3) * e / s);
        EXPECT_LE(e + (2 * e + (2 * g + 3) * e) / s, m);
        EXPECT_LE(g, m);
      }
    }
  }
}

// l. 1758 (Figure 30): Lake Superior, θ* ≈ 15.02°, minimum output angle "14.07° ≈
// arctan[(sin θ*)/(2 − cos θ*)]".
TEST(Constants, LakeSuperiorMinimumAngle14_07) {
  const auto cs = at(15.02, deg(kKhatMax));
  EXPECT_NEAR(value(cs, "lemma_553_angle"), 14.07, 0.005);
  EXPECT_NEAR(value(cs, "min_output_angle"), 14.07, 0.005);
}

// A second opinion on engine/core/guarantees.h: Lemma 5.5.3's and Corollary 5.5.4's angles,
// computed independently here, agree with guaranteed_angles(Adaptive, κ̂, θ*).
TEST(Constants, OutputAnglesAgreeWithGuarantees) {
  for (double td = 0.5; td <= 90.0; td += 0.5) {
    for (double kd = 0.5; kd <= 26.45; kd += 1.0) {
      const auto g = drlab::guaranteed_angles(drlab::AngleGuarantee::Adaptive, kd, td);
      const auto cs = at(td, kd);
      ASSERT_TRUE(g.min_deg && g.max_deg);
      EXPECT_NEAR(value(cs, "min_output_angle"), *g.min_deg, 1e-9) << td << " " << kd;
      EXPECT_NEAR(value(cs, "max_output_angle"), *g.max_deg, 1e-9) << td << " " << kd;
      EXPECT_TRUE(c::find(cs, "min_output_angle").applies);
    }
  }
  // Above 26.45° guarantees.h promises nothing, and the constants say the hypothesis fails.
  EXPECT_FALSE(drlab::guaranteed_angles(drlab::AngleGuarantee::Adaptive, 27, 30).min_deg);
  EXPECT_FALSE(c::find(at(30, 27), "min_output_angle").applies);
  EXPECT_NEAR(drlab::guarantees::adaptive_kappa_max_deg(), value(at(30, 1), "kappa_hat_max"), 1e-12);
  EXPECT_NEAR(drlab::guarantees::max_angle_crossover_deg(), value(at(30, 1), "max_angle_crossover_solved"), 1e-9);
  EXPECT_NEAR(drlab::guarantees::ruppert_kappa_max_deg(), value(at(30, 1), "kappa_max_ruppert"), 1e-12);
}

// l. 105 (§1.1): "for the case where κ = π/9, an optimality constant of 1.1 × 10⁶ can be
// shown" (Ruppert's algorithm with Mitchell's measure: §7.4's ζ′).
TEST(Constants, RuppertZetaPrimeAtPiOver9) {
  const double z = c::zeta_prime_ruppert(kPi / 9).value();
  EXPECT_NEAR(z, 1.1e6, 0.05e6);
  EXPECT_NEAR(value(at(90, 20), "ruppert_zeta_prime"), z, 1e-6 * z);
  EXPECT_TRUE(c::find(at(90, 20), "ruppert_zeta_prime").applies);
  EXPECT_FALSE(c::find(at(60, 20), "ruppert_zeta_prime").applies);  // not non-acute input
}

// l. 2443 (§7.4): "For α between 8° and 16°, note that ζ_m(α) takes values less than 1000."
TEST(Constants, RuppertZetaMBelow1000On8To16) {
  double worst = 0;
  for (int i = 0; i <= 800; ++i) worst = std::max(worst, c::zeta_m_ruppert(rad(8.0 + 8.0 * i / 800)).value());
  EXPECT_LT(worst, 1000.0);
  // and just outside the range it is above 1000 (the claim is about this window).
  EXPECT_GT(c::zeta_m_ruppert(rad(7.0)).value(), 1000.0);
  EXPECT_GT(c::zeta_m_ruppert(rad(17.0)).value(), 1000.0);
}

// l. 2439–2441 (§7.4, Figure 36): "the results of this chapter only yield improvements of
// one order of magnitude or less for moderate values of α".
TEST(Constants, RuppertImprovementAtMostAnOrderOfMagnitude) {
  for (double ad = 1; ad < 20.7; ad += 0.5) {
    const double ratio = c::zeta_prime_ruppert(rad(ad)).value() / c::zeta_ruppert(rad(ad)).value();
    EXPECT_GT(ratio, 1.0) << ad;
    EXPECT_LE(ratio, 10.0) << ad;
  }
}

// l. 1706 (§5.8): ζ(θ*) is "too large to be of any practical use, taking on values larger
// than 1 × 10⁷", and l. 1715: ζ_m is "fairly large, taking on values at least 1 × 10⁴";
// l. 1706: the linear packings improve ζ′ "about one order of magnitude for modest θ*, but
// can be several orders of magnitude for smaller θ*".
TEST(Constants, Section58ZetaMagnitudes) {
  double zmin = 1e300, zmmin = 1e300;
  for (double td = 0.5; td <= 60.0; td += 0.5) {
    const auto cs = at(td, deg(kKhatMax));
    zmin = std::min(zmin, value(cs, "zeta"));
    zmmin = std::min(zmmin, value(cs, "zeta_m"));
    EXPECT_GT(value(cs, "zeta_prime"), value(cs, "zeta")) << td;
  }
  EXPECT_GT(zmin, 1e7);
  EXPECT_GE(zmmin, 1e4);
  const auto modest = at(30, deg(kKhatMax));
  const double r30 = value(modest, "zeta_prime") / value(modest, "zeta");
  EXPECT_GT(r30, std::sqrt(10.0));
  EXPECT_LT(r30, 10 * std::sqrt(10.0));
  const auto small = at(1, deg(kKhatMax));
  EXPECT_GT(value(small, "zeta_prime") / value(small, "zeta"), 1000.0);
}

// l. 2243 (after Theorem 7.2.2): "The tradeoff point of these two approximations occurs
// when α is approximately 37.59°."
TEST(Constants, WhirlTradeoffIs37_59) {
  const double a = value(at(30, 20), "whirl_tradeoff_alpha");
  EXPECT_NEAR(a, 37.59, 0.005);
  EXPECT_LT(c::whirl_bound_18(rad(30)), c::whirl_bound_19(rad(30)));  // (18) tighter for small α
  EXPECT_GT(c::whirl_bound_18(rad(45)), c::whirl_bound_19(rad(45)));
}

// l. 2208 (Figure 33): the function "takes its minimal value of √3/2 at α = π/3".
TEST(Constants, Figure33MinimumIsSqrt3Over2AtPiOver3) {
  const auto cs = at(30, 20);
  EXPECT_NEAR(value(cs, "figure33_min"), std::sqrt(3.0) / 2, 1e-9);
  EXPECT_NEAR(value(cs, "figure33_argmin"), 60.0, 1e-6);
  // l. 2225: "the derivative of this function is indeed negative" — decreasing on a grid.
  for (double a = 0.5; a < 60; a += 0.5) EXPECT_GT(c::figure33(rad(a)), c::figure33(rad(a + 0.5))) << a;
}

// l. 2179 (§7.1): max j_α(π/2) = "(2/π)e^{-1} < 1/4" at h = 2/π; l. 2181: the other
// function "has maximum value at 0, where it has value 1/2" (monotone decreasing).
TEST(Constants, WhirlMaxima) {
  const auto [h, v] = c::solve_j_pi2_max();
  EXPECT_NEAR(h, 2 / kPi, 1e-8);
  EXPECT_NEAR(v, 2 / (kPi * std::exp(1.0)), 1e-12);
  EXPECT_LT(v, 0.25);
  auto f = [](double x) { return std::exp(-x * std::atan(x)) * std::sqrt(x * x + 1) / 2; };
  EXPECT_DOUBLE_EQ(f(0), 0.5);
  for (double x = 0; x < 50; x += 0.05) EXPECT_GT(f(x), f(x + 0.05)) << x;
  // j_α(π/2) and j_α(arctan h_α) as functions of α match these forms (Table 1).
  for (double ad : {5.0, 14.07, 26.45}) {
    const double a = rad(ad), hh = c::h_alpha(a);
    EXPECT_NEAR(c::j_alpha(a, kPi / 2), hh * std::exp(-kPi / 2 * hh), 1e-12);
    EXPECT_NEAR(c::j_alpha(a, std::atan(hh)), f(hh), 1e-12);
  }
}

// l. 2312 (Corollary 7.2.3): "Since α ∈ (0, π/6], h_α > 1"; l. 2370: "N ≥ 10 insures that
// h_α ≥ 2"; l. 2359: "Since n ≥ N ≥ 4, we have cos(α/2) > 0.923".
TEST(Constants, WhirlHAlphaBounds) {
  EXPECT_GT(value(at(30, 20), "h_alpha_at_pi_over_6"), 1.0);
  for (double a = 0.5; a <= 30; a += 0.5) EXPECT_GT(c::h_alpha(rad(a)), 1.0) << a;
  EXPECT_GE(value(at(30, 20), "h_alpha_at_pi_over_10"), 2.0);
  EXPECT_GT(std::cos(kPi / 8), 0.923);
}

// l. 2401 (Theorem 7.3.2): "for all ε < 1, we require N > 46". The bound
// N ≥ max{10π/(ε ln 2), π/arccos(2^{-ε/2})} is 10π/ln 2 ≈ 45.32 as ε → 1: N ≥ 46 suffices for
// ε close enough to 1, so the formula gives N > 45.3, not N > 46 (README, Findings).
TEST(Constants, SpiralMeshNBound) {
  const double n = value(at(30, 20), "spiral_mesh_N_bound");
  EXPECT_NEAR(n, 45.32, 0.005);
  EXPECT_NEAR(kPi / std::acos(std::pow(2.0, -0.5)), 4.0, 1e-12);  // the second term at ε = 1
}

// The JSON: never a NaN, a null always with its reason, names unique, over a grid that
// includes the edges of every option's range.
TEST(Constants, JsonIsWellFormedEverywhere) {
  for (double td : {0.0, 0.5, 15.02, 45.0, 60.0, 90.0, 180.0}) {
    for (double kd : {0.0, 10.0, 20.7, 26.45, 27.0, 30.0, 45.0, 60.0}) {
      for (int d : {-1, 0, 1, 7, 64}) {
        for (double g : {-1.0, 0.0, 2.0, 3.0, 1e6}) {
          c::Params p;
          p.theta_star_deg = td;
          p.kappa_deg = kd;
          if (d >= 0) p.degree = d;
          if (g >= 0) p.gamma = g;
          const auto cs = c::all_constants(p);
          std::set<std::string> names;
          for (const auto& k : cs) {
            EXPECT_TRUE(names.insert(k.name).second) << k.name;
            EXPECT_FALSE(k.section.empty()) << k.name;
            EXPECT_FALSE(k.formula.empty()) << k.name;
            if (k.value) {
              EXPECT_TRUE(std::isfinite(*k.value)) << k.name;
            }
            if (!k.value || !k.applies) {
              EXPECT_FALSE(k.why_not.empty()) << k.name << " " << td << " " << kd;
            }
          }
          const auto j = c::to_json(cs);
          const std::string text = j.dump();
          EXPECT_EQ(text.find("NaN"), std::string::npos);
          EXPECT_EQ(text.find("nan"), std::string::npos);
          for (const auto& e : j) {
            if (e["value"].is_null()) {
              EXPECT_TRUE(e.contains("why_not")) << e["name"];
            }
          }
        }
      }
    }
  }
}

// The numerical methods: bisection finds a known root, refuses a bracket without a sign
// change; golden section finds a known minimiser.
TEST(Constants, Solvers) {
  auto r = c::bisect([](double x) { return x * x - 2; }, 0, 2);
  ASSERT_TRUE(r);
  EXPECT_NEAR(*r, kSqrt2, 1e-12);
  EXPECT_FALSE(c::bisect([](double x) { return x * x + 1; }, -1, 1));
  EXPECT_NEAR(c::golden_min([](double x) { return (x - 0.3) * (x - 0.3); }, 0, 1), 0.3, 1e-8);
}

// ---- The enclosures the per-event checks decide against (constants_enclosed.h) -------------
// Each enclosure must contain the formula evaluated at 256 bits (MPFR, round to nearest: a
// reference ~1e-77 from the true value, far inside any enclosure's width) at the exact angles
// the doubles stand for (κ = deg × π/180 with deg the given double; θ* the same from its
// reading), contain the plain double formula's value too, and be narrow (1e-13 relative): the
// checks would otherwise say undecided where they decide today.
namespace {

namespace ce = drlab::verify::constants::enclosed;

struct Big {
  mpfr_t v;
  Big() { mpfr_init2(v, 256); }
  explicit Big(double x) : Big() { mpfr_set_d(v, x, MPFR_RNDN); }
  Big(const Big& o) : Big() { mpfr_set(v, o.v, MPFR_RNDN); }
  Big& operator=(const Big& o) {
    mpfr_set(v, o.v, MPFR_RNDN);
    return *this;
  }
  ~Big() { mpfr_clear(v); }
};
Big op(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t), const Big& a, const Big& b) {
  Big r;
  f(r.v, a.v, b.v, MPFR_RNDN);
  return r;
}
Big operator+(const Big& a, const Big& b) { return op(mpfr_add, a, b); }
Big operator-(const Big& a, const Big& b) { return op(mpfr_sub, a, b); }
Big operator*(const Big& a, const Big& b) { return op(mpfr_mul, a, b); }
Big operator/(const Big& a, const Big& b) { return op(mpfr_div, a, b); }
Big fn(int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t), const Big& a) {
  Big r;
  f(r.v, a.v, MPFR_RNDN);
  return r;
}
Big radians(double deg) {
  Big pi;
  mpfr_const_pi(pi.v, MPFR_RNDN);
  return Big(deg) * pi / Big(180);
}
Big bmin(const Big& a, const Big& b) { return mpfr_cmp(a.v, b.v) <= 0 ? a : b; }
Big bmax(const Big& a, const Big& b) { return mpfr_cmp(a.v, b.v) >= 0 ? a : b; }

// `rel`: the width allowed, relative (C₂ and C₁ below are taken where their denominator is
// >= 1e-3, which amplifies the enclosure's few ulps up to a thousandfold).
void expect_encloses(const char* what, ce::Interval e, const Big& ref, double reading, double deg_a, double deg_b,
                     double rel = 1e-13) {
  SCOPED_TRACE(std::string(what) + " at " + std::to_string(deg_a) + ", " + std::to_string(deg_b));
  ASSERT_TRUE(ce::bounded(e));
  EXPECT_LE(mpfr_cmp_d(ref.v, e.hi), 0) << "above the enclosure's upper end " << e.hi;
  EXPECT_GE(mpfr_cmp_d(ref.v, e.lo), 0) << "below the enclosure's lower end " << e.lo;
  EXPECT_LE(e.lo, reading);
  EXPECT_GE(e.hi, reading);
  EXPECT_LE(e.hi - e.lo, rel * std::fabs(e.hi));
}

}  // namespace

TEST(ConstantsEnclosed, EveryEnclosureHoldsTheFormulaAt256BitsAndTheDoubleAndIsNarrow) {
  std::size_t checked = 0;
  for (const double theta_deg : {5.0, 20.7, 37.0, 44.99999999, 60.0, 75.0, 90.0, 95.0, 108.0, 120.0, 126.87, 140.5}) {
    for (const double kappa_deg : {1.0, 10.0, 20.7, 25.0, 26.9}) {
      const double theta = rad(theta_deg), kappa = rad(kappa_deg);
      const ce::Interval te = ce::theta_star_from_degrees(theta_deg), ke = ce::from_degrees(kappa_deg);
      const Big T = radians(theta_deg), Kp = radians(kappa_deg);
      Big pi3;
      mpfr_const_pi(pi3.v, MPFR_RNDN);
      pi3 = pi3 / Big(3);
      const Big Tc = bmin(T, pi3), one(1), two(2), s2 = fn(mpfr_sqrt, Big(2)), sk = fn(mpfr_sin, Kp);
      // η, μ (Lemma 5.4.3), μ augmented at γ = 3 and (5 + √13)/2, C of 5.4.4 and 6.2.3, the first case.
      const Big eta = one + s2 / (one - two * sk);
      const Big mu = Big(4) * eta * (one + one / fn(mpfr_sin, T));
      expect_encloses("eta", ce::eta(ke), eta, c::eta(kappa).value(), theta_deg, kappa_deg);
      expect_encloses("mu 5.4.3", ce::mu_5_4_3(te, ke), mu, c::mu_5_4_3(theta, kappa).value(), theta_deg, kappa_deg);
      for (const double gamma : {3.0, c::gamma_algorithms_3_4()}) {
        const Big mua = (two * Big(gamma) + one) * (eta + Big(3) * eta / fn(mpfr_sin, T));
        expect_encloses("mu augmented", ce::mu_augmented(te, ke, ce::Interval{gamma, gamma}), mua,
                        c::mu_augmented(theta, kappa, gamma).value(), theta_deg, kappa_deg);
      }
      const ce::Interval mue = ce::mu_5_4_3(te, ke);
      const double muv = c::mu_5_4_3(theta, kappa).value();
      expect_encloses("C 5.4.4", ce::c_5_4_4(ke, mue), bmax(one / (one - two * sk), one + two * sk * (one + mu)),
                      c::c_5_4_4(kappa, muv), theta_deg, kappa_deg);
      expect_encloses("C 6.2.3", ce::c_6_2_3(ke, mue), one + two * sk * (one + mu), 1 + 2 * std::sin(kappa) * (1 + muv),
                      theta_deg, kappa_deg);
      expect_encloses("1 + mu/(2 sin(theta/2))", ce::adjoining_5_4_4(te, mue),
                      one + mu / (two * fn(mpfr_sin, T / two)), 1 + muv / (2 * std::sin(theta / 2)), theta_deg,
                      kappa_deg);
      // Chapter III's ρ, β and Lemma 2.5.4's C₂, C₁ where κ is below the limit.
      for (const int d : {1, 2, 3, 5}) {
        Big rho = one;
        for (int i = 1; i < d; ++i) rho = rho * two * fn(mpfr_cos, Tc);
        const double rhov = c::rho_cosines(theta, d);
        expect_encloses("rho cosines", ce::rho_cosines(te, d), rho, rhov, theta_deg, d);
        const Big beta = Big(3) + two * rho;
        const Big den = one - two * rho * s2 * sk;
        if (mpfr_cmp_d(den.v, 1e-3) < 0) continue;
        const Big c2 = (one + two * (beta + rho) * sk) / den, c1 = rho * (one + s2 * c2);
        const ce::Interval re = ce::rho_cosines(te, d), be = ce::Interval{3, 3} + ce::Interval{2, 2} * re;
        expect_encloses("C2", ce::c2_generic(be, re, ke), c2, c::c2_generic(3 + 2 * rhov, rhov, kappa).value(),
                        theta_deg, kappa_deg, 1e-11);
        expect_encloses("C1", ce::c1_generic(be, re, ke), c1, c::c1_generic(3 + 2 * rhov, rhov, kappa).value(),
                        theta_deg, kappa_deg, 1e-11);
        ++checked;
      }
      const Big rl = one / (two * fn(mpfr_sin, Tc / two)), bl = one + rl * (one + Big(4) / fn(mpfr_sin, Tc));
      expect_encloses("rho lengths", ce::rho_lengths(te), rl, c::rho_lengths(theta), theta_deg, kappa_deg);
      expect_encloses("beta lengths", ce::beta_lengths(te), bl, c::beta_lengths(theta), theta_deg, kappa_deg);
      ++checked;
    }
  }
  EXPECT_GT(checked, 60u);
}

// Where C₂'s denominator is within rounding of 0 the enclosure is unbounded, never a finite
// interval that misses the truth: κ at the limit arcsin(1/(2ρ√2)) for ρ = 1 is 20.7048...°.
TEST(ConstantsEnclosed, ADenominatorWithinRoundingOfZeroGivesNoFiniteEnclosure) {
  const double limit_deg = deg(std::asin(1 / (2 * kSqrt2)));
  const ce::Interval one{1, 1}, five{5, 5};
  EXPECT_TRUE(ce::bounded(ce::c2_generic(five, one, ce::from_degrees(limit_deg - 1e-6))));
  EXPECT_FALSE(ce::bounded(ce::c2_generic(five, one, ce::from_degrees(limit_deg))));
  EXPECT_FALSE(ce::bounded(ce::c1_generic(five, one, ce::from_degrees(limit_deg + 1e-6))));
}

// The elementary enclosures on wide arguments (the formulas' are a few ulps wide, where a
// swapped end would hide inside the widening): sin and cos on [0, π] hold the
// function at both ends, inside and at π/2 where that is inside, at 256 bits (on [0, π]: sin
// increases, then decreases; obtuse θ* reach the second half).
TEST(ConstantsEnclosed, SinAndCosHoldTheirImageOverAWideArgument) {
  std::size_t checked = 0;
  for (double a = 0; a < 1.5; a += 0.125) {
    for (double b = a; b < 1.5; b += 0.25) {
      const ce::Interval s = ce::sin({a, 2 * b}), co = ce::cos({a, 2 * b});
      ASSERT_LE(s.lo, s.hi);
      ASSERT_LE(co.lo, co.hi);
      for (const double t : {a, a + b, 2 * b, std::clamp(1.5707963267948966, a, 2 * b)}) {
        const Big st = fn(mpfr_sin, Big(t));
        EXPECT_GE(mpfr_cmp_d(st.v, s.lo), 0) << "sin " << t;
        EXPECT_LE(mpfr_cmp_d(st.v, s.hi), 0) << "sin " << t;
      }
      for (const double t : {a, a + b, 2 * b}) {
        const Big ct = fn(mpfr_cos, Big(t));
        EXPECT_GE(mpfr_cmp_d(ct.v, co.lo), 0) << "cos " << t;
        EXPECT_LE(mpfr_cmp_d(ct.v, co.hi), 0) << "cos " << t;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 30u);
}

// A per-event case decides against its constant's enclosure: lfs(p) / |p - q| = 2 exactly at the
// unit square's center p = (1/2, 1/2) with q = (1/2, 3/4) (lfs(p) = 1/2: the left and right sides
// are disjoint). It holds against [2, 2] (equality, decided exactly) and against [2.0000001, 3], fails
// against [1.9, 1.95], and is undecided against [2 - 1e-15, 2 + 1e-15]: a constant known only
// that well cannot decide an event that sits inside it.
TEST(ConstantsEnclosed, AnEventInsideItsConstantsEnclosureIsUndecidedNeverPassed) {
  drlab::Pslg square;
  square.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  square.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  const drlab::verify::LfsIndex index(square);
  drlab::verify::LoggedEvent e;
  e.p = {0.5, 0.5};
  const drlab::Point2 q{0.5, 0.75};
  const auto lfs = index.enclose_lfs(e.p);
  namespace pe = drlab::verify::per_event;
  const auto run = [&](ce::Interval bound) {
    pe::Case c("center", "lfs(p) <= C |p - q|", 0.5 * (bound.lo + bound.hi), bound);
    c.observe(e, {lfs.first, lfs.second}, drlab::verify::outward::length(e.p.x, e.p.y, q.x, q.y),
              pe::RhsSpec{e.p, q}, index, [] { return drlab::verify::Json::object(); });
    EXPECT_EQ(c.items, 1u);
    return std::pair<std::size_t, std::size_t>{c.violations, c.undecided};
  };
  EXPECT_EQ(run({2, 2}), (std::pair<std::size_t, std::size_t>{0, 0}));
  EXPECT_EQ(run({2.0000001, 3}), (std::pair<std::size_t, std::size_t>{0, 0}));
  EXPECT_EQ(run({1.9, 1.95}), (std::pair<std::size_t, std::size_t>{1, 0}));
  EXPECT_EQ(run({2 - 1e-15, 2 + 1e-15}), (std::pair<std::size_t, std::size_t>{0, 1}));
}
