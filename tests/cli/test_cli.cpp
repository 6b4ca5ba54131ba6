// End-to-end tests of the drlab executable: exit statuses, messages naming file and line,
// the files `mesh` writes, verify's verdicts, determinism of outputs.
#include <gtest/gtest.h>

#include "tests/cli/cli_support.h"
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <vector>

#include "engine/core/io.h"

namespace fs = std::filesystem;

namespace {

using namespace drlab::cli_tests;  // tests/cli/cli_support.h

Result run(const std::string& args) { return run_command(std::string(DRLAB_BINARY) + " " + args + " 2>&1"); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drlab_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string example(const std::string& name) const {
    return (fs::path(DRLAB_SOURCE_DIR) / "examples" / name).string();
  }
  fs::path dir_;
};

TEST_F(Cli, HelpOnEverySubcommand) {
  auto top = run("--help");
  EXPECT_EQ(top.status, 0);
  // Each subcommand's help lists an option only that subcommand has (every help has --help).
  const std::map<std::string, std::string> own_option = {
      {"info", "--out"}, {"mesh", "--engine"}, {"verify", "--constrained"}, {"generate", "--set"},
      {"constants", "--theta-star"}};
  for (const auto& [sub, option] : own_option) {
    EXPECT_NE(top.out.find(sub), std::string::npos) << sub;
    auto r = run(sub + " --help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find(option), std::string::npos) << sub << "\n" << r.out;
  }
}

// drlab constants (verify/hypotheses/constants.h, docs/constants.md): JSON drlab.constants/1 with every
// constant's section and, when a hypothesis fails, a null value or applies=false with why_not;
// an option outside its range is exit 2 naming the range; --out writes the same JSON.
TEST_F(Cli, ConstantsPrintsSchemaAndRejectsOutOfRange) {
  auto r = run("constants --theta-star 15.02 --kappa 26.45");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("schema"), "drlab.constants/1");
  EXPECT_TRUE(j.contains("context"));
  EXPECT_EQ(j.at("parameters").at("theta_star_deg"), 15.02);
  ASSERT_TRUE(j.at("constants").is_array());
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& c : j.at("constants")) {
    for (const char* field : {"name", "symbol", "value", "section", "formula", "applies"}) {
      EXPECT_TRUE(c.contains(field)) << c.dump();
    }
    if (c.at("value").is_null() || !c.at("applies").get<bool>()) {
      EXPECT_TRUE(c.contains("why_not")) << c.dump();
    }
    by_name[c.at("name")] = c;
  }
  EXPECT_NEAR(by_name.at("min_output_angle").at("value").get<double>(), 14.07, 0.005);
  EXPECT_EQ(by_name.at("min_output_angle").at("section"), "Lemma 5.5.3, Corollary 5.6.1");
  // κ = 26.45° is far above Theorem 3.3.8's threshold at θ* = 15.02°: C₂ is undefined.
  EXPECT_TRUE(by_name.at("C2_lengths").at("value").is_null());
  EXPECT_FALSE(by_name.at("C2_lengths").at("applies").get<bool>());
  EXPECT_EQ(r.out.find("NaN"), std::string::npos);

  auto bad = run("constants --theta-star 15.02 --kappa 200");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("[0, 60]"), std::string::npos) << bad.out;
  EXPECT_EQ(run("constants --theta-star -1 --kappa 20").status, 2);
  EXPECT_EQ(run("constants --theta-star 30").status, 2);  // --kappa is required

  const auto file = dir_ / "constants.json";
  auto w = run("constants --theta-star 15.02 --kappa 26.45 --out " + file.string());
  ASSERT_EQ(w.status, 0) << w.out;
  const auto jf = nlohmann::json::parse(slurp(file));
  EXPECT_EQ(jf.at("constants"), j.at("constants"));
}

// docs/constants.md's table (the README's "Constants" section before issue 24) is what
// experiments/constants_table.py prints from this drlab's `constants` JSON (regenerate it with
// that command when a formula changes).
TEST_F(Cli, DocsConstantsTableIsCurrent) {
  const std::string script = (fs::path(DRLAB_SOURCE_DIR) / "experiments" / "constants_table.py").string();
  auto r = run_command("/usr/bin/python3 " + script + " " + std::string(DRLAB_BINARY));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string readme = slurp(fs::path(DRLAB_SOURCE_DIR) / "docs" / "constants.md");
  const std::string begin = "<!-- constants:begin (python3 experiments/constants_table.py build/drlab) -->\n";
  const std::string end = "<!-- constants:end -->";
  const auto b = readme.find(begin);
  const auto e = readme.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(readme.substr(b + begin.size(), e - b - begin.size()), r.out);
}

