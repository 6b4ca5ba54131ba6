// Chapter IV's theorem checks (verify/theorems/augmentation.h): they hold on the engines'
// augmenter outputs for generated inputs, and FAIL on hand-built "augmented" PSLGs that break
// the claimed γ, the corollary's σ, or are no augmentation at all. One example is exactly
// tight (Theorem 4.1.2's X = Y case with equality), which only exact arithmetic passes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "engine/engines/augment.h"
#include "generators/registry.h"
#include "verify/registry.h"
#include "verify/theorems/augmentation.h"

namespace {

using drlab::Pslg;
using drlab::verify::AugmentTheorem;
using drlab::verify::CheckResult;
using drlab::verify::LfsIndex;
using drlab::verify::Options;
using drlab::verify::Verdict;

CheckResult check(AugmentTheorem which, const Pslg& in, const Pslg& aug, const std::string& augmenter) {
  const LfsIndex lfs(in);
  Options o;
  o.augmenter = augmenter;
  const auto* row = drlab::verify::find_check(which == AugmentTheorem::BoundedReduction ? "theorem-4.1.2" : "theorem-4.2.2");
  return drlab::verify::augment_theorem_check(which, drlab::verify::check_of(*row), in, &aug, lfs, o);
}

// The unit segment (0,0)-(1,0), "augmented" by points at the given x.
Pslg unit_segment() {
  Pslg g;
  g.points = {{0, 0}, {1, 0}};
  g.segments = {{0, 1, 0}};
  return g;
}
Pslg cut_unit_segment(std::initializer_list<double> xs) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}};
  drlab::Index prev = 0;
  for (double x : xs) {
    g.points.push_back({x, 0});
    g.segments.push_back({prev, static_cast<drlab::Index>(g.points.size() - 1), 0});
    prev = static_cast<drlab::Index>(g.points.size() - 1);
  }
  g.segments.push_back({prev, 1, 0});
  return g;
}

TEST(TheoremsAugment, HoldOnTheEngineAugmentersOutputs) {
  std::size_t decided = 0, measured = 0;
  for (const char* family : {"augment-demo", "spiral", "ping-pong", "recursion-1"}) {
    const Pslg g = drlab::generators::generate(family, {}).pslg;
    for (const char* name : {"bra", "bra-all", "fsa", "fsa-all"}) {
      const Pslg aug = drlab::engines::augmented_pslg(g, drlab::engines::plan_augmentation(g, drlab::engines::parse_augmenter(name)));
      ASSERT_GT(aug.points.size(), g.points.size()) << family << " " << name;
      for (AugmentTheorem t : {AugmentTheorem::BoundedReduction, AugmentTheorem::FeatureSize}) {
        const CheckResult r = check(t, g, aug, name);
        EXPECT_TRUE(r.details.at("augmentation").at("is_augmentation").get<bool>()) << r.summary;
        // Augmenting points rounded off their segments make it measured (never a verdict), with
        // the decision it would have had; exactly placed ones, a verdict.
        const std::size_t off = r.details.at("augmentation").at("augmenting_points_off_segment").get<std::size_t>();
        ASSERT_TRUE(r.verdict.has_value());
        if (off > 0) {
          ++measured;
          EXPECT_EQ(*r.verdict, Verdict::Measured) << r.summary;
          EXPECT_EQ(r.unmet.hypothesis, "augmented: points exact");
          EXPECT_EQ(r.details.at("verdict_if_applicable"), "holds") << family << " " << name << ": " << r.summary;
        } else {
          ++decided;
          EXPECT_TRUE(r.details.at("applicable").get<bool>());
          EXPECT_EQ(*r.verdict, Verdict::Holds) << family << " " << name << " " << r.name << ": " << r.summary << "\n"
                                                << r.details.dump(1);
        }
        EXPECT_GT(r.details.at("items").get<std::size_t>(), aug.points.size());
        // The worst ratio is a measured value beside the bound, not a vacuous pass.
        EXPECT_GE(r.worst.at("ratio").get<double>(), r.details.at("sigma").get<double>());
      }
    }
  }
  // Both kinds occur: the generators' axis-parallel and dyadic segments place some points exactly.
  std::printf("theorems 4.1.2/4.2.2 on the augmenters' outputs: %zu decided, %zu measured\n", decided, measured);
  EXPECT_GT(decided, 0u);
  EXPECT_GT(measured, 0u);
}

