// lake: Lake-Superior-like domains -- a simple outer coastline with islands as holes, fractal
// (multi-scale) roughness, and the smallest input angle theta* placed exactly at a chosen
// number of corners (thesis Figures 1 and 30).
//
// Thesis: "The input consists of 522 vertices and 522 segments, and has minimum angle
// theta* ~ 15.02 degrees." (Figure 30's caption; Lake Superior is Figure 1's "famous" domain).
// The real coastline is data, not geometry the thesis defines, so this family reproduces its
// statistics instead (the defaults: 522 vertices, 6 islands, theta* = 15.02 degrees at one
// corner, roughly Lake Superior's 2:1 extent; share/island sizes as in the public
// superior.poly: about 16% of the vertices on islands, island sizes decaying geometrically).
//
// Construction (all of it a deterministic function of the parameters and the seed):
//  1. Budget. Island vertices = max(4 islands, round(island_share * vertices)), split over the
//     islands proportionally to 0.62^i (at least 4 each); the coastline gets the rest, N.
//  2. Coastline. Polar angles 2 pi (j + jitter_j)/N (|jitter| <= 0.3, so strictly increasing)
//     and radii 1 + sum over octaves o of a_o (0.6 sin(f_o phi + alpha_o) + 0.4 sin(g_o phi +
//     beta_o)) + a_w u_j, with f_o = 2^(o+1) up to N/8 (each octave spans >= 8 vertices), the
//     octave amplitudes a_o proportional to roughness^o (roughness is the amplitude decay from
//     one octave to the next: 0 smooth, near 1 rough at every scale), a last white-noise term
//     at the vertex scale, the total scaled so that radii stay in [0.5, 1.5]; then y is scaled
//     by `aspect`. Star-shaped about the origin, hence simple (generators/polygons.h).
//  3. theta* corners. At each chosen vertex v_j (spread evenly, from a random offset; at least
//     3 vertices apart) the vertex is moved outward along its own ray, which keeps the ring
//     star-shaped, to the point where the angle v_{j-1} v_j v_{j+1} is exactly theta*
//     (bisection to the last bit: along that ray the subtended angle decreases monotonically
//     from pi at the chord to 0). Each is the tip of a narrow bay, so the angle theta* lies
//     inside the domain. A position whose neighbours would get an angle <= theta* + margin is
//     skipped for the next one.
//  4. Islands. Discs of radius ~ 1.1 n_i s / (2 pi) (s the mean coastline edge, so island edges
//     are as long as coastline edges) placed at random, pairwise apart by 2 s, inside 0.85 times
//     the coastline's inscribed radius; in each, a star-shaped ring of n_i vertices with radii
//     in [0.65, 1] times the disc's, clockwise. Hole seeds are the disc centres (in the kernel
//     of their star-shaped ring, hence inside it).
//  5. Angles. Every angle other than the theta* corners must exceed theta* + margin, margin =
//     min(0.5 degrees, theta*/4). A ring that fails is redrawn from the next sub-seed with its
//     noise amplitude damped by 0.85 (so the loop ends: the undamped limit is a regular polygon,
//     whose angles, >= 90 degrees for >= 4 vertices, pass any theta* <= 60 degrees).
//  Finally the counts and the angles are asserted and the exact validator runs (registry).
// corners = 0 places no exact corner: theta* is then only a strict lower bound on all angles.
#include <cmath>

#include "generators/families.h"
#include "generators/geometry.h"
#include "generators/polygons.h"
#include "generators/random.h"

namespace drlab::generators {

FamilyInfo lake_family() {
  FamilyInfo f;
  f.name = "lake";
  f.figure = "Figures 1 and 30 (Lake Superior; sections 1.2, 6.1)";
  f.description = "Lake-Superior-like domain: rough simple coastline, islands as holes, theta* exactly at chosen corners";
  f.thesis_sentence =
      "\"The input consists of 522 vertices and 522 segments, and has minimum angle theta* ~ 15.02 degrees.\" "
      "(Figure 30). The coastline itself is data, not defined geometry: this family reproduces its statistics "
      "(vertex count, 6 islands, theta* = 15.02 degrees at one corner), not its shape.";
  f.params = {
      int_param("vertices", "522", 12, 200000, "total number of vertices (= segments), islands included"),
      int_param("islands", "6", 0, 200, "number of islands (holes)"),
      real_param("roughness", "0.6", 0, 0.95, false, false,
                 "amplitude decay per octave of the coastline noise (0 smooth, near 1 rough at all scales)"),
      real_param("theta", "15.02", 0, 60, true, false, "theta*, the smallest input angle, degrees"),
      int_param("corners", "1", 0, 10000, "number of corners with angle exactly theta*"),
      real_param("aspect", "0.5", 0.2, 1, false, false, "height/width of the coastline's overall shape"),
      real_param("island_share", "0.16", 0, 0.8, false, false, "fraction of the vertices on islands"),
  };
  f.uses_seed = true;
  f.random_family = true;
  f.make = make_lake;
  return f;
}

namespace {

const std::string F = "lake";

bool angles_above(const std::vector<Point2>& ring, double bound, std::size_t skip_begin = 0, std::size_t skip_end = 0) {
  const std::vector<double> a = ring_angles(ring);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i >= skip_begin && i < skip_end) continue;
    if (!(a[i] > bound)) return false;
  }
  return true;
}

