// Property tests of the random families over many seeds: always valid, never a crossing, the
// requested counts, and the family's own guarantee (angles, gaps, holes inside islands).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/kernel/predicates.h"
#include "engine/kernel/validate.h"
#include "generators/geometry.h"
#include "generators/random.h"
#include "generators/registry.h"

namespace drlab::generators {
namespace {

constexpr int kSeeds = 200;

// A second opinion on the validator for the "never a crossing" property: every pair of
// segments is disjoint or shares exactly one endpoint (exact predicates), no point lies in a
// segment's interior, no two points coincide.
void expect_simple_pslg(const Pslg& g) {
  const auto& P = g.points;
  for (std::size_t i = 0; i < g.segments.size(); ++i)
    for (std::size_t j = i + 1; j < g.segments.size(); ++j) {
      const Segment s = g.segments[i], t = g.segments[j];
      const auto rel = kernel::classify(P[s.a], P[s.b], P[t.a], P[t.b]);
      const bool shares = s.a == t.a || s.a == t.b || s.b == t.a || s.b == t.b;
      ASSERT_EQ(rel, shares ? kernel::SegmentRelation::ShareEndpoint : kernel::SegmentRelation::Disjoint)
          << "segments " << i << " and " << j;
    }
  for (std::size_t v = 0; v < P.size(); ++v) {
    for (const Segment& s : g.segments) ASSERT_FALSE(kernel::in_segment_interior(P[s.a], P[s.b], P[v])) << v;
    for (std::size_t w = v + 1; w < P.size(); ++w) ASSERT_FALSE(P[v] == P[w]) << v << " " << w;
  }
}

void expect_valid(const Pslg& g) {
  const Diagnostics d = kernel::validate_pslg(g);
  ASSERT_TRUE(d.empty()) << d.str();
}

// Rings of a polygon family: consecutive runs of points joined in a cycle, in output order.
std::vector<std::vector<Index>> rings(const Pslg& g) {
  std::vector<std::vector<Index>> out;
  std::vector<Index> cur;
  for (const Segment& s : g.segments) {
    cur.push_back(s.a);
    if (s.b < s.a) out.push_back(cur), cur.clear();  // the closing segment of a ring
  }
  return out;
}

// The hole seed lies strictly inside the (star-shaped, clockwise) ring.
bool strictly_inside_clockwise(const Pslg& g, const std::vector<Index>& ring, Point2 p) {
  for (std::size_t k = 0; k < ring.size(); ++k)
    if (kernel::orient2d(g.points[ring[k]], g.points[ring[(k + 1) % ring.size()]], p) != kernel::Sign::Negative)
      return false;
  return true;
}

TEST(generatorsRandom, RandomPolygonOverManySeeds) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    Rng rng(seed * 7919 + 1);
    const std::int64_t v = rng.between(6, 160), h = rng.between(0, std::min<std::int64_t>(4, v / 8));
    const double rough = rng.uniform(0, 0.9), min_angle = rng.uniform(0, 20);
    const Generated g = generators::generate("random-polygon",
                                             {{"vertices", std::to_string(v)},
                                              {"holes", std::to_string(h)},
                                              {"roughness", shortest(rough)},
                                              {"min_angle", shortest(min_angle)}},
                                             seed);
    ASSERT_EQ(g.pslg.points.size(), static_cast<std::size_t>(v));
    ASSERT_EQ(g.pslg.segments.size(), static_cast<std::size_t>(v));
    ASSERT_EQ(g.pslg.holes.size(), static_cast<std::size_t>(h));
    expect_valid(g.pslg);
    expect_simple_pslg(g.pslg);
    const auto r = rings(g.pslg);
    ASSERT_EQ(r.size(), static_cast<std::size_t>(h + 1));
    for (std::int64_t i = 0; i < h; ++i) EXPECT_TRUE(strictly_inside_clockwise(g.pslg, r[1 + i], g.pslg.holes[i]));
    for (const AngleAt& a : vertex_angles(g.pslg)) EXPECT_GT(degrees(a.angle), min_angle);
  }
}

TEST(generatorsRandom, RandomSegmentsOverManySeeds) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    Rng rng(seed * 104729 + 3);
    const std::int64_t count = rng.between(0, 80);
    const double lmax = rng.uniform(0.03, 0.25), lmin = lmax * rng.uniform(0.05, 1.0);
    const Generated g = generators::generate(
        "random-segments",
        {{"count", std::to_string(count)}, {"length_min", shortest(lmin)}, {"length_max", shortest(lmax)}}, seed);
    ASSERT_EQ(g.pslg.segments.size(), static_cast<std::size_t>(count + 4));
    ASSERT_EQ(g.pslg.points.size(), static_cast<std::size_t>(2 * count + 4));
    expect_valid(g.pslg);
    expect_simple_pslg(g.pslg);
    EXPECT_TRUE(hull_is_union_of_segments(g.pslg));  // Assumption 2.2.1(d)
    const auto& P = g.pslg.points;
    for (std::size_t i = 4; i < g.pslg.segments.size(); ++i) {
      const Segment s = g.pslg.segments[i];
      const double len = distance(P[s.a], P[s.b]);
      EXPECT_GE(len, lmin * (1 - 1e-12));
      EXPECT_LE(len, lmax * (1 + 1e-12));
      for (std::size_t j = 4; j < i; ++j) {
        const Segment t = g.pslg.segments[j];
        EXPECT_GE(segment_segment_distance(P[s.a], P[s.b], P[t.a], P[t.b]), 0.002);
      }
    }
  }
}

