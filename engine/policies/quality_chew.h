// Chew's first algorithm (L. P. Chew, "Guaranteed-quality triangular meshes", TR 89-983,
// Cornell 1989), the uniform baseline the thesis contrasts graded refinement with (§1.2:
// "the algorithm maintains a Constrained Delaunay Triangulation of the current set of
// points, then adds to this set the circumcenter of any triangle in the mesh with
// circumradius larger than some parameter, h"): a triangle is bad when its circumradius
// exceeds h (or it breaks a size bound). The segments were pre-split into pieces of length
// in [h, √3 h] before the loop (engine/engines/refine_with.h, chew_presplit).
//
// The test R > h is exact: kernel::compare_circumradius decides the sign of R² − h² as a
// polynomial in the coordinates and h (interval filter, then rationals), so a triangle
// whose circumradius is h exactly — the 30-30-120 triangle at a 30° input corner with
// pieces h and √3 h, or a piece of exactly 2h seen from its midpoint's circle — is good,
// as Chew's "larger than h" says, and no rounding of a sine decides it.
#pragma once

#include "engine/kernel/uniform.h"
#include "engine/policies/quality.h"

namespace drlab::policies {

struct ChewQuality {
  static constexpr const char* kName = "chew";
  double h = 0;
  SizeBounds size;
  static ChewQuality from(const PolicyParams& p) { return {p.h, p.size}; }
  [[nodiscard]] Verdict assess(const state::RefineState&, const TriangleView& t) const {
    const bool bad = kernel::compare_circumradius(t.p[0], t.p[1], t.p[2], h) == kernel::Sign::Positive ||
                     size.too_big(t);
    return {bad, -1};
  }
};

}  // namespace drlab::policies
