// Each corruption of a correct hand-built mesh must fail the check that is about it, while
// the uncorrupted mesh passes every check.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "drlab/version.h"
#include "tests/verify/mesh_builders.h"
#include "verify/verify.h"

namespace drlab::verify {
namespace {

using testing::Case;
using testing::ring_with_bar;
using testing::vertex_at;

const CheckResult& check(const Report& r, const std::string& name) {
  const CheckResult* c = r.find(name);
  if (c == nullptr) throw std::logic_error("no check " + name);
  return *c;
}

// The named part of a check's details.
Json part(const Report& r, const std::string& check_name, const std::string& part_name) {
  for (const auto& p : check(r, check_name).details.at("parts")) {
    if (p.at("part") == part_name) return p;
  }
  throw std::logic_error("no part " + part_name);
}

std::string failing(const Report& r) {
  std::string s;
  for (const auto& c : r.checks) {
    if (!c.passed) s += c.name + " ";
  }
  return s;
}

TEST(verifyChecks, CleanMeshPassesEveryCheck) {
  const Case c = ring_with_bar();
  ASSERT_EQ(c.mesh.triangles.size(), 120u);  // 64 cells - 4 in the hole, 2 triangles each
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_TRUE(r.passed()) << r.to_json().dump(2);
  // Exactness: every Steiner point lies on its segment, the area difference is exactly 0.
  EXPECT_EQ(check(r, "complex").worst.at("area_difference").at("exact"), "0");
  EXPECT_EQ(part(r, "complex", "area").at("domain_area").at("exact"), "60");
  EXPECT_EQ(check(r, "conformality").details.at("subsegments"), 48);
  EXPECT_EQ(check(r, "conformality").details.at("chain_vertices_off_segment"), 0);
  EXPECT_EQ(check(r, "conformality").worst.at("relative_distance"), 0.0);
  // 80 vertices ((4,4) is in the hole) minus 32 on the outer and 8 on the hole boundary.
  EXPECT_EQ(part(r, "complex", "vertex_fans").at("interior_vertices"), 40);
  EXPECT_EQ(part(r, "delaunay", "diametral_discs").at("subsegments_tested"), 48);
  EXPECT_EQ(check(r, "holes").worst.at("boundary_edges_not_on_segments"), 0);
}

TEST(verifyChecks, CocircularTiesAreCountedNotFailed) {
  // Every cell's diagonal is an interior edge with four cocircular corners: 60 ties.
  Case c = ring_with_bar();
  Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_TRUE(check(r, "delaunay").passed);
  EXPECT_EQ(check(r, "delaunay").worst.at("cocircular_ties"), 60);
  // Flipping a diagonal to the other one is still a tie, still Delaunay.
  testing::flip_edge(c.mesh, vertex_at(c.mesh, 1, 1), vertex_at(c.mesh, 2, 2));
  r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_TRUE(r.passed()) << failing(r);
  EXPECT_EQ(check(r, "delaunay").worst.at("cocircular_ties"), 60);
}

TEST(verifyChecks, FlippedEdgeFailsDelaunayOnly) {
  // Cells [1,2]x[0,1] and [2,3]x[0,1] share the edge (2,0)-(2,1); their triangles beside it
  // form a parallelogram whose other diagonal (1,0)-(3,1) is strictly non-Delaunay.
  Case c = ring_with_bar();
  testing::flip_edge(c.mesh, vertex_at(c.mesh, 2, 0), vertex_at(c.mesh, 2, 1));
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "delaunay").passed);
  EXPECT_EQ(check(r, "delaunay").worst.at("not_locally_delaunay"), 1);
  EXPECT_EQ(failing(r), "delaunay ");
  // The witness names the flipped edge.
  const auto& edge = check(r, "delaunay").witness.at("edge");
  EXPECT_EQ(edge[0].at("x"), 1.0);
  EXPECT_EQ(edge[1].at("x"), 3.0);
  // Constrained mode tests the same edge (it is on no segment).
  Options constrained;
  constrained.constrained = true;
  EXPECT_FALSE(check(verify_mesh(c.input, c.mesh, constrained), "delaunay").passed);
}

