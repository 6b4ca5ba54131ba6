// The two configuration readers, the suite's (experiments/suite/config.cpp) and the search's
// (experiments/search/config.cpp), given a field of another type than the one they want: each
// is a bad configuration, an InputError naming the file, the line and the field's pointer (exit 2),
// never nlohmann's type_error (an internal error, exit 3) nor a number converted beyond its
// type's range (undefined behaviour). CI's fuzzing found {"schema": 1} ending the suite reader
// by type_error: every field below was read by nlohmann's value(key, default), which converts.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/core/diagnostics.h"
#include "experiments/search/search.h"
#include "experiments/suite/suite.h"

namespace drlab {
namespace {

// `s` with its first `from` replaced by `to` (the test fails when there is none).
std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? s : s.substr(0, at) + to + s.substr(at + from.size());
}

// What the reader says of `text`: "ok", the InputError's message, or "other exception: ...".
template <class Parse>
std::string outcome(Parse parse, const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("other exception: ") + e.what();
  }
  return "ok";
}

struct Mutation {
  std::string from, to, expected;  // expected: the problem's "file:line: pointer: ..." prefix
};

const char* kSuite = R"({"schema": "drlab.suite-config/1",
"name": "x", "description": "d",
"studies": [{"name": "s", "inputs": [{"generator": "ping-pong"}], "engines": ["ruppert"],
  "checks": {"verify": true, "events": false, "time_limit_s": 60, "theorems": [], "verify_args": []}},
 {"name": "b", "inputs": [{"generator": "ping-pong"}], "engines": ["ruppert"],
  "bisect": {"option": "min_angle", "low": 10, "high": 30, "tolerance": 1, "max_probes": 8}}]})";

TEST(ConfigFieldTypes, TheSuiteReaderRefusesEachMistypedFieldWithItsLine) {
  suite::Known known;
  known.engines = {"ruppert"};
  known.families = {"ping-pong"};
  const auto parse = [&](const std::string& t) { (void)suite::parse_config(t, "c.json", known, false); };
  ASSERT_EQ(outcome(parse, kSuite), "ok");
  const std::vector<Mutation> cases = {
      {R"("schema": "drlab.suite-config/1")", R"("schema": 1)", "c.json:1: /schema: the schema must be"},
      {R"("description": "d")", R"("description": 5)", "c.json:2: /description: a string"},
      {R"("verify": true)", R"("verify": 3)", "c.json:4: /studies/0/checks/verify: a boolean"},
      {R"("events": false)", R"("events": "no")", "c.json:4: /studies/0/checks/events: a boolean"},
      {R"("time_limit_s": 60)", R"("time_limit_s": "q")", "c.json:4: /studies/0/checks/time_limit_s: a positive"},
      {R"("theorems": [])", R"("theorems": 7)", "c.json:4: /studies/0/checks/theorems: an array"},
      {R"("option": "min_angle")", R"("option": 3)", "c.json:6: /studies/1/bisect/option: a numeric mesh option"},
      {R"("max_probes": 8)", R"("max_probes": "x")", "c.json:6: /studies/1/bisect/max_probes: an integer between"},
      // 1e300 converted to the probe count's type was undefined behaviour (UBSan: outside int's range).
      {R"("max_probes": 8)", R"("max_probes": 1e300)", "c.json:6: /studies/1/bisect/max_probes: an integer between"},
      {R"("max_probes": 8)", R"("max_probes": 8.5)", "c.json:6: /studies/1/bisect/max_probes: an integer between"},
      {R"("max_probes": 8)", R"("max_probes": -3)", "c.json:6: /studies/1/bisect/max_probes: an integer between"},
  };
  for (const Mutation& m : cases) {
    const std::string said = outcome(parse, replaced(kSuite, m.from, m.to));
    EXPECT_NE(said.find(m.expected), std::string::npos) << m.to << "\n" << said;
  }
  // A study skipped for a missing --define names itself; a mistyped name is not an exception.
  const std::string skipped = replaced(kSuite, R"({"name": "b",)", R"({"requires": ["DATA"], "name": 5,)");
  EXPECT_EQ(outcome(parse, skipped), "ok");
}

const char* kSearch = R"({"schema": "drlab.search-config/1",
"name": "k", "description": "d",
"objective": {"metric": "terminates-up-to", "coordinate": "options.min_angle"},
"input": {"generator": "ping-pong", "params": {}},
"engine": "ruppert",
"options": {"min_angle": {"low": 2, "high": 20.7}},
"checks": {"events": false, "time_limit_s": 60, "verify_args": []},
"optimiser": {"seed": 4, "local": {"method": "sbplx", "restarts": 1, "max_evaluations": 5}}})";

TEST(ConfigFieldTypes, TheSearchReaderRefusesEachMistypedFieldWithItsLine) {
  search::Known known;
  known.engines = {"ruppert"};
  known.families = {"ping-pong"};
  const auto parse = [&](const std::string& t) { (void)search::parse_config(t, "s.json", known); };
  ASSERT_EQ(outcome(parse, kSearch), "ok");
  const std::vector<Mutation> cases = {
      {R"("schema": "drlab.search-config/1")", R"("schema": [])", "s.json:1: /schema: the schema must be"},
      {R"("description": "d")", R"("description": 5)", "s.json:2: /description: a string"},
      {R"("events": false)", R"("events": 0)", "s.json:7: /checks/events: a boolean"},
      {R"("time_limit_s": 60)", R"("time_limit_s": "q")", "s.json:7: /checks/time_limit_s: a positive"},
      {R"("verify_args": [])", R"("verify_args": {})", "s.json:7: /checks/verify_args: an array of strings"},
      {R"("method": "sbplx")", R"("method": 2)", "s.json:8: /optimiser/local/method: a local method"},
      // A metric has no verdicts to choose samples by.
      {R"("coordinate": "options.min_angle"})", R"("coordinate": "options.min_angle", "samples": "decided"})",
       "s.json:3: /objective/samples: only a check's objective"},
  };
  for (const Mutation& m : cases) {
    const std::string said = outcome(parse, replaced(kSearch, m.from, m.to));
    EXPECT_NE(said.find(m.expected), std::string::npos) << m.to << "\n" << said;
  }
}

// A check objective's "samples": "decided" (the default) or "measured too", nothing else.
TEST(ConfigFieldTypes, TheSearchReaderTakesTheSamplesOfACheckObjective) {
  search::Known known;
  known.engines = {"ruppert"};
  known.families = {"ping-pong"};
  known.checks = {"theorem-4.2.2"};
  const std::string base = replaced(kSearch, R"("metric": "terminates-up-to", "coordinate": "options.min_angle")",
                                    R"("check": "theorem-4.2.2", "goal": "maximise", SAMPLES)");
  const auto with = [&](const std::string& samples) { return replaced(base, "SAMPLES", samples); };
  EXPECT_FALSE(search::parse_config(with(R"("samples": "decided")"), "s.json", known).objective.measured_samples);
  EXPECT_TRUE(search::parse_config(with(R"("samples": "measured too")"), "s.json", known).objective.measured_samples);
  for (const char* bad : {R"("samples": true)", R"("samples": "measured")"}) {
    const std::string said = outcome([&](const std::string& t) { (void)search::parse_config(t, "s.json", known); },
                                     with(bad));
    EXPECT_NE(said.find("s.json:3: /objective/samples: \"decided\""), std::string::npos) << bad << "\n" << said;
  }
}

}  // namespace
}  // namespace drlab