// docs/input-assumptions.md's table is what experiments/assumptions_table.py prints from this
// drlab's `info --json` over examples/*.poly.
TEST_F(Cli, DocsAssumptionsTableIsCurrent) {
  const std::string script = (fs::path(DRLAB_SOURCE_DIR) / "experiments" / "assumptions_table.py").string();
  auto r = run_command("/usr/bin/python3 " + script + " " + std::string(DRLAB_BINARY));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string readme = slurp(fs::path(DRLAB_SOURCE_DIR) / "docs" / "input-assumptions.md");
  const std::string begin = "<!-- assumptions:begin (python3 experiments/assumptions_table.py build/drlab) -->\n";
  const std::string end = "<!-- assumptions:end -->";
  const auto b = readme.find(begin);
  const auto e = readme.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(readme.substr(b + begin.size(), e - b - begin.size()), r.out);
}

// drlab info's "assumptions" block (verify/hypotheses/assumptions.h) on the 30-degree wedge: theta* = 30
// at vertex 5 between segments 6 and 5 (counter-clockwise from direction (1, 0): segment 6 runs
// to (1, 0), segment 5 to (cos 30, sin 30)), so Assumption 3.2.1 fails at (a) with that witness.
TEST_F(Cli, InfoClassifiesTheInputAssumptions) {
  auto r = run("info --json " + example("wedge-30.poly"));
  ASSERT_EQ(r.status, 0) << r.out;
  const auto a = nlohmann::json::parse(r.out).at("assumptions");
  EXPECT_NEAR(a.at("theta_star_deg").get<double>(), 30.0, 1e-6);
  EXPECT_EQ(a.at("max_degree").at("degree"), 2);
  const auto& list = a.at("assumptions");
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[1].at("name"), "Assumption 3.2.1");
  EXPECT_FALSE(list[1].at("holds").get<bool>());
  const auto& pa = list[1].at("parts")[1];
  EXPECT_EQ(pa.at("condition").get<std::string>().substr(0, 3), "(a)");
  EXPECT_FALSE(pa.at("holds").get<bool>());
  EXPECT_EQ(pa.at("witness").at("vertex"), 5);
  EXPECT_EQ(pa.at("witness").at("segments"), nlohmann::json({6, 5}));
  EXPECT_FALSE(a.at("theorems")[0].at("input_hypotheses_hold").get<bool>());  // Theorem 3.2.7
}

// Two independent computations of theta* and the largest degree in one `drlab info`: engine/inspect's
// (min_input_angle, max_degree: kernel predicates, atan2) and the verifier's (assumptions:
// exact rationals, verify/hypotheses/assumptions.h). They must name the same vertex and agree on the value.
TEST_F(Cli, InfoThetaStarAgreesBetweenInspectAndTheVerifier) {
  std::vector<std::string> inputs = {example("wedge-30.poly"), example("l-shape.poly")};
  for (const char* f : {"superior", "A", "face", "la"}) {
    const std::string path = std::string(DRLAB_SHARED_DATA) + "/" + f + ".poly";
    if (fs::exists(path)) inputs.push_back(path);
  }
  for (const auto& in : inputs) {
    SCOPED_TRACE(in);
    auto r = run("info --json " + in);
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    const auto& a = j.at("assumptions");
    EXPECT_NEAR(j.at("min_input_angle").at("degrees").get<double>(), a.at("theta_star_deg").get<double>(), 1e-9);
    EXPECT_EQ(j.at("min_input_angle").at("vertex"), a.at("theta_star").at("vertex"));
    EXPECT_EQ(j.at("max_degree"), a.at("max_degree"));
  }
}

// The thesis on Assumption 3.2.1 (c), l. 535: "The spiral recursion of Figure 6 shows that it
// needn't hold for k = 7 ... Note that the input shown in Figure 7 does conform to these
// assumptions." The generators' Figures 6 and 7, through drlab info.
TEST_F(Cli, InfoFigure6SpiralFails321cAndFigure7Conforms) {
  auto parts = [&](const std::string& name) {
    const auto poly = dir_ / (name + ".poly");
    EXPECT_EQ(run("generate " + name + " --out " + poly.string()).status, 0);
    auto r = run("info --json " + poly.string());
    EXPECT_EQ(r.status, 0) << r.out;
    const auto a = nlohmann::json::parse(r.out).at("assumptions").at("assumptions")[1];
    EXPECT_EQ(a.at("name"), "Assumption 3.2.1");
    return a;
  };
  const auto spiral = parts("spiral");
  EXPECT_FALSE(spiral.at("holds").get<bool>());
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(spiral.at("parts")[i].at("holds").get<bool>()) << i;  // 2.2.1, (a), (b)
  const auto& c = spiral.at("parts")[3];
  EXPECT_FALSE(c.at("holds").get<bool>());
  EXPECT_EQ(c.at("witness").at("degree"), 7);
  // (2 cos(2 pi / 7))^7 = 4.688
  EXPECT_NEAR(c.at("witness").at("product").get<double>(), std::pow(2 * std::cos(2 * M_PI / 7), 7), 1e-9);
  EXPECT_TRUE(parts("recursion-1").at("holds").get<bool>());
}

