// Searches whose evaluations are suite cases of the drlab binary (experiments/search/search.cpp):
// the trace, the summary and best.poly; the same trace for --jobs 1 and 2; a resumed search that
// re-reads its trace and runs only what it lacks; infeasible evaluations that are not samples.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/search/search.h"

namespace drlab::search {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

Known known() {
  Known k;
  k.engines = {"ruppert", "adaptive", "adaptive-shells", "cdt"};
  k.families = {"recursion-1", "ping-pong"};  // ping-pong: Figure 5
  k.checks = {"lemma-2.5.6", "theorem-4.2.2", "section-7.4-optimality", "lemma-5.4.3"};
  k.event_checks = {"lemma-5.4.3"};
  return k;
}

std::string slurp(const fs::path& p) {
  std::ifstream is(p, std::ios::binary);
  std::ostringstream os;
  os << is.rdbuf();
  return os.str();
}

std::vector<json> lines_of(const fs::path& p) {
  std::vector<json> v;
  std::ifstream is(p);
  for (std::string s; std::getline(is, s);) v.push_back(json::parse(s));
  return v;
}

// A triangle whose apex (vertex 2) moves over [-0.5, 0.5] x [y_low, 2], on a grid of 2^-10:
// Lemma 2.5.6's |p - q| / d1(p) under the engine at 20 degrees. On the grid every midpoint of a
// segment (and of its halves, to some forty levels) is a dyadic rational that doubles hold
// exactly, so a midpoint-splitting engine's split points lie on their segments exactly, as the
// lemma's hypothesis (mesh: chains exact) asks.
fs::path write_apex_search(const std::string& name, const std::string& objective, const std::string& engine,
                           std::size_t evaluations, double y_low = 0.5) {
  const fs::path dir = fs::path(testing::TempDir()) / ("search-run-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "tri.poly") << "3 2 0 0\n1 -1 0\n2 1 0\n3 0.3 1.5\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
  std::ofstream(dir / "s.json") << R"({"schema": "drlab.search-config/1", "name": ")" << name << R"(",
    "objective": )" << objective << R"(,
    "input": {"file": "tri.poly", "vertices": {"2": {"x": {"low": -0.5, "high": 0.5, "step": 0.0009765625},
                                  "y": {"low": )" << y_low << R"(, "high": 2, "step": 0.0009765625}}}},
    "engine": ")" << engine << R"(", "options": {"min_angle": 20, "max_steiner": 2000, "time_limit": 20},
    "optimiser": {"seed": 5, "global": {"method": "crs2", "runs": 2, "max_evaluations": )"
                                << evaluations / 2 << R"(}}})";
  return dir;
}

const char* kLemma256 = R"({"check": "lemma-2.5.6", "value": "/worst/distance_over_d1", "goal": "maximise"})";

RunOptions options_for(const fs::path& out, unsigned jobs) {
  RunOptions o;
  o.drlab = DRLAB_BINARY;
  o.out = out.string();
  o.jobs = jobs;
  o.quiet = true;
  return o;
}

TEST(SearchRun, EveryEvaluationIsASuiteCaseInTheTraceAndTheBestIsWrittenWithItsCase) {
  // The apex at least 1 above the base: ruppert's midpoint splitting ping-pongs to the
  // precision floor between the sides meeting at some smaller base angles (Figure 5; apex
  // (0.167, 0.861), 36.4 degrees, does).
  const fs::path dir = write_apex_search("apex", kLemma256, "ruppert", 16, 1.0);
  const Config c = load_config((dir / "s.json").string(), known());
  std::ostringstream log;
  const Outcome o = run_search(c, options_for(dir / "out", 2), log);
  EXPECT_EQ(o.evaluations, 16u);
  const std::vector<json> trace = lines_of(dir / "out" / "trace.jsonl");
  ASSERT_EQ(trace.size(), 16u);
  double best = -1;
  for (std::size_t i = 0; i < trace.size(); ++i) {
    const json& t = trace[i];
    EXPECT_EQ(t["evaluation"], i);
    EXPECT_EQ(t["phase"], "global");
    // A written input: its case lives under cases/ and its input under inputs/, named by its bytes.
    const std::string id = t["case"];
    EXPECT_TRUE(fs::exists(dir / "out" / "cases" / id / "verify.json")) << id;
    // ruppert terminates on these triangles (no input angle below 18.4 degrees), and its output
    // meets the lemma's hypotheses exactly (the grid: see write_apex_search).
    ASSERT_TRUE(t["feasible"].get<bool>()) << t.dump();
    EXPECT_EQ(t["verdict"], "holds");
    const double v = t["value"];
    // The lemma: |p - q| <= sqrt 2 d1(p).
    EXPECT_LE(v, std::sqrt(2.0));
    EXPECT_GE(v, 1.0 / 1.5);
    best = std::max(best, v);
    const double x = t["parameters"]["vertices.2.x"], y = t["parameters"]["vertices.2.y"];
    EXPECT_GE(x, -0.5);
    EXPECT_LE(x, 0.5);
    EXPECT_GE(y, 1.0);
    EXPECT_LE(y, 2.0);
  }
  const json s = json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(s["schema"], kSummarySchema);
  EXPECT_TRUE(s.contains("context"));
  EXPECT_EQ(s["evaluations"], 16);
  EXPECT_EQ(s["infeasible"], 0);
  EXPECT_EQ(s["best"]["value"], best);
  EXPECT_TRUE(s["wall_s"].is_number());
  // best.poly is the best case's input, byte for byte, and best.json names the case.
  const std::string id = s["best"]["case"];
  const json b = json::parse(slurp(dir / "out" / "best.json"));
  EXPECT_EQ(b["case_dir"], "cases/" + id);
  const json k = json::parse(slurp(dir / "out" / "cases" / id / "case.json"));
  EXPECT_EQ(slurp(dir / "out" / "best.poly"), slurp(k["input"]["path"].get<std::string>()));
  EXPECT_NE(slurp(dir / "out" / "best.poly").find("3 2 0 0"), std::string::npos);
}

TEST(SearchRun, TheTraceIsTheSameForOneJobAndForTwo) {
  const fs::path dir = write_apex_search("jobs", kLemma256, "adaptive-shells", 12);
  const Config c = load_config((dir / "s.json").string(), known());
  std::ostringstream log;
  run_search(c, options_for(dir / "one", 1), log);
  run_search(c, options_for(dir / "two", 2), log);
  const std::string a = slurp(dir / "one" / "trace.jsonl"), b = slurp(dir / "two" / "trace.jsonl");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_EQ(slurp(dir / "one" / "best.poly"), slurp(dir / "two" / "best.poly"));
}

TEST(SearchRun, AnInterruptedSearchResumesFromItsTraceAndRunsOnlyWhatItLacks) {
  const fs::path dir = write_apex_search("resume", kLemma256, "adaptive-shells", 12);
  const Config c = load_config((dir / "s.json").string(), known());
  std::ostringstream log;
  const fs::path out = dir / "out";
  run_search(c, options_for(out, 2), log);
  const std::string full = slurp(out / "trace.jsonl");
  const std::vector<json> lines = lines_of(out / "trace.jsonl");
  // The interruption: the first 5 lines and a torn sixth kept; every case directory gone.
  {
    std::ofstream os(out / "trace.jsonl", std::ios::trunc);
    for (std::size_t i = 0; i < 5; ++i) os << lines[i].dump() << '\n';
    os << lines[5].dump().substr(0, 20);
  }
  fs::remove_all(out / "cases");
  fs::remove(out / "summary.json");
  const Outcome o = run_search(c, options_for(out, 2), log);
  EXPECT_EQ(slurp(out / "trace.jsonl"), full);
  std::set<std::string> kept, all;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    all.insert(lines[i]["case"].get<std::string>());
    if (i < 5) kept.insert(lines[i]["case"].get<std::string>());
  }
  std::size_t expected_runs = 0;
  for (const std::string& id : all) expected_runs += kept.count(id) == 0;
  // Only the evaluations the kept trace lacks ran again (and the best one, if its case was among
  // the kept, for best.poly).
  EXPECT_EQ(o.ran, expected_runs);
  const json s = json::parse(slurp(out / "summary.json"));
  std::size_t dirs = 0;
  for (const auto& e : fs::directory_iterator(out / "cases")) dirs += e.is_directory();
  EXPECT_GE(dirs, expected_runs);
  EXPECT_LE(dirs, expected_runs + 1);
  EXPECT_TRUE(fs::exists(out / "best.poly"));
}

TEST(SearchRun, AnEvaluationWhoseHypothesesFailIsInfeasibleNotASample) {
  // Section 7.4's optimality is about Ruppert's algorithm: on adaptive's meshes it is n/a.
  const fs::path dir = write_apex_search(
      "infeasible", R"({"check": "section-7.4-optimality", "goal": "maximise"})", "adaptive", 4);
  const Config c = load_config((dir / "s.json").string(), known());
  std::ostringstream log;
  const Outcome o = run_search(c, options_for(dir / "out", 2), log);
  EXPECT_EQ(o.evaluations, 4u);
  EXPECT_EQ(o.infeasible, 4u);
  EXPECT_FALSE(o.found);
  for (const json& t : lines_of(dir / "out" / "trace.jsonl")) {
    EXPECT_FALSE(t["feasible"].get<bool>());
    EXPECT_TRUE(t["value"].is_null());
    EXPECT_EQ(t["verdict"], "n/a");
    EXPECT_NE(t["why"].get<std::string>().find("section-7.4-optimality is n/a"), std::string::npos) << t["why"];
  }
  const json s = json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_TRUE(s["best"].is_null());
  EXPECT_FALSE(fs::exists(dir / "out" / "best.poly"));
}

}  // namespace
}  // namespace drlab::search

