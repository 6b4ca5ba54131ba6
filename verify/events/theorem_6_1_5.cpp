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

CheckResult theorem_6_1_5(const EventCheckInput& in, Check& check) {
  const Section61 k = section_6_1_constants(in, check.details);
  if (!k.unmet.empty()) return not_applicable(check, k.unmet);
  const double theta = k.theta, mu = k.mu, c = k.c;
  std::vector<Case> cases(4);
  cases[0] = {"off-center point, q its nearest predecessor", "lfs(p) <= mu |p - q|", mu, k.mu_e};
  cases[1] = {"midpoint, q an adjoining midpoint or off-center point that encroached its subsegment (the nearest)",
              "lfs(p) <= (1 + mu/(2 sin(theta*/2))) |p - q|", 1 + mu / (2 * std::sin(theta / 2)),
              constants::enclosed::adjoining_5_4_4(k.theta_e, k.mu_e)};
  cases[2] = {"midpoint, any other q (the nearest such q)", "lfs(p) <= mu |p - q|", mu, k.mu_e};
  cases[3] = {"circumcenter of circumradius r (committed, or rejected because it encroaches)", "lfs(p) <= C r", c,
              k.c_e};
  const EventReplay& r = in.replay;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    const ReplayedEvent& x = r.events[i];
    const auto observe = [&](Case& k, Index q, outward::Interval d2) {
      const outward::Interval lfs = lfs_of(in, e.p);
      k.observe(e, lfs, outward::sqrt(d2), RhsSpec{e.p, r.points[q]}, in.lfs, [&] {
        Json w = event_witness(e, lfs);
        w["q"] = point_json(r, q);
        return w;
      });
    };
    if (e.kind == LoggedKind::SegmentOffCenter) {
      if (x.nearest != kNoIndex) observe(cases[0], x.nearest, x.nearest_d2);
    } else if (e.kind == LoggedKind::Midpoint) {
      if (x.nearest != kNoIndex && x.nearest != x.nearest_unprovoking_split) observe(cases[1], x.nearest, x.nearest_d2);
      if (x.nearest_unprovoking_split != kNoIndex) {
        observe(cases[2], x.nearest_unprovoking_split, x.unprovoking_split_d2);
      }
    } else if (is_circumcenter_attempt(e)) {
      observe_distance(in, cases[3], e, r.points[e.tri[0]], "circumradius");
    }
  }
  return finish(check, cases);
}

}  // namespace drlab::verify::per_event
