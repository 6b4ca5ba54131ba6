// Golden verify reports (issue #21, requirement 5): the verifier's behaviour frozen before
// verify/ was reorganised into rooms, and held since. For a fixed set of runs -- every engine
// on the three examples and three generator inputs, at its natural κ, with and without the
// event log for the engines that keep one (the generator inputs are Figures 22 and 8 and a
// lake: verified in seconds, unlike the ping-pong and spiral runs whose 400 clustered Steiner
// points make the certified integrals slow) -- the meshes and logs are the engines' own golden
// outputs (tests/engines/golden/, which the engines' golden test keeps byte-identical), and
// the expected verify.json is committed under tests/verify/golden/, one file per run:
//
//   <engine golden case>__<events|noevents>.verify.json
//
// A report is compared after removing what is not a function of the code (the context block,
// every "timings_s" and an integral's "seconds") and the fields added after the freeze (kAddedFields: a report may gain
// fields, it may not change one it had). A change of behaviour on purpose regenerates them:
//
//   DRLAB_UPDATE_GOLDEN=1 build/tests/test_verify_golden
//
// and its commit says which files changed and why (git diff --stat tests/verify/golden).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/core/io.h"
#include "generators/registry.h"
#include "verify/events/event_log.h"
#include "verify/verify.h"

