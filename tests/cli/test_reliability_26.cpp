// Issue 26 (reliability, second campaign), on the executable: each finding of the issue, built
// by hand as it describes it, now ends in a status or exit 2 naming the file (and line) --
// never exit 3, a signal, a hang, or an outcome the runner did not observe.
#include <fcntl.h>
#include <gtest/gtest.h>

#include "tests/cli/cli_support.h"
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using namespace drlab::cli_tests;  // tests/cli/cli_support.h

json read_json_line(const std::string& s) { return json::parse(s); }

class Reliability : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drlab_rel26_" + std::to_string(::getpid()) + "_" +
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
  static std::string drlab() { return DRLAB_BINARY; }
  Result suite(const fs::path& config, const fs::path& out, const std::string& extra = "") const {
    return sh(drlab() + " suite " + q(config) + " --out " + q(out) + " --quiet " + extra);
  }
  // One case: the L-shape under ruppert (a second or so).
  fs::path one_case_config(const std::string& checks = R"({"theorems": []})") const {
    const std::string l_shape = (fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly").string();
    return write("one.json", R"({"schema": "drlab.suite-config/1", "name": "one", "studies": [{"name": "s",
      "inputs": [{"file": ")" + l_shape + R"("}], "engines": ["ruppert"],
      "options": {"min_angle": 20, "time_limit": 20}, "checks": )" + checks + "}]}\n");
  }
  fs::path only_case_dir(const fs::path& out) const {
    for (const auto& e : fs::directory_iterator(out / "cases")) {
      if (e.is_directory()) return e.path();
    }
    return {};
  }
  fs::path dir_;
};

// Requirement 4: nesting, numbers beyond double range, and the case count are refused as a bad
// configuration (exit 2, file and line), before anything is written.
TEST_F(Reliability, DeepNestingAndNumbersBeyondDoubleRangeAreBadConfigurations) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const fs::path nested = write("nested.json", "{\"schema\": \"drlab.suite-config/1\", \"name\": \"n\",\n\"description\": " +
                                                   deep + ",\n\"studies\": []}\n");
  Result r = suite(nested, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("nested.json:2: JSON nested deeper than"), std::string::npos) << r.out.substr(0, 500);
  const fs::path unknown = write("unknown.json", "{\"schema\": \"drlab.suite-config/1\",\n\"x\": " +
                                                     std::string(300000, '[') + std::string(300000, ']') + "}\n");
  r = suite(unknown, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out.substr(0, 500);
  const fs::path huge = write("huge.json", R"({"schema": "drlab.suite-config/1", "name": "h", "studies": [{"name": "s",
  "inputs": [{"generator": "ping-pong"}], "engines": ["ruppert"],
  "options": {"time_limit": 1e400}}]})");
  r = suite(huge, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("huge.json:3: the number 1e400 is outside the range of a double"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Reliability, ACaseCountBeyondTheLimitIsCountedNotExpanded) {
  const fs::path seeds = write("seeds.json", R"({"schema": "drlab.suite-config/1", "name": "s", "studies": [{"name": "s",
  "inputs": [{"generator": "random-polygon", "seeds": {"from": 0, "count": 1000000000000}}],
  "engines": ["ruppert"]}]})");
  Result r = suite(seeds, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("1000000000000 inputs"), std::string::npos) << r.out;
  // 1000 x 1000 x 1000 x 47 option values: 4.7e10 cases.
  std::string axis;
  for (int k = 0; k < 1000; ++k) axis.append(k ? "," : "").append(std::to_string(1 + k));
  std::string small;
  for (int k = 0; k < 47; ++k) small.append(k ? "," : "").append(std::to_string(1 + k));
  const fs::path grid = write("grid.json", R"({"schema": "drlab.suite-config/1", "name": "g", "studies": [{"name": "s",
  "inputs": [{"generator": "ping-pong"}], "engines": ["ruppert"],
  "options": {"max_area": [)" + axis + R"(], "max_edge": [)" + axis + R"(], "h": [)" + axis +
                                              R"(], "min_angle": [)" + small + "]}}]}\n");
  r = suite(grid, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("47000000000 cases"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(Reliability, ADeviceOrAFifoAsASuiteInputIsRefusedWithinTheLimits) {
  const fs::path zero = write("zero.json", R"({"schema": "drlab.suite-config/1", "name": "z", "studies": [{"name": "s",
  "inputs": [{"file": "/dev/zero"}], "engines": ["ruppert"]}]})");
  Result r = suite(zero, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("input line limit"), std::string::npos) << r.out;
  const fs::path fifo = dir_ / "fifo.poly";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const fs::path cfg = write("fifo.json", R"({"schema": "drlab.suite-config/1", "name": "f", "studies": [{"name": "s",
  "inputs": [{"file": ")" + fifo.string() + R"("}], "engines": ["ruppert"]}]})");
  r = suite(cfg, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("FIFO"), std::string::npos) << r.out;
}

