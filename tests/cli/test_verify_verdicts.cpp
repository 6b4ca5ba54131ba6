// drlab verify's verdicts as a user reads them (issue #21): one verdict per check, printed first,
// full names, a count line that adds up; n/a naming its hypothesis, where and the witness; a
// verifier that reads the run.json beside the mesh; `--list-checks` and the docs' table
// generated from the one registry.
#include <gtest/gtest.h>

#include "tests/cli/cli_support.h"
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "engine/core/io.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using namespace drlab::cli_tests;  // tests/cli/cli_support.h

Result run(const std::string& args) { return run_command(std::string(DRLAB_BINARY) + " " + args + " 2>&1"); }
// stdout only.
Result run_out(const std::string& args) {
  return run_command(std::string(DRLAB_BINARY) + " " + args + " 2>/dev/null");
}

class Verdicts : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("drlab_verdicts_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string example(const std::string& name) const {
    return (fs::path(DRLAB_SOURCE_DIR) / "examples" / name).string();
  }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

const std::set<std::string> kWords = {"holds", "FAILS", "n/a", "measured", "undecided"};

// The text report: (verdict, name) per line, and the count line.
struct Text {
  std::vector<std::pair<std::string, std::string>> lines;
  std::string count_line;
};
Text parse_text(const std::string& out) {
  Text t;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("verify: ", 0) == 0) {
      t.count_line = line;
      continue;
    }
    std::istringstream ls(line);
    std::string word, name;
    ls >> word >> name;
    if (!word.empty()) t.lines.emplace_back(word, name);
  }
  return t;
}

// A w x 1 rectangle: Assumption 5.4.1 holds at its corners exactly when w is a power of two.
std::string rectangle(const fs::path& file, double w) {
  std::ofstream o(file);
  o.precision(17);
  o << "4 2 0 0\n1 0 0\n2 " << w << " 0\n3 " << w << " 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n";
  return file.string();
}

