// A corpus of 210 seeded random PSLGs (polygons with holes, segment sets in a box, fans with
// angles from 2° to 120°) through every refinement engine. The README's tallies of which
// engines end `ok` are asserted exactly, every `ok` output must pass the exact verifier, and
// the angle bounds an engine's theorem guarantees under the input's θ* are certified by the
// verifier (engine/core/guarantees.h, read off each engine's registry row): ruppert and
// ruppert-shells at κ = 20.7° (θ* >= 60°, Ruppert), cgal at κ = 20.7° (θ* >= 60°, CGAL's
// MeshingCriteria_2 documentation: "in the presence of input angles smaller than 60 degrees,
// some bad shaped triangles can appear"), adaptive / adaptive-shells / miller at κ̂ = 26.45°:
// no angle below min(κ̂, arctan(sin θ*/(2 − cos θ*))) and none above 137.06° (§5.5; §6.2 for
// miller: "the minimum and maximum angle guarantees of Section 5.5 apply").
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/guarantees.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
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

// The bounds an engine's theorem guarantees under θ* (engine/core/guarantees.h, the same
// function run.json's "guarantee" comes from), as verifier options. The -1e-9 absorbs the
// rounding of the double bound itself; the verifier's comparison with it is exact.
std::optional<drlab::verify::Options> guaranteed(drlab::AngleGuarantee g, double kappa, double theta_deg,
                                                bool chew_hypotheses = true) {
  const drlab::AngleBounds b = drlab::guaranteed_angles(g, kappa, theta_deg, chew_hypotheses);
  if (!b.min_deg && !b.max_deg) return std::nullopt;
  drlab::verify::Options vo;
  if (b.min_deg) vo.min_angle_deg = *b.min_deg - 1e-9;
  if (b.max_deg) vo.max_angle_deg = *b.max_deg + 1e-9;
  return vo;
}

// Every engine of the registry that refines (all but cdt), at the κ its theorem is stated for.
std::vector<const drlab::engines::EngineRow*> refining_engines() {
  std::vector<const drlab::engines::EngineRow*> out;
  for (const auto& row : drlab::engines::engine_registry()) {
    if (row.id != drlab::engines::EngineId::Cdt) out.push_back(&row);
  }
  return out;
}

struct Tally {
  std::map<std::string, int> statuses;
  std::vector<double> non_ok_theta;  // θ* of the inputs that did not end `ok`
  int bounded = 0;                   // `ok` runs checked against a guaranteed angle bound
  double worst_run_s = 0;
  double floor_length = 0;  // the largest floor length, relative to the bounding box's diagonal
  int chew_hypotheses = 0;  // chew: `ok` runs whose pre-split input meets Chew's hypotheses
  int chew_above_h = 0;     // chew: `ok` runs left with a triangle of circumradius > h
  double chew_above_h_theta_max = 0;  // the largest θ* among those
};

double angle_of(const drlab::verify::Report& r, const char* which) {
  const auto* a = r.find("angles");
  if (a == nullptr || !a->worst.contains(which) || a->worst.at(which).is_null()) return NAN;
  return a->worst.at(which).get<double>();
}

// The README ("The corpus test ..."): adaptive-shells, miller, chew and cgal `ok` on all 210;
// ruppert 171 `ok`, 37 `precision-floor` and 2 `budget-exhausted` (the Steiner budget: two
// ping-pong inputs whose runs a false floor used to stop); ruppert-offcenter the same 171/37/2
// (off-centers change the points of the quality steps, not which inputs ping-pong);
// ruppert-shells 187/14/9 (nine small-angle fans whose ping-pong towards the apex at the origin a
// false floor stopped near 1e-100 -- an underflowing circumcenter -- now need more than the
// 20,000 points to reach 1e-307; with --order shortest-edge eight of the nine reach the floor
// within the budget, 187/22/1); adaptive
// 173/35/2; plain adaptive stops only on inputs with θ* below 45°. (chew was 175/33/2 while it
// ran Ruppert's loop after its pre-split; Chew's first algorithm never splits a segment in
// its loop, so it cannot ping-pong.) chew's inputs that meet Chew's hypotheses after the
// pre-split, each verified with angles in [30°, 120°], and its `ok` runs left with a triangle
// of circumradius > h (a circumcenter beyond a segment; the hypotheses fail on all of them).
struct ChewTallies {
  int hypotheses, above_h;
};
const ChewTallies kReadmeChew = {83, 52};
struct Tallies {
  int ok, floor, budget;
};
const std::map<std::string, Tallies> kReadmeOkFloor = {
    {"ruppert", {171, 37, 2}}, {"ruppert-shells", {187, 14, 9}}, {"ruppert-offcenter", {171, 37, 2}},
    {"adaptive", {173, 35, 2}},
    {"adaptive-shells", {210, 0, 0}}, {"miller", {210, 0, 0}}, {"chew", {210, 0, 0}}, {"cgal", {210, 0, 0}},
};

