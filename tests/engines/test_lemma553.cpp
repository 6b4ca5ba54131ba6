// Lemma 5.5.3 on Lake Superior, checked per triangle of the adaptive-shells output at
// κ̂ = 26.45°: every angle below κ̂ lies opposite an edge joining two midpoints on adjoining
// input segments that meet at θ < 60°, and the angle is at least arctan(sin θ/(2 − cos θ)).
// Vertex kinds come from the run's event log, as an experiment would read them.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/core/io.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/kernel/constructions.h"
#include "tests/shared_data.h"
#include "verify/verify.h"

namespace {

using drlab::Index;
using drlab::Point2;

double angle_deg(const Point2& a, const Point2& b, const Point2& c) {
  return drlab::kernel::degrees(drlab::kernel::angle_at(a, b, c));
}

TEST(Lemma553, LakeSuperiorSmallAnglesAreOppositeMidpointPairsAndBounded) {
  DRLAB_REQUIRE_SHARED_DATA();
  const drlab::Pslg in = drlab::read_poly(std::string(DRLAB_SHARED_DATA) + "/superior.poly");
  std::stringstream log;
  drlab::engines::EngineOptions o;
  o.engine = drlab::engines::EngineId::AdaptiveShells;
  o.min_angle_deg = 26.45;
  o.events = &log;
  const auto run = drlab::engines::run_engine(in, o);
  ASSERT_EQ(run.status, drlab::RunStatus::Ok);
  // kind and input segment of every vertex, from the log
  std::vector<std::string> kind(run.mesh.points.size(), "input");
  std::vector<int> seg(run.mesh.points.size(), -1);
  for (std::string line; std::getline(log, line);) {
    const auto e = nlohmann::json::parse(line);
    if (!e.contains("id")) continue;
    const auto id = e["id"].get<Index>();
    kind[id] = e["kind"].get<std::string>();
    if (e.contains("input_segment")) seg[id] = e["input_segment"].get<int>();
  }
  int small = 0;
  double worst_margin = 1e9;
  for (const auto& t : run.mesh.triangles) {
    for (int c = 0; c < 3; ++c) {
      const Index vc = t.v[c], va = t.v[(c + 1) % 3], vb = t.v[(c + 2) % 3];
      const double ang = angle_deg(run.mesh.points[vc], run.mesh.points[va], run.mesh.points[vb]);
      if (ang >= 26.45) continue;
      ++small;
      ASSERT_EQ(kind[va], "midpoint") << "triangle corner " << vc << " angle " << ang;
      ASSERT_EQ(kind[vb], "midpoint") << "triangle corner " << vc << " angle " << ang;
      const auto& sa = in.segments[static_cast<std::size_t>(seg[va])];
      const auto& sb = in.segments[static_cast<std::size_t>(seg[vb])];
      ASSERT_NE(seg[va], seg[vb]);
      Index x = drlab::kNoIndex;
      for (Index p : {sa.a, sa.b}) {
        if (p == sb.a || p == sb.b) x = p;
      }
      ASSERT_NE(x, drlab::kNoIndex) << "the two midpoints' segments do not adjoin";
      const Index ya = sa.a == x ? sa.b : sa.a, yb = sb.a == x ? sb.b : sb.a;
      const double theta = angle_deg(in.points[x], in.points[ya], in.points[yb]);
      EXPECT_LT(theta, 60.0);
      const double t_rad = drlab::kernel::radians(theta);
      const double bound = drlab::kernel::degrees(std::atan(std::sin(t_rad) / (2 - std::cos(t_rad))));
      EXPECT_GE(ang, bound - 1e-9) << "θ = " << theta;
      worst_margin = std::min(worst_margin, ang - bound);
    }
  }
  RecordProperty("angles_below_kappa_hat", small);
  std::printf("[ lemma   ] %d angles below 26.45°, smallest margin above the bound %.3g°\n", small, worst_margin);
}

// The verifier's exact check of the same lemma (verify/theorems/theorems.h, lemma-5.5.3) on the
// adaptive outputs of the shared inputs. Where a split point is rounded off its segment (these
// inputs' segments are not axis-parallel) the mesh is not exactly conforming and the check is
// measured (mesh: chains exact), never a pass, its measurement finding the small angles case
// (b) and the decision it would have had (verdict_if_applicable) holds; otherwise it holds; Lake Superior after Algorithm 2 has one angle
// 1.9e-12 degrees below its tight bound opposite a midpoint rounded off its segment: outside
// the lemma's hypothesis, counted apart (details.below_bound_off_segment).
TEST(Lemma553, TheVerifiersExactCheckPassesOnAdaptiveOutputsOfTheSharedInputs) {
  DRLAB_REQUIRE_SHARED_DATA();
  for (const char* name : {"superior.poly", "la.poly", "face.poly"}) {
    const drlab::Pslg in = drlab::read_poly(std::string(DRLAB_SHARED_DATA) + "/" + name);
    for (auto engine : {drlab::engines::EngineId::AdaptiveShells, drlab::engines::EngineId::Adaptive}) {
      for (auto aug : {drlab::engines::Augmenter::None, drlab::engines::Augmenter::BraAll}) {
        drlab::engines::EngineOptions o;
        o.engine = engine;
        o.min_angle_deg = 26.45;
        o.augment = aug;
        const auto run = drlab::engines::run_engine(in, o);
        if (run.status != drlab::RunStatus::Ok) continue;  // plain adaptive may floor (Assumption 5.4.1)
        drlab::verify::Options vo;
        vo.theorems = {"lemma-5.5.3"};
        vo.kappa_hat_deg = 26.45;
        const auto r = drlab::verify::verify_mesh(in, run.mesh, vo);
        const auto* c = r.find("lemma-5.5.3");
        ASSERT_NE(c, nullptr);
        ASSERT_TRUE(c->verdict.has_value());
        if (*c->verdict == drlab::verify::Verdict::Measured) {
          EXPECT_EQ(c->unmet.hypothesis, "mesh: chains exact") << name << " " << c->summary;
          EXPECT_GT(c->details.at("chain_vertices_off_segment").get<int>(), 0) << name;
          EXPECT_EQ(c->details.at("verdict_if_applicable"), "holds") << name << " " << c->summary;
        } else {
          EXPECT_EQ(*c->verdict, drlab::verify::Verdict::Holds) << name << " " << c->summary;
        }
        EXPECT_LE(c->details.at("worst_deficit_off_segment_deg").get<double>(), 1e-11) << name;
      }
    }
  }
}

}  // namespace