// theorem-4.2.2's per-piece enclosure skips the exact lfs at samples whose double bound cannot
// raise the maxima: the same two rationals as the exact lfs at every sample, on every piece of
// the engine augmenters' outputs (whose pieces have their largest lfs at an end, inside, or
// flat along them) at the subdivisions theorem-4.2.2 uses.
TEST(TheoremsAugment, FeatureSizePieceSkipsOnlySamplesThatCannotRaiseItsMaxima) {
  std::size_t pieces = 0;
  for (const char* family : {"augment-demo", "spiral", "ping-pong", "recursion-1", "lake"}) {
    const Pslg g = drlab::generators::generate(family, {}).pslg;
    const LfsIndex lfs(g);
    for (const char* name : {"fsa", "fsa-all"}) {
      const Pslg aug = drlab::engines::augmented_pslg(g, drlab::engines::plan_augmentation(g, drlab::engines::parse_augmenter(name)));
      for (const auto& s : aug.segments) {
        for (int n : {8, 64}) {
          const auto fast = drlab::verify::feature_size_piece(lfs, aug.points[s.a], aug.points[s.b], n);
          const auto every = drlab::verify::feature_size_piece(lfs, aug.points[s.a], aug.points[s.b], n, true);
          ASSERT_EQ(fast.first, every.first) << family << " " << name << " n " << n;
          ASSERT_EQ(fast.second, every.second) << family << " " << name << " n " << n;
          ASSERT_GT(every.second, 0);
          ++pieces;
        }
      }
    }
  }
  EXPECT_GT(pieces, 2000u);
}

// Theorem 4.1.2's X = Y case is tight: one point p at 0.18 on the unit segment gives
// γ = 1/0.18, and at the midpoint x = 0.09 of (0, p), lfs'(x) = 0.09 (the points 0 and p)
// while lfs(x) = 0.91 (the endpoint 1): the proof's chain lfs <= r + (γ − 1)|ab|/γ is an
// equality, and lfs'/lfs = 0.09/0.91 = σ = 1/(2γ − 1) exactly. The check passes (equality is
// allowed) without --augmenter; told the PSLG is Algorithm 1's, it fails both the claimed
// γ = 5 (γ = 5.56) and the corollary's σ = 1/9 (0.0989 < 0.111).
TEST(TheoremsAugment, TightBoundedReductionExamplePassesExactlyAndFailsTheClaimedGamma) {
  const Pslg in = unit_segment();
  const Pslg aug = cut_unit_segment({0.18});
  const CheckResult plain = check(AugmentTheorem::BoundedReduction, in, aug, "");
  ASSERT_TRUE(plain.passed) << plain.summary << plain.details.dump(1);
  EXPECT_EQ(plain.worst.at("ratio_squared_exact").get<std::string>(),
            drlab::verify::exact::str(drlab::verify::Rational(0.09) * drlab::verify::Rational(0.09) /
                                      ((1 - drlab::verify::Rational(0.09)) * (1 - drlab::verify::Rational(0.09)))));
  EXPECT_EQ(plain.details.at("points_below_bound"), 0);
  const CheckResult named = check(AugmentTheorem::BoundedReduction, in, aug, "bra");
  EXPECT_FALSE(named.passed) << named.summary;
  EXPECT_FALSE(named.details.at("gamma").at("claim_holds").get<bool>());
  EXPECT_GT(named.details.at("points_below_sigma_at_claimed_gamma").get<std::size_t>(), 0u);
  // Inside the claim (γ = 4): the named check holds.
  const CheckResult at_claim = check(AugmentTheorem::BoundedReduction, in, cut_unit_segment({0.25}), "bra");
  EXPECT_TRUE(at_claim.passed) << at_claim.summary;
}

