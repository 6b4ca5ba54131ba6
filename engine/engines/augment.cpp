#include "engine/engines/augment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/kernel/constructions.h"

namespace drlab::engines {

namespace {

struct Incident {
  int segment;
  Index other;
  double angle;   // direction from x, radians in (-π, π]
  double length;
};

// Maximal collections of segments around x whose consecutive angular gaps are <= π/3
// (Algorithm 1, step (2)); the segments are sorted by direction and the gaps wrap around.
std::vector<std::vector<Incident>> collections(std::vector<Incident> around) {
  std::sort(around.begin(), around.end(), [](const Incident& a, const Incident& b) {
    return a.angle != b.angle ? a.angle < b.angle : a.segment < b.segment;
  });
  const std::size_t n = around.size();
  const double limit = kernel::kPi / 3;
  auto gap = [&](std::size_t i) {  // gap from i to i+1 (cyclically)
    const double g = around[(i + 1) % n].angle - around[i].angle;
    return g < 0 || (g == 0 && (i + 1) % n == 0) ? g + 2 * kernel::kPi : g;
  };
  // Start after a gap larger than π/3 so that runs do not wrap; if none, one collection.
  std::size_t start = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (gap(i) > limit) {
      start = (i + 1) % n;
      break;
    }
  }
  if (start == n) return {around};
  std::vector<std::vector<Incident>> out;
  std::vector<Incident> cur;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (start + k) % n;
    cur.push_back(around[i]);
    if (gap(i) > limit || k + 1 == n) {
      out.push_back(cur);
      cur.clear();
    }
  }
  return out;
}

// The largest power of two not above hi; for hi = 2 lo it lies in (lo, hi].
double power_of_two_below(double hi) {
  int e = 0;
  std::frexp(hi, &e);  // hi = m 2^e with m in [0.5, 1), so 2^(e-1) <= hi < 2^e
  return std::ldexp(1.0, e - 1);
}

}  // namespace

Augmenter parse_augmenter(std::string_view name) {
  if (const auto a = parse_name(kAugmenterNames, name)) return *a;
  throw std::invalid_argument("unknown augmenter '" + std::string(name) + "' (" + name_list(kAugmenterNames) + ")");
}

std::vector<AugmentPoint> plan_augmentation(const Pslg& g, Augmenter augmenter, double unit) {
  if (augmenter == Augmenter::None) return {};
  const bool bounded = augmenter == Augmenter::Bra || augmenter == Augmenter::BraAll;
  const bool all = augmenter == Augmenter::BraAll || augmenter == Augmenter::FsaAll;
  std::vector<std::vector<Incident>> at(g.points.size());
  for (std::size_t s = 0; s < g.segments.size(); ++s) {
    const Segment& seg = g.segments[s];
    const Point2& a = g.points[seg.a];
    const Point2& b = g.points[seg.b];
    const double len = kernel::distance(a, b);
    at[seg.a].push_back({static_cast<int>(s), seg.b, std::atan2(b.y - a.y, b.x - a.x), len});
    at[seg.b].push_back({static_cast<int>(s), seg.a, std::atan2(a.y - b.y, a.x - b.x), len});
  }
  const double fsa_ratio = 2.0 / (1.0 + std::sqrt(13.0));
  std::vector<AugmentPoint> out;
  for (Index x = 0; x < at.size(); ++x) {
    if (at[x].size() < 2) continue;  // step (1): endpoints of at least two segments
    std::vector<std::vector<Incident>> groups;
    if (all) {
      groups.push_back(at[x]);
    } else {
      for (auto& c : collections(at[x])) {
        if (c.size() > 1) groups.push_back(std::move(c));  // step (3)
      }
    }
    for (const auto& group : groups) {
      double shortest = group.front().length;
      for (const auto& inc : group) shortest = std::min(shortest, inc.length);
      for (const auto& inc : group) {
        // unit == 1: exactly the absolute power of two (x / 1 and 1 * 2^k are exact).
        const double d = bounded ? unit * power_of_two_below(0.4 * inc.length / unit) : fsa_ratio * shortest;
        const Point2 p = kernel::point_towards(g.points[x], g.points[inc.other], d);
        out.push_back({inc.segment, x, d, p});
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const AugmentPoint& a, const AugmentPoint& b) {
    return a.input_segment != b.input_segment ? a.input_segment < b.input_segment : a.from < b.from;
  });
  return out;
}

Pslg augmented_pslg(const Pslg& g, const std::vector<AugmentPoint>& plan) {
  if (plan.empty()) return g;
  Pslg out = g;
  out.segments.clear();
  const bool markers = g.has_point_markers();
  for (std::size_t i = 0; i < g.segments.size(); ++i) {
    const Segment& seg = g.segments[i];
    const double len = kernel::distance(g.points[seg.a], g.points[seg.b]);
    std::vector<std::pair<double, Point2>> cuts;
    for (const AugmentPoint& ap : plan) {
      if (ap.input_segment == static_cast<int>(i)) cuts.emplace_back(ap.from == seg.a ? ap.distance : len - ap.distance, ap.p);
    }
    std::sort(cuts.begin(), cuts.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    Index prev = seg.a;
    for (const auto& cut : cuts) {
      const auto v = static_cast<Index>(out.points.size());
      out.points.push_back(cut.second);
      if (markers) out.point_markers.push_back(seg.marker);
      for (int k = 0; k < g.attributes_per_point; ++k) out.point_attributes.push_back(0.0);
      out.segments.push_back({prev, v, seg.marker});
      prev = v;
    }
    out.segments.push_back({prev, seg.b, seg.marker});
  }
  return out;
}

}  // namespace drlab::engines
