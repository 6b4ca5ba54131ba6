// The Chapter VII (Optimality) checks of issue #11 requirement 5, on T = the output mesh itself:
//
//   lemma-7.0.5    Mitchell's lemma: edges e, f at a common endpoint satisfy
//                  |e| / |f| <= (2 cos alpha)^(angle ef / alpha), alpha = T's minimum angle.
//   theorem-7.2.2  per half-edge (p, m), m the midpoint of edge pq:
//                  int_p^m 1/lfs_T <= min{(18), (19)} (verify/hypotheses/constants.h's whirl bounds).
//   theorem-7.3.2  on the spiral mesh on n (Definition 7.3.1, `drlab generate spiral-mesh`),
//                  per spoke (p, q_i), 0 <= i <= n/2: int_p^{q_i} 1/lfs_T >= (1 - eps_n) ln 2
//                  (1/alpha) ln(1/alpha), alpha = pi/n, eps_n the smallest eps whose N(eps) of
//                  the proof is <= n; and the proof's (23): >= (h_alpha - 5) ln(1/alpha), n >= 10.
//
// lfs_T is verify/lfs/lfs_t.h's (exact). The integrals are rigorous enclosures [lo, hi] (below);
// the bounds are transcendental, evaluated in double and widened by a documented slack.
#pragma once

#include <cstddef>
#include <functional>

#include "verify/lfs/lfs_t.h"
#include "verify/theorems/theorems.h"

namespace drlab::verify {


// Lemma 7.0.5's measurement for a given alpha (the check passes T's minimum angle; tests pass
// a larger one to see it fail): over every pair of edges at a vertex, the angle between them
// taken through the triangles at the vertex (the geometric angle when the fan is closed).
// margin = h_alpha angle - |ln(|e|/|f|)| (>= 0 claimed), decided beyond +-kLogSlack.
struct MitchellMeasure {
  std::size_t pairs = 0, fails = 0, within_rounding = 0;
  double worst_ratio = -1;  // max |ln(|e|/|f|)| / (h_alpha angle): <= 1 claimed
  Index vertex = kNoIndex, e_end = kNoIndex, f_end = kNoIndex;
  double angle = 0, length_ratio = 0;  // at the worst pair (|e| >= |f|)
  Index fail_vertex = kNoIndex, fail_e = kNoIndex, fail_f = kNoIndex;
};
MitchellMeasure lemma_7_0_5_measure(const TriMesh& mesh, double alpha);

// Theorem 7.3.2's bounds for the spiral mesh on n, alpha = pi/n: eps_n = max{10 pi/(n ln 2),
// -2 log2 cos(pi/n)} (the smallest eps with N(eps) = max{10 pi/(eps ln 2), pi/arccos(2^(-eps/2))}
// <= n), theorem = (1 - eps_n) scale, scale = ln 2 (1/alpha) ln(1/alpha), proof_23 = (h_alpha - 5)
// ln(1/alpha) (inequality (23), for n >= 10). Doubles.
struct SpiralBounds {
  double alpha, h_alpha, eps_n, scale, theorem, proof_23;
};
SpiralBounds spiral_lower_bounds(std::size_t n);

// T's minimum angle (radians), from exact cross and dot products rounded once each.
double minimum_angle(const TriMesh& mesh);

}  // namespace drlab::verify
