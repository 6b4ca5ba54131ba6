// What the theorem checks (verify/theorems*.cpp) share about their hypotheses: each check
// first decides whether the theorem applies, and when it does not the result is the same
// shape everywhere — passed vacuously, details.applicable = false, details.hypothesis_not_met
// naming the hypothesis, and a summary that says "not applicable: ...".
#pragma once

#include <initializer_list>
#include <string>

#include "verify/assumptions.h"
#include "verify/theorems.h"

namespace drlab::verify {

// The hypothesis most checks share: the mesh is a conforming Delaunay triangulation of the
// domain, as the basic checks named decide. Empty when it holds, else the hypothesis and the
// first basic check that failed.
inline std::string basic_not_met(const TheoremInput& in,
                                 std::initializer_list<const char*> checks = {"complex", "delaunay", "conformality",
                                                                              "holes"}) {
  for (const char* name : checks) {
    const CheckResult* c = in.basic.find(name);
    if (c == nullptr || !c->passed) {
      return std::string("a conforming Delaunay triangulation of the domain (the ") + name + " check failed)";
    }
  }
  return {};
}

// Fills `r` as a vacuous pass: `why` is the hypothesis that does not hold; `summary_why`,
// when given, replaces it in the one-line summary.
inline void set_not_applicable(CheckResult& r, Json details, const std::string& why,
                               const std::string& summary_why = {}) {
  details["applicable"] = false;
  details["hypothesis_not_met"] = why;
  r.details = std::move(details);
  r.passed = true;
  r.summary = "not applicable: " + (summary_why.empty() ? why : summary_why);
}

inline CheckResult not_applicable(std::string name, std::string what, Json details, const std::string& why) {
  CheckResult r;
  r.name = std::move(name);
  r.what = std::move(what);
  set_not_applicable(r, std::move(details), why);
  return r;
}

// The input's classification (verify/assumptions.h), shared when the caller prepared it.
inline nlohmann::json input_assumptions(const TheoremInput& in) {
  return in.assumptions != nullptr ? in.assumptions->get() : classify_assumptions(in.input);
}

}  // namespace drlab::verify
