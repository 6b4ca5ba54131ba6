#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

SteinerCounts steiner_counts(const TheoremInput& in) {
  const auto key = [](const Point2& p) {
    return std::pair<double, double>(p.x == 0 ? 0.0 : p.x, p.y == 0 ? 0.0 : p.y);
  };
  struct Hash {
    std::size_t operator()(const std::pair<double, double>& k) const {
      return std::hash<double>()(k.first) * 0x9E3779B97F4A7C15ull ^ std::hash<double>()(k.second);
    }
  };
  std::unordered_set<std::pair<double, double>, Hash> inputs;
  for (const Point2& p : in.input.points) inputs.insert(key(p));
  SteinerCounts c;
  c.vertices = in.mesh.points.size();
  for (Index v = 0; v < in.mesh.points.size(); ++v) {
    if (inputs.count(key(in.mesh.points[v])) > 0) ++c.input;
    else if (v < in.on_segment.size() && in.on_segment[v] != kNoIndex) ++c.midpoints;
    else ++c.circumcenters;
  }
  return c;
}

}  // namespace drlab::verify
