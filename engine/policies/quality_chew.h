// Chew's first algorithm (L. P. Chew, "Guaranteed-quality triangular meshes", 1989), the
// uniform baseline the thesis contrasts graded refinement with (§1.2): segments are
// pre-split into pieces of length in [h, √3·h], then every triangle whose circumradius
// exceeds h is attacked. The result is uniform: its size is set by h everywhere rather
// than by the local feature size.
#pragma once

#include "engine/policies/quality.h"

namespace drlab::policies {

struct ChewQuality {
  static constexpr const char* kName = "chew";
  double h = 0;
  SizeBounds size;
  static ChewQuality from(const PolicyParams& p) { return {p.h, p.size}; }
  [[nodiscard]] Verdict assess(const state::RefineState&, const TriangleView& t) const {
    // R = |bc| / (2 sin A) for the angle A at any corner; use the largest angle's sine,
    // which is the best conditioned.
    int big = 0;
    for (int i = 1; i < 3; ++i) {
      if (t.angle(i) > t.angle(big)) big = i;
    }
    const double opposite = kernel::distance(t.p[(big + 1) % 3], t.p[(big + 2) % 3]);
    const double r = opposite / (2 * std::sin(t.angle(big)));
    const bool bad = r > h || size.too_big(t);
    return {bad, -1};
  }
};

}  // namespace drlab::policies
