// PSLG validation (engine/kernel/validate.h): each defect named with file, line and items;
// exact decisions on near-degenerate input; the shared inputs validate clean; and a
// 50,000-segment coastline validates in well under a second.
#include "tests/kernel/fixtures.h"
#include "tests/shared_data.h"
#include "engine/kernel/validate.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include <unistd.h>  // getpid: a directory of this process

#include "engine/core/io.h"

namespace drlab::kernel {
namespace {

using testing::coastline;
using testing::in_memory;

std::string shared(const std::string& name) { return std::string(DRLAB_SHARED_DATA) + "/" + name; }

::testing::AssertionResult has_problem(const Diagnostics& d, int line, const std::string& text) {
  for (const auto& item : d.items()) {
    if (item.line == line && item.message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no problem at line " << line << " containing \"" << text << "\" in:\n"
                                       << d.str();
}

// Parses a .poly text (which must be well-formed) and validates it with its lines.
Diagnostics validate_text(const std::string& text, const std::string& name = "test.poly") {
  std::istringstream in(text);
  SourceMap where;
  const Pslg g = parse_poly(in, name, &where);
  return validate_pslg(g, where);
}



// ---- clean inputs ----------------------------------------------------------------------

TEST(Validate, SharedInputsAreClean) {
  DRLAB_REQUIRE_SHARED_DATA();
  for (const char* name : {"superior.poly", "A.poly", "face.poly", "la.poly"}) {
    SourceMap where;
    const Pslg g = read_poly(shared(name), &where);
    const Diagnostics d = validate_pslg(g, where);
    EXPECT_TRUE(d.empty()) << name << ":\n" << d.str();
  }
}

TEST(Validate, EmptyAndTinyPslgsAreClean) {
  EXPECT_TRUE(validate_pslg(Pslg{}).empty());
  EXPECT_TRUE(validate_pslg(in_memory({{0, 0}}, {})).empty());
  EXPECT_TRUE(validate_pslg(in_memory({{0, 0}, {1, 0}, {0, 1}}, {{0, 1}, {1, 2}, {2, 0}})).empty());
}

// ---- each defect, with its message ------------------------------------------------------

// Segment 7 (vertices 3-9) on line 40 crosses segment 12 (vertices 5-6) on line 45; the
// other ten segments are a convex chain far away and the sides of the crossing's square.
TEST(Validate, CrossingMessageNamesFileLinesAndItems) {
  std::string text = "12 2 0 0\n";
  const char* vertices[] = {"10 0", "11 1", "0 0", "12 4", "0 2", "2 0", "13 9", "14 16", "2 2", "15 25", "16 36", "17 49"};
  for (int i = 0; i < 12; ++i) text += std::to_string(i + 1) + " " + vertices[i] + "\n";  // lines 2-13
  for (int line = 14; line <= 32; ++line) text += "# padding\n";
  text += "12 0\n";  // line 33
  const char* segments[] = {"1 2", "2 4", "4 7", "7 8", "8 10", "10 11", "3 9", "11 12", "3 5", "9 6", "6 3", "5 6"};
  for (int s = 0; s < 12; ++s) text += std::to_string(s + 1) + " " + segments[s] + "\n";  // lines 34-45
  text += "0\n";
  const Diagnostics d = validate_text(text, "file.poly");
  EXPECT_EQ(d.str(), "file.poly:40: segment 7 (vertices 3-9) crosses segment 12 (vertices 5-6, line 45)");
}

TEST(Validate, DuplicatePointsNameBothVerticesAndLines) {
  const Diagnostics d = validate_text("5 2 0 0\n1 0 0\n2 1 2\n3 5 5\n4 1 2\n5 1 2\n0 0\n0\n");
  EXPECT_TRUE(has_problem(d, 5, "vertex 4 has the same coordinates (1, 2) as vertex 2 (line 3)"));
  EXPECT_TRUE(has_problem(d, 6, "vertex 5 has the same coordinates (1, 2) as vertex 2 (line 3)"));
  EXPECT_EQ(d.items().size(), 2u) << d.str();
  // -0 and +0 are the same point.
  EXPECT_TRUE(has_problem(validate_pslg(in_memory({{0.0, 1}, {-0.0, 1}}, {})), 0, "vertex 2 has the same coordinates"));
}

TEST(Validate, EndpointThatDoesNotExist) {
  // Built in memory (as a generator would), so no reader has checked it.
  const Diagnostics d = validate_pslg(in_memory({{0, 0}, {1, 0}, {0, 1}}, {{0, 1}, {1, 7}, {kNoIndex, 2}}));
  EXPECT_TRUE(has_problem(d, 0, "segment 2 (vertices 2-8): endpoint 8 does not exist (the PSLG has 3 vertices)"));
  EXPECT_TRUE(has_problem(d, 0, "segment 3 (vertices none-3): endpoint none does not exist"));
  EXPECT_EQ(d.items().size(), 2u) << d.str();
  EXPECT_EQ(d.items()[0].file, "<in-memory PSLG>");
}

TEST(Validate, ZeroLengthSegments) {
  const Diagnostics d = validate_text("3 2 0 0\n1 0 0\n2 3 3\n3 3 3\n2 0\n1 1 1\n2 2 3\n0\n");
  EXPECT_TRUE(has_problem(d, 6, "segment 1 (vertices 1-1) has zero length: both endpoints are vertex 1"));
  EXPECT_TRUE(has_problem(d, 7, "segment 2 (vertices 2-3) has zero length: vertex 2 and vertex 3 have the same "
                                "coordinates (3, 3)"));
  EXPECT_TRUE(has_problem(d, 4, "vertex 3 has the same coordinates (3, 3) as vertex 2 (line 3)"));
  EXPECT_EQ(d.items().size(), 3u) << d.str();
}

TEST(Validate, DuplicateSegmentsAreNotAlsoOverlaps) {
  const Diagnostics d = validate_text("3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n4 0\n1 1 2\n2 2 3\n3 2 1\n4 1 2\n0\n");
  EXPECT_TRUE(has_problem(d, 8, "segment 3 (vertices 2-1) duplicates segment 1 (vertices 1-2, line 6)"));
  EXPECT_TRUE(has_problem(d, 9, "segment 4 (vertices 1-2) duplicates segment 1 (vertices 1-2, line 6)"));
  EXPECT_EQ(d.items().size(), 2u) << d.str();
}

TEST(Validate, TouchingOverlappingAndCoincidentSegments) {
  // 1-2 is the base (0,0)-(4,0); 3 at (2,0) is the foot of 3-4 (a T junction); 5-6 lies
  // along the base from (3,0) to (6,0); 7 and 8 duplicate the base's endpoints' coordinates.
  const Diagnostics d = validate_text(
      "8 2 0 0\n1 0 0\n2 4 0\n3 2 0\n4 2 3\n5 3 0\n6 6 0\n7 0 0\n8 4 0\n"
      "4 0\n1 1 2\n2 3 4\n3 5 6\n4 7 8\n0\n");
  EXPECT_TRUE(has_problem(d, 11, "segment 1 (vertices 1-2) touches segment 2 (vertices 3-4, line 12): vertex 3 lies "
                                 "in the interior of segment 1"));
  EXPECT_TRUE(has_problem(d, 11, "segment 1 (vertices 1-2) overlaps segment 3 (vertices 5-6, line 13)"));
  EXPECT_TRUE(has_problem(d, 11, "segment 1 (vertices 1-2) coincides with segment 4 (vertices 7-8, line 14)"));
  EXPECT_TRUE(has_problem(d, 13, "segment 3 (vertices 5-6) overlaps segment 4 (vertices 7-8, line 14)"));
  EXPECT_TRUE(has_problem(d, 8, "vertex 7 has the same coordinates (0, 0) as vertex 1 (line 2)"));
  EXPECT_TRUE(has_problem(d, 9, "vertex 8 has the same coordinates (4, 0) as vertex 2 (line 3)"));
  // The T junction's foot is also inside the coincident copy of the base.
  EXPECT_TRUE(has_problem(d, 12, "segment 2 (vertices 3-4) touches segment 4 (vertices 7-8, line 14): vertex 3 lies "
                                 "in the interior of segment 4"));
  EXPECT_EQ(d.items().size(), 7u) << d.str();
}

TEST(Validate, PointInsideASegment) {
  const Diagnostics d = validate_text("4 2 0 0\n1 0 0\n2 4 4\n3 1 1\n4 1 2\n1 0\n1 1 2\n0\n");
  EXPECT_TRUE(has_problem(d, 4, "vertex 3 lies in the interior of segment 1 (vertices 1-2, line 7)"));
  EXPECT_EQ(d.items().size(), 1u) << d.str();
}

TEST(Validate, DecisionsAreExactNotEpsilon) {
  const double third = 1.0 / 3.0;  // the double nearest 1/3 lies exactly on y = x
  const Pslg on = in_memory({{0, 0}, {1, 1}, {third, third}}, {{0, 1}});
  EXPECT_TRUE(has_problem(validate_pslg(on), 0, "vertex 3 lies in the interior of segment 1"));
  const Pslg off = in_memory({{0, 0}, {1, 1}, {third, std::nextafter(third, 1.0)}}, {{0, 1}});
  EXPECT_TRUE(validate_pslg(off).empty()) << validate_pslg(off).str();
  // Two segments one unit in the last place apart at their closest: disjoint, not touching.
  const double y = std::nextafter(1.0, 2.0);
  const Pslg near = in_memory({{0, 0}, {2, 2}, {1, y}, {0, 5}}, {{0, 1}, {2, 3}});
  EXPECT_TRUE(validate_pslg(near).empty()) << validate_pslg(near).str();
  const Pslg touching = in_memory({{0, 0}, {2, 2}, {1, 1}, {0, 5}}, {{0, 1}, {2, 3}});
  EXPECT_TRUE(has_problem(validate_pslg(touching), 0, "touches"));
}

TEST(Validate, NonFiniteCoordinatesAndSeeds) {
  Pslg g = in_memory({{0, 0}, {std::nan(""), 0}, {1, std::numeric_limits<double>::infinity()}, {1, 1}},
                     {{0, 1}, {0, 3}});
  g.holes = {{0.25, 0.5}, {std::nan(""), 1}};
  g.regions = {{{0.25, std::nan("")}, 1, -1}};
  const Diagnostics d = validate_pslg(g);
  EXPECT_TRUE(has_problem(d, 0, "vertex 2: coordinates (nan, 0) are not finite"));
  EXPECT_TRUE(has_problem(d, 0, "vertex 3: coordinates (1, inf) are not finite"));
  EXPECT_TRUE(has_problem(d, 0, "hole 2: seed (nan, 1) is not finite"));
  EXPECT_TRUE(has_problem(d, 0, "region 1: seed (0.25, nan) is not finite"));
  EXPECT_EQ(d.items().size(), 4u) << d.str();  // segment 1 (to the NaN vertex) is not tested further
}

// Check 9 (issue #10): a hole seed on a segment or at an input point removes an undefined
// side (a seed on a dangling segment made cdt, ruppert and cgal remove the whole square, the
// verifier nothing); it is reported at the hole's line. One ulp off the segment is fine.
TEST(Validate, HoleSeedOnASegmentOrAtAVertexIsAProblemAtItsLine) {
  const std::string square_with_slit =
      "6 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.25 0.5\n6 0.75 0.5\n"
      "5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 5 6\n";
  const Diagnostics on = validate_text(square_with_slit + "1\n1 0.5 0.5\n");
  EXPECT_TRUE(has_problem(on, 15, "hole 1: seed (0.5, 0.5) lies on segment 5 (vertices 5-6, line 13)")) << on.str();
  EXPECT_EQ(on.items().size(), 1u) << on.str();
  const Diagnostics at = validate_text(square_with_slit + "1\n1 0.75 0.5\n");
  EXPECT_TRUE(has_problem(at, 15, "hole 1: seed (0.75, 0.5) is vertex 6 (line 7)")) << at.str();
  const Diagnostics boundary = validate_text(square_with_slit + "1\n1 0.5 0\n");
  EXPECT_TRUE(has_problem(boundary, 15, "lies on segment 1 (vertices 1-2, line 9)")) << boundary.str();
  const double off = std::nextafter(0.5, 1.0);
  std::ostringstream near;
  near.precision(17);
  near << square_with_slit << "1\n1 0.5 " << off << "\n";
  EXPECT_TRUE(validate_text(near.str()).empty()) << validate_text(near.str()).str();
}

TEST(Validate, InconsistentArraysOfAnInMemoryPslg) {
  Pslg g = in_memory({{0, 0}, {1, 0}}, {});
  g.point_markers = {1};
  g.attributes_per_point = 2;
  g.point_attributes = {1, 2, 3};
  const Diagnostics d = validate_pslg(g);
  EXPECT_TRUE(has_problem(d, 0, "1 point markers for 2 points"));
  EXPECT_TRUE(has_problem(d, 0, "3 point attributes for 2 points with 2 each"));
}

TEST(Validate, ZeroBasedNamesFollowTheFile) {
  const Diagnostics d = validate_pslg(in_memory({{0, 0}, {2, 2}, {0, 2}, {2, 0}}, {{0, 1}, {2, 3}}, 0));
  EXPECT_EQ(d.str(), "<in-memory PSLG>: segment 0 (vertices 0-1) crosses segment 1 (vertices 2-3)");
}

// ---- many problems: all of them, in a deterministic order, up to the cap ------------------

TEST(Validate, ManyProblemsDeterministicallyOrdered) {
  // Vertex 6 duplicates vertex 1 (so segments 1 and 4 meet only there: not a new problem),
  // segment 3 has zero length, segments 1 and 2 cross, and vertex 5 lies on segment 4.
  const std::string text =
      "7 2 0 0\n1 0 0\n2 2 2\n3 0 2\n4 2 0\n5 1 0\n6 0 0\n7 9 9\n"
      "4 0\n1 1 2\n2 3 4\n3 7 7\n4 4 6\n0\n";
  const Diagnostics d = validate_text(text);
  ASSERT_EQ(d.items().size(), 4u) << d.str();
  // Kinds in the documented order: zero length, duplicate points, crossings, points on segments.
  EXPECT_EQ(d.items()[0].str(), "test.poly:12: segment 3 (vertices 7-7) has zero length: both endpoints are vertex 7");
  EXPECT_EQ(d.items()[1].str(), "test.poly:7: vertex 6 has the same coordinates (0, 0) as vertex 1 (line 2)");
  EXPECT_EQ(d.items()[2].str(), "test.poly:10: segment 1 (vertices 1-2) crosses segment 2 (vertices 3-4, line 11)");
  EXPECT_EQ(d.items()[3].str(), "test.poly:6: vertex 5 lies in the interior of segment 4 (vertices 4-6, line 13)");
  EXPECT_EQ(d.str(), validate_text(text).str());
}

TEST(Validate, CapListsFiftyAndCountsTheRest) {
  // A 30 x 30 grid of crossing segments: 900 crossings.
  Pslg g;
  for (int k = 0; k < 30; ++k) {
    const Index base = static_cast<Index>(g.points.size());
    g.points.push_back({-1, static_cast<double>(k)});
    g.points.push_back({30, static_cast<double>(k)});
    g.points.push_back({k + 0.5, -1});
    g.points.push_back({k + 0.5, 30});
    g.segments.push_back({base, base + 1});
    g.segments.push_back({base + 2, base + 3});
  }
  const Diagnostics d = validate_pslg(g);
  EXPECT_EQ(d.items().size(), Diagnostics::kDefaultCap);
  EXPECT_EQ(d.items().size() + d.dropped(), 900u);
  EXPECT_NE(d.str().find("... and 850 more problems"), std::string::npos);
}

// ---- scale ------------------------------------------------------------------------------

TEST(Validate, FiftyThousandSegmentCoastlineScales) {
  const Pslg g = coastline(50000);
  const auto start = std::chrono::steady_clock::now();
  const Diagnostics d = validate_pslg(g);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(d.empty()) << d.str();
  // Recorded for the test report, never asserted: unit tests carry no timing thresholds.
  RecordProperty("validate_seconds", std::to_string(seconds));

  // One spike across the whole coastline: every crossing is found, nothing else.
  Pslg spiked = g;
  const Index a = static_cast<Index>(spiked.points.size());
  spiked.points.push_back({-2, 0.001});
  spiked.points.push_back({2, 0.002});
  spiked.segments.push_back({a, a + 1});
  const Diagnostics s = validate_pslg(spiked);
  EXPECT_EQ(s.items().size(), 2u) << s.str();  // it crosses the closed curve twice
  for (const auto& item : s.items()) EXPECT_NE(item.message.find("crosses segment 50000"), std::string::npos);
}

// fuzz_readers: a .poly whose vertex section is empty takes its vertices from the .node
// beside it; a problem at one of those vertices had line 0 in the .poly. It is named at its
// line of the .node, and a segment's problem stays in the .poly.
TEST(Validate, AProblemAtAVertexFromTheNodeBesideThePolyNamesTheNodesLine) {
  const auto dir = std::filesystem::temp_directory_path() / ("drlab_validate_node_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string node = (dir / "in.node").string(), poly = (dir / "in.poly").string();
  std::ofstream(node) << "# points\n4 2 0 0\n1 0 0\n2 4 0\n3 2 0\n4 2 0\n";
  std::ofstream(poly) << "0 2 0 0\n1 0\n1 1 2\n0\n";
  SourceMap where;
  const Pslg g = read_poly(poly, &where);
  const Diagnostics d = validate_pslg(g, where);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(d.items().size(), 3u) << d.str();
  EXPECT_EQ(d.items()[0].str(), node + ":6: vertex 4 has the same coordinates (2, 0) as vertex 3 (line 5)");
  EXPECT_EQ(d.items()[1].str(), node + ":5: vertex 3 lies in the interior of segment 1 (vertices 1-2, " + poly + " line 3)");
  for (const Diagnostic& p : d.items()) EXPECT_GE(p.line, 1) << p.str();
}

}  // namespace
}  // namespace drlab::kernel
