// Chew's first algorithm (§1.2; L. P. Chew, TR 89-983, 1989) as the chew engine runs it:
// pre-split pieces in [h, √3 h], circumcenters of triangles of circumradius > h inserted into
// a constrained Delaunay triangulation, nothing else. These tests check the properties the
// algorithm promises and that a Ruppert-style loop, a sine-rounded radius test or the old
// pre-split break: on inputs with θ* >= 30° every run ends `ok` (never at the precision
// floor), no triangle has circumradius above h, every edge is at most 2h, every edge with a
// circumcenter at an end is at least h; the default h lets every segment be pre-split; the
// pre-split is under the budgets.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "engine/core/guarantees.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/inspect/pslg_metrics.h"
#include "engine/kernel/uniform.h"
#include "generators/registry.h"
#include "verify/verify.h"

namespace {

using drlab::Point2;
using drlab::Pslg;
using drlab::engines::EngineOptions;
using drlab::kernel::Sign;

Pslg polygon(const std::vector<Point2>& pts) {
  Pslg g;
  g.points = pts;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    g.segments.push_back({static_cast<drlab::Index>(i), static_cast<drlab::Index>((i + 1) % pts.size()), 1});
  }
  return g;
}

Pslg regular(int n, double r) {
  std::vector<Point2> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    pts.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return polygon(pts);
}

double theta_star(const Pslg& g) {
  const auto m = drlab::inspect::pslg_info(g).at("min_input_angle");
  return m.is_null() ? 90.0 : m.at("degrees").get<double>();
}

drlab::engines::EngineRun run_chew(const Pslg& in, double h, std::uint64_t max_steiner = 200000, double time_s = 60) {
  EngineOptions o;
  o.engine = drlab::engines::EngineId::Chew;
  o.h = h;
  o.max_steiner = max_steiner;
  o.time_limit_s = time_s;
  return drlab::engines::run_engine(in, o);
}

CGAL::Gmpq sq(double x) { return CGAL::Gmpq(x) * CGAL::Gmpq(x); }

// Every output segment piece lies in [h, √3 h] up to the rounding of its two ends: a
// pre-split point is the correctly rounded image of the exact point at i/n of its segment,
// within half an ulp of it in each coordinate, so a piece of exactly h (the default h is the
// right end of an allowed interval) may come out an ulp short. The slack is two ulps of the
// largest coordinate, nothing more.
void expect_pieces_in_range(const drlab::TriMesh& m, double h) {
  double big = 0;
  for (const Point2& p : m.points) big = std::max({big, std::fabs(p.x), std::fabs(p.y)});
  const double slack = 2 * std::ldexp(big, -52);
  for (const auto& s : m.segments) {
    const CGAL::Gmpq l2 = drlab::kernel::squared_distance_exact(m.points[s.a], m.points[s.b]);
    EXPECT_GE(l2, sq(h - slack)) << std::sqrt(CGAL::to_double(l2)) / h;
    EXPECT_LE(l2, sq(std::sqrt(3.0) * h + slack)) << std::sqrt(CGAL::to_double(l2)) / h;
  }
}

struct Case {
  std::string name;
  Pslg pslg;
  double h;  // 0: the default rule
};

std::vector<Case> wide_angle_inputs() {
  std::vector<Case> out;
  out.push_back({"unit square, h = 0.1", polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 0.1});
  out.push_back({"unit square, h = 0.037", polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), 0.037});
  out.push_back({"regular 12-gon, h = side / 7", regular(12, 1.0), 2 * std::sin(M_PI / 12) / 7});
  out.push_back({"regular hexagon, default h then a fifth of it", regular(6, 1.0), 0.2});
  out.push_back({"equilateral triangle, h = 0.05", polygon({{0, 0}, {1, 0}, {0.5, std::sqrt(0.75)}}), 0.05});
  out.push_back({"rectangle 3 x 1, h = 0.3", polygon({{0, 0}, {3, 0}, {3, 1}, {0, 1}}), 0.3});
  // Lake-like coastlines (the lake generator) with θ* = 40° and 35°, no islands.
  for (const auto& [theta, seed] : {std::pair{"40", 3}, std::pair{"35", 7}}) {
    auto g = drlab::generators::generate(
        "lake", {{"vertices", "60"}, {"islands", "0"}, {"theta", theta}, {"roughness", "0.3"}}, seed);
    out.push_back({std::string("lake θ*=") + theta + " seed " + std::to_string(seed), std::move(g.pslg), 0});
  }
  return out;
}