TEST_F(Cli, InfoPrintsSchemaCountsAndMinimumAngle) {
  auto r = run("info --json " + example("wedge-30.poly"));
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("schema"), "drlab.info/3");
  EXPECT_TRUE(j.at("context").contains("git_revision"));
  EXPECT_EQ(j.at("input"), example("wedge-30.poly"));
  EXPECT_EQ(j.at("points"), 7);
  EXPECT_EQ(j.at("segments"), 6);
  EXPECT_EQ(j.at("holes"), 0);
  // θ* is the 30° wedge at vertex 5 between segments 5 (5-6) and 6 (5-7); vertex 6 is
  // (cos 30°, sin 30°) rounded to doubles, hence the tolerance. The box's corners are 90°.
  const auto& theta = j.at("min_input_angle");
  EXPECT_NEAR(theta.at("degrees").get<double>(), 30.0, 1e-9) << theta;
  EXPECT_EQ(theta.at("vertex"), 5) << theta;
  EXPECT_EQ(theta.at("segments"), nlohmann::json::array({5, 6})) << theta;
  EXPECT_DOUBLE_EQ(j.at("bounding_box").at("xmin").get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(j.at("bounding_box").at("xmax").get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j.at("bounding_box").at("ymax").get<double>(), 1.5);
}

TEST_F(Cli, MeshCdtWritesMeshFilesAndRunJson) {
  const auto out = dir_ / "sq";
  auto r = run("mesh " + example("square-with-hole.poly") + " --engine cdt --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"mesh.node", "mesh.ele", "mesh.poly", "run.json"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(slurp(out / "run.json"));
  EXPECT_EQ(j.at("engine"), "cdt");
  EXPECT_EQ(j.at("status"), "ok");
  EXPECT_EQ(j.at("counts").at("output_vertices"), 8);
  // The square minus the hole, 8 vertices on two rings: the annulus needs 8 triangles.
  EXPECT_EQ(j.at("counts").at("output_triangles"), 8);
  EXPECT_EQ(j.at("schema"), "drlab.run/2");
  // The exact verifier accepts it in constrained mode.
  auto v = run("verify " + example("square-with-hole.poly") + " " + (out / "mesh").string() + " --constrained --out " +
               (dir_ / "report.json").string());
  EXPECT_EQ(v.status, 0) << v.out;
  EXPECT_TRUE(fs::exists(dir_ / "report.json"));
}

// Every file drlab writes goes through the atomic writer (engine/core/atomic_file.h): an
// output that cannot be written is an error naming the file, and neither it nor a temporary
// is left behind.
bool has_temporary(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().filename().string().find(".drlab-tmp-") != std::string::npos) return true;
  }
  return false;
}

TEST_F(Cli, UnwritableOutputsAreErrorsThatLeaveNothing) {
  const std::string info_out = (dir_ / "missing" / "info.json").string();
  auto info = run("info --json " + example("wedge-30.poly") + " --out " + info_out);
  EXPECT_EQ(info.status, 2) << info.out;
  EXPECT_NE(info.out.find("cannot write '" + info_out + "'"), std::string::npos) << info.out;
  EXPECT_FALSE(fs::exists(dir_ / "missing"));

  // run.json cannot replace the non-empty directory in its place: the run's files are
  // committed together (cli/common.h, StagedOutput), so none of them is put in place, and no
  // temporary or staging directory is left.
  const auto out = dir_ / "m";
  fs::create_directories(out / "run.json" / "occupied");
  auto mesh = run("mesh " + example("l-shape.poly") + " --engine ruppert --events --quiet --out " + out.string());
  EXPECT_EQ(mesh.status, 2) << mesh.out;
  EXPECT_NE(mesh.out.find("run.json"), std::string::npos) << mesh.out;
  EXPECT_TRUE(fs::is_directory(out / "run.json" / "occupied"));
  for (const char* f : {"mesh.node", "mesh.ele", "mesh.poly", "events.jsonl"}) EXPECT_FALSE(fs::exists(out / f)) << f;
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
  EXPECT_EQ(entries, 1u);  // run.json/occupied only

  std::ofstream(dir_ / "plain") << "a file where a directory should be\n";
  auto gen = run("generate ping-pong --out " + (dir_ / "plain" / "pp.poly").string());
  EXPECT_EQ(gen.status, 2) << gen.out;
  auto ver = run("verify " + example("l-shape.poly") + " " + (out / "mesh").string() + " --out " +
                 (dir_ / "plain" / "v.json").string());
  EXPECT_EQ(ver.status, 2) << ver.out;
  EXPECT_FALSE(has_temporary(dir_));
}

