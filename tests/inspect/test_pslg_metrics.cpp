// `drlab info` measurements (engine/inspect/pslg_metrics.h): the documented minimum input
// angles of the shared inputs, hand-checkable small cases, robustness on invalid input,
// and speed on a 50,000-segment coastline.
#include "engine/inspect/pslg_metrics.h"
#include "tests/kernel/fixtures.h"
#include "tests/shared_data.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/core/io.h"
#include "engine/kernel/predicates.h"

namespace drlab::inspect {
namespace {

using kernel::testing::coastline;
using kernel::testing::in_memory;

std::string shared(const std::string& name) { return std::string(DRLAB_SHARED_DATA) + "/" + name; }



// Minimum angles as shared/data/PROVENANCE.md prints them, to that many decimals. The
// documented figures are corners of the meshed domain (min_domain_angle); theta* in the
// brief's sense (min_input_angle, any two segments at a vertex) agrees with them for
// superior and la, and is smaller for A and face, whose smallest angles face holes.
struct Documented {
  const char* file;
  double domain_degrees;  // PROVENANCE.md
  double theta_star;      // measured: the angle between two segments, whichever side
  int decimals;
};

double rounded(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) / scale;
}

TEST(PslgInfo, SharedInputsHaveTheDocumentedMinimumAngle) {
  DRLAB_REQUIRE_SHARED_DATA();
  for (const Documented& doc : {Documented{"superior.poly", 15.02, 15.02, 2}, Documented{"A.poly", 90, 45, 0},
                                Documented{"face.poly", 94.8, 26.6, 1}, Documented{"la.poly", 4.09, 4.09, 2}}) {
    const nlohmann::json info = pslg_info(read_poly(shared(doc.file)));
    ASSERT_TRUE(info["min_domain_angle"].is_object()) << doc.file;
    ASSERT_TRUE(info["min_input_angle"].is_object()) << doc.file;
    const double domain = info["min_domain_angle"]["degrees"];
    const double theta = info["min_input_angle"]["degrees"];
    EXPECT_EQ(rounded(domain, doc.decimals), doc.domain_degrees) << doc.file << ": " << domain;
    EXPECT_EQ(rounded(theta, doc.decimals), doc.theta_star) << doc.file << ": " << theta;
    EXPECT_LE(theta, domain) << doc.file;
  }
}

TEST(PslgInfo, WhereTheSmallAnglesOfAAndFaceAre) {
  DRLAB_REQUIRE_SHARED_DATA();
  // A.poly: theta* 45.38 at the apex (vertex 28) of the triangular hole 26-27-28; the
  // domain's smallest corners are the right angles of the serifs.
  const nlohmann::json a = pslg_info(read_poly(shared("A.poly")));
  EXPECT_EQ(a["min_input_angle"]["vertex"], 28);
  EXPECT_NEAR(a["min_input_angle"]["degrees"].get<double>(), 45.38, 0.005);
  EXPECT_NEAR(a["min_domain_angle"]["degrees"].get<double>(), 90.0, 1e-9);
  // face.poly: theta* 26.57 = atan(1/2) in an eye (a hole); the domain's smallest corner is
  // at (100, 50) on the outer octagon, vertex 2, between segments 1 and 2.
  const nlohmann::json face = pslg_info(read_poly(shared("face.poly")));
  EXPECT_NEAR(face["min_input_angle"]["degrees"].get<double>(), std::atan(0.5) * 180 / std::numbers::pi, 1e-9);
  EXPECT_EQ(face["min_domain_angle"]["vertex"], 2);
  EXPECT_EQ(face["min_domain_angle"]["segments"], nlohmann::json({1, 2}));
}

TEST(PslgInfo, DomainAngleSeesHolesExteriorAndIslands) {
  // A lake: the square (0,0)-(4,4) around an island made of the square (1,1)-(3,3) and the
  // triangle (3,1) (3.5,2) (3,3) on its right side. The triangle's corners are 26.57 (at
  // (3,1) and (3,3): atan(1/2)), 26.57 and 126.87 degrees; both squares' are 90. Seen from
  // the lake, the island's corners are reflex (243.43 to 306.87 degrees).
  Pslg g = in_memory({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}, {3.5, 2}},
                     {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {5, 8}, {8, 6}}, 0);
  const double sliver = std::atan(0.5) * 180 / std::numbers::pi;
  auto domain_angle = [&](std::vector<Point2> holes) {
    g.holes = std::move(holes);
    return pslg_info(g)["min_domain_angle"];
  };
  EXPECT_NEAR(pslg_info(g)["min_input_angle"]["degrees"].get<double>(), sliver, 1e-12);
  // No holes: every bounded face is meshed, the triangle's corner is the smallest.
  EXPECT_NEAR(domain_angle({})["degrees"].get<double>(), sliver, 1e-12);
  // The island's square and triangle holed: only the lake is left; its smallest corners
  // are the outer square's.
  EXPECT_NEAR(domain_angle({{2, 2}, {3.25, 2}})["degrees"].get<double>(), 90.0, 1e-12);
  // The triangle alone holed: the squares' right angles.
  EXPECT_NEAR(domain_angle({{3.25, 2}})["degrees"].get<double>(), 90.0, 1e-12);
  // The lake holed: the island's faces remain, and the triangle's corner with them.
  const nlohmann::json island = domain_angle({{0.5, 0.5}});
  EXPECT_NEAR(island["degrees"].get<double>(), sliver, 1e-12);
  EXPECT_EQ(island["vertex"], 5);
  EXPECT_EQ(island["segments"], nlohmann::json({5, 8}));
  // Everything holed: no corner is meshed.
  EXPECT_TRUE(domain_angle({{0.5, 0.5}, {2, 2}, {3.25, 2}}).is_null());
  // A seed outside everything changes nothing (the exterior is never meshed).
  EXPECT_NEAR(domain_angle({{9, 9}})["degrees"].get<double>(), sliver, 1e-12);
}

