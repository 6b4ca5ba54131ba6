// Splitting a current segment at its midpoint: §2.3, "adding the two half-length
// subsegments which comprise the segment to the set of current segments, and committing to
// the midpoint of the segment". The midpoint's parameter on the input segment is the mean of
// the ends' (a dyadic rational, exact), and the point is computed from the input segment's
// endpoints and rounded once.
#pragma once

#include "engine/kernel/constructions.h"
#include "engine/policies/split.h"

namespace drlab::policies {

struct MidpointSplit {
  static constexpr const char* kName = "midpoint";
  [[nodiscard]] SplitChoice choose(const state::RefineState& st, const state::Subsegment& s, const Point2& a,
                                   const Point2& b) const {
    kernel::SegmentParam t = (st.param(s.t0) + st.param(s.t1)) / 2;
    const Point2 p = st.point_on_input(s.input_segment, t);
    return {p, state::VertexKind::Midpoint, 0.5 * kernel::distance(a, b),
            static_cast<std::uint8_t>(s.stage < 2 ? s.stage + 1 : 2), false, std::move(t)};
  }
};

}  // namespace drlab::policies
