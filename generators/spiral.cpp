// spiral: k segments about a vertex, equal angles, lengths in geometric progression
// (thesis section 2.4, Figure 6).
//
// Thesis: "The seven segments, {S_i}_{i=0}^6, are each separated by 2 pi/7 > pi/4, (so will not
// cause ping-ponging), and their lengths form a geometric progression. As shown in Figure 6(b),
// an endpoint of S_6 encroaches on S_0. The algorithm splits S_0 to ensure conformity, but the
// newly committed midpoint encroaches S_1." and "the midpoint of S_6 encroaches a subsegment on
// S_0 ... The entire figure has been effectively scaled in half".
//
// Geometry: S_i runs from the origin to r^i (cos(2 pi i/k), sin(2 pi i/k)), |S_0| = 1. With
// c = cos(2 pi/k), a point at distance t on a ray at angle phi < pi/2 from a segment of length L
// on the other ray lies in the segment's closed diametral disc iff t <= L cos(phi). Hence
//   (a) the endpoint of S_{k-1} encroaches S_0            iff r^(k-1) <= c, and
//   (b) the midpoint of S_i encroaches S_{i+1} (and the midpoint of S_{k-1} the half of S_0)
//                                                        iff r >= 1/(2c),
// which is the whole cycle of Figure 6. The thesis gives no ratio; ratio=auto takes the
// geometric mean of the two bounds (0.8610 for k = 7), the value farthest (in log scale) from
// both, and a ratio outside [1/(2c), c^(1/(k-1))] is refused, naming the condition. The
// interval is empty for k < 7 (separations of 2 pi/5 or pi/3 cannot spiral), so k >= 7.
// Both conditions are re-checked exactly (kernel::encroaches) on the generated doubles.
#include <cmath>
#include <vector>

#include "engine/kernel/predicates.h"
#include "generators/families.h"
#include "generators/geometry.h"

namespace drlab::generators {

FamilyInfo spiral_family() {
  FamilyInfo f;
  f.name = "spiral";
  f.figure = "Figure 6 (section 2.4)";
  f.description =
      "k segments about a vertex, 2pi/k apart, lengths r^i; the endpoint of the last encroaches the first";
  f.thesis_sentence =
      "\"The seven segments, {S_i}_{i=0}^6, are each separated by 2pi/7 > pi/4, (so will not cause "
      "ping-ponging), and their lengths form a geometric progression. As shown in Figure 6(b), an endpoint of "
      "S_6 encroaches on S_0.\" (section 2.4). The ratio is our choice: auto = sqrt(1/(2c) * c^(1/(k-1))), "
      "c = cos(2pi/k), the geometric mean of the bounds that make the cycle of Figure 6 happen.";
  ParamSpec k = int_param("k", "7", 7, 1000, "number of segments (>= 7: for k < 7 no ratio gives the spiral)");
  ParamSpec r = real_param("ratio", "auto", 0, 1, true, true,
                           "|S_{i+1}|/|S_i|; must lie in [1/(2cos(2pi/k)), cos(2pi/k)^(1/(k-1))]");
  r.auto_allowed = true;
  f.params = {k, r};
  for (auto& s : box_params()) f.params.push_back(s);
  f.make = make_spiral;
  return f;
}

Built make_spiral(const Params& p, std::uint64_t) {
  const auto k = static_cast<int>(p.integer("k"));
  const double c = std::cos(2 * kPi / k);
  const double r_min = 1 / (2 * c);                    // condition (b)
  const double r_max = std::pow(c, 1.0 / (k - 1));     // condition (a)
  double r = 0;
  Built b;
  if (p.is_auto("ratio")) {
    r = std::sqrt(r_min * r_max);
    b.chosen["ratio"] = r;
  } else {
    r = p.real("ratio");
    if (r < r_min)
      refuse("spiral", "ratio=" + shortest(r) + ": must be >= 1/(2cos(2pi/k)) = " + shortest(r_min) +
                           " so that the midpoint of each S_i encroaches S_{i+1} (the cycle of Figure 6)");
    if (r > r_max)
      refuse("spiral", "ratio=" + shortest(r) + ": must be <= cos(2pi/k)^(1/(k-1)) = " + shortest(r_max) +
                           " so that the endpoint of S_{k-1} encroaches S_0 (Figure 6(b))");
  }
  const Point2 o{0, 0};
  b.pslg.points.push_back(o);
  std::vector<Point2> ends;
  double len = 1;
  for (int i = 0; i < k; ++i) {
    const Point2 u = unit_pi_fraction(2 * i, k);
    ends.push_back(len * u);
    b.pslg.points.push_back(ends.back());
    b.pslg.segments.push_back({0, static_cast<Index>(i + 1), 0});
    len *= r;  // repeated IEEE multiplication: deterministic, unlike std::pow
  }
  // Exact re-check of both conditions on the generated doubles (halving is exact).
  const bool last_encroaches_first = kernel::encroaches(ends[k - 1], o, ends[0], kernel::DiametralDisc::Open);
  bool chain = true;
  for (int i = 0; i + 1 < k; ++i) chain = chain && kernel::encroaches(0.5 * ends[i], o, ends[i + 1], kernel::DiametralDisc::Open);
  chain = chain && kernel::encroaches(0.5 * ends[k - 1], o, 0.5 * ends[0], kernel::DiametralDisc::Open);
  if (!last_encroaches_first)
    refuse("spiral", "ratio=" + shortest(r) + ": the endpoint of S_{k-1} does not encroach S_0 in the rounded "
                     "coordinates (ratio too close to cos(2pi/k)^(1/(k-1)))");
  if (!chain)
    refuse("spiral", "ratio=" + shortest(r) + ": a midpoint of S_i does not encroach S_{i+1} in the rounded "
                     "coordinates (ratio too close to 1/(2cos(2pi/k)))");
  b.properties["ratio"] = r;
  b.properties["ratio_interval"] = {r_min, r_max};
  b.properties["separation_deg"] = 360.0 / k;
  b.properties["last_endpoint_encroaches_s0"] = last_encroaches_first;
  b.properties["midpoint_chain_encroaches"] = chain;
  apply_box(b, p);
  return b;
}

}  // namespace drlab::generators
