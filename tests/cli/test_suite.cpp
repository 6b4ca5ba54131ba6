// drlab suite (issue #13, requirements 1 and 2), on the executable: a small suite runs every
// case of its grid with the parameters as explicit fields and metrics computed from the runs;
// a rerun resumes (runs nothing, rewrites nothing); shards cover the suite disjointly and
// their merge is the unsharded summary; a crashing or hanging step is one case's outcome, not
// the suite's end; a bad configuration names file, line and field and writes nothing.
#include <gtest/gtest.h>

#include "tests/cli/cli_support.h"
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using namespace drlab::cli_tests;  // tests/cli/cli_support.h

class Suite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drlab_suite_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  // Three inputs (two seeded random polygons, the repository's L-shape) x two engines x two
  // kappas: twelve cases, every one of which terminates.
  fs::path small_config() const {
    const std::string l_shape = (fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly").string();
    return write("small.json", R"({
  "schema": "drlab.suite-config/1",
  "name": "small",
  "studies": [{
    "name": "kappa",
    "inputs": [{"generator": "random-polygon", "seeds": [1, 2]}, {"file": ")" + l_shape + R"("}],
    "engines": ["ruppert", "adaptive"],
    "options": {"min_angle": [15, 20], "max_steiner": 5000, "time_limit": 20},
    "checks": {"theorems": ["output"]}
  }]
})");
  }
  Result suite(const fs::path& config, const fs::path& out, const std::string& extra = "") const {
    return sh(std::string(DRLAB_BINARY) + " suite " + q(config) + " --out " + q(out) + " " + extra);
  }
  fs::path dir_;
};

TEST_F(Suite, RunsEveryCaseWithExplicitParametersAndMetricsFromTheRuns) {
  const Result r = suite(small_config(), dir_ / "out", "--jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  const json s = read_json(dir_ / "out" / "summary.json");
  EXPECT_EQ(s.at("schema"), "drlab.suite-summary/1");
  EXPECT_TRUE(s.at("context").contains("git_revision"));
  ASSERT_EQ(s.at("cases_total").get<int>(), 12);
  EXPECT_EQ(s.at("outcomes").at("ok").get<int>(), 12) << s.at("outcomes").dump();
  std::set<std::string> ids;
  std::set<std::pair<std::string, double>> grid;
  for (const json& row : s.at("cases")) {
    ids.insert(row.at("id").get<std::string>());
    grid.insert({row.at("engine").get<std::string>(), row.at("options").at("min_angle").get<double>()});
    const json k = read_json(dir_ / "out" / "cases" / row.at("id").get<std::string>() / "case.json");
    EXPECT_EQ(k.at("schema"), "drlab.suite-case/1");
    EXPECT_EQ(k.at("outcome"), "ok");
    EXPECT_TRUE(k.at("verified").get<bool>());
    const json& m = k.at("metrics");
    EXPECT_TRUE(m.at("verify_passed").get<bool>());
    // The histogram covers every triangle and no triangle is below the run's guarantee.
    std::uint64_t n = 0, below = 0;
    const auto& bins = m.at("min_angle_histogram").at("counts");
    // (ruppert guarantees nothing on inputs with small angles: its bound is null there)
    const json& g = m.at("guarantee").at("min_angle_deg");
    const double guarantee = g.is_number() ? g.get<double>() : 0.0;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      n += bins[b].get<std::uint64_t>();
      if (b + 1 <= guarantee - 1e-9) below += bins[b].get<std::uint64_t>();
    }
    EXPECT_EQ(n, m.at("counts").at("output_triangles").get<std::uint64_t>());
    EXPECT_EQ(below, 0u);
    EXPECT_GE(m.at("angles_deg").at("min").get<double>(), guarantee - 1e-9);
    std::uint64_t by_kind = 0;
    for (const auto& [kind, count] : m.at("counts_by_kind").items()) by_kind += count.get<std::uint64_t>();
    EXPECT_EQ(by_kind, m.at("counts").at("output_vertices").get<std::uint64_t>());
    // The verify step certified the guarantee's angle bound: it was among its arguments.
    const json& verify = k.at("steps").back();
    EXPECT_EQ(verify.at("step"), "verify");
    // Numbers of degrees go to the angles check; the adaptive engines' closed forms to the theorem
    // checks that decide them exactly (no slack either way).
    const std::string argv = verify.at("argv").dump();
    if (m.at("guarantee").value("theorem", std::string()) == "adaptive" && g.is_number()) {
      EXPECT_EQ(argv.find("--min-angle"), std::string::npos) << argv;
      EXPECT_TRUE(argv.find("corollary-5.6.1-angles") != std::string::npos ||
                  argv.find("\"--theorems\",\"output\"") != std::string::npos ||
                  argv.find("\"--theorems\",\"all\"") != std::string::npos)
          << argv;
    } else {
      EXPECT_EQ(argv.find("--min-angle") != std::string::npos, g.is_number()) << argv;
    }
    EXPECT_TRUE(m.at("checks").at("angles").at("passed").get<bool>());
    EXPECT_GE(k.at("runner").at("case_wall_s").get<double>(), k.at("runner").at("steps_wall_s").get<double>());
  }
  EXPECT_EQ(ids.size(), 12u);
  EXPECT_EQ(grid.size(), 4u);  // 2 engines x 2 kappas, each on the three inputs
  // The seeds are explicit fields, and each seed made its own input.
  std::map<std::pair<std::uint64_t, double>, int> vertices;  // ruppert: (seed, kappa) -> vertices
  for (const json& row : s.at("cases")) {
    if (row.at("input").contains("generator") && row.at("engine") == "ruppert") {
      vertices[{row.at("input").at("seed").get<std::uint64_t>(), row.at("options").at("min_angle").get<double>()}] =
          row.at("vertices").get<int>();
    }
  }
  ASSERT_EQ(vertices.size(), 4u);
  const int s1_15 = vertices[{1, 15}], s1_20 = vertices[{1, 20}], s2_20 = vertices[{2, 20}];
  EXPECT_GE(s1_20, s1_15);  // no fewer points for the larger angle
  EXPECT_NE(s1_20, s2_20);  // different inputs
}

