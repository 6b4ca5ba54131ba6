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

CheckResult lemma_6_1_4(const EventCheckInput& in) {
  const char* name = "lemma-6.1.4";
  const char* what = "lfs(p) <= mu r for every committed midpoint or off-center point p of radius r (adaptive-shells), "
                     "mu = (2 gamma + 1)(eta + 3 eta/sin theta*)";
  Json details{{"theorem", "Lemma 6.1.4"}};
  if (auto na = gate(name, in, details)) return *na;  // the registry row's hypotheses (verify/registry.cpp)
  double mu = 0, c = 0;
  bool measure_only = false;
  const std::string why = section_6_1_not_met(in, details, mu, c, measure_only);
  if (!why.empty() && !measure_only) return not_applicable(name, what, details, why);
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
    details["measured_without_hypothesis"] = m;
    return measured(name, what, details, why);
  }
  return finish(name, what, std::move(details), cases);
}

}  // namespace drlab::verify::per_event
