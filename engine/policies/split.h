// What a split policy returns: where a current segment is split and what that point is.
// A split policy is a struct of this shape (split_midpoint.h, split_shells.h):
//
//   struct X { static constexpr const char* kName;
//              SplitChoice choose(const state::RefineState&, const state::Subsegment&,
//                                 const Point2& a, const Point2& b) const; };
#pragma once

#include <cstdint>

#include "engine/core/pslg.h"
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
  // Where p lies on the subsegment's input segment, exactly (state::Subsegment::t0, t1):
  // p is the correctly rounded point at this parameter, computed from the input endpoints.
  kernel::SegmentParam t{};
};

}  // namespace drlab::policies
