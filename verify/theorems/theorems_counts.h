// The theorem checks about a finished mesh's size and its angle range (issue #11, "Output
// theorems"), declared with the others in verify/theorems/output_checks.h:
//   corollary-2.5.7         |P' \ P| <= 2(2(β + C₁) + 3)²/π ∫_Ω lfs⁻²  (Ruppert's algorithm, --kappa)
//   corollary-5.6.1-counts  |P_m| <= 1.02(μ + 1) ∫_S lfs⁻¹ (7) and |P_t| <= (2μ + 3)²/π ∫_Ω lfs⁻² (8)
//   corollary-5.6.1-angles  every angle in [α, max{π − 2κ̂, π − 2 arcsin((√3 − 1)/2)}]
//   corollary-5.5.4         every angle at most max{π − 2κ̂, π − 2 arcsin((√3 − 1)/2)}
//   mitchell-11             |P'| (21.5/α + 11.9) >= ∫_Ω lfs⁻², α the mesh's smallest angle
//   corollary-5.7.3-optimality  |P'| <= ζ(θ*) |P''| (§5.8), certified with lower bounds on |P''|
//   section-7.4-optimality      |P'| <= ζ(α) |P''| for Ruppert's algorithm (§7.4), likewise
// The integrals are certified intervals (verify/lfs/integrals.h); a count check decides when the
// interval is on one side of the count (count <= bound × lower: holds; count > bound × upper:
// fails) and otherwise reports `undecided` (a failure is never claimed from an interval that
// does not show it, and a pass never from one that does not show it either: undecided is not
// a pass, the check fails).
#pragma once

#include "verify/theorems/theorems.h"

namespace drlab::verify {

// The Steiner points of a mesh: vertices that are not input points, split into those on an
// input segment (the midpoints, P_m, of Corollary 5.6.1) and the others (circumcenters, P_t).
struct SteinerCounts {
  std::size_t vertices = 0, input = 0, midpoints = 0, circumcenters = 0;
};
SteinerCounts steiner_counts(const TheoremInput& in);

// Mitchell's Theorem 11's left side n (21.5 / alpha + 11.9) over alpha in [alpha_lo, alpha_hi]
// (radians, 0 < alpha_lo <= alpha_hi), rounded outward: lhs <= n (21.5 / alpha + 11.9) <= rhs for
// every alpha in the interval. The side is decreasing in alpha, so lhs is taken at alpha_hi (the
// "holds" side: integral <= lhs) and rhs at alpha_lo (the "fails" side: integral > rhs); 11.9 is
// not a double, so lhs uses the double below it and rhs the double above.
struct Mitchell11Sides {
  double lhs = 0, rhs = 0;
};
Mitchell11Sides mitchell_11_sides(double n, double alpha_lo, double alpha_hi);

}  // namespace drlab::verify
