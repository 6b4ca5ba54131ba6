// Exact size tests for Chew's first algorithm (§1.2 of the thesis; L. P. Chew,
// "Guaranteed-quality triangular meshes", TR 89-983, Cornell 1989), in the kernel because
// they are geometric decisions: whether a triangle's circumradius exceeds h, and how a
// segment is cut into equal pieces of length in [h, √3 h]. Every decision here is exact for
// finite double inputs (interval filter, then GMP rationals); no epsilon appears. The only
// rounded numbers are outputs that are documented as such (sqrt_down, largest_uniform_h).
#pragma once

#include <CGAL/Gmpq.h>

#include <cstdint>
#include <vector>

#include "engine/core/pslg.h"
#include "engine/kernel/predicates.h"

namespace drlab::kernel {

// Sign of R² − h², R the circumradius of triangle abc (any orientation), decided exactly:
// R² = |ab|²|bc|²|ca|² / (4 D²) with D = orient2d's determinant (twice the signed area), so
// the sign is that of |ab|²|bc|²|ca|² − 4 h² D², a polynomial in the coordinates and h.
// A degenerate triangle (D = 0, three distinct collinear corners) has R = ∞: Positive.
Sign compare_circumradius(const Point2& a, const Point2& b, const Point2& c, double h);

// |ab|², exactly.
CGAL::Gmpq squared_distance_exact(const Point2& a, const Point2& b);

// The largest double d >= 0 with d² <= q (q >= 0), decided exactly.
double sqrt_down(const CGAL::Gmpq& q);

// How a segment of squared length L² is cut into n equal pieces for h (Chew's pre-split).
// n is the smallest n >= 1 with L/n <= √3 h (3 n² h² >= L², exactly), so the pieces are as
// long as √3 h allows; `within` says whether they are also >= h (n² h² <= L²). They are iff
// L >= h and L is not in the open gap (√3 h, 2 h) (for n >= 2 the ranges [n h, n √3 h]
// overlap). `saturated`: n would exceed 2^62; n is then 2^62 and only good for budgets.
struct UniformPieces {
  std::uint64_t n = 1;
  bool within = true;
  bool saturated = false;
};
UniformPieces uniform_pieces(const CGAL::Gmpq& squared_length, double h);

// Chew's default h: the largest h no longer than the shortest segment for which every
// segment can be cut into equal pieces of length in [h, √3 h] — i.e. no squared length lies
// in the open interval (3h², 4h²) and none below h². The largest such real h is a right end
// of an allowed interval: the shortest length L_min or some L_i / 2. Each candidate is
// rounded down to a double (sqrt_down of L_min², of L_i²/4) and the largest candidate that
// passes the exact test is returned; L_min/2 rounded down always passes (every L_i >= L_min
// >= 2·that), so there is one. 0 for an empty list. O(n log n) comparisons of rationals.
double largest_uniform_h(std::vector<CGAL::Gmpq> squared_lengths);

// Does every segment of these squared lengths allow equal pieces in [h, √3 h]?
bool uniform_h_allowed(const std::vector<CGAL::Gmpq>& sorted_squared_lengths, double h);

}  // namespace drlab::kernel