TEST(Chew, OnWideAngleInputsEveryRunIsOkWithRadiiAtMostHAndEdgesBetweenHAnd2H) {
  for (const Case& c : wide_angle_inputs()) {
    SCOPED_TRACE(c.name);
    const double theta = theta_star(c.pslg);
    ASSERT_GE(theta, 30.0);
    const auto run = run_chew(c.pslg, c.h);
    ASSERT_EQ(run.status, drlab::RunStatus::Ok) << run.report.at("status_detail");
    const auto& chew = run.report.at("chew");
    const double h = chew.at("h").get<double>();
    ASSERT_GT(h, 0);
    EXPECT_EQ(chew.at("triangles_above_h").get<int>(), 0);
    EXPECT_EQ(chew.at("segments_outside_range").get<int>(), 0);
    // Chew's hypotheses (no two vertices closer than h) hold whenever θ* >= 60°; below, the
    // first pre-split points at a corner may be closer than h (the lakes' 35° and 40° corners).
    const bool hypotheses = chew.at("hypotheses_hold").get<bool>();
    if (theta >= 60.0) {
      EXPECT_TRUE(hypotheses);
    }
    EXPECT_EQ(chew.at("hidden_committed").get<int>(), 0);
    const auto circumcenters = run.report.at("counts_by_kind").at("circumcenter").get<std::size_t>();
    EXPECT_GT(circumcenters, 0u) << "the input must need refinement for this test to say anything";
    // Vertices [0, first_circumcenter) are the input's and the pre-split's (ids follow the
    // order of insertion); the rest are circumcenters.
    const std::size_t first_circumcenter = run.mesh.points.size() - circumcenters;
    const CGAL::Gmpq h2 = sq(h), four_h2 = 4 * h2;
    int short_circumcenter_edges = 0, long_edges = 0, short_input_edges = 0;
    for (const auto& t : run.mesh.triangles) {
      const Point2 p[3] = {run.mesh.points[t.v[0]], run.mesh.points[t.v[1]], run.mesh.points[t.v[2]]};
      EXPECT_NE(drlab::kernel::compare_circumradius(p[0], p[1], p[2], h), Sign::Positive);
      for (int i = 0; i < 3; ++i) {
        const auto a = t.v[i], b = t.v[(i + 1) % 3];
        const CGAL::Gmpq l2 = drlab::kernel::squared_distance_exact(run.mesh.points[a], run.mesh.points[b]);
        if (l2 > four_h2) ++long_edges;
        if (l2 < h2) {
          // Exempt from the lower bound: an edge between two vertices that existed before
          // refinement (input vertices and pre-split points), set by the input — at a corner
          // below 60° the two first pre-split points are closer than h.
          if (a >= first_circumcenter || b >= first_circumcenter) {
            ++short_circumcenter_edges;
          } else {
            ++short_input_edges;
          }
        }
      }
    }
    EXPECT_EQ(long_edges, 0) << "an edge longer than 2h";
    EXPECT_EQ(short_circumcenter_edges, 0) << "an edge at a circumcenter shorter than h";
    if (theta >= 60.0) {
      EXPECT_EQ(short_input_edges, 0) << "θ* >= 60°: no corner brings pre-split points closer than h";
    }
    // Chew's theorem as run.json states it, certified by the exact verifier in the
    // constrained mode: angles in [30°, 120°] when the hypotheses hold; otherwise the mesh is
    // still verified as the constrained Delaunay triangulation, without an angle claim.
    const auto bounds = drlab::guaranteed_angles(drlab::AngleGuarantee::Chew, 0, theta, hypotheses);
    ASSERT_EQ(bounds.min_deg.has_value(), hypotheses);
    drlab::verify::Options vo;
    vo.constrained = true;
    if (hypotheses) {
      vo.min_angle_deg = *bounds.min_deg - 1e-9;
      vo.max_angle_deg = *bounds.max_deg + 1e-9;
    }
    const auto report = drlab::verify::verify_mesh(c.pslg, run.mesh, vo);
    EXPECT_TRUE(report.passed()) << report.to_json().dump(1).substr(0, 2000);
  }
}

