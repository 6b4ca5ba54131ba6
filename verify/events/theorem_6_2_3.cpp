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

// ---- Theorem 6.2.3: the runtime-analyzable algorithm's good grading ---------------------------

// Theorem 5.4.4's three cases with q restricted to the previously committed points visible to p
// (§6.2's visibility; the replay's nearest_visible*), for miller runs that split at midpoints on
// an input under Assumption 5.4.1 at kappa-hat <= arcsin 2^(-7/6). C = 1 + 2 sin kappa-hat (1 + mu),
// as the theorem states it ("suffices"); the proof's two boxed constraints on C are evaluated
// and reported beside it.
CheckResult theorem_6_2_3(const EventCheckInput& in, Check& check) {
  // When only the input's assumption fails (an augmented PSLG's rounded points break its
  // exact length ratios, as Figure 22's fan's do), the ratios are measured without a verdict.
  const Chapter5 k = chapter5_constants(in, check.details);
  const double theta = k.theta, kappa_hat = k.kappa_hat, mu = k.mu;
  const double c = 1 + 2 * std::sin(kappa_hat) * (1 + mu);
  check.details["C"] = c;
  // The proof's sufficient conditions: 1 + C <= mu (a midpoint provoked by a circumcenter that
  // did not yield) and 1 + 2 sin kappa-hat max{1 + mu, C} <= C (a circumcenter).
  check.details["proof_constraints"] = {
      {"1 + C <= mu", 1 + c <= mu},
      {"1 + 2 sin(kappa_hat) max(1 + mu, C) <= C", 1 + 2 * std::sin(kappa_hat) * std::max(1 + mu, c) <= c}};
  std::vector<Case> cases(3);
  namespace E = constants::enclosed;
  cases[0] = {"midpoint, q a visible adjoining midpoint that encroached its subsegment (the nearest such q)",
              "lfs(p) <= (1 + mu/(2 sin(theta*/2))) |p - q|", 1 + mu / (2 * std::sin(theta / 2)),
              E::adjoining_5_4_4(k.theta_e, k.mu_e)};
  cases[1] = {"midpoint, any other visible q (the nearest such q)", "lfs(p) <= mu |p - q|", mu, k.mu_e};
  cases[2] = {"circumcenter of circumradius r (committed, or rejected because it encroaches)", "lfs(p) <= C r", c,
              E::c_6_2_3(k.kappa_hat_e, k.mu_e)};
  // `hidden_nearest`: the midpoints whose nearest committed point is hidden behind an input
  // segment (where visibility changes what is checked).
  const std::size_t hidden = observe_good_grading(in, cases, true);
  check.details["hidden_nearest"] = hidden;
  if (check.measured_only) {
    // One object, as every check's `measured_without_hypothesis` (experiments/events_table.py):
    // the case nearest its constant (the constants are known: mu does not depend on the
    // assumption), the events of all three, and the three cases beside; no verdict.
    std::size_t w = 0;
    for (std::size_t k = 1; k < cases.size(); ++k) {
      if (cases[k].items > 0 &&
          (cases[w].items == 0 || cases[k].empirical / cases[k].constant > cases[w].empirical / cases[w].constant)) {
        w = k;
      }
    }
    const auto measured_case = [](const Case& k) {
      Json j = k.to_json();
      j.erase("violations");
      j.erase("violation_witnesses");
      return j;
    };
    Json m = measured_case(cases[w]);
    m["events"] = cases[0].items + cases[1].items + cases[2].items;
    m["cases"] = Json::array({measured_case(cases[0]), measured_case(cases[1]), measured_case(cases[2])});
    check.details["measured_without_hypothesis"] = m;
    return measured(check);
  }
  return finish(check, cases);
}

}  // namespace drlab::verify::per_event
