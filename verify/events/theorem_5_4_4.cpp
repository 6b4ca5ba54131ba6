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

CheckResult theorem_5_4_4(const EventCheckInput& in, Check& check) {
  const Chapter5 k = chapter5_constants(in, check.details);
  const double theta = k.theta, mu = k.mu, c = K::c_5_4_4(k.kappa_hat, k.mu);
  check.details["C"] = c;
  std::vector<Case> cases(3);
  namespace E = K::enclosed;
  cases[0] = {"midpoint, q an adjoining midpoint that encroached its subsegment (the nearest such q)",
              "lfs(p) <= (1 + mu/(2 sin(theta*/2))) |p - q|", 1 + mu / (2 * std::sin(theta / 2)),
              E::adjoining_5_4_4(k.theta_e, k.mu_e)};
  cases[1] = {"midpoint, any other q (the nearest such q)", "lfs(p) <= mu |p - q|", mu, k.mu_e};
  cases[2] = {"circumcenter of circumradius r (committed, or rejected because it encroaches)", "lfs(p) <= C r", c,
              E::c_5_4_4(k.kappa_hat_e, k.mu_e)};
  observe_good_grading(in, cases, false);
  return finish(check, cases);
}

}  // namespace drlab::verify::per_event