TEST(Chew, PreSplitPiecesLieInHToRootThreeHAndNoSegmentIsSplitLater) {
  for (const Case& c : wide_angle_inputs()) {
    SCOPED_TRACE(c.name);
    const auto run = run_chew(c.pslg, c.h);
    ASSERT_EQ(run.status, drlab::RunStatus::Ok);
    const double h = run.report.at("chew").at("h").get<double>();
    EXPECT_EQ(run.report.at("counts_by_kind").at("midpoint").get<int>(), 0);
    EXPECT_EQ(run.report.at("rejected_circumcenters").get<int>(), 0);
    EXPECT_EQ(run.report.at("counts_by_kind").at("presplit").get<std::size_t>() + c.pslg.segments.size(),
              run.mesh.segments.size());
    expect_pieces_in_range(run.mesh, h);
  }
}

TEST(Chew, CircumradiusIsComparedWithHExactly) {
  const Point2 r0{0, 0}, r1{2, 0}, r2{0, 2};             // hypotenuse 2√2: R = √2 exactly
  EXPECT_EQ(drlab::kernel::compare_circumradius(r0, r1, {1, 0}, 1e300), Sign::Positive);  // collinear: R = ∞
  const Point2 q0{0, 0}, q1{2, 0}, q2{1, 1};  // right angle at q2, hypotenuse 2: R = 1 exactly
  EXPECT_EQ(drlab::kernel::compare_circumradius(q0, q1, q2, 1.0), Sign::Zero);
  EXPECT_EQ(drlab::kernel::compare_circumradius(q2, q0, q1, std::nextafter(1.0, 0.0)), Sign::Positive);
  EXPECT_EQ(drlab::kernel::compare_circumradius(q1, q2, q0, std::nextafter(1.0, 2.0)), Sign::Negative);
  EXPECT_EQ(drlab::kernel::compare_circumradius(r0, r1, r2, 1.4142135623730951), Sign::Negative);  // √2 rounded up
  EXPECT_EQ(drlab::kernel::compare_circumradius(r0, r1, r2, 1.4142135623730949), Sign::Positive);  // rounded down
}

// Segments of lengths 1 and 1.8: 1.8 lies in the gap (√3, 2) of h = 1 (one piece is longer
// than √3, two are shorter than 1), so the default h is not the shortest segment but the
// largest smaller h that every segment allows: 0.9 (1.8 in two pieces of 0.9, 1 in one).
TEST(Chew, DefaultHIsTheLargestHEverySegmentAllowsNotTheShortestSegment) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {0, 3}, {1.8, 3}};
  g.segments = {{0, 1, 1}, {2, 3, 1}};
  const auto run = run_chew(g, 0);
  ASSERT_EQ(run.status, drlab::RunStatus::Ok) << run.report.at("status_detail");
  const auto& chew = run.report.at("chew");
  const double h = chew.at("h").get<double>();
  EXPECT_EQ(chew.at("h_rule"), "default");
  EXPECT_EQ(chew.at("shortest_segment").get<double>(), 1.0);
  EXPECT_LT(h, 1.0);
  EXPECT_EQ(h, drlab::kernel::sqrt_down(drlab::kernel::squared_distance_exact(g.points[2], g.points[3]) / 4));
  EXPECT_NEAR(h, 0.9, 1e-15);
  EXPECT_EQ(chew.at("segments_outside_range").get<int>(), 0);
  EXPECT_EQ(chew.at("presplit_points").get<int>(), 1);
  expect_pieces_in_range(run.mesh, h);
  // The shortest segment as h leaves 1.8 outside [h, √3 h]: the fallback (pieces <= √3 h,
  // shorter than h) is taken and counted.
  const auto given = run_chew(g, 1.0);
  EXPECT_EQ(given.report.at("chew").at("h_rule"), "given");
  EXPECT_EQ(given.report.at("chew").at("segments_outside_range").get<int>(), 1);
  EXPECT_FALSE(given.report.at("chew").at("hypotheses_hold").get<bool>());
  EXPECT_EQ(drlab::guaranteed_angles(drlab::AngleGuarantee::Chew, 0, 90, false).min_deg, std::nullopt);
  // The rule itself, on lengths 1 and 1.8 and on lengths that allow the shortest.
  std::vector<CGAL::Gmpq> lengths = {sq(1.0), sq(1.8)};
  EXPECT_EQ(drlab::kernel::largest_uniform_h(lengths), drlab::kernel::sqrt_down(sq(1.8) / 4));
  lengths = {sq(1.0), sq(1.7), sq(2.0), sq(7.0)};
  EXPECT_EQ(drlab::kernel::largest_uniform_h(lengths), 1.0);
  // 1, 1.9 and 3.5: h = 1 puts 1.9 in the gap (√3, 2); the next candidate, 1.9/2 rounded
  // down, is allowed, and one ulp more is not (1.9 would fall just inside (√3 h, 2 h)).
  lengths = {sq(1.0), sq(1.9), sq(3.5)};
  const double h3 = drlab::kernel::largest_uniform_h(lengths);
  std::sort(lengths.begin(), lengths.end());
  EXPECT_TRUE(drlab::kernel::uniform_h_allowed(lengths, h3));
  EXPECT_FALSE(drlab::kernel::uniform_h_allowed(lengths, 1.0));
  EXPECT_FALSE(drlab::kernel::uniform_h_allowed(lengths, std::nextafter(h3, 2.0)));
}