TEST(verifyChecks, SteinerPointOneUlpOffItsSegment) {
  // (8,2) splits the right boundary segment (8,0)-(8,6); move it outward by one ulp.
  Case c = ring_with_bar();
  const Index v = vertex_at(c.mesh, 8, 2);
  c.mesh.points[v].x = std::nextafter(8.0, 9.0);
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_TRUE(r.passed()) << failing(r) << r.to_json().dump(2);
  const auto& conf = check(r, "conformality");
  EXPECT_EQ(conf.details.at("chain_vertices_off_segment"), 1);
  // One ulp of 8 is 2^-49 (1.78e-15) over a segment of length 6.
  EXPECT_NEAR(conf.worst.at("relative_distance").get<double>(), std::ldexp(1.0, -49) / 6, 1e-30);
  EXPECT_EQ(conf.witness.at("vertex").at("y"), 2.0);
  // The area is no longer exact, and that is allowed within segment_tol * sum |s|^2.
  EXPECT_NE(check(r, "complex").worst.at("area_difference").at("exact"), "0");

  // segment_tol = 0 leaves the ulps allowance: one ulp of the vertex's coordinate is allowed
  // (the correctly rounded image of a point of the segment lies within √2/2 ulp of it).
  Options ulps_only;
  ulps_only.segment_tol = 0;
  EXPECT_TRUE(check(verify_mesh(c.input, c.mesh, ulps_only), "conformality").passed);
  ulps_only.segment_ulps = 0.5;
  EXPECT_FALSE(check(verify_mesh(c.input, c.mesh, ulps_only), "conformality").passed);

  // segment_tol = 0 and segment_ulps = 0 demand exactness: conformality fails (and so does the area).
  Options exact_only;
  exact_only.segment_tol = 0;
  exact_only.segment_ulps = 0;
  const Report r0 = verify_mesh(c.input, c.mesh, exact_only);
  EXPECT_FALSE(check(r0, "conformality").passed);
  EXPECT_FALSE(part(r0, "complex", "area").at("passed"));
  EXPECT_TRUE(check(r0, "delaunay").passed);
  EXPECT_TRUE(check(r0, "holes").passed);
}

TEST(verifyChecks, SteinerPointFarOffItsSegmentFailsConformality) {
  // 1e-3 of the segment's length (6) outward.
  Case c = ring_with_bar();
  c.mesh.points[vertex_at(c.mesh, 8, 2)].x = 8 + 6e-3;
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  const auto& conf = check(r, "conformality");
  EXPECT_FALSE(conf.passed);
  EXPECT_EQ(conf.details.at("segments_beyond_tolerance"), 1);
  EXPECT_EQ(conf.details.at("segments_without_chain"), 0);  // found, and measured
  EXPECT_NEAR(conf.worst.at("relative_distance").get<double>(), 1e-3, 1e-15);
  // The triangles now also cover a sliver outside the domain: a real area defect.
  EXPECT_FALSE(part(r, "complex", "area").at("passed"));
  EXPECT_TRUE(check(r, "delaunay").passed);
}

TEST(verifyChecks, SteinerPointOffAnInteriorSegment) {
  // (4,6) splits the interior segment y = 6; both sides are domain, so moving it keeps
  // the area and the coverage, and only conformality (and here Delaunay: the cells below
  // and above are cocircular) can see it.
  Case c = ring_with_bar();
  c.mesh.points[vertex_at(c.mesh, 4, 6)].y = 6 + 8e-3;
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "conformality").passed);
  EXPECT_TRUE(check(r, "complex").passed) << check(r, "complex").summary;
  EXPECT_TRUE(check(r, "holes").passed);
}