TEST_F(Suite, ARerunResumesAndRunsOnlyWhatIsMissing) {
  const fs::path cfg = small_config();
  ASSERT_EQ(suite(cfg, dir_ / "out", "--jobs 2").status, 0);
  const json s = read_json(dir_ / "out" / "summary.json");
  const std::string first = s.at("cases")[0].at("id").get<std::string>();
  const std::string before = slurp(dir_ / "out" / "cases" / first / "case.json");
  Result again = suite(cfg, dir_ / "out");
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("(0 run, 12 resumed)"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(dir_ / "out" / "cases" / first / "case.json"), before);
  fs::remove(dir_ / "out" / "cases" / first / "case.json");
  again = suite(cfg, dir_ / "out");
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("(1 run, 11 resumed)"), std::string::npos) << again.out;
  // The rerun case's mesh is byte-identical to the other suite directory's (determinism).
  ASSERT_EQ(suite(cfg, dir_ / "other").status, 0);
  EXPECT_EQ(slurp(dir_ / "out" / "cases" / first / "mesh" / "mesh.node"),
            slurp(dir_ / "other" / "cases" / first / "mesh" / "mesh.node"));
}

TEST_F(Suite, ShardsAreDisjointAndTheirMergeIsTheWholeSuite) {
  const fs::path cfg = small_config();
  ASSERT_EQ(suite(cfg, dir_ / "whole").status, 0);
  // Merging before every shard ran names what is missing and writes no summary.
  ASSERT_EQ(suite(cfg, dir_ / "sharded", "--shard 0/3").status, 0);
  Result merge = suite(cfg, dir_ / "sharded", "--merge");
  EXPECT_EQ(merge.status, 1) << merge.out;
  EXPECT_NE(merge.out.find("have no finished case.json"), std::string::npos) << merge.out;
  EXPECT_FALSE(fs::exists(dir_ / "sharded" / "summary.json"));
  ASSERT_EQ(suite(cfg, dir_ / "sharded", "--shard 1/3").status, 0);
  ASSERT_EQ(suite(cfg, dir_ / "sharded", "--shard 2/3").status, 0);
  std::set<std::string> seen;
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    const json sh = read_json(dir_ / "sharded" / "shards" / (std::to_string(i) + "-of-3.json"));
    EXPECT_EQ(sh.at("shard").at("index").get<int>(), i);
    for (const json& row : sh.at("cases")) {
      EXPECT_EQ(row.at("index").get<int>() % 3, i);
      seen.insert(row.at("id").get<std::string>());
      ++total;
    }
  }
  EXPECT_EQ(total, 12u);
  EXPECT_EQ(seen.size(), 12u);
  merge = suite(cfg, dir_ / "sharded", "--merge");
  ASSERT_EQ(merge.status, 0) << merge.out;
  const json a = read_json(dir_ / "whole" / "summary.json"), b = read_json(dir_ / "sharded" / "summary.json");
  ASSERT_EQ(a.at("cases").size(), b.at("cases").size());
  for (std::size_t i = 0; i < a.at("cases").size(); ++i) {
    for (const char* f : {"id", "index", "outcome", "vertices", "triangles", "angles_deg", "counts_by_kind"}) {
      EXPECT_EQ(a["cases"][i][f], b["cases"][i][f]) << f << " of case " << i;
    }
  }
}

