// recursion-1: seven segments pi/4 apart (pi/2 between S6 and S0), |S0| = 1,
// |Si| = 2^(-i/2) + eps (thesis section 2.4, "Refinement Recursion (I)", Figure 7).
//
// Thesis, followed exactly: "Consider 7 input segments, {S_i}_{i=0}^6, each separated by pi/4,
// (except S_6 and S_0, which are separated by pi/2.), and such that the length of S_0 is 1 and
// the length of S_i is 2^(-i/2) + epsilon, for i = 1, 2, ..., 6, and some epsilon > 0."
//
// Geometry: S_i runs from the origin in direction i pi/4 (S_6 at 3 pi/2, pi/2 before S_0).
// 2^(-i/2) is formed as 2^(-i/2) (even i) or sqrt(1/2) 2^(-(i-1)/2) (odd i), both exact scalings
// of a correctly rounded value. The thesis's chain "If the midpoint of S_0 is added to the mesh,
// it will encroach S_1, which will be split, causing S_2 to be split, and eventually S_6" holds
// for every eps > 0 (L_i / 2 <= L_{i+1} cos(pi/4) reduces to eps/2 <= eps/sqrt 2) and is re-checked
// exactly on the output.
#include <cmath>

#include "engine/kernel/predicates.h"
#include "generators/families.h"
#include "generators/geometry.h"

namespace drlab::generators {

FamilyInfo recursion_1_family() {
  FamilyInfo f;
  f.name = "recursion-1";
  f.figure = "Figure 7 (section 2.4)";
  f.description = "seven segments pi/4 apart (pi/2 between S6 and S0), |S0| = 1, |Si| = 2^(-i/2) + eps";
  f.thesis_sentence =
      "\"Consider 7 input segments, {S_i}_{i=0}^6, each separated by pi/4, (except S_6 and S_0, which are "
      "separated by pi/2.), and such that the length of S_0 is 1 and the length of S_i is 2^{-i/2} + epsilon, "
      "for i = 1, 2, ..., 6, and some epsilon > 0.\" (section 2.4, Refinement Recursion (I))";
  f.params = {real_param("eps", "1e-3", 0, 0.1, true, false, "epsilon added to |S_i|, i >= 1 (a length)"),
              bool_param("s0_midpoint", "false",
                         "give S0's midpoint as an input point (S0 as two segments): the premise of the thesis's "
                         "chain, \"If the midpoint of S_0 is added to the mesh\", which nothing in the figure "
                         "itself triggers at kappa = 7 degrees")};
  for (auto& s : box_params()) f.params.push_back(s);
  f.make = make_recursion_1;
  return f;
}

Built make_recursion_1(const Params& p, std::uint64_t) {
  const double eps = p.real("eps");
  Built b;
  const Point2 o{0, 0};
  b.pslg.points.push_back(o);
  std::vector<Point2> ends;
  nlohmann::json lengths = nlohmann::json::array();
  for (int i = 0; i <= 6; ++i) {
    const double base = i % 2 == 0 ? std::ldexp(1.0, -i / 2) : std::ldexp(std::sqrt(0.5), -(i - 1) / 2);
    const double len = i == 0 ? 1.0 : base + eps;
    ends.push_back(len * unit_pi_fraction(i, 4));
    b.pslg.points.push_back(ends.back());
    b.pslg.segments.push_back({0, static_cast<Index>(i + 1), 0});
    lengths.push_back(len);
  }
  if (p.boolean("s0_midpoint")) {
    // S0 = (origin, ends[0]) becomes (origin, m) and (m, ends[0]); m = (1/2, 0) exactly.
    b.pslg.points.push_back(0.5 * ends[0]);
    const auto m = static_cast<Index>(b.pslg.points.size() - 1);
    b.pslg.segments[0] = {0, m, 0};
    b.pslg.segments.push_back({m, 1, 0});
  }
  bool chain = true;
  for (int i = 0; i + 1 <= 6; ++i) chain = chain && kernel::encroaches(0.5 * ends[i], o, ends[i + 1], kernel::DiametralDisc::Open);
  b.properties["lengths"] = lengths;
  b.properties["midpoint_chain_encroaches"] = chain;
  // Figure 7(b): the skinny triangle has an angle below arcsin((1 + 8 eps)/sqrt 73); kappa must
  // not exceed arcsin(1/sqrt 73) ~ 6.72 degrees for termination.
  b.properties["skinny_angle_bound_deg"] = degrees(std::asin((1 + 8 * eps) / std::sqrt(73.0)));
  apply_box(b, p);
  return b;
}

}  // namespace drlab::generators