TEST(PslgInfo, DomainAngleOfAnOpenPolylineIsNull) {
  // No bounded face: Triangle would mesh nothing, so there is no domain corner.
  EXPECT_TRUE(pslg_info(in_memory({{0, 0}, {1, 0}, {1, 1}}, {{0, 1}, {1, 2}}))["min_domain_angle"].is_null());
}

TEST(PslgInfo, SuperiorCountsBoxAndWhereThetaStarIs) {
  DRLAB_REQUIRE_SHARED_DATA();
  const nlohmann::json info = pslg_info(read_poly(shared("superior.poly")));
  EXPECT_EQ(info["first_index"], 1);
  EXPECT_EQ(info["points"], 518);
  EXPECT_EQ(info["segments"], 518);
  EXPECT_EQ(info["holes"], 6);
  EXPECT_EQ(info["regions"], 0);
  EXPECT_EQ(info["bounding_box"]["xmin"], 0.1);
  EXPECT_EQ(info["bounding_box"]["xmax"], 0.9);
  EXPECT_EQ(info["bounding_box"]["ymin"], -0.69454);
  EXPECT_EQ(info["bounding_box"]["ymax"], -0.30546);
  EXPECT_EQ(info["min_input_angle"]["vertex"], 126);  // PROVENANCE.md: "at vertex 126"
  EXPECT_EQ(info["max_degree"]["degree"], 2);         // disjoint closed loops
  EXPECT_GT(info["min_feature_distance"]["distance"].get<double>(), 0.0);
}

TEST(PslgInfo, SquareWithADiagonal) {
  // (0,0) (1,0) (1,1) (0,1), the four sides and the diagonal 1-3.
  const Pslg g = in_memory({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 2}});
  const nlohmann::json info = pslg_info(g);
  EXPECT_NEAR(info["min_input_angle"]["degrees"].get<double>(), 45.0, 1e-12);
  EXPECT_EQ(info["min_input_angle"]["vertex"], 1);
  EXPECT_EQ(info["min_input_angle"]["segments"], nlohmann::json({1, 5}));  // side 1-2 and the diagonal
  EXPECT_EQ(info["max_degree"]["degree"], 3);
  EXPECT_EQ(info["max_degree"]["vertex"], 1);
  // Nearest disjoint features: a corner off the diagonal and the diagonal, sqrt(2)/2 apart
  // (closer than any two vertices, which are at least 1 apart).
  const nlohmann::json& near = info["min_feature_distance"];
  EXPECT_EQ(near["kind"], "vertex-segment");
  EXPECT_NEAR(near["distance"].get<double>(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(near["segment"], 5);
  EXPECT_EQ(near["vertex"], 2);
}

// fuzz_mesh's finding (2026-12-24): the quadrilateral (0,0) (1,0) (1,5) (0,1) scaled by 1e200
// has its smallest corner, atan(1/4) = 14.04 degrees, at (1e200, 5e200). The rounded
// directions' products overflowed there (1e400), atan2 of infinities gave 45 degrees, and the
// adaptive engines' guarantee, which reads theta*, claimed 26.45 degrees for a mesh whose true
// bound is 13.25. Scaled by powers of two from 2^-1000 to 2^1000 the corner is measured the same,
// to the last bit, as at scale 1 (the measurement is scale-free).
TEST(PslgInfo, ThetaStarIsTheSameAtEveryScale) {
  const auto quad = [](double s) {
    return in_memory({{0, 0}, {s, 0}, {s, 5 * s}, {0, s}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}});
  };
  const double at_one = pslg_info(quad(1.0))["min_input_angle"]["degrees"].get<double>();
  EXPECT_NEAR(at_one, std::atan(0.25) * 180 / std::numbers::pi, 1e-12);
  const nlohmann::json big = pslg_info(quad(1e200))["min_input_angle"];
  EXPECT_NEAR(big["degrees"].get<double>(), at_one, 1e-12);
  EXPECT_EQ(big["vertex"], 3);  // numbered from 1, as in the file
  EXPECT_NEAR(pslg_min_input_angle(quad(1e200))["degrees"].get<double>(), at_one, 1e-12);
  for (const int e : {-1000, -600, -200, 200, 600, 1000}) {
    EXPECT_EQ(pslg_info(quad(std::ldexp(1.0, e)))["min_input_angle"]["degrees"].get<double>(), at_one) << e;
  }
}

