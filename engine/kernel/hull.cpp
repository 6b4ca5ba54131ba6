#include "engine/kernel/hull.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_set>

#include "engine/kernel/predicates.h"

namespace drlab::kernel {

// Andrew's monotone chain, popping only on strict right turns so that collinear boundary
// points stay on the chain.
std::vector<Index> convex_hull_boundary(const std::vector<Point2>& points) {
  std::vector<Index> order(points.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return lex_less(points[a], points[b]); });
  order.erase(std::unique(order.begin(), order.end(), [&](Index a, Index b) { return points[a] == points[b]; }),
              order.end());
  if (order.size() < 3) return {};
  bool flat = true;
  for (std::size_t i = 2; i < order.size() && flat; ++i) {
    flat = orient2d(points[order[0]], points[order[1]], points[order[i]]) == Sign::Zero;
  }
  if (flat) return {};
  auto chain = [&](auto first, auto last) {
    std::vector<Index> h;
    for (auto it = first; it != last; ++it) {
      while (h.size() >= 2 && orient2d(points[h[h.size() - 2]], points[h.back()], points[*it]) == Sign::Negative) {
        h.pop_back();
      }
      h.push_back(*it);
    }
    return h;
  };
  std::vector<Index> lower = chain(order.begin(), order.end());
  const std::vector<Index> upper = chain(order.rbegin(), order.rend());
  lower.pop_back();
  lower.insert(lower.end(), upper.begin(), upper.end() - 1);
  return lower;
}

HullClosure close_convex_hull(const Pslg& input, int marker) {
  HullClosure out{input, 0};
  const std::vector<Index> h = convex_hull_boundary(input.points);
  if (h.empty()) return out;
  auto key = [](Index a, Index b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | b;
  };
  std::unordered_set<std::uint64_t> present;
  for (const Segment& s : input.segments) present.insert(key(s.a, s.b));
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Index a = h[i], b = h[(i + 1) % h.size()];
    if (present.count(key(a, b)) != 0) continue;
    out.pslg.segments.push_back({a, b, marker});
    ++out.added;
  }
  out.pslg.has_segment_markers = input.has_segment_markers || out.added > 0;
  return out;
}

void add_bounding_box(Pslg& g, double margin) {
  double xmin = HUGE_VAL, ymin = HUGE_VAL, xmax = -HUGE_VAL, ymax = -HUGE_VAL;
  for (const Point2& p : g.points) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x), ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  if (g.points.empty()) xmin = xmax = ymin = ymax = 0;
  double d = std::max(xmax - xmin, ymax - ymin);
  if (!(d > 0)) d = 1.0;
  const double m = margin * d;
  const auto first = static_cast<Index>(g.points.size());
  g.points.push_back({xmin - m, ymin - m});
  g.points.push_back({xmax + m, ymin - m});
  g.points.push_back({xmax + m, ymax + m});
  g.points.push_back({xmin - m, ymax + m});
  for (Index i = 0; i < 4; ++i) g.segments.push_back({first + i, first + (i + 1) % 4, 0});
}

}  // namespace drlab::kernel