// Theorem 4.2.2 with Algorithm 3's claimed γ = (5 + √13)/2 (Claim 4.2.3 corrected): a point at
// 0.05 makes the piece (0, 0.05) carry lfs up to 0.95 / 0.05 = 19 times its length (γ > 4.30),
// and lfs'/lfs at its midpoint is 0.025/0.975 < 1/(8 + √13): both fail. Without the name the
// theorem itself holds.
TEST(TheoremsAugment, FeatureSizeClaimFailsOnAShortPiece) {
  const Pslg in = unit_segment();
  const Pslg aug = cut_unit_segment({0.05});
  const CheckResult named = check(AugmentTheorem::FeatureSize, in, aug, "fsa");
  EXPECT_FALSE(named.passed) << named.summary;
  EXPECT_FALSE(named.details.at("gamma").at("claim_holds").get<bool>());
  EXPECT_GT(named.details.at("gamma").at("gamma_lower").get<double>(), 18.9);
  EXPECT_GT(named.details.at("points_below_sigma_at_claimed_gamma").get<std::size_t>(), 0u);
  const CheckResult plain = check(AugmentTheorem::FeatureSize, in, aug, "");
  EXPECT_TRUE(plain.passed) << plain.summary;
}

// The finding: Claim 4.2.3 (Algorithms 3–4 are (3 + √13)/2-Feature Size Augmenters) fails on
// three collinear segments c-a-b-d with |ab| = 1 shortest: Algorithm 4 puts p, q at
// r = 2/(1 + √13) from a and b, the middle piece (p, q) has length 1 − 2r, and lfs(p) =
// |p − b| = 1 − r (the points a and b; nothing nearer), so γ >= (1 − r)/(1 − 2r) =
// (5 + √13)/2 = 4.3028 > 3.3028: the claim's third case bounds |x − a| ∨ |x − b| by r,
// below |a − b|/2. (5 + √13)/2 is the corrected γ the check claims for Algorithms 3–4
// (verify/hypotheses/constants.h), attained here, and its σ = sin θ*/(8 + √13) (θ* = 90° read:
// no two segments meet at an angle below it) holds; Theorem 4.2.2 holds.
TEST(TheoremsAugment, Claim423FailsOnAMiddlePieceButTheTheoremHolds) {
  Pslg g;
  g.points = {{-3, 0}, {0, 0}, {1, 0}, {4, 0}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}};
  const Pslg aug = drlab::engines::augmented_pslg(g, drlab::engines::plan_augmentation(g, drlab::engines::Augmenter::FsaAll));
  const CheckResult r = check(AugmentTheorem::FeatureSize, g, aug, "fsa-all");
  EXPECT_TRUE(r.passed) << r.summary << r.details.dump(1);
  const auto& gamma = r.details.at("gamma");
  EXPECT_GT(gamma.at("gamma_lower").get<double>(), (5 + std::sqrt(13.0)) / 2 - 1e-9);
  EXPECT_LT(gamma.at("gamma_lower").get<double>(), (5 + std::sqrt(13.0)) / 2 + 1e-9);
  EXPECT_NEAR(gamma.at("claimed_gamma").get<double>(), (5 + std::sqrt(13.0)) / 2, 1e-15);
  // Claim 4.2.3 as stated: decided exactly, exceeded.
  const auto& stated = gamma.at("claim_4_2_3");
  EXPECT_FALSE(stated.at("holds").get<bool>()) << stated.dump();
  EXPECT_GE(stated.at("pieces_exceeding").get<int>(), 1);
  EXPECT_NE(r.summary.find("Claim 4.2.3 does not hold"), std::string::npos) << r.summary;
  EXPECT_NEAR(r.details.at("sigma_at_claimed_gamma").get<double>(), 1 / (8 + std::sqrt(13.0)), 1e-15);
  EXPECT_EQ(r.details.at("points_below_sigma_at_claimed_gamma"), 0);
}

