// A squared distance enclosed at a chosen scale (the event replay's nearest-point filter,
// verify/events/event_replay.cpp): distances too small (or large) to square unscaled.
#pragma once

#include <cmath>

#include "verify/lfs/outward.h"

namespace drlab::verify::outward {

// |a - b|^2 2^(2e) for the exact points a, b and an integer e: the differences (rounded
// outward) times 2^e, rounded outward again (exact unless the result leaves the normal doubles;
// an overflowed lower end becomes DBL_MAX, still below the true value), squared and summed
// outward.
inline Interval scaled_squared_distance(double ax, double ay, double bx, double by, int e) {
  const Interval dx = Interval{ax, ax} - Interval{bx, bx}, dy = Interval{ay, ay} - Interval{by, by};
  const auto scale = [&](Interval x) { return Interval{down(std::ldexp(x.lo, e)), up(std::ldexp(x.hi, e))}; };
  return square(scale(dx)) + square(scale(dy));
}

}  // namespace drlab::verify::outward