// The point on the ray from the origin through `through`, beyond the chord ab, where the angle
// a-T-b equals theta (radians). Bisection to the last representable step.
Point2 bay_tip(Point2 a, Point2 b, Point2 through, double theta) {
  const Point2 d = (1.0 / length(through)) * through;
  const Point2 ab = b - a;
  const double t0 = cross(ab, a) / cross(ab, d);  // the ray meets line ab at t0 d
  auto angle = [&](double t) { return angle_at(t * d, a, b); };
  double lo = t0, hi = t0 > 0 ? 2 * t0 : 1;
  while (angle(hi) > theta) lo = hi, hi *= 2;
  for (int it = 0; it < 2000; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (angle(mid) > theta ? lo : hi) = mid;
  }
  const double t = std::fabs(angle(lo) - theta) <= std::fabs(angle(hi) - theta) ? lo : hi;
  return t * d;
}

struct Coast {
  std::vector<double> phi, r;  // unit coordinates (before the aspect scaling)
  std::vector<Point2> ring;    // final coordinates
};

Coast coastline(std::size_t n, double roughness, double aspect, std::uint64_t seed, int attempt) {
  Rng rng(sub_seed(seed, 100 + static_cast<std::uint64_t>(attempt)));
  const double damp = power(0.85, attempt);
  Coast c;
  c.phi.resize(n);
  c.r.resize(n);
  for (std::size_t j = 0; j < n; ++j)
    c.phi[j] = 2 * kPi * (static_cast<double>(j) + damp * 0.3 * (2 * rng.uniform01() - 1)) / static_cast<double>(n);
  struct Octave {
    double amp, f, g, alpha, beta;
  };
  std::vector<Octave> oct;
  double weight = 1, total = 0;
  for (double f = 2; f <= static_cast<double>(n) / 8; f *= 2) {
    const double g = f + static_cast<double>(rng.between(1, static_cast<std::int64_t>(f / 2)));
    oct.push_back({weight, f, g, rng.uniform(0, 2 * kPi), rng.uniform(0, 2 * kPi)});
    total += weight;
    weight *= roughness;
  }
  const double white = weight;  // the vertex scale continues the decay
  total += white;
  const double base = 0.5 * damp / total;
  for (std::size_t j = 0; j < n; ++j) {
    double r = 1;
    for (const Octave& o : oct)
      r += base * o.amp * (0.6 * std::sin(o.f * c.phi[j] + o.alpha) + 0.4 * std::sin(o.g * c.phi[j] + o.beta));
    r += base * white * (2 * rng.uniform01() - 1);
    c.r[j] = r;
  }
  c.ring = star_ring({0, 0}, c.phi, c.r, 1.0, aspect);
  return c;
}

std::vector<Point2> island_ring(Point2 center, std::size_t n, double radius, double roughness, double bound,
                                std::uint64_t seed, int& attempts) {
  for (int attempt = 0;; ++attempt) {
    Rng rng(sub_seed(seed, static_cast<std::uint64_t>(attempt)));
    const double damp = power(0.85, attempt);
    const double rot = rng.uniform(0, 2 * kPi);
    const double alpha = rng.uniform(0, 2 * kPi);
    std::vector<double> phi(n), r(n);
    for (std::size_t k = 0; k < n; ++k) {
      phi[k] = rot + 2 * kPi * (static_cast<double>(k) + damp * 0.3 * (2 * rng.uniform01() - 1)) / static_cast<double>(n);
      const double w = 0.5 * (1 + 0.6 * std::sin(2 * phi[k] + alpha) + 0.4 * roughness * (2 * rng.uniform01() - 1));
      r[k] = radius * (1 - 0.35 * damp * w);
    }
    std::vector<Point2> ring = star_ring(center, phi, r);
    if (angles_above(ring, bound) || attempt >= 400) {
      attempts = attempt + 1;
      return {ring.rbegin(), ring.rend()};  // clockwise, as holes conventionally are
    }
  }
}

}  // namespace

