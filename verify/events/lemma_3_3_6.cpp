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

// ---- Lemma 3.3.6 ---------------------------------------------------------------------------

// Lemma 3.3.6: a midpoint p whose subsegment (radius r_p) was encroached by a committed midpoint
// q (radius r_q) on an adjoining input segment, the two meeting at x with angle theta, has
// r_q <= r_p and |p - q| >= 2 r_q sin(theta/2). Both are decided exactly (the radii from the
// split subsegments' endpoints, the second by lemma_3_3_6_separation_holds). Like Claim 3.3.4
// the lemma is about exact midpoints, and both sides are equal in symmetric configurations (two
// equal segments halved alike; p and q at the same distance from x): an exact failure where p
// and q are exact midpoints (exact_midpoints: each the exact midpoint of its subsegment, whose
// endpoints are too, recursively) is a violation; where one of them is an engine's midpoint
// rounded to doubles the event is outside the lemma's hypothesis, counted apart as
// `rounded_midpoints` -- an exact decision of the hypothesis, no slack (issue 22).
CheckResult lemma_3_3_6(const EventCheckInput& in, Check& check) {
  // Chapter III proves it for the Delaunay Refinement Algorithm; §5.4 (before Lemma 5.4.2)
  // carries it to the adaptive variant, which differs only in its test for skinny angles.
  std::vector<Case> cases(2);
  cases[0] = {"radius order", "r_q / r_p <= 1", 1};
  cases[1] = {"separation", "2 r_q sin(theta/2) / |p - q| <= 1", 1};
  std::size_t rounding[2] = {0, 0};
  const EventReplay& r = in.replay;
  const std::vector<bool> exact = exact_midpoints(in);
  using LD = long double;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    if (e.kind != LoggedKind::Midpoint || e.cause != LoggedCause::Encroached || e.encroached_by == kNoIndex) continue;
    const Index q = e.encroached_by;
    if (q >= r.kind.size() || r.kind[q] != LoggedKind::Midpoint) continue;
    const int t = r.segment[q];
    if (t < 0 || t == e.input_segment || e.input_segment < 0) continue;
    const Segment& sp = in.input.segments[static_cast<std::size_t>(e.input_segment)];
    const Segment& sq = in.input.segments[static_cast<std::size_t>(t)];
    Index xi = kNoIndex;
    if (sp.a == sq.a || sp.a == sq.b) xi = sp.a;
    else if (sp.b == sq.a || sp.b == sq.b) xi = sp.b;
    if (xi == kNoIndex) continue;  // disjoint segments: not the lemma's case
    const Point2& x = in.input.points[xi];
    const Point2& y = in.input.points[sp.a == xi ? sp.b : sp.a];
    const Point2& z = in.input.points[sq.a == xi ? sq.b : sq.a];
    const LoggedEvent& eq = in.log.events[r.event[q]];
    const Point2 &pa = r.points[e.sub_a], &pb = r.points[e.sub_b];
    const Point2 &qc = r.points[eq.sub_a], &qd = r.points[eq.sub_b];
    const Point2& qp = r.points[q];
    Rational lp2, lq2, d2;
    exact::squared_distance(pa, pb, lp2);
    exact::squared_distance(qc, qd, lq2);
    exact::squared_distance(e.p, qp, d2);
    const LD rp = std::sqrt(static_cast<LD>(exact::approx(lp2))) / 2;
    const LD rq = std::sqrt(static_cast<LD>(exact::approx(lq2))) / 2;
    const LD dist = std::sqrt(static_cast<LD>(exact::approx(d2)));
    const LD ux = static_cast<LD>(y.x) - x.x, uy = static_cast<LD>(y.y) - x.y;
    const LD vx = static_cast<LD>(z.x) - x.x, vy = static_cast<LD>(z.y) - x.y;
    const LD cos_theta = std::clamp((ux * vx + uy * vy) / (std::hypot(ux, uy) * std::hypot(vx, vy)), LD(-1), LD(1));
    const LD bound = 2 * rq * std::sqrt((1 - cos_theta) / 2);  // 2 r_q sin(theta/2)
    // Outside the hypothesis (not counted among the decided events, whichever way it goes).
    if (!(e.id < exact.size() && q < exact.size() && exact[e.id] && exact[q])) {
      ++rounding[lq2 > lp2 || !lemma_3_3_6_separation_holds(e.p, qp, lq2 / 4, x, y, z) ? 0 : 1];
      continue;
    }
    const auto witness = [&] {
      Json w{{"step", e.step}, {"line", e.line}, {"p", {e.p.x, e.p.y}}, {"q", point_json(r, q)},
             {"r_p", static_cast<double>(rp)}, {"r_q", static_cast<double>(rq)}, {"distance", static_cast<double>(dist)},
             {"theta_deg", static_cast<double>(std::acos(cos_theta) * 180 / std::acos(LD(-1)))}};
      return w;
    };
    const auto seed = [&] {
      return Json{{"form", "lemma-3.3.6"},
                  {"p", {e.p.x, e.p.y}}, {"p_subsegment", {{pa.x, pa.y}, {pb.x, pb.y}}},
                  {"q", {qp.x, qp.y}},   {"q_subsegment", {{qc.x, qc.y}, {qd.x, qd.y}}},
                  {"x", {x.x, x.y}},     {"y", {y.x, y.y}}, {"z", {z.x, z.y}},
                  {"r_p", static_cast<double>(rp)}, {"r_q", static_cast<double>(rq)},
                  {"distance", static_cast<double>(dist)}};
    };
    // r_q <= r_p: |c - d|^2 <= |a - b|^2.
    bool bad = lq2 > lp2;
    cases[0].observe_ratio(e, static_cast<double>(rq / rp), bad, witness, seed);
    bad = !lemma_3_3_6_separation_holds(e.p, qp, lq2 / 4, x, y, z);
    cases[1].observe_ratio(e, dist > 0 ? static_cast<double>(bound / dist) : INFINITY, bad, witness, seed);
  }
  check.details["rounded_midpoints"] =
      Json{{"events", rounding[0] + rounding[1]}, {"of_which_the_inequalities_would_fail", rounding[0]},
           {"note", "events where p or q is not an exact midpoint (an engine's midpoint rounded to doubles, or one on a "
                    "piece rounding moved): outside the lemma's hypothesis, not among the decided events"}};
  return finish(check, cases);
}

}  // namespace drlab::verify::per_event

