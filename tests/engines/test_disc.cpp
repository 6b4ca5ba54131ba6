// The encroachment disc is a policy choice (kernel::DiametralDisc): the thesis's open disc by
// default, the closed one (Triangle's, CGAL's) on request. On inputs where a committed point
// lies exactly on a subsegment's diametral circle — the L-shape's reflex corner (1, 1) on the
// circle of (1, 0)–(2, 1)'s halves, face.poly — the two give different meshes, and every
// split the event log attributes to an encroaching point is one the chosen disc contains,
// decided again here with the exact predicate on the logged coordinates.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "engine/core/io.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/kernel/predicates.h"
#include "tests/shared_data.h"
#include "verify/verify.h"

namespace {

using drlab::Point2;
using drlab::engines::EngineId;
using drlab::engines::EngineOptions;
using drlab::kernel::DiametralDisc;
using drlab::kernel::Sign;

struct DiscRun {
  drlab::engines::EngineRun run;
  int splits_by_point = 0;   // splits whose cause is an encroaching committed point
  int on_the_circle = 0;     // ... where that point lies exactly on the diametral circle
  int outside_the_disc = 0;  // ... where it is not in the chosen disc at all (must be 0)
};

DiscRun run_with(const drlab::Pslg& in, EngineId engine, DiametralDisc disc) {
  EngineOptions o;
  o.engine = engine;
  o.min_angle_deg = drlab::engines::engine_row(engine).natural_min_angle_deg;
  o.disc = disc;
  std::ostringstream log;
  o.events = &log;
  DiscRun r;
  r.run = drlab::engines::run_engine(in, o);
  std::map<std::uint64_t, Point2> at;
  std::istringstream lines(log.str());
  for (std::string line; std::getline(lines, line);) {
    const auto e = nlohmann::json::parse(line);
    if (e.contains("id")) at[e["id"].get<std::uint64_t>()] = {e["x"].get<double>(), e["y"].get<double>()};
    if (e.value("cause", "") != "encroached" || !e.contains("encroached_by")) continue;
    ++r.splits_by_point;
    const Point2 a = at.at(e["subsegment"][0].get<std::uint64_t>());
    const Point2 b = at.at(e["subsegment"][1].get<std::uint64_t>());
    const Point2 p = at.at(e["encroached_by"].get<std::uint64_t>());
    const Sign s = drlab::kernel::diametral(a, p, b);
    r.on_the_circle += s == Sign::Zero;
    r.outside_the_disc += s == Sign::Positive || (disc == DiametralDisc::Open && s == Sign::Zero);
  }
  return r;
}

void expect_policy_holds(const drlab::Pslg& in, const std::string& what, const std::vector<EngineId>& engines) {
  for (const EngineId e : engines) {
    SCOPED_TRACE(what + " " + std::string(drlab::engines::engine_row(e).name));
    const DiscRun open = run_with(in, e, DiametralDisc::Open);
    const DiscRun closed = run_with(in, e, DiametralDisc::Closed);
    ASSERT_EQ(open.run.status, drlab::RunStatus::Ok);
    ASSERT_EQ(closed.run.status, drlab::RunStatus::Ok);
    EXPECT_EQ(open.run.report.at("diametral_disc"), "open");
    EXPECT_EQ(closed.run.report.at("diametral_disc"), "closed");
    EXPECT_EQ(open.outside_the_disc, 0);
    EXPECT_EQ(closed.outside_the_disc, 0);
    EXPECT_EQ(open.on_the_circle, 0);
    // Each mesh verifies with the verifier's own disc set as the engine's; the open-disc
    // mesh fails the closed-disc test exactly when a vertex lies on a diametral circle.
    const bool constrained =
        drlab::engines::engine_row(e).output == drlab::engines::OutputKind::ConstrainedDelaunay;
    for (const auto& [r, d] : {std::pair{&open, drlab::verify::Disc::Open}, std::pair{&closed, drlab::verify::Disc::Closed}}) {
      drlab::verify::Options vo;
      vo.constrained = constrained;
      vo.disc = d;
      const auto report = drlab::verify::verify_mesh(in, r->run.mesh, vo);
      EXPECT_TRUE(report.passed()) << report.to_json().dump(1).substr(0, 1500);
    }
  }
  // The configuration is exercised: with the closed disc, Ruppert splits a subsegment for a
  // point exactly on its diametral circle, and the open disc's mesh is a different one.
  const DiscRun open = run_with(in, EngineId::Ruppert, DiametralDisc::Open);
  const DiscRun closed = run_with(in, EngineId::Ruppert, DiametralDisc::Closed);
  EXPECT_GT(closed.on_the_circle, 0) << what;
  EXPECT_NE(open.run.mesh.points.size(), closed.run.mesh.points.size()) << what;
}

TEST(DiametralDisc, LShapeCornerOnTheCircleSplitsOnlyUnderTheClosedDisc) {
  expect_policy_holds(drlab::read_poly(std::string(DRLAB_SOURCE_DIR) + "/examples/l-shape.poly"), "l-shape",
                      {EngineId::Ruppert, EngineId::RuppertShells, EngineId::AdaptiveShells, EngineId::Miller});
}

TEST(DiametralDisc, FacePolyOnTheCircle) {
  DRLAB_REQUIRE_SHARED_DATA();
  expect_policy_holds(drlab::read_poly(DRLAB_SHARED_DATA "/face.poly"), "face.poly",
                      {EngineId::Ruppert, EngineId::RuppertShells, EngineId::AdaptiveShells, EngineId::Miller});
}

TEST(DiametralDisc, DefaultIsTheThesisOpenDisc) {
  EXPECT_EQ(EngineOptions{}.disc, DiametralDisc::Open);
}

}  // namespace