// A "bisect" study: per input, the switch between a kappa at which ruppert terminates and one at
// which it does not (its budget runs out or it reaches the precision floor), bracketed to the tolerance by ordinary cases. A rerun replays the
// search from the finished probes and runs nothing; two shards and a merge give the same
// brackets as one run.
TEST_F(Suite, ABisectionBracketsTheSwitchAndResumesAndShardsReplayIt) {
  const std::string l_shape = (fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly").string();
  const std::string square = (fs::path(DRLAB_SOURCE_DIR) / "examples" / "square-with-hole.poly").string();
  const fs::path cfg = write("bisect.json", R"({
  "schema": "drlab.suite-config/1",
  "name": "bisect",
  "studies": [{
    "name": "largest-kappa",
    "inputs": [{"file": ")" + l_shape + R"("}, {"file": ")" + square + R"("}],
    "engines": ["ruppert"],
    "options": {"max_steiner": 3000, "time_limit": 20},
    "bisect": {"option": "min_angle", "low": 20, "high": 45, "tolerance": 0.5},
    "checks": {"theorems": []}
  }]
})");
  const Result r = suite(cfg, dir_ / "whole", "--quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  const json s = read_json(dir_ / "whole" / "summary.json");
  ASSERT_EQ(s.at("bisections").size(), 2u);
  std::map<std::string, std::string> outcome_of;
  for (const json& row : s.at("cases")) outcome_of[row.at("id").get<std::string>()] = row.at("outcome");
  for (const json& b : s.at("bisections")) {
    ASSERT_EQ(b.at("status"), "bracketed") << b.dump();
    const double lo = b.at("terminating").get<double>(), hi = b.at("failing").get<double>();
    EXPECT_LE(hi - lo, 0.5);
    EXPECT_GT(hi, lo);
    EXPECT_GE(lo, 20);
    EXPECT_LE(hi, 45);
    // Every probe is a case of the summary, at its value; the bracket's ends are an ok probe and
    // a failed one, and every probe below the bracket terminated, every one above did not.
    ASSERT_GE(b.at("probes").size(), 3u);
    for (const json& p : b.at("probes")) {
      const std::string id = p.at("id");
      ASSERT_EQ(outcome_of.count(id), 1u) << id;
      EXPECT_EQ(outcome_of[id], p.at("outcome"));
      const json k = read_json(dir_ / "whole" / "cases" / id / "case.json");
      EXPECT_EQ(k.at("options").at("min_angle").get<double>(), p.at("value").get<double>());
      EXPECT_EQ(k.at("options").at("max_steiner"), 3000);
      const double v = p.at("value").get<double>();
      if (v <= lo) {
        EXPECT_EQ(p.at("outcome"), "ok") << v;
      } else {
        EXPECT_GE(v, hi);
        // Not terminating: the Steiner budget runs out (the fifo queue's outcome) or the run
        // reaches the precision floor first (the default shortest-edge queue's, issue 25).
        const std::string outcome = p.at("outcome");
        EXPECT_TRUE(outcome == "budget-exhausted" || outcome == "precision-floor") << v << " " << outcome;
      }
    }
  }
  const std::string first_case = slurp(dir_ / "whole" / "cases" / s["bisections"][0]["probes"][2]["id"].get<std::string>() /
                                       "case.json");
  const Result again = suite(cfg, dir_ / "whole");
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("(0 run,"), std::string::npos) << again.out;
  EXPECT_EQ(read_json(dir_ / "whole" / "summary.json").at("bisections"), s.at("bisections"));
  EXPECT_EQ(slurp(dir_ / "whole" / "cases" / s["bisections"][0]["probes"][2]["id"].get<std::string>() / "case.json"),
            first_case);
  ASSERT_EQ(suite(cfg, dir_ / "sharded", "--quiet --shard 0/2").status, 0);
  ASSERT_EQ(suite(cfg, dir_ / "sharded", "--quiet --shard 1/2").status, 0);
  EXPECT_EQ(read_json(dir_ / "sharded" / "shards" / "0-of-2.json").at("bisections").size(), 1u);
  const Result merge = suite(cfg, dir_ / "sharded", "--merge");
  ASSERT_EQ(merge.status, 0) << merge.out;
  const json m = read_json(dir_ / "sharded" / "summary.json");
  EXPECT_EQ(m.at("bisections"), s.at("bisections"));
}