TEST(Chew, PreSplitOfTheTenToTheTwelveRectangleEndsBudgetExhaustedAtOnce) {
  const Pslg g = polygon({{0, 0}, {1e12, 0}, {1e12, 1}, {0, 1}});
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = run_chew(g, 0, 1000000, 60);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(run.status, drlab::RunStatus::BudgetExhausted);
  EXPECT_LT(secs, 2.0);
  EXPECT_EQ(run.report.at("chew").at("presplit_points").get<int>(), 0);
  EXPECT_GT(run.report.at("chew").at("presplit_planned").get<double>(), 1e12);
  EXPECT_NE(run.report.at("status_detail").get<std::string>().find("pre-split"), std::string::npos);
  EXPECT_EQ(run.mesh.points.size(), 4u);
  // With a Steiner budget that admits the plan, the time limit stops the pre-split.
  const auto t1 = std::chrono::steady_clock::now();
  const auto timed = run_chew(g, 0, std::uint64_t{4} << 40, 0.3);
  const double secs1 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  EXPECT_EQ(timed.status, drlab::RunStatus::BudgetExhausted);
  EXPECT_LT(secs1, 5.0);
  EXPECT_GT(timed.report.at("chew").at("presplit_points").get<int>(), 0);
  EXPECT_NE(timed.report.at("status_detail").get<std::string>().find("time limit"), std::string::npos);
}

