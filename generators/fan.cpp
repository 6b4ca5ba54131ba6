// fan: n + 1 segments from the origin to (cos i theta, sin i theta), theta = pi/n, plus the
// point p = (1/2 + eps, -eps) (thesis section 5.4.1, Figure 22).
//
// Thesis, followed exactly: "Given n large, let theta = pi/n, and let the input consist of the
// following points: o, the origin, v_i = (cos i theta, sin i theta), for i = 0, 1, ..., n, and a
// point p = (1/2 + epsilon, -epsilon). We let the segments of the input be the segments
// (o, v_i) for i = 0, 1, ..., n. Such an input is demonstrated in Figure 22(a) for n = 34."
//
// The thesis leaves epsilon free ("By making epsilon small, m can be made arbitrarily large",
// with m the smallest integer such that 2^-m < sqrt 2 epsilon); eps = 1e-3 (our choice) gives
// m = 10 splits on (o, v_0) in Figure 22(b). v_0 = (1, 0) and v_n = (-1, 0) are exact (the
// directions come from unit_pi_fraction), so o lies exactly on the chord v_0 v_n as in the
// thesis, and the fan is mirror-symmetric bit for bit. p is an isolated input point; without
// the box the hull condition 2.2.1(d) fails (p lies outside the half disc), as in the thesis's
// picture, so box=true is the default.
#include <cmath>

#include "generators/families.h"
#include "generators/geometry.h"

namespace drlab::generators {

FamilyInfo fan_family() {
  FamilyInfo f;
  f.name = "fan";
  f.figure = "Figure 22 (section 5.4.1)";
  f.description = "n + 1 segments from the origin to (cos(i pi/n), sin(i pi/n)) plus the point (1/2 + eps, -eps)";
  f.thesis_sentence =
      "\"Given n large, let theta = pi/n, and let the input consist of the following points: o, the origin, v_i = "
      "(cos i theta, sin i theta), for i = 0, 1, ..., n, and a point p = (1/2 + epsilon, -epsilon). We let the "
      "segments of the input be the segments (o, v_i) for i = 0, 1, ..., n. Such an input is demonstrated in "
      "Figure 22(a) for n = 34.\" (section 5.4.1). eps = 1e-3 is our choice.";
  f.params = {int_param("n", "34", 2, 10000, "theta = pi/n; n + 1 segments"),
              real_param("eps", "1e-3", 0, 0.25, true, false, "offset of the point p = (1/2 + eps, -eps)")};
  for (auto& s : box_params()) f.params.push_back(s);
  f.make = make_fan;
  return f;
}

Built make_fan(const Params& p, std::uint64_t) {
  const std::int64_t n = p.integer("n");
  const double eps = p.real("eps");
  Built b;
  b.pslg.points.push_back({0, 0});
  for (std::int64_t i = 0; i <= n; ++i) {
    b.pslg.points.push_back(unit_pi_fraction(i, n));
    b.pslg.segments.push_back({0, static_cast<Index>(i + 1), 0});
  }
  b.pslg.points.push_back({0.5 + eps, -eps});
  double lo = kPi, hi = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    const double a = angle_between(b.pslg.points[i + 1], b.pslg.points[i + 2]);
    lo = std::min(lo, a), hi = std::max(hi, a);
  }
  int m = 0;
  while (std::ldexp(1.0, -m) >= std::sqrt(2.0) * eps) ++m;
  b.properties["theta_deg"] = 180.0 / static_cast<double>(n);
  b.properties["consecutive_angle_deg"] = {degrees(lo), degrees(hi)};
  b.properties["p"] = {0.5 + eps, -eps};
  b.properties["splits_on_o_v0_m"] = m;  // smallest m with 2^-m < sqrt(2) eps
  apply_box(b, p);
  return b;
}

}  // namespace drlab::generators