TEST(RefinementCorpus, EveryEngineEndsAsTheReadmeTalliesAndEveryOkOutputMeetsItsBounds) {
  const auto items = corpus();
  ASSERT_EQ(items.size(), 210u);
  std::map<std::string, Tally> tally;
  for (const auto& item : items) {
    for (const auto* row : refining_engines()) {
      const std::string name(row->name);
      EngineOptions o;
      o.engine = drlab::engines::engine_id(name);
      o.min_angle_deg = row->natural_min_angle_deg;
      o.max_steiner = 20000;
      // Generous, so that no status depends on the machine's speed: the slowest run ends at
      // the precision floor in under 3 s here, and the floor and the Steiner budget are
      // deterministic.
      o.time_limit_s = 30;
      const auto t0 = std::chrono::steady_clock::now();
      const auto run = drlab::engines::run_engine(item.pslg, o);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      Tally& t = tally[name];
      ++t.statuses[std::string(to_string(run.status))];
      t.worst_run_s = std::max(t.worst_run_s, secs);
      if (run.status == drlab::RunStatus::PrecisionFloor) {
        // No false floor: the subsegment (or the triangle's shortest edge) the floor names is
        // below the coordinates' resolution, far below the input's size.
        const auto& f = run.report.at("precision_floor");
        const double diag = f.at("bbox_diagonal").get<double>();
        EXPECT_LT(f.at("length").get<double>(), 1e-6 * diag)
            << item.label << " " << name << ": " << run.report.at("status_detail").get<std::string>();
        t.floor_length = std::max(t.floor_length, f.at("length").get<double>() / diag);
      }
      if (run.status != drlab::RunStatus::Ok) {
        t.non_ok_theta.push_back(item.theta_deg);
        continue;
      }
      // chew's theorem needs Chew's hypotheses too, which the run checked on its pre-split input.
      const bool chew_hypotheses =
          run.report.contains("chew") && run.report.at("chew").value("hypotheses_hold", false);
      if (row->id == drlab::engines::EngineId::Chew) {
        // Chew's loop ends with no triangle of circumradius > h unless a circumcenter was
        // hidden from its triangle by a segment, which his lemma rules out under the hypotheses.
        const auto& c = run.report.at("chew");
        if (chew_hypotheses) {
          EXPECT_EQ(c.at("triangles_above_h").get<int>(), 0) << item.label;
          EXPECT_EQ(c.at("hidden_committed").get<int>(), 0) << item.label;
        }
        if (c.at("triangles_above_h").get<int>() > 0) {
          ++t.chew_above_h;
          t.chew_above_h_theta_max = std::max(t.chew_above_h_theta_max, item.theta_deg);
        }
        if (chew_hypotheses) ++t.chew_hypotheses;
      }
      const auto bound = guaranteed(row->guarantee, row->natural_min_angle_deg, item.theta_deg, chew_hypotheses);
      drlab::verify::Options vo = bound.value_or(drlab::verify::Options{});
      vo.constrained = row->output == drlab::engines::OutputKind::ConstrainedDelaunay;
      if (bound) ++t.bounded;
      const auto report = drlab::verify::verify_mesh(item.pslg, run.mesh, vo);
      EXPECT_TRUE(report.passed()) << item.label << " " << name << " θ*=" << item.theta_deg
                                   << " min=" << angle_of(report, "min_angle_deg")
                                   << " max=" << angle_of(report, "max_angle_deg") << "\n"
                                   << report.to_json().dump(1).substr(0, 2500);
    }
  }
  for (const auto* row : refining_engines()) {
    const std::string name(row->name);
    const Tally& t = tally[name];
    std::string line = name + ":";
    for (const auto& [status, n] : t.statuses) line += " " + status + "=" + std::to_string(n);
    line += " bounded=" + std::to_string(t.bounded);
    if (row->id == drlab::engines::EngineId::Chew) {
      char c[96];
      std::snprintf(c, sizeof c, " hypotheses=%d above-h=%d (θ* up to %.2f)", t.chew_hypotheses, t.chew_above_h,
                    t.chew_above_h_theta_max);
      line += c;
    }
    if (!t.non_ok_theta.empty()) {
      const auto [lo, hi] = std::minmax_element(t.non_ok_theta.begin(), t.non_ok_theta.end());
      char buf[96];
      std::snprintf(buf, sizeof buf, " non-ok θ* in [%.2f, %.2f]", *lo, *hi);
      line += buf;
    }
    char buf[96];
    std::snprintf(buf, sizeof buf, " largest floor length %.2g of the diagonal, slowest run %.2f s", t.floor_length,
                  t.worst_run_s);
    line += buf;
    RecordProperty(name, line);
    std::printf("[ corpus  ] %s\n", line.c_str());

    ASSERT_TRUE(kReadmeOkFloor.count(name)) << "no README tally for engine " << name;
    const auto [ok, floor, budget] = kReadmeOkFloor.at(name);
    auto count = [&](const char* s) { return t.statuses.count(s) ? t.statuses.at(s) : 0; };
    EXPECT_EQ(count("ok"), ok) << line;
    EXPECT_EQ(count("precision-floor"), floor) << line;
    EXPECT_EQ(count("budget-exhausted"), budget) << line;
    EXPECT_EQ(count("ok") + count("precision-floor") + count("budget-exhausted"), 210) << "another status: " << line;
  }
  EXPECT_EQ(tally["chew"].chew_hypotheses, kReadmeChew.hypotheses);
  EXPECT_EQ(tally["chew"].bounded, tally["chew"].chew_hypotheses);
  EXPECT_EQ(tally["chew"].chew_above_h, kReadmeChew.above_h);
  // Plain adaptive stops at the floor only below the 45° where ping-pong becomes possible.
  for (const double theta : tally["adaptive"].non_ok_theta) EXPECT_LT(theta, 45.0);
  // The angle bounds were exercised, not vacuous: every ok run of the §5.5 engines, and
  // (README) ruppert and cgal on all 102 corpus inputs with θ* >= 60°.
  for (const char* e : {"adaptive", "adaptive-shells", "miller"}) EXPECT_EQ(tally[e].bounded, tally[e].statuses["ok"]) << e;
  const auto wide = std::count_if(items.begin(), items.end(), [](const Item& i) { return i.theta_deg >= 60; });
  EXPECT_EQ(wide, 102);
  EXPECT_EQ(tally["ruppert"].bounded, 102);
  EXPECT_EQ(tally["ruppert-shells"].bounded, 102);
  EXPECT_EQ(tally["ruppert-offcenter"].bounded, 102);
  EXPECT_EQ(tally["cgal"].bounded, 102);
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
      o.engine = drlab::engines::EngineId::Adaptive;
      o.augment = drlab::engines::parse_augmenter(augmenter);
      o.min_angle_deg = 26.45;
      o.max_steiner = 20000;
      o.time_limit_s = 30;
      const auto run = drlab::engines::run_engine(item.pslg, o);
      ASSERT_EQ(run.status, drlab::RunStatus::Ok) << item.label << " " << augmenter;
      const auto bounds = guaranteed(drlab::AngleGuarantee::Adaptive, 26.45, item.theta_deg);
      ASSERT_TRUE(bounds.has_value());
      const auto report = drlab::verify::verify_mesh(item.pslg, run.mesh, *bounds);
      EXPECT_TRUE(report.passed()) << item.label << " " << augmenter << " θ*=" << item.theta_deg << "\n"
                                   << report.to_json().dump(1).substr(0, 2500);
    }
  }
}

}  // namespace
