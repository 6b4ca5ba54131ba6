#include "generators/polygons.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "generators/geometry.h"

namespace drlab::generators {

std::vector<Point2> star_ring(Point2 center, const std::vector<double>& angles, const std::vector<double>& radii,
                              double sx, double sy) {
  std::vector<Point2> ring(angles.size());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const Point2 u = unit_radians(angles[i]);
    ring[i] = {center.x + sx * radii[i] * u.x, center.y + sy * radii[i] * u.y};
  }
  return ring;
}

std::vector<double> ring_angles(const std::vector<Point2>& ring) {
  const std::size_t n = ring.size();
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = angle_at(ring[i], ring[(i + n - 1) % n], ring[(i + 1) % n]);
  return out;
}

double star_inradius(const std::vector<double>& angles, const std::vector<double>& radii) {
  const std::size_t n = angles.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    double gap = angles[j] - angles[i];
    if (j == 0) gap += 2 * kPi;
    best = std::min(best, std::min(radii[i], radii[j]) * std::cos(gap / 2));
  }
  return best;
}

double largest_gap(const std::vector<double>& angles) {
  const std::size_t n = angles.size();
  double best = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double gap = (i + 1 < n ? angles[i + 1] : angles[0] + 2 * kPi) - angles[i];
    best = std::max(best, gap);
  }
  return best;
}

std::optional<std::vector<Disc>> place_discs(Rng& rng, std::vector<double> radii, double region, double aspect,
                                             double gap) {
  const double squeeze = std::min(1.0, aspect);
  for (int shrink = 0; shrink < 40; ++shrink) {
    std::vector<Disc> placed;
    bool ok = true;
    for (double r : radii) {
      // The preimage of the disc is an ellipse inside the disc of radius r / squeeze about the
      // preimage of the centre.
      const double reach = region - r / squeeze;
      bool done = false;
      for (int attempt = 0; attempt < 400 && reach > 0 && !done; ++attempt) {
        const double x = rng.uniform(-reach, reach), y = rng.uniform(-reach, reach);
        if (x * x + y * y > reach * reach) continue;
        const Point2 c{x, aspect * y};
        bool clear = true;
        for (const Disc& d : placed) clear = clear && distance(c, d.center) >= d.radius + r + gap;
        if (clear) placed.push_back({c, r}), done = true;
      }
      if (!done) {
        ok = false;
        break;
      }
    }
    if (ok) return placed;
    for (double& r : radii) r *= 0.85;
    gap *= 0.85;
  }
  return std::nullopt;
}

std::vector<std::size_t> split_counts(std::size_t total, const std::vector<double>& weights, std::size_t minimum) {
  const std::size_t k = weights.size();
  std::vector<std::size_t> out(k, minimum);
  if (k == 0) return out;
  const std::size_t extra = total - minimum * k;
  const double sum = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<double> frac(k);
  std::size_t used = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double share = static_cast<double>(extra) * weights[i] / sum;
    const auto whole = static_cast<std::size_t>(std::floor(share));
    out[i] += whole, used += whole, frac[i] = share - static_cast<double>(whole);
  }
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return frac[a] > frac[b]; });
  for (std::size_t i = 0; used < extra; ++i, ++used) ++out[order[i % k]];
  return out;
}

Index append_ring(Pslg& g, const std::vector<Point2>& ring) {
  const auto first = static_cast<Index>(g.points.size());
  const auto n = static_cast<Index>(ring.size());
  for (const Point2& p : ring) g.points.push_back(p);
  for (Index i = 0; i < n; ++i) g.segments.push_back({first + i, first + (i + 1) % n, 0});
  return first;
}

}  // namespace drlab::generators
