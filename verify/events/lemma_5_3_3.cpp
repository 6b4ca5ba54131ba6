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

CheckResult lemma_5_3_3(const EventCheckInput& in, Check& check) {
  const outward::Interval s = sin_quality_angle(in);  // sin kappa-hat, enclosed
  const EventReplay& r = in.replay;
  const outward::Interval one_minus = outward::point(1) - outward::point(2) * s;
  std::vector<Case> cases(2);
  cases[0] = {"each link b_{i-1} -> b_i", "r_{i-1} / (2 r_i sin kappa-hat) < 1", 1};
  cases[1] = {"each b_i, a_i (i >= 1) from the sequence's last b_{l-1}",
              "|b_{l-1} - b_i| (1 - 2 sin kappa-hat) / r_{l-1} < 1 (and for a_i)", 1};
  LengthComparison cmp;
  AttackReasons why(in);
  AttackCounts attacks;
  std::size_t sequences = 0, longest = 0, identities = 0;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    if (!is_circumcenter_attempt(e)) continue;
    // A triangle attacked for its size is no element of a circumcenter sequence (Definition
    // 5.3.1): as b_{l-1} the attempt has no sequence, earlier it ends the sequence as b_0.
    const CircumcenterSequence cs = circumcenter_sequence(in, i, why);
    attacks.count(cs);
    const std::vector<SequenceLink>& seq = cs.links;
    if (seq.size() < 2) continue;
    ++sequences;
    longest = std::max(longest, seq.size());
    // r_i = |b_i - b_{i-1}| for i >= 1 (the proof's series), r_0 = |b_0 - a_0|.
    const SequenceGeometry g(r, seq, e.p);
    const double big = g.magnitude();
    const auto witness = [&](std::size_t k, const char* which) {
      Json w = event_witness(e, outward::Interval{0, 0});
      w.erase("lfs");
      w["sequence_length"] = seq.size();
      w["element"] = seq.size() - 1 - k;  // i of b_i
      w["which"] = which;
      Json chain = Json::array();
      for (std::size_t j = 1; j < seq.size(); ++j) chain.push_back(seq[j].b);
      w["b_ids_backwards"] = chain;
      return w;
    };
    // The link at b_{l-1} (the other links are the last links of their own sequences).
    {
      const outward::Interval lhs = g.radius(1), rhs = outward::point(2) * g.radius(0) * s;
      const bool bad = cmp.violated(lhs, rhs, big);
      cases[0].observe_ratio(e, ratio_of(lhs, rhs), bad, [&] { return witness(1, "link"); },
                             [&] { return lengths_seed(g.at(1), g.far_end(1), 1, g.at(0), g.far_end(0), 2 * mid(s), true); });
    }
    const outward::Interval bound_num = g.radius(0);
    for (std::size_t k = 1; k + 1 < seq.size(); ++k) {  // b_i for i = l-2 .. 1 (i >= 1)
      for (const Point2* q : {&g.at(k), &r.points[seq[k].a]}) {
        const outward::Interval lhs = length_of(e.p, *q) * one_minus;
        const bool bad = cmp.violated(lhs, bound_num, big);
        // At i = l-2 both terms are r~_{l-1} itself (b_{l-1} is the circumcenter of the triangle
        // with edge (a_{l-2}, b_{l-2}), and r~_{l-1} = |b_{l-1} - b_{l-2}|): the inequality reads
        // r~ < r~ / (1 - 2 sin kappa-hat), an identity, its ratio 1 - 2 sin kappa-hat on every run.
        // Checked (a log breaking it is a violation), but not a measurement of the bound.
        if (k == 1 && !bad) {
          ++identities;
          continue;
        }
        cases[1].observe_ratio(e, ratio_of(lhs, bound_num), bad,
                               [&] { return witness(k, q == &g.at(k) ? "b_i" : "a_i"); },
                               [&] { return lengths_seed(e.p, *q, mid(one_minus), g.at(0), g.far_end(0), 1, true); });
      }
    }
  }
  check.details["sequences"] = sequences;
  check.details["longest_sequence"] = longest;
  check.details["within_rounding"] = cmp.within_rounding;
  check.details["trivial_terms"] = Json{
      {"left_out_of_the_worst_ratio", identities},
      {"why",
       "the second inequality at i = l-2 compares r~_{l-1} = |b_{l-1} - b_{l-2}| = |b_{l-1} - a_{l-2}| with r~_{l-1} / "
       "(1 - 2 sin kappa-hat): an identity whose ratio is 1 - 2 sin kappa-hat on every run; each is still checked "
       "(a violation counts). The first inequality's consequence r~_i < (2 sin kappa-hat)^(l-1-i) r~_{l-1} at i = l-1 "
       "is r~_{l-1} < r~_{l-1}, an equality, and is no term at all: each link r~_{i-1} < 2 r~_i sin kappa-hat is "
       "checked once, as the last link of the sequence ending at b_i, which implies the chain"}};
  check.details["attacks"] = attacks.to_json("circumcenter attempts (each the b_{l-1} of its sequence)");
  Part decided = attacks.part();
  return with_attacks_note(finish(check, cases, {&decided}, cmp.undecided()), attacks, "circumcenter attempts");
}

}  // namespace drlab::verify::per_event
