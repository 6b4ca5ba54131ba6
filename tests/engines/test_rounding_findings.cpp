// Issue 26, requirements 1 and 2: inputs whose vertices lie less than an ulp off a segment,
// strictly inside its span, built by hand as the issue describes them. For every refinement
// engine and chew: no exception (an internal error, exit 3, in drlab mesh), no two output
// vertices at the same coordinates, and a run that ends `ok` passes the exact verifier (in the
// engine's own mode). The statuses are not pinned: a run may end ok or at the precision floor,
// the property is that `ok` means verified.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/kernel/predicates.h"
#include "verify/verify.h"

namespace {

using drlab::Point2;
using drlab::Pslg;
using drlab::engines::EngineOptions;

// The square [-1, 1]^2 with one interior segment (vertices 4-5) and a vertex 6 at `m`.
// `second_segment`: 4-6 is a segment too (two segments meeting at vertex 4 at an angle of about
// 1e-16 rad, the augmenters' finding).
Pslg square_with(const Point2& a, const Point2& b, const Point2& m, bool second_segment = false) {
  Pslg g;
  g.points = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, a, b, m};
  g.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}};
  if (second_segment) g.segments.push_back({4, 6});
  g.first_index = 0;
  return g;
}

std::vector<std::string> engines_with_a_loop() {
  std::vector<std::string> out;
  for (const auto& row : drlab::engines::engine_registry()) {
    if (row.event_log) out.emplace_back(row.name);
  }
  return out;
}

void expect_ok_means_verified(const Pslg& in, const std::string& engine, drlab::engines::Augmenter augment,
                              const std::string& what) {
  EngineOptions o;
  o.engine = drlab::engines::engine_id(engine);
  o.augment = augment;
  o.time_limit_s = 20;
  drlab::engines::EngineRun run;
  ASSERT_NO_THROW(run = drlab::engines::run_engine(in, o)) << what << " " << engine;
  std::set<std::pair<double, double>> seen;
  for (const Point2& p : run.mesh.points) {
    EXPECT_TRUE(seen.insert({p.x, p.y}).second) << what << " " << engine << ": two vertices at (" << p.x << ", " << p.y
                                                << "), status " << run.status;
  }
  if (run.status != drlab::RunStatus::Ok) return;
  drlab::verify::Options vo;
  vo.constrained = drlab::engines::find_engine(engine)->output == drlab::engines::OutputKind::ConstrainedDelaunay;
  const auto report = drlab::verify::verify_mesh(in, run.mesh, vo);
  EXPECT_TRUE(report.passed()) << what << " " << engine << " ended ok but does not verify: "
                               << report.to_json().dump().substr(0, 2000);
}

// Requirement 1: the vertex is the rounded midpoint of the segment it is not on; the first
// split of that segment rounds onto it.
TEST(RoundingFindings, AVertexAtTheRoundedMidpointOfASegmentIsNeverAnOkThatDoesNotVerify) {
  const Point2 a{-0.2449309742605783, -0.004564912908059049}, b{-0.40074138846442003, 0.04661237527358732};
  const Point2 m{-0.32283618136249914, 0.021023731182764134};
  ASSERT_NE(drlab::kernel::orient2d(a, b, m), drlab::kernel::Sign::Zero);
  const Pslg in = square_with(a, b, m);
  for (const std::string& e : engines_with_a_loop()) {
    expect_ok_means_verified(in, e, drlab::engines::Augmenter::None, "rounded midpoint");
  }
  // The finding itself: ruppert's first split of 4-5 rounds onto vertex 6, and says so.
  EngineOptions o;
  o.engine = drlab::engines::engine_id("ruppert");
  const auto run = drlab::engines::run_engine(in, o);
  EXPECT_EQ(run.status, drlab::RunStatus::PrecisionFloor);
  EXPECT_NE(run.report.at("status_detail").get<std::string>().find("rounds onto vertex 6"), std::string::npos)
      << run.report.at("status_detail");
}

