// augment-demo: several segments about a vertex with unequal lengths, the inputs of Figures 16
// and 18 (thesis Chapter IV, sections 4.1-4.2), for the augmenters (Algorithms 1-4).
//
// The thesis shows these inputs only as pictures ("The input shown in (a) was fed to
// Algorithm 2", Figure 16; "... fed to Algorithm 4", Figure 18), so the geometry is our choice,
// made to exercise what the augmenters decide: k = 5 segments from the origin in directions
// 0, 25, 55, 150, 185 degrees (gaps 25, 30, 95, 35 and a closing 175), so that Algorithm 1's
// step (2) finds two maximal collections at separation <= pi/3, {S0, S1, S2} and {S3, S4}, and
// lengths 1, 0.62, 0.85, 0.45, 0.7, unequal and no two a power of two apart, so that
// Algorithm 2 puts its points on different concentric shells (Figure 16(b)) while Algorithm 4
// puts them all at 2/(1 + sqrt 13) times the shortest length (Figure 18(b)).
// For k != 5 with angles/lengths left at auto, the gaps (the closing one included) are drawn
// uniformly in [0.5, 1.5] and scaled to a full turn, and the lengths uniformly in [0.4, 1],
// from the seed.
#include <cmath>

#include "generators/families.h"
#include "generators/geometry.h"
#include "generators/random.h"

namespace drlab::generators {

FamilyInfo augment_demo_family() {
  FamilyInfo f;
  f.name = "augment-demo";
  f.figure = "Figures 16 and 18 (sections 4.1, 4.2)";
  f.description = "k segments about a vertex with unequal lengths, in two clusters, for the augmenters";
  f.thesis_sentence =
      "\"The input shown in (a) was fed to Algorithm 2, resulting in the augmented input shown in (b).\" (Figure "
      "16) and \"... fed to Algorithm 4 ...\" (Figure 18). The thesis gives only the picture; directions "
      "0,25,55,150,185 degrees and lengths 1,0.62,0.85,0.45,0.7 are our choice (two collections at separation <= "
      "pi/3, unequal lengths not a power of two apart).";
  ParamSpec k = int_param("k", "5", 2, 100, "number of segments");
  ParamSpec angles = list_param("angles", "auto", 1, 99, 0, 360, true, true,
                                "the k - 1 counter-clockwise gaps S_i -> S_{i+1}, degrees");
  angles.auto_allowed = true;
  ParamSpec lengths = list_param("lengths", "auto", 2, 100, 0, kInf, true, false, "the k lengths");
  lengths.auto_allowed = true;
  f.params = {k, angles, lengths};
  for (auto& s : box_params()) f.params.push_back(s);
  f.uses_seed = true;  // only for auto lists with k != 5
  f.make = make_augment_demo;
  return f;
}

Built make_augment_demo(const Params& p, std::uint64_t seed) {
  const std::string F = "augment-demo";
  const auto k = static_cast<std::size_t>(p.integer("k"));
  Built b;
  std::vector<double> gaps, lengths;
  if (p.is_auto("angles")) {
    if (k == 5) {
      gaps = {25, 30, 95, 35};
    } else {
      Rng rng(sub_seed(seed, 1));
      std::vector<double> w(k);
      double sum = 0;
      for (double& x : w) sum += (x = rng.uniform(0.5, 1.5));
      for (std::size_t i = 0; i + 1 < k; ++i) gaps.push_back(360.0 * w[i] / sum);
    }
    b.chosen["angles"] = gaps;
  } else {
    gaps = p.list("angles");
    if (gaps.size() != k - 1)
      refuse(F, "angles has " + std::to_string(gaps.size()) + " values; k=" + std::to_string(k) + " needs k - 1");
    double sum = 0;
    for (double g : gaps) sum += g;
    if (!(sum < 360)) refuse(F, "angles sum to " + shortest(sum) + " degrees; they must sum to less than 360");
  }
  if (p.is_auto("lengths")) {
    if (k == 5) {
      lengths = {1, 0.62, 0.85, 0.45, 0.7};
    } else {
      Rng rng(sub_seed(seed, 2));
      for (std::size_t i = 0; i < k; ++i) lengths.push_back(rng.uniform(0.4, 1.0));
    }
    b.chosen["lengths"] = lengths;
  } else {
    lengths = p.list("lengths");
    if (lengths.size() != k)
      refuse(F, "lengths has " + std::to_string(lengths.size()) + " values; k=" + std::to_string(k) + " needs k");
  }
  b.pslg.points.push_back({0, 0});
  double dir = 0;
  std::vector<double> dirs;
  for (std::size_t i = 0; i < k; ++i) {
    if (i > 0) dir += gaps[i - 1];
    dirs.push_back(dir);
    b.pslg.points.push_back(lengths[i] * unit_degrees(dir));
    b.pslg.segments.push_back({0, static_cast<Index>(i + 1), 0});
  }
  // Algorithm 1, step (2): maximal collections of segments pairwise chained by separations
  // <= pi/3, i.e. runs of consecutive gaps <= 60 degrees around the vertex.
  std::vector<double> all_gaps = gaps;
  all_gaps.push_back(360.0 - dir);
  std::size_t start = 0;  // a segment that begins a collection (the gap before it > 60)
  while (start < k && all_gaps[(start + k - 1) % k] <= 60.0) ++start;
  nlohmann::json collections = nlohmann::json::array();
  if (start == k) {
    nlohmann::json one = nlohmann::json::array();
    for (std::size_t i = 0; i < k; ++i) one.push_back(i);
    collections.push_back(one);
  } else {
    nlohmann::json cur = nlohmann::json::array();
    for (std::size_t t = 0; t < k; ++t) {
      const std::size_t i = (start + t) % k;
      cur.push_back(i);
      if (all_gaps[i] > 60.0) collections.push_back(cur), cur = nlohmann::json::array();
    }
  }
  double lmin = lengths[0];
  for (double l : lengths) lmin = std::min(lmin, l);
  b.properties["directions_deg"] = dirs;
  b.properties["lengths"] = lengths;
  b.properties["collections_pi_over_3"] = collections;
  b.properties["algorithm4_offset"] = 2.0 / (1.0 + std::sqrt(13.0)) * lmin;
  apply_box(b, p);
  return b;
}

}  // namespace drlab::generators