TEST(PslgInfo, AnglesAtAVertexUseTheClosestPairOnly) {
  // A star at the origin with rays at 0, 100, 170 and 300 degrees: the smallest angle is
  // 60 degrees, between 300 and 0 (across the wrap-around), not 70 or 100.
  std::vector<Point2> pts = {{0, 0}};
  std::vector<Segment> segs;
  for (double deg : {0.0, 100.0, 170.0, 300.0}) {
    const double t = deg * std::numbers::pi / 180;
    pts.push_back({std::cos(t), std::sin(t)});
    segs.push_back({0, static_cast<Index>(pts.size() - 1)});
  }
  const nlohmann::json info = pslg_info(in_memory(pts, segs, 0));
  EXPECT_NEAR(info["min_input_angle"]["degrees"].get<double>(), 60.0, 1e-9);
  EXPECT_EQ(info["min_input_angle"]["vertex"], 0);
  EXPECT_EQ(info["min_input_angle"]["segments"], nlohmann::json({0, 3}));
  EXPECT_EQ(info["max_degree"]["degree"], 4);
  // A straight path: 180 degrees. A tiny angle is measured accurately (atan2, not acos).
  EXPECT_NEAR(pslg_info(in_memory({{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 2}}))["min_input_angle"]["degrees"].get<double>(),
              180.0, 1e-12);
  const double tiny = 1e-9;
  const nlohmann::json sliver = pslg_info(in_memory({{0, 0}, {1, 0}, {1, tiny}}, {{0, 1}, {0, 2}}));
  EXPECT_NEAR(sliver["min_input_angle"]["degrees"].get<double>(), std::atan(tiny) * 180 / std::numbers::pi, 1e-20);
}

TEST(PslgInfo, FeatureDistanceBetweenVertices) {
  const nlohmann::json info = pslg_info(in_memory({{0, 0}, {10, 0}, {3, 4}, {3, 4.5}}, {{0, 1}}));
  const nlohmann::json& near = info["min_feature_distance"];
  EXPECT_EQ(near["kind"], "vertex-vertex");
  EXPECT_DOUBLE_EQ(near["distance"].get<double>(), 0.5);
  EXPECT_EQ(near["vertex"], 3);
  EXPECT_EQ(near["other_vertex"], 4);
}

TEST(PslgInfo, NullsWhenThereIsNothingToMeasure) {
  const nlohmann::json empty = pslg_info(Pslg{});
  EXPECT_TRUE(empty["bounding_box"].is_null());
  EXPECT_TRUE(empty["min_input_angle"].is_null());
  EXPECT_TRUE(empty["min_feature_distance"].is_null());
  EXPECT_EQ(empty["max_degree"]["degree"], 0);
  EXPECT_TRUE(empty["max_degree"]["vertex"].is_null());
  // One segment: no vertex has two segments, and its endpoints are each other's only neighbours.
  const nlohmann::json one = pslg_info(in_memory({{0, 0}, {3, 4}}, {{0, 1}}));
  EXPECT_TRUE(one["min_input_angle"].is_null());
  EXPECT_EQ(one["min_feature_distance"]["kind"], "vertex-vertex");
  EXPECT_DOUBLE_EQ(one["min_feature_distance"]["distance"].get<double>(), 5.0);
  EXPECT_EQ(one["bounding_box"], nlohmann::json({{"xmin", 0.0}, {"ymin", 0.0}, {"xmax", 3.0}, {"ymax", 4.0}}));
}

