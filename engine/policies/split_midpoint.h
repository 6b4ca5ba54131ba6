// Splitting a current segment at its midpoint: §2.3, "adding the two half-length
// subsegments which comprise the segment to the set of current segments, and committing to
// the midpoint of the segment".
#pragma once

#include "engine/kernel/constructions.h"
#include "engine/state/refine_state.h"

namespace drlab::policies {

struct SplitChoice {
  Point2 p;
  state::VertexKind kind = state::VertexKind::Midpoint;
  double radius = 0;        // §2.3: half the subsegment; §6.1: the shorter piece
  std::uint8_t child_stage = 0;
  // §6.1: the pieces stay segments of the imaginary input only when an off-center point
  // split an imaginary input segment; a midpoint "finishes" it.
  bool children_imaginary = false;
};

struct MidpointSplit {
  static constexpr const char* kName = "midpoint";
  [[nodiscard]] SplitChoice choose(const state::RefineState&, const state::Subsegment& s, const Point2& a,
                                   const Point2& b) const {
    return {kernel::midpoint(a, b), state::VertexKind::Midpoint, 0.5 * kernel::distance(a, b),
            static_cast<std::uint8_t>(s.stage < 2 ? s.stage + 1 : 2)};
  }
};

}  // namespace drlab::policies
