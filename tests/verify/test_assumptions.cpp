// The input assumptions of the thesis classified with witnesses (verify/hypotheses/assumptions.h): for
// each assumption and each of its parts, a hand-built PSLG that satisfies it and one that
// violates that part, with the witness (1-based ids, as the file numbers them) and the value.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/io.h"
#include "tests/shared_data.h"
#include "verify/hypotheses/assumptions.h"

namespace {

using drlab::Pslg;
using nlohmann::json;

// Points and segments (0-based pairs here; the report numbers them from 1, the default).
Pslg make(std::vector<drlab::Point2> pts, const std::vector<std::pair<int, int>>& segs) {
  Pslg g;
  g.points = std::move(pts);
  for (auto [a, b] : segs) g.segments.push_back({static_cast<drlab::Index>(a), static_cast<drlab::Index>(b), 0});
  return g;
}
// A closed polygon through the points in order.
Pslg polygon(std::vector<drlab::Point2> pts) {
  std::vector<std::pair<int, int>> s;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) s.push_back({i, (i + 1) % static_cast<int>(pts.size())});
  return make(std::move(pts), s);
}

const json& assumption(const json& r, const std::string& name) {
  for (const auto& a : r.at("assumptions"))
    if (a.at("name") == name) return a;
  throw std::logic_error("no " + name);
}
// The part whose condition starts with `prefix`, e.g. "(a)" or "Assumption 2.2.1".
const json& part(const json& r, const std::string& name, const std::string& prefix) {
  for (const auto& p : assumption(r, name).at("parts"))
    if (p.at("condition").get<std::string>().rfind(prefix, 0) == 0) return p;
  throw std::logic_error("no part " + prefix + " of " + name);
}
bool holds(const json& r, const std::string& name, const std::string& prefix) {
  return part(r, name, prefix).at("holds").get<bool>();
}
bool theorem(const json& r, const std::string& name) {
  for (const auto& t : r.at("theorems"))
    if (t.at("name") == name) return t.at("input_hypotheses_hold").get<bool>();
  throw std::logic_error("no theorem " + name);
}

const std::vector<drlab::Point2> kSquare = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

// theta* >= 90 degrees is decided exactly (section-7.4-optimality's "non-acute input"): a corner
// acute by 1e-17 radians reads as exactly 90.0 degrees in double, and is acute.
TEST(Assumptions, NonAcuteIsDecidedExactlyNotFromTheReadingInDegrees) {
  const json square = drlab::verify::classify_assumptions(polygon(kSquare));
  EXPECT_TRUE(square.at("theta_star_non_acute").get<bool>());
  const json r = drlab::verify::classify_assumptions(polygon({{0, 0}, {1, 0}, {1, 1}, {1e-17, 1}}));
  EXPECT_EQ(r.at("theta_star_deg").get<double>(), 90.0) << r.at("theta_star").dump();  // the reading
  EXPECT_FALSE(r.at("theta_star_non_acute").get<bool>()) << r.at("theta_star").dump();
}

TEST(Assumptions, TheSquareSatisfiesEverything) {
  const json r = drlab::verify::classify_assumptions(polygon(kSquare));
  EXPECT_DOUBLE_EQ(r.at("theta_star_deg").get<double>(), 90.0);
  EXPECT_EQ(r.at("max_degree").at("degree"), 2);
  for (const char* a : {"Assumption 2.2.1", "Assumption 3.2.1", "Assumption 3.3.3", "Assumption 5.4.1"}) {
    EXPECT_TRUE(assumption(r, a).at("holds").get<bool>()) << a << r.dump(1);
    EXPECT_TRUE(assumption(r, a).at("exact").get<bool>()) << a;
  }
  EXPECT_EQ(assumption(r, "Assumption 2.2.1").at("parts").size(), 4u);
  EXPECT_EQ(part(r, "Assumption 3.2.1", "(b)").at("witness").at("degree"), 2);
  EXPECT_EQ(part(r, "Assumption 3.2.1", "(c)").at("vertices_checked"), 0);  // no vertex with only acute angles
  for (const char* t : {"Theorem 3.2.7", "Theorem 3.3.8", "Theorem 5.4.4", "Corollary 5.6.1", "Corollary 5.7.3"})
    EXPECT_TRUE(theorem(r, t)) << t;
}

// --- Assumption 2.2.1 --------------------------------------------------------------------