namespace drlab::verify {

bool lemma_3_3_6_separation_holds(const Point2& p, const Point2& q, const Rational& rq2, const Point2& x,
                                  const Point2& y, const Point2& z) {
  // |p - q|^2 >= 4 r_q^2 sin^2(theta/2) = 2 r_q^2 (1 - cos theta), cos theta = dot / sqrt(N),
  // dot = (y - x).(z - x), N = |y - x|^2 |z - x|^2 > 0. Multiplied by sqrt(N):
  // A sqrt(N) + C >= 0 with A = |p - q|^2 - 2 r_q^2, C = 2 r_q^2 dot; decided by signs and,
  // when they differ, by comparing A^2 N with C^2.
  Rational d2, dot, ly, lz;
  exact::squared_distance(p, q, d2);
  exact::dot(x, y, z, dot);
  exact::squared_distance(x, y, ly);
  exact::squared_distance(x, z, lz);
  const Rational A = d2 - 2 * rq2;
  const Rational C = 2 * rq2 * dot;
  const int sa = A.sign(), sc = C.sign();
  if (sa >= 0 && sc >= 0) return true;
  if (sa <= 0 && sc <= 0) return false;  // at least one negative, neither positive
  const Rational a2n = A * A * ly * lz, c2 = C * C;
  return sa > 0 ? a2n >= c2 : c2 >= a2n;
}

}  // namespace drlab::verify
