// ping-pong: two segments from a common endpoint (thesis section 2.4, Figure 5).
//
// Thesis: "If two input segments meet at an angle theta less than pi/4, the algorithm can
// easily fall into an infinite recursion. One segment may be encroached by an input point on
// the other segment, as in Figure 5(b)." Figure 5's caption: "the segments meet at an angle of
// approximately 27 degrees. The endpoint of S1 encroaches on S0".
//
// Geometry: the common endpoint x is the origin, S0 = (x, |S0| (1, 0)), S1 = (x, |S1| (cos a,
// sin a)). The thesis gives only the picture; the lengths (1, 0.7) are our choice: the far
// endpoint of S1 lies in S0's closed diametral disc iff |S1| <= |S0| cos a (0.7 < cos 27 =
// 0.891), and the midpoint of S0 then encroaches S1 iff |S0| / 2 <= |S1| cos a (0.5 < 0.624),
// so the two splits of Figure 5(b)-(c) happen and the picture is "scaled in half" (the
// ratio 0.7 is preserved by halving both). Other angles and lengths are allowed (a sweep across
// pi/4 is the point of the family); the sidecar records whether the encroachments hold.
#include <cmath>

#include "engine/kernel/predicates.h"
#include "generators/families.h"
#include "generators/geometry.h"

namespace drlab::generators {

FamilyInfo ping_pong_family() {
  FamilyInfo f;
  f.name = "ping-pong";
  f.figure = "Figure 5 (section 2.4)";
  f.description = "two segments S0, S1 from a common endpoint at a small angle; S1's endpoint encroaches S0";
  f.thesis_sentence =
      "\"If two input segments meet at an angle theta less than pi/4, the algorithm can easily fall into an "
      "infinite recursion. One segment may be encroached by an input point on the other segment\" (section 2.4); "
      "Figure 5: \"the segments meet at an angle of approximately 27 degrees. The endpoint of S1 encroaches on "
      "S0\". Lengths (1, 0.7) are our choice (the thesis gives only the picture).";
  f.params = {
      real_param("angle", "27", 0, 180, true, false, "angle between S0 and S1, degrees"),
      list_param("lengths", "1,0.7", 2, 2, 0, kInf, true, false, "|S0|,|S1|"),
  };
  for (auto& s : box_params()) f.params.push_back(s);
  f.make = make_ping_pong;
  return f;
}

Built make_ping_pong(const Params& p, std::uint64_t) {
  const double a = p.real("angle");
  const auto& len = p.list("lengths");
  Built b;
  const Point2 x{0, 0}, y{len[0], 0};
  const Point2 u = unit_degrees(a);
  const Point2 z{len[1] * u.x, len[1] * u.y};
  b.pslg.points = {x, y, z};
  b.pslg.segments = {{0, 1, 0}, {0, 2, 0}};
  const Point2 m0{len[0] / 2, 0};
  b.properties["angle_deg"] = degrees(angle_at(x, y, z));
  b.properties["s1_endpoint_encroaches_s0"] = kernel::encroaches(z, x, y, kernel::DiametralDisc::Open);
  b.properties["s0_midpoint_encroaches_s1"] = kernel::encroaches(m0, x, z, kernel::DiametralDisc::Open);
  apply_box(b, p);
  return b;
}

}  // namespace drlab::generators