TEST(Assumptions, A221aSegmentEndpointOutsideP) {
  Pslg g = polygon(kSquare);
  g.segments.push_back({0, 7, 0});  // point 8 does not exist
  const json r = drlab::verify::classify_assumptions(g);
  const json& a = part(r, "Assumption 2.2.1", "(a)");
  EXPECT_FALSE(a.at("holds").get<bool>());
  EXPECT_EQ(a.at("witness").at("segment"), 5);
  EXPECT_EQ(a.at("witness").at("endpoints"), json({1, 8}));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(b)"));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(c)"));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(d)"));
  EXPECT_FALSE(theorem(r, "Theorem 3.2.7"));  // every assumption includes 2.2.1
}

TEST(Assumptions, A221bPointOnTheInteriorOfASegment) {
  std::vector<drlab::Point2> pts = kSquare;
  pts.push_back({0.5, 0});  // on segment 1, (0,0)-(1,0), and no segment ends there
  const json r = drlab::verify::classify_assumptions(polygon(kSquare));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(b)"));
  Pslg g = polygon(kSquare);
  g.points = pts;
  const json bad = drlab::verify::classify_assumptions(g);
  const json& b = part(bad, "Assumption 2.2.1", "(b)");
  EXPECT_FALSE(b.at("holds").get<bool>());
  EXPECT_EQ(b.at("witness").at("vertex"), 5);
  EXPECT_EQ(b.at("witness").at("segment"), 1);
  EXPECT_EQ(b.at("violations"), 1);
  EXPECT_TRUE(holds(bad, "Assumption 2.2.1", "(a)"));
  EXPECT_TRUE(holds(bad, "Assumption 2.2.1", "(c)"));
  EXPECT_TRUE(holds(bad, "Assumption 2.2.1", "(d)"));  // segment 1 still covers that hull edge
}

TEST(Assumptions, A221cCrossingDiagonals) {
  Pslg one = polygon(kSquare);
  one.segments.push_back({0, 2, 0});  // one diagonal: fine
  EXPECT_TRUE(holds(drlab::verify::classify_assumptions(one), "Assumption 2.2.1", "(c)"));
  Pslg two = one;
  two.segments.push_back({1, 3, 0});  // the other crosses it at (1/2, 1/2)
  const json r = drlab::verify::classify_assumptions(two);
  const json& c = part(r, "Assumption 2.2.1", "(c)");
  EXPECT_FALSE(c.at("holds").get<bool>());
  EXPECT_EQ(c.at("witness").at("segments"), json({5, 6}));
  EXPECT_EQ(c.at("witness").at("kind"), "cross");
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(a)"));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(b)"));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(d)"));
}

TEST(Assumptions, A221cOverlappingCollinearSegments) {
  // (0,0)-(2,0) and (1,0)-(3,0): the second's endpoint (1,0) is on the first, and they share [1,2].
  const json r = drlab::verify::classify_assumptions(make({{0, 0}, {2, 0}, {1, 0}, {3, 0}}, {{0, 1}, {2, 3}}));
  const json& c = part(r, "Assumption 2.2.1", "(c)");
  EXPECT_FALSE(c.at("holds").get<bool>());
  EXPECT_EQ(c.at("witness").at("kind"), "overlap");
  // Collinear segments meeting end to end are fine.
  const json ok = drlab::verify::classify_assumptions(make({{0, 0}, {1, 0}, {3, 0}}, {{0, 1}, {1, 2}}));
  EXPECT_TRUE(holds(ok, "Assumption 2.2.1", "(c)"));
  EXPECT_TRUE(holds(ok, "Assumption 2.2.1", "(d)"));  // the hull of collinear points is the segment
}

TEST(Assumptions, A221dTheHullOfAnOpenPolylineIsNotCovered) {
  const json r = drlab::verify::classify_assumptions(make({{0, 0}, {1, 0}, {1, 1}}, {{0, 1}, {1, 2}}));
  const json& d = part(r, "Assumption 2.2.1", "(d)");
  EXPECT_FALSE(d.at("holds").get<bool>());
  EXPECT_EQ(d.at("witness").at("uncovered"), json({3, 1}));  // the hull edge (1,1) -> (0,0)
  EXPECT_EQ(d.at("violations"), 1);
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(a)"));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(b)"));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(c)"));
  for (const char* t : {"Theorem 3.2.7", "Theorem 3.3.8", "Corollary 5.6.1", "Corollary 5.7.3", "Corollary 6.1.6"})
    EXPECT_FALSE(theorem(r, t)) << t;
}