// Every JSON drlab writes opens with the envelope of engine/core/envelope.h: a versioned
// schema and the context it was made in (version, revision, compiler, flags, host, date).
TEST_F(Cli, EveryJsonCarriesTheEnvelope) {
  const auto poly = dir_ / "pp.poly", out = dir_ / "m";
  ASSERT_EQ(run("generate ping-pong --out " + poly.string()).status, 0);
  ASSERT_EQ(run("info --json " + poly.string() + " --out " + (dir_ / "info.json").string()).status, 0);
  ASSERT_EQ(run("mesh " + poly.string() + " --engine cdt --quiet --out " + out.string()).status, 0);
  const int verified = run("verify " + poly.string() + " " + (out / "mesh").string() + " --constrained --out " +
                           (dir_ / "v.json").string())
                           .status;
  ASSERT_TRUE(verified == 0 || verified == 1) << verified;  // the report is written either way
  ASSERT_EQ(run("generate corpus --count 2 --out " + (dir_ / "corpus").string()).status, 0);
  const auto list = run("generate --list --json");
  ASSERT_EQ(list.status, 0);
  const std::vector<std::pair<std::string, nlohmann::json>> outputs = {
      {"drlab.generate/2", nlohmann::json::parse(slurp(dir_ / "pp.json"))},
      {"drlab.info/3", nlohmann::json::parse(slurp(dir_ / "info.json"))},
      {"drlab.run/2", nlohmann::json::parse(slurp(out / "run.json"))},
      {"drlab.verify/2", nlohmann::json::parse(slurp(dir_ / "v.json"))},
      {"drlab.corpus/2", nlohmann::json::parse(slurp(dir_ / "corpus" / "corpus.json"))},
      {"drlab.generate/2", nlohmann::json::parse(slurp(dir_ / "corpus" / "0000-random-polygon.json"))},
      {"drlab.generate-list/2", nlohmann::json::parse(list.out)},
  };
  for (const auto& [schema, j] : outputs) {
    SCOPED_TRACE(schema);
    EXPECT_EQ(j.at("schema"), schema);
    const auto& c = j.at("context");
    for (const char* key : {"drlab_version", "git_revision", "build_type", "cxx_flags", "host_name", "date"}) {
      EXPECT_FALSE(c.at(key).get<std::string>().empty()) << key;
    }
    EXPECT_FALSE(c.at("compiler").at("id").get<std::string>().empty());
    EXPECT_FALSE(c.at("compiler").at("version").get<std::string>().empty());
    EXPECT_TRUE(c.at("num_cpus").is_number_unsigned());
    // ISO 8601 in UTC, to the second: 2024-05-01T12:34:56Z.
    const std::string date = c.at("date");
    ASSERT_EQ(date.size(), 20u) << date;
    EXPECT_EQ(date[10], 'T');
    EXPECT_EQ(date.back(), 'Z');
    EXPECT_FALSE(j.contains("provenance"));
    EXPECT_FALSE(j.contains("drlab_version"));
  }
  // The flags the outputs' bytes rest on are recorded.
  EXPECT_NE(outputs[2].second.at("context").at("cxx_flags").get<std::string>().find("-ffp-contract=off"),
            std::string::npos);
}

// SOURCE_DATE_EPOCH (reproducible-builds.org) fixes the date, and then the whole info JSON
// of two runs is byte-identical: the date is the only part of a context that varies.
TEST_F(Cli, SourceDateEpochFixesTheDate) {
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  const auto a = run("info --json " + example("wedge-30.poly"));
  const auto b = run("info --json " + example("wedge-30.poly"));
  ::unsetenv("SOURCE_DATE_EPOCH");
  ASSERT_EQ(a.status, 0) << a.out;
  EXPECT_EQ(a.out, b.out);
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j.at("context").at("date"), "2023-11-14T22:13:20Z");
  EXPECT_EQ(j.at("context").at("date_source"), "SOURCE_DATE_EPOCH");
  const auto now = nlohmann::json::parse(run("info --json " + example("wedge-30.poly")).out);
  EXPECT_EQ(now.at("context").at("date_source"), "clock");
}

TEST_F(Cli, MeshOutputsAreByteIdenticalAcrossRuns) {
  const auto a = dir_ / "a", b = dir_ / "b";
  ASSERT_EQ(run("mesh " + example("l-shape.poly") + " --engine cdt --quiet --out " + a.string()).status, 0);
  ASSERT_EQ(run("mesh " + example("l-shape.poly") + " --engine cdt --quiet --out " + b.string()).status, 0);
  for (const char* f : {"mesh.node", "mesh.ele", "mesh.poly"}) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
}