TEST_F(Reliability, AnOutThatCannotBeWrittenIsExitTwoNamingIt) {
  const fs::path file = write("a-file", "x");
  const Result r = suite(one_case_config(), file / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find((file / "out").string()), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
}

// A second runner of the same shard on one --out is refused naming the holder; a disjoint shard
// is not. The holder here is this test process, which takes the lock the runner takes.
TEST_F(Reliability, TwoSuitesOnOneOutAreRefusedUnlessTheirShardsAreDisjoint) {
  const fs::path cfg = one_case_config();
  fs::create_directories(dir_ / "out");
  const fs::path lock = dir_ / "out" / ".lock-0-of-1";
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::string me = std::to_string(::getpid());
  ASSERT_EQ(::write(fd, me.data(), me.size()), static_cast<ssize_t>(me.size()));
  Result r = suite(cfg, dir_ / "out");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("another drlab suite (pid " + me + ")"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
  // Shard 1/2 takes another lock: it runs (it has no case of the one-case suite) while 0/1 is held.
  r = suite(cfg, dir_ / "out", "--shard 1/2");
  EXPECT_EQ(r.status, 0) << r.out;
  ::close(fd);  // released: the suite runs
  r = suite(cfg, dir_ / "out");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
}

// On resume a case.json stands for its case only if it is well typed, its outcome is one the
// runner records, and it agrees with the case's own run.json and verify.json; otherwise the case
// is rerun (and the resume is still exit 0).
TEST_F(Reliability, ResumeRerunsACaseJsonThatDisagreesWithItsOwnOutputs) {
  const fs::path cfg = one_case_config();
  ASSERT_EQ(suite(cfg, dir_ / "out").status, 0);
  const fs::path cj = only_case_dir(dir_ / "out") / "case.json";
  const json good = read_json(cj);
  ASSERT_EQ(good.at("outcome"), "ok");
  ASSERT_EQ(good.at("verified"), true);
  const auto tampered = [&](const std::function<void(json&)>& edit, const std::string& raw = "") {
    json k = good;
    edit(k);
    std::ofstream(cj, std::ios::binary) << (raw.empty() ? k.dump(1) : raw);
    const Result r = sh(drlab() + " suite " + q(cfg) + " --out " + q(dir_ / "out"));
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("(1 run, 0 resumed)"), std::string::npos) << r.out;
    EXPECT_EQ(read_json(cj).at("outcome"), "ok");
  };
  tampered([](json& k) { k["outcome"] = "bogus"; });
  tampered([](json& k) { k["outcome"] = "precision-floor"; k["status"] = "precision-floor"; });
  tampered([](json& k) { k["verified"] = "yes"; });
  tampered([](json& k) { k["verified"] = false; });
  tampered([](json& k) { k["steps"] = 7; });
  std::string raw = good.dump(1);
  raw.insert(raw.find('{') + 1, "\"x\": 1e400,");
  tampered([](json&) {}, raw);
  // The case's own run.json flipped from ok: the recorded ok no longer stands.
  const fs::path run = only_case_dir(dir_ / "out") / "mesh" / "run.json";
  json rj = read_json(run);
  rj["status"] = "precision-floor";
  std::ofstream(run, std::ios::binary) << rj.dump(1);
  const Result r = sh(drlab() + " suite " + q(cfg) + " --out " + q(dir_ / "out"));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("(1 run, 0 resumed)"), std::string::npos) << r.out;
}