// Issue 26 (chew's finding): an input point V one ulp off the interior segment PQ, strictly
// inside its span, the end of a second segment PV; the split point M of PQ is 1e-13 off it on
// the other side (within segment_tol). Both P-V-Q and P-M-Q are chains of mesh edges within the
// tolerance, and V is the nearer. The mesh is the constrained Delaunay triangulation of the
// constraints P-M, M-Q, P-V (decided by hand with exact incircles), so it verifies; the chain
// search took V, judged the true piece M-Q as an unconstrained edge and failed it (V is inside
// the circumcircle of B Q M). An input point off a segment is never its chain vertex: the
// tolerance is for rounded split points, and a valid input has no point inside a segment.
TEST(verifyChecks, AnInputPointWithinTheToleranceOfASegmentIsNotItsChainVertex) {
  Pslg in;
  const Point2 A{0, 0}, B{2, 0}, C{2, 2}, D{0, 2}, P{0.5, 1}, Q{1.5, 1};
  const Point2 V{1.2, std::nextafter(1.0, 2.0)}, M{1, 1 - 1e-13};
  in.points = {A, B, C, D, P, Q, V};
  in.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}, {4, 5, 0}, {4, 6, 0}};
  in.first_index = 0;
  TriMesh m;
  m.points = {A, B, C, D, P, Q, V, M};
  const Index a = 0, b = 1, c = 2, d = 3, p = 4, q = 5, v = 6, mid = 7;
  m.triangles = {{{a, b, mid}}, {{a, mid, p}}, {{b, q, mid}}, {{b, c, q}}, {{a, p, d}},
                 {{p, mid, v}}, {{mid, q, v}}, {{q, c, v}},   {{v, c, d}}, {{p, v, d}}};
  m.segments = {{a, b, 0}, {b, c, 0}, {c, d, 0}, {d, a, 0}, {p, mid, 0}, {mid, q, 0}, {p, v, 0}};
  m.first_index = 0;
  Options constrained;
  constrained.constrained = true;
  const Report r = verify_mesh(in, m, constrained);
  EXPECT_TRUE(r.passed()) << failing(r) << check(r, "delaunay").details.dump().substr(0, 800);
  EXPECT_EQ(check(r, "conformality").details.at("declared_output_segments_not_subsegments"), 0);
  // The triangulation with P-V flipped to M-D is not constrained Delaunay then (P-V is a
  // segment, so the flip removes a constraint): the check that now reads the right chain
  // still fails what it should.
  TriMesh flipped = m;
  flipped.triangles[5] = {{p, mid, d}};
  flipped.triangles[9] = {{mid, v, d}};
  EXPECT_FALSE(verify_mesh(in, flipped, constrained).passed());
}

TEST(verifyChecks, DeletedTriangleFailsAreaAndHoles) {
  Case c = ring_with_bar();
  // The upper-left triangle of cell [1,2]x[1,2], away from every segment.
  const auto t = testing::triangle_containing(c.mesh, 1.25, 1.75);
  c.mesh.triangles.erase(c.mesh.triangles.begin() + static_cast<std::ptrdiff_t>(t));
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "complex").passed);
  EXPECT_FALSE(part(r, "complex", "area").at("passed"));
  EXPECT_FALSE(check(r, "holes").passed);
  EXPECT_EQ(part(r, "holes", "boundary_edges").at("count"), 3);
  EXPECT_EQ(part(r, "complex", "area").at("difference").at("exact"), "-1/2");
  EXPECT_TRUE(check(r, "conformality").passed);
}

// The basic checks run in three stages of two halves on two threads (verify/verify.cpp) and in
// order on one: the report must be the same, here on a mesh where four checks fail at once
// (a flipped edge, a deleted triangle, a reversed one, a Steiner point off its segment), so
// that every half has defects and witnesses to get wrong.
TEST(verifyChecks, OneThreadAndTwoGiveTheSameReportOnADefectiveMesh) {
  Case c = ring_with_bar();
  testing::flip_edge(c.mesh, vertex_at(c.mesh, 2, 0), vertex_at(c.mesh, 2, 1));
  auto& tri = c.mesh.triangles[testing::triangle_containing(c.mesh, 5.75, 6.25)];
  std::swap(tri.v[1], tri.v[2]);
  c.mesh.triangles.erase(c.mesh.triangles.begin() +
                         static_cast<std::ptrdiff_t>(testing::triangle_containing(c.mesh, 1.25, 1.75)));
  c.mesh.points[vertex_at(c.mesh, 4, 0)].y += 0.25;  // a chain vertex of the bottom segment, off it
  Options o;
  o.min_angle_deg = 30;
  o.threads = 1;
  const Json one = verify_mesh(c.input, c.mesh, o).to_json();
  o.threads = 2;
  const Json two = verify_mesh(c.input, c.mesh, o).to_json();
  ASSERT_EQ(one.at("checks").size(), 5u);
  std::size_t failed = 0;
  for (std::size_t i = 0; i < one.at("checks").size(); ++i) {
    EXPECT_EQ(one.at("checks")[i].dump(), two.at("checks")[i].dump());
    failed += !one.at("checks")[i].at("passed").get<bool>();
  }
  EXPECT_GE(failed, 4u) << one.dump(1);
  EXPECT_EQ(one.at("setup").at("mesh"), two.at("setup").at("mesh"));
  EXPECT_EQ(one.at("setup").at("input"), two.at("setup").at("input"));
}

