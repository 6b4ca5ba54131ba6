// drlab.search-config/1 (experiments/search/config.cpp): what a valid configuration becomes, and
// every wrong field reported with the file, the line and its JSON pointer, all at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/core/diagnostics.h"
#include "experiments/search/search.h"

namespace drlab::search {
namespace {

Known known() {
  Known k;
  k.engines = {"ruppert", "adaptive", "cdt"};
  k.families = {"recursion-1", "ping-pong"};
  k.checks = {"lemma-2.5.6", "theorem-4.2.2", "lemma-5.4.3"};
  k.event_checks = {"lemma-5.4.3"};
  return k;
}

// `s` with its first `from` replaced by `to` (the test fails when there is none).
std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.substr(0, at) + to + s.substr(at + from.size());
}

std::string errors_of(const std::string& text) {
  try {
    parse_config(text, "s.json", known());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kThreshold = R"({
  "schema": "drlab.search-config/1",
  "name": "kappa",
  "objective": {"metric": "terminates-up-to", "coordinate": "options.min_angle"},
  "input": {"generator": "recursion-1", "params": {"s0_midpoint": false}},
  "engine": "ruppert",
  "options": {"min_angle": {"low": 2, "high": 20.7, "step": 0.5}, "max_steiner": 20000},
  "optimiser": {"seed": 4, "local": {"method": "sbplx", "restarts": 2, "max_evaluations": 30}}
})";

TEST(SearchConfig, AThresholdSearchOverAnOption) {
  const Config c = parse_config(kThreshold, "s.json", known());
  EXPECT_EQ(c.name, "kappa");
  EXPECT_EQ(c.objective.metric, "terminates-up-to");
  EXPECT_TRUE(c.objective.maximise);  // the largest kappa that terminates
  ASSERT_EQ(c.coordinates.size(), 1u);
  EXPECT_EQ(c.coordinates[0].label(), "options.min_angle");
  EXPECT_EQ(c.options, (nlohmann::json{{"max_steiner", 20000}}));
  EXPECT_EQ(c.params, (nlohmann::json{{"s0_midpoint", false}}));
  EXPECT_EQ(c.plan.seed, 4u);
  EXPECT_TRUE(c.plan.global.method.empty());
  EXPECT_EQ(c.plan.local.method, "sbplx");
  EXPECT_EQ(c.plan.local.runs, 2u);
  EXPECT_EQ(c.plan.local.budget.max_evaluations, 30u);
  // Not a check objective: nothing verified unless asked.
  EXPECT_EQ(c.checks["verify"], false);
  EXPECT_EQ(c.hash.size(), 16u);
}

TEST(SearchConfig, ACoordinateSnapsToItsGridInsideItsBounds) {
  Coordinate k;
  k.low = 2;
  k.high = 20.7;
  k.step = 0.5;
  EXPECT_EQ(k.snap(2.26), 2.5);
  EXPECT_EQ(k.snap(2.24), 2.0);
  EXPECT_EQ(k.snap(25), 20.5);  // the last grid point inside
  EXPECT_EQ(k.snap(-3), 2.0);
  k.step = 0;
  EXPECT_EQ(k.snap(3.14159), 3.14159);
  k.low = 3;
  k.high = 12;
  k.step = 1;
  EXPECT_TRUE(k.integral());
}

TEST(SearchConfig, AVertexSearchOverASeedInputAndACheckObjective) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "search-config-vertex";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tri.poly") << "3 2 0 0\n1 -1 0\n2 1 0\n3 0 1.5\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n";
  const std::string text = R"({
    "schema": "drlab.search-config/1", "name": "apex",
    "objective": {"check": "lemma-2.5.6", "value": "/worst/distance_over_d1", "goal": "maximise",
                  "constant": {"value": 1.4142135623730951, "what": "sqrt 2"}},
    "input": {"file": "tri.poly", "vertices": {"2": {"x": {"low": -0.5, "high": 0.5}, "y": {"low": 0.5, "high": 2}}}},
    "engine": "ruppert", "options": {"min_angle": 20},
    "optimiser": {"global": {"method": "crs2", "runs": 2, "max_evaluations": 40}}
  })";
  std::ofstream((dir / "s.json")) << text;
  const Config c = load_config((dir / "s.json").string(), known());
  ASSERT_EQ(c.coordinates.size(), 2u);
  EXPECT_EQ(c.coordinates[0].label(), "vertices.2.x");
  EXPECT_EQ(c.coordinates[1].label(), "vertices.2.y");
  EXPECT_EQ(c.seed_input.points.size(), 3u);
  EXPECT_EQ(c.objective.pointer, "/worst/distance_over_d1");
  ASSERT_TRUE(c.objective.constant.has_value());
  // The objective's check is verified (an output check: no event log).
  EXPECT_EQ(c.checks["verify"], true);
  EXPECT_EQ(c.checks["theorems"], nlohmann::json::array({"lemma-2.5.6"}));
  EXPECT_EQ(c.checks["events"], false);
}

