// Chapter IV's theorem checks (issue #11): Theorem 4.1.2 (a γ-Bounded Reduction Augmenter,
// Definition 4.1.1, keeps lfs'(x) >= sin θ*/(2γ − 1) lfs(x)) and Theorem 4.2.2 (a γ-Feature
// Size Augmenter, Definition 4.2.1, keeps lfs'(x) >= sin θ*/(2γ + 3) lfs(x)), lfs relative to
// the input (P, S) and lfs' to the augmented PSLG (P', S'), both exact (verify/lfs/lfs.h).
//
// Both theorems are about any augmentation: every augmentation is a γ-BRA for
// γ = max |S|/|S'| and a γ-FSA for γ = max over S' and x on S' of lfs(x)/|S'|. So each check
// applies whenever the verifier is given the augmented PSLG (`drlab verify --augmented
// AUG.poly`, Options::augmented); it then
//   (0) checks that (P', S') is an augmentation of the input at all: P ⊆ P' (exact
//       coordinates), every input segment the union of a chain of segments of S', every
//       point of P' \ P and every segment of S' on an input segment (a chain vertex may lie
//       off its segment by the conformality check's tolerance, Options::segment_tol /
//       segment_ulps: the augmenting points are rounded once to doubles). If not, the check
//       is n/a saying why (the hypothesis "augmented: an augmentation"): the theorems say
//       nothing about it. If some augmenting point is off its segment at all (within that
//       tolerance), the check measures (a) and (b) below without a verdict, `measured`
//       ("augmented: points exact"): its hypothesis is decided exactly, and fails;
//   (a) measures γ of Definition 4.1.1 (d) exactly (|S|^2/|S'|^2 rational), or of Definition
//       4.2.1 (d) as a rigorous rational enclosure [lower, upper] (lfs is 1-Lipschitz: exact
//       lfs at n + 1 points of each S', plus half their spacing and their rounding distance,
//       every square root bounded outward in rationals); with `--augmenter NAME`
//       (Options::augmenter) also the γ the thesis claims for that algorithm: 5 for
//       Algorithms 1 and 2 (§4.1, "a 5-Bounded Reduction Augmenter"; every γ-BRA being a
//       γ-FSA, also for Theorem 4.2.2), (5 + √13)/2 for Algorithms 3 and 4 (Claim 4.2.3
//       corrected: verify/hypotheses/constants.h; Claim 4.2.3's own (3 + √13)/2 is decided
//       beside it, `gamma.claim_4_2_3`) — exceeding either is reported as a finding
//       (`gamma.claim_holds`, `findings`, the summary):
//       it is the hypothesis of the thesis's stated σ, not a conclusion of the theorem, and
//       the table's rule is that a hypothesis not met is no failure;
//   (b) checks lfs'(x) >= σ lfs(x) exactly (squared, no epsilon) at sample points, σ at the
//       measured γ (max{2, γ} for Theorem 4.1.2, whose hypothesis is γ >= 2; the upper end of
//       the enclosure for Theorem 4.2.2: the hypothesis holds for it, so σ at it is a claim
//       of the theorem) and sin θ* exact as a square (θ* the smallest angle between two input
//       segments with a common endpoint, capped at π/2 as the theorems allow). The points:
//       input vertices, augmenting points, midpoints of input and augmented segments, the
//       proofs' worst cases (the X = Y case: a piece's midpoint; Figures 15/17's segment-
//       segment case: midway between an augmenting point p on (a, b) and the nearest point of
//       each other input segment (a, c), and midway between p and each augmenting point on
//       (a, c)), and a deterministic seeded sample inside the input's convex hull (an
//       augmenting point counts as on its input segment for lfs, LfsIndex::query's `on`, as
//       a split point does for the conformality check: the engine meant it there). With a
//       named augmenter also at the σ the thesis states for it ("lfs' >= sin θ*/9 lfs" after
//       Algorithm 1; after Algorithm 3 the thesis's sin θ*/(6 + √13) rests on the false Claim
//       4.2.3, so sin θ*/(8 + √13), Theorem 4.2.2 at the corrected γ; sin θ*/13 for Theorem
//       4.2.2 after Algorithms 1–2). Either inequality failing somewhere FAILS the check, with
//       a witness.
//
// Finding (lake, ping-pong, augment-demo with fsa / fsa-all): Claim 4.2.3 does not hold.
// Its third case bounds lfs(x) on a middle piece (p, q) by |x − a| ∨ |x − b| <=
// 2|a − b|/(1 + √13), but |x − a| ∨ |x − b| >= |a − b|/2 on the segment; the bound that
// the argument gives is (1 − 2/(1 + √13))|a − b|, i.e. γ = (5 + √13)/2 ≈ 4.3028, which the
// lake's fsa-all output reaches (gamma_lower 4.302776). The stated σ still held everywhere.
// The check now claims the corrected γ and its σ = sin θ*/(8 + √13) for Algorithms 3–4
// (verify/hypotheses/constants.h derives it), and reports Claim 4.2.3's γ apart.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/hypotheses/hypotheses.h"
#include "verify/lfs/lfs.h"
#include "verify/verify.h"

