// Issue 24, "A researcher's first hour", on the drlab executable: one run per output directory,
// interruptions (the tests send SIGINT and SIGTERM), the warning for a setting no theorem covers,
// Triangle's conventions for attributes and markers, the short `drlab info`, help texts, the
// nearest-option suggestion, and suite summaries whose rows have the same fields for every engine.
#include <gtest/gtest.h>

#include "tests/cli/cli_support.h"
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "engine/core/io.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using namespace drlab::cli_tests;  // tests/cli/cli_support.h

Result drlab(const std::string& args) { return sh(std::string(DRLAB_BINARY) + " " + args); }

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The files run.json names (its non-null `files` values) and run.json itself.
std::set<std::string> listed(const fs::path& dir) {
  std::set<std::string> names{"run.json"};
  const json run = read_json(dir / "run.json");
  for (const auto& [k, v] : run.at("files").items()) {
    if (v.is_string()) names.insert(v.get<std::string>());
  }
  return names;
}

// Starts drlab with `args` (stdout and stderr to `log`), returns its pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);  // a process group of its own, as a shell gives a job (kill(-pid) is a Ctrl-C)
    std::FILE* f = std::fopen(log.c_str(), "w");
    if (f != nullptr) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(DRLAB_BINARY));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(DRLAB_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits (polling, without a time assertion) until `ready` holds or the child has exited.
template <class F>
bool wait_until(pid_t pid, F ready) {
  for (int i = 0; i < 60000; ++i) {
    if (ready()) return true;
    int st = 0;
    if (waitpid(pid, &st, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

int exit_status(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

bool has_staging(const fs::path& dir) {
  if (!fs::exists(dir)) return false;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().starts_with(".drlab-staging-")) return true;
  }
  return false;
}

class FirstHour : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drlab_first_hour_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

 public:
  static std::string example(const std::string& name) {
    return (fs::path(DRLAB_SOURCE_DIR) / "examples" / name).string();
  }

 protected:
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // A unit square whose one attribute is x (a linear function: linear interpolation keeps it
  // exactly up to rounding), point markers 5, the bottom segment marked 7, the others 8.
  fs::path labelled_square() const {
    return write("labelled.poly",
                 "4 2 1 1\n1 0 0 0 5\n2 1 0 1 5\n3 1 1 1 5\n4 0 1 0 5\n"
                 "4 1\n1 1 2 7\n2 2 3 8\n3 3 4 8\n4 4 1 8\n0\n");
  }
  fs::path dir_;
};

// ---- 2. One run, one directory ---------------------------------------------------------

TEST_F(FirstHour, ASecondRunRemovesTheFirstRunsFilesItDoesNotWrite) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(drlab("mesh " + example("wedge-30.poly") + " --engine ruppert --vtu --events --quiet --out " + q(out)).status, 0);
  EXPECT_TRUE(fs::exists(out / "mesh.vtu"));
  EXPECT_TRUE(fs::exists(out / "events.jsonl"));
  EXPECT_EQ(entries(out), listed(out));
  const Result r = drlab("mesh " + example("wedge-30.poly") + " --engine cdt --quiet --out " + q(out));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(fs::exists(out / "mesh.vtu"));
  EXPECT_FALSE(fs::exists(out / "events.jsonl"));
  EXPECT_EQ(entries(out), listed(out));
  EXPECT_EQ(read_json(out / "run.json").at("engine"), "cdt");
}

TEST_F(FirstHour, ADirectoryHoldingOtherFilesIsRefusedAndLeftAsItWas) {
  const fs::path out = dir_ / "mine";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "my notes\n";
  const Result r = drlab("mesh " + example("wedge-30.poly") + " --engine cdt --out " + q(out));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("notes.txt"), std::string::npos) << r.out;
  EXPECT_EQ(entries(out), std::set<std::string>{"notes.txt"});
}

// ---- 3. Interruptions --------------------------------------------------------------------

// A run that only a signal ends: an area bound of 1e-10 on the L-shape asks for about 10^10
// triangles, and neither the Steiner budget nor the time limit comes first.
// `group`: the signal goes to the whole process group, as a terminal's Ctrl-C does (the cgal
// peer's child process then gets it twice: from the terminal and forwarded by drlab).
void interrupt_mesh(const fs::path& dir, const std::string& engine, int sig, bool group = false) {
  const fs::path out = dir / "run";
  // cgal's size bound is on edges: 1e-5 on the L-shape's side of 2 asks for about 10^11 triangles.
  const std::vector<std::string> size =
      engine == "cgal" ? std::vector<std::string>{"--max-edge", "1e-5"} : std::vector<std::string>{"--max-area", "1e-10"};
  const pid_t pid = spawn({"mesh", FirstHour::example("l-shape.poly"), "--engine", engine, "--min-angle", "20",
                           size[0], size[1], "--max-steiner", "4e9", "--time-limit", "3600", "--out", out.string()},
                          dir / "log.txt");
  ASSERT_GT(pid, 0);
  // The staging directory exists from just before the engine starts (the handlers are in place).
  ASSERT_TRUE(wait_until(pid, [&] { return has_staging(out); })) << slurp(dir / "log.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(group ? -pid : pid, sig);
  EXPECT_EQ(exit_status(pid), 130) << slurp(dir / "log.txt");
  ASSERT_TRUE(fs::exists(out / "run.json")) << slurp(dir / "log.txt");
  const json run = read_json(out / "run.json");
  EXPECT_EQ(run.at("status"), "interrupted");
  EXPECT_FALSE(has_staging(out));
  EXPECT_EQ(entries(out), listed(out));
  // The mesh so far: more vertices than the input's, all of it readable.
  const drlab::TriMesh mesh = drlab::read_mesh((out / "mesh").string());
  EXPECT_GT(mesh.points.size(), run.at("counts").at("input_points").get<std::size_t>());
  EXPECT_EQ(mesh.points.size(), run.at("counts").at("output_vertices").get<std::size_t>());
}

TEST_F(FirstHour, SigintStopsARefinementRunWithTheMeshSoFar) { interrupt_mesh(dir_, "ruppert", SIGINT); }
TEST_F(FirstHour, SigtermStopsARefinementRunWithTheMeshSoFar) { interrupt_mesh(dir_, "adaptive-shells", SIGTERM); }
TEST_F(FirstHour, SigtermStopsTheCgalPeerWithTheMeshSoFar) { interrupt_mesh(dir_, "cgal", SIGTERM); }
TEST_F(FirstHour, ACtrlCToTheGroupStopsTheCgalPeerWithTheMeshSoFar) { interrupt_mesh(dir_, "cgal", SIGINT, true); }

TEST_F(FirstHour, AnInterruptedSuiteExits130AndResumes) {
  const fs::path cfg = write("long.json", R"({
  "schema": "drlab.suite-config/1",
  "name": "long",
  "studies": [{
    "name": "forever",
    "inputs": [{"file": ")" + example("l-shape.poly") + R"("}],
    "engines": ["ruppert"],
    "options": {"min_angle": 20, "max_area": 1e-10, "max_steiner": 4000000000, "time_limit": 3600},
    "checks": {"verify": false}
  }]
})");
  const fs::path out = dir_ / "suite";
  const pid_t pid = spawn({"suite", cfg.string(), "--out", out.string(), "--jobs", "1"}, dir_ / "log.txt");
  ASSERT_GT(pid, 0);
  const auto started = [&] {
    if (!fs::exists(out / "cases")) return false;
    for (const auto& c : fs::directory_iterator(out / "cases")) {
      if (fs::exists(c.path() / "mesh")) return true;
    }
    return false;
  };
  ASSERT_TRUE(wait_until(pid, started)) << slurp(dir_ / "log.txt");
  kill(pid, SIGINT);
  EXPECT_EQ(exit_status(pid), 130);
  const std::string log = slurp(dir_ / "log.txt");
  EXPECT_NE(log.find("interrupted; rerun the same command to resume"), std::string::npos) << log;
  EXPECT_EQ(log.find("internal error"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// ---- 4. A setting no theorem covers -------------------------------------------------------

TEST_F(FirstHour, KappaBeyondTheEnginesTheoremWarnsOnceAndStrictRefuses) {
  // wedge-30: theta* = 30 deg < 60 deg, so Ruppert's theorem does not apply at any kappa.
  const fs::path out = dir_ / "run";
  const Result r = drlab("mesh " + example("wedge-30.poly") + " --engine ruppert --min-angle 20 --out " + q(out));
  ASSERT_EQ(r.status, 0) << r.out;
  const json run = read_json(out / "run.json");
  ASSERT_EQ(run.at("warnings").size(), 1u);
  const std::string w = run.at("warnings")[0].get<std::string>();
  EXPECT_NE(w.find("adaptive-shells"), std::string::npos) << w;
  EXPECT_NE(w.find("ruppert guarantee"), std::string::npos) << w;
  EXPECT_NE(r.out.find("warning:"), std::string::npos) << r.out;
  // --strict: exit 2 and nothing written.
  const fs::path strict = dir_ / "strict";
  const Result s = drlab("mesh " + example("wedge-30.poly") + " --engine ruppert --min-angle 20 --strict --out " + q(strict));
  EXPECT_EQ(s.status, 2) << s.out;
  EXPECT_FALSE(fs::exists(strict / "run.json"));
  // The engine that has a theorem there: no warning, --strict runs.
  const Result a = drlab("mesh " + example("wedge-30.poly") + " --engine adaptive-shells --min-angle 25 --strict --out " +
                         q(dir_ / "adaptive"));
  ASSERT_EQ(a.status, 0) << a.out;
  EXPECT_TRUE(read_json(dir_ / "adaptive" / "run.json").at("warnings").empty());
  EXPECT_EQ(a.out.find("warning"), std::string::npos) << a.out;
  // Above every theorem (kappa-hat > 26.45): adaptive-shells warns too.
  const Result b = drlab("mesh " + example("l-shape.poly") + " --engine adaptive-shells --min-angle 40 --strict --out " +
                         q(dir_ / "forty"));
  EXPECT_EQ(b.status, 2) << b.out;
}

// ---- 6. Triangle's conventions --------------------------------------------------------------

void expect_labels(const fs::path& out) {
  const drlab::TriMesh m = drlab::read_mesh((out / "mesh").string());
  ASSERT_EQ(m.attributes_per_point, 1);
  ASSERT_EQ(m.point_markers.size(), m.points.size());
  std::size_t on_bottom = 0, interior = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const drlab::Point2 p = m.points[i];
    EXPECT_NEAR(m.point_attributes[i], p.x, 1e-9) << i;  // x, interpolated linearly
    const bool corner = (p.x == 0 || p.x == 1) && (p.y == 0 || p.y == 1);
    if (corner) {
      EXPECT_EQ(m.point_markers[i], 5) << i;
    } else if (p.y == 0) {
      EXPECT_EQ(m.point_markers[i], 7) << i;  // split from the bottom segment
      ++on_bottom;
    } else if (p.x == 0 || p.x == 1 || p.y == 1) {
      EXPECT_EQ(m.point_markers[i], 8) << i;
    } else {
      EXPECT_EQ(m.point_markers[i], 0) << i;
      ++interior;
    }
  }
  EXPECT_GT(on_bottom, 0u);
  EXPECT_GT(interior, 0u);
  ASSERT_TRUE(m.has_segment_markers);
  for (const auto& s : m.segments) {
    const bool bottom = m.points[s.a].y == 0 && m.points[s.b].y == 0;
    EXPECT_EQ(s.marker, bottom ? 7 : 8);
  }
}

TEST_F(FirstHour, AttributesAndMarkersFlowThroughToTheMesh) {
  const fs::path in = labelled_square();
  for (const char* engine : {"ruppert", "adaptive-shells", "miller", "cgal"}) {
    SCOPED_TRACE(engine);
    const fs::path out = dir_ / engine;
    // cgal takes a size bound on edges, and has no event log.
    const std::string size = std::string(engine) == "cgal" ? " --max-edge 0.1" : " --max-area 0.01 --events";
    const Result r = drlab("mesh " + q(in) + " --engine " + std::string(engine) + size + " --quiet --out " + q(out));
    ASSERT_EQ(r.status, 0) << r.out;
    expect_labels(out);
  }
  // drlab replay writes the same labels, byte for byte.
  const fs::path replayed = dir_ / "replayed";
  ASSERT_EQ(drlab("replay " + q(in) + " " + q(dir_ / "ruppert" / "events.jsonl") +
                  " --out " + q(replayed)).status, 0);
  EXPECT_EQ(slurp(replayed / "mesh.node"), slurp(dir_ / "ruppert" / "mesh.node"));
}

TEST_F(FirstHour, AnInputWithoutLabelsGetsAMeshWithoutLabels) {
  const fs::path out = dir_ / "run";
  ASSERT_EQ(drlab("mesh " + example("l-shape.poly") + " --engine ruppert --quiet --out " + q(out)).status, 0);
  const drlab::TriMesh m = drlab::read_mesh((out / "mesh").string());
  EXPECT_EQ(m.attributes_per_point, 0);
  EXPECT_TRUE(m.point_markers.empty());
}

TEST_F(FirstHour, NegativeZeroIsWrittenAsZero) {
  const fs::path in = write("negzero.poly", "4 2 0 0\n1 -0 -0\n2 1 -0\n3 1 1\n4 -0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  const fs::path out = dir_ / "run";
  ASSERT_EQ(drlab("mesh " + q(in) + " --engine ruppert --max-area 0.1 --quiet --out " + q(out)).status, 0);
  const std::regex negzero(R"((^|\s)-0(\s|$))");
  for (const char* f : {"mesh.node", "mesh.poly", "domain.poly"}) {
    EXPECT_FALSE(std::regex_search(slurp(out / f), negzero)) << f;
  }
}

TEST_F(FirstHour, InfoPrintsAShortSummaryAndTheJsonOnRequest) {
  const Result r = drlab("info " + example("wedge-30.poly"));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::size_t lines = static_cast<std::size_t>(std::count(r.out.begin(), r.out.end(), '\n'));
  EXPECT_LE(lines, 15u) << r.out;
  const Result j = drlab("info --json " + example("wedge-30.poly"));
  ASSERT_EQ(j.status, 0) << j.out;
  const json info = json::parse(j.out);
  // The first line gives the counts; the summary names theta* and every failing assumption.
  const std::string first = r.out.substr(0, r.out.find('\n'));
  EXPECT_NE(first.find(std::to_string(info.at("points").get<int>()) + " points"), std::string::npos) << first;
  EXPECT_NE(first.find(std::to_string(info.at("segments").get<int>()) + " segments"), std::string::npos) << first;
  EXPECT_NE(r.out.find("theta*"), std::string::npos);
  for (const json& a : info.at("assumptions").at("assumptions")) {
    if (!a.at("holds").get<bool>()) {
      EXPECT_NE(r.out.find("fails: " + a.at("name").get<std::string>()), std::string::npos) << r.out;
    }
  }
  // --out writes the JSON and still prints the summary.
  const Result o = drlab("info " + example("wedge-30.poly") + " --out " + q(dir_ / "info.json"));
  ASSERT_EQ(o.status, 0);
  EXPECT_EQ(read_json(dir_ / "info.json").at("points"), info.at("points"));
}

// Every subcommand's help ends with its exit statuses, and its ranges are written "[lo, hi]"
// (CLI11's own "[lo - hi]" nowhere; verify's --threads is cli/cmd_verify.cpp's, left to it).
TEST_F(FirstHour, HelpEndsWithExitStatusesAndWritesRangesOneWay) {
  for (const char* sub : {"info", "mesh", "generate", "replay", "engines", "lfs", "constants", "suite", "verify"}) {
    SCOPED_TRACE(sub);
    const Result r = drlab(std::string(sub) + " --help");
    ASSERT_EQ(r.status, 0) << r.out;
    std::string text = r.out;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    const std::size_t para = text.rfind("\n\n");
    const std::string last = para == std::string::npos ? text : text.substr(para);
    EXPECT_NE(last.find("Exit status"), std::string::npos) << last;
    EXPECT_FALSE(std::regex_search(r.out, std::regex(R"(\[[-0-9.e+]+ - [-0-9.e+]+\])"))) << r.out;
  }
}

TEST_F(FirstHour, AMisspelledOptionGetsTheNearestOne) {
  const Result r = drlab("mesh " + example("wedge-30.poly") + " --min-angel 20 --out " + q(dir_ / "run"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("did you mean --min-angle?"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "run" / "run.json"));
  const Result v = drlab("mesh " + example("wedge-30.poly") + " --engin ruppert --out " + q(dir_ / "run"));
  EXPECT_NE(v.out.find("did you mean --engine?"), std::string::npos) << v.out;
}

// The default engine (cdt) refines nothing; a run that relies on it says so, one that names
// an engine does not.
TEST_F(FirstHour, TheDefaultEngineSaysItRefinesNothing) {
  const Result d = drlab("mesh " + example("l-shape.poly") + " --out " + q(dir_ / "d"));
  ASSERT_EQ(d.status, 0) << d.out;
  EXPECT_NE(d.out.find("adds no point"), std::string::npos) << d.out;
  const Result e = drlab("mesh " + example("l-shape.poly") + " --engine cdt --out " + q(dir_ / "e"));
  ASSERT_EQ(e.status, 0) << e.out;
  EXPECT_EQ(e.out.find("adds no point"), std::string::npos) << e.out;
}

// ---- 5. Suite results ready to plot --------------------------------------------------------

TEST_F(FirstHour, SummaryRowsHaveTheSameFieldsForEveryEngineAndACsvBeside) {
  const fs::path cfg = write("mine.json", R"({
  "schema": "drlab.suite-config/1",
  "name": "mine",
  "studies": [{
    "name": "engines",
    "inputs": [{"file": ")" + example("l-shape.poly") + R"("}],
    "engines": ["ruppert", "adaptive-shells", "cgal", "cdt"],
    "options": {"min_angle": [15, 20], "max_steiner": 5000, "time_limit": 20},
    "checks": {"theorems": ["output"]}
  }, {
    "name": "other",
    "inputs": [{"file": ")" + example("wedge-30.poly") + R"("}],
    "engines": ["ruppert"],
    "options": {"min_angle": 10},
    "checks": {"verify": false}
  }]
})");
  const fs::path out = dir_ / "suite";
  const Result r = drlab("suite " + q(cfg) + " --out " + q(out) + " --jobs 2 --quiet --study engines");
  ASSERT_EQ(r.status, 0) << r.out;
  const json s = read_json(out / "summary.json");
  ASSERT_EQ(s.at("cases").size(), 8u);  // the study asked for, 4 engines x 2 kappa
  std::set<std::string> first_keys;
  for (const json& row : s.at("cases")) {
    SCOPED_TRACE(row.at("engine").get<std::string>());
    EXPECT_EQ(row.at("study"), "engines");
    std::set<std::string> keys, kinds;
    for (const auto& [k, v] : row.items()) keys.insert(k);
    if (first_keys.empty()) first_keys = keys;
    EXPECT_EQ(keys, first_keys);
    ASSERT_TRUE(row.at("angles_deg").at("min").is_number()) << row.dump();
    ASSERT_TRUE(row.at("angles_deg").at("max").is_number()) << row.dump();
    const json& k = row.at("counts_by_kind");
    for (const auto& [n, v] : k.items()) kinds.insert(n);
    EXPECT_EQ(kinds, (std::set<std::string>{"input", "augment", "presplit", "midpoint", "segment-offcenter",
                                             "circumcenter", "steiner"}));
    EXPECT_EQ(k.at("input").get<std::uint64_t>() + k.at("steiner").get<std::uint64_t>(),
              row.at("vertices").get<std::uint64_t>());
  }
  // summary.csv: a header and one line per case, the same columns for every row.
  std::istringstream csv(slurp(out / "summary.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find("angles_deg.min"), std::string::npos) << header;
  EXPECT_NE(header.find("options.min_angle"), std::string::npos) << header;
  std::size_t rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 8u);
  // An unknown study: exit 2, naming the configuration's studies.
  const Result u = drlab("suite " + q(cfg) + " --out " + q(dir_ / "u") + " --study nosuch");
  EXPECT_EQ(u.status, 2) << u.out;
  EXPECT_NE(u.out.find("other"), std::string::npos) << u.out;
}

}  // namespace