TEST(Assumptions, A221dHullEdgeCoveredByCollinearPiecesAndInteriorPointsIgnored) {
  // A square with the bottom edge in two pieces and a point inside: still covered.
  Pslg g = make({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}}, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}});
  EXPECT_TRUE(holds(drlab::verify::classify_assumptions(g), "Assumption 2.2.1", "(d)"));
  g.segments.erase(g.segments.begin() + 1);  // drop (0.5,0)-(1,0)
  const json r = drlab::verify::classify_assumptions(g);
  const json& d = part(r, "Assumption 2.2.1", "(d)");
  EXPECT_FALSE(d.at("holds").get<bool>());
  EXPECT_EQ(d.at("witness").at("uncovered"), json({2, 3}));
}

// --- Assumption 3.2.1 --------------------------------------------------------------------

TEST(Assumptions, A321aAWedgeBelowPiOver4) {
  // The triangle (0,0), (4,0), (4,1): angle atan(1/4) = 14.04 degrees at vertex 1.
  const json r = drlab::verify::classify_assumptions(polygon({{0, 0}, {4, 0}, {4, 1}}));
  EXPECT_NEAR(r.at("theta_star_deg").get<double>(), std::atan(0.25) * 180 / M_PI, 1e-12);
  const json& a = part(r, "Assumption 3.2.1", "(a)");
  EXPECT_FALSE(a.at("holds").get<bool>());
  EXPECT_EQ(a.at("witness").at("vertex"), 1);
  EXPECT_EQ(a.at("witness").at("segments"), json({1, 3}));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "Assumption 2.2.1"));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(b)"));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(c)"));
  EXPECT_FALSE(theorem(r, "Theorem 3.2.7"));
}

// theta* is searched in double first and compared exactly only near the double minimum: the
// witness must still be the exact smallest angle when two angles differ by far less than the
// double search could tell. Two triangles, the first with its smallest angle atan(1/4) at
// (0, 0), the second (later in the order) with its apex one ulp lower, so its angle at (10, 0)
// smaller by about 1e-17 radians.
TEST(Assumptions, ThetaStarIsTheExactMinimumAmongAnglesCloserThanDoublesTell) {
  Pslg g = polygon({{0, 0}, {4, 0}, {4, 1}});
  const auto second = static_cast<drlab::Index>(g.points.size());
  g.points.insert(g.points.end(), {{10, 0}, {14, 0}, {14, std::nextafter(1.0, 0.0)}});
  for (drlab::Index i = 0; i < 3; ++i) g.segments.push_back({second + i, second + (i + 1) % 3, 0});
  const json r = drlab::verify::classify_assumptions(g);
  EXPECT_EQ(r.at("theta_star").at("vertex"), static_cast<long long>(second) + 1);  // (10, 0), 1-based
  // And with the second one ulp larger, the first triangle's angle is the minimum.
  g.points[second + 2].y = std::nextafter(1.0, 2.0);
  const json r2 = drlab::verify::classify_assumptions(g);
  EXPECT_EQ(r2.at("theta_star").at("vertex"), 1);  // (0, 0)
}

TEST(Assumptions, A321aExactlyPiOver4Holds) {
  // The right isosceles triangle: 45 degrees exactly at (1,1) (2 dot^2 = |u|^2 |v|^2), decided exactly.
  const json r = drlab::verify::classify_assumptions(polygon({{0, 0}, {1, 0}, {1, 1}}));
  EXPECT_DOUBLE_EQ(r.at("theta_star_deg").get<double>(), 45.0);
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(a)"));
  // The same with the apex nudged by one ulp below 45 degrees fails.
  const json nudged = drlab::verify::classify_assumptions(polygon({{0, 0}, {1, 0}, {1, std::nextafter(1.0, 0.0)}}));
  EXPECT_FALSE(holds(nudged, "Assumption 3.2.1", "(a)"));
}

