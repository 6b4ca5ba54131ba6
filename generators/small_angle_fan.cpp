// small-angle-fan: m segments from one vertex with chosen or random angles between them,
// inside a box: the general small-angle stress family (no thesis figure).
//
// Segment S_0 points in direction `rotation`; S_{i+1} is S_i turned counter-clockwise by the
// i-th gap. Gaps are `angles` when given (m - 1 values, degrees), otherwise uniform in
// [angle_min, angle_max] from the seed; lengths are `lengths` when given (m values), otherwise
// uniform in [length_min, length_max] from the seed. The closing gap (from S_{m-1} back to
// S_0) is what remains of 360 degrees; with random gaps the parameters are refused unless
// (m - 1) angle_max + angle_min <= 360, so every gap, the closing one included, is at least
// angle_min and theta* >= angle_min. The box is on by default (the family is meant "inside a
// box").
#include <cmath>

#include "generators/families.h"
#include "generators/geometry.h"
#include "generators/random.h"

namespace drlab::generators {

FamilyInfo small_angle_fan_family() {
  FamilyInfo f;
  f.name = "small-angle-fan";
  f.figure = "";
  f.description = "m segments from one vertex with chosen or random angles (and lengths) between them, in a box";
  f.thesis_sentence =
      "No figure: a general small-angle stress family (segments meeting at angles below pi/3 about "
      "one input point, the setting of Assumption 3.3.3 / 5.4.1 and the augmenters of Chapter IV).";
  f.params = {
      int_param("m", "6", 1, 1000, "number of segments"),
      list_param("angles", "", 0, 999, 0, 360, true, true,
                 "the m - 1 counter-clockwise gaps S_i -> S_{i+1}, degrees (empty: random)"),
      real_param("angle_min", "1", 0, 120, true, false, "smallest random gap, degrees"),
      real_param("angle_max", "30", 0, 120, true, false, "largest random gap, degrees"),
      list_param("lengths", "", 0, 1000, 0, kInf, true, false, "the m lengths (empty: random)"),
      real_param("length_min", "0.25", 0, kInf, true, false, "shortest random length"),
      real_param("length_max", "1", 0, kInf, true, false, "longest random length"),
      real_param("rotation", "0", -360, 360, false, false, "direction of S_0, degrees"),
  };
  for (auto& s : box_params()) f.params.push_back(s);
  f.uses_seed = true;
  f.random_family = true;
  f.make = make_small_angle_fan;
  return f;
}

Built make_small_angle_fan(const Params& p, std::uint64_t seed) {
  const auto m = static_cast<std::size_t>(p.integer("m"));
  const std::string F = "small-angle-fan";
  std::vector<double> gaps = p.list("angles"), lengths = p.list("lengths");
  const double amin = p.real("angle_min"), amax = p.real("angle_max");
  const double lmin = p.real("length_min"), lmax = p.real("length_max");
  if (!gaps.empty()) {
    if (gaps.size() != m - 1)
      refuse(F, "angles has " + std::to_string(gaps.size()) + " values; m=" + std::to_string(m) + " needs m - 1 = " +
                    std::to_string(m - 1));
    double sum = 0;
    for (double g : gaps) sum += g;
    if (!(sum < 360))
      refuse(F, "angles sum to " + shortest(sum) + " degrees; they must sum to less than 360 so that S_{m-1} "
                "does not reach or pass S_0");
  } else {
    if (amin > amax) refuse(F, "angle_min=" + shortest(amin) + " exceeds angle_max=" + shortest(amax));
    if (static_cast<double>(m - 1) * amax + amin > 360)
      refuse(F, "(m - 1) * angle_max + angle_min = " + shortest(static_cast<double>(m - 1) * amax + amin) +
                    " > 360: m random gaps of up to angle_max do not fit in a turn with a closing gap >= "
                    "angle_min");
    Rng rng(sub_seed(seed, 1));
    for (std::size_t i = 0; i + 1 < m; ++i) gaps.push_back(rng.uniform(amin, amax));
  }
  if (!lengths.empty()) {
    if (lengths.size() != m)
      refuse(F, "lengths has " + std::to_string(lengths.size()) + " values; m=" + std::to_string(m) + " needs m");
  } else {
    if (lmin > lmax) refuse(F, "length_min=" + shortest(lmin) + " exceeds length_max=" + shortest(lmax));
    Rng rng(sub_seed(seed, 2));
    for (std::size_t i = 0; i < m; ++i) lengths.push_back(rng.uniform(lmin, lmax));
  }
  Built b;
  b.pslg.points.push_back({0, 0});
  double dir = p.real("rotation");
  for (std::size_t i = 0; i < m; ++i) {
    if (i > 0) dir += gaps[i - 1];
    b.pslg.points.push_back(lengths[i] * unit_degrees(dir));
    b.pslg.segments.push_back({0, static_cast<Index>(i + 1), 0});
  }
  b.properties["gaps_deg"] = gaps;
  b.properties["lengths"] = lengths;
  apply_box(b, p);
  return b;
}

}  // namespace drlab::generators