TEST_F(Cli, BadInputExitsTwoNamingFileAndLine) {
  const auto bad = dir_ / "bad.poly";
  std::ofstream(bad) << "3 2 0 0\n1 0 0\n2 1 zero\n3 0 1\n0 0\n0\n";
  auto r = run("info --json " + bad.string());
  EXPECT_EQ(r.status, 2) << r.out;
  // FILE:LINE: then what is wrong on that line (a coordinate that is not a number).
  EXPECT_NE(r.out.find(bad.string() + ":3: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(":3: vertex 2: y coordinate 'zero' is not a number"), std::string::npos) << r.out;
  auto m = run("mesh " + bad.string() + " --engine cdt --out " + (dir_ / "m").string());
  EXPECT_EQ(m.status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "m" / "mesh.node"));  // nothing half-written
}

TEST_F(Cli, VerifyRejectsAnInvalidInputWithExitTwo) {
  const auto ok = dir_ / "ok.poly";
  std::ofstream(ok) << "3 2 0 0\n1 0 0\n2 1 1\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
  ASSERT_EQ(run("mesh " + ok.string() + " --engine cdt --quiet --out " + (dir_ / "m").string()).status, 0);
  // Segment 1 (vertices 1-2, line 7) and segment 2 (vertices 3-4, line 8) are the two
  // diagonals of the unit square: they cross at (0.5, 0.5).
  const auto bad = dir_ / "input.poly";
  std::ofstream(bad) << "4 2 0 0\n1 0 0\n2 1 1\n3 0 1\n4 1 0\n2 0\n1 1 2\n2 3 4\n0\n";
  auto r = run("verify " + bad.string() + " " + (dir_ / "m" / "mesh").string() + " --out " + (dir_ / "r.json").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(bad.string() + ":7: segment 1 (vertices 1-2) crosses segment 2 (vertices 3-4, line 8)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "r.json"));
}

TEST_F(Cli, InvalidGeometryIsRejectedBeforeMeshing) {
  const auto bad = dir_ / "input.poly";
  std::ofstream(bad) << "4 2 0 0\n1 0 0\n2 1 1\n3 0 1\n4 1 0\n2 0\n1 1 2\n2 3 4\n0\n";
  auto r = run("mesh " + bad.string() + " --engine cdt --out " + (dir_ / "m").string());
  EXPECT_EQ(r.status, 2) << r.out;
  // The line of the first segment, both segments by number and vertices, and the problem.
  EXPECT_NE(r.out.find(bad.string() + ":7: segment 1 (vertices 1-2) crosses segment 2 (vertices 3-4, line 8)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "m" / "mesh.node"));
}

TEST_F(Cli, UnknownEngineIsAUsageError) {
  auto r = run("mesh " + example("l-shape.poly") + " --engine nosuch --out " + (dir_ / "m").string());
  EXPECT_EQ(r.status, 2);
  // The error lists the engines there are (the name itself is only echoed).
  EXPECT_TRUE(std::regex_search(r.out, std::regex("not in \\{([a-z-]+,)*ruppert(,[a-z-]+)*\\}"))) << r.out;
}

TEST_F(Cli, VerifyFailsOnACorruptedMeshAndRejectsMissingFiles) {
  const auto out = dir_ / "l";
  ASSERT_EQ(run("mesh " + example("l-shape.poly") + " --engine cdt --quiet --out " + out.string()).status, 0);
  // Drop the last triangle from mesh.ele: a hole in the mesh.
  std::istringstream ele(slurp(out / "mesh.ele"));
  std::string header;
  std::vector<std::string> lines;
  for (std::string line; std::getline(ele, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = line;
    } else {
      lines.push_back(line);
    }
  }
  std::istringstream hs(header);
  int n = 0, k = 0, attrs = 0;
  hs >> n >> k >> attrs;
  ASSERT_EQ(static_cast<int>(lines.size()), n);
  {
    std::ofstream w(out / "mesh.ele");
    w << n - 1 << " 3 " << attrs << "\n";
    for (int i = 0; i + 1 < n; ++i) w << lines[static_cast<std::size_t>(i)] << "\n";
  }
  auto v = run("verify " + example("l-shape.poly") + " " + (out / "mesh").string() + " --constrained --out " +
               (dir_ / "r.json").string());
  EXPECT_EQ(v.status, 1) << v.out;
  auto missing = run("verify " + example("l-shape.poly") + " " + (dir_ / "nothing").string() + " --out " +
                     (dir_ / "r2.json").string());
  EXPECT_EQ(missing.status, 2) << missing.out;
}

}  // namespace

namespace {

TEST_F(Cli, GenerateWritesValidatedInputWithSidecarAndRefusesBadParameters) {
  const auto a = dir_ / "pp.poly", b = dir_ / "pp2.poly";
  auto r = run("generate ping-pong --out " + a.string());
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_EQ(run("generate ping-pong --out " + b.string()).status, 0);
  EXPECT_EQ(slurp(a), slurp(b));  // byte-identical
  const auto side = nlohmann::json::parse(slurp(dir_ / "pp.json"));
  EXPECT_EQ(side.at("family"), "ping-pong");
  // The written file is a valid input for the other subcommands.
  EXPECT_EQ(run("info --json " + a.string()).status, 0);
  auto bad = run("generate ping-pong --set angle=abc --out " + (dir_ / "x.poly").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("angle=abc: not a finite number"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(dir_ / "x.poly"));
  auto unknown = run("generate no-such-family --out " + (dir_ / "y.poly").string());
  EXPECT_EQ(unknown.status, 2) << unknown.out;
  auto list = run("generate --list");
  EXPECT_EQ(list.status, 0);
  for (const char* f : {"ping-pong", "spiral", "recursion-1", "recursion-2", "fan", "sliver-pair", "small-angle-fan",
                        "lake", "spiral-mesh", "augment-demo", "random-polygon", "random-segments", "grid"}) {
    EXPECT_NE(list.out.find(f), std::string::npos) << f;
  }
}

TEST_F(Cli, ReplayRebuildsTheMeshByteForByte) {
  const auto poly = dir_ / "lake.poly";
  ASSERT_EQ(run("generate lake --set vertices=120 --set islands=2 --out " + poly.string()).status, 0);
  const auto out = dir_ / "run", again = dir_ / "again";
  auto m = run("mesh " + poly.string() + " --engine adaptive-shells --min-angle 26.45 --events --quiet --out " +
               out.string());
  ASSERT_EQ(m.status, 0) << m.out;
  auto r = run("replay " + poly.string() + " " + (out / "events.jsonl").string() + " --out " + again.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"mesh.node", "mesh.ele", "mesh.poly"}) EXPECT_EQ(slurp(out / f), slurp(again / f)) << f;
  // A log that does not belong to the input is refused with the events file's line.
  const auto other = dir_ / "other.poly";
  ASSERT_EQ(run("generate ping-pong --out " + other.string()).status, 0);
  auto wrong = run("replay " + other.string() + " " + (out / "events.jsonl").string() + " --out " +
                   (dir_ / "w").string());
  EXPECT_EQ(wrong.status, 2) << wrong.out;
  // EVENTS:LINE: with the line of the first event that does not apply to this input.
  EXPECT_TRUE(std::regex_search(wrong.out, std::regex("events\\.jsonl:[1-9][0-9]*: \\S"))) << wrong.out;
}

// A corpus is written into a new or empty folder; into a used one it is refused (exit 2),
// so that no file of an older corpus sits beside the new manifest.
TEST_F(Cli, CorpusIntoANonEmptyFolderIsRefused) {
  const auto dir = dir_ / "corpus";
  auto first = run("generate corpus --count 3 --seed 1 --out " + dir.string());
  ASSERT_EQ(first.status, 0) << first.out;
  EXPECT_TRUE(fs::exists(dir / "corpus.json"));
  const std::string manifest = slurp(dir / "corpus.json");
  auto again = run("generate corpus --count 2 --seed 2 --out " + dir.string());
  EXPECT_EQ(again.status, 2) << again.out;
  EXPECT_NE(again.out.find("not empty"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(dir / "corpus.json"), manifest);  // nothing overwritten
}

// plots/mesh.py (what it draws, from its --summary-json and the PNG's pixels) is tested by
// tests/plots/test_mesh_plot.py, registered with ctest as plots.mesh.

// --convex-hull: a bare fan of segments has no enclosed domain; closed by its hull edges
// (marker 1) it is meshed over the hull, and replay closes it the same way.
TEST_F(Cli, ConvexHullClosesABareFanAndReplays) {
  const auto poly = dir_ / "fan.poly";
  ASSERT_EQ(run("generate fan --set box=false --out " + poly.string()).status, 0);
  const auto bare = dir_ / "bare", closed = dir_ / "closed", again = dir_ / "again";
  // Bare segments enclose no region: under the regions domain that is an empty domain, an
  // input error (exit 2) that writes nothing.
  const auto b = run("mesh " + poly.string() + " --engine cdt --quiet --out " + bare.string());
  EXPECT_EQ(b.status, 2) << b.out;
  EXPECT_NE(b.out.find("the domain is empty: no region is bounded by segments"), std::string::npos) << b.out;
  EXPECT_FALSE(std::filesystem::exists(bare));
  auto m = run("mesh " + poly.string() + " --engine ruppert --convex-hull --events --quiet --out " + closed.string());
  ASSERT_EQ(m.status, 0) << m.out;
  const auto json = nlohmann::json::parse(slurp(closed / "run.json"));
  EXPECT_GT(json.at("counts").at("output_triangles").get<int>(), 0);
  EXPECT_EQ(json.at("parameters").at("domain").get<std::string>(), "hull");
  EXPECT_GT(json.at("domain").at("hull_segments_added").get<int>(), 0);
  EXPECT_NE(slurp(closed / "mesh.poly").find(" 1\n"), std::string::npos);  // marker-1 hull segments
  auto r = run("replay " + poly.string() + " " + (closed / "events.jsonl").string() + " --convex-hull --out " +
               again.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"mesh.node", "mesh.ele", "mesh.poly"}) EXPECT_EQ(slurp(closed / f), slurp(again / f)) << f;
}

// --domain hull --box M: run.json says what was meshed, DIR/domain.poly is that PSLG (the
// input's points first, then the rectangle's), the mesh verifies against it and not against
// the input (whose regions domain is smaller), and the same options replay byte for byte.
TEST_F(Cli, DomainHullInABoxIsRecordedWrittenAndVerifiedAgainstItsDomainPoly) {
  const auto poly = dir_ / "lake.poly";
  ASSERT_EQ(run("generate lake --set vertices=120 --set islands=2 --out " + poly.string()).status, 0);
  const auto box = dir_ / "box", again = dir_ / "again";
  auto m = run("mesh " + poly.string() + " --engine adaptive-shells --domain hull --box 0.25 --events --quiet --out " +
               box.string());
  ASSERT_EQ(m.status, 0) << m.out;
  const auto json = nlohmann::json::parse(slurp(box / "run.json"));
  ASSERT_EQ(json.at("status"), "ok");
  EXPECT_EQ(json.at("domain").at("holes_ignored").get<int>(), 2);
  EXPECT_EQ(json.at("parameters").at("domain"), "hull");
  EXPECT_EQ(json.at("parameters").at("box_margin").get<double>(), 0.25);
  EXPECT_EQ(json.at("domain").at("box_points_added").get<int>(), 4);
  EXPECT_EQ(json.at("files").at("domain"), "domain.poly");
  const drlab::Pslg input = drlab::read_poly(poly.string());
  const drlab::Pslg meshed = drlab::read_poly((box / "domain.poly").string());
  ASSERT_EQ(meshed.points.size(), input.points.size() + 4);
  for (std::size_t i = 0; i < input.points.size(); ++i) EXPECT_EQ(meshed.points[i], input.points[i]) << i;
  EXPECT_TRUE(meshed.holes.empty());
  const auto ok = run("verify " + (box / "domain.poly").string() + " " + (box / "mesh").string() + " --out " +
                      (dir_ / "v.json").string());
  EXPECT_EQ(ok.status, 0) << ok.out;
  const auto against_input = run("verify " + poly.string() + " " + (box / "mesh").string() + " --out " +
                                 (dir_ / "w.json").string());
  // The ring around the lake is not its domain: verify says which PSLG the mesh is of (issue #21)
  // instead of reporting the difference as defects.
  EXPECT_EQ(against_input.status, 2) << against_input.out;
  EXPECT_NE(against_input.out.find((box / "domain.poly").string()), std::string::npos) << against_input.out;
  EXPECT_FALSE(fs::exists(dir_ / "w.json"));
  auto r = run("replay " + poly.string() + " " + (box / "events.jsonl").string() +
               " --domain hull --box 0.25 --out " + again.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"mesh.node", "mesh.ele", "mesh.poly"}) EXPECT_EQ(slurp(box / f), slurp(again / f)) << f;
}

// drlab mesh --augment writes the augmented PSLG it meshed to DIR/augmented.poly (named in
// run.json); drlab lfs --augmented gives lfs' relative to it and drlab verify --augmented runs
// Chapter IV's checks on it. Without --augment there is no such file.
TEST_F(Cli, MeshAugmentWritesTheAugmentedPslgForLfsAndVerify) {
  const auto plain = dir_ / "plain";
  ASSERT_EQ(run("mesh " + example("wedge-30.poly") + " --engine cdt --quiet --out " + plain.string()).status, 0);
  EXPECT_FALSE(fs::exists(plain / "augmented.poly"));
  EXPECT_TRUE(nlohmann::json::parse(slurp(plain / "run.json")).at("files").at("augmented").is_null());
  const auto out = dir_ / "aug";
  auto r = run("mesh " + example("wedge-30.poly") + " --engine cdt --augment bra --quiet --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "run.json"));
  EXPECT_EQ(j.at("files").at("augmented"), "augmented.poly");
  ASSERT_TRUE(fs::exists(out / "augmented.poly"));
  // cdt adds no points of its own: the extra mesh vertices are the augmenting points.
  EXPECT_GT(j.at("counts").at("output_vertices").get<int>(), j.at("counts").at("input_points").get<int>());
  // lfs' beside lfs (lfs' <= lfs: disjoint input features contain disjoint pieces).
  r = run("lfs " + (out / "domain.poly").string() + " 0.5,0.1 --augmented " + (out / "augmented.poly").string() +
          " --out " + (dir_ / "l.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto l = nlohmann::json::parse(slurp(dir_ / "l.json"));
  EXPECT_EQ(l.at("schema"), "drlab.lfs/2");
  ASSERT_TRUE(l.at("points")[0].contains("lfs_prime_squared"));
  EXPECT_LE(l.at("points")[0].at("lfs_prime").get<double>(), l.at("points")[0].at("lfs").get<double>());
  // verify: both Chapter IV checks apply and hold on Algorithm 1's output.
  r = run("verify " + (out / "domain.poly").string() + " " + (out / "mesh").string() +
          " --constrained --theorems theorem-4.1.2,theorem-4.2.2 --augmented " + (out / "augmented.poly").string() +
          " --augmenter bra --out " + (dir_ / "v.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto v = nlohmann::json::parse(slurp(dir_ / "v.json"));
  int seen = 0;
  for (const auto& c : v.at("checks")) {
    if (c.at("name") == "theorem-4.1.2" || c.at("name") == "theorem-4.2.2") {
      ++seen;
      EXPECT_TRUE(c.at("details").at("applicable").get<bool>()) << c.dump(1);
      EXPECT_TRUE(c.at("passed").get<bool>()) << c.dump(1);
    }
  }
  EXPECT_EQ(seen, 2);
  // Given the input itself as the "augmented" PSLG of another input: not an augmentation, so the
  // theorem says nothing (n/a, exit 0), and the report says which part of the definition fails.
  r = run("verify " + (out / "domain.poly").string() + " " + (out / "mesh").string() +
          " --constrained --theorems theorem-4.1.2 --augmented " + example("square-with-hole.poly") +
          " --out " + (dir_ / "v2.json").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("n/a       theorem-4.1.2  requires (P', S') an augmentation of the input -- (a) input point"),
            std::string::npos)
      << r.out;
  // An invalid augmented file is a usage error, exit 2, naming the file.
  const auto bad = dir_ / "bad.poly";
  std::ofstream(bad) << "4 2 0 0\n1 0 0\n2 1 1\n3 0 1\n4 1 0\n2 0\n1 1 2\n2 3 4\n0\n";
  r = run("verify " + (out / "domain.poly").string() + " " + (out / "mesh").string() + " --constrained --augmented " +
          bad.string() + " --out " + (dir_ / "v3.json").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(bad.string()), std::string::npos) << r.out;
}

// drlab lfs: exact values as rationals of the squares, with their features; a bad point in a
// points file is exit 2 at its line.
TEST_F(Cli, LfsPrintsExactSquaresAndTheFeaturesThatRealiseThem) {
  const auto sq = dir_ / "square.poly";
  std::ofstream(sq) << "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n";
  const auto pts = dir_ / "points.txt";
  std::ofstream(pts) << "# corner, then a quarter of the bottom side\n0 0\n0.25,0\n";
  const auto r = run("lfs " + sq.string() + " 0.5,0.5 --points " + pts.string() + " --out " + (dir_ / "l.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(dir_ / "l.json"));
  EXPECT_EQ(j.at("schema"), "drlab.lfs/2");
  EXPECT_TRUE(j.at("augmented").is_null());
  EXPECT_FALSE(j.at("points")[0].contains("lfs_prime"));
  ASSERT_EQ(j.at("points").size(), 3u);
  EXPECT_EQ(j.at("points")[0].at("lfs_squared"), "1/4");
  EXPECT_EQ(j.at("points")[0].at("lfs").get<double>(), 0.5);
  EXPECT_EQ(j.at("points")[1].at("lfs_squared"), "1");
  EXPECT_EQ(j.at("points")[2].at("lfs_squared"), "9/16");
  EXPECT_EQ(j.at("points")[2].at("d1_squared"), "1/16");
  EXPECT_EQ(j.at("points")[1].at("lfs_features").size(), 2u);
  std::ofstream(pts) << "0 0\n1 2 3\n";
  const auto bad = run("lfs " + sq.string() + " --points " + pts.string());
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find(pts.string() + ":2: not a point"), std::string::npos) << bad.out;
}

// drlab lfs --integrals --mesh: the integral of 1/lfs_T along the mesh's edges as a certified
// interval (the right triangle's closed form, tests/verify/test_integrals.cpp); --mesh without
// --integrals, or a triangle with a corner beyond the vertices, is exit 2.
TEST_F(Cli, LfsIntegratesInverseLfsTAlongTheEdgesOfAGivenMesh) {
  const auto tri = dir_ / "tri.poly";
  std::ofstream(tri) << "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
  std::ofstream(dir_ / "t.node") << "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
  std::ofstream(dir_ / "t.ele") << "1 3 0\n1 1 2 3\n";
  const auto r = run("lfs " + tri.string() + " --integrals --gap 0.01 --mesh " + (dir_ / "t").string() + " --out " +
                     (dir_ / "l.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(dir_ / "l.json"));
  const auto& e = j.at("integrals").at("mesh_edges");
  EXPECT_EQ(e.at("edges"), 3);
  EXPECT_EQ(e.at("status"), "converged");
  const double r2 = std::sqrt(2.0);
  const double exact = -4 * r2 * std::log(2 - r2) + 4 * std::log(1 + r2) - 2 * std::log(2.0);
  EXPECT_LE(e.at("lower").get<double>(), exact);
  EXPECT_GE(e.at("upper").get<double>(), exact);
  EXPECT_LE(e.at("upper").get<double>() - e.at("lower").get<double>(), 0.01 * exact * (1 + 1e-9));
  const auto no_integrals = run("lfs " + tri.string() + " --mesh " + (dir_ / "t").string());
  EXPECT_EQ(no_integrals.status, 2) << no_integrals.out;
  EXPECT_NE(no_integrals.out.find("--mesh takes --integrals"), std::string::npos) << no_integrals.out;
  std::ofstream(dir_ / "t.ele") << "1 3 0\n1 1 2 4\n";
  const auto bad = run("lfs " + tri.string() + " --integrals --mesh " + (dir_ / "t").string());
  EXPECT_EQ(bad.status, 2) << bad.out;
}

}  // namespace