TEST_F(Verdicts, EveryCheckEndsInOneVerdictPrintedFirstAndTheCountLineAddsUp) {
  ASSERT_EQ(run("mesh " + example("l-shape.poly") + " --engine adaptive-shells --events --out " + p("run")).status, 0);
  const Result r = run_out("verify " + example("l-shape.poly") + " " + p("run/mesh") + " --theorems all --out " +
                           p("report.json"));
  EXPECT_EQ(r.status, 0) << r.out;
  const Text t = parse_text(r.out);
  ASSERT_GT(t.lines.size(), 30u) << r.out;
  std::map<std::string, int> n;
  for (const auto& [word, name] : t.lines) {
    EXPECT_TRUE(kWords.count(word)) << "a line that does not start with a verdict: " << word << " " << name;
    ++n[word];
  }
  EXPECT_EQ(n.count("PASS"), 0u);
  // The count line is the sum of the lines, verdict by verdict.
  const std::regex count(R"(verify: (\d+) holds?, (\d+) fails?, (\d+) n/a.*, (\d+) measured, (\d+) undecided)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(t.count_line, m, count)) << t.count_line;
  EXPECT_EQ(std::stoi(m[1]), n["holds"]);
  EXPECT_EQ(std::stoi(m[2]), n["FAILS"]);
  EXPECT_EQ(std::stoi(m[3]), n["n/a"]);
  EXPECT_EQ(std::stoi(m[4]), n["measured"]);
  EXPECT_EQ(std::stoi(m[5]), n["undecided"]);
  // Names in full: every check of the JSON report appears by its whole name, once.
  const json j = json::parse(slurp(p("report.json")));
  ASSERT_EQ(j.at("checks").size(), t.lines.size());
  for (std::size_t i = 0; i < t.lines.size(); ++i) {
    EXPECT_EQ(t.lines[i].second, j.at("checks")[i].at("name").get<std::string>());
    EXPECT_EQ(t.lines[i].first, j.at("checks")[i].at("verdict").get<std::string>());
  }
  EXPECT_EQ(j.at("verdicts").at("n/a").get<int>(), n["n/a"]);
  // An n/a is not a pass of the claim: it names the hypothesis and what it requires.
  for (const json& c : j.at("checks")) {
    if (c.at("verdict") != "n/a") continue;
    EXPECT_FALSE(c.at("unmet").at("hypothesis").get<std::string>().empty()) << c.dump();
    EXPECT_FALSE(c.at("unmet").at("requires").get<std::string>().empty()) << c.dump();
  }
}

TEST_F(Verdicts, TheVerifierReadsTheRunBesideTheMeshAndFlagsWin) {
  ASSERT_EQ(run("mesh " + example("wedge-30.poly") + " --engine adaptive --min-angle 20 --events --out " + p("run")).status,
            0);
  ASSERT_EQ(run_out("verify " + example("wedge-30.poly") + " " + p("run/mesh") + " --theorems all --out " + p("a.json"))
                .status,
            0);
  const json a = json::parse(slurp(p("a.json")));
  const json& src = a.at("setup").at("sources");
  EXPECT_EQ(src.at("engine"), p("run/run.json"));
  EXPECT_EQ(src.at("kappa_hat_deg"), p("run/run.json"));
  EXPECT_EQ(src.at("events"), p("run/run.json"));
  EXPECT_EQ(a.at("setup").at("options").at("engine"), "adaptive");
  EXPECT_EQ(a.at("setup").at("options").at("kappa_hat_deg"), 20.0);
  EXPECT_EQ(a.at("setup").at("options").at("events"), true);
  // No check asks for a flag the run.json answers.
  for (const json& c : a.at("checks")) {
    const std::string s = c.at("summary");
    EXPECT_EQ(s.find("give --kappa-hat"), std::string::npos) << c.at("name");
    if (c.at("verdict") == "n/a") EXPECT_NE(c.at("unmet").at("hypothesis"), "kappa-hat") << c.dump();
  }
  // A flag overrides run.json, and the report says so.
  ASSERT_EQ(run_out("verify " + example("wedge-30.poly") + " " + p("run/mesh") +
                    " --theorems output --engine ruppert --kappa 20 --out " + p("b.json"))
                .status,
            0);
  const json b = json::parse(slurp(p("b.json")));
  EXPECT_EQ(b.at("setup").at("sources").at("engine"), "--engine");
  EXPECT_EQ(b.at("setup").at("options").at("engine"), "ruppert");
  // --out is optional: the text report alone.
  const Result t = run_out("verify " + example("wedge-30.poly") + " " + p("run/mesh"));
  EXPECT_EQ(t.status, 0);
  EXPECT_NE(t.out.find("verify: "), std::string::npos) << t.out;
}

TEST_F(Verdicts, AFailedInputAssumptionNamesTheVertexAndTheSegmentsWhereItFails) {
  // A 3 x 1 rectangle: at every corner the two segments' lengths are 3 and 1, not equal up to a
  // power of two, so Assumption 5.4.1 fails; the witness must be a pair that really fails.
  const std::string in = rectangle(dir_ / "r3.poly", 3);
  ASSERT_EQ(run("mesh " + in + " --engine adaptive --min-angle 20 --events --out " + p("r3")).status, 0);
  ASSERT_EQ(run_out("verify " + in + " " + p("r3/mesh") + " --theorems all --out " + p("v3.json")).status, 0);
  const json v = json::parse(slurp(p("v3.json")));
  const drlab::Pslg g = drlab::read_poly(in);
  const auto len = [&](int s) {
    const auto& a = g.points[g.segments[s].a];
    const auto& b = g.points[g.segments[s].b];
    return std::hypot(a.x - b.x, a.y - b.y);
  };
  int found = 0;
  for (const json& c : v.at("checks")) {
    if (c.at("name") != "theorem-5.4.4" && c.at("name") != "lemma-5.4.3") continue;
    // Lemma 5.4.3 still measures without the assumption; Theorem 5.4.4 says nothing.
    EXPECT_EQ(c.at("verdict"), c.at("name") == "lemma-5.4.3" ? "measured" : "n/a") << c.dump();
    const json& u = c.at("unmet");
    EXPECT_EQ(u.at("hypothesis"), "Assumption 5.4.1") << u.dump();
    ASSERT_TRUE(u.at("witness").is_object()) << u.dump();
    const int vertex = u.at("witness").at("vertex").get<int>() - g.first_index;
    const int s0 = u.at("witness").at("segments")[0].get<int>() - g.first_index;
    const int s1 = u.at("witness").at("segments")[1].get<int>() - g.first_index;
    // The two segments share the named vertex, and their length ratio is not a power of two.
    for (int s : {s0, s1}) {
      EXPECT_TRUE(static_cast<int>(g.segments[s].a) == vertex || static_cast<int>(g.segments[s].b) == vertex);
    }
    const double l = std::log2(len(s0) / len(s1));
    EXPECT_GT(std::abs(l - std::round(l)), 1e-3) << u.dump();
    EXPECT_NE(u.at("where").get<std::string>().find("vertex"), std::string::npos) << u.dump();
    ++found;
  }
  EXPECT_EQ(found, 2);
  // A 2 x 1 rectangle meets the assumption exactly: Theorem 5.4.4 then decides.
  const std::string in2 = rectangle(dir_ / "r2.poly", 2);
  ASSERT_EQ(run("mesh " + in2 + " --engine adaptive --min-angle 20 --events --out " + p("r2")).status, 0);
  ASSERT_EQ(run_out("verify " + in2 + " " + p("r2/mesh") + " --theorems all --out " + p("v2.json")).status, 0);
  const json v2 = json::parse(slurp(p("v2.json")));
  bool decided = false;
  for (const json& c : v2.at("checks")) {
    if (c.at("name") == "theorem-5.4.4") decided = c.at("verdict") == "holds" || c.at("verdict") == "FAILS";
    if (c.at("verdict") == "n/a") EXPECT_NE(c.at("unmet").at("hypothesis"), "Assumption 5.4.1") << c.dump();
  }
  EXPECT_TRUE(decided);
}

TEST_F(Verdicts, OnlyAFailureExitsOneAndTheTheoremsThenSayWhichMeshCheckFailed) {
  ASSERT_EQ(run("mesh " + example("l-shape.poly") + " --engine ruppert --out " + p("run")).status, 0);
  // Move the last vertex: the mesh no longer covers the domain exactly.
  drlab::TriMesh m = drlab::read_mesh(p("run/mesh"));
  m.points.back().x += 0.01;
  drlab::write_mesh(p("bad"), m, "moved");
  const Result r = run_out("verify " + example("l-shape.poly") + " " + p("bad") + " --engine ruppert --kappa 20.7 "
                           "--theorems output --out " + p("bad.json"));
  EXPECT_EQ(r.status, 1) << r.out;
  const json j = json::parse(slurp(p("bad.json")));
  int fails = 0, na_mesh = 0;
  for (const json& c : j.at("checks")) {
    fails += c.at("verdict") == "FAILS";
    if (c.at("verdict") == "n/a" && c.at("unmet").at("hypothesis") == "mesh: conforming Delaunay") {
      ++na_mesh;
      EXPECT_FALSE(c.at("unmet").at("witness").is_null()) << c.dump();
      EXPECT_NE(c.at("unmet").at("where").get<std::string>().find("check failed"), std::string::npos);
    }
  }
  EXPECT_GT(fails, 0);
  EXPECT_GE(na_mesh, 3);  // corollary-2.5.7, mitchell-11, section-7.4-optimality
  EXPECT_NE(r.out.find("FAILED"), std::string::npos) << r.out;
}

// A split point moved one ulp off its segment: conformality still passes (its tolerance is for
// the engines' rounded split points), but a theorem about a conforming mesh gets no verdict
// (mesh: chains exact). The line shows the measurement, the decision it would have had, and
// why there is none; on the unmoved mesh (axis-parallel segments: exact midpoints) it holds.
TEST_F(Verdicts, ASplitPointAnUlpOffItsSegmentLeavesTheTheoremsMeasuredWithTheirMeasurement) {
  ASSERT_EQ(run("mesh " + example("l-shape.poly") + " --engine ruppert --out " + p("run")).status, 0);
  const std::string checks = " --engine ruppert --kappa 20.7 --theorems lemma-2.5.6,mitchell-11";
  const Result exact = run_out("verify " + example("l-shape.poly") + " " + p("run/mesh") + checks);
  ASSERT_EQ(exact.status, 0) << exact.out;
  EXPECT_NE(exact.out.find("holds     mitchell-11"), std::string::npos) << exact.out;
  EXPECT_NE(exact.out.find("holds     lemma-2.5.6"), std::string::npos) << exact.out;
  // A split point of the bottom segment (0,0)-(2,0), one ulp below it.
  drlab::TriMesh m = drlab::read_mesh(p("run/mesh"));
  std::size_t moved = m.points.size();
  for (std::size_t v = 8; v < m.points.size(); ++v) {
    if (m.points[v].y == 0 && m.points[v].x > 0 && m.points[v].x < 2) {
      moved = v;
      break;
    }
  }
  ASSERT_LT(moved, m.points.size());
  m.points[moved].y = -std::nextafter(0.0, 1.0);  // below: above it breaks a cocircular tie the wrong way
  drlab::write_mesh(p("off"), m, "a split point one ulp off its segment");
  const Result off = run_out("verify " + example("l-shape.poly") + " " + p("off") + checks + " --out " + p("off.json"));
  EXPECT_EQ(off.status, 0) << off.out;
  EXPECT_NE(off.out.find("holds     conformality"), std::string::npos) << off.out;
  for (const char* name : {"mitchell-11", "lemma-2.5.6"}) {
    const std::size_t at = off.out.find(std::string("measured  ") + name);
    ASSERT_NE(at, std::string::npos) << off.out;
    const std::string line = off.out.substr(at, off.out.find('\n', at) - at);
    EXPECT_NE(line.find("[if applicable: holds]; no verdict: requires every input segment exactly a union"),
              std::string::npos)
        << line;
    EXPECT_NE(line.find("1 chain vertex(es) off their input segment"), std::string::npos) << line;
    EXPECT_EQ(line.find("holds;"), std::string::npos) << line;  // no verdict word inside the measurement
  }
  const json j = json::parse(slurp(p("off.json")));
  for (const json& c : j.at("checks")) {
    if (c.at("name") != "mitchell-11") continue;
    EXPECT_EQ(c.at("verdict"), "measured");
    EXPECT_EQ(c.at("unmet").at("hypothesis"), "mesh: chains exact");
    EXPECT_EQ(c.at("details").at("verdict_if_applicable"), "holds");
  }
}

TEST_F(Verdicts, AHullAndBoxRunVerifiedAgainstItsInputPointsToDomainPoly) {
  ASSERT_EQ(run("mesh " + example("wedge-30.poly") + " --engine ruppert --domain hull --box 0.5 --out " + p("run")).status,
            0);
  const Result wrong = run("verify " + example("wedge-30.poly") + " " + p("run/mesh"));
  EXPECT_EQ(wrong.status, 2) << wrong.out;
  EXPECT_NE(wrong.out.find("domain.poly"), std::string::npos) << wrong.out;
  EXPECT_EQ(wrong.out.find("complex"), std::string::npos) << "no defects reported: " << wrong.out;
  const Result right = run("verify " + p("run/domain.poly") + " " + p("run/mesh"));
  EXPECT_EQ(right.status, 0) << right.out;
}

TEST_F(Verdicts, ListChecksIsTheRegistryAndNamesEveryCheckOfAFullReport) {
  ASSERT_EQ(run("mesh " + example("square-with-hole.poly") + " --engine ruppert --events --out " + p("run")).status, 0);
  ASSERT_EQ(run_out("verify " + example("square-with-hole.poly") + " " + p("run/mesh") + " --theorems all --out " +
                    p("r.json"))
                .status,
            0);
  const json report = json::parse(slurp(p("r.json")));
  const Result list = run_out("verify --list-checks --json");
  ASSERT_EQ(list.status, 0);
  const json rows = json::parse(list.out).at("checks");
  ASSERT_EQ(rows.size(), report.at("checks").size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& row = rows[i];
    const json& c = report.at("checks")[i];
    EXPECT_EQ(row.at("name"), c.at("name"));
    EXPECT_FALSE(row.at("thesis").get<std::string>().empty());
    EXPECT_FALSE(row.at("quantity").get<std::string>().empty());
    EXPECT_TRUE(fs::exists(fs::path(DRLAB_SOURCE_DIR) / row.at("file").get<std::string>())) << row.at("file");
    // The report's n/a and measured name a hypothesis of their row.
    if (c.at("verdict") == "n/a" || c.at("verdict") == "measured") {
      std::set<std::string> names;
      for (const json& h : row.at("hypotheses")) names.insert(h.at("name"));
      EXPECT_TRUE(names.count(c.at("unmet").at("hypothesis").get<std::string>()))
          << c.at("name") << ": " << c.at("unmet").dump();
    }
  }
  // The docs' table is the generated one.
  const std::string md = run_out("verify --list-checks --markdown").out;
  const std::string doc = slurp(fs::path(DRLAB_SOURCE_DIR) / "docs" / "theorem-checks.md");
  EXPECT_NE(doc.find(md), std::string::npos)
      << "docs/theorem-checks.md's check table is not `drlab verify --list-checks --markdown`; paste this:\n"
      << md;
}

}  // namespace

