#include "verify/verify.h"

#include <algorithm>

#include "engine/core/envelope.h"

namespace drlab::verify {

using json = Json;

// =========================================================================================
// Public API
// =========================================================================================

json CheckResult::to_json() const {
  return json{{"name", name},       {"what", what},   {"status", passed ? "PASS" : "FAIL"}, {"passed", passed},
              {"summary", summary}, {"worst", worst}, {"witness", witness},                 {"details", details}};
}

bool Report::passed() const {
  return !checks.empty() && std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.passed; });
}

const CheckResult* Report::find(const std::string& name) const {
  for (const auto& c : checks) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

json Report::to_json() const {
  json cs = json::array();
  for (const auto& c : checks) cs.push_back(c.to_json());
  json j = envelope<json>(kReportSchema);
  j["what"] =
      "exact verification of a triangle mesh against its input PSLG (thesis Assumption 2.2.2: complex, "
      "Delaunay, conformality, quality), independent of the meshing engine";
  j["passed"] = passed();
  j["setup"] = setup;
  j["checks"] = cs;
  return j;
}

}  // namespace drlab::verify
