// Splitting a current segment at its midpoint: §2.3, "adding the two half-length
// subsegments which comprise the segment to the set of current segments, and committing to
// the midpoint of the segment".
#pragma once

#include "engine/kernel/constructions.h"
#include "engine/policies/split.h"

namespace drlab::policies {

struct MidpointSplit {
  static constexpr const char* kName = "midpoint";
  [[nodiscard]] SplitChoice choose(const state::RefineState&, const state::Subsegment& s, const Point2& a,
                                   const Point2& b) const {
    return {kernel::midpoint(a, b), state::VertexKind::Midpoint, 0.5 * kernel::distance(a, b),
            static_cast<std::uint8_t>(s.stage < 2 ? s.stage + 1 : 2)};
  }
};

}  // namespace drlab::policies