// Eight spokes at 45 degrees around (0,0) inside the square [-1,1]^2 with its edges split at the
// spokes' ends: theta* = 45 exactly, but the centre has degree 8 > 7. (Degree 8 with theta* >= 45
// forces eight angles of exactly 45, so (c) fails with it: (b) cannot fail alone.)
TEST(Assumptions, A321bDegreeEight) {
  std::vector<drlab::Point2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  std::vector<std::pair<int, int>> s;
  for (int i = 1; i <= 8; ++i) s.push_back({0, i});
  for (int i = 1; i <= 8; ++i) s.push_back({i, i % 8 + 1});
  const json r = drlab::verify::classify_assumptions(make(pts, s));
  EXPECT_DOUBLE_EQ(r.at("theta_star_deg").get<double>(), 45.0);
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(d)"));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(a)"));
  const json& b = part(r, "Assumption 3.2.1", "(b)");
  EXPECT_FALSE(b.at("holds").get<bool>());
  EXPECT_EQ(b.at("witness").at("vertex"), 1);
  EXPECT_EQ(b.at("witness").at("degree"), 8);
  EXPECT_EQ(b.at("witness").at("bound"), 7);
  const json& c = part(r, "Assumption 3.2.1", "(c)");
  EXPECT_FALSE(c.at("holds").get<bool>());
  EXPECT_EQ(c.at("witness").at("vertex"), 1);
  EXPECT_DOUBLE_EQ(c.at("witness").at("product").get<double>(), 16.0);  // (2 cos 45)^8
  EXPECT_EQ(c.at("witness").at("product_squared_exact"), "256");
}

// Seven spokes at 0, 45, 90, 135, 180, 240, 300 degrees, and the polygon through their ends:
// theta* = 45, degree 7 <= 7, every angle at the centre acute, and the product
// (2 cos 45)^4 (2 cos 60)^3 = 4 > 2: (c) fails alone.
TEST(Assumptions, A321cCosineProduct) {
  const double h = std::sqrt(3.0) / 2;
  std::vector<drlab::Point2> ring = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-0.5, -h}, {0.5, -h}};
  auto star = [](const std::vector<drlab::Point2>& ring) {
    std::vector<drlab::Point2> pts = {{0, 0}};
    pts.insert(pts.end(), ring.begin(), ring.end());
    const int k = static_cast<int>(ring.size());
    std::vector<std::pair<int, int>> s;
    for (int i = 1; i <= k; ++i) s.push_back({0, i});
    for (int i = 1; i <= k; ++i) s.push_back({i, i % k + 1});
    return make(pts, s);
  };
  const json r = drlab::verify::classify_assumptions(star(ring));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "Assumption 2.2.1"));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(a)"));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(b)"));
  EXPECT_EQ(r.at("max_degree").at("degree"), 7);
  const json& c = part(r, "Assumption 3.2.1", "(c)");
  EXPECT_FALSE(c.at("holds").get<bool>()) << r.dump(1);
  EXPECT_EQ(c.at("witness").at("vertex"), 1);
  EXPECT_EQ(c.at("witness").at("degree"), 7);
  EXPECT_NEAR(c.at("witness").at("product").get<double>(), 4.0, 1e-9);
  EXPECT_EQ(c.at("vertices_checked"), 1);
  // Six spokes at 60 degrees (Corollary 3.2.3: automatic): product (2 cos 60)^6 = 1.
  const json hex = drlab::verify::classify_assumptions(star({{1, 0}, {0.5, h}, {-0.5, h}, {-1, 0}, {-0.5, -h}, {0.5, -h}}));
  const json& c6 = part(hex, "Assumption 3.2.1", "(c)");
  EXPECT_TRUE(c6.at("holds").get<bool>());
  EXPECT_EQ(c6.at("vertices_checked"), 1);
  EXPECT_NEAR(c6.at("witness").at("product").get<double>(), 1.0, 1e-9);
  EXPECT_TRUE(assumption(hex, "Assumption 3.2.1").at("holds").get<bool>());
}

// --- Assumption 3.3.3 --------------------------------------------------------------------