// Data outside the repository: ${NAME} in a file input is drlab suite --define NAME=VALUE, and a
// study that "requires" a name is skipped without it (listed in the summary), not an error. The
// case id hashes the file's bytes, not its location: the same data elsewhere resumes.
TEST_F(Suite, DefinedDataRunsAndWithoutItsStudyIsSkippedNotFailed) {
  const fs::path l_shape = fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly";
  const fs::path cfg = write("defines.json", R"({
  "schema": "drlab.suite-config/1",
  "name": "defines",
  "studies": [
    {"name": "ours", "inputs": [{"generator": "ping-pong"}], "engines": ["cdt"], "checks": {"theorems": []}},
    {"name": "theirs", "requires": ["DATA"], "inputs": [{"file": "${DATA}"}], "engines": ["cdt"],
     "checks": {"theorems": []}}
  ]
})");
  ASSERT_EQ(suite(cfg, dir_ / "without", "--quiet").status, 0);
  const json a = read_json(dir_ / "without" / "summary.json");
  ASSERT_EQ(a.at("cases").size(), 1u);
  ASSERT_EQ(a.at("skipped_studies").size(), 1u);
  EXPECT_EQ(a["skipped_studies"][0].at("study"), "theirs");
  EXPECT_EQ(a["skipped_studies"][0].at("missing_defines"), json::array({"DATA"}));

  ASSERT_EQ(suite(cfg, dir_ / "with", "--quiet --define DATA=" + q(l_shape)).status, 0);
  const json b = read_json(dir_ / "with" / "summary.json");
  ASSERT_EQ(b.at("cases").size(), 2u);
  EXPECT_TRUE(b.at("skipped_studies").empty());
  const json& row = b["cases"][1];
  EXPECT_EQ(row.at("input").at("file"), "${DATA}");
  EXPECT_EQ(row.at("input").at("path"), l_shape.string());
  EXPECT_EQ(row.at("outcome"), "ok");
  EXPECT_EQ(row.at("vertices"), 8);  // the L-shape file's eight points, meshed as given (cdt adds none)
  // The same bytes elsewhere: the same case, resumed.
  fs::copy_file(l_shape, dir_ / "moved.poly");
  const Result moved = suite(cfg, dir_ / "with", "--define DATA=" + q(dir_ / "moved.poly"));
  ASSERT_EQ(moved.status, 0) << moved.out;
  EXPECT_NE(moved.out.find("(0 run, 2 resumed)"), std::string::npos) << moved.out;
  // A ${NAME} no --define gives, in a study that does not say it requires it: a configuration
  // error naming the field.
  const fs::path bad = write("undefined.json", R"({
  "schema": "drlab.suite-config/1",
  "name": "undefined",
  "studies": [{"name": "s", "inputs": [{"file": "${NOPE}"}], "engines": ["cdt"]}]
})");
  const Result r = suite(bad, dir_ / "bad");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("undefined.json:4: /studies/0/inputs/0/file: ${NOPE} is not defined"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

// A step that dies of a signal, and one that hangs past its bound, are their cases' outcomes:
// the other cases finish, the summary is written, the exit status says a case failed.
TEST_F(Suite, ACrashingAndAHangingStepAreOutcomesNotTheSuitesEnd) {
  const fs::path wrapper = write("drlab-wrapper.sh", "#!/bin/sh\n"
                                                     "case \"$*\" in\n"
                                                     "  *--max-steiner\\ 1001*) kill -SEGV $$ ;;\n"
                                                     "  *--max-steiner\\ 1002*) exec sleep 60 ;;\n"
                                                     "esac\n"
                                                     "exec " + std::string(DRLAB_BINARY) + " \"$@\"\n");
  fs::permissions(wrapper, fs::perms::owner_all);
  const fs::path cfg = write("faults.json", R"({
  "schema": "drlab.suite-config/1",
  "name": "faults",
  "studies": [{"name": "faults", "inputs": [{"generator": "ping-pong"}], "engines": ["cdt"],
               "options": {"max_steiner": [1000, 1001, 1002], "time_limit": 1}}]
})");
  const Result r = suite(cfg, dir_ / "out", "--jobs 3 --grace 1 --drlab " + q(wrapper));
  EXPECT_EQ(r.status, 1) << r.out;
  const json s = read_json(dir_ / "out" / "summary.json");
  std::map<int, std::string> outcome;
  for (const json& row : s.at("cases")) {
    outcome[row.at("options").at("max_steiner").get<int>()] = row.at("outcome").get<std::string>();
  }
  EXPECT_EQ(outcome[1000], "ok");
  EXPECT_EQ(outcome[1001], "crashed");
  EXPECT_EQ(outcome[1002], "killed");
  for (const json& row : s.at("cases")) {
    const json k = read_json(dir_ / "out" / "cases" / row.at("id").get<std::string>() / "case.json");
    if (row.at("outcome") == "crashed") {
      EXPECT_EQ(k.at("steps").back().at("signal").get<int>(), SIGSEGV);
    }
    if (row.at("outcome") == "killed") {
      EXPECT_EQ(k.at("steps").back().at("killed_after_s").get<double>(), 2.0);
    }
  }
}

