// A corpus of 210 seeded random PSLGs (polygons with holes, segment sets in a box, fans with
// angles from 2° to 120°) through every refinement engine: each run ends `ok` or with a clean
// budget status, and every `ok` output passes the exact verifier; on inputs with θ* >= 60°
// ruppert at κ = 20.7° leaves no angle below 20.7°, and adaptive / adaptive-shells at
// κ̂ = 26.45° leave no angle below min(κ̂, arctan(sin θ*/(2 − cos θ*))) and none above
// 137.06° (§5.5), certified by the verifier.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <map>

#include "engine/engines/engine.h"
#include "engine/inspect/pslg_metrics.h"
#include "generators/registry.h"
#include "verify/verify.h"

namespace {

using drlab::Pslg;
using drlab::engines::EngineOptions;

struct Item {
  std::string label;
  Pslg pslg;
  double theta_deg;  // θ*: the smallest angle between segments at a vertex (90 if none)
};

std::vector<Item> corpus() {
  std::vector<Item> out;
  for (std::uint64_t seed = 1; seed <= 70; ++seed) {
    const auto add = [&](const std::string& family, const std::map<std::string, std::string>& set) {
      auto g = drlab::generators::generate(family, set, seed);
      const auto info = drlab::inspect::pslg_info(g.pslg);
      const auto& m = info.at("min_input_angle");
      const double theta = m.is_null() ? 90.0 : m.at("degrees").get<double>();
      out.push_back({family + "#" + std::to_string(seed), std::move(g.pslg), theta});
    };
    add("random-polygon", {{"vertices", "40"}, {"holes", std::to_string(seed % 3)}});
    add("random-segments", {{"count", "12"}});
    // Gaps from 2° up to 120° (less when more segments must fit in one turn).
    const int m = 2 + static_cast<int>(seed % 4);
    const int gap_max = std::min(120, (360 - 2) / (m - 1) - 1);
    add("small-angle-fan", {{"m", std::to_string(m)}, {"angle_min", "2"}, {"angle_max", std::to_string(gap_max)}});
  }
  return out;
}

double lemma_553_bound(double theta_deg) {
  const double t = theta_deg * M_PI / 180.0;
  return std::atan(std::sin(t) / (2 - std::cos(t))) * 180.0 / M_PI;
}

TEST(RefinementCorpus, EveryEngineEndsCleanlyAndEveryOkOutputVerifies) {
  const auto items = corpus();
  ASSERT_GE(items.size(), 200u);
  std::map<std::string, std::map<std::string, int>> tally;
  for (const auto& item : items) {
    for (const char* e : {"ruppert", "ruppert-shells", "adaptive", "adaptive-shells", "miller", "chew", "cgal"}) {
      EngineOptions o;
      o.engine = e;
      const bool adaptive = std::string(e).rfind("adaptive", 0) == 0;
      o.min_angle_deg = adaptive ? 26.45 : 20.7;
      o.max_steiner = 20000;
      o.time_limit_s = 5;
      const auto run = drlab::engines::run_engine(item.pslg, o);
      ++tally[e][run.status];
      ASSERT_TRUE(run.status == "ok" || run.status == "budget-exhausted" || run.status == "precision-floor")
          << item.label << " " << e << " " << run.status;
      if (run.status != "ok") continue;
      drlab::verify::Options vo;
      vo.constrained = std::string(e) == "miller" || std::string(e) == "cgal";
      if (std::string(e) == "ruppert" && item.theta_deg >= 60) vo.min_angle_deg = 20.7;
      if (adaptive) {
        vo.min_angle_deg = std::min(26.45, lemma_553_bound(item.theta_deg)) - 1e-9;
        vo.max_angle_deg = 137.06;
      }
      const auto report = drlab::verify::verify_mesh(item.pslg, run.mesh, vo);
      EXPECT_TRUE(report.passed()) << item.label << " " << e << " θ*=" << item.theta_deg << "\n"
                                   << report.to_json().dump(1).substr(0, 2500);
    }
  }
  for (const auto& [engine, statuses] : tally) {
    std::string line = engine + ":";
    for (const auto& [status, n] : statuses) line += " " + status + "=" + std::to_string(n);
    RecordProperty(engine, line);
    std::printf("[ corpus  ] %s\n", line.c_str());
  }
}

// Plain `adaptive` (midpoint splits) ends at the precision floor on corpus inputs with small
// angles (ping-pong below 45°, §2.4): its theorem assumes input that conforms to Assumption
// 5.4.1, which Chapter IV's augmenters establish. With Algorithm 1 (bra) or 3 (fsa) in
// front, every corpus input must terminate and meet the §5.5 bounds.
TEST(RefinementCorpus, AdaptiveAfterAnAugmenterTerminatesOnEveryInputWithTheSectionFiveBounds) {
  const auto items = corpus();
  for (const auto& item : items) {
    for (const char* augmenter : {"bra", "fsa"}) {
      EngineOptions o;
      o.engine = "adaptive";
      o.augment = augmenter;
      o.min_angle_deg = 26.45;
      o.max_steiner = 20000;
      o.time_limit_s = 5;
      const auto run = drlab::engines::run_engine(item.pslg, o);
      ASSERT_EQ(run.status, "ok") << item.label << " " << augmenter;
      drlab::verify::Options vo;
      vo.min_angle_deg = std::min(26.45, lemma_553_bound(item.theta_deg)) - 1e-9;
      vo.max_angle_deg = 137.06;
      const auto report = drlab::verify::verify_mesh(item.pslg, run.mesh, vo);
      EXPECT_TRUE(report.passed()) << item.label << " " << augmenter << " θ*=" << item.theta_deg << "\n"
                                   << report.to_json().dump(1).substr(0, 2500);
    }
  }
}

}  // namespace