namespace drlab::search {
namespace {

// The input-angle threshold of Figure 5's ping-pong under ruppert at 20 degrees: the largest angle
// on the grid at which it does not terminate (fails-up-to) and the smallest at which it does
// (terminates-down-to) bracket one switch: each search's bracket is [a failing angle, a
// terminating one], within two grid steps (0.5 degrees) at this budget of 60 evaluations, and the
// two brackets overlap (the same switch seen from both sides); every evaluation on the wrong side
// is infeasible, not a sample.
TEST(SearchRun, ThePingPongsAngleThresholdFromBothSidesIsOneBracket) {
  const fs::path dir = fs::path(testing::TempDir()) / "search-run-ping-pong";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Known k = known();
  const auto run = [&](const std::string& metric) {
    const fs::path cfg = dir / (metric + ".json");
    std::ofstream(cfg) << R"({"schema": "drlab.search-config/1", "name": "pp",
      "objective": {"metric": ")" << metric << R"(", "coordinate": "params.angle"},
      "input": {"generator": "ping-pong", "params": {"angle": {"low": 5, "high": 90, "step": 0.25}}},
      "engine": "ruppert", "options": {"min_angle": 20, "max_steiner": 3000, "time_limit": 10},
      "optimiser": {"seed": 1, "global": {"method": "crs2", "runs": 2, "max_evaluations": 10},
                    "local": {"method": "nelder-mead", "restarts": 1, "max_evaluations": 40, "x_tolerance": 1e-6}}})";
    const Config c = load_config(cfg.string(), k);
    std::ostringstream log;
    run_search(c, options_for(dir / metric, 2), log);
    return json::parse(slurp(dir / metric / "summary.json"));
  };
  const json fails = run("fails-up-to"), terminates = run("terminates-down-to");
  ASSERT_TRUE(fails["best"].is_object());
  ASSERT_TRUE(terminates["best"].is_object());
  for (const json* s : {&fails, &terminates}) {
    const json& k = (*s)["bracket"];
    ASSERT_TRUE(k["failing"].is_number() && k["terminating"].is_number()) << s->dump();
    EXPECT_LT(k["failing"].get<double>(), k["terminating"].get<double>());
    EXPECT_LE(k["width"].get<double>(), 0.5);
  }
  // The best of each is its own side's end of its bracket.
  EXPECT_EQ(fails["best"]["value"], fails["bracket"]["failing"]);
  EXPECT_EQ(terminates["best"]["value"], terminates["bracket"]["terminating"]);
  // One switch: every failing angle below every terminating one, across both searches.
  EXPECT_LT(std::max(fails["bracket"]["failing"].get<double>(), terminates["bracket"]["failing"].get<double>()),
            std::min(fails["bracket"]["terminating"].get<double>(), terminates["bracket"]["terminating"].get<double>()));
  for (const json& t : lines_of(dir / "fails-up-to" / "trace.jsonl")) {
    const std::string o = t["outcome"];
    EXPECT_EQ(t["feasible"].get<bool>(), o == "budget-exhausted" || o == "precision-floor") << t.dump();
  }
}

}  // namespace
}  // namespace drlab::search
