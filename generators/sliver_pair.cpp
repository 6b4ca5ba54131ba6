// sliver-pair: two segments (x, y), (x, z) meeting at a small angle theta* (thesis section 5.8,
// Figure 29; its θ* is the one §5.5's angle bounds are stated for).
//
// Thesis, followed exactly: "The input consists of the two segments (x, y), (x, z), with
// theta* = angle yxz small, as shown in Figure 29(a)." The lengths are not given; "two segments
// of length on the order of 1/2, with a distance of approximately sin(theta*) between them"
// after augmentation (Figure 29(b)) implies |xy| = |xz| = 1, our default. x is the origin,
// y = (|xy|, 0), z = |xz| (cos theta*, sin theta*).
#include "generators/families.h"
#include "generators/geometry.h"

namespace drlab::generators {

FamilyInfo sliver_pair_family() {
  FamilyInfo f;
  f.name = "sliver-pair";
  f.figure = "Figure 29 (section 5.8)";
  f.description = "two segments (x, y), (x, z) meeting at a small angle theta*";
  f.thesis_sentence =
      "\"The input consists of the two segments (x, y), (x, z), with theta* = angle yxz small, as shown in "
      "Figure 29(a).\" (section 5.8, Gary Miller's example). Lengths (1, 1) are our choice, consistent with "
      "\"two segments of length on the order of 1/2\" after augmentation.";
  f.params = {real_param("theta", "5", 0, 180, true, true, "theta* = angle yxz, degrees"),
              list_param("lengths", "1,1", 2, 2, 0, kInf, true, false, "|xy|,|xz|")};
  for (auto& s : box_params()) f.params.push_back(s);
  f.make = make_sliver_pair;
  return f;
}

Built make_sliver_pair(const Params& p, std::uint64_t) {
  const double theta = p.real("theta");
  const auto& len = p.list("lengths");
  Built b;
  const Point2 x{0, 0}, y{len[0], 0};
  const Point2 z = len[1] * unit_degrees(theta);
  b.pslg.points = {x, y, z};
  b.pslg.segments = {{0, 1, 0}, {0, 2, 0}};
  b.properties["angle_deg"] = degrees(angle_at(x, y, z));
  apply_box(b, p);
  return b;
}

}  // namespace drlab::generators