// Lemma 2.5.4's hypothesis kappa < arcsin(1/(2 rho sqrt 2)), decided on the enclosure of C2's
// denominator (verify/hypotheses/constants_enclosed.h): on an equilateral triangle (rho = 1 by
// both routes, Assumptions 3.2.1 and 3.3.3 hold) at kappa the double nearest the limit
// 20.7048...°, it is within the rounding, and lemma-2.5.4 and corollary-2.5.7 are undecided
// (the double formulas gave them a verdict there); 6e-12 degrees below, both hold.
TEST_F(Verdicts, KappaWithinRoundingOfLemma254sLimitIsUndecidedAndBelowItHolds) {
  {
    std::ofstream o(p("tri.poly"));
    o << "3 2 0 0\n1 0 0\n2 1 0\n3 0.5 0.8660254037844386\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
  }
  for (const auto& [kappa, verdict] : {std::pair<const char*, const char*>{"20.704811054635424", "undecided"},
                                       std::pair<const char*, const char*>{"20.70481105463", "holds"}}) {
    SCOPED_TRACE(kappa);
    const std::string dir = p(std::string("run-") + verdict);
    ASSERT_EQ(run("mesh " + p("tri.poly") + " --engine ruppert --min-angle " + kappa + " --events --out " + dir).status, 0);
    const Result v = run_out("verify " + dir + "/domain.poly " + dir + "/mesh --events " + dir +
                             "/events.jsonl --theorems lemma-2.5.4,corollary-2.5.7 --out " + dir + "/v.json");
    ASSERT_EQ(v.status, 0) << v.out;  // no check FAILS
    const json j = json::parse(slurp(dir + "/v.json"));
    std::size_t seen = 0;
    for (const json& c : j.at("checks")) {
      if (c.at("name") != "lemma-2.5.4" && c.at("name") != "corollary-2.5.7") continue;
      ++seen;
      EXPECT_EQ(c.at("verdict"), verdict) << c.dump(1);
      EXPECT_EQ(c.at("details").contains("hypothesis_undecided"), std::string(verdict) == "undecided") << c.dump(1);
      for (const json& r : c.at("details").at("routes")) EXPECT_TRUE(r.at("assumption_holds").get<bool>());
    }
    EXPECT_EQ(seen, 2u);
  }
}

