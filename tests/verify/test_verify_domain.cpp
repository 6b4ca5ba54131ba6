// The domain is computed from the input PSLG alone: faces by exact angular tracing, nesting
// by exact point-in-polygon, hole seeds removing the face that contains them.
#include "tests/shared_data.h"
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/io.h"
#include "tests/verify/mesh_builders.h"
#include "verify/mesh/input_domain.h"

namespace drlab::verify {
namespace {

TEST(verifyDomain, NestedHoleIslandAndBar) {
  // Square 10x10; a 6x6 hole inside; inside the hole an island 2x2 (meshed again:
  // Triangle only removes the face the seed is in); a bar splitting the outer ring's
  // top part off; a dangling segment into the ring (a zero-area tree walk of the ring).
  testing::PslgBuilder b;
  b.polygon({{0, 0}, {10, 0}, {10, 9}, {10, 10}, {0, 10}, {0, 9}});  // sides split for the bar
  b.polygon({{2, 2}, {8, 2}, {8, 8}, {2, 8}});
  b.polygon({{4, 4}, {6, 4}, {6, 6}, {4, 6}});
  b.segment(0, 9, 10, 9);
  b.segment(9, 1, 9, 1.5);  // isolated segment inside the ring: its own component
  b.hole(3, 3);
  const InputDomain d = build_input_domain(b.g);
  // Faces: the square below the bar (outer walk (0,0)..(10,9)..(0,9)), the strip above
  // the bar, the hole region, the island.
  EXPECT_EQ(d.faces.size(), 4u);
  // 100 - 36 + 4 = 68, twice that.
  EXPECT_EQ(d.domain_area2, Rational(136));
  EXPECT_TRUE(d.problems.empty());
  const auto& bar = d.segments[14];
  EXPECT_TRUE(d.faces[bar.left_face].in_domain);
  EXPECT_TRUE(d.faces[bar.right_face].in_domain);
  EXPECT_NE(bar.left_face, bar.right_face);
  const auto& hole_side = d.segments[6];  // (2,2)-(8,2): left is the hole face
  EXPECT_FALSE(d.faces[hole_side.left_face].in_domain);
  EXPECT_TRUE(d.faces[hole_side.right_face].in_domain);
  const auto& outer = d.segments[0];  // (0,0)-(10,0): right is the unbounded face
  EXPECT_EQ(outer.right_face, InputDomain::kUnbounded);
  const auto& tree = d.segments[15];  // both sides: the ring face
  EXPECT_EQ(tree.left_face, tree.right_face);
  EXPECT_TRUE(d.faces[tree.left_face].in_domain);
}

TEST(verifyDomain, SeedOnASegmentIsAnInputProblem) {
  testing::PslgBuilder b;
  b.polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  b.hole(2, 0);
  const InputDomain d = build_input_domain(b.g);
  EXPECT_EQ(d.hole_face[0], InputDomain::kOnSegment);
  EXPECT_EQ(d.domain_area2, Rational(32));
  EXPECT_EQ(d.problems.size(), 1u);
}

TEST(verifyDomain, LakeSuperiorAreaMatchesShoelace) {
  DRLAB_REQUIRE_SHARED_DATA();
  // superior.poly: an outer loop and six island loops, each with a hole seed. The domain
  // is the outer loop's area minus the islands'.
  // Appended in place: gcc 12 at -O1 warns falsely (-Warray-bounds) on std::string(...) + "...".
  std::string path = DRLAB_SHARED_DATA;
  path += "/superior.poly";
  const Pslg g = read_poly(path);
  const InputDomain d = build_input_domain(g);
  EXPECT_TRUE(d.problems.empty()) << d.problems.front();
  EXPECT_EQ(d.faces.size(), 7u);
  long double outer = 0, islands = 0;
  for (std::size_t i = 0; i < d.walk_area2.size(); ++i) {
    const long double a = exact::approx(d.walk_area2[i]) / 2;
    if (a > 0 && a > outer) outer = a;
  }
  for (const auto& f : d.faces) {
    if (!f.in_domain) islands += exact::approx(f.area2) / 2;
  }
  const long double domain = exact::approx(d.domain_area2) / 2;
  EXPECT_NEAR(static_cast<double>(domain), static_cast<double>(outer - islands), 1e-12);
  EXPECT_EQ(std::count_if(d.faces.begin(), d.faces.end(), [](const auto& f) { return f.in_domain; }), 1);
}

TEST(verifyDomain, WindingNumberIsExactOnTheBoundary) {
  const std::vector<Point2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(winding_number(sq, {0.5, 0.5}).winding, 1);
  EXPECT_TRUE(winding_number(sq, {1, 0.3}).on_boundary);
  EXPECT_FALSE(winding_number(sq, {std::nextafter(1.0, 2.0), 0.3}).on_boundary);
  EXPECT_EQ(winding_number(sq, {std::nextafter(1.0, 2.0), 0.3}).winding, 0);
  EXPECT_EQ(winding_number(sq, {std::nextafter(1.0, 0.0), 0.3}).winding, 1);
}

}  // namespace
}  // namespace drlab::verify
