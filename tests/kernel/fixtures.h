// Small PSLGs shared by the kernel's tests.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::kernel::testing {

inline Pslg in_memory(std::vector<Point2> points, std::vector<Segment> segments, int first_index = 1) {
  Pslg g;
  g.points = std::move(points);
  g.segments = std::move(segments);
  g.first_index = first_index;
  return g;
}

// A star-shaped (so simple) polygon of n vertices with a wiggly radius, like a coastline.
inline Pslg coastline(std::size_t n) {
  Pslg g;
  g.first_index = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    const double r = 1 + 0.3 * std::sin(7 * t) + 0.05 * std::sin(131 * t) + 0.01 * std::sin(1031 * t);
    g.points.push_back({r * std::cos(t), r * std::sin(t)});
    g.segments.push_back({static_cast<Index>(k), static_cast<Index>((k + 1) % n), 0});
  }
  return g;
}

}  // namespace drlab::kernel::testing
