// drlab search on the command line (cli/cmd_search.cpp): its help ends with its exit statuses, a
// bad configuration is exit 2 with file, line and pointer and nothing written, a search runs to
// its summary, and SIGINT leaves a search that the same command resumes to the same trace.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "../cli/cli_support.h"

namespace drlab::cli_tests {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(testing::TempDir()) / ("search-cli-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write_search(const fs::path& dir, std::size_t evaluations) {
  std::ofstream(dir / "tri.poly") << "3 2 0 0\n1 -1 0\n2 1 0\n3 0.3 1.5\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
  std::ofstream(dir / "s.json") << R"({"schema": "drlab.search-config/1", "name": "apex",
    "objective": {"check": "lemma-2.5.6", "value": "/worst/distance_over_d1", "goal": "maximise"},
    "input": {"file": "tri.poly", "vertices": {"2": {"x": {"low": -0.5, "high": 0.5}, "y": {"low": 0.5, "high": 2}}}},
    "engine": "adaptive-shells", "options": {"min_angle": 20, "max_steiner": 2000, "time_limit": 20},
    "optimiser": {"seed": 2, "global": {"method": "crs2", "runs": 1, "max_evaluations": )"
                                << evaluations << R"(}}})";
}

TEST(SearchCli, HelpEndsWithTheExitStatuses) {
  const Result r = sh(std::string(DRLAB_BINARY) + " search --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("drlab.search-config/1"), std::string::npos);
  const auto at = r.out.find("Exit status: 0 ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NE(r.out.find("130 interrupted", at), std::string::npos);
  // drlab --help lists it.
  EXPECT_NE(sh(std::string(DRLAB_BINARY) + " --help").out.find("search"), std::string::npos);
}

TEST(SearchCli, ABadConfigurationIsExit2WithItsLineAndPointerAndWritesNothing) {
  const fs::path d = scratch("bad");
  std::ofstream(d / "s.json") << R"({"schema": "drlab.search-config/1", "name": "bad",
  "objective": {"check": "lemma-2.5.6", "goal": "upward"},
  "input": {"generator": "ping-pong"},
  "engine": "adaptive",
  "optimiser": {"local": {"method": "sbplx", "max_evaluations": 3}}})";
  const Result r = sh(std::string(DRLAB_BINARY) + " search " + q(d / "s.json") + " --out " + q(d / "out"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("s.json:2: /objective/goal: \"maximise\" or \"minimise\""), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(SearchCli, ASearchRunsToItsSummary) {
  const fs::path d = scratch("run");
  write_search(d, 6);
  const Result r = sh(std::string(DRLAB_BINARY) + " search " + q(d / "s.json") + " --out " + q(d / "out") + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("search apex: 6 evaluations (0 infeasible"), std::string::npos) << r.out;
  const nlohmann::json s = read_json(d / "out" / "summary.json");
  EXPECT_EQ(s["evaluations"], 6);
  EXPECT_TRUE(s["best"]["value"].is_number());
  EXPECT_TRUE(fs::exists(d / "out" / "best.poly"));
}

TEST(SearchCli, SIGINTStopsASearchThatTheSameCommandResumesToTheSameTrace) {
  const fs::path d = scratch("interrupt");
  write_search(d, 30);
  const std::string cmd = std::string(DRLAB_BINARY) + " search " + q(d / "s.json") + " --quiet --jobs 1 --out ";
  // The reference: the search run whole.
  ASSERT_EQ(sh(cmd + q(d / "whole")).status, 0);
  // The same search, interrupted once its trace has some lines.
  const std::string config = (d / "s.json").string(), out = (d / "cut").string();
  const pid_t pid = fork();
  if (pid == 0) {
    execl(DRLAB_BINARY, DRLAB_BINARY, "search", config.c_str(), "--quiet", "--jobs", "1", "--out", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 6000; ++i) {
    std::ifstream t(d / "cut" / "trace.jsonl");
    std::string line;
    int n = 0;
    while (std::getline(t, line)) ++n;
    if (n >= 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  // Stopped after 3 of its 30 evaluations: 130, and no summary yet.
  EXPECT_EQ(code, 130);
  EXPECT_FALSE(fs::exists(d / "cut" / "summary.json"));
  ASSERT_EQ(sh(cmd + q(d / "cut")).status, 0);
  EXPECT_EQ(slurp(d / "cut" / "trace.jsonl"), slurp(d / "whole" / "trace.jsonl"));
  EXPECT_EQ(slurp(d / "cut" / "best.poly"), slurp(d / "whole" / "best.poly"));
}

}  // namespace
}  // namespace drlab::cli_tests

namespace drlab::cli_tests {
namespace {

// Two shards started together on one --out replay the same plan, each running its part of every
// batch: shard 0's trace and best.poly are the unsharded search's, shard 1 writes no trace, and
// every case directory exists once. Then the same under MPI (drlab-suite-mpi --search).
TEST(SearchCli, TwoShardsTogetherGiveTheUnshardedTrace) {
  const fs::path d = scratch("shards");
  write_search(d, 12);
  const std::string config = (d / "s.json").string(), out = (d / "sharded").string();
  ASSERT_EQ(sh(std::string(DRLAB_BINARY) + " search " + q(d / "s.json") + " --quiet --jobs 1 --out " + q(d / "whole")).status, 0);
  std::vector<pid_t> pids;
  for (const char* shard : {"0/2", "1/2"}) {
    const pid_t pid = fork();
    if (pid == 0) {
      execl(DRLAB_BINARY, DRLAB_BINARY, "search", config.c_str(), "--quiet", "--jobs", "1", "--shard", shard, "--out",
            out.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    pids.push_back(pid);
  }
  for (const pid_t pid : pids) {
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  EXPECT_EQ(slurp(d / "sharded" / "trace.jsonl"), slurp(d / "whole" / "trace.jsonl"));
  EXPECT_EQ(slurp(d / "sharded" / "best.poly"), slurp(d / "whole" / "best.poly"));
  EXPECT_TRUE(fs::exists(d / "sharded" / ".lock-1-of-2"));
  EXPECT_EQ(read_json(d / "sharded" / "summary.json")["shards"], 2);
  std::size_t whole = 0, sharded = 0;
  for (const auto& e : fs::directory_iterator(d / "whole" / "cases")) whole += e.is_directory();
  for (const auto& e : fs::directory_iterator(d / "sharded" / "cases")) sharded += e.is_directory();
  EXPECT_EQ(whole, sharded);
  // The Slurm route without Slurm: experiments/suite.sbatch's two array tasks (SLURM_ARRAY_TASK_ID
  // set as sbatch would), started together.
  const std::string script = q(fs::path(DRLAB_SOURCE_DIR) / "experiments" / "suite.sbatch");
  const std::string env = "COMMAND=search CONFIG=" + q(d / "s.json") + " OUT=" + q(d / "slurm") +
                          " SHARDS=2 DRLAB=" + q(DRLAB_BINARY);
  const Result slurm = sh("(" + env + " SLURM_ARRAY_TASK_ID=0 bash " + script + " task & " + env +
                          " SLURM_ARRAY_TASK_ID=1 bash " + script + " task & wait)");
  EXPECT_EQ(slurm.status, 0) << slurm.out;
  EXPECT_EQ(slurp(d / "slurm" / "trace.jsonl"), slurp(d / "whole" / "trace.jsonl"));
  if (std::string(DRLAB_SUITE_MPI).empty()) GTEST_SKIP() << "drlab-suite-mpi not built";
  const Result r = sh("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n 2 " +
                      std::string(DRLAB_SUITE_MPI) + " --search " + q(d / "s.json") + " --out " + q(d / "mpi") +
                      " --jobs 1 --drlab " + q(DRLAB_BINARY));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(slurp(d / "mpi" / "trace.jsonl"), slurp(d / "whole" / "trace.jsonl"));
}

}  // namespace
}  // namespace drlab::cli_tests
