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

CheckResult corollary_5_3_4(const EventCheckInput& in, Check& check) {
  const outward::Interval s = sin_quality_angle(in);  // sin kappa-hat, enclosed
  const EventReplay& r = in.replay;
  const outward::Interval two_s = outward::point(2) * s;
  const outward::Interval sqrt2 = outward::sqrt(outward::point(2));
  const outward::Interval eta = outward::point(1) + outward::divide_by_positive(sqrt2, outward::point(1) - two_s);
  check.details["eta"] = mid(eta);
  std::vector<Case> cases(3);
  cases[0] = {"the yielding circumcenter's radius", "r_{l-1} / (sqrt2 r_p) <= 1", 1};
  cases[1] = {"each radius along the sequence", "r_i / ((2 sin kappa-hat)^(l-1-i) sqrt2 r_p) < 1", 1};
  cases[2] = {"each b_i and a_i", "|p - b_i| / r_p, |p - a_i| / r_p <= eta", mid(eta)};
  std::unordered_map<std::uint64_t, std::size_t> by_step;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) by_step.emplace(in.log.events[i].step, i);
  LengthComparison cmp;
  AttackReasons why(in);
  AttackCounts attacks;
  std::size_t midpoints = 0;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint || e.cause != LoggedCause::Yield || !e.has_yield_step) continue;
    const auto it = by_step.find(e.yield_to_step);
    if (it == by_step.end() || !is_circumcenter_attempt(in.log.events[it->second])) continue;
    const LoggedEvent& y = in.log.events[it->second];
    // A midpoint yielded to a circumcenter of a triangle attacked for its size is not the
    // corollary's (no circumcenter sequence ends there); a size-attacked circumcenter earlier
    // in the sequence is its b_0 (the corollary's bounds follow from Lemma 5.3.3 on it).
    const CircumcenterSequence cs = circumcenter_sequence(in, it->second, why);
    attacks.count(cs);
    const std::vector<SequenceLink>& seq = cs.links;
    if (seq.size() < 2) continue;
    ++midpoints;
    const SequenceGeometry g(r, seq, y.p);
    const Point2 &sa = r.points[e.sub_a], &sb = r.points[e.sub_b];
    const outward::Interval rp = length_of(r.points[e.sub_a], r.points[e.sub_b]) * outward::point(0.5);
    const double big = std::max({g.magnitude(), std::abs(e.p.x), std::abs(e.p.y)});
    const auto witness = [&](std::size_t k, const char* which) {
      Json w = event_witness(e, outward::Interval{0, 0});
      w.erase("lfs");
      w["r_p"] = mid(rp);
      w["yield_to_step"] = e.yield_to_step;
      w["sequence_length"] = seq.size();
      w["element"] = seq.size() - 1 - k;
      w["which"] = which;
      return w;
    };
    {
      const outward::Interval rhs = sqrt2 * rp;
      const outward::Interval lhs = g.radius(0);
      const bool bad = cmp.violated(lhs, rhs, big) && !(lhs.hi <= rhs.lo);
      cases[0].observe_ratio(e, ratio_of(lhs, rhs), bad, [&] { return witness(0, "r_{l-1}"); },
                             [&] { return lengths_seed(g.at(0), g.far_end(0), 1, sa, sb, mid(sqrt2) / 2, false); });
    }
    outward::Interval factor = outward::point(1);  // (2 sin kappa-hat)^(l-1-i)
    for (std::size_t k = 0; k < seq.size(); ++k) {
      if (k > 0) {
        factor = factor * two_s;
        const outward::Interval lhs = g.radius(k), rhs = factor * sqrt2 * rp;
        const bool bad = cmp.violated(lhs, rhs, big);
        cases[1].observe_ratio(e, ratio_of(lhs, rhs), bad, [&] { return witness(k, "r_i"); }, [&] {
          return lengths_seed(g.at(k), g.far_end(k), 1, sa, sb, mid(factor) * mid(sqrt2) / 2, true);
        });
      }
      for (const Point2* q : {&g.at(k), seq[k].a == kNoIndex ? nullptr : &r.points[seq[k].a]}) {
        if (q == nullptr) continue;
        const outward::Interval lhs = length_of(e.p, *q), rhs = eta * rp;
        const bool bad = cmp.violated(lhs, rhs, big) && !(lhs.hi <= rhs.lo);
        cases[2].observe_ratio(e, ratio_of(lhs, rp), bad, [&] { return witness(k, q == &g.at(k) ? "b_i" : "a_i"); },
                               [&] { return lengths_seed(e.p, *q, 1, sa, sb, mid(eta) / 2, false); });
      }
    }
  }
  check.details["yielded_midpoints"] = midpoints;
  check.details["within_rounding"] = cmp.within_rounding;
  check.details["attacks"] = attacks.to_json("the circumcenters the midpoints yielded to (each the b_{l-1} of its sequence)");
  Part decided = attacks.part();
  return with_attacks_note(finish(check, cases, {&decided}, cmp.undecided()), attacks, "yielded midpoints");
}

}  // namespace drlab::verify::per_event