TEST_F(Reliability, AVerifyStepWithoutAReportIsNotVerified) {
  const fs::path cfg = one_case_config(R"({"theorems": [], "verify_args": ["--help"]})");
  const Result r = suite(cfg, dir_ / "out");
  EXPECT_EQ(r.status, 1) << r.out;
  const json k = read_json(only_case_dir(dir_ / "out") / "case.json");
  EXPECT_EQ(k.at("verified"), false);
  EXPECT_EQ(k.at("outcome"), "no-verify-json");
}

// A step that could not write its output (a full disk) is the environment failing: the case is
// left unfinished and the suite stops with exit 2 naming it; the resume, with the disk back,
// reruns it. The full disk is played by a drlab wrapper whose mesh step fails as drlab's own
// OutputError does.
TEST_F(Reliability, AnOutputFailureIsNotRecordedAsAResultAndIsRerunOnResume) {
  const fs::path cfg = one_case_config();
  const fs::path full = write("full-disk.sh", "#!/bin/sh\nif [ \"$1\" = mesh ]; then\n"
                                              "  echo \"drlab mesh: cannot write '$7/run.json': No space left on device\" >&2\n"
                                              "  exit 2\nfi\nexec " + drlab() + " \"$@\"\n");
  fs::permissions(full, fs::perms::owner_all);
  Result r = suite(cfg, dir_ / "out", "--drlab " + q(full));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("could not write its output"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(only_case_dir(dir_ / "out") / "case.json"));
  r = suite(cfg, dir_ / "out");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(read_json(only_case_dir(dir_ / "out") / "case.json").at("outcome"), "ok");
}

// Requirement 3: drlab replay reads the event log through the shared typed reader.
TEST_F(Reliability, ReplayRefusesATypeConfusedFieldWithFileAndLine) {
  const fs::path in = fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly";
  ASSERT_EQ(sh(drlab() + " mesh " + q(in) + " --engine ruppert --events --quiet --out " + q(dir_ / "run")).status, 0);
  std::ifstream log(dir_ / "run" / "events.jsonl");
  std::vector<std::string> lines;
  for (std::string l; std::getline(log, l);) lines.push_back(l);
  std::size_t split = 0;
  while (split < lines.size() && lines[split].find("\"subsegment\"") == std::string::npos) ++split;
  ASSERT_LT(split, lines.size());
  const std::pair<std::string, std::string> edits[] = {
      {"\"kind\":\"midpoint\"", "\"kind\":1"},
      {"\"id\":" + std::to_string(read_json_line(lines[split]).at("id").get<int>()), "\"id\":\"4\""},
      {"\"subsegment\":[", "\"subsegment\":[0,\"1\"],\"was\":["}};
  for (const auto& [from, to] : edits) {
    std::string line = lines[split];
    const auto at = line.find(from);
    ASSERT_NE(at, std::string::npos) << from << " in " << line;
    line.replace(at, from.size(), to);
    std::ofstream out(dir_ / "bad.jsonl", std::ios::binary);
    for (std::size_t k = 0; k < lines.size(); ++k) out << (k == split ? line : lines[k]) << '\n';
    out.close();
    const Result r = sh(drlab() + " replay " + q(in) + " " + q(dir_ / "bad.jsonl") + " --out " + q(dir_ / "re"));
    EXPECT_EQ(r.status, 2) << to << ": " << r.out;
    EXPECT_NE(r.out.find("bad.jsonl:" + std::to_string(split + 1) + ":"), std::string::npos) << r.out;
  }
  // "y": [0.5]
  std::string line = lines[split];
  const auto y = line.find("\"y\":");
  line.insert(y + 4, "[0.5],\"old_y\":");
  std::ofstream(dir_ / "bad.jsonl", std::ios::binary) << line << '\n';
  const Result r = sh(drlab() + " replay " + q(in) + " " + q(dir_ / "bad.jsonl") + " --out " + q(dir_ / "re"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad.jsonl:1: field \"y\" is a array, not a number"), std::string::npos) << r.out;
}