// The Slurm route without Slurm: experiments/suite.sbatch's array tasks (SLURM_ARRAY_TASK_ID
// set as sbatch would) and its merge job, run one after another here.
TEST_F(Suite, TheSlurmScriptsTasksAndMergeCoverTheSuite) {
  const fs::path cfg = small_config();
  const std::string env = "CONFIG=" + q(cfg) + " OUT=" + q(dir_ / "slurm") + " SHARDS=2 DRLAB=" + q(DRLAB_BINARY) + " ";
  const std::string script = q(fs::path(DRLAB_SOURCE_DIR) / "experiments" / "suite.sbatch");
  for (int task = 0; task < 2; ++task) {
    const Result t = sh(env + "SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " SLURM_CPUS_PER_TASK=1 bash " + script + " task");
    ASSERT_EQ(t.status, 0) << t.out;
  }
  const Result m = sh(env + "bash " + script + " merge");
  ASSERT_EQ(m.status, 0) << m.out;
  EXPECT_EQ(read_json(dir_ / "slurm" / "summary.json").at("cases_total").get<int>(), 12);
}

// The MPI route on this machine: two ranks run the two shards and rank 0 merges; the summary is
// the unsharded suite's.
TEST_F(Suite, MpirunRunsTheShardsAsRanksAndRankZeroMerges) {
  ASSERT_STRNE(DRLAB_SUITE_MPI, "") << "built without Open MPI (scripts/install-deps.sh installs it)";
  const fs::path cfg = small_config();
  // Open MPI refuses to run as root unless told; CI runs as root. --oversubscribe: two ranks
  // may exceed the cores Open MPI counts. (Under the sanitizers the launcher itself is built
  // without them, CMakeLists.txt says why; the drlab processes it starts are sanitized.)
  const Result r = sh("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n 2 " +
                      std::string(DRLAB_SUITE_MPI) + " " + q(cfg) + " --out " + q(dir_ / "mpi") + " --drlab " +
                      q(DRLAB_BINARY));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "mpi" / "shards" / "0-of-2.json"));
  EXPECT_TRUE(fs::exists(dir_ / "mpi" / "shards" / "1-of-2.json"));
  const json s = read_json(dir_ / "mpi" / "summary.json");
  EXPECT_EQ(s.at("cases_total").get<int>(), 12);
  EXPECT_TRUE(s.at("shard").is_null());
  ASSERT_EQ(suite(cfg, dir_ / "whole").status, 0);
  const json w = read_json(dir_ / "whole" / "summary.json");
  for (std::size_t i = 0; i < w.at("cases").size(); ++i) {
    EXPECT_EQ(w["cases"][i]["id"], s["cases"][i]["id"]);
    EXPECT_EQ(w["cases"][i]["vertices"], s["cases"][i]["vertices"]);
  }
}

