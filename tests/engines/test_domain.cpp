// The domain is an explicit choice (engine/engines/domain.h): Triangle's regions or the
// thesis's Ω (the convex hull), optionally in a bounding rectangle. What each choice meshes
// is checked against the exact verifier's own domain (verify/mesh/input_domain.h, computed from
// the PSLG alone), and an empty domain is an input error for every engine (issue #10).
#include <gtest/gtest.h>

#include <string>

#include "engine/core/io.h"
#include "engine/engines/domain.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "tests/shared_data.h"
#include "verify/verify.h"

namespace {

using drlab::Pslg;
using drlab::SourceMap;
using drlab::engines::check_domain;
using drlab::engines::DomainKind;
using drlab::engines::DomainSpec;
using drlab::engines::meshed_pslg;

Pslg square_with(const std::vector<drlab::Point2>& extra_points, const std::vector<drlab::Segment>& extra_segments,
                 const std::vector<drlab::Point2>& holes) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  for (const auto& p : extra_points) g.points.push_back(p);
  for (const auto& s : extra_segments) g.segments.push_back(s);
  g.holes = holes;
  return g;
}

bool has_message(const drlab::Diagnostics& d, const std::string& text) {
  for (const auto& item : d.items()) {
    if (item.message.find(text) != std::string::npos) return true;
  }
  return false;
}

// The three ways a domain is empty, each named; a square has a domain and no problem.
TEST(Domain, AnEmptyDomainIsAnInputProblemNamedByItsCause) {
  EXPECT_TRUE(check_domain(square_with({}, {}, {}), SourceMap{}).problems.empty());
  EXPECT_GT(check_domain(square_with({}, {}, {}), SourceMap{}).domain_triangles, 0u);

  Pslg collinear;
  collinear.points = {{0, 0}, {1, 0}, {2, 0}};
  collinear.segments = {{0, 1, 0}, {1, 2, 0}};
  EXPECT_TRUE(has_message(check_domain(collinear, SourceMap{}).problems, "every input point lies on one line (3"));
  Pslg one;
  one.points = {{0, 0}};
  EXPECT_TRUE(has_message(check_domain(one, SourceMap{}).problems, "every input point lies on one line (1"));

  Pslg open_polyline;  // encloses nothing
  open_polyline.points = {{0, 0}, {1, 0}, {1, 1}};
  open_polyline.segments = {{0, 1, 0}, {1, 2, 0}};
  EXPECT_TRUE(has_message(check_domain(open_polyline, SourceMap{}).problems, "no region is bounded by segments"));

  SourceMap where;
  where.file = "square.poly";
  where.hole_lines = {12};
  const drlab::Diagnostics hole = check_domain(square_with({}, {}, {{0.5, 0.5}}), where).problems;
  ASSERT_EQ(hole.items().size(), 1u) << hole.str();
  EXPECT_EQ(hole.items()[0].line, 12);
  EXPECT_TRUE(has_message(hole, "hole seed(s) remove every region"));
  // A hole with segments of its own around it leaves the ring: no problem.
  const Pslg ring = square_with({{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}},
                                {{4, 5, 0}, {5, 6, 0}, {6, 7, 0}, {7, 4, 0}}, {{0.5, 0.5}});
  EXPECT_TRUE(check_domain(ring, SourceMap{}).problems.empty());
}

// Segments with the domain on neither side (here: the inner square's diagonal, inside the
// hole) are counted by the engine's check, left out of every engine's output segments, and
// not asked for by the verifier, which passes the mesh.
TEST(Domain, SegmentsInsideAHoleAreNotOutputSegmentsAndTheMeshVerifies) {
  const Pslg g = square_with({{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}},
                             {{4, 5, 0}, {5, 6, 0}, {6, 7, 0}, {7, 4, 0}, {4, 6, 0}}, {{0.6, 0.4}});
  // The hole seed is in the lower-right half of the inner square; the other half stays.
  EXPECT_EQ(check_domain(g, SourceMap{}).segments_outside_domain, 0u);
  Pslg both = g;
  both.holes.push_back({0.4, 0.6});  // now both halves are removed: the diagonal bounds nothing
  EXPECT_EQ(check_domain(both, SourceMap{}).segments_outside_domain, 1u);
  for (const auto& row : drlab::engines::engine_registry()) {
    SCOPED_TRACE(std::string(row.name));
    drlab::engines::EngineOptions o;
    o.engine = row.id;
    o.min_angle_deg = row.natural_min_angle_deg;
    const drlab::engines::EngineRun run = drlab::engines::run_engine(both, o);
    if (run.status == drlab::RunStatus::PeerFailed) continue;  // a peer's failure is its status
    ASSERT_EQ(run.status, drlab::RunStatus::Ok);
    for (const auto& s : run.mesh.segments) {
      const bool diagonal = (s.a == 4 && s.b == 6) || (s.a == 6 && s.b == 4);
      EXPECT_FALSE(diagonal) << "the diagonal inside the hole is an output segment";
    }
    drlab::verify::Options vo;
    vo.constrained = row.output == drlab::engines::OutputKind::ConstrainedDelaunay;
    const drlab::verify::Report r = drlab::verify::verify_mesh(both, run.mesh, vo);
    EXPECT_TRUE(r.passed()) << r.to_json().dump(1);
  }
}

