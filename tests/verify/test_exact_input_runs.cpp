// The engines on inputs where the hypotheses hold exactly (issue 22, requirement 2): on
// pythagorean-fans inputs (generators/pythagorean_fans.cpp) the grading checks of Chapters II,
// III, V and VI decide -- applicable, with events -- instead of ending n/a, and with the
// explicit --shell-unit option (engine/policies/split_shells.h) so do Section 6.1's; with the
// default unit the same run's Assumption 6.1.1 fails by rounding (so these tests can fail).
// The engines make the logs; the replay and the checks are drlab_verify's alone.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "engine/engines/domain.h"
#include "engine/engines/engine.h"
#include "generators/registry.h"
#include "verify/events/event_log.h"
#include "verify/verify.h"
#include "tests/verify/engine_runs.h"

namespace {

using drlab::Pslg;
using drlab::TriMesh;
using drlab::engines::EngineId;
using drlab::verify::CheckResult;
using drlab::verify::EventLog;
using drlab::verify::Options;
using drlab::verify::Report;

struct LoggedRun {
  Pslg meshed;
  TriMesh mesh;
  EventLog log;
};

LoggedRun run_with_log(const Pslg& input, EngineId engine, double angle, const std::string& miller_split = "shells",
                 double shell_unit = 1, drlab::engines::Augmenter augment = drlab::engines::Augmenter::None,
                 double augment_unit = 1) {
  drlab::engines::EngineOptions o;
  o.augment = augment;
  o.augment_unit = augment_unit;
  o.engine = engine;
  o.min_angle_deg = angle;
  o.miller_split = miller_split;
  o.shell_unit = shell_unit;
  o.max_steiner = 20000;
  const drlab::verify::testing::EngineRunWithLog run = drlab::verify::testing::run_engine_with_log(input, o);
  return {run.meshed, run.mesh, drlab::verify::parse_event_log(run.events, "engine.jsonl")};
}

Report verify(const LoggedRun& run, const std::string& engine, double angle, std::vector<std::string> theorems) {
  Options o;
  o.events = &run.log;
  o.engine = engine;
  o.constrained = engine == "miller";
  if (engine == "ruppert" || engine == "ruppert-shells") o.kappa_deg = angle;
  else o.kappa_hat_deg = angle;
  o.theorems = std::move(theorems);
  return drlab::verify::verify_mesh(run.meshed, run.mesh, o);
}

CheckResult check(const Report& r, const std::string& name) {
  const CheckResult* c = r.find(name);
  if (c == nullptr) throw std::runtime_error("no check " + name);
  return *c;
}

bool applicable(const CheckResult& c) { return c.details.value("applicable", true); }

std::size_t events(const CheckResult& c) {
  if (c.details.contains("events_checked")) return c.details.at("events_checked").get<std::size_t>();
  std::size_t n = 0;
  for (const auto& k : c.details.value("cases", nlohmann::json::array())) n += k.value("events", std::size_t{0});
  return n;
}

// Every check named decides (applicable, at least one event) and holds.
void expect_decided_and_holding(const Report& r, const std::vector<std::string>& names) {
  ASSERT_TRUE(check(r, "event-replay").passed) << check(r, "event-replay").summary;
  for (const std::string& n : names) {
    const CheckResult c = check(r, n);
    EXPECT_TRUE(applicable(c)) << n << ": " << c.summary;
    EXPECT_GT(events(c), 0u) << n << ": " << c.summary;
    EXPECT_TRUE(c.passed) << n << ": " << c.summary;
  }
}

Pslg small_angle_input(std::uint64_t seed) {
  return drlab::generators::generate("pythagorean-fans", {{"cols", "2"}, {"rows", "2"}}, seed).pslg;
}

TEST(ExactInputRuns, AdaptiveDecidesLemma543AndTheorem544) {
  for (std::uint64_t seed : {std::uint64_t{1}, std::uint64_t{2}}) {
    const LoggedRun run = run_with_log(small_angle_input(seed), EngineId::Adaptive, 25);
    const std::vector<std::string> names = {"claim-3.3.4", "lemma-3.3.6", "lemma-5.3.3", "corollary-5.3.4",
                                            "lemma-5.4.3", "theorem-5.4.4"};
    expect_decided_and_holding(verify(run, "adaptive", 25, names), names);
  }
}

TEST(ExactInputRuns, MillerWithMidpointsDecidesTheorem623) {
  const LoggedRun run = run_with_log(small_angle_input(1), EngineId::Miller, 25, "midpoint");
  expect_decided_and_holding(verify(run, "miller", 25, {"theorem-6.2.3"}), {"theorem-6.2.3"});
}

// Seed 4 at its defaults (21 clusters): at step 2128 miller's circumcenter encroaches subsegment
// (12, 363) hidden behind (12, 364), 4 degrees away on the same cluster, and the engine (which
// lists what its cavity in the constrained Delaunay triangulation reaches) leaves it out. The
// replay once counted it as a false omission (committed_encroaches FAILS); a hidden subsegment is
// not one (section 6.2's visibility), so the replay holds and Theorem 6.2.3 decides.
TEST(ExactInputRuns, MillersHiddenEncroachedSubsegmentIsNotAFalseOmission) {
  const Pslg g = drlab::generators::generate("pythagorean-fans", {}, 4).pslg;
  const LoggedRun run = run_with_log(g, EngineId::Miller, 25, "midpoint");
  const Report r = verify(run, "miller", 25, {"theorem-6.2.3"});
  EXPECT_TRUE(check(r, "event-replay").passed) << check(r, "event-replay").details.dump(1);
  expect_decided_and_holding(r, {"theorem-6.2.3"});
}

TEST(ExactInputRuns, RuppertDecidesLemma254AndChapterThree) {
  // theta* ~ 2 degrees: Theorem 3.3.8's kappa bound is ~0.73 degrees.
  const LoggedRun small = run_with_log(small_angle_input(1), EngineId::Ruppert, 0.5);
  expect_decided_and_holding(verify(small, "ruppert", 0.5, {"lemma-2.5.4", "claim-3.3.4"}),
                             {"lemma-2.5.4", "claim-3.3.4"});
  // Assumption 3.2.1 (angle_min 45, at most 6 spokes): Lemma 3.2.5 too.
  const Pslg ch3 = drlab::generators::generate("pythagorean-fans",
                                               {{"angle_min", "45"}, {"spokes_min", "4"}, {"spokes_max", "6"},
                                                {"cols", "4"}, {"rows", "4"}, {"levels", "6"}},
                                               1)
                       .pslg;
  const LoggedRun run = run_with_log(ch3, EngineId::Ruppert, 15);
  const std::vector<std::string> names = {"lemma-2.5.4", "lemma-3.2.5", "lemma-3.3.6", "claim-3.3.4"};
  expect_decided_and_holding(verify(run, "ruppert", 15, names), names);
}

// Section 6.1 (adaptive-shells): with the input's own length unit as the shell unit the
// off-center points are exact and Assumption 6.1.1 holds, so Lemma 6.1.4 and Theorem 6.1.5
// decide; with the default unit 1 the shell points are rounded and Lemma 6.1.4 only measures.
TEST(ExactInputRuns, ShellUnitMakesSection61Decide) {
  const auto g = drlab::generators::generate("pythagorean-fans", {{"cols", "2"}, {"rows", "2"}}, 1);
  const double unit = g.properties.at("shell_unit").get<double>();
  const LoggedRun exact = run_with_log(g.pslg, EngineId::AdaptiveShells, 25, "shells", unit);
  expect_decided_and_holding(verify(exact, "adaptive-shells", 25, {"lemma-6.1.4", "theorem-6.1.5"}),
                             {"lemma-6.1.4", "theorem-6.1.5"});
  const LoggedRun rounded = run_with_log(g.pslg, EngineId::AdaptiveShells, 25);
  const Report r = verify(rounded, "adaptive-shells", 25, {"lemma-6.1.4", "theorem-6.1.5"});
  ASSERT_TRUE(check(r, "event-replay").passed);
  EXPECT_FALSE(applicable(check(r, "lemma-6.1.4"))) << check(r, "lemma-6.1.4").summary;
  EXPECT_FALSE(applicable(check(r, "theorem-6.1.5"))) << check(r, "theorem-6.1.5").summary;
}

// Lemmas 5.7.1 / 5.7.2 (adaptive after Algorithm 2, bra-all): with the input's unit as the
// augmenting pieces' unit (--augment-unit) the augmented PSLG keeps Assumption 5.4.1 exactly and
// both lemmas decide; with absolute powers of two the points are rounded and they only measure.
TEST(ExactInputRuns, AugmentUnitMakesLemmas571And572Decide) {
  const auto g = drlab::generators::generate("pythagorean-fans", {{"cols", "2"}, {"rows", "2"}}, 1);
  const double unit = g.properties.at("shell_unit").get<double>();
  using drlab::engines::Augmenter;
  const auto verify_aug = [](const LoggedRun& run) {
    Options o;
    o.events = &run.log;
    o.engine = "adaptive";
    o.kappa_hat_deg = 25;
    o.theorems = {"lemma-5.7.1", "lemma-5.7.2"};
    return drlab::verify::verify_mesh(run.meshed, run.mesh, o);
  };
  const LoggedRun exact = run_with_log(g.pslg, EngineId::Adaptive, 25, "shells", 1, Augmenter::BraAll, unit);
  expect_decided_and_holding(verify_aug(exact), {"lemma-5.7.1", "lemma-5.7.2"});
  const LoggedRun rounded = run_with_log(g.pslg, EngineId::Adaptive, 25, "shells", 1, Augmenter::BraAll, 1);
  const Report r = verify_aug(rounded);
  ASSERT_TRUE(check(r, "event-replay").passed);
  EXPECT_FALSE(applicable(check(r, "lemma-5.7.1"))) << check(r, "lemma-5.7.1").summary;
  EXPECT_FALSE(applicable(check(r, "lemma-5.7.2"))) << check(r, "lemma-5.7.2").summary;
}

}  // namespace