// Found by running chew on the fuzz seeds: at coordinates of 10^200 the squared lengths are
// beyond the doubles (10^400), and the default h's square root once walked down from the
// largest double one ulp at a time. The rule is exact at any magnitude, and the run scales.
TEST(Chew, DefaultHAndPreSplitWorkBeyondTheRangeOfSquaredDoubles) {
  const double side = 0x1p664;  // ~1.2e200, the seed square-1e200.poly's magnitude
  const Pslg huge = polygon({{0, 0}, {side, 0}, {side, side}, {0, side}});
  const auto t0 = std::chrono::steady_clock::now();
  const auto run = run_chew(huge, 0, 200, 0.2);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  // h is the side; the two triangles have circumradius side/√2 < h: nothing to refine.
  EXPECT_EQ(run.status, drlab::RunStatus::Ok);
  EXPECT_EQ(run.report.at("chew").at("h").get<double>(), side);
  EXPECT_EQ(drlab::kernel::sqrt_down(drlab::kernel::squared_distance_exact({0, 0}, {side, side}) / 2), side);
  // A pre-split of 10 pieces per side there, 36 points (16 / √3 = 9.2; the circumcenters themselves would overflow the
  // double construction at this magnitude, as in every engine: the refinement is compared at
  // 2^300 instead, where it commutes with the scaling exactly).
  EXPECT_EQ(run_chew(huge, side / 16, 200, 0.2).report.at("chew").at("presplit_points").get<int>(), 36);
  const Pslg unit = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const Pslg big = polygon({{0, 0}, {0x1p300, 0}, {0x1p300, 0x1p300}, {0, 0x1p300}});
  const auto a = run_chew(unit, 0.1), b = run_chew(big, 0x1p300 * 0.1);
  ASSERT_EQ(a.status, drlab::RunStatus::Ok);
  ASSERT_EQ(b.status, drlab::RunStatus::Ok);
  ASSERT_EQ(a.mesh.points.size(), b.mesh.points.size());
  for (std::size_t i = 0; i < a.mesh.points.size(); ++i) {
    EXPECT_EQ(a.mesh.points[i].x * 0x1p300, b.mesh.points[i].x);
    EXPECT_EQ(a.mesh.points[i].y * 0x1p300, b.mesh.points[i].y);
  }
}

// Inputs that break Chew's hypotheses (segment endpoints closer than h to other segments):
// a circumcenter beyond a segment is committed when it lies in the domain, refused beyond
// the hull, and counted either way; nothing is split, the run ends `ok`, the triangles left
// with circumradius > h are counted (and recounted here), no angle bound is claimed, and the
// mesh is still the constrained Delaunay triangulation the verifier expects.
TEST(Chew, CircumcentersBeyondASegmentAreCountedNeverASegmentSplit) {
  for (const auto& [seed, committed, refused] : {std::tuple{2, 1, 0}, std::tuple{4, 0, 1}}) {
    SCOPED_TRACE(seed);
    const Pslg in = drlab::generators::generate("random-segments", {{"count", "12"}}, seed).pslg;
    const auto run = run_chew(in, 0);
    ASSERT_EQ(run.status, drlab::RunStatus::Ok);
    const auto& chew = run.report.at("chew");
    const double h = chew.at("h").get<double>();
    EXPECT_FALSE(chew.at("hypotheses_hold").get<bool>());
    EXPECT_EQ(chew.at("hidden_committed").get<int>(), committed);
    EXPECT_EQ(chew.at("rejected").at("outside-hull").get<int>(), refused);
    EXPECT_EQ(run.report.at("counts_by_kind").at("midpoint").get<int>(), 0);
    int above = 0;
    for (const auto& t : run.mesh.triangles) {
      above += drlab::kernel::compare_circumradius(run.mesh.points[t.v[0]], run.mesh.points[t.v[1]],
                                                   run.mesh.points[t.v[2]], h) == Sign::Positive;
    }
    EXPECT_GT(above, 0);
    EXPECT_EQ(chew.at("triangles_above_h").get<int>(), above);
    EXPECT_NE(run.report.at("status_detail").get<std::string>().find("circumradius above h"), std::string::npos);
    EXPECT_FALSE(drlab::guaranteed_angles(drlab::AngleGuarantee::Chew, 0, theta_star(in), false).min_deg);
    drlab::verify::Options vo;
    vo.constrained = true;
    EXPECT_TRUE(drlab::verify::verify_mesh(in, run.mesh, vo).passed());
  }
}

TEST(Chew, PreSplitPointsCountTowardsTheSteinerBudget) {
  const Pslg g = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const auto full = run_chew(g, 0.02);
  ASSERT_EQ(full.status, drlab::RunStatus::Ok);
  const auto presplit = full.report.at("chew").at("presplit_points").get<std::uint64_t>();
  ASSERT_GT(presplit, 0u);
  const auto limited = run_chew(g, 0.02, presplit + 5);
  EXPECT_EQ(limited.status, drlab::RunStatus::BudgetExhausted);
  EXPECT_EQ(limited.report.at("steiner_points").get<std::uint64_t>(), presplit + 5);
  EXPECT_EQ(run_chew(g, 0.02, presplit - 1).report.at("chew").at("presplit_points").get<int>(), 0);
}

}  // namespace
