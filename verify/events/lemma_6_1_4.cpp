#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "verify/events/support.h"
#include "verify/hypotheses/constants.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify::per_event {

CheckResult lemma_6_1_4(const EventCheckInput& in, Check& check) {
  const Section61 k = section_6_1_constants(in, check.details);
  const double mu = k.mu;
  std::vector<Case> cases(2);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r", mu, k.mu_e};
  cases[1] = {"committed off-center point", "lfs(p) <= mu r (r the shorter piece)", mu, k.mu_e};
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint && e.kind != LoggedKind::SegmentOffCenter) continue;
    observe_split(in, cases[e.kind == LoggedKind::Midpoint ? 0 : 1], e);
  }
  if (!k.unmet.empty()) {
    // One object, as every check's `measured_without_hypothesis` (experiments/events_table.py):
    // the case with the larger ratio, the events of both, and both cases beside.
    // No mu without gamma (not computed: section_6_1_constants), so no constant and no verdict.
    const std::size_t w = cases[1].items > 0 && (cases[0].items == 0 || cases[1].empirical > cases[0].empirical);
    Json m = cases[w].to_measured_json();
    m["events"] = cases[0].items + cases[1].items;
    m["cases"] = Json::array({cases[0].to_measured_json(), cases[1].to_measured_json()});
    check.details["measured_without_hypothesis"] = m;
    return measured(check, k.unmet);
  }
  return finish(check, cases);
}

}  // namespace drlab::verify::per_event
