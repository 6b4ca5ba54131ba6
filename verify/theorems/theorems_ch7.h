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
//                  Measured, never decided: the spiral's points are transcendental, so a mesh
//                  of doubles is their rounding (registry.cpp, ch7_spiral_points).
//
// lfs_T is verify/lfs/lfs_t.h's (exact). The integrals are rigorous enclosures [lo, hi] (below);
// the bounds are transcendental, enclosed with MPFR intervals (ch7_bounds.cpp) at the exact
// minimum angle (7.2.2) or at alpha = pi/n (7.3.2): a claim is decided only where the two
// enclosures are apart, with no slack.
#pragma once

#include <cstddef>
#include <functional>

#include "verify/lfs/lfs_t.h"
#include "verify/theorems/theorems.h"

namespace drlab::verify {


// Lemma 7.0.5's decision, over every pair of edges at a vertex, the angle between them taken
// through the triangles at the vertex (the geometric angle when the fan is closed):
// margin = h_alpha angle - |ln(|e|/|f|)| >= 0 claimed, decided exactly (chapter7.cpp says how):
// each pair is decided by exactly one of
//   decided_by_double      the double evaluation, where |margin| exceeds its proven error bound;
//   decided_equal_exactly  angle ef = k alpha for an integer k, shown exactly (Chebyshev
//                          polynomials of the rational cos^2 alpha); then the claim is
//                          |e|^2/|f|^2 <= (4 cos^2 alpha)^k (or its inverse), in rationals;
//   decided_by_mpfr        an MPFR interval evaluation (directed rounding, 128 to 1024 bits);
//   undecided              none of these: the check's verdict is then undecided, never holds.
// fails counts the pairs decided false (by any of the three).
struct MitchellMeasure {
  std::size_t pairs = 0, fails = 0, undecided = 0;
  std::size_t decided_by_double = 0, decided_by_mpfr = 0, decided_equal_exactly = 0;
  int max_precision = 0;  // largest MPFR precision (bits) a pair needed; 0 if none did
  bool alpha_enclosed = true;  // false: no enclosure of h_alpha (alpha not in (0, 1.57)): all MPFR undecided
  double alpha_lo = 0, alpha_hi = 0;  // doubles enclosing alpha (radians)
  double worst_ratio = -1;  // max |ln(|e|/|f|)| / (h_alpha angle), a double reading: <= 1 claimed
  Index vertex = kNoIndex, e_end = kNoIndex, f_end = kNoIndex;
  double angle = 0, length_ratio = 0;  // at the worst pair (|e| >= |f|)
  Index fail_vertex = kNoIndex, fail_e = kNoIndex, fail_f = kNoIndex;
  Index undecided_vertex = kNoIndex, undecided_e = kNoIndex, undecided_f = kNoIndex;
};
// At T's own minimum angle, exactly (the check): alpha = arccos sqrt(c), c = cos^2 of the
// minimum corner, a rational (verify/theorems/exact_alpha.h).
MitchellMeasure lemma_7_0_5_measure(const TriMesh& mesh);
// At a given alpha, the double's exact value (tests pass a larger or smaller alpha than T's to
// see the decision fail or hold by a hair). cos alpha is then transcendental (Lindemann: cos of a
// nonzero rational), so no pair is decided by the equality test; MPFR decides or it is undecided.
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
