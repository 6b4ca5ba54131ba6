// Each family's default output: a valid PSLG with the property the thesis states for it.
// (Suites are named generators* so that `ctest -R generators` selects them.)
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "engine/kernel/predicates.h"
#include "engine/inspect/pslg_metrics.h"
#include "engine/kernel/validate.h"
#include "generators/geometry.h"
#include "generators/registry.h"

namespace drlab::generators {
namespace {

constexpr double kTol = 1e-12;  // radians, for angles built from cos/sin of the stated angle

double deg(double r) { return degrees(r); }

void expect_valid(const Pslg& g) {
  const Diagnostics d = kernel::validate_pslg(g);
  EXPECT_TRUE(d.empty()) << d.str();
}

TEST(generatorsFamilies, EveryFamilyDefaultIsValid) {
  for (const FamilyInfo& f : families()) {
    SCOPED_TRACE(f.name);
    const Generated g = generators::generate(f.name, {}, 0);
    expect_valid(g.pslg);
    EXPECT_FALSE(g.pslg.points.empty());
  }
}

TEST(generatorsFamilies, PingPongEndpointEncroachesFirstSegment) {
  const Generated g = generators::generate("ping-pong", {});
  const auto& P = g.pslg.points;
  const Point2 x = P[0], y = P[1], z = P[2];
  EXPECT_NEAR(angle_at(x, y, z), radians(27), kTol);
  EXPECT_EQ(distance(x, y), 1.0);
  EXPECT_NEAR(distance(x, z), 0.7, 1e-15);
  // Figure 5(b): the endpoint of S1 encroaches S0 (exact predicate, closed diametral disc) ...
  EXPECT_TRUE(kernel::encroaches(z, x, y, kernel::DiametralDisc::Open));
  EXPECT_EQ(kernel::diametral(x, z, y), kernel::Sign::Negative);  // strictly inside
  // ... and Figure 5(c): the midpoint of S0 encroaches S1; then the picture is halved.
  EXPECT_TRUE(kernel::encroaches(0.5 * y, x, z, kernel::DiametralDisc::Open));
  EXPECT_TRUE(kernel::encroaches(0.5 * z, x, 0.5 * y, kernel::DiametralDisc::Open));
  EXPECT_TRUE(g.properties["hull_condition"].get<bool>());  // the box is on by default
  EXPECT_EQ(g.pslg.segments.size(), 6u);
}

TEST(generatorsFamilies, PingPongWithoutBoxIsTheBareFigure) {
  const Generated g = generators::generate("ping-pong", {{"box", "false"}});
  EXPECT_EQ(g.pslg.points.size(), 3u);
  EXPECT_EQ(g.pslg.segments.size(), 2u);
  EXPECT_TRUE(kernel::encroaches(g.pslg.points[2], g.pslg.points[0], g.pslg.points[1], kernel::DiametralDisc::Open));
}

TEST(generatorsFamilies, SpiralLastEndpointEncroachesFirstSegment) {
  const Generated g = generators::generate("spiral", {});
  const auto& P = g.pslg.points;
  const Point2 o = P[0];
  const int k = 7;
  ASSERT_GE(P.size(), 8u);
  // Equal separations 2 pi/7 > pi/4 and a geometric progression of lengths.
  const double r = g.params["ratio"].get<double>();
  for (int i = 0; i < k; ++i) {
    const Point2 a = P[1 + i], b = P[1 + (i + 1) % k];
    EXPECT_NEAR(angle_at(o, a, b), 2 * kPi / k, kTol) << i;
    if (i + 1 < k) {
      EXPECT_NEAR(distance(o, b) / distance(o, a), r, 1e-14) << i;
    }
  }
  EXPECT_GT(2 * kPi / k, kPi / 4);
  // Figure 6(b): an endpoint of S6 encroaches S0 (exact).
  EXPECT_TRUE(kernel::encroaches(P[k], o, P[1], kernel::DiametralDisc::Open));
  // The cycle: the midpoint of S_i encroaches S_{i+1}; that of S6 the half of S0.
  for (int i = 0; i + 1 < k; ++i) EXPECT_TRUE(kernel::encroaches(0.5 * P[1 + i], o, P[2 + i], kernel::DiametralDisc::Open)) << i;
  EXPECT_TRUE(kernel::encroaches(0.5 * P[k], o, 0.5 * P[1], kernel::DiametralDisc::Open));
  EXPECT_TRUE(g.properties["hull_condition"].get<bool>());
}

TEST(generatorsFamilies, RecursionOneAnglesAndLengths) {
  const Generated g = generators::generate("recursion-1", {});
  const auto& P = g.pslg.points;
  const double eps = 1e-3;
  const Point2 o = P[0];
  EXPECT_EQ(distance(o, P[1]), 1.0);
  for (int i = 1; i <= 6; ++i) EXPECT_NEAR(distance(o, P[1 + i]), std::pow(2.0, -i / 2.0) + eps, 1e-15) << i;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(angle_at(o, P[1 + i], P[2 + i]), kPi / 4, kTol) << i;
  EXPECT_NEAR(angle_at(o, P[7], P[1]), kPi / 2, kTol);  // S6 and S0
  // |S6| = 1/8 + eps, and the consecutive length ratios (|Si| - eps)/(|Si+1| - eps) = sqrt 2.
  EXPECT_NEAR(distance(o, P[7]), 0.125 + eps, 1e-15);
  for (int i = 1; i < 6; ++i)
    EXPECT_NEAR((distance(o, P[1 + i]) - eps) / (distance(o, P[2 + i]) - eps), std::sqrt(2.0), 1e-12) << i;
  // The midpoint chain of Figure 7(a), exactly.
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(kernel::encroaches(0.5 * P[1 + i], o, P[2 + i], kernel::DiametralDisc::Open)) << i;
  EXPECT_NEAR(g.properties["skinny_angle_bound_deg"].get<double>(), deg(std::asin((1 + 8 * eps) / std::sqrt(73.0))),
              1e-12);
}

TEST(generatorsFamilies, RecursionTwoAngleAndRatio) {
  const Generated g = generators::generate("recursion-2", {});
  const auto& P = g.pslg.points;
  const double eps = 1e-3;
  const Point2 o = P[0], y = P[1], z = P[2];
  EXPECT_NEAR(angle_at(o, y, z), 7 * kPi / 12 - eps, kTol);
  EXPECT_NEAR(distance(o, y) / distance(o, z), std::sqrt(2.0), 1e-14);
  // The angle opposite S1 is pi/6 + O(eps), and the circumcenter encroaches the longer S0.
  EXPECT_NEAR(angle_at(y, o, z), kPi / 6, 10 * eps);
  EXPECT_GT(distance(o, y), distance(o, z));
  EXPECT_TRUE(kernel::encroaches(circumcenter(o, y, z), o, y, kernel::DiametralDisc::Open));
  EXPECT_TRUE(g.properties["circumcenter_encroaches_s0"].get<bool>());
}

TEST(generatorsFamilies, FanAngleIsPiOverN) {
  const Generated g = generators::generate("fan", {});
  const auto& P = g.pslg.points;
  const int n = 34;
  ASSERT_GE(P.size(), static_cast<std::size_t>(n + 3));
  const Point2 o = P[0];
  for (int i = 0; i < n; ++i) EXPECT_NEAR(angle_at(o, P[1 + i], P[2 + i]), kPi / n, kTol) << i;
  for (int i = 0; i <= n; ++i) EXPECT_NEAR(distance(o, P[1 + i]), 1.0, 1e-15) << i;
  EXPECT_EQ(P[1], (Point2{1, 0}));
  EXPECT_EQ(P[1 + n], (Point2{-1, 0}));
  EXPECT_EQ(P[n + 2], (Point2{0.501, -0.001}));
  EXPECT_EQ(g.pslg.segments.size(), static_cast<std::size_t>(n + 1 + 4));
  EXPECT_NEAR(g.properties["theta_star_deg"].get<double>(), 180.0 / n, 1e-10);
  EXPECT_TRUE(g.properties["hull_condition"].get<bool>());
  // Without the box, the isolated point p lies outside the half disc: 2.2.1(d) fails.
  EXPECT_FALSE(generators::generate("fan", {{"box", "false"}}).properties["hull_condition"].get<bool>());
}

TEST(generatorsFamilies, SliverPairAngle) {
  const Generated g = generators::generate("sliver-pair", {});
  const auto& P = g.pslg.points;
  EXPECT_NEAR(angle_at(P[0], P[1], P[2]), radians(5), kTol);
  EXPECT_NEAR(g.properties["theta_star_deg"].get<double>(), 5.0, 1e-10);
  EXPECT_EQ(distance(P[0], P[1]), 1.0);
  EXPECT_NEAR(distance(P[0], P[2]), 1.0, 1e-15);
}

TEST(generatorsFamilies, SmallAngleFanHasRequestedGaps) {
  const Generated g = generators::generate("small-angle-fan", {{"angles", "1,2,3"}, {"m", "4"}, {"lengths", "1,0.5,0.7,0.9"}});
  const auto& P = g.pslg.points;
  EXPECT_NEAR(angle_at(P[0], P[1], P[2]), radians(1), kTol);
  EXPECT_NEAR(angle_at(P[0], P[2], P[3]), radians(2), kTol);
  EXPECT_NEAR(angle_at(P[0], P[3], P[4]), radians(3), kTol);
  EXPECT_NEAR(g.properties["theta_star_deg"].get<double>(), 1.0, 1e-10);
  EXPECT_TRUE(g.properties["hull_condition"].get<bool>());
}

TEST(generatorsFamilies, LakeDefaultReproducesSuperiorStatistics) {
  const Generated g = generators::generate("lake", {}, 0);
  EXPECT_EQ(g.pslg.points.size(), 522u);
  EXPECT_EQ(g.pslg.segments.size(), 522u);
  EXPECT_EQ(g.pslg.holes.size(), 6u);
  const std::vector<AngleAt> angles = vertex_angles(g.pslg);
  EXPECT_EQ(angles.size(), 522u);  // every vertex has two segments
  std::size_t at = 0;
  double other = kPi;
  for (const AngleAt& a : angles) {
    if (std::fabs(deg(a.angle) - 15.02) <= 1e-9) ++at;
    else other = std::min(other, a.angle);
  }
  EXPECT_EQ(at, 1u);
  EXPECT_GT(deg(other), 15.02);
  EXPECT_NEAR(g.properties["theta_star_deg"].get<double>(), 15.02, 1e-9);
  // A second measurement, by the kernel's own (independent) code for `drlab info`.
  EXPECT_NEAR(inspect::pslg_info(g.pslg)["min_input_angle"]["degrees"].get<double>(), 15.02, 1e-9);
  expect_valid(g.pslg);  // in particular no crossing
}

TEST(generatorsFamilies, LakeManyCorners) {
  const Generated g = generators::generate("lake", {{"corners", "5"}, {"theta", "7.5"}, {"vertices", "300"}}, 3);
  std::size_t at = 0;
  for (const AngleAt& a : vertex_angles(g.pslg)) at += std::fabs(deg(a.angle) - 7.5) <= 1e-9;
  EXPECT_EQ(at, 5u);
  EXPECT_EQ(g.pslg.points.size(), 300u);
}

TEST(generatorsFamilies, SpiralMeshIsATriangulationWithMinimumAngleAlpha) {
  for (int n : {4, 6, 10, 34, 100}) {
    SCOPED_TRACE(n);
    const Generated g = generators::generate("spiral-mesh", {{"n", std::to_string(n)}});
    ASSERT_TRUE(g.mesh.has_value());
    const TriMesh& m = *g.mesh;
    const double alpha = kPi / n;
    EXPECT_EQ(m.points.size(), static_cast<std::size_t>(n + 2));
    EXPECT_EQ(m.triangles.size(), static_cast<std::size_t>(n));
    double lo = kPi;
    std::map<std::pair<Index, Index>, int> edge_use;
    for (const auto& t : m.triangles) {
      // Counter-clockwise, non-degenerate (exact).
      EXPECT_EQ(kernel::orient2d(m.points[t.v[0]], m.points[t.v[1]], m.points[t.v[2]]), kernel::Sign::Positive);
      for (int k = 0; k < 3; ++k) {
        lo = std::min(lo, angle_at(m.points[t.v[k]], m.points[t.v[(k + 1) % 3]], m.points[t.v[(k + 2) % 3]]));
        ++edge_use[std::minmax(t.v[k], t.v[(k + 1) % 3])];
      }
    }
    EXPECT_NEAR(lo, alpha, 1e-12);
    // Every edge in one or two triangles; the used edges are exactly the mesh segments;
    // Euler: V - E + F = 1 for a triangulated disc.
    std::set<std::pair<Index, Index>> segs;
    for (const Segment& s : m.segments) segs.insert(std::minmax(s.a, s.b));
    EXPECT_EQ(segs.size(), edge_use.size());
    int boundary = 0;
    for (const auto& [e, uses] : edge_use) {
      EXPECT_TRUE(segs.count(e));
      EXPECT_TRUE(uses == 1 || uses == 2);
      boundary += uses == 1;
    }
    EXPECT_EQ(static_cast<long>(m.points.size()) - static_cast<long>(edge_use.size()) +
                  static_cast<long>(m.triangles.size()),
              1);
    EXPECT_EQ(boundary, n + 2);  // the chain q0..qn and the spokes (p, q0), (p, qn)
    // Triangles do not overlap: the angles at p sum to pi (a fan about p, counter-clockwise).
    double at_p = 0;
    for (const auto& t : m.triangles) at_p += angle_at(m.points[0], m.points[t.v[1]], m.points[t.v[2]]);
    EXPECT_NEAR(at_p, kPi, 1e-12);
    // Definition 7.3.1: |p q_i| = (2 cos alpha)^-i, polar angle alpha i; q_n at angle pi exactly.
    for (int i = 0; i <= n; ++i)
      EXPECT_NEAR(distance(m.points[0], m.points[1 + i]) / std::pow(2 * std::cos(alpha), -i), 1.0, 1e-12) << i;
    EXPECT_EQ(m.points[1 + n].y, 0.0);
    EXPECT_LT(m.points[1 + n].x, 0.0);
    expect_valid(g.pslg);
  }
}

TEST(generatorsFamilies, AugmentDemoHasTwoCollectionsAndUnequalLengths) {
  const Generated g = generators::generate("augment-demo", {});
  const auto& P = g.pslg.points;
  std::set<double> lengths;
  for (int i = 1; i <= 5; ++i) lengths.insert(distance(P[0], P[i]));
  EXPECT_EQ(lengths.size(), 5u);
  EXPECT_EQ(g.properties["collections_pi_over_3"], nlohmann::json::parse("[[0,1,2],[3,4]]"));
}

TEST(generatorsFamilies, GridIsALattice) {
  const Generated g = generators::generate("grid", {{"k", "5"}});
  EXPECT_EQ(g.pslg.points.size(), 4u + 25u);
  EXPECT_EQ(g.pslg.segments.size(), 4u);
  // Every unit cell of the generated lattice is an exactly cocircular quadruple: find each
  // cell's four corners among the generated points and test them exactly.
  std::set<std::pair<double, double>> pts;
  for (const Point2& p : g.pslg.points) pts.insert({p.x, p.y});
  int cells = 0;
  for (const Point2& p : g.pslg.points) {
    const double s = 1.0;  // the default spacing
    const Point2 b{p.x + s, p.y}, c{p.x + s, p.y + s}, d{p.x, p.y + s};
    if (!pts.count({b.x, b.y}) || !pts.count({c.x, c.y}) || !pts.count({d.x, d.y})) continue;
    EXPECT_EQ(kernel::incircle(p, b, c, d), kernel::Sign::Zero);
    ++cells;
  }
  EXPECT_GE(cells, 16);  // the 5x5 lattice has 4x4 unit cells
  const Generated h = generators::generate("grid", {{"k", "5"}, {"boundary_points", "true"}});
  EXPECT_EQ(h.pslg.points.size(), 49u);
  EXPECT_EQ(h.pslg.segments.size(), 24u);
  expect_valid(h.pslg);
  EXPECT_TRUE(h.properties["hull_condition"].get<bool>());
}

}  // namespace
}  // namespace drlab::generators
