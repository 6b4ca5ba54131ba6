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

CheckResult lemma_5_4_3(const EventCheckInput& in, Check& check) {
  double theta = 0, kappa_hat = 0, mu = 0;
  const std::string why = chapter5_not_met(in, check.details, theta, kappa_hat, mu);
  // When only the input's assumption fails, the ratios are still measured and reported under
  // `measured_without_hypothesis` (no verdict): how lfs(m)/r behaves where the lemma says
  // nothing (§5.4.1's fan, Figure 22: it grows like 1/theta*).
  const bool measure_only = why == "Assumption 5.4.1";
  if (!why.empty() && !measure_only) return not_applicable(check, why);
  std::vector<Case> cases(1);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r, mu = 4 eta (1 + 1/sin theta*)", mu};
  observe_committed_midpoints(in, cases[0]);
  if (measure_only) {
    check.details["measured_without_hypothesis"] = cases[0].to_json();
    return measured(check, why);
  }
  return finish(check, cases);
}

}  // namespace drlab::verify::per_event
