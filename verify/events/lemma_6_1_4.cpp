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

namespace K = constants;

CheckResult lemma_6_1_4(const EventCheckInput& in, Check& check) {
  double mu = 0, c = 0;
  bool measure_only = false;
  const std::string why = section_6_1_not_met(in, check.details, mu, c, measure_only);
  if (!why.empty() && !measure_only) return not_applicable(check, why);
  std::vector<Case> cases(2);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r", mu};
  cases[1] = {"committed off-center point", "lfs(p) <= mu r (r the shorter piece)", mu};
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint && e.kind != LoggedKind::SegmentOffCenter) continue;
    const std::pair<outward::Interval, RhsSpec> split = split_radius(in.replay, e);
    const outward::Interval radius = split.first;  // captured below: not a structured binding (clang 14)
    const RhsSpec& spec = split.second;
    const outward::Interval lfs = lfs_of(in, e.p);
    cases[e.kind == LoggedKind::Midpoint ? 0 : 1].observe(e, lfs, radius, spec, in.lfs, [&] {
      Json w = event_witness(e, lfs);
      w["radius"] = radius.lo;
      return w;
    });
  }
  if (measure_only) {
    // One object, as every check's `measured_without_hypothesis` (experiments/events_table.py):
    // the case with the larger ratio, the events of both, and both cases beside.
    // No mu without gamma (not computed: section_6_1_not_met), so no constant and no verdict.
    const std::size_t w = cases[1].items > 0 && (cases[0].items == 0 || cases[1].empirical > cases[0].empirical);
    Json m = cases[w].to_measured_json();
    m["events"] = cases[0].items + cases[1].items;
    m["cases"] = Json::array({cases[0].to_measured_json(), cases[1].to_measured_json()});
    check.details["measured_without_hypothesis"] = m;
    return measured(check, why);
  }
  return finish(check, cases);
}

}  // namespace drlab::verify::per_event