// corollary-5.6.1-counts says n/a, naming the hypothesis and where it fails, on a ruppert mesh
// (no kappa-hat anywhere) and on an adaptive run of the L-shape (Assumption 5.4.1 fails: its
// convex hull's boundary is not a union of segments); on the unit square's adaptive run (where
// every hypothesis holds) it decides, and holds.
TEST_F(Verdicts, Corollary561CountsIsNotApplicableNamingItsHypothesisAndDecidesWhereTheyHold) {
  {
    std::ofstream o(p("square.poly"));
    o << "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n";
  }
  struct Case {
    std::string input, engine, options, verdict, hypothesis;
  };
  for (const Case& c : {Case{example("l-shape.poly"), "ruppert", "", "n/a", "kappa-hat"},
                        Case{example("l-shape.poly"), "adaptive", "", "n/a", "Assumption 5.4.1"},
                        Case{p("square.poly"), "adaptive", " --max-area 0.01", "holds", ""}}) {
    SCOPED_TRACE(c.engine + " on " + c.input);
    const std::string dir = p("run-" + c.engine + "-" + std::to_string(c.input.size()));
    ASSERT_EQ(run("mesh " + c.input + " --engine " + c.engine + c.options + " --out " + dir).status, 0);
    const Result v =
        run_out("verify " + c.input + " " + dir + "/mesh --theorems corollary-5.6.1-counts --out " + dir + "/v.json");
    ASSERT_EQ(v.status, 0) << v.out;
    const json j = json::parse(slurp(dir + "/v.json"));
    bool seen = false;
    for (const json& k : j.at("checks")) {
      if (k.at("name") != "corollary-5.6.1-counts") continue;
      seen = true;
      EXPECT_EQ(k.at("verdict"), c.verdict) << k.dump(1);
      if (c.verdict == "n/a") {
        EXPECT_EQ(k.at("unmet").at("hypothesis"), c.hypothesis) << k.dump(1);
        EXPECT_FALSE(k.at("unmet").at("where").get<std::string>().empty());
      } else {
        EXPECT_FALSE(k.contains("unmet") && !k.at("unmet").is_null()) << k.dump(1);
        EXPECT_EQ(k.at("details").at("midpoints").at("verdict"), "holds");
      }
    }
    EXPECT_TRUE(seen);
  }
}