// Requirement 3: verify --events with another input's log is exit 2 naming the line where the
// log stops matching the input (it was exit 3, unordered_map::at: the log's split points took
// the ids of input points the replay held segments for).
TEST_F(Reliability, VerifyRefusesAnotherInputsEventLogNamingTheLine) {
  const fs::path examples = fs::path(DRLAB_SOURCE_DIR) / "examples";
  for (const char* name : {"l-shape", "square-with-hole"}) {
    ASSERT_EQ(sh(drlab() + " mesh " + q(examples / (std::string(name) + ".poly")) +
                 " --engine ruppert --min-angle 20 --events --quiet --out " + q(dir_ / name))
                  .status,
              0);
  }
  const auto lines_of = [](const fs::path& p) {
    std::vector<std::string> out;
    std::ifstream in(p);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  };
  const std::vector<std::string> own = lines_of(dir_ / "l-shape" / "events.jsonl");
  const std::vector<std::string> other = lines_of(dir_ / "square-with-hole" / "events.jsonl");
  // Both inputs have 8 points: the first input event whose point differs is the line named.
  std::size_t differ = 0;
  while (differ < 8 && read_json_line(own[differ]).at("x") == read_json_line(other[differ]).at("x") &&
         read_json_line(own[differ]).at("y") == read_json_line(other[differ]).at("y")) {
    ++differ;
  }
  ASSERT_LT(differ, 8u);
  const std::string verify_l = drlab() + " verify " + q(dir_ / "l-shape" / "domain.poly") + " " +
                               q(dir_ / "l-shape" / "mesh") + " --run " + q(dir_ / "l-shape" / "run.json") + " --events ";
  Result r = sh(verify_l + q(dir_ / "square-with-hole" / "events.jsonl"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("events.jsonl:" + std::to_string(differ + 1) + ": input point " + std::to_string(differ)),
            std::string::npos)
      << r.out;
  // The case that was exit 3: the L-shape's first 4 input points, then splits that give the ids
  // 4 and 5 to points of the L-shape's segment 2-3 and a circumcenter in the disc of its 3-4.
  std::ofstream log(dir_ / "four.jsonl", std::ios::binary);
  for (std::size_t k = 0; k < 4; ++k) log << own[k] << '\n';
  log << R"({"step":4,"kind":"midpoint","id":4,"x":1.5,"y":1,"input_segment":2,"subsegment":[2,3],"radius":0.5,"cause":"encroached","encroached_by":0,"nearest":3,"nearest_distance":0.5})"
      << '\n'
      << R"({"step":5,"kind":"midpoint","id":5,"x":1.25,"y":1,"input_segment":2,"subsegment":[4,3],"radius":0.25,"cause":"encroached","encroached_by":0,"nearest":3,"nearest_distance":0.25})"
      << '\n'
      << R"({"step":6,"kind":"circumcenter","id":6,"x":1.5,"y":1,"triangle":[0,1,2],"circumradius":1,"short_edge":[0,1],"min_angle_deg":10,"encroached":[],"nearest":4,"nearest_distance":0})"
      << '\n';
  log.close();
  r = sh(verify_l + q(dir_ / "four.jsonl"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("four.jsonl:5: the log has 4 input point(s) and the input 8"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("internal error"), std::string::npos) << r.out;
  // The run's own log still verifies.
  r = sh(verify_l + q(dir_ / "l-shape" / "events.jsonl"));
  EXPECT_EQ(r.status, 0) << r.out;
}

// Requirement 3: a tampered reproducer is exit 2 naming the reproducer's file and line (it was raw
// nlohmann text, or no error at all), and its embedded input is validated as an input file.
// The reproducer is written by hand as make_reproducer writes one: a midpoint p at 2^-12 of the
// unit square's bottom side, where lfs(p) is about 1, against 2.5 times the half-length 2^-12.
TEST_F(Reliability, ATamperedReproducerIsExitTwoWithItsLineAndItsInputIsValidated) {
  const std::string good = R"({
  "schema": "drlab.reproducer/1",
  "check": "lemma-5.4.3",
  "violation": {
    "form": "lfs",
    "step": 28,
    "p": [0.000244140625, 0],
    "rhs": {"a": [0, 0], "b": [0.00048828125, 0], "half": true},
    "constant": 2.5
  },
  "input": {
    "points": [
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
      [0.25, 0.75]
    ],
    "segments": [[0, 1], [1, 2], [2, 3], [3, 0]]
  }
}
)";
  const auto line_of = [](const std::string& text, std::size_t at) {
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  };
  const auto verify_reproducer = [&](const std::string& text) {
    return sh(drlab() + " verify --reproducer " + q(write("r.json", text)));
  };
  // Untampered: the re-check confirms the violation (exit 1).
  Result r = verify_reproducer(good);
  ASSERT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("violated, exactly"), std::string::npos) << r.out;
  struct Tamper {
    std::string from, to;
    std::string field;  // what the message names
    std::string at;     // the line named is the one holding this text in the tampered file (rfind)
  };
  const std::vector<Tamper> tampers = {
      {"\"constant\": 2.5", "\"constant\": \"2.5\"", "/violation/constant: a string", "\"constant\""},
      {"\"half\": true", "\"half\": 1", "/violation/rhs/half", "\"half\""},
      {"\"step\": 28,\n", "", "/violation/step: missing", "\"violation\""},
      {"\"p\": [0.000244140625, 0]", "\"p\": [0.000244140625]", "/violation/p", "\"p\""},
      {"\"constant\": 2.5", "\"constant\": 1e400", "outside the range of a double", "1e400"},
      {"[[0, 1], [1, 2]", "[[0, 7], [1, 2]", "/input/segments/0/1", "\"segments\""},
      // An embedded input with a duplicate point (at the line of the second copy) ...
      {"[0.25, 0.75]\n", "[0.25, 0.75],\n      [0.25, 0.75]\n", "same coordinates", "[0.25, 0.75]"},
      // ... with crossing segments (the line of one of them) ...
      {"[3, 0]]", "[3, 0], [0, 2], [1, 3]]", "crosses", "\"segments\""},
      // ... and with no region bounded by segments.
      {"[[0, 1], [1, 2], [2, 3], [3, 0]]", "[[0, 1], [1, 2]]", "the domain is empty", "[0, 0],"},
  };
  for (const Tamper& t : tampers) {
    std::string text = good;
    const auto at = text.find(t.from);
    ASSERT_NE(at, std::string::npos) << t.from;
    text.replace(at, t.from.size(), t.to);
    r = verify_reproducer(text);
    EXPECT_EQ(r.status, 2) << t.to << ": " << r.out;
    const std::string where = "r.json:" + std::to_string(line_of(text, text.rfind(t.at))) + ": ";
    EXPECT_NE(r.out.find(where), std::string::npos) << t.to << ": wanted " << where << " in " << r.out;
    EXPECT_NE(r.out.find(t.field), std::string::npos) << t.to << ": " << r.out;
    EXPECT_EQ(r.out.find("json.exception"), std::string::npos) << r.out;
  }
  // Not an object at all, and not JSON.
  for (const std::string& text : {std::string("[1, 2]\n"), good.substr(0, good.size() / 2)}) {
    r = verify_reproducer(text);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("r.json:"), std::string::npos) << r.out;
  }
}

