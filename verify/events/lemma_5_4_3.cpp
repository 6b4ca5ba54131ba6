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

CheckResult lemma_5_4_3(const EventCheckInput& in, Check& check) {
  const Chapter5 k = chapter5_constants(in, check.details);
  std::vector<Case> cases(1);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r, mu = 4 eta (1 + 1/sin theta*)", k.mu, k.mu_e};
  observe_committed_midpoints(in, cases[0]);
  // When only the input's assumption fails (the row's gate says so), the ratios are still
  // measured and reported under `measured_without_hypothesis` (no verdict): how lfs(m)/r behaves
  // where the lemma says nothing (§5.4.1's fan, Figure 22: it grows like 1/theta*).
  if (check.measured_only) {
    check.details["measured_without_hypothesis"] = cases[0].to_json();
    return measured(check);
  }
  return finish(check, cases);
}

}  // namespace drlab::verify::per_event
