#include "verify/verify.h"

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/envelope.h"

namespace drlab::verify {

using json = Json;

// =========================================================================================
// Public API
// =========================================================================================

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Holds: return "holds";
    case Verdict::Fails: return "FAILS";
    case Verdict::NotApplicable: return "n/a";
    case Verdict::Measured: return "measured";
    case Verdict::Undecided: return "undecided";
  }
  return "?";
}

json Unmet::to_json() const {
  return json{{"hypothesis", hypothesis}, {"requires", requires_}, {"where", where}, {"witness", witness}};
}

json CheckResult::to_json() const {
  json j{{"name", name},       {"what", what},   {"status", passed ? "PASS" : "FAIL"}, {"passed", passed},
         {"verdict", verdict ? to_string(*verdict) : nullptr}};
  if (verdict == Verdict::NotApplicable || verdict == Verdict::Measured) j["unmet"] = unmet.to_json();
  j["summary"] = summary;
  j["worst"] = worst;
  j["witness"] = witness;
  j["details"] = details;
  return j;
}

bool Report::passed() const {
  return !checks.empty() && std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.passed; });
}

bool Report::failed() const {
  return std::any_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.verdict == Verdict::Fails; });
}

std::string Report::count_line() const {
  std::size_t n[5] = {0, 0, 0, 0, 0};
  // The hypotheses that made checks n/a, by name, most frequent first (ties by name).
  std::map<std::string, std::size_t> why;
  for (const CheckResult& c : checks) {
    if (!c.verdict) continue;
    ++n[static_cast<int>(*c.verdict)];
    if (c.verdict == Verdict::NotApplicable) ++why[c.unmet.hypothesis];
  }
  std::vector<std::pair<std::string, std::size_t>> reasons(why.begin(), why.end());
  std::stable_sort(reasons.begin(), reasons.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::string na = std::to_string(n[2]) + " n/a";
  if (!reasons.empty()) {
    na += " (";
    for (std::size_t i = 0; i < reasons.size(); ++i) {
      na += (i ? ", " : "") + reasons[i].first + " x" + std::to_string(reasons[i].second);
    }
    na += ")";
  }
  return std::to_string(n[0]) + (n[0] == 1 ? " holds, " : " hold, ") + std::to_string(n[1]) +
         (n[1] == 1 ? " fails, " : " fail, ") + na + ", " + std::to_string(n[3]) + " measured, " +
         std::to_string(n[4]) + " undecided";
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
  // How many checks ended in each verdict (issue #21).
  json counts = json::object();
  for (Verdict v : {Verdict::Holds, Verdict::Fails, Verdict::NotApplicable, Verdict::Measured, Verdict::Undecided}) {
    counts[to_string(v)] = std::count_if(checks.begin(), checks.end(), [v](const CheckResult& c) { return c.verdict == v; });
  }
  j["verdicts"] = counts;
  j["setup"] = setup;
  j["checks"] = cs;
  return j;
}

}  // namespace drlab::verify
