// random-polygon: random simple polygons with random polygonal holes (no thesis figure; the
// random corpus for the engines' tests).
//
// Construction, a deterministic function of the parameters and the seed:
//  - Budget: hole vertices = max(3 holes, round(0.25 vertices)), split over the holes
//    proportionally to random weights in [0.5, 1.5] (at least 3 each); the outer ring gets the
//    rest (at least 3).
//  - Outer ring: star-shaped about the origin (hence simple, see generators/polygons.h) with
//    random angular gaps in [1 - 0.9 rho, 1 + 0.9 rho] (normalised to a full turn, the largest
//    kept below pi) and white-noise radii in [1 - 0.75 rho, 1], rho = roughness: jagged at the
//    vertex scale, unlike `lake`'s multi-scale coastline.
//  - Holes: star-shaped rings (radii in [1 - 0.5 rho, 1] of their disc, clockwise) in pairwise
//    disjoint discs inside 0.85 times the outer ring's inscribed radius; the hole seeds are the
//    disc centres.
//  - Angles: every angle must exceed min_angle; a ring that fails is redrawn from its next
//    sub-seed with rho damped by 0.85 (the limit, a regular polygon, has angles >= 60 degrees).
#include <cmath>

#include "generators/families.h"
#include "generators/geometry.h"
#include "generators/polygons.h"
#include "generators/random.h"

namespace drlab::generators {

FamilyInfo random_polygon_family() {
  FamilyInfo f;
  f.name = "random-polygon";
  f.figure = "";
  f.description = "random simple polygon with random polygonal holes";
  f.thesis_sentence =
      "No figure: random polygonal domains with holes, the kind of input the thesis meshes (\"a polygon with "
      "polygonal holes\", Chapter VII footnote 1) for the engines' and experiments' corpora.";
  f.params = {
      int_param("vertices", "64", 3, 200000, "total number of vertices (= segments), holes included"),
      int_param("holes", "2", 0, 200, "number of polygonal holes"),
      real_param("roughness", "0.5", 0, 0.95, false, false, "0 regular, near 1 very jagged"),
      real_param("min_angle", "5", 0, 50, false, false, "every angle exceeds this, degrees"),
  };
  f.uses_seed = true;
  f.random_family = true;
  f.make = make_random_polygon;
  return f;
}

namespace {

const std::string F = "random-polygon";

bool angles_above(const std::vector<Point2>& ring, double bound) {
  for (double a : ring_angles(ring))
    if (!(a > bound)) return false;
  return true;
}

struct Star {
  std::vector<double> phi, r;
  std::vector<Point2> ring;
};

// One star ring attempt: `gap_noise` for the angular gaps, `radial_noise` for the radii.
Star star(Point2 center, std::size_t n, double scale, double gap_noise, double radial_noise, Rng& rng) {
  Star s;
  std::vector<double> w(n);
  double sum = 0;
  for (double& x : w) sum += (x = 1 + gap_noise * (2 * rng.uniform01() - 1));
  const double rot = rng.uniform(0, 2 * kPi);
  double acc = 0;
  for (std::size_t k = 0; k < n; ++k) {
    s.phi.push_back(rot + 2 * kPi * acc / sum);
    acc += w[k];
    s.r.push_back(scale * (1 - radial_noise * rng.uniform01()));
  }
  s.ring = star_ring(center, s.phi, s.r);
  return s;
}

}  // namespace

Built make_random_polygon(const Params& p, std::uint64_t seed) {
  const auto V = static_cast<std::size_t>(p.integer("vertices"));
  const auto H = static_cast<std::size_t>(p.integer("holes"));
  const double rough = p.real("roughness");
  const double bound = radians(p.real("min_angle"));
  const std::size_t hole_total =
      H == 0 ? 0 : std::max<std::size_t>(3 * H, static_cast<std::size_t>(std::llround(0.25 * static_cast<double>(V))));
  if (hole_total + 3 > V)
    refuse(F, "vertices=" + std::to_string(V) + " is too few for holes=" + std::to_string(H) +
                  " (each hole needs 3 vertices and the outer ring 3)");
  const std::size_t N = V - hole_total;
  Built b;
  Star outer;
  int attempts = 0;
  for (;; ++attempts) {
    Rng rng(sub_seed(seed, 100 + static_cast<std::uint64_t>(attempts)));
    const double rho = rough * power(0.85, attempts);
    outer = star({0, 0}, N, 1.0, 0.9 * rho, 0.75 * rho, rng);
    if (largest_gap(outer.phi) < 0.95 * kPi && angles_above(outer.ring, bound)) break;
    if (attempts > 400) refuse(F, "no outer ring with every angle above min_angle (internal limit)");
  }
  append_ring(b.pslg, outer.ring);
  nlohmann::json hole_sizes = nlohmann::json::array();
  if (H > 0) {
    double perimeter = 0;
    for (std::size_t j = 0; j < N; ++j) perimeter += distance(outer.ring[j], outer.ring[(j + 1) % N]);
    const double s = perimeter / static_cast<double>(N);
    Rng rng(sub_seed(seed, 2));
    std::vector<double> weights(H);
    for (double& w : weights) w = rng.uniform(0.5, 1.5);
    const std::vector<std::size_t> sizes = split_counts(hole_total, weights, 3);
    std::vector<double> radii;
    for (std::size_t n : sizes) radii.push_back(std::max(1.1 * static_cast<double>(n) * s / (2 * kPi), 0.5 * s));
    const double region = 0.85 * star_inradius(outer.phi, outer.r);
    const auto discs = place_discs(rng, radii, region, 1.0, 0.5 * s);
    if (!discs) refuse(F, "could not place holes=" + std::to_string(H) + " disjoint holes inside the outer ring");
    for (std::size_t i = 0; i < H; ++i) {
      Star hole;
      for (int a = 0;; ++a) {
        Rng hr(sub_seed(seed, 1000 + 1000 * i + static_cast<std::uint64_t>(a)));
        const double rho = rough * power(0.85, a);
        hole = star((*discs)[i].center, sizes[i], (*discs)[i].radius, 0.5 * rho, 0.5 * rho, hr);
        if (largest_gap(hole.phi) < 0.95 * kPi && angles_above(hole.ring, bound)) break;
        if (a > 400) refuse(F, "no hole ring with every angle above min_angle (internal limit)");
      }
      append_ring(b.pslg, {hole.ring.rbegin(), hole.ring.rend()});
      b.pslg.holes.push_back((*discs)[i].center);
      hole_sizes.push_back(sizes[i]);
    }
  }
  if (b.pslg.points.size() != V) refuse(F, "internal: vertex count mismatch");
  b.properties["outer_vertices"] = N;
  b.properties["hole_vertices"] = hole_sizes;
  b.properties["outer_attempts"] = attempts + 1;
  return b;
}

}  // namespace drlab::generators