TEST(Assumptions, A333CaseCSmallAngleNeedsEssentialRatioOne) {
  // (0,0),(5,0),(4,3): 36.87 degrees at vertex 1 between lengths 5 and 5: ess = 1; the other
  // two angles are 71.57 (case (a)).
  const json ok = drlab::verify::classify_assumptions(polygon({{0, 0}, {5, 0}, {4, 3}}));
  EXPECT_TRUE(holds(ok, "Assumption 3.3.3", "(a)")) << ok.dump(1);
  EXPECT_TRUE(theorem(ok, "Theorem 3.3.8"));
  EXPECT_FALSE(theorem(ok, "Theorem 3.2.7"));  // theta* < 45
  // (0,0),(4,0),(4,1): 14.04 degrees between lengths 4 and sqrt 17.
  const json bad = drlab::verify::classify_assumptions(polygon({{0, 0}, {4, 0}, {4, 1}}));
  const json& a = part(bad, "Assumption 3.3.3", "(a)");
  EXPECT_FALSE(a.at("holds").get<bool>());
  EXPECT_EQ(a.at("witness").at("vertex"), 1);
  EXPECT_EQ(a.at("witness").at("case"), "(c)");
  EXPECT_EQ(a.at("witness").at("segments"), json({1, 3}));
  // ess(4, sqrt 17) squared = (16/17) * 4 = 64/17.
  EXPECT_EQ(a.at("witness").at("ess_squared_exact"), "64/17");
  EXPECT_NEAR(a.at("witness").at("ess").get<double>(), std::sqrt(64.0 / 17), 1e-12);
  EXPECT_NEAR(a.at("witness").at("ess_minus_1").get<double>(), std::sqrt(64.0 / 17) - 1, 1e-12);
  EXPECT_NEAR(a.at("witness").at("two_minus_ess").get<double>(), 2 - std::sqrt(64.0 / 17), 1e-12);
  EXPECT_FALSE(theorem(bad, "Theorem 3.3.8"));
}

TEST(Assumptions, A333CaseBMiddleAngleNeedsRatioBetween2CosAnd1OverCos) {
  // At (0,0): u = (1.75, 0), v = (1, 1.5), 56.31 degrees; the window is [2 cos, 1/cos] =
  // [1.109, 1.803] and ess = sqrt(3.25/3.0625) = 1.030 is below it. The other two angles are
  // 63.43 and 60.26 (case (a)).
  const json bad = drlab::verify::classify_assumptions(polygon({{0, 0}, {1.75, 0}, {1, 1.5}}));
  const json& a = part(bad, "Assumption 3.3.3", "(a)");
  EXPECT_FALSE(a.at("holds").get<bool>()) << bad.dump(1);
  EXPECT_EQ(a.at("violations"), 1);
  EXPECT_EQ(a.at("witness").at("vertex"), 1);
  EXPECT_EQ(a.at("witness").at("case"), "(b)");
  EXPECT_NEAR(a.at("witness").at("allowed")[0].get<double>(), 2 / std::sqrt(3.25), 1e-12);
  EXPECT_NEAR(a.at("witness").at("allowed")[1].get<double>(), std::sqrt(3.25), 1e-12);
  // u = (1.25, 0): ess = 2 sqrt(1.5625 / 3.25) = 1.387, inside the window (an open wedge: only
  // part (a) is asserted, the hull is not covered).
  const json in = drlab::verify::classify_assumptions(make({{0, 0}, {1.25, 0}, {1, 1.5}}, {{0, 1}, {0, 2}}));
  EXPECT_TRUE(holds(in, "Assumption 3.3.3", "(a)"));
  EXPECT_FALSE(holds(in, "Assumption 3.3.3", "Assumption 2.2.1"));
  // u = (1, 0): ess = sqrt 3.25 = 1/cos exactly, the window's closed end.
  const json edge = drlab::verify::classify_assumptions(make({{0, 0}, {1, 0}, {1, 1.5}}, {{0, 1}, {0, 2}}));
  EXPECT_TRUE(holds(edge, "Assumption 3.3.3", "(a)"));
  // (0,0),(5,0),(3,4): 53.13 degrees between equal lengths, ess = 1; other angles 63.43.
  EXPECT_TRUE(assumption(drlab::verify::classify_assumptions(polygon({{0, 0}, {5, 0}, {3, 4}})), "Assumption 3.3.3")
                  .at("holds")
                  .get<bool>());
}

// --- Assumption 5.4.1 --------------------------------------------------------------------