TEST(verifyChecks, DuplicatedTriangleFailsComplex) {
  Case c = ring_with_bar();
  c.mesh.triangles.push_back(c.mesh.triangles[testing::triangle_containing(c.mesh, 6.75, 2.25)]);
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "complex").passed);
  EXPECT_EQ(part(r, "complex", "edges").at("count"), 3);
  EXPECT_FALSE(part(r, "complex", "area").at("passed"));
  EXPECT_EQ(part(r, "complex", "area").at("difference").at("exact"), "1/2");
}

TEST(verifyChecks, ReversedTriangleFailsOrientation) {
  Case c = ring_with_bar();
  auto& tri = c.mesh.triangles[testing::triangle_containing(c.mesh, 5.75, 6.25)];
  std::swap(tri.v[1], tri.v[2]);
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "complex").passed);
  EXPECT_EQ(part(r, "complex", "orientation").at("count"), 1);
  EXPECT_EQ(check(r, "complex").witness.at("part"), "orientation");
}

TEST(verifyChecks, VertexMovedSoThatTrianglesOverlapFailsComplex) {
  // (2,2) is interior, its link the hexagon (1,1) (2,1) (3,2) (3,3) (2,3) (1,2). Inside
  // the hexagon a move is legal (only Delaunay can object); past its edge (3,2)-(3,3)
  // the triangles on (3,2)-(3,3) and on (2,1)-(3,2) fold over (turn clockwise).
  Case c = ring_with_bar();
  c.mesh.points[vertex_at(c.mesh, 2, 2)] = {2.75, 2.5};
  Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_TRUE(check(r, "complex").passed);
  EXPECT_FALSE(check(r, "delaunay").passed);
  c.mesh.points[vertex_at(c.mesh, 2.75, 2.5)] = {3.5, 2.25};
  r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "complex").passed);
  EXPECT_EQ(part(r, "complex", "orientation").at("count"), 2);
  EXPECT_EQ(part(r, "complex", "orientation").at("clockwise"), 2);
}

TEST(verifyChecks, FanWindingTwiceFailsComplex) {
  // Five triangles around the origin, each turning 144 degrees: every triangle is
  // counter-clockwise and every edge is shared correctly, but the fan covers the plane
  // around the centre twice. Only the winding count (and the area) can see this.
  TriMesh m;
  m.first_index = 0;
  m.points.push_back({0, 0});
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < 5; ++k) m.points.push_back({std::cos(k * 0.8 * pi), std::sin(k * 0.8 * pi)});
  for (Index k = 0; k < 5; ++k) m.triangles.push_back({{0, 1 + k, 1 + (k + 1) % 5}});
  // The input: the convex pentagon of the five outer points (in angular order 1, 4, 2, 5, 3),
  // so that the domain has area and the verifier judges the mesh.
  Pslg input;
  input.points = m.points;
  input.segments = {{1, 4, 0}, {4, 2, 0}, {2, 5, 0}, {5, 3, 0}, {3, 1, 0}};
  const Report r = verify_mesh(input, m, Options{});
  const auto fans = part(r, "complex", "vertex_fans");
  EXPECT_FALSE(fans.at("passed"));
  EXPECT_EQ(fans.at("witnesses")[0].at("vertex"), 0);
  EXPECT_EQ(fans.at("witnesses")[0].at("max_turns"), 2);
  EXPECT_EQ(part(r, "complex", "orientation").at("count"), 0);
  EXPECT_EQ(part(r, "complex", "edges").at("count"), 0);
}

TEST(verifyChecks, EncroachmentAcrossAHoleFailsConformingPassesConstrained) {
  const Case c = testing::slot();
  const Report conforming = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_EQ(failing(conforming), "delaunay ") << conforming.to_json().dump(2);
  const auto discs = part(conforming, "delaunay", "diametral_discs");
  EXPECT_EQ(discs.at("count"), 4);  // the four unit subsegments of the slot's lower side
  EXPECT_EQ(check(conforming, "delaunay").worst.at("not_locally_delaunay"), 0);
  // The encroaching vertex lies on the far side of the slot.
  const auto& w = check(conforming, "delaunay").witness;
  EXPECT_EQ(w.at("encroaching_vertex").at("y"), 1.25);
  EXPECT_EQ(w.at("subsegment")[0].at("y"), 1.0);

  Options constrained;
  constrained.constrained = true;
  const Report cdt = verify_mesh(c.input, c.mesh, constrained);
  EXPECT_TRUE(cdt.passed()) << cdt.to_json().dump(2);
}

