// The split policy of an engine that never splits a segment in its loop: Chew's first
// algorithm (§1.2; engine/policies/encroachment_chew.h), whose only segment splits are the
// pre-split's (engine/engines/refine_with.h, chew_presplit). The loop asks a split policy
// only for a segment its encroachment policy queued, and NoEncroachment queues none, so a
// call is a broken invariant and throws rather than splitting by some other rule.
#pragma once

#include <stdexcept>

#include "engine/policies/split.h"

namespace drlab::policies {

struct NoSplit {
  static constexpr const char* kName = "presplit-only";
  [[noreturn]] SplitChoice choose(const state::RefineState&, const state::Subsegment&, const Point2&,
                                  const Point2&) const {
    throw std::logic_error("NoSplit: the loop asked to split a segment, which Chew's algorithm never does");
  }
};

}  // namespace drlab::policies
