#include "experiments/search/minimise.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>

namespace drlab::search {

int significant_digits(double v) {
  for (int d = 1; d <= 17; ++d) {
    if (round_to_digits(v, d) == v) return d;
  }
  return 17;
}

double round_to_digits(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", std::clamp(digits, 1, 17), v);
  return std::strtod(buf, nullptr);
}

namespace {

int most_digits(const Pslg& g) {
  int d = 1;
  for (const Point2& p : g.points) d = std::max({d, significant_digits(p.x), significant_digits(p.y)});
  return d;
}

// g without vertex v (degree 0 or 1: with its segment; degree 2: its segments joined), or none
// when v has more segments, its two neighbours are one, or they are already joined.
std::optional<Pslg> without_vertex(const Pslg& g, std::size_t v) {
  std::vector<std::size_t> incident;
  for (std::size_t s = 0; s < g.segments.size(); ++s) {
    if (static_cast<std::size_t>(g.segments[s].a) == v || static_cast<std::size_t>(g.segments[s].b) == v) incident.push_back(s);
  }
  if (incident.size() > 2) return std::nullopt;
  Pslg h = g;
  if (incident.size() == 2) {
    const Segment& s0 = g.segments[incident[0]];
    const Segment& s1 = g.segments[incident[1]];
    const Index u = static_cast<std::size_t>(s0.a) == v ? s0.b : s0.a;
    const Index w = static_cast<std::size_t>(s1.a) == v ? s1.b : s1.a;
    if (u == w) return std::nullopt;
    for (const Segment& s : g.segments) {
      if ((s.a == u && s.b == w) || (s.a == w && s.b == u)) return std::nullopt;
    }
    h.segments[incident[0]].a = u;
    h.segments[incident[0]].b = w;
    h.segments.erase(h.segments.begin() + static_cast<std::ptrdiff_t>(incident[1]));
  } else if (incident.size() == 1) {
    h.segments.erase(h.segments.begin() + static_cast<std::ptrdiff_t>(incident[0]));
  }
  h.points.erase(h.points.begin() + static_cast<std::ptrdiff_t>(v));
  if (!h.point_markers.empty()) h.point_markers.erase(h.point_markers.begin() + static_cast<std::ptrdiff_t>(v));
  if (h.attributes_per_point > 0) {
    const auto at = h.point_attributes.begin() + static_cast<std::ptrdiff_t>(v * static_cast<std::size_t>(h.attributes_per_point));
    h.point_attributes.erase(at, at + h.attributes_per_point);
  }
  for (Segment& s : h.segments) {
    if (static_cast<std::size_t>(s.a) > v) --s.a;
    if (static_cast<std::size_t>(s.b) > v) --s.b;
  }
  return h;
}

}  // namespace

Minimised minimise_violation(const Pslg& g, const ViolationTest& violates, std::size_t budget) {
  Minimised m;
  m.input = g;
  m.vertices_before = g.points.size();
  m.digits_before = most_digits(g);
  const auto spend = [&](std::size_t n) {
    if (m.evaluations + n > budget) {
      m.budget_exhausted = true;
      return false;
    }
    m.evaluations += n;
    return true;
  };
  // Vertices: the candidates of one pass in one batch; the first (from the last vertex) that
  // still violates is taken, then the pass starts again on the smaller input.
  for (bool removed = true; removed && m.input.points.size() > 3;) {
    removed = false;
    std::vector<Pslg> candidates;
    for (std::size_t v = m.input.points.size(); v-- > 0;) {
      if (auto h = without_vertex(m.input, v)) candidates.push_back(std::move(*h));
    }
    if (candidates.empty() || !spend(candidates.size())) break;
    const std::vector<bool> still = violates(candidates);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (still[i]) {
        m.input = std::move(candidates[i]);
        removed = true;
        break;
      }
    }
  }
  // Digits: each coordinate at the fewest significant digits that still violate.
  for (std::size_t i = 0; i < m.input.points.size() && !m.budget_exhausted; ++i) {
    for (int axis = 0; axis < 2; ++axis) {
      const double v = axis == 0 ? m.input.points[i].x : m.input.points[i].y;
      const int have = significant_digits(v);
      std::vector<Pslg> candidates;
      for (int d = 1; d < have; ++d) {
        Pslg h = m.input;
        (axis == 0 ? h.points[i].x : h.points[i].y) = round_to_digits(v, d);
        candidates.push_back(std::move(h));
      }
      if (candidates.empty()) continue;
      if (!spend(candidates.size())) break;
      const std::vector<bool> still = violates(candidates);
      for (std::size_t d = 0; d < candidates.size(); ++d) {
        if (still[d]) {
          m.input = std::move(candidates[d]);
          break;
        }
      }
    }
  }
  m.vertices_after = m.input.points.size();
  m.digits_after = most_digits(m.input);
  return m;
}

}  // namespace drlab::search
