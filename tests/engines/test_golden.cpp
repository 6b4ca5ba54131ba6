// Golden engine outputs: for a fixed set of inputs (the examples, every thesis figure the
// generators draw, seeded random inputs) × every engine × the options that change behaviour
// (κ, --order, an augmenter), the expected mesh (.node, .ele, .poly), event log (.events.jsonl,
// refinement engines) and the deterministic part of the engine report (.report.json: status,
// counts, diagnostics; timings removed) are committed under tests/engines/golden/, one file
// set per case, named by the whole option tuple (as artem-ogre/CDT names its expected files):
//
//   <input>__<engine>__k<κ>__<order>__<augment>__s<max Steiner points>.<ext>
//
// A refactor that is meant to keep behaviour keeps every file byte-identical; a change that
// alters behaviour on purpose regenerates them with the explicit switch
//
//   DRLAB_UPDATE_GOLDEN=1 build/tests/test_engines --gtest_filter='Golden*'
//
// and its commit says which files changed and why (git diff --stat tests/engines/golden).
// Runs are bounded by a Steiner-point budget, never by time, so that the outputs are a
// function of the code alone.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/core/io.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "generators/registry.h"

namespace {

namespace fs = std::filesystem;
using drlab::Pslg;
using drlab::engines::EngineOptions;

struct GoldenInput {
  std::string name;
  Pslg pslg;
};

std::vector<GoldenInput> golden_inputs() {
  std::vector<GoldenInput> in;
  const fs::path examples = fs::path(DRLAB_SOURCE_DIR) / "examples";
  for (const char* e : {"square-with-hole", "l-shape", "wedge-30"}) {
    in.push_back({e, drlab::read_poly((examples / (std::string(e) + ".poly")).string())});
  }
  const auto gen = [&](const std::string& label, const std::string& family,
                       const std::map<std::string, std::string>& set, std::uint64_t seed) {
    in.push_back({label, drlab::generators::generate(family, set, seed).pslg});
  };
  // Every figure of the thesis the generators draw, at their defaults unless that is too
  // large for a golden file (fan, lake).
  gen("ping-pong", "ping-pong", {}, 0);                                 // Figure 5
  gen("spiral", "spiral", {}, 0);                                       // Figure 6
  gen("recursion-1", "recursion-1", {}, 0);                             // Figure 7
  gen("recursion-1-s0mid", "recursion-1", {{"s0_midpoint", "true"}}, 0);
  gen("recursion-2", "recursion-2", {}, 0);                             // Figure 8
  gen("fan-8", "fan", {{"n", "8"}}, 0);                                 // Figure 22
  gen("sliver-pair", "sliver-pair", {}, 0);                             // Figure 29
  gen("augment-demo", "augment-demo", {}, 0);                           // Figures 16, 18
  gen("lake-60-s5", "lake", {{"vertices", "60"}, {"islands", "1"}}, 5); // Figures 1, 30
  gen("spiral-mesh-6", "spiral-mesh", {}, 0);                           // Figure 35 (its edges)
  // Seeded random inputs.
  gen("random-polygon-s3", "random-polygon", {{"vertices", "24"}, {"holes", "1"}}, 3);
  gen("random-segments-s4", "random-segments", {{"count", "10"}}, 4);
  gen("small-angle-fan-s2", "small-angle-fan", {{"m", "4"}}, 2);
  return in;
}

struct GoldenCase {
  std::string input;
  std::string engine;
  double kappa;
  std::string order = "fifo";
  std::string augment = "none";
  std::uint64_t max_steiner = 400;

