// README, "The contract", checked on the drlab executable: exit statuses, option ranges,
// budgets that cover every phase, input limits, the event log's size budget, the cgal peer
// run as a black box (its crashes become `peer-failed`), unusable outputs. Each test is
// named after what it shows; the crash inputs are the ones that took drlab down before.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;      // exit status; -1 when ended by a signal
  int signal = 0;       // the signal that ended drlab, if any
  std::string out;      // stdout (and stderr unless split)
  double seconds = 0;   // wall time
};

// Runs `drlab ARGS` through the shell; `redirect` is appended (default: stderr into stdout).
Result run(const std::string& args, const std::string& redirect = "2>&1", const std::string& prefix = "") {
  const std::string cmd = prefix + std::string(DRLAB_BINARY) + " " + args + " " + redirect;
  Result r;
  const auto t0 = std::chrono::steady_clock::now();
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) r.out += buf.data();
  const int raw = pclose(pipe);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(raw)) {
    r.status = WEXITSTATUS(raw);
    // The shell reports a child killed by signal s as 128 + s.
    if (r.status > 128) r.signal = r.status - 128;
  }
  return r;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Single-quoted for the shell; built by appending (GCC 12 warns falsely, -Wrestrict, on "'" + s).
std::string q(const fs::path& p) {
  std::string s(1, '\'');
  s.append(p.string()).append(1, '\'');
  return s;
}

class Contract : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drlab_contract_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::all, ec);
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string example(const std::string& name) const {
    return (fs::path(DRLAB_SOURCE_DIR) / "examples" / name).string();
  }
  // Every entry of `d`, recursively (hidden temporaries and staging directories included).
  static std::vector<std::string> entries(const fs::path& d) {
    std::vector<std::string> names;
    if (!fs::exists(d)) return names;
    for (const auto& e : fs::recursive_directory_iterator(d)) names.push_back(fs::relative(e.path(), d).string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

// A triangle "(x0,y0) (x1,y1) (x2,y2)" as a .poly with its three segments.
std::string triangle_poly(const std::string& a, const std::string& b, const std::string& c) {
  return "3 2 0 0\n1 " + a + "\n2 " + b + "\n3 " + c + "\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
}

std::string square_poly(double side) {
  std::ostringstream s;
  s.precision(17);
  s << "4 2 0 0\n1 0 0\n2 " << side << " 0\n3 " << side << " " << side << "\n4 0 " << side
    << "\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n";
  return s.str();
}

// ---------------------------------------------------------------------------------------
// 3. Options are validated
// ---------------------------------------------------------------------------------------

TEST_F(Contract, EveryOutOfRangeOptionIsExitTwoNamingTheOptionAndItsRange) {
  const std::string in = example("square-with-hole.poly");
  struct Case {
    std::string args, option, range;
  };
  const std::string mesh = "mesh " + in + " --engine ruppert --out " + q(dir_ / "m") + " ";
  const std::vector<Case> cases = {
      {mesh + "--min-angle nan", "--min-angle", "[0, 60]"},
      {mesh + "--min-angle inf", "--min-angle", "[0, 60]"},
      {mesh + "--min-angle -5", "--min-angle", "[0, 60]"},
      {mesh + "--min-angle 180", "--min-angle", "[0, 60]"},
      {mesh + "--max-area nan", "--max-area", "[0, 1.7976931348623157e+308]"},
      {mesh + "--max-area -1", "--max-area", "[0, "},
      {mesh + "--max-edge nan", "--max-edge", "[0, "},
      {mesh + "--max-edge -1", "--max-edge", "[0, "},
      {mesh + "--h nan", "--h", "[0, "},
      {mesh + "--time-limit -1", "--time-limit", "[0, 604800]"},
      {mesh + "--time-limit nan", "--time-limit", "[0, 604800]"},
      {mesh + "--time-limit inf", "--time-limit", "[0, 604800]"},
      {mesh + "--time-limit 1e300", "--time-limit", "[0, 604800]"},
      {mesh + "--max-steiner -1", "--max-steiner", "[0, 4000000000]"},
      {mesh + "--max-steiner 18446744073709551616", "--max-steiner", "[0, 4000000000]"},
      {mesh + "--max-steiner 2.5", "--max-steiner", "[0, 4000000000]"},
      {mesh + "--max-events-bytes -1", "--max-events-bytes", "[0, 1099511627776]"},
      {mesh + "--seed -1", "--seed", "[0, 18446744073709551615]"},
      {"verify " + in + " " + q(dir_ / "x") + " --out " + q(dir_ / "v.json") + " --min-angle 181", "--min-angle",
       "[0, 180]"},
      {"verify " + in + " " + q(dir_ / "x") + " --out " + q(dir_ / "v.json") + " --max-angle nan", "--max-angle",
       "[0, 180]"},
      {"verify " + in + " " + q(dir_ / "x") + " --out " + q(dir_ / "v.json") + " --segment-tol -1", "--segment-tol",
       "[0, 1]"},
      {"generate corpus --count -1 --out " + q(dir_ / "c"), "--count", "[0, 1000000]"},
      {"generate fan --seed 1e3 --out " + q(dir_ / "f.poly"), "--seed", "[0, 18446744073709551615]"},
      {"constants --theta-star 30 --kappa 200", "--kappa", "[0, 60]"},
      {"constants --theta-star 30 --kappa nan", "--kappa", "[0, 60]"},
      {"constants --theta-star inf --kappa 20", "--theta-star", "[0, 180]"},
      {"constants --theta-star -1 --kappa 20", "--theta-star", "[0, 180]"},
      {"constants --theta-star 30 --kappa 20 --gamma -1", "--gamma", "[0, 1e+06]"},
      {"constants --theta-star 30 --kappa 20 --degree 65", "--degree", "[0, 64]"},
      {"constants --theta-star 30 --kappa 20 --degree 2.5", "--degree", "[0, 64]"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.option), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.range), std::string::npos) << c.args << "\n" << r.out;
  }
  EXPECT_TRUE(entries(dir_).empty()) << "an option error wrote something";
}

