// (QUALITY) of §2.3: a triangle is attacked when it "has an angle smaller than the global
// minimum output angle, κ" (or breaks a size bound).
#pragma once

#include "engine/policies/quality.h"

namespace drlab::policies {

struct RuppertQuality {
  static constexpr const char* kName = "ruppert";
  double kappa = 0;  // radians
  SizeBounds size;
  [[nodiscard]] Verdict assess(const refine::RefineState&, const TriangleView& t) const {
    return {t.min_angle() < kappa || size.too_big(t), t.min_corner};
  }
};

}  // namespace drlab::policies