TEST(verifyChecks, FilledHoleFailsHolesAndCoverage) {
  // The same grid without the hole cut out: the hole's seed is inside triangles.
  Case c = ring_with_bar();
  std::vector<testing::Row> rows;
  for (int j = 0; j <= 8; ++j) rows.push_back({static_cast<double>(j), testing::range(0, 8, 1)});
  c.mesh = testing::row_mesh(rows);
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "holes").passed);
  EXPECT_GE(part(r, "holes", "hole_seeds").at("count"), 1);
  EXPECT_FALSE(part(r, "complex", "domain_sides").at("passed"));
  EXPECT_EQ(part(r, "complex", "area").at("difference").at("exact"), "4");
}

TEST(verifyChecks, MissingInputPointFailsComplex) {
  Case c = ring_with_bar();
  c.input.points.push_back({0.5, 7.25});  // an isolated input point the mesh lacks
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "complex").passed);
  EXPECT_EQ(part(r, "complex", "input_points").at("count"), 1);
}

TEST(verifyChecks, TJunctionOnBoundaryFailsComplex) {
  // The square [0,2]^2 as two strips meeting along y = 1: the upper strip has a vertex at
  // (1,1), the lower one does not, so its edge (0,1)-(2,1) passes through that vertex.
  // The cover is exact (the area and every fan are fine); only the T-junction test sees it.
  TriMesh m;
  m.first_index = 0;
  m.points = {{0, 0}, {2, 0}, {2, 1}, {0, 1}, {1, 1}, {0, 2}, {2, 2}};
  m.triangles = {{{0, 1, 2}}, {{0, 2, 3}}, {{3, 4, 5}}, {{4, 6, 5}}, {{4, 2, 6}}};
  testing::PslgBuilder b;
  b.polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const Report r = verify_mesh(b.g, m, Options{});
  const auto tj = part(r, "complex", "t_junctions");
  EXPECT_EQ(tj.at("count"), 1);  // (1,1) inside the lower strip's boundary edge (0,1)-(2,1)
  EXPECT_EQ(tj.at("witnesses")[0].at("vertex_inside").at("x"), 1.0);
  EXPECT_TRUE(part(r, "complex", "area").at("passed"));
  EXPECT_TRUE(part(r, "complex", "vertex_fans").at("passed"));
}

TEST(verifyChecks, BadIndicesAreReportedNotFollowed) {
  Case c = ring_with_bar();
  c.mesh.triangles[3].v[1] = 100000;                 // out of range
  c.mesh.triangles[4].v[2] = c.mesh.triangles[4].v[0];  // repeated corner
  const Report r = verify_mesh(c.input, c.mesh, Options{});
  EXPECT_FALSE(check(r, "complex").passed);
  EXPECT_EQ(part(r, "complex", "indices").at("count"), 2);
}

TEST(verifyChecks, ReportExplainsItself) {
  const Case c = ring_with_bar();
  Options o;
  o.min_angle_deg = 30;
  const Json j = verify_mesh(c.input, c.mesh, o).to_json();
  EXPECT_EQ(j.at("schema"), "drlab.verify/2");
  EXPECT_TRUE(j.at("passed"));
  ASSERT_EQ(j.at("checks").size(), 5u);
  const std::vector<std::string> names = {"complex", "delaunay", "conformality", "angles", "holes"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto& ch = j.at("checks")[i];
    EXPECT_EQ(ch.at("name"), names[i]);
    EXPECT_FALSE(ch.at("what").get<std::string>().empty());
    EXPECT_EQ(ch.at("status"), "PASS");
    for (const char* key : {"passed", "summary", "worst", "witness", "details"}) EXPECT_TRUE(ch.contains(key)) << key;
  }
  EXPECT_EQ(j.at("setup").at("options").at("min_angle_deg"), 30.0);
  EXPECT_EQ(j.at("setup").at("mesh").at("triangles"), 120);
  EXPECT_EQ(j.at("context").at("drlab_version"), std::string(kVersion));
}

TEST(verifyChecks, OptionsOutOfRangeThrow) {
  const Case c = ring_with_bar();
  Options o;
  o.segment_tol = -1;
  EXPECT_THROW(verify_mesh(c.input, c.mesh, o), std::invalid_argument);
  Options a;
  a.min_angle_deg = 200;
  EXPECT_THROW(verify_mesh(c.input, c.mesh, a), std::invalid_argument);
}

}  // namespace
}  // namespace drlab::verify