TEST_F(Suite, ABadConfigurationNamesFileLineAndFieldAndWritesNothing) {
  const fs::path cfg = write("bad.json", "{\n"
                                         "  \"schema\": \"drlab.suite-config/1\",\n"
                                         "  \"name\": \"bad\",\n"
                                         "  \"studies\": [{\"name\": \"s\",\n"
                                         "    \"inputs\": [{\"generator\": \"ping-pong\"}],\n"
                                         "    \"engines\": [\"ruppert\",\n"
                                         "                \"rupert\"],\n"
                                         "    \"options\": {\"min_angel\": 20}},\n"
                                         "    {\"name\": \"t\", \"inputs\": [{\"generator\": \"ping-pong\"}], \"engines\": [\"ruppert\"],\n"
                                         "     \"bisect\": {\"option\": \"augment\", \"low\": 1, \"high\": 0, \"tolerance\": 0.1},\n"
                                         "     \"quick\": {\"engines\": [\"nope\"]}}]\n"
                                         "}\n");
  const Result r = suite(cfg, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad.json:7: /studies/0/engines/1: unknown engine \"rupert\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad.json:8: /studies/0/options/min_angel: unknown mesh option"), std::string::npos) << r.out;
  // A bisection on a string option, an empty range; a quick block checked without --quick.
  EXPECT_NE(r.out.find("bad.json:10: /studies/1/bisect/option: a numeric mesh option"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("/studies/1/bisect/high: high must exceed low"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad.json:11: /studies/1/quick/engines/0: unknown engine \"nope\""), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  const fs::path syntax = write("syntax.json", "{\n  \"schema\": \"drlab.suite-config/1\",\n  \"name\": ,\n}\n");
  const Result s = suite(syntax, dir_ / "out");
  EXPECT_EQ(s.status, 2) << s.out;
  EXPECT_NE(s.out.find("syntax.json:3: not valid JSON"), std::string::npos) << s.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
