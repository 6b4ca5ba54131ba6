// (QUALITY) of §2.3: a triangle is attacked when it "has an angle smaller than the global
// minimum output angle, κ" (or breaks a size bound).
#pragma once

#include "engine/policies/quality.h"

namespace drlab::policies {

struct RuppertQuality {
  static constexpr const char* kName = "ruppert";
  kernel::AngleBound kappa;
  SizeBounds size;
  static RuppertQuality from(const PolicyParams& p) { return {p.kappa, p.size}; }
  // Bad when its smallest angle is below κ, i.e. when any angle is; or too big.
  [[nodiscard]] Verdict assess(const state::RefineState&, const TriangleView& t) const {
    const bool bad = t.angle_below(0, kappa) || t.angle_below(1, kappa) || t.angle_below(2, kappa) || size.too_big(t);
    return {bad, -1};
  }
};

}  // namespace drlab::policies