TEST(generatorsRandom, SmallAngleFanOverManySeeds) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    Rng rng(seed * 31337 + 5);
    const std::int64_t m = rng.between(1, 16);
    const double amin = rng.uniform(0.1, 5);
    const double amax = std::min(120.0, amin + rng.uniform(0, (360 - amin) / std::max<double>(1, m - 1) - amin));
    const Generated g = generators::generate(
        "small-angle-fan", {{"m", std::to_string(m)}, {"angle_min", shortest(amin)}, {"angle_max", shortest(amax)}},
        seed);
    ASSERT_EQ(g.pslg.segments.size(), static_cast<std::size_t>(m + 4));
    expect_valid(g.pslg);
    expect_simple_pslg(g.pslg);
    EXPECT_TRUE(g.properties["hull_condition"].get<bool>());
    const auto& P = g.pslg.points;
    for (std::int64_t i = 0; i + 1 < m; ++i) {
      const double gap = degrees(angle_at(P[0], P[1 + i], P[2 + i]));
      EXPECT_GE(gap, amin - 1e-9);
      EXPECT_LE(gap, amax + 1e-9);
    }
    if (m >= 2) {
      EXPECT_GE(g.properties["theta_star_deg"].get<double>(), amin - 1e-9);
    }
  }
}

TEST(generatorsRandom, LakeOverManySeeds) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    Rng rng(seed * 65537 + 7);
    const std::int64_t v = rng.between(60, 400), h = rng.between(0, 8);
    const std::int64_t corners = rng.between(0, 4);
    const double theta = rng.uniform(2, 45), rough = rng.uniform(0, 0.9), aspect = rng.uniform(0.3, 1);
    const Generated g = generators::generate("lake",
                                             {{"vertices", std::to_string(v)},
                                              {"islands", std::to_string(h)},
                                              {"corners", std::to_string(corners)},
                                              {"theta", shortest(theta)},
                                              {"roughness", shortest(rough)},
                                              {"aspect", shortest(aspect)}},
                                             seed);
    ASSERT_EQ(g.pslg.points.size(), static_cast<std::size_t>(v));
    ASSERT_EQ(g.pslg.segments.size(), static_cast<std::size_t>(v));
    ASSERT_EQ(g.pslg.holes.size(), static_cast<std::size_t>(h));
    expect_valid(g.pslg);
    if (seed % 4 == 0) expect_simple_pslg(g.pslg);  // the O(n^2) second opinion on a quarter of them
    std::size_t at = 0;
    double other = kPi;
    for (const AngleAt& a : vertex_angles(g.pslg)) {
      if (std::fabs(degrees(a.angle) - theta) <= 1e-9) ++at;
      else other = std::min(other, a.angle);
    }
    EXPECT_EQ(at, static_cast<std::size_t>(corners));
    EXPECT_GT(degrees(other), theta);
    const auto r = rings(g.pslg);
    ASSERT_EQ(r.size(), static_cast<std::size_t>(h + 1));
    for (std::int64_t i = 0; i < h; ++i) EXPECT_TRUE(strictly_inside_clockwise(g.pslg, r[1 + i], g.pslg.holes[i]));
  }
}

TEST(generatorsRandom, LakeAtTheThesisSizeOverSeeds) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    SCOPED_TRACE(seed);
    const Generated g = generators::generate("lake", {}, seed);
    ASSERT_EQ(g.pslg.points.size(), 522u);
    ASSERT_EQ(g.pslg.holes.size(), 6u);
    expect_valid(g.pslg);
    std::size_t at = 0;
    for (const AngleAt& a : vertex_angles(g.pslg)) {
      at += std::fabs(degrees(a.angle) - 15.02) <= 1e-9;
      EXPECT_GE(degrees(a.angle), 15.02 - 1e-9);
    }
    EXPECT_EQ(at, 1u);
  }
}

TEST(generatorsRandom, AugmentDemoAutoListsForOtherK) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const std::int64_t k = 2 + static_cast<std::int64_t>(seed % 20);
    const Generated g = generators::generate("augment-demo", {{"k", std::to_string(k)}}, seed);
    ASSERT_EQ(g.pslg.segments.size(), static_cast<std::size_t>(k + 4));
    expect_valid(g.pslg);
    EXPECT_EQ(g.auto_params, (std::vector<std::string>{"angles", "lengths"}));
  }
}

}  // namespace
}  // namespace drlab::generators
