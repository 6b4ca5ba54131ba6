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

// Claim 6.1.2 (first part): a committed off-center point p of radius r (the shorter piece) has
// lfs(p) <= gamma r, gamma being that of the gamma-Feature Size Augmenter which §6.1 assumes the
// off-center splits to be. For concentric-shell splitting the thesis states no gamma (§4.1
// argues it is "something like" a 6-Bounded Reduction Augmenter, a different kind), so there
// is no constant to check against: the check measures lfs(p)/r at every committed off-center
// point -- the smallest gamma the run is consistent with -- and reports it under
// `measured_without_hypothesis`, with no verdict. (The claim's second part, about the first
// midpoint that "finishes" an imaginary segment, needs the imaginary input's segments, which
// the log does not carry.)
CheckResult claim_6_1_2(const EventCheckInput& in, Check& check) {
  std::vector<Case> cases(1);
  cases[0] = {"committed off-center point", "lfs(p) / r: the gamma it implies", 1};
  const EventReplay& r = in.replay;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::SegmentOffCenter) continue;
    const Point2& a = r.points[e.sub_a];
    const Point2& b = r.points[e.sub_b];
    Rational pa, pb;
    exact::squared_distance(e.p, a, pa);
    exact::squared_distance(e.p, b, pb);
    const Point2& near = pa <= pb ? a : b;
    observe_distance(in, cases[0], e, near, "radius");
  }
  Json m = cases[0].to_measured_json();
  m["implied_gamma"] = m["empirical_constant"];
  check.details["measured_without_hypothesis"] = m;
  return measured(check,
                        "a stated gamma (Section 6.1 assumes the off-center splits form a gamma-Feature Size "
                        "Augmenter; the thesis gives no gamma for concentric shells): measured, no verdict");
}

}  // namespace drlab::verify::per_event