namespace drlab::verify {

// (0): how (P', S') covers (P, S).
struct AugmentationMatch {
  bool ok = false;
  std::string problem;  // when !ok: which of Definition 4.1.1 (a)-(c) fails, and where
  Json witness;
  std::vector<Index> point_at;  // input point i -> its index in P'
  std::vector<Index> piece_on;  // segment j of S' -> the input segment it lies on
  std::vector<Index> point_on;  // point of P' -> the input segment it is inside (kNoIndex: in P)
  std::size_t augmenting_points = 0;
  // Augmenting points a rounding off their input segment (within the tolerance, exact count):
  // (P', S') is then an augmentation of a nearby input, not of this one, and the theorems are
  // measured on it, never decided.
  std::size_t points_off_segment = 0;
};
AugmentationMatch match_augmentation(const Pslg& input, const Pslg& augmented, double segment_tol,
                                     double segment_ulps);

// Why a check on an augmentation with points off their segments (m.points_off_segment > 0)
// is measured: the hypothesis "augmented: points exact", where, as the reports name it.
Unmet rounded_augmentation(const AugmentationMatch& m);

enum class AugmentTheorem { BoundedReduction, FeatureSize };  // 4.1.2, 4.2.2

// The check itself, under its registry row's `check` (name, claim, details); `lfs` is the
// input's index. Throws std::invalid_argument for an unknown Options::augmenter.
CheckResult augment_theorem_check(AugmentTheorem which, Check check, const Pslg& input, const Pslg* augmented,
                                  const LfsIndex& lfs, const Options& options);

// Definition 4.1.1 (d) measured: max over S' on S of |S|^2 / |S'|^2, exactly (every
// augmentation is a γ-BRA for its square root); `witness` gets the piece attaining it.
Rational bounded_reduction_gamma_squared(const Pslg& input, const Pslg& augmented, const AugmentationMatch& m,
                                         Index* witness = nullptr);
// Definition 4.2.1 (d) bounded above: the largest upper end over the pieces of S' of the
// enclosure of max over x on S' of lfs(x) / |S'| at `subdivisions` (every augmentation is a
// γ-FSA for it); `lfs` is the input's index.
Rational feature_size_gamma_upper(const LfsIndex& lfs, const Pslg& augmented, int subdivisions);
// The enclosure [lower, upper] of max over x on the piece (u, v) of lfs(x) / |S'| at n
// subdivisions, as theorem-4.2.2 takes it per piece (verify/theorems/augmentation.cpp).
// every_sample: the exact lfs at every one of the n + 1 samples, as the definition reads (for
// the tests); otherwise only at the samples whose double bound can still raise the maxima,
// which gives the same two rationals.
std::pair<Rational, Rational> feature_size_piece(const LfsIndex& lfs, const Point2& u, const Point2& v, int n,
                                                 bool every_sample = false);

// The augmenter names Options::augmenter accepts ("" = not said): bra, bra-all, fsa, fsa-all.
bool known_augmenter(const std::string& name);

// Subdivisions of each S' for Definition 4.2.1's enclosure (refined to 64, 512 and 4096 on the
// pieces whose enclosure straddles a claimed γ), and the seeded hull sample.
inline constexpr int kFsaSubdivisions = 8;
inline constexpr std::size_t kHullSamples = 256;
inline constexpr std::uint64_t kHullSeed = 0x5eed4112;

}  // namespace drlab::verify
