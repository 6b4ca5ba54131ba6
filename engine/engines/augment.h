// The preprocessing augmenters of Chapter IV, usable with any engine (`--augment NAME`):
//   bra      Algorithm 1 (BOUNDEDREDUCTIONAUGMENT): at each point x with at least two
//            segments, partition its segments into maximal collections whose members are
//            chained by angles no greater than π/3; on each segment (x, y) of a collection
//            with more than one segment put p with 0.2|x−y| <= |x−p| <= 0.4|x−y|, all the new
//            pieces (x, p) at x of equal length modulo a power of two.
//   bra-all  Algorithm 2 (BOUNDEDREDUCTIONAUGMENT'): the same on every segment at every x
//            of degree at least two (Assumption 5.4.1).
//   fsa      Algorithm 3 (FEATURESIZEAUGMENT): per collection with more than one segment,
//            l = its shortest segment, and |x−p| = 2l/(1+√13) on each of its segments.
//   fsa-all  Algorithm 4 (FEATURESIZEAUGMENT'): l = the shortest segment at x, the same
//            distance on every segment at x.
// Choice left open by Algorithms 1–2 (which length in [0.2|x−y|, 0.4|x−y|]): we take the
// largest power of two (absolute units) in that closed interval, which always exists since
// the interval spans a factor of two; all pieces at x are then powers of two, equal modulo
// a power of two as required — Ruppert's concentric shells, placed up front.
// `unit` U (drlab mesh --augment-unit, default 1): bra and bra-all take the largest U 2^k in
// that interval instead. The thesis leaves the length open ("0.2|x-y| <= |x-p| <= 0.4|x-y|, and
// such that each new segment (x, p) has the same length modulo a power of two"), so any U is
// Algorithms 1-2 as stated, with the same constant: U 2^k in [0.2|x-y|, 0.4|x-y|] exists for
// every U (the interval spans a factor two), so |x-y|/|x-p| <= 5 and the augmenter is still a
// 5-Bounded Reduction Augmenter (Lemma 5.7.1's gamma; the verifier measures the augmentation's
// own gamma anyway). What U changes is the rounding: on an input whose segments all have
// lengths U 2^j (generators' pythagorean-fans, U = its sidecar's shell_unit) |x-p| = |x-y|/4
// exactly, the point is exact and the augmented PSLG keeps Assumption 5.4.1 exactly; with U = 1
// there |x-p| = 2^k is not a dyadic fraction of |x-y| = M 2^j and the point is rounded.
// fsa / fsa-all ignore U: their distance 2l/(1+sqrt 13) is irrational (docs/exact-inputs.md:
// an exact variant needs a dyadic constant in its place and its gamma rederived; not done).
// Each segment gets at most one point near each end, so at most 2|S| points in all.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/core/enum_table.h"
#include "engine/core/pslg.h"

namespace drlab::engines {

enum class Augmenter { None, Bra, BraAll, Fsa, FsaAll };
inline constexpr EnumName<Augmenter> kAugmenterNames[] = {
    {Augmenter::None, "none"}, {Augmenter::Bra, "bra"},         {Augmenter::BraAll, "bra-all"},
    {Augmenter::Fsa, "fsa"},   {Augmenter::FsaAll, "fsa-all"},
};
constexpr std::string_view to_string(Augmenter a) { return name_of(kAugmenterNames, a); }
// Throws std::invalid_argument naming the accepted names.
Augmenter parse_augmenter(std::string_view name);

struct AugmentPoint {
  int input_segment = -1;  // the input segment the point goes on
  Index from = kNoIndex;   // the endpoint x it is measured from
  double distance = 0;     // |x − p|
  Point2 p;
};

// Augmenter::None: no points.
std::vector<AugmentPoint> plan_augmentation(const Pslg& input, Augmenter augmenter, double unit = 1);

// The augmented PSLG (P', S') itself: the planned points appended after the input's, each
// input segment replaced by its pieces. The engines without an event log (cdt, cgal) mesh
// this; the refinement engines insert the same points as logged `augment` operations.
Pslg augmented_pslg(const Pslg& input, const std::vector<AugmentPoint>& plan);

}  // namespace drlab::engines
