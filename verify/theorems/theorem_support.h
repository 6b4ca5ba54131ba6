// What the theorem checks (verify/theorems/*.cpp) share about their hypotheses: each check
// first decides its registry row's hypotheses (gate(), verify/registry.h), and the rest it
// decides itself report through verify/hypotheses/hypotheses.h's one n/a helper; the result
// is the same shape everywhere -- verdict n/a with the unmet hypothesis, where and witness;
// for drlab.verify/2's readers also details.applicable = false, details.hypothesis_not_met and
// a summary "not applicable: ...".
#pragma once

#include <string>

#include "verify/hypotheses/assumptions.h"
#include "verify/hypotheses/hypotheses.h"
#include "verify/registry.h"
#include "verify/theorems/theorems.h"

namespace drlab::verify {

// A mesh vertex as witnesses name it: its id as in the files, and its coordinates.
inline Json point_json(const std::vector<Point2>& pts, Index v, int first_index) {
  return Json{{"vertex", static_cast<long long>(v) + first_index}, {"at", {pts[v].x, pts[v].y}}};
}

// The input's classification (verify/hypotheses/assumptions.h), shared when the caller prepared it.
inline nlohmann::json input_assumptions(const TheoremInput& in) {
  return in.assumptions != nullptr ? in.assumptions->get() : classify_assumptions(in.input);
}

}  // namespace drlab::verify
