// recursion-2: two segments at 7 pi/12 - eps with length ratio sqrt 2 (thesis section 2.4,
// "Refinement Recursion (II)", Figure 8).
//
// Thesis, followed exactly: "The input consists of two segments, separated by an angle of
// 7 pi/12 - epsilon, with sqrt 2 the ratio of their lengths, as shown in Figure 8(a). The
// triangle formed by the endpoints has an angle pi/6 + O(epsilon) and its circumcenter
// encroaches the longer segment."
//
// Geometry: S_0 (the longer, split first in Figure 8(b)) runs from the origin to (1, 0); S_1 has
// length 2^(-1/2) = sqrt(1/2) (correctly rounded) in direction 7 pi/12 - eps (eps in radians).
// At eps = 0 the circumcenter lies exactly on S_0's diametral circle (central angle pi/2 over
// S_0); eps > 0 moves it strictly inside. The sidecar records the angle opposite S_1 and the
// exact encroachment test of the (floating-point) circumcenter.
#include <cmath>

#include "engine/kernel/predicates.h"
#include "generators/families.h"
#include "generators/geometry.h"

namespace drlab::generators {

FamilyInfo recursion_2_family() {
  FamilyInfo f;
  f.name = "recursion-2";
  f.figure = "Figure 8 (section 2.4)";
  f.description = "two segments at 7pi/12 - eps, length ratio sqrt 2; the endpoint triangle's circumcenter "
                  "encroaches the longer";
  f.thesis_sentence =
      "\"The input consists of two segments, separated by an angle of 7pi/12 - epsilon, with sqrt 2 the ratio of "
      "their lengths, as shown in Figure 8(a). The triangle formed by the endpoints has an angle pi/6 + "
      "O(epsilon) and its circumcenter encroaches the longer segment.\" (section 2.4, Refinement Recursion (II))";
  f.params = {real_param("eps", "1e-3", 0, 0.1, true, false, "epsilon subtracted from 7pi/12, radians")};
  for (auto& s : box_params()) f.params.push_back(s);
  f.make = make_recursion_2;
  return f;
}

Built make_recursion_2(const Params& p, std::uint64_t) {
  const double eps = p.real("eps");
  Built b;
  const Point2 o{0, 0}, y{1, 0};
  const Point2 z = std::sqrt(0.5) * unit_radians(7 * kPi / 12 - eps);
  b.pslg.points = {o, y, z};
  b.pslg.segments = {{0, 1, 0}, {0, 2, 0}};
  const Point2 cc = circumcenter(o, y, z);
  b.properties["angle_deg"] = degrees(angle_at(o, y, z));
  b.properties["length_ratio"] = distance(o, y) / distance(o, z);
  b.properties["angle_opposite_s1_deg"] = degrees(angle_at(y, o, z));
  b.properties["circumcenter"] = {cc.x, cc.y};
  b.properties["circumcenter_encroaches_s0"] = kernel::encroaches(cc, o, y, kernel::DiametralDisc::Open);
  apply_box(b, p);
  return b;
}

}  // namespace drlab::generators