TEST(Assumptions, A541PowersOfTwoAtRightAngles) {
  const json ok = drlab::verify::classify_assumptions(polygon({{0, 0}, {1, 0}, {1, 2}, {0, 2}}));
  EXPECT_TRUE(assumption(ok, "Assumption 5.4.1").at("holds").get<bool>());
  EXPECT_TRUE(theorem(ok, "Corollary 5.6.1"));
  const json bad = drlab::verify::classify_assumptions(polygon({{0, 0}, {1, 0}, {1, 3}, {0, 3}}));
  const json& a = part(bad, "Assumption 5.4.1", "(a)");
  EXPECT_FALSE(a.at("holds").get<bool>());
  EXPECT_EQ(a.at("violations"), 4);  // every corner
  EXPECT_EQ(a.at("pairs"), 4);
  // The witness is the first violation: vertex 1, segments 1 (length 1) and 4 (length 3),
  // in counter-clockwise order from direction (1, 0).
  EXPECT_EQ(a.at("witness").at("vertex"), 1);
  EXPECT_EQ(a.at("witness").at("segments"), json({1, 4}));
  EXPECT_EQ(a.at("witness").at("squared_ratio_exact"), "1/9");
  EXPECT_NEAR(a.at("witness").at("log2_ratio").get<double>(), -std::log2(3.0), 1e-12);
  EXPECT_NEAR(a.at("witness").at("deviation").get<double>(), 2 - std::log2(3.0), 1e-12);
  EXPECT_NEAR(a.at("max_deviation").at("deviation").get<double>(), 2 - std::log2(3.0), 1e-12);
  EXPECT_TRUE(holds(bad, "Assumption 5.4.1", "Assumption 2.2.1"));
  EXPECT_FALSE(theorem(bad, "Corollary 5.6.1"));
  EXPECT_FALSE(theorem(bad, "Theorem 5.4.4"));
  EXPECT_TRUE(theorem(bad, "Theorem 3.3.8"));  // 90 degrees: case (a) of Definition 3.3.2
}

// The double filters of Assumption 5.4.1 (assumptions.cpp: approx_ratio, may_be_power_of_4,
// approx_deviation) decide nothing themselves. A ratio an ulp from a power of four is a
// violation, one exactly a power is not; and the largest deviation is the exact largest even
// where the next one differs from it by 2^-40 / ln 2 (far below what the doubles' readings
// alone would order safely, so both are decided exactly) and comes after it.
TEST(Assumptions, A541NearPowersAndNearTiesAreDecidedExactly) {
  const double two_ulp_up = std::nextafter(2.0, 4.0);  // 2 (1 + 2^-52)
  const json exact_power = drlab::verify::classify_assumptions(make({{0, 0}, {1, 0}, {0, 2}}, {{0, 1}, {0, 2}}));
  EXPECT_TRUE(holds(exact_power, "Assumption 5.4.1", "(a)")) << exact_power.dump(1);
  const json off_by_an_ulp = drlab::verify::classify_assumptions(make({{0, 0}, {1, 0}, {0, two_ulp_up}}, {{0, 1}, {0, 2}}));
  const json& ulp = part(off_by_an_ulp, "Assumption 5.4.1", "(a)");
  EXPECT_FALSE(ulp.at("holds").get<bool>());
  EXPECT_EQ(ulp.at("violations"), 1);
  // Four spokes at the origin, counter-clockwise: A (length 1.25), B (1), C (3 (1 + 2^-40)), D (3).
  // The pairs in order: AB (deviation log2 1.25 = 0.32), AC and AD (0.26), BC (2 - log2 3, less
  // 2^-40 / ln 2), BD (2 - log2 3: the largest, after BC), CD (about 1.3e-12).
  const double c = 3 * (1 + std::ldexp(1.0, -40));
  const auto at = [](double len, double deg) {
    const double r = deg * std::numbers::pi / 180;
    return drlab::Point2{len * std::cos(r), len * std::sin(r)};
  };
  const json r = drlab::verify::classify_assumptions(
      make({{0, 0}, at(1.25, 10), at(1, 50), at(c, 90), at(3, 130)}, {{0, 1}, {0, 2}, {0, 3}, {0, 4}}));
  const json& a = part(r, "Assumption 5.4.1", "(a)");
  EXPECT_EQ(a.at("pairs"), 6);
  EXPECT_EQ(a.at("violations"), 6);
  EXPECT_EQ(a.at("witness").at("segments"), json({1, 2}));  // AB, the first
  EXPECT_EQ(a.at("max_deviation").at("segments"), json({2, 4})) << a.dump(1);  // BD, not BC
  EXPECT_NEAR(a.at("max_deviation").at("deviation").get<double>(), 2 - std::log2(3.0), 1e-9);
}