// Requirement 2, first bullet: a vertex 0.06 ulp off a segment of length 0.164, at about 0.86 of
// its span; the repair of the flat star around the split point flipped an edge that could not be
// flipped ("triangulation: edge not found in neighbour").
TEST(RoundingFindings, AVertexAFractionOfAnUlpOffASegmentEndsWithAStatusNotAnInternalError) {
  const Point2 a{0.36195736181682114, -0.7498246611612241}, b{0.5233628600993059, -0.7207684204514759};
  const Point2 m{0.500120468346628, -0.7249525191136796};
  ASSERT_NE(drlab::kernel::orient2d(a, b, m), drlab::kernel::Sign::Zero);
  const Pslg in = square_with(a, b, m);
  for (const std::string& e : engines_with_a_loop()) {
    expect_ok_means_verified(in, e, drlab::engines::Augmenter::None, "0.06 ulp off");
  }
}

// Requirement 2, second bullet: two segments at vertex 4 at an angle of about 1e-16 rad (vertex 6
// is within an ulp of segment 4-5); the augmenters' points on one of them cannot be placed at
// representable coordinates ("augmenter: cannot place a point on input segment N", exit 3): the
// run ends at the precision floor before refinement instead.
TEST(RoundingFindings, AnAugmentingPointThatCannotBePlacedEndsTheRunAtThePrecisionFloor) {
  const Point2 a{-0.4328178779437994, -0.07628313153138366}, b{-0.40891529705288276, -0.35176882703249857};
  const Point2 m{-0.418309011343013, -0.2435029487005604};
  ASSERT_NE(drlab::kernel::orient2d(a, b, m), drlab::kernel::Sign::Zero);
  const Pslg in = square_with(a, b, m, true);
  for (const auto augment : {drlab::engines::Augmenter::Fsa, drlab::engines::Augmenter::FsaAll,
                             drlab::engines::Augmenter::Bra, drlab::engines::Augmenter::BraAll}) {
    for (const std::string& e : {std::string("ruppert"), std::string("adaptive")}) {
      expect_ok_means_verified(in, e, augment, "1e-16 rad");
    }
  }
  // The finding itself: fsa's point cannot be placed, and the run says so as a status.
  EngineOptions o;
  o.engine = drlab::engines::engine_id("ruppert");
  o.augment = drlab::engines::Augmenter::Fsa;
  const auto run = drlab::engines::run_engine(in, o);
  EXPECT_EQ(run.status, drlab::RunStatus::PrecisionFloor);
  EXPECT_NE(run.report.at("status_detail").get<std::string>().find("augmenter"), std::string::npos)
      << run.report.at("status_detail");
}

// Issue 26, a later finding: segments 4-5 and 4-6 meet at vertex 4 at an angle of about 1e-17 rad,
// vertex 6 0.04 ulp off segment 4-5 at 0.53 of its span. chew's pre-split puts the midpoint of
// 4-5 (rounded, on the other side of the segment from vertex 6) and ends ok; the verifier's chain
// for 4-5 went through vertex 6, nearer the segment than the rounded midpoint, and failed the
// true piece (midpoint, 5) as a non-locally-Delaunay edge. An input point off a segment is never
// its chain vertex now (verify/mesh/check_conformality.cpp), and the mesh verifies.
TEST(RoundingFindings, ChewsOkMeshBesideAnInputPointAFractionOfAnUlpOffASegmentVerifies) {
  const Point2 a{-0.4395550200970968, -0.33365240731993545}, b{-0.5132201654430726, -0.7403929815438468};
  const Point2 m{-0.4787448774211559, -0.5500383928070562};
  ASSERT_NE(drlab::kernel::orient2d(a, b, m), drlab::kernel::Sign::Zero);
  const Pslg in = square_with(a, b, m, true);
  for (const std::string& e : engines_with_a_loop()) {
    expect_ok_means_verified(in, e, drlab::engines::Augmenter::None, "two segments 1e-17 rad apart");
  }
  // The finding itself: chew ends ok here (so the check above is not vacuous for it).
  EngineOptions o;
  o.engine = drlab::engines::engine_id("chew");
  o.time_limit_s = 20;
  const auto run = drlab::engines::run_engine(in, o);
  EXPECT_EQ(run.status, drlab::RunStatus::Ok) << run.report.at("status_detail");
}

}  // namespace
