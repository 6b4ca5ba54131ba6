// (QUALITY') of §5.1, the Adaptive Delaunay Refinement Algorithm: a triangle with an
// angle ∠acb < κ̂ is attacked "either (i) both a, b are midpoints on distinct
// nonintersecting input segments, sharing input endpoint x, and ∠axb > π/3, or (ii) a, b
// are not midpoints on adjoining input segments". Equivalently, the small angle is skipped
// exactly when the opposite edge joins two midpoints on distinct input segments that share
// an input endpoint x with ∠axb ≤ π/3. Every small angle of the triangle is examined; the
// triangle is attacked when any one of them is not skipped.
//
// §6.1 restates the test on the imaginary input: "(i) both a, b are midpoints (not
// off-center points) on distinct non-disjoint *imaginary* input segments, sharing input
// endpoint x … or (ii) a, b are not midpoints on adjoining *imaginary* input segments". We
// test §6.1's form always: without off-center splits the imaginary input is the input (the
// augmented input after Chapter IV), so for the midpoint engines it is §5.1's test; with
// off-center splits, two midpoints on pieces of adjoining input segments that do not share
// an imaginary input point are not skipped. Off-center points are not midpoints here, "even
// if it happens to be the midpoint of a segment".
//
// ∠axb is the angle between the two input segments at x, compared with π/3 in floating
// point (cos ∠axb >= 1/2 with a relative margin of zero): inputs whose angle is within
// rounding of exactly 60° are decided by the rounded cosine.
#pragma once

#include <algorithm>

#include "engine/policies/quality.h"

namespace drlab::policies {

struct AdaptiveQuality {
  static constexpr const char* kName = "adaptive";
  kernel::AngleBound kappa_hat;
  SizeBounds size;
  const std::vector<Point2>* points = nullptr;  // the mesh's vertex coordinates (set by the engine)
  static AdaptiveQuality from(const PolicyParams& p) { return {p.kappa, p.size, nullptr}; }

  // Does the angle opposite edge (a, b) get skipped under (QUALITY')?
  [[nodiscard]] bool skipped(const state::RefineState& st, Index a, Index b) const {
    using state::VertexKind;
    const auto& ia = st.vertices[a];
    const auto& ib = st.vertices[b];
    if (ia.kind != VertexKind::Midpoint || ib.kind != VertexKind::Midpoint) return false;
    const int ja = ia.imaginary_segment, jb = ib.imaginary_segment;
    if (ja == jb || ja < 0 || jb < 0) return false;
    const Index x = st.shared_imaginary_endpoint(ja, jb);
    if (x == kNoIndex) return false;
    const state::ImaginarySegment sa = st.imaginary_segment(ja);
    const state::ImaginarySegment sb = st.imaginary_segment(jb);
    const Index ya = sa.a == x ? sa.b : sa.a;
    const Index yb = sb.a == x ? sb.b : sb.a;
    const Point2& px = (*points)[x];
    const Point2& pa = (*points)[ya];
    const Point2& pb = (*points)[yb];
    const kernel::ScaledDifferences s(px, pa, pb);  // a fourth power below: scaled at tiny sizes
    const double ux = s.ux, uy = s.uy, vx = s.vx, vy = s.vy;
    const double dot = ux * vx + uy * vy;
    // ∠axb <= π/3  <=>  cos >= 1/2  <=>  dot >= 0 and 4 dot^2 >= |u|^2 |v|^2.
    return dot >= 0 && 4 * dot * dot >= (ux * ux + uy * uy) * (vx * vx + vy * vy);
  }

  [[nodiscard]] Verdict assess(const state::RefineState& st, const TriangleView& t) const {
    if (size.too_big(t)) return {true, -1};
    // Corners from the smallest angle up (opposite the shortest edge first, the edges compared
    // exactly, ties by corner), so that the corner reported is the smallest angle (QUALITY')
    // does not skip -- the event log's bad_edge, which the replay re-derives exactly. Whether
    // the triangle is bad does not depend on this order.
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int x, int y) {
      if (x == y) return false;
      const kernel::Sign s = t.compare_opposite_edges(x, y);
      return s == kernel::Sign::Negative || (s == kernel::Sign::Zero && x < y);
    });
    for (int c : order) {
      if (!t.angle_below(c, kappa_hat)) continue;
      if (!skipped(st, t.v[(c + 1) % 3], t.v[(c + 2) % 3])) return {true, c};
    }
    return {false, -1};
  }
};

}  // namespace drlab::policies
