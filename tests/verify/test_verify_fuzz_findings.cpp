// Inputs the fuzz targets of fuzz/ found (README, "Fuzzing"), each a test named after what it
// shows. The reproducers are tiny, so the meshes are written out here rather than built.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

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
// domain: the sweep runs (under the sanitizer in scripts/test.sh) and the verifier then
// refuses to judge a mesh of an empty domain, an input error (issue #10: `ok` with no
// triangle is no longer a run drlab mesh makes).
TEST(VerifyFuzzFindings, APslgOfOnePointIsAnEmptyDomainRefusedWithoutUndefinedBehaviour) {
  Pslg g;
  g.points = {{0, 0}};
  g.first_index = 1;
  TriMesh m;
  m.points = {{0, 0}};
  try {
    (void)drlab::verify::verify_mesh(g, m, {});
    ADD_FAILURE() << "verify_mesh judged a mesh of an empty domain";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the input's domain is empty"), std::string::npos) << e.what();
  }
}

// A hole seed on a segment removes an undefined side: the verifier refuses the input rather
// than pick one (drlab mesh refuses it at validation, kernel/validate.h check 9).
TEST(VerifyFuzzFindings, AHoleSeedOnASegmentIsRefused) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}, {0, 2, 0}};
  g.holes = {{0.5, 0.5}};
  TriMesh m;
  m.points = g.points;
  m.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
  EXPECT_THROW((void)drlab::verify::verify_mesh(g, m, {}), std::invalid_argument);
  g.holes = {{0.75, 0.25}};  // inside triangle 0-1-2: its region is removed, the other kept
  m.triangles = {{{0, 2, 3}}};
  const drlab::verify::Report r = drlab::verify::verify_mesh(g, m, {});
  EXPECT_TRUE(r.passed()) << r.to_json().dump(1);
}

}  // namespace