// Requirement 6: verify refuses an input whose hole seed removes the whole domain as mesh does,
// naming the seed's line (verify named none).
TEST_F(Reliability, VerifyNamesTheLineOfAHoleSeedThatEmptiesTheDomainAsMeshDoes) {
  const std::string text =
      "# a square whose hole seed removes it all\n4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n"
      "4 4 1\n1\n1 0.5 0.5\n";
  const fs::path in = write("all-hole.poly", text);
  const std::string seed_line = std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find("1 0.5 0.5")), '\n'));
  const Result mesh = sh(drlab() + " mesh " + q(in) + " --engine cdt --out " + q(dir_ / "m"));
  EXPECT_EQ(mesh.status, 2) << mesh.out;
  EXPECT_NE(mesh.out.find("all-hole.poly:" + seed_line + ": the domain is empty"), std::string::npos) << mesh.out;
  // Any mesh will do: the input is refused before it is read.
  const fs::path square = write("square.poly", "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  ASSERT_EQ(sh(drlab() + " mesh " + q(square) + " --engine cdt --quiet --out " + q(dir_ / "sq")).status, 0);
  const Result verify = sh(drlab() + " verify " + q(in) + " " + q(dir_ / "sq" / "mesh"));
  EXPECT_EQ(verify.status, 2) << verify.out;
  EXPECT_NE(verify.out.find("all-hole.poly:" + seed_line + ": the domain is empty"), std::string::npos) << verify.out;
}