namespace {

namespace fs = std::filesystem;
using drlab::Pslg;
using nlohmann::json;

// Fields a report gained after the freeze (issue #21 and later), at any depth; a field that
// the frozen reports have keeps its value.
const std::set<std::string>& added_fields() {
  static const std::set<std::string> f = {"verdict", "unmet", "verdicts", "sources"};
  return f;
}

// Removes the context block, every "timings_s", every "seconds" and every added field; a path
// inside the source tree (the event log a replay names) is written from the tree's root, so that
// a clone elsewhere compares equal.
void normalise(json& j, bool top = true) {
  if (j.is_string()) {
    const std::string root = std::string(DRLAB_SOURCE_DIR) + "/";
    std::string v = j.get<std::string>();
    const std::size_t at = v.find("/tests/engines/golden/");
    if (v.rfind(root, 0) == 0) v = "$SOURCE/" + v.substr(root.size());
    else if (at != std::string::npos) v = "$SOURCE" + v.substr(at);  // frozen in another clone
    j = v;
    return;
  }
  if (j.is_array()) {
    for (auto& v : j) normalise(v, false);
    return;
  }
  if (!j.is_object()) return;
  if (top) j.erase("context");
  j.erase("timings_s");
  j.erase("seconds");  // a certified integral's wall clock
  for (const std::string& f : added_fields()) j.erase(f);
  for (auto& [k, v] : j.items()) {
    (void)k;
    normalise(v, false);
  }
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Input {
  std::string name;
  Pslg pslg;
};

std::vector<Input> inputs() {
  std::vector<Input> in;
  const fs::path examples = fs::path(DRLAB_SOURCE_DIR) / "examples";
  for (const char* e : {"square-with-hole", "l-shape", "wedge-30"}) {
    in.push_back({e, drlab::read_poly((examples / (std::string(e) + ".poly")).string())});
  }
  // As tests/engines/test_golden.cpp generates them.
  in.push_back({"fan-8", drlab::generators::generate("fan", {{"n", "8"}}, 0).pslg});
  in.push_back({"recursion-2", drlab::generators::generate("recursion-2", {}, 0).pslg});
  in.push_back({"lake-60-s5", drlab::generators::generate("lake", {{"vertices", "60"}, {"islands", "1"}}, 5).pslg});
  return in;
}

struct Engine {
  const char* name;
  const char* kappa;  // as in the engine golden file names (the registry's natural κ)
  bool events;        // keeps an event log
  bool constrained;   // the registry's verify mode
};
constexpr Engine kEngines[] = {
    {"cdt", "20.7", false, true},        {"ruppert", "20.7", true, false},
    {"ruppert-shells", "20.7", true, false}, {"adaptive", "26.45", true, false},
    {"adaptive-shells", "26.45", true, false}, {"miller", "26.45", true, true},
    {"chew", "20.7", true, true},        {"cgal", "20.7", false, true},
};

// The options the main job gives verify for such a run (scripts/main.sh verify_args), with the
// integrals' gap coarse and their time unbounded: the reports are a function of the code.
drlab::verify::Options options_for(const Engine& e, bool with_events) {
  drlab::verify::Options o;
  o.constrained = e.constrained;
  o.engine = e.name;
  o.theorems = {with_events ? "all" : "output"};
  o.integral_gap = 1;
  o.integral_seconds = 1e9;
  o.threads = 1;
  const double kappa = std::stod(e.kappa);
  const std::string n = e.name;
  if (n == "adaptive" || n == "adaptive-shells" || n == "miller") o.kappa_hat_deg = kappa;
  // As drlab verify reads run.json: every ruppert-family engine's κ (the replay re-derives its
  // quality test, issue #22 req 1).
  if (n.rfind("ruppert", 0) == 0) o.kappa_deg = kappa;
  return o;
}

// What drlab verify reads from the run's run.json for the replay (issue #22 req 1), from the
// engine golden run's .report.json: its status (the replay's final state is checked for ok) and
// Chew's h.
void run_facts(const fs::path& report_json, drlab::verify::Options& o) {
  if (!fs::exists(report_json)) return;
  const json r = json::parse(slurp(report_json));
  if (r.contains("status") && r.at("status").is_string()) o.run_status = r.at("status").get<std::string>();
  if (r.contains("engine_report") && r.at("engine_report").contains("h") && r.at("engine_report").at("h").is_number()) {
    o.chew_h = r.at("engine_report").at("h").get<double>();
  }
}

TEST(GoldenReports, VerifyReportsMatchTheFrozenOnes) {
  const fs::path meshes = fs::path(DRLAB_SOURCE_DIR) / "tests" / "engines" / "golden";
  const fs::path dir = fs::path(DRLAB_SOURCE_DIR) / "tests" / "verify" / "golden";
  const bool update = std::getenv("DRLAB_UPDATE_GOLDEN") != nullptr;
  if (update) fs::create_directories(dir);
  std::set<std::string> expected;
  int compared = 0;
  for (const Input& in : inputs()) {
    for (const Engine& e : kEngines) {
      const std::string run = in.name + "__" + e.name + "__k" + e.kappa + "__fifo__none__s400";
      ASSERT_TRUE(fs::exists(meshes / (run + ".node"))) << run;
      const drlab::TriMesh mesh = drlab::read_mesh((meshes / run).string());
      for (const bool with_events : {false, true}) {
        if (with_events && !e.events) continue;
        const std::string name = run + (with_events ? "__events" : "__noevents") + ".verify.json";
        SCOPED_TRACE(name);
        expected.insert(name);
        drlab::verify::Options o = options_for(e, with_events);
        run_facts(meshes / (run + ".report.json"), o);
        drlab::verify::EventLog log;
        if (with_events) {
          log = drlab::verify::read_event_log((meshes / (run + ".events.jsonl")).string());
          o.events = &log;
        }
        json report = json::parse(drlab::verify::verify_mesh(in.pslg, mesh, o).to_json().dump());
        normalise(report);
        if (update) {
          std::ofstream(dir / name, std::ios::binary) << report.dump(1) << "\n";
          continue;
        }
        ASSERT_TRUE(fs::exists(dir / name)) << "missing golden report; regenerate with DRLAB_UPDATE_GOLDEN=1";
        json frozen = json::parse(slurp(dir / name));
        normalise(frozen);
        ++compared;
        if (frozen != report) {
          // The first differing path, for the reader.
          const json patch = json::diff(frozen, report);
          ADD_FAILURE() << "differs from its frozen report: " << patch.dump().substr(0, 2000);
        }
      }
    }
  }
  if (!update) {
    EXPECT_EQ(compared, static_cast<int>(expected.size()));
    // No stale files: every committed report belongs to a listed run.
    for (const auto& f : fs::directory_iterator(dir)) {
      EXPECT_TRUE(expected.count(f.path().filename().string())) << "stale golden report " << f.path().filename();
    }
  }
}

}  // namespace
