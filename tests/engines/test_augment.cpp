// The Chapter IV augmenters: at most 2|S| points, each on its segment at the distance the
// algorithm prescribes, and for Algorithms 1–2 the new pieces about a vertex equal modulo a
// power of two; every engine accepts --augment and its output still verifies.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine/engines/augment.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/kernel/constructions.h"
#include "generators/registry.h"
#include "verify/verify.h"

namespace {

using drlab::engines::AugmentPoint;
using drlab::engines::plan_augmentation;

// log2(d) mod 1, the length "modulo a power of two".
double mod_power_of_two(double d) {
  const double l = std::log2(d);
  return l - std::floor(l);
}

TEST(Augmenters, PositionsCountsAndPowersOfTwoFollowChapterFour) {
  for (const char* family : {"augment-demo", "spiral", "recursion-1", "fan"}) {
    const drlab::Pslg g = drlab::generators::generate(family, {}).pslg;
    for (const char* name : {"bra", "bra-all", "fsa", "fsa-all"}) {
      const auto plan = plan_augmentation(g, drlab::engines::parse_augmenter(name));
      EXPECT_LE(plan.size(), 2 * g.segments.size()) << family << " " << name;
      EXPECT_FALSE(plan.empty()) << family << " " << name;
      std::map<drlab::Index, std::vector<double>> at;
      std::map<drlab::Index, double> shortest;
      for (const auto& s : g.segments) {
        const double len = drlab::kernel::distance(g.points[s.a], g.points[s.b]);
        for (auto v : {s.a, s.b}) shortest[v] = shortest.count(v) ? std::min(shortest[v], len) : len;
      }
      for (const AugmentPoint& ap : plan) {
        const auto& seg = g.segments[static_cast<std::size_t>(ap.input_segment)];
        ASSERT_TRUE(ap.from == seg.a || ap.from == seg.b);
        const double len = drlab::kernel::distance(g.points[seg.a], g.points[seg.b]);
        const double d = drlab::kernel::distance(g.points[ap.from], ap.p);
        EXPECT_NEAR(d, ap.distance, 1e-12 * len);
        const std::string n = name;
        if (n == "bra" || n == "bra-all") {
          // 0.2|x−y| <= |x−p| <= 0.4|x−y|.
          EXPECT_GE(ap.distance, 0.2 * len) << family << " " << name;
          EXPECT_LE(ap.distance, 0.4 * len) << family << " " << name;
          at[ap.from].push_back(ap.distance);
        }
        if (n == "fsa-all") {
          EXPECT_DOUBLE_EQ(ap.distance, 2 / (1 + std::sqrt(13.0)) * shortest[ap.from]);
        }
      }
      for (const auto& [v, ds] : at) {
        for (double d : ds) EXPECT_NEAR(mod_power_of_two(d), mod_power_of_two(ds.front()), 1e-12) << family << v;
      }
    }
  }
}

TEST(Augmenters, EveryEngineAcceptsAnAugmenterAndStillVerifies) {
  const drlab::Pslg g = drlab::generators::generate("augment-demo", {}).pslg;
  for (const char* e : {"cdt", "ruppert-shells", "adaptive", "adaptive-shells", "miller", "cgal"}) {
    for (const char* a : {"bra", "bra-all", "fsa", "fsa-all"}) {
      drlab::engines::EngineOptions o;
      o.engine = drlab::engines::engine_id(e);
      o.augment = drlab::engines::parse_augmenter(a);
      // κ̂ = 26.45° for the adaptive tests; Ruppert's own test and CGAL at 20.7°, below
      // arctan(sin θ*/(2 − cos θ*)) = 21.1° for this input's θ* = 25° (§5.4).
      const bool adaptive_test = std::string(e).rfind("adaptive", 0) == 0 || std::string(e) == "miller";
      o.min_angle_deg = adaptive_test ? 26.45 : 20.7;
      const auto run = drlab::engines::run_engine(g, o);
      ASSERT_EQ(run.status, drlab::RunStatus::Ok) << e << " " << a << " " << run.report.dump().substr(0, 600);
      drlab::verify::Options vo;
      vo.constrained = std::string(e) == "cdt" || std::string(e) == "miller" || std::string(e) == "cgal";
      const auto report = drlab::verify::verify_mesh(g, run.mesh, vo);
      EXPECT_TRUE(report.passed()) << e << " " << a << report.to_json().dump(1).substr(0, 2000);
      EXPECT_GT(run.mesh.points.size(), g.points.size()) << e << " " << a;
    }
  }
}

}  // namespace