  [[nodiscard]] std::string name() const {
    char k[32];
    std::snprintf(k, sizeof k, "%g", kappa);
    return input + "__" + engine + "__k" + k + "__" + order + "__" + augment + "__s" + std::to_string(max_steiner);
  }
};

bool has_event_log(const std::string& engine) { return drlab::engines::find_engine(engine)->event_log; }

// κ as the engine is normally run (the registry's value its theorem is stated for): 20.7°
// for Ruppert's bound, κ̂ = 26.45° for the adaptive engines (§5.5).
double natural_kappa(const std::string& engine) {
  return drlab::engines::find_engine(engine)->natural_min_angle_deg;
}

std::vector<GoldenCase> golden_cases(const std::vector<GoldenInput>& inputs) {
  std::vector<GoldenCase> cases;
  // Every input × every engine at its natural κ.
  for (const auto& in : inputs) {
    for (const auto& row : drlab::engines::engine_registry()) {
      cases.push_back({in.name, std::string(row.name), row.natural_min_angle_deg});
    }
  }
  // κ: Ruppert's loop on both sides of its 30° threshold and at a small angle; the adaptive
  // engines below and above their usual κ̂.
  for (const char* in : {"ping-pong", "recursion-2", "l-shape", "random-polygon-s3", "lake-60-s5"}) {
    for (double k : {5.0, 30.0, 33.0}) cases.push_back({in, "ruppert", k});
    for (double k : {15.0, 32.0}) {
      cases.push_back({in, "adaptive-shells", k});
      cases.push_back({in, "miller", k});
    }
    cases.push_back({in, "cgal", 30.0});
  }
  // --order: every queue for every engine of the loop (those that log events).
  for (const char* in : {"square-with-hole", "wedge-30", "spiral", "random-segments-s4", "lake-60-s5"}) {
    for (const char* order : {"lifo", "worst-first", "shortest-edge"}) {
      for (const auto& row : drlab::engines::engine_registry()) {
        if (row.event_log) cases.push_back({in, std::string(row.name), row.natural_min_angle_deg, order});
      }
    }
  }
  // Chapter IV augmenters in front of every engine that accepts one.
  for (const char* in : {"augment-demo", "ping-pong", "small-angle-fan-s2", "lake-60-s5"}) {
    for (const char* aug : {"bra", "bra-all", "fsa", "fsa-all"}) {
      for (const char* e : {"adaptive", "ruppert", "cdt"}) cases.push_back({in, e, natural_kappa(e), "fifo", aug});
    }
    cases.push_back({in, "adaptive-shells", 26.45, "fifo", "fsa"});
    cases.push_back({in, "miller", 26.45, "fifo", "bra"});
    cases.push_back({in, "cgal", 20.7, "fifo", "bra-all"});
  }
  return cases;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Removes every "timings_s" member: the one part of a report that is not a function of the code.
void strip_timings(nlohmann::json& j) {
  if (!j.is_object()) return;
  j.erase("timings_s");
  for (auto& [k, v] : j.items()) {
    (void)k;
    strip_timings(v);
  }
}

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("drlab_golden_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The files one case produces: extension -> bytes.
std::map<std::string, std::string> run_case(const GoldenCase& c, const Pslg& input, const fs::path& scratch) {
  EngineOptions o;
  o.engine = drlab::engines::engine_id(c.engine);
  o.min_angle_deg = c.kappa;
  o.order = c.order;
  o.augment = drlab::engines::parse_augmenter(c.augment);
  o.max_steiner = c.max_steiner;
  o.time_limit_s = 1e6;  // never the reason a golden run stops
  std::ostringstream events;
  if (has_event_log(c.engine)) o.events = &events;
  drlab::engines::EngineRun run = drlab::engines::run_engine(input, o);
  std::map<std::string, std::string> files;
  const std::string prefix = (scratch / "mesh").string();
  drlab::write_mesh(prefix, run.mesh, "drlab golden " + c.name());
  for (const char* ext : {".node", ".ele", ".poly"}) files[ext] = slurp(prefix + ext);
  if (has_event_log(c.engine)) files[".events.jsonl"] = events.str();
  nlohmann::json report = run.report;
  strip_timings(report);
  files[".report.json"] = nlohmann::json{{"status", to_string(run.status)}, {"engine_report", report}}.dump(1) + "\n";
  return files;
}

TEST(Golden, EngineOutputsMatchTheCommittedFiles) {
  const fs::path dir = fs::path(DRLAB_SOURCE_DIR) / "tests" / "engines" / "golden";
  const bool update = std::getenv("DRLAB_UPDATE_GOLDEN") != nullptr;
  const auto inputs = golden_inputs();
  std::map<std::string, const Pslg*> by_name;
  for (const auto& in : inputs) by_name[in.name] = &in.pslg;
  const auto cases = golden_cases(inputs);
  TempDir scratch;
  std::set<std::string> expected_files;
  std::set<std::string> names;
  int mismatched = 0;
  if (update) fs::create_directories(dir);
  for (const GoldenCase& c : cases) {
    const std::string name = c.name();
    ASSERT_TRUE(names.insert(name).second) << "case listed twice: " << name;
    ASSERT_TRUE(by_name.count(c.input)) << c.input;
    SCOPED_TRACE(name);
    const auto files = run_case(c, *by_name.at(c.input), scratch.path());
    for (const auto& [ext, bytes] : files) {
      const std::string file = name + ext;
      expected_files.insert(file);
      if (update) {
        std::ofstream(dir / file, std::ios::binary) << bytes;
        continue;
      }
      if (!fs::exists(dir / file)) {
        ADD_FAILURE() << "missing golden file " << file << "; regenerate with DRLAB_UPDATE_GOLDEN=1";
        ++mismatched;
        continue;
      }
      if (slurp(dir / file) != bytes) {
        ++mismatched;
        ADD_FAILURE() << "differs from its golden file: " << file;
      }
    }
  }
  // No stale files: every committed golden file belongs to a listed case.
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    if (expected_files.count(f) == 0) {
      if (update) {
        fs::remove(entry.path());
      } else {
        ADD_FAILURE() << "golden file of no listed case: " << f;
      }
    }
  }
  std::printf("[ golden  ] %zu cases, %zu files, %d mismatched\n", cases.size(), expected_files.size(), mismatched);
}

// The golden set covers what it claims: every engine, every order, every augmenter, and
// runs that end in each status, so that a change to any of them shows up in a file.
TEST(Golden, CasesCoverEveryEngineOrderAugmenterAndStatus) {
  const auto cases = golden_cases(golden_inputs());
  std::set<std::string> engines, orders, augments;
  for (const auto& c : cases) {
    engines.insert(c.engine);
    orders.insert(c.order);
    augments.insert(c.augment);
  }
  for (const auto& e : drlab::engines::engine_registry()) EXPECT_TRUE(engines.count(std::string(e.name))) << e.name;
  EXPECT_EQ(orders, (std::set<std::string>{"fifo", "lifo", "worst-first", "shortest-edge"}));
  EXPECT_EQ(augments, (std::set<std::string>{"none", "bra", "bra-all", "fsa", "fsa-all"}));
  const fs::path dir = fs::path(DRLAB_SOURCE_DIR) / "tests" / "engines" / "golden";
  std::set<std::string> statuses;
  for (const auto& c : cases) {
    const fs::path f = dir / (c.name() + ".report.json");
    if (!fs::exists(f)) continue;
    statuses.insert(nlohmann::json::parse(slurp(f)).at("status").get<std::string>());
  }
  EXPECT_TRUE(statuses.count("ok"));
  EXPECT_TRUE(statuses.count("budget-exhausted"));
  EXPECT_TRUE(statuses.count("precision-floor"));
}

}  // namespace