TEST(SearchConfig, APerEventCheckTurnsTheEventLogOnAndRefusesItOff) {
  const std::string base = R"({"schema": "drlab.search-config/1", "name": "e",
    "objective": {"check": "lemma-5.4.3", "goal": "maximise"},
    "input": {"generator": "ping-pong", "params": {"angle": {"low": 5, "high": 50}}},
    "engine": "adaptive", EVENTS
    "optimiser": {"local": {"method": "bobyqa", "max_evaluations": 10}}})";
  const std::string on = replaced(base, "EVENTS", "");
  const Config c = parse_config(on, "s.json", known());
  EXPECT_EQ(c.checks["events"], true);
  EXPECT_EQ(c.checks["theorems"], nlohmann::json::array());  // the per-event checks run under "events"
  const std::string off = replaced(base, "EVENTS", "\"checks\": {\"events\": false},");
  EXPECT_NE(errors_of(off).find("/checks/events: the objective's check lemma-5.4.3 is a per-event check"),
            std::string::npos)
      << errors_of(off);
}

TEST(SearchConfig, VerticesOverTheLowerBoundIsTheEnginesOptimalityCheck) {
  Known k = known();
  k.checks.push_back("section-7.4-optimality");
  k.checks.push_back("corollary-5.7.3-optimality");
  const std::string ruppert = replaced(replaced(kThreshold, R"({"metric": "terminates-up-to", "coordinate": "options.min_angle"})",
                                                R"({"metric": "vertices-over-lower-bound", "goal": "maximise"})"),
                                       "\"max_steiner\": 20000", "\"max_steiner\": 2000");
  const Config c = parse_config(ruppert, "s.json", k);
  EXPECT_EQ(c.objective.check, "section-7.4-optimality");
  EXPECT_EQ(c.objective.pointer, "/worst/empirical_constant");
  EXPECT_TRUE(c.objective.metric.empty());
  EXPECT_EQ(c.checks["theorems"], nlohmann::json::array({"section-7.4-optimality"}));
  try {
    parse_config(replaced(ruppert, "\"engine\": \"ruppert\"", "\"engine\": \"cdt\""), "s.json", k);
    ADD_FAILURE() << "cdt has no optimality theorem";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/objective/metric: vertices-over-lower-bound needs engine ruppert"),
              std::string::npos)
        << e.what();
  }
}

TEST(SearchConfig, EveryWrongFieldIsReportedWithItsLineAndPointer) {
  const std::string text = R"({
  "schema": "drlab.search-config/1",
  "name": "bad",
  "objective": {"check": "lemma-9.9.9", "goal": "maximise"},
  "input": {"generator": "ping-pong", "params": {"angle": {"low": 50, "high": 5}}},
  "engine": "rupert",
  "colour": "blue",
  "optimiser": {"global": {"method": "sbplx", "max_evaluations": 10}, "local": {"method": "bobyqa", "restarts": 0, "max_evaluations": 5}}
})";
  const std::string e = errors_of(text);
  EXPECT_NE(e.find("s.json:4: /objective/check: unknown check \"lemma-9.9.9\""), std::string::npos) << e;
  EXPECT_NE(e.find("s.json:5: /input/params/angle/high: high must exceed low"), std::string::npos) << e;
  EXPECT_NE(e.find("s.json:6: /engine: unknown engine \"rupert\""), std::string::npos) << e;
  EXPECT_NE(e.find("s.json:7: /colour: unknown field"), std::string::npos) << e;
  EXPECT_NE(e.find("/optimiser/global/method: a global method (crs2, isres, esch)"), std::string::npos) << e;
  EXPECT_NE(e.find("/optimiser/local/restarts: an integer from 1 to 64"), std::string::npos) << e;
}

TEST(SearchConfig, TheShapeOfTheDocumentIsChecked) {
  EXPECT_NE(errors_of("[1]").find("s.json:1: /: a search configuration is a JSON object"), std::string::npos);
  EXPECT_NE(errors_of(R"({"schema": "drlab.suite-config/1"})").find("/schema: the schema must be \"drlab.search-config/1\""),
            std::string::npos);
  EXPECT_NE(errors_of("{\"schema\": ").find("s.json:1"), std::string::npos);  // a syntax error names its line
  // A threshold needs its coordinate, and the coordinate must be one of the space's.
  const std::string t = replaced(kThreshold, "\"coordinate\": \"options.min_angle\"", "\"coordinate\": \"params.angle\"");
  EXPECT_NE(errors_of(t).find("/objective/coordinate: \"params.angle\" is not a coordinate of the space (its "
                              "coordinates: options.min_angle)"),
            std::string::npos)
      << errors_of(t);
  // A search over nothing.
  const std::string none = replaced(kThreshold, "{\"low\": 2, \"high\": 20.7, \"step\": 0.5}", "7");
  EXPECT_NE(errors_of(none).find("the search space is empty"), std::string::npos) << errors_of(none);
}

}  // namespace
}  // namespace drlab::search