TEST(PslgInfo, InvalidInputIsMeasuredNotTrusted) {
  // A NaN vertex, a missing endpoint and a zero-length segment are skipped, not fatal.
  const Pslg g = in_memory({{0, 0}, {1, 0}, {std::nan(""), 0}, {0, 1}}, {{0, 1}, {1, 2}, {0, 9}, {3, 3}, {0, 3}});
  const nlohmann::json info = pslg_info(g);
  EXPECT_EQ(info["points"], 4);
  EXPECT_EQ(info["bounding_box"]["xmax"], 1.0);
  EXPECT_NEAR(info["min_input_angle"]["degrees"].get<double>(), 90.0, 1e-12);
  EXPECT_EQ(info["max_degree"]["degree"], 2);
}

TEST(PslgInfo, FiftyThousandSegmentCoastlineScales) {
  const Pslg g = coastline(50000);
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json info = pslg_info(g);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Recorded for the test report, never asserted: unit tests carry no timing thresholds.
  RecordProperty("info_seconds", std::to_string(seconds));
  EXPECT_EQ(info["segments"], 50000);
  EXPECT_EQ(info["max_degree"]["degree"], 2);
  // The finest wiggle (sin 1031t, sampled 48 times per period) turns the curve by under
  // 100 degrees at a vertex; the domain is its inside.
  EXPECT_GT(info["min_input_angle"]["degrees"].get<double>(), 60.0);
  EXPECT_GE(info["min_domain_angle"]["degrees"].get<double>(), info["min_input_angle"]["degrees"].get<double>());
  EXPECT_GT(info["min_feature_distance"]["distance"].get<double>(), 0.0);
}


// The rotation system orders spokes exactly. From F = (2^54 + 4, 3 * 2^52) the directions to
// A = (2, 6) and B = (0, 3) differ by less than the rounding of F's coordinates differences:
// atan2 of the rounded dx, dy puts B first, but B lies counter-clockwise of A (orient2d is
// positive), so A comes first.
TEST(PslgInfo, SpokesAreOrderedExactlyWhereAtan2OfRoundedDifferencesIsWrong) {
  const Point2 f{18014398509481988.0, 13510798882111488.0}, a{2, 6}, b{0, 3};
  ASSERT_EQ(f.x, std::ldexp(1.0, 54) + 4);
  ASSERT_EQ(f.y, 3 * std::ldexp(1.0, 52));
  EXPECT_GT(std::atan2(a.y - f.y, a.x - f.x), std::atan2(b.y - f.y, b.x - f.x));  // the misorder
  EXPECT_EQ(kernel::orient2d(f, a, b), kernel::Sign::Positive);
  EXPECT_TRUE(direction_before(f, a, b));
  EXPECT_FALSE(direction_before(f, b, a));
  // The order starts just past (-1, 0), as atan2's range (-pi, pi]: straight down, right,
  // up, then left, last.
  const Point2 o{0, 0}, left{-1, 0}, down{0, -1}, right{1, 0}, up{0, 1}, up_left{-1, 1e-300};
  const std::vector<Point2> ccw = {down, right, up, up_left, left};
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    EXPECT_FALSE(direction_before(o, ccw[i], ccw[i])) << i;
    for (std::size_t k = i + 1; k < ccw.size(); ++k) {
      EXPECT_TRUE(direction_before(o, ccw[i], ccw[k])) << i << " " << k;
      EXPECT_FALSE(direction_before(o, ccw[k], ccw[i])) << i << " " << k;
    }
  }
  EXPECT_FALSE(direction_before(o, right, Point2{2, 0}));  // one direction: no order
  EXPECT_FALSE(direction_before(o, Point2{2, 0}, right));

  // The thin triangle F, A, B with a dangling segment from F straight up. Traced with the
  // exact rotation, the domain is the triangle and its smallest corner is the sliver at F
  // between FA and FB.
  const Point2 c{f.x, f.y + std::ldexp(1.0, 52)};
  const Pslg g = in_memory({f, a, b, c}, {{0, 1}, {1, 2}, {2, 0}, {0, 3}});
  const nlohmann::json corner = pslg_info(g)["min_domain_angle"];
  ASSERT_FALSE(corner.is_null());
  EXPECT_EQ(corner["vertex"], 1);  // F (numbered from 1)
  EXPECT_EQ(corner["segments"], nlohmann::json::parse("[1, 3]"));
  EXPECT_LT(corner["degrees"].get<double>(), 1e-12);
}

}  // namespace
}  // namespace drlab::inspect