// Requirement 3: a FIFO as an input is refused at once, whatever the command (it blocked mesh
// --time-limit 2, info, lfs and verify --events forever). The commands run under `timeout` so
// that a regression fails the test instead of hanging it.
TEST_F(Reliability, AFifoAsAnInputIsRefusedNotWaitedOn) {
  const fs::path fifo = dir_ / "in.poly";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  for (const std::string& cmd : {"mesh " + q(fifo) + " --time-limit 2 --out " + q(dir_ / "m"), "info " + q(fifo),
                                 "lfs " + q(fifo)}) {
    const Result r = sh("timeout 60 " + drlab() + " " + cmd);
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find("FIFO"), std::string::npos) << cmd << ": " << r.out;
  }
  const fs::path in = fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly";
  const Result r = sh("timeout 60 " + drlab() + " replay " + q(in) + " " + q(fifo) + " --out " + q(dir_ / "re"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("FIFO"), std::string::npos) << r.out;
}

// Requirement 3: every path drlab verify reads is refused at once when it is a FIFO: --run (read
// by a plain ifstream, it blocked), the run.json found beside MESH, --events, --augmented,
// --reproducer, INPUT and MESH's files -- and, for every command that reads a .poly, the .node
// beside a .poly whose vertex section is empty (it blocked info, mesh, lfs and verify alike).
TEST_F(Reliability, EveryPathVerifyReadsRefusesAFifo) {
  const fs::path in = fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly";
  ASSERT_EQ(sh(drlab() + " mesh " + q(in) + " --engine ruppert --events --quiet --out " + q(dir_ / "run")).status, 0);
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string run = q(dir_ / "run" / "domain.poly") + " " + q(dir_ / "run" / "mesh");
  // MESH in a directory whose run.json is a FIFO.
  fs::create_directories(dir_ / "beside");
  for (const char* f : {"mesh.node", "mesh.ele", "mesh.poly"}) fs::copy_file(dir_ / "run" / f, dir_ / "beside" / f);
  ASSERT_EQ(::mkfifo((dir_ / "beside" / "run.json").c_str(), 0644), 0);
  // MESH whose .poly is a FIFO.
  fs::create_directories(dir_ / "fifo-poly");
  for (const char* f : {"mesh.node", "mesh.ele"}) fs::copy_file(dir_ / "run" / f, dir_ / "fifo-poly" / f);
  ASSERT_EQ(::mkfifo((dir_ / "fifo-poly" / "mesh.poly").c_str(), 0644), 0);
  // A .poly with an empty vertex section whose .node is a FIFO.
  const fs::path empty_vertices = write("e.poly", "0 2 0 0\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  ASSERT_EQ(::mkfifo((dir_ / "e.node").c_str(), 0644), 0);
  const std::vector<std::string> commands = {
      "verify " + run + " --run " + q(fifo),
      "verify " + q(dir_ / "run" / "domain.poly") + " " + q(dir_ / "beside" / "mesh"),
      "verify " + run + " --events " + q(fifo),
      "verify " + run + " --augmented " + q(fifo),
      "verify --reproducer " + q(fifo),
      "verify " + q(fifo) + " " + q(dir_ / "run" / "mesh"),
      "verify " + q(dir_ / "run" / "domain.poly") + " " + q(dir_ / "fifo-poly" / "mesh"),
      "verify " + q(empty_vertices) + " " + q(dir_ / "run" / "mesh"),
      "info " + q(empty_vertices),
      "mesh " + q(empty_vertices) + " --time-limit 2 --out " + q(dir_ / "m"),
  };
  for (const std::string& cmd : commands) {
    const Result r = sh("timeout 60 " + drlab() + " " + cmd);
    EXPECT_EQ(r.status, 2) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find("FIFO"), std::string::npos) << cmd << ": " << r.out;
  }
}