// The σ the check states for Algorithms 3–4 is Theorem 4.2.2's at the corrected γ, sin θ*/(8 +
// √13) (θ* read as 90° here: sin = 1), not the thesis's sin θ*/(6 + √13), which rests on the false
// Claim 4.2.3. A point at 0.17 of the unit segment: at the midpoint x = 0.085 of its piece
// (0, 0.17), lfs'(x) = 0.085 (the points 0 and 0.17) and lfs(x) = 0.915 (the points 0 and 1), so
// lfs'/lfs = 0.17/1.83 = 0.0929, between 1/(8 + √13) = 0.0861 and 1/(6 + √13) = 0.1040: the
// stated σ holds (exactly), the thesis's would not. The piece's γ (lfs(0)/0.17 = 5.9) exceeds the
// claimed (5 + √13)/2: a finding, not a failure.
TEST(TheoremsAugment, FeatureSizeSigmaIsTheoremFourTwoTwoAtTheCorrectedGamma) {
  const Pslg in = unit_segment();
  const CheckResult r = check(AugmentTheorem::FeatureSize, in, cut_unit_segment({0.17}), "fsa");
  EXPECT_TRUE(r.passed) << r.summary << r.details.dump(1);
  EXPECT_NEAR(r.details.at("sigma_at_claimed_gamma").get<double>(), 1 / (8 + std::sqrt(13.0)), 1e-15);
  EXPECT_EQ(r.details.at("points_below_sigma_at_claimed_gamma"), 0);
  EXPECT_GE(r.worst.at("ratio").get<double>(), 1 / (8 + std::sqrt(13.0)));
  EXPECT_LT(r.worst.at("ratio").get<double>(), 1 / (6 + std::sqrt(13.0)));
  EXPECT_FALSE(r.details.at("gamma").at("claim_holds").get<bool>());
  EXPECT_NE(r.summary.find("finding"), std::string::npos) << r.summary;
}

// Not an augmentation: the theorems say nothing of it, n/a with the reason (hypothesis
// "augmented: an augmentation"), never FAILS; a point a rounding off its segment is an
// augmentation of a nearby input: measured.
TEST(TheoremsAugment, NotAnAugmentationIsNotApplicableWithTheReason) {
  const Pslg in = unit_segment();
  // A point 1e-6 off the segment: beyond the tolerance (segment_tol 1e-12 of |s|, 1 ulp).
  Pslg off = cut_unit_segment({0.5});
  off.points[2].y = 1e-6;
  CheckResult r = check(AugmentTheorem::BoundedReduction, in, off, "");
  EXPECT_EQ(r.verdict, Verdict::NotApplicable) << r.summary;
  EXPECT_EQ(r.unmet.hypothesis, "augmented: an augmentation");
  EXPECT_NE(r.summary.find("not an augmentation"), std::string::npos) << r.summary;
  EXPECT_NE(r.summary.find("(b) input segment 1"), std::string::npos) << r.summary;
  // An input point missing.
  Pslg missing = cut_unit_segment({0.5});
  missing.points[1] = {2, 0};
  r = check(AugmentTheorem::FeatureSize, in, missing, "");
  EXPECT_EQ(r.verdict, Verdict::NotApplicable) << r.summary;
  EXPECT_NE(r.summary.find("(a) input point 2"), std::string::npos) << r.summary;
  // A stray augmented segment off the input.
  Pslg stray = cut_unit_segment({0.5});
  stray.points.push_back({0.5, 1});
  stray.segments.push_back({2, 3, 0});
  r = check(AugmentTheorem::BoundedReduction, in, stray, "");
  EXPECT_EQ(r.verdict, Verdict::NotApplicable) << r.summary;
  EXPECT_NE(r.summary.find("(c) segment"), std::string::npos) << r.summary;
  // A point one ulp above the segment, within the tolerance: an augmentation, measured.
  Pslg ulp = cut_unit_segment({0.5});
  ulp.points[2].y = 0x1p-53;  // relative distance 1.1e-16, within segment_tol
  r = check(AugmentTheorem::BoundedReduction, in, ulp, "");
  EXPECT_TRUE(r.details.at("augmentation").at("is_augmentation").get<bool>()) << r.summary;
  EXPECT_EQ(r.details.at("augmentation").at("augmenting_points_off_segment"), 1);
  EXPECT_EQ(r.verdict, Verdict::Measured) << r.summary;
  EXPECT_EQ(r.unmet.hypothesis, "augmented: points exact");
  EXPECT_EQ(r.details.at("verdict_if_applicable"), "holds") << r.summary;
  // The same point on the segment: decided.
  r = check(AugmentTheorem::BoundedReduction, in, cut_unit_segment({0.5}), "");
  EXPECT_EQ(r.verdict, Verdict::Holds) << r.summary;
  // Without an augmented PSLG: not applicable, vacuously passed.
  const LfsIndex lfs(in);
  const CheckResult na = drlab::verify::augment_theorem_check(
      AugmentTheorem::FeatureSize, drlab::verify::check_of(*drlab::verify::find_check("theorem-4.2.2")), in, nullptr, lfs,
      Options{});
  EXPECT_TRUE(na.passed);
  EXPECT_FALSE(na.details.at("applicable").get<bool>());
}

}  // namespace