TEST(Assumptions, A541StraightAnglesAreExempt) {
  // (0,0)-(1,0)-(4,0): lengths 1 and 3 meeting at angle pi.
  const json r = drlab::verify::classify_assumptions(make({{0, 0}, {1, 0}, {4, 0}}, {{0, 1}, {1, 2}}));
  const json& a = part(r, "Assumption 5.4.1", "(a)");
  EXPECT_TRUE(a.at("holds").get<bool>());
  EXPECT_EQ(a.at("exempt_straight_pairs"), 1);
  EXPECT_EQ(a.at("pairs"), 0);
  // Bent by one ulp they are no longer exempt.
  const json bent = drlab::verify::classify_assumptions(
      make({{0, 0}, {1, 0}, {4, std::nextafter(0.0, 1.0)}}, {{0, 1}, {1, 2}}));
  EXPECT_FALSE(holds(bent, "Assumption 5.4.1", "(a)"));
}

TEST(Assumptions, ZeroBasedFilesAreNumberedFromZero) {
  Pslg g = polygon({{0, 0}, {4, 0}, {4, 1}});
  g.first_index = 0;
  const json r = drlab::verify::classify_assumptions(g);
  EXPECT_EQ(part(r, "Assumption 3.2.1", "(a)").at("witness").at("vertex"), 0);
  EXPECT_EQ(part(r, "Assumption 3.2.1", "(a)").at("witness").at("segments"), json({0, 2}));
}

// --- the shared data (shared/data/PROVENANCE.md) ------------------------------------------

TEST(Assumptions, SuperiorFailsAssumption321AtTheAngle) {
  DRLAB_REQUIRE_SHARED_DATA();
  const json r = drlab::verify::classify_assumptions(drlab::read_poly(DRLAB_SHARED_DATA "/superior.poly"));
  // PROVENANCE.md: minimum input angle 15.02 degrees at vertex 126.
  EXPECT_NEAR(r.at("theta_star_deg").get<double>(), 15.02, 0.005);
  const json& a = part(r, "Assumption 3.2.1", "(a)");
  EXPECT_FALSE(a.at("holds").get<bool>());
  EXPECT_EQ(a.at("witness").at("vertex"), 126);
  EXPECT_EQ(r.at("max_degree").at("degree"), 2);  // closed loops only
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(b)"));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(c)"));
  // The file is the lake's outline and islands, with no bounding polygon: the convex hull's
  // boundary is not made of segments (item (d)), which the thesis says is satisfied by adding
  // one; (a)-(c) hold.
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(a)"));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(b)"));
  EXPECT_TRUE(holds(r, "Assumption 2.2.1", "(c)"));
  EXPECT_FALSE(holds(r, "Assumption 2.2.1", "(d)"));
  EXPECT_FALSE(holds(r, "Assumption 3.3.3", "(a)"));
  EXPECT_FALSE(holds(r, "Assumption 5.4.1", "(a)"));
  EXPECT_FALSE(theorem(r, "Theorem 3.2.7"));
}

TEST(Assumptions, LaSatisfies221AndFails321AtTheAngle) {
  DRLAB_REQUIRE_SHARED_DATA();
  const json r = drlab::verify::classify_assumptions(drlab::read_poly(DRLAB_SHARED_DATA "/la.poly"));
  // PROVENANCE.md: minimum input angle 4.09 degrees; the file has its outer boundary, so 2.2.1 holds.
  EXPECT_NEAR(r.at("theta_star_deg").get<double>(), 4.09, 0.005);
  EXPECT_EQ(r.at("theta_star").at("vertex"), 10);
  EXPECT_EQ(r.at("max_degree").at("degree"), 4);
  EXPECT_TRUE(assumption(r, "Assumption 2.2.1").at("holds").get<bool>());
  EXPECT_FALSE(holds(r, "Assumption 3.2.1", "(a)"));
  EXPECT_TRUE(holds(r, "Assumption 3.2.1", "(b)"));
  EXPECT_FALSE(holds(r, "Assumption 3.3.3", "(a)"));
  EXPECT_EQ(part(r, "Assumption 3.3.3", "(a)").at("witness").at("case"), "(c)");
  EXPECT_FALSE(holds(r, "Assumption 5.4.1", "(a)"));
  EXPECT_TRUE(theorem(r, "Corollary 5.7.3"));
  EXPECT_TRUE(theorem(r, "Corollary 6.1.6"));
  EXPECT_FALSE(theorem(r, "Theorem 3.3.8"));
}

}  // namespace