// Requirement 5: drlab info has a budget. On a 10,000-spoke fan the assumption classes take
// minutes; under --time-limit 1 the command still prints its JSON, the part not computed saying so.
TEST_F(Reliability, InfoKeepsItsTimeLimitAndSaysWhatItDidNotCompute) {
  ASSERT_EQ(sh(drlab() + " generate fan --set n=10000 --out " + q(dir_ / "fan.poly")).status, 0);
  const Result r = sh(drlab() + " info " + q(dir_ / "fan.poly") + " --time-limit 1 --out " + q(dir_ / "info.json"));
  ASSERT_EQ(r.status, 0) << r.out.substr(0, 500);
  const json j = read_json(dir_ / "info.json");
  EXPECT_EQ(j.at("input"), (dir_ / "fan.poly").string());
  ASSERT_TRUE(j.at("assumptions").contains("not_computed")) << j.at("assumptions").dump().substr(0, 300);
  EXPECT_NE(j.at("assumptions").at("not_computed").get<std::string>().find("time limit of 1 s"), std::string::npos);
}

// Requirement 5: lfs --integrals keeps --time-limit. The segment integrals of a 400-spoke fan run
// for minutes; under --time-limit 1 the command ends about then, the area integral with status
// time-budget, the segment integrals too (they keep the deadline themselves now), with the
// segments they did not reach counted -- never uncertified numbers.
TEST_F(Reliability, LfsIntegralsKeepTheTimeLimit) {
  ASSERT_EQ(sh(drlab() + " generate fan --set n=400 --out " + q(dir_ / "fan.poly")).status, 0);
  const auto t0 = std::chrono::steady_clock::now();
  const Result r =
      sh(drlab() + " lfs " + q(dir_ / "fan.poly") + " --integrals --time-limit 1 --out " + q(dir_ / "lfs.json"));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(r.status, 0) << r.out.substr(0, 500);
  EXPECT_LT(elapsed, 15.0);
  const json j = read_json(dir_ / "lfs.json").at("integrals");
  EXPECT_EQ(j.at("area").at("status"), "time-budget") << j.at("area").dump();
  const json& segs = j.at("segments");
  EXPECT_EQ(segs.at("total").at("status"), "time-budget") << segs.at("total").dump();
  EXPECT_TRUE(segs.at("total").at("upper").is_null()) << segs.at("total").dump();  // infinite: not all reached
  std::size_t unreached = 0;
  for (const json& s : segs.at("per_segment")) unreached += s.at("cells").get<int>() == 0 ? 1 : 0;
  EXPECT_GT(unreached, 0u);
  EXPECT_EQ(segs.at("not_reached").get<std::size_t>(), unreached);
}

}  // namespace