TEST_F(Contract, MaxSteinerTakesAnIntegerWrittenAsANumber) {
  const Result r = run("mesh " + example("square-with-hole.poly") + " --engine ruppert --max-steiner 1e9 --quiet --out " +
                       q(dir_ / "m"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(read_json(dir_ / "m" / "run.json").at("parameters").at("max_steiner"), 1000000000u);
}

TEST_F(Contract, HelpStatesTheRangeOfEveryNumericOption) {
  const Result mesh = run("mesh --help");
  for (const char* text : {"FLOAT in [0, 60]", "FLOAT in [0, 604800]", "INT in [0, 4000000000]",
                           "INT in [0, 1099511627776]", "INT in [0, 2^64-1]"}) {
    EXPECT_NE(mesh.out.find(text), std::string::npos) << text << "\n" << mesh.out;
  }
  EXPECT_NE(run("verify --help").out.find("FLOAT in [0, 180]"), std::string::npos);
  EXPECT_NE(run("generate --help").out.find("INT in [0, 1000000]"), std::string::npos);
  const Result constants = run("constants --help");
  for (const char* text : {"FLOAT in [0, 180]", "FLOAT in [0, 60]", "INT in [0, 64]", "FLOAT in [0, 1e+06]"}) {
    EXPECT_NE(constants.out.find(text), std::string::npos) << text << "\n" << constants.out;
  }
}

// ---------------------------------------------------------------------------------------
// 2. Every run is bounded
// ---------------------------------------------------------------------------------------

TEST_F(Contract, InfoOnDevZeroEndsFastNamingTheLineLimit) {
  const Result r = run("info /dev/zero");
  EXPECT_EQ(r.status, 2) << r.out.substr(0, 500);
  EXPECT_NE(r.out.find("/dev/zero:1: line 1 is longer than 1048576 bytes, the input line limit"), std::string::npos)
      << r.out.substr(0, 500);
  EXPECT_LT(r.seconds, 3.0);
}

// A fan of 10^4 spokes takes seconds to validate (its segments' boxes overlap pairwise near
// the centre): --time-limit 2 covers that too, and the run ends budget-exhausted in the
// validate phase with only run.json written.
TEST_F(Contract, TimeLimitCoversValidationOfATenThousandSpokeFan) {
  const fs::path fan = dir_ / "fan.poly";
  ASSERT_EQ(run("generate fan --set n=10000 --out " + q(fan)).status, 0);
  const Result r = run("mesh " + q(fan) + " --engine ruppert --time-limit 2 --quiet --out " + q(dir_ / "m"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_LT(r.seconds, 2.0 + 1.0) << "the budget of 2 s was overrun";
  const auto j = read_json(dir_ / "m" / "run.json");
  EXPECT_EQ(j.at("status"), "budget-exhausted");
  EXPECT_EQ(j.at("engine_report").at("phase"), "validate");
  EXPECT_TRUE(j.at("files").at("node").is_null());
  EXPECT_EQ(entries(dir_ / "m"), std::vector<std::string>{"run.json"});
}

TEST_F(Contract, EventLogBudgetCutsAfterAWholeEventAndEndsWithAMarker) {
  const fs::path pp = dir_ / "pp.poly";
  ASSERT_EQ(run("generate ping-pong --out " + q(pp)).status, 0);
  const std::string base = "mesh " + q(pp) + " --engine ruppert --events --quiet ";
  ASSERT_EQ(run(base + "--out " + q(dir_ / "full")).status, 0);
  const Result r = run(base + "--max-events-bytes 5000 --out " + q(dir_ / "cut"));
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream full(dir_ / "full" / "events.jsonl"), cut(dir_ / "cut" / "events.jsonl");
  std::string a, b, last;
  std::size_t bytes = 0, lines = 0;
  std::vector<std::string> cut_lines;
  while (std::getline(cut, b)) cut_lines.push_back(b);
  ASSERT_GE(cut_lines.size(), 2u);
  last = cut_lines.back();
  cut_lines.pop_back();
  for (const std::string& line : cut_lines) {  // a prefix of the whole log, line for line
    ASSERT_TRUE(std::getline(full, a));
    EXPECT_EQ(line, a);
    bytes += line.size() + 1;
    ++lines;
  }
  EXPECT_LE(bytes, 5000u);
  const auto marker = nlohmann::json::parse(last);
  EXPECT_EQ(marker.at("truncated"), true);
  EXPECT_EQ(marker.at("events_written"), lines);
  const auto run_json = read_json(dir_ / "cut" / "run.json");
  EXPECT_EQ(run_json.at("events_log").at("truncated"), true);
  EXPECT_EQ(run_json.at("status"), read_json(dir_ / "full" / "run.json").at("status"));
  EXPECT_EQ(read_json(dir_ / "full" / "run.json").at("events_log").at("truncated"), false);
  // A cut log cannot rebuild the mesh: replay says so (exit 2).
  const Result replay = run("replay " + q(pp) + " " + q(dir_ / "cut" / "events.jsonl") + " --out " + q(dir_ / "r"));
  EXPECT_EQ(replay.status, 2) << replay.out;
  EXPECT_NE(replay.out.find("truncated log"), std::string::npos) << replay.out;
}

// ---------------------------------------------------------------------------------------
// 1. The cgal peer never takes drlab down
// ---------------------------------------------------------------------------------------

struct PeerCase {
  std::string name, poly, options;
};

// Each of these crashed CGAL's mesher inside drlab's process (SIGSEGV, SIGFPE) or ignored the
// time limit; now each ends with exit 0 and a status in run.json within the budget (2 s)
// plus the peer's grace (1 s) and a little for starting and writing.
TEST_F(Contract, CgalPeerCrashInputsEndWithACleanStatusWithinTheBudget) {
  const std::vector<PeerCase> cases = {
      {"diagonal-and-a-point-one-ulp-off",
       "5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.5 0.50000000000000011\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 1 3\n0\n", ""},
      {"sliver-triangle", triangle_poly("0 0", "1 0", "0.5 1e-12"), ""},
      {"near-1e200", triangle_poly("1e200 1e200", "1.0000000000000002e200 1e200", "1e200 1.0000000000000002e200"), ""},
      {"scaled-1e300", triangle_poly("0 0", "1e300 0", "0.5e300 1e300"), ""},
      {"scaled-1e-300", triangle_poly("0 0", "1e-300 0", "0.5e-300 1e-300"), ""},
      {"square-1e150-max-edge-1e149", square_poly(1e150), "--max-edge 1e149"},
      {"subnormal-triangle", triangle_poly("0 0", "1 0", "0.5 4.94e-324"), ""},
  };
  // A single input point (SIGSEGV in CGAL's mesher) has an empty domain: an input error for
  // every engine, exit 2 before any engine runs, nothing written.
  {
    const fs::path in = write("single-point.poly", "1 2 0 0\n1 0 0\n0 0\n0\n");
    const Result r = run("mesh " + q(in) + " --engine cgal --time-limit 2 --quiet --out " + q(dir_ / "single-point"));
    EXPECT_EQ(r.signal, 0) << r.out;
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("single-point.poly:2: the domain is empty: every input point lies on one line"),
              std::string::npos)
        << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "single-point"));
  }
  for (const PeerCase& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path in = write(c.name + ".poly", c.poly);
    const fs::path out = dir_ / c.name;
    const Result r = run("mesh " + q(in) + " --engine cgal --time-limit 2 --quiet " + c.options + " --out " + q(out));
    EXPECT_EQ(r.signal, 0) << "drlab was killed by signal " << r.signal << "\n" << r.out;
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_LT(r.seconds, 2.0 + 1.0 + 1.5);
    const auto j = read_json(out / "run.json");
    const std::string status = j.at("status");
    EXPECT_TRUE(status == "ok" || status == "budget-exhausted" || status == "precision-floor" ||
                status == "peer-failed")
        << status;
    if (status == "peer-failed") {
      const auto& peer = j.at("engine_report").at("peer");
      EXPECT_TRUE(peer.contains("signal") && peer.contains("exit_code") && peer.contains("elapsed_s")) << peer;
      EXPECT_FALSE(j.at("engine_report").at("status_detail").get<std::string>().empty());
      EXPECT_FALSE(j.contains("peer_output_verifies"));
    } else {
      EXPECT_TRUE(j.at("peer_output_verifies").is_boolean()) << j.dump(1);
    }
    std::cerr << "  " << c.name << ": " << status << " in " << r.seconds << " s"
              << (status == "peer-failed" ? " (" + j.at("engine_report").at("status_detail").get<std::string>() + ")"
                                          : std::string())
              << '\n';
  }
}

// The peer's memory limit (--peer-memory) is enforced in its child process: a mesh that
// needs more ends peer-failed, and drlab itself is fine.
TEST_F(Contract, CgalPeerMemoryRunawayEndsPeerFailed) {
  const fs::path in = write("square.poly", square_poly(1));
  const Result r = run("mesh " + q(in) + " --engine cgal --max-edge 0.002 --peer-memory 16000000 --quiet --out " +
                       q(dir_ / "m"));
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = read_json(dir_ / "m" / "run.json");
  EXPECT_EQ(j.at("status"), "peer-failed") << j.at("engine_report").dump();
  EXPECT_EQ(j.at("counts").at("output_triangles"), 0);
}

TEST_F(Contract, CgalRunJsonSaysWhetherItsOutputVerifies) {
  const Result r = run("mesh " + example("square-with-hole.poly") + " --engine cgal --quiet --out " + q(dir_ / "m"));
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = read_json(dir_ / "m" / "run.json");
  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_EQ(j.at("peer_output_verifies"), true);
  EXPECT_TRUE(j.at("peer_output_failed_checks").empty());
  // With --whole-hull the mesh covers the hole too, which the verifier rejects: the field
  // reports that, and the status stays the peer's.
  ASSERT_EQ(run("mesh " + example("square-with-hole.poly") + " --engine cgal --whole-hull --quiet --out " +
                q(dir_ / "w"))
                .status,
            0);
  const auto w = read_json(dir_ / "w" / "run.json");
  EXPECT_EQ(w.at("status"), "ok");
  EXPECT_EQ(w.at("peer_output_verifies"), false);
  EXPECT_FALSE(w.at("peer_output_failed_checks").empty());
  // drlab's own engines do not carry the field.
  ASSERT_EQ(run("mesh " + example("square-with-hole.poly") + " --engine cdt --quiet --out " + q(dir_ / "c")).status, 0);
  EXPECT_FALSE(read_json(dir_ / "c" / "run.json").contains("peer_output_verifies"));
}

// ---------------------------------------------------------------------------------------
// 6. Exit statuses as documented
// ---------------------------------------------------------------------------------------

TEST_F(Contract, UnusableOutIsExitTwoNamingThePathForEveryCommand) {
  const std::string in = example("square-with-hole.poly");
  const fs::path file = write("a-file", "x");
  ASSERT_EQ(run("mesh " + in + " --engine cdt --quiet --out " + q(dir_ / "mesh")).status, 0);
  const std::string prefix = (dir_ / "mesh" / "mesh").string();
  const std::string long_name(300, 'n');
  struct Out {
    std::string what, path;
  };
  const std::vector<Out> outs = {
      {"empty", ""},
      {"under a file", (file / "sub").string()},
      {"too long", (dir_ / long_name).string()},
      {"/dev/null", "/dev/null"},
  };
  for (const Out& o : outs) {
    SCOPED_TRACE(o.what);
    const std::vector<std::string> commands = {
        "mesh " + in + " --engine cdt --quiet --out " + q(o.path),
        "info " + in + " --out " + q(o.path),
        "verify " + in + " " + q(prefix) + " --constrained --out " + q(o.path),
        "generate fan --out " + q(o.path),
        "constants --theta-star 30 --kappa 20 --out " + q(o.path),
    };
    for (const std::string& cmd : commands) {
      const Result r = run(cmd);
      EXPECT_EQ(r.status, 2) << cmd << "\n" << r.out;
      EXPECT_NE(r.out.find("'" + o.path + "'"), std::string::npos) << cmd << "\n" << r.out;
    }
  }
  // mesh --out naming a file; info/verify --out naming a directory.
  EXPECT_EQ(run("mesh " + in + " --engine cdt --quiet --out " + q(file)).status, 2);
  EXPECT_EQ(run("info " + in + " --out " + q(dir_)).status, 2);
  EXPECT_EQ(run("verify " + in + " " + q(prefix) + " --constrained --out " + q(dir_)).status, 2);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // Nothing was left beside the outputs: no temporary, no staging directory.
  for (const std::string& e : entries(dir_)) {
    EXPECT_EQ(e.find(".drlab-"), std::string::npos) << e;
  }
  EXPECT_EQ(read_json(dir_ / "mesh" / "run.json").at("status"), "ok");
}

// A full disk, simulated by RLIMIT_FSIZE (bash's ulimit -f, in KiB): the write fails with
// EFBIG, drlab exits 2 naming the file, and neither the mesh nor a temporary is left.
TEST_F(Contract, FullDiskIsExitTwoAndLeavesNothingHalfWritten) {
  const fs::path pp = dir_ / "pp.poly";
  ASSERT_EQ(run("generate ping-pong --out " + q(pp)).status, 0);
  const Result mesh = run("mesh " + q(pp) + " --engine ruppert --events --quiet --out " + q(dir_ / "m"), "2>&1",
                          "ulimit -f 64; ");
  EXPECT_EQ(mesh.signal, 0) << mesh.out;
  EXPECT_EQ(mesh.status, 2) << mesh.out;
  EXPECT_NE(mesh.out.find("File too large"), std::string::npos) << mesh.out;
  EXPECT_TRUE(entries(dir_ / "m").empty()) << testing::PrintToString(entries(dir_ / "m"));
  const Result info = run("info " + q(pp) + " --out " + q(dir_ / "i.json"), "2>&1", "ulimit -f 1; ");
  EXPECT_EQ(info.status, 2) << info.out;
  EXPECT_FALSE(fs::exists(dir_ / "i.json"));
  for (const std::string& e : entries(dir_)) EXPECT_EQ(e.find(".drlab-"), std::string::npos) << e;
}

TEST_F(Contract, CgalWithMaxAreaIsExitTwoAndWritesNothing) {
  const Result r = run("mesh " + example("square-with-hole.poly") + " --engine cgal --max-area 0.01 --out " +
                       q(dir_ / "m"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--max-area"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "m"));
}

TEST_F(Contract, MillerSplitWithAnotherEngineIsExitTwoAndWritesNothing) {
  const Result r = run("mesh " + example("square-with-hole.poly") + " --engine adaptive --miller-split midpoint --out " +
                       q(dir_ / "m"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--miller-split is for engine miller"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "m"));
}

TEST_F(Contract, ShellUnitWithoutShellsIsExitTwoAndWritesNothing) {
  for (const char* engine : {"ruppert", "adaptive", "miller --miller-split midpoint"}) {
    const Result r = run("mesh " + example("square-with-hole.poly") + " --engine " + engine +
                         " --shell-unit 0.5 --out " + q(dir_ / "m"));
    EXPECT_EQ(r.status, 2) << engine << r.out;
    EXPECT_NE(r.out.find("--shell-unit is for the engines that split on shells"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "m"));
  }
  // With a shell engine it runs, and run.json records the unit.
  const Result r = run("mesh " + example("square-with-hole.poly") + " --engine adaptive-shells --shell-unit 0.5 --out " +
                       q(dir_ / "m"));
  EXPECT_EQ(r.status, 0) << r.out;
  std::ifstream in(dir_ / "m" / "run.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"shell_unit\": 0.5"), std::string::npos);
}

TEST_F(Contract, AugmentUnitWithoutBraIsExitTwoAndWritesNothing) {
  for (const char* augment : {"", " --augment fsa-all", " --augment fsa"}) {
    const Result r = run("mesh " + example("square-with-hole.poly") + " --engine adaptive" + augment +
                         " --augment-unit 0.5 --out " + q(dir_ / "m"));
    EXPECT_EQ(r.status, 2) << augment << r.out;
    EXPECT_NE(r.out.find("--augment-unit is for --augment bra or bra-all"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "m"));
  }
}

TEST_F(Contract, EmptyFileMessageHasALineNumber) {
  const fs::path empty = write("empty.poly", "");
  const Result r = run("info " + q(empty));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("empty.poly:1: empty file"), std::string::npos) << r.out;
}

TEST_F(Contract, VerifyMessagesGoToStderr) {
  const fs::path bad = write("bad.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 nonsense\n0 0\n0\n");
  const fs::path good = write("good.poly", triangle_poly("0 0", "1 0", "0 1"));
  const Result stdout_only =
      run("verify " + q(good) + " " + q(dir_ / "nothing") + " --out " + q(dir_ / "v.json"), "2>/dev/null");
  EXPECT_EQ(stdout_only.status, 2);
  EXPECT_TRUE(stdout_only.out.empty()) << stdout_only.out;
  const Result both = run("verify " + q(good) + " " + q(dir_ / "nothing") + " --out " + q(dir_ / "v.json"));
  EXPECT_NE(both.out.find("cannot open file"), std::string::npos) << both.out;
  EXPECT_EQ(run("verify " + q(bad) + " " + q(dir_ / "nothing") + " --out " + q(dir_ / "v.json"), "2>/dev/null").out,
            "");
}

// A triangle that uses a duplicate of another vertex (same coordinates, another id) is a
// broken mesh, so verify fails a check (exit 1); it used to end in exit 3 with
// json type_error.305 (the duplicate-vertex witness is an array, not an object).
TEST_F(Contract, VerifyOnATriangleUsingADuplicateVertexExitsOne) {
  const std::string in = example("square-with-hole.poly");
  ASSERT_EQ(run("mesh " + in + " --engine cdt --quiet --out " + q(dir_ / "m")).status, 0);
  // mesh.node gets vertex 9, a copy of vertex 1 (0, 0); the second triangle, "2 1 8 4",
  // uses it instead of vertex 1.
  std::ifstream node_in(dir_ / "m" / "mesh.node"), ele_in(dir_ / "m" / "mesh.ele");
  std::stringstream node, ele;
  node << node_in.rdbuf();
  ele << ele_in.rdbuf();
  std::string node_text = node.str(), ele_text = ele.str();
  ASSERT_NE(node_text.find("\n8 2 0 1\n"), std::string::npos) << node_text;
  node_text.replace(node_text.find("\n8 2 0 1\n"), 9, "\n9 2 0 1\n");
  node_text += "9 0 0 1\n";
  ASSERT_NE(ele_text.find("\n2 1 8 4\n"), std::string::npos) << ele_text;
  ele_text.replace(ele_text.find("\n2 1 8 4\n"), 9, "\n2 9 8 4\n");
  write("d.node", node_text);
  write("d.ele", ele_text);
  fs::copy_file(dir_ / "m" / "mesh.poly", dir_ / "d.poly");
  const Result r = run("verify " + in + " " + q(dir_ / "d") + " --constrained --out " + q(dir_ / "v.json"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.out.find("type_error"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAILS     complex"), std::string::npos) << r.out;
  EXPECT_FALSE(read_json(dir_ / "v.json").at("passed"));
}

// mesh.poly declares the mesh's output segments; one that is not an edge of the mesh is a
// false claim, and conformality fails on it.
TEST_F(Contract, VerifyRejectsADeclaredSegmentThatIsNotAMeshEdge) {
  const fs::path in = write("sq.poly", square_poly(1));
  write("m.node", "5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.5 0.5\n");
  write("m.ele", "4 3 0\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n");
  write("ok.node", "5 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 0.5 0.5\n");
  write("ok.ele", "4 3 0\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n");
  write("ok.poly", "0 2 0 0\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n");
  ASSERT_EQ(run("verify " + q(in) + " " + q(dir_ / "ok") + " --constrained --out " + q(dir_ / "ok.json")).status, 0);
  write("m.poly", "0 2 0 0\n5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n5 1 3\n0\n");  // 1-3 is the diagonal: no edge
  const Result r = run("verify " + q(in) + " " + q(dir_ / "m") + " --constrained --out " + q(dir_ / "v.json"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("FAILS     conformality"), std::string::npos) << r.out;
  const auto j = read_json(dir_ / "v.json");
  for (const auto& c : j.at("checks")) {
    if (c.at("name") == "conformality") {
      EXPECT_EQ(c.at("details").at("declared_output_segments_not_mesh_edges"), 1);
    }
  }
}

}  // namespace
