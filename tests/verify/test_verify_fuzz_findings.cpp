// Inputs the fuzz targets of fuzz/ found (README, "Fuzzing"), each a test named after what it
// shows. The reproducers are tiny, so the meshes are written out here rather than built.
#include <gtest/gtest.h>

#include "engine/core/pslg.h"
#include "verify/verify.h"

namespace {

using drlab::Pslg;
using drlab::TriMesh;

Pslg unit_square() {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  g.first_index = 0;
  return g;
}

// fuzz_verify: the complex check's first witness was the duplicate-vertices part's, an array
// of two vertices, and naming its part by `witness["part"]` threw nlohmann's type_error.305
// out of verify_mesh (drlab verify exited 3 instead of 1).
TEST(VerifyFuzzFindings, ATriangleOnADuplicateOfAnotherVertexFailsTheComplexCheckWithAReport) {
  TriMesh m;
  m.first_index = 0;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};  // vertex 4 duplicates vertex 0
  m.triangles = {{{4, 1, 2}}, {{0, 2, 3}}};
  m.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  for (const bool constrained : {false, true}) {
    drlab::verify::Options o;
    o.constrained = constrained;
    drlab::verify::Report r;
    ASSERT_NO_THROW(r = drlab::verify::verify_mesh(unit_square(), m, o));
    EXPECT_FALSE(r.passed());
    const auto* complex = r.find("complex");
    ASSERT_NE(complex, nullptr);
    EXPECT_FALSE(complex->passed);
    ASSERT_TRUE(complex->witness.is_object());
    EXPECT_EQ(complex->witness.at("part"), "duplicate_vertices");
    ASSERT_EQ(complex->witness.at("items").size(), 2u);
    EXPECT_NO_THROW((void)r.to_json().dump());
  }
}

// fuzz_mesh (UndefinedBehaviorSanitizer): the input domain's per-vertex sweep formed
// `null + 1` on a PSLG without segments (an empty vector's data()). A single point has no
// domain to mesh: an empty mesh of it is reported, and every check has a verdict.
TEST(VerifyFuzzFindings, APslgOfOnePointAndNoSegmentIsVerifiedWithoutUndefinedBehaviour) {
  Pslg g;
  g.points = {{0, 0}};
  g.first_index = 1;
  TriMesh m;
  m.points = {{0, 0}};
  const drlab::verify::Report r = drlab::verify::verify_mesh(g, m, {});
  EXPECT_EQ(r.checks.size(), 5u);
  EXPECT_NO_THROW((void)r.to_json().dump());
}

}  // namespace
