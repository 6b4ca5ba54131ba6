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

CheckResult lemma_5_4_3(const EventCheckInput& in) {
  const char* name = "lemma-5.4.3";
  const char* what = "lfs(p) <= mu r for every committed midpoint p of a subsegment of radius r";
  Json details{{"theorem", "Lemma 5.4.3"}};
  if (auto na = gate(name, in, details)) return *na;  // the registry row's hypotheses (verify/registry.cpp)
  double theta = 0, kappa_hat = 0, mu = 0;
  const std::string why = chapter5_not_met(in, details, theta, kappa_hat, mu);
  // When only the input's assumption fails, the ratios are still measured and reported under
  // `measured_without_hypothesis` (no verdict): how lfs(m)/r behaves where the lemma says
  // nothing (§5.4.1's fan, Figure 22: it grows like 1/theta*).
  const bool measure_only = why == "Assumption 5.4.1";
  if (!why.empty() && !measure_only) return not_applicable(name, what, details, why);
  std::vector<Case> cases(1);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r, mu = 4 eta (1 + 1/sin theta*)", mu};
  const EventReplay& r = in.replay;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint) continue;
    const Point2& a = r.points[e.sub_a];
    const Point2& b = r.points[e.sub_b];
    const outward::Interval lfs = lfs_of(in, e.p);
    const outward::Interval radius = length_of(a, b) * outward::point(0.5);
    cases[0].observe(
        e, lfs, radius, RhsSpec{a, b, true}, in.lfs,
        [&] {
          Json w = event_witness(e, lfs);
          w["radius"] = radius.lo;
          return w;
        });
  }
  if (measure_only) {
    details["measured_without_hypothesis"] = cases[0].to_json();
    return measured(name, what, details, why);
  }
  return finish(name, what, std::move(details), cases);
}

}  // namespace drlab::verify::per_event