Built make_lake(const Params& p, std::uint64_t seed) {
  const auto V = static_cast<std::size_t>(p.integer("vertices"));
  const auto H = static_cast<std::size_t>(p.integer("islands"));
  const double rough = p.real("roughness");
  const double theta_deg = p.real("theta");
  const double theta = radians(theta_deg);
  const auto C = static_cast<std::size_t>(p.integer("corners"));
  const double aspect = p.real("aspect");
  const double share = p.real("island_share");
  const double margin = radians(std::min(0.5, theta_deg / 4));
  const double bound = theta + margin;

  // 1. Budget.
  const std::size_t island_total =
      H == 0 ? 0 : std::max<std::size_t>(4 * H, static_cast<std::size_t>(std::llround(share * static_cast<double>(V))));
  if (island_total + 8 > V)
    refuse(F, "vertices=" + std::to_string(V) + " leaves fewer than 8 coastline vertices after " +
                  std::to_string(island_total) + " island vertices (islands need >= 4 each; lower islands or "
                  "island_share)");
  const std::size_t N = V - island_total;
  if (3 * C > N)
    refuse(F, "corners=" + std::to_string(C) + " needs at least 3 coastline vertices per corner, but the coastline has " +
                  std::to_string(N) + " (vertices - island vertices)");

  // 2. Coastline.
  Coast coast;
  int coast_attempts = 0;
  for (;; ++coast_attempts) {
    coast = coastline(N, rough, aspect, seed, coast_attempts);
    if (angles_above(coast.ring, bound)) break;
    if (coast_attempts > 400) refuse(F, "no coastline with every angle above theta* + margin (internal limit)");
  }
  double perimeter = 0;
  for (std::size_t j = 0; j < N; ++j) perimeter += distance(coast.ring[j], coast.ring[(j + 1) % N]);
  const double s = perimeter / static_cast<double>(N);
  const double inradius = star_inradius(coast.phi, coast.r);  // spikes only move vertices outward

  // 3. theta* corners.
  std::vector<std::size_t> corners;
  if (C > 0) {
    Rng rng(sub_seed(seed, 2));
    const std::size_t offset = rng.below(N);
    auto near_corner = [&](std::size_t j) {
      for (std::size_t c : corners) {
        const std::size_t d = j > c ? j - c : c - j;
        if (std::min(d, N - d) < 3) return true;
      }
      return false;
    };
    std::vector<Point2>& ring = coast.ring;
    for (std::size_t c = 0; c < C; ++c) {
      const std::size_t start = (offset + c * N / C) % N;
      bool placed = false;
      for (std::size_t t = 0; t < N && !placed; ++t) {
        const std::size_t j = (start + t) % N;
        if (near_corner(j)) continue;
        const Point2 a = ring[(j + N - 1) % N], b = ring[(j + 1) % N];
        const Point2 tip = bay_tip(a, b, ring[j], theta);
        if (!(std::fabs(angle_at(tip, a, b) - theta) <= 1e-13)) continue;
        if (!(angle_at(a, ring[(j + N - 2) % N], tip) > bound) || !(angle_at(b, tip, ring[(j + 2) % N]) > bound)) continue;
        ring[j] = tip;
        corners.push_back(j);
        placed = true;
      }
      if (!placed)
        refuse(F, "could place only " + std::to_string(c) + " of corners=" + std::to_string(C) +
                      " bays of angle theta* without making a neighbouring angle <= theta* + margin");
    }
  }

  // 4. Islands.
  Built b;
  append_ring(b.pslg, coast.ring);
  nlohmann::json island_sizes = nlohmann::json::array();
  int island_attempts = 0;
  if (H > 0) {
    std::vector<double> weights(H);
    double w = 1;
    for (double& x : weights) x = w, w *= 0.62;
    const std::vector<std::size_t> sizes = split_counts(island_total, weights, 4);
    std::vector<double> radii;
    for (std::size_t n : sizes) radii.push_back(1.1 * static_cast<double>(n) * s / (2 * kPi));
    Rng rng(sub_seed(seed, 3));
    const auto discs = place_discs(rng, radii, 0.85 * inradius, aspect, 2 * s);
    if (!discs) refuse(F, "could not place islands=" + std::to_string(H) + " disjoint islands inside the coastline");
    for (std::size_t i = 0; i < H; ++i) {
      int attempts = 0;
      const auto ring =
          island_ring((*discs)[i].center, sizes[i], (*discs)[i].radius, rough, bound, sub_seed(seed, 1000 + i), attempts);
      island_attempts += attempts;
      append_ring(b.pslg, ring);
      b.pslg.holes.push_back((*discs)[i].center);
      island_sizes.push_back(sizes[i]);
    }
  }

  // 5. The property, asserted on the output: exactly C angles equal to theta* (to 1e-9
  // degrees) and every other angle above theta* + margin / 2.
  std::size_t at_theta = 0;
  double other_min = kPi;
  for (const AngleAt& a : vertex_angles(b.pslg)) {
    if (std::fabs(degrees(a.angle) - theta_deg) <= 1e-9) ++at_theta;
    else other_min = std::min(other_min, a.angle);
  }
  if (at_theta != C || !(other_min > theta + margin / 2) || b.pslg.points.size() != V)
    refuse(F, "internal: the construction missed its angle or count guarantee (" + std::to_string(at_theta) +
                  " corners at theta*, smallest other angle " + shortest(degrees(other_min)) + " degrees)");
  b.properties["coastline_vertices"] = N;
  b.properties["island_vertices"] = island_sizes;
  b.properties["theta_corners"] = corners;
  b.properties["smallest_other_angle_deg"] = degrees(other_min);
  b.properties["coastline_attempts"] = coast_attempts + 1;
  b.properties["island_attempts"] = island_attempts;
  return b;
}

}  // namespace drlab::generators
