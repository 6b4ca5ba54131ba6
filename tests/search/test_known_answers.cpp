// Known answers first (issue 23, requirement 4): searches whose supremum is known recover it, and
// the threshold search finds the bracket the suite's bisection finds. The configurations are the
// committed experiments/search/known/*.json, run as `drlab search` runs them (suite cases of the
// drlab binary); the only expected values are the true constants, with the tolerance stated.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../cli/cli_support.h"
#include "experiments/search/search.h"

namespace drlab::search {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

Known known() {
  Known k;
  k.engines = {"ruppert", "adaptive", "adaptive-shells"};
  k.families = {"recursion-1"};
  k.checks = {"lemma-2.5.6", "theorem-4.2.2"};
  return k;
}

Outcome run_known(const std::string& name, const fs::path& out) {
  const Config c = load_config((fs::path(DRLAB_SOURCE_DIR) / "experiments" / "search" / "known" / (name + ".json")).string(),
                               known());
  fs::remove_all(out);
  RunOptions o;
  o.drlab = DRLAB_BINARY;
  o.out = out.string();
  o.jobs = 2;
  o.quiet = true;
  std::ostringstream log;
  return run_search(c, o, log);
}

std::vector<json> trace_of(const fs::path& out) {
  std::vector<json> v;
  std::ifstream is(out / "trace.jsonl");
  for (std::string s; std::getline(is, s);) v.push_back(json::parse(s));
  return v;
}

// Claim 4.2.3 corrected (verify/hypotheses/constants.h): Algorithm 4 is a (5 + sqrt 13)/2-Feature
// Size Augmenter and no better. Over triangles with the apex free, from CRS2's random points, the
// search reaches (5 + sqrt 13)/2 to 6 digits (relative 5e-7), within its 70 evaluations, and never
// exceeds it by more than the certified lower end's rounding (1e-12).
TEST(KnownAnswers, Algorithm4sGammaIsFivePlusRootThirteenOverTwo) {
  const fs::path out = fs::path(testing::TempDir()) / "known-algorithm-4";
  const Outcome o = run_known("algorithm-4-gamma", out);
  const double constant = (5 + std::sqrt(13.0)) / 2;
  ASSERT_TRUE(o.found);
  EXPECT_LE(o.evaluations, 70u);
  EXPECT_NEAR(o.best / constant, 1.0, 5e-7) << o.best;
  EXPECT_LE(o.best, constant + 1e-12);
  // The landscape is not flat: some triangles stay well below the supremum (the search climbed).
  double lowest = constant;
  for (const json& t : trace_of(out)) {
    if (t["feasible"].get<bool>()) lowest = std::min(lowest, t["value"].get<double>());
  }
  EXPECT_LT(lowest, 0.9 * constant);
}

// Claim 4.2.3 against Algorithm 3 (--augment fsa), a finding of the search (docs/search.md,
// Findings): Algorithm 3 augments only corners of at most 60 degrees, so on a triangle the piece
// (p, q) between two augmenting points of the base S exists only when both base angles are at most
// 60 degrees; then lfs(x) <= max{|x - a|, |x - b|} <= |S|/2 at its midpoint (the sides meet at the
// apex: no disjoint pair nearer) and |p - q| = |S| - 2 t l, t = 2/(1 + sqrt 13), l the shorter side,
// so gamma = 0.5 |S| / (|S| - 2 t l), largest at l = |S|, the equilateral triangle:
// 1 / (2 (1 - 2t)) = (4 + sqrt 13)/2. Nelder-Mead from CRS2's best climbs to the equilateral apex and
// reaches it to 6 digits within the configuration's 310 evaluations; no triangle reaches Algorithm
// 4's (5 + sqrt 13)/2 (the corrected claim is not attained by Algorithm 3 on triangles).
TEST(KnownAnswers, Algorithm3sGammaOnTrianglesIsFourPlusRootThirteenOverTwo) {
  const fs::path out = fs::path(testing::TempDir()) / "known-algorithm-3";
  const Outcome o = run_known("algorithm-3-gamma", out);
  const double equilateral = (4 + std::sqrt(13.0)) / 2;
  ASSERT_TRUE(o.found);
  EXPECT_LE(o.evaluations, 310u);
  EXPECT_NEAR(o.best / equilateral, 1.0, 5e-7) << o.best;
  for (const json& t : trace_of(out)) {
    if (t["feasible"].get<bool>()) {
      EXPECT_LE(t["value"].get<double>(), equilateral + 1e-12) << t.dump();
    }
  }
  const json s = cli_tests::read_json(out / "summary.json");
  EXPECT_NEAR(s["best"]["parameters"]["vertices.2.x"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(s["best"]["parameters"]["vertices.2.y"].get<double>(), std::sqrt(3.0) / 2, 1e-6);
}

// Lemma 2.5.6: |p - q| <= sqrt 2 d1(p). The supremum is the apex on the base's diametral circle
// above its centre (a right angle at the apex, Thales): Nelder-Mead from CRS2's best reaches sqrt 2
// to 6 digits (relative 5e-7) within the configuration's 200 evaluations, and no evaluation
// exceeds it (the lemma holds at every one).
TEST(KnownAnswers, Lemma256sRootTwoIsRecovered) {
  const fs::path out = fs::path(testing::TempDir()) / "known-lemma-2.5.6";
  const Outcome o = run_known("lemma-2.5.6", out);
  ASSERT_TRUE(o.found);
  EXPECT_LE(o.evaluations, 200u);
  EXPECT_EQ(o.violations, 0u);
  EXPECT_NEAR(o.best / std::sqrt(2.0), 1.0, 5e-7) << o.best;
  for (const json& t : trace_of(out)) {
    if (t["feasible"].get<bool>()) {
      EXPECT_LE(t["value"].get<double>(), std::sqrt(2.0) * (1 + 1e-15)) << t.dump();
    }
  }
  // Where: the apex within 1e-5 of (0, 1).
  const json s = cli_tests::read_json(out / "summary.json");
  EXPECT_NEAR(s["best"]["parameters"]["vertices.2.x"].get<double>(), 0.0, 1e-5);
  EXPECT_NEAR(s["best"]["parameters"]["vertices.2.y"].get<double>(), 1.0, 1e-5);
}

// Refinement Recursion (I) (Figure 7) under ruppert: the thesis suite's bisection on kappa
// ([2, 20.7] to 0.02, its quick form) and the threshold search on the same grid of 1024 steps
// find the same bracket [terminating, failing], to the last grid point.
TEST(KnownAnswers, RecursionOnesKappaThresholdIsTheBisectionsBracket) {
  const fs::path dir = fs::path(testing::TempDir()) / "known-recursion-1";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bisect.json") << R"({"schema": "drlab.suite-config/1", "name": "bisect", "studies": [{
    "name": "recursion-1-bisect", "inputs": [{"generator": "recursion-1", "params": {"s0_midpoint": false}}],
    "engines": ["ruppert"], "options": {"max_steiner": 20000, "time_limit": 10},
    "bisect": {"option": "min_angle", "low": 2, "high": 20.7, "tolerance": 0.02}, "checks": {"verify": false}}]})";
  const auto r = cli_tests::sh(std::string(DRLAB_BINARY) + " suite " + cli_tests::q(dir / "bisect.json") + " --out " +
                               cli_tests::q(dir / "suite") + " --jobs 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  const json b = cli_tests::read_json(dir / "suite" / "summary.json")["bisections"][0];
  ASSERT_EQ(b["status"], "bracketed") << b.dump();

  const Outcome o = run_known("recursion-1-kappa", dir / "search");
  ASSERT_TRUE(o.found);
  const json s = cli_tests::read_json(dir / "search" / "summary.json");
  const json& k = s["bracket"];
  ASSERT_TRUE(k["failing"].is_number()) << s.dump();
  // The grid's points are low + i step, the bisection's low + (high - low) i / 2^10: the same
  // numbers up to the last bit of their arithmetic.
  EXPECT_NEAR(k["terminating"].get<double>(), b["terminating"].get<double>(), 1e-12);
  EXPECT_NEAR(k["failing"].get<double>(), b["failing"].get<double>(), 1e-12);
  EXPECT_NEAR(k["width"].get<double>(), (20.7 - 2) / 1024, 1e-12);
}

}  // namespace
}  // namespace drlab::search