// --domain hull: the hull's boundary closed by segments, hole seeds dropped and counted;
// --box: four points and segments around the input. Both give valid PSLGs that the
// verifier's domain computation, from the PSLG alone, finds of the expected area.
TEST(Domain, HullAndBoxMakeThePslgTheThesisMeshes) {
  Pslg bare;  // an L of two segments and a hole seed: under regions its domain is empty
  bare.points = {{0, 0}, {2, 0}, {0, 1}};
  bare.segments = {{0, 1, 0}, {0, 2, 0}};
  bare.holes = {{0.5, 0.25}};
  DomainSpec hull{DomainKind::Hull, 0};
  const auto h = meshed_pslg(bare, hull);
  EXPECT_EQ(h.report.at("hull_segments_added").get<int>(), 1);
  EXPECT_EQ(h.report.at("holes_ignored").get<int>(), 1);
  EXPECT_TRUE(h.pslg.holes.empty());
  EXPECT_TRUE(check_domain(h.pslg, SourceMap{}).problems.empty());

  DomainSpec box{DomainKind::Regions, 0.5};
  const auto b = meshed_pslg(bare, box);
  ASSERT_EQ(b.pslg.points.size(), 7u);
  EXPECT_EQ(b.pslg.points[3].x, -1.0);  // bounding box [0,2]x[0,1], D = 2, margin 1
  EXPECT_EQ(b.pslg.points[5].y, 2.0);
  EXPECT_EQ(b.report.at("box_points_added").get<int>(), 4);
  // Under regions the seed at (0.5, 0.25) removes the region it is in: here the whole inside
  // of the rectangle (the L bounds nothing), so the domain is empty again.
  EXPECT_FALSE(check_domain(b.pslg, SourceMap{}).problems.empty());
  DomainSpec box_hull{DomainKind::Hull, 0.5};
  const auto bh = meshed_pslg(bare, box_hull);
  EXPECT_EQ(bh.report.at("hull_segments_added").get<int>(), 0);  // the rectangle is the hull
  ASSERT_TRUE(check_domain(bh.pslg, SourceMap{}).problems.empty());
  drlab::engines::EngineOptions o;
  o.engine = drlab::engines::EngineId::Ruppert;
  const auto run = drlab::engines::run_engine(bh.pslg, o);
  ASSERT_EQ(run.status, drlab::RunStatus::Ok);
  const drlab::verify::Report r = drlab::verify::verify_mesh(bh.pslg, run.mesh, {});
  EXPECT_TRUE(r.passed()) << r.to_json().dump(1);
  // The rectangle is 4 x 3 in area: the mesh covers it (the verifier's exact area part).
  const drlab::verify::CheckResult* cpx = r.find("complex");
  ASSERT_NE(cpx, nullptr);
  bool found = false;
  for (const auto& p : cpx->details.at("parts")) {
    if (p.at("part") != "area") continue;
    EXPECT_EQ(p.at("domain_area").at("exact"), "12");
    found = true;
  }
  EXPECT_TRUE(found);
}

// Lake Superior (shared data) under both domains: the thesis's hull-in-a-box domain meshes
// the islands and the ring around the coast, so it needs more vertices than the regions
// domain, for the same engine, and both verify.
TEST(Domain, LakeSuperiorInItsBoxMeshesMoreThanItsRegions) {
  DRLAB_REQUIRE_SHARED_DATA();
  const Pslg in = drlab::read_poly(std::string(DRLAB_SHARED_DATA) + "/superior.poly");
  drlab::engines::EngineOptions o;
  o.engine = drlab::engines::EngineId::AdaptiveShells;
  o.min_angle_deg = drlab::engines::engine_row(o.engine).natural_min_angle_deg;
  const auto regions = drlab::engines::run_engine(in, o);
  o.domain = DomainSpec{DomainKind::Hull, 0.1};
  const auto thesis = drlab::engines::run_engine(in, o);
  ASSERT_EQ(regions.status, drlab::RunStatus::Ok);
  ASSERT_EQ(thesis.status, drlab::RunStatus::Ok);
  EXPECT_EQ(thesis.report.at("domain").at("holes_ignored").get<int>(), 6);
  EXPECT_GT(thesis.mesh.points.size(), regions.mesh.points.size());
  const Pslg meshed = meshed_pslg(in, o.domain).pslg;
  EXPECT_EQ(meshed.points.size(), 522u);  // Figure 30's "522 vertices and 522 segments"
  EXPECT_EQ(meshed.segments.size(), 522u);
  drlab::verify::Options vo;
  EXPECT_TRUE(drlab::verify::verify_mesh(meshed, thesis.mesh, vo).passed());
  EXPECT_TRUE(drlab::verify::verify_mesh(in, regions.mesh, vo).passed());
}

}  // namespace
