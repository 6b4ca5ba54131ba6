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

// Lemma 3.2.5 (Assumption 3.2.1) on the encroachment sequences (Definition 2.5.2) the log
// records. For each committed midpoint p_{l-1} whose subsegment was encroached by a committed
// midpoint p_{l-2} on an adjoining input segment (meeting it at x), the sequence is followed
// backwards through each midpoint's logged `encroached_by` while that is a midpoint on an
// input segment with endpoint x: the maximal encroachment sequence radial about x that the log
// names (the log names one encroaching point per split; the lemma holds for every sequence, so
// checking the named one is sound). Every suffix p_s, ..., p_{l-1} is itself such a sequence
// with p_s as its p_0, so each event checks the lemma's items at j = l - 1 for every start s
// (the earlier j are checked at their own events):
//   (a) the sequence's segments are distinct (so l <= k, the degree of x), each step goes to
//       the next segment around x (no segment of x strictly inside the angle), at an acute
//       angle;  x is an endpoint of p_{l-1}'s subsegment (Lemma 3.1.3, so r = |x - p|);
//   (b) |x - p_s| prod_{i=s}^{l-2} 1/(2 cos theta_i) <= |p_{l-1} - p_{l-2}| < r_{l-1};
//   (c) lfs(p_{l-1}) <= (1/sin theta_{l-2} + (1 + lfs(p_s)/r_s) prod 2 cos theta_i) |p_{l-1} - p_{l-2}|;
//   (d) |p_{l-1} - p_s| <= (1 + 2 cos theta_{l-2} + prod 2 cos theta_i) |p_{l-1} - p_{l-2}|.
// The constants depend on the sequence, so each case reports left / right (its constant 1).
// Lengths are enclosed outward; like Lemma 5.3.3 a failure by at most 8 ulps of the
// coordinates (rounded midpoints) is `within_rounding` (undecided), not a violation; (b)'s
// lower side on exact midpoints is then decided in rationals (b_lower_decided_in_rationals). The strict "<" of (b)
// is Lemma 3.1.4's open disc (l. 226: "inside the diametral circumball"); a run with
// `--disc closed` may encroach from the circle itself, counted as `on_circle` and allowed.
CheckResult lemma_3_2_5(const EventCheckInput& in, Check& check) {
  // Its proof uses only Lemmas 3.1.3, 3.1.4 and 3.2.4: geometry of midpoint-split subsegments,
  // which the adaptive variant shares (it differs only in its quality test).
  const bool closed = in.options.disc == Disc::Closed;
  check.details["disc"] = closed ? "closed" : "open";
  const EventReplay& r = in.replay;
  std::vector<std::vector<int>> incident(in.input.points.size());
  for (std::size_t s = 0; s < in.input.segments.size(); ++s) {
    incident[in.input.segments[s].a].push_back(static_cast<int>(s));
    incident[in.input.segments[s].b].push_back(static_cast<int>(s));
  }
  const auto other_end = [&](int s, Index x) -> const Point2& {
    const Segment& sg = in.input.segments[static_cast<std::size_t>(s)];
    return in.input.points[sg.a == x ? sg.b : sg.a];
  };
  const auto has_end = [&](int s, Index x) {
    const Segment& sg = in.input.segments[static_cast<std::size_t>(s)];
    return sg.a == x || sg.b == x;
  };
  const auto event_of = [&](Index v) -> const LoggedEvent& { return in.log.events[r.event[v]]; };
  const auto radius_of = [&](Index v) {
    const LoggedEvent& ev = event_of(v);
    return length_of(r.points[ev.sub_a], r.points[ev.sub_b]) * outward::point(0.5);
  };
  Part consecutive{"consecutive", "the sequence's input segments are distinct (l <= k) and each step goes to the "
                                  "next segment around x at an acute angle (item (a))"};
  Part x_endpoint{"x_endpoint", "x is an endpoint of the encroached subsegment, so r_j = |x - p_j| (Lemma 3.1.3)"};
  std::vector<Case> cases(4);
  cases[0] = {"(b) lower", "|x - p_0| prod 1/(2 cos theta_i) / |p_j - p_{j-1}| <= 1", 1};
  cases[1] = {"(b) upper", closed ? "|p_j - p_{j-1}| / r_j <= 1 (closed disc)" : "|p_j - p_{j-1}| / r_j < 1", 1};
  cases[2] = {"(c)", "lfs(p_j) / ((1/sin theta_{j-1} + (1 + lfs(p_0)/r_0) prod 2 cos theta_i) |p_j - p_{j-1}|) <= 1",
              1};
  cases[3] = {"(d)", "|p_{l-1} - p_0| / ((1 + 2 cos theta_{l-2} + prod 2 cos theta_i) |p_{l-1} - p_{l-2}|) <= 1", 1};
  LengthComparison cmp;
  // (b) lower squared is a comparison of rationals: |x - p_s|^2 <= prod 4 cos^2 theta_i
  // |p_{l-1} - p_{l-2}|^2, cos^2 theta_i = dot^2 / (|u|^2 |v|^2) (acute: dot > 0). Where the
  // enclosures cannot tell (equality: q on p's diametral circle makes the sides equal) and
  // every point of the suffix is an exact midpoint (the lemma's hypothesis, exactly) it is
  // decided that way; with a rounded midpoint the lemma is not about the logged points, and a
  // comparison the enclosures cannot tell stays within_rounding (undecided).
  const std::vector<bool> exact_mid = exact_midpoints(in);
  std::size_t b_lower_exact = 0;
  std::size_t sequences = 0, longest = 0, on_circle = 0;
  std::map<std::size_t, std::size_t> lengths;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint || e.cause != LoggedCause::Encroached || e.encroached_by == kNoIndex) continue;
    const Index q = e.encroached_by;
    if (q >= r.kind.size() || r.kind[q] != LoggedKind::Midpoint || e.input_segment < 0) continue;
    const int sp = e.input_segment, sq = r.segment[q];
    if (sq < 0 || sq == sp) continue;
    const Segment& a = in.input.segments[static_cast<std::size_t>(sp)];
    const Index xi = has_end(sq, a.a) ? a.a : has_end(sq, a.b) ? a.b : kNoIndex;
    if (xi == kNoIndex) continue;  // disjoint segments: no sequence radial about a point
    const Point2& x = in.input.points[xi];
    const std::size_t k = incident[xi].size();
    // Backwards from p_{l-1}; a sequence longer than 2k + 1 has already broken (a).
    std::vector<Index> seq{e.id, q};
    for (Index cur = q; seq.size() <= 2 * k + 1;) {
      const LoggedEvent& ce = event_of(cur);
      if (ce.cause != LoggedCause::Encroached || ce.encroached_by == kNoIndex) break;
      const Index c = ce.encroached_by;
      if (c >= r.kind.size() || r.kind[c] != LoggedKind::Midpoint || r.segment[c] < 0 || !has_end(r.segment[c], xi)) {
        break;
      }
      seq.push_back(c);
      cur = c;
    }
    std::reverse(seq.begin(), seq.end());
    const std::size_t l = seq.size();
    ++sequences;
    longest = std::max(longest, l);
    ++lengths[l];
    const auto P = [&](std::size_t j) -> const Point2& { return r.points[seq[j]]; };
    const auto S = [&](std::size_t j) { return r.segment[seq[j]]; };
    double big = std::max(std::abs(x.x), std::abs(x.y));
    for (std::size_t j = 0; j < l; ++j) big = std::max({big, std::abs(P(j).x), std::abs(P(j).y)});
    const auto witness = [&](std::size_t start, const char* which) {
      Json ids = Json::array(), segs = Json::array();
      for (std::size_t j = 0; j < l; ++j) {
        ids.push_back(seq[j]);
        segs.push_back(S(j));
      }
      return Json{{"step", e.step}, {"line", e.line}, {"x", {x.x, x.y}}, {"x_id", xi}, {"degree_k", k},
                  {"sequence_ids", ids}, {"sequence_segments", segs}, {"start", start}, {"which", which}};
    };
    // (a): distinct segments, each step to the next one around x, at an acute angle.
    bool acute = true, ok_a = true;
    std::vector<outward::Interval> cosines(l - 1);
    for (std::size_t i = 0; i + 1 < l; ++i) {
      const Point2& u = other_end(S(i), xi);
      const Point2& v = other_end(S(i + 1), xi);
      Rational dot;
      exact::dot(x, u, v, dot);
      if (dot.sign() <= 0) acute = false;
      const int o = exact::orient(x, u, v);
      bool next = o != 0;
      for (int w : incident[xi]) {
        if (!next || w == S(i) || w == S(i + 1)) continue;
        const Point2& t = other_end(w, xi);
        if (exact::orient(x, u, t) == o && exact::orient(x, t, v) == o) next = false;
      }
      for (std::size_t j = 0; j < i + 1; ++j) next = next && S(j) != S(i + 1);
      ok_a = ok_a && next && dot.sign() > 0;
      cosines[i] = cos_at(x, u, v);
    }
    if (!ok_a) consecutive.add([&] { return witness(0, "(a)"); });
    const LoggedEvent& last = e;
    const Point2 &sa = r.points[last.sub_a], &sb = r.points[last.sub_b];
    if (!(sa.x == x.x && sa.y == x.y) && !(sb.x == x.x && sb.y == x.y)) {
      x_endpoint.add([&] { return witness(0, "x_endpoint"); });
    }
    // (b) upper, decided exactly: the encroachment itself (strict for the open disc).
    const outward::Interval step_len = length_of(P(l - 1), P(l - 2));
    {
      const int sign = exact::diametral_sign(sa, sb, P(l - 2));
      const bool bad = sign > 0 || (sign == 0 && !closed);
      if (sign == 0 && closed) ++on_circle;
      const outward::Interval rr = radius_of(seq[l - 1]);
      cases[1].observe_ratio(e, ratio_of(step_len, rr), bad, [&] { return witness(l - 2, "(b) upper"); },
                             [&] { return lengths_seed(P(l - 1), P(l - 2), 1, sa, sb, 0.5, !closed); });
    }
    if (!acute) continue;  // the factors 1/(2 cos theta) are meaningless: (a) has failed
    // prod_{i=s}^{l-2} 2 cos theta_i for each start s.
    std::vector<outward::Interval> prod(l - 1);
    outward::Interval acc = outward::point(1);
    for (std::size_t s = l - 1; s-- > 0;) {
      acc = acc * (outward::point(2) * cosines[s]);
      prod[s] = acc;
    }
    const outward::Interval c_last = cosines[l - 2];
    const outward::Interval sin_last =
        outward::sqrt(outward::Interval{std::max(0.0, (outward::point(1) - outward::square(c_last)).lo),
                                        (outward::point(1) - outward::square(c_last)).hi});
    const outward::Interval lfs_last = lfs_of(in, P(l - 1));
    std::vector<Rational> four_cos2;  // 4 cos^2 theta_i, exactly, on first need
    const auto b_lower_violated = [&](std::size_t s, const outward::Interval& lower) {
      if (lower.hi < step_len.lo) return false;
      bool exact = true;
      for (std::size_t j = s; j < l && exact; ++j) exact = seq[j] < exact_mid.size() && exact_mid[seq[j]];
      if (!exact) return cmp.violated(lower, step_len, big);
      if (four_cos2.empty()) {
        for (std::size_t i = 0; i + 1 < l; ++i) {
          Rational dot, u2, v2;
          exact::dot(x, other_end(S(i), xi), other_end(S(i + 1), xi), dot);
          exact::squared_distance(x, other_end(S(i), xi), u2);
          exact::squared_distance(x, other_end(S(i + 1), xi), v2);
          four_cos2.push_back(4 * dot * dot / (u2 * v2));
        }
      }
      Rational lhs, rhs, prod4 = 1;
      exact::squared_distance(x, P(s), lhs);
      exact::squared_distance(P(l - 1), P(l - 2), rhs);
      for (std::size_t i = s; i + 1 < l; ++i) prod4 *= four_cos2[i];
      ++b_lower_exact;
      return lhs > prod4 * rhs;
    };
    for (std::size_t s = 0; s + 1 < l; ++s) {
      const outward::Interval lower = outward::divide_by_positive(length_of(x, P(s)), prod[s]);
      cases[0].observe_ratio(e, ratio_of(lower, step_len), b_lower_violated(s, lower),
                             [&] { return witness(s, "(b) lower"); },
                             [&] { return lengths_seed(x, P(s), 1 / mid(prod[s]), P(l - 1), P(l - 2), 1, false); });
      const outward::Interval c0 = outward::divide_by_positive(lfs_of(in, P(s)), radius_of(seq[s]));
      const outward::Interval constant =
          outward::divide_by_positive(outward::point(1), sin_last) + (outward::point(1) + c0) * prod[s];
      const outward::Interval bound = constant * step_len;
      cases[2].observe_ratio(e, ratio_of(lfs_last, bound),
                             cmp.violated(lfs_last, bound, big),
                             [&] {
                               Json w = witness(s, "(c)");
                               w["lfs"] = mid(lfs_last);
                               w["constant"] = mid(constant);
                               return w;
                             },
                             [&] {
                               return Json{{"form", "lfs"},
                                           {"p", {P(l - 1).x, P(l - 1).y}},
                                           {"constant", mid(constant)},
                                           {"rhs", {{"a", {P(l - 1).x, P(l - 1).y}},
                                                    {"b", {P(l - 2).x, P(l - 2).y}},
                                                    {"half", false}}},
                                           {"lfs", lfs_last.lo},
                                           {"rhs_value", step_len.lo}};
                             });
      const outward::Interval spread = length_of(P(l - 1), P(s));
      const outward::Interval dbound = (outward::point(1) + outward::point(2) * c_last + prod[s]) * step_len;
      cases[3].observe_ratio(e, ratio_of(spread, dbound), cmp.violated(spread, dbound, big),
                             [&] { return witness(s, "(d)"); }, [&] {
                               return lengths_seed(P(l - 1), P(s), 1, P(l - 1), P(l - 2),
                                                   mid(outward::point(1) + outward::point(2) * c_last + prod[s]),
                                                   false);
                             });
    }
  }
  check.details["sequences"] = sequences;
  check.details["longest_sequence"] = longest;
  Json hist = Json::object();
  for (const auto& [len, n] : lengths) hist[std::to_string(len)] = n;
  check.details["sequence_lengths"] = hist;
  check.details["on_circle"] = on_circle;
  check.details["within_rounding"] = cmp.within_rounding;
  check.details["b_lower_decided_in_rationals"] = b_lower_exact;
  return finish(check, cases, {&consecutive, &x_endpoint}, cmp.undecided());
}

}  // namespace drlab::verify::per_event
