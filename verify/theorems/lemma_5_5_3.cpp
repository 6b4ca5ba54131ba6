#include "verify/theorems/output_checks.h"

#include "verify/theorems/theorems_counts.h"

#include "verify/mesh/angle_bound.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>

#include "verify/lfs/outward.h"
#include "verify/lfs/rtree.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/theorems_ch7.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify {

// Lemma 5.5.3: in the output of the Adaptive Delaunay Refinement Algorithm (terminated), for
// every triangle pqr either (a) ∠prq > κ̂, or (b) p and q are midpoints on adjoining input
// segments meeting at θ < π/3 and ∠prq ≥ arctan(sin θ / (2 − cos θ)). The verifier cannot
// know which engine made a mesh: the caller says so by giving κ̂ (--kappa-hat); the basic
// checks must also have passed (a conforming Delaunay triangulation of the domain). Here a
// "midpoint" is a vertex inside an input segment's chain (for the shell variants an
// off-center split point too: the check then tests §6.1's analogue of the same claim).
// Every decision is exact: ∠prq ≤ κ̂ by verify/mesh/angle_bound.h's certified comparison, θ < π/3
// by cos θ > 1/2 on the exact dot product, and tan ∠prq ≥ sin θ / (2 − cos θ) as
// C (2 L − d) ≥ c D with C, D the cross and dot at r, c, d at x and L = |x−p||x−q|, squared
// where both sides are positive.
//
// No slack (issue 22): the bound is tight (Lemma 5.5.1's configuration, |p - s| = |p - x|), and
// its proof has p and q exactly on their segments. An engine's split point is rounded to
// doubles; where an angle is below the bound and p or q is not exactly on its input segment
// (exact orientation), the corner is outside the lemma's hypothesis and counted apart
// (details.below_bound_off_segment), never as holding; below the bound with both exactly on
// their segments is a failure.

CheckResult lemma_5_5_3(const TheoremInput& in, Check& check) {
  CheckResult r = check.result();
  Json& details = check.details;
  details["applicable"] = true;
  const AngleBound kappa(*in.options.kappa_hat_deg);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  // Input segments by endpoint, to find the common endpoint of two segments.
  const auto& segs = in.input.segments;
  std::size_t small = 0, case_b = 0, failures = 0, undecided = 0, off_segment = 0;
  Json off_segment_witness;
  double worst_deficit_deg = 0;
  Json failed_witnesses = Json::array();
  Rational dot, len2a, len2b, cross, d_x, c_x, l2_x, lhs, rhs;
  double closest_ratio = -1;  // smallest tan(angle) / tan(bound) among case (b) angles
  Json closest_witness;
  const auto& P = in.mesh.points;
  for (std::size_t t = 0; t < in.mesh.triangles.size(); ++t) {
    const auto& tri = in.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Index rv = tri.v[k], pv = tri.v[(k + 1) % 3], qv = tri.v[(k + 2) % 3];
      exact::dot(P[rv], P[pv], P[qv], dot);
      exact::squared_distance(P[rv], P[pv], len2a);
      exact::squared_distance(P[rv], P[qv], len2b);
      const AngleBound::Order o = kappa.compare(dot, len2a * len2b);
      if (o == AngleBound::Order::Above) continue;  // case (a)
      ++small;
      const auto fail = [&](const std::string& why) {
        ++failures;
        if (o == AngleBound::Order::Undecided) ++undecided;
        if (failed_witnesses.size() < 10) {
          failed_witnesses.push_back(Json{{"triangle", static_cast<long long>(t) + in.mesh.first_index},
                                          {"corner", point_json(P, rv, in.mesh.first_index)},
                                          {"problem", why}});
        }
      };
      const Index sp = pv < in.on_segment.size() ? in.on_segment[pv] : kNoIndex;
      const Index sq = qv < in.on_segment.size() ? in.on_segment[qv] : kNoIndex;
      if (sp == kNoIndex || sq == kNoIndex || sp == sq) {
        fail("an angle at most kappa-hat not opposite two midpoints on two input segments");
        continue;
      }
      const Segment& a = segs[sp];
      const Segment& b = segs[sq];
      Index x = kNoIndex;
      if (a.a == b.a || a.a == b.b) x = a.a;
      if (a.b == b.a || a.b == b.b) x = a.b;
      if (x == kNoIndex) {
        fail("opposite midpoints of two input segments that do not adjoin");
        continue;
      }
      const Point2& X = in.input.points[x];
      const Point2& u_end = in.input.points[a.a == x ? a.b : a.a];
      const Point2& v_end = in.input.points[b.a == x ? b.b : b.a];
      // θ at x between the two segments, exactly: cos θ > 1/2  <=>  d > 0 and 4 d^2 > |u|^2 |v|^2.
      exact::dot(X, u_end, v_end, d_x);
      exact::cross(X, u_end, v_end, c_x);
      if (c_x.sign() < 0) c_x = -c_x;
      Rational lu, lv;
      exact::squared_distance(X, u_end, lu);
      exact::squared_distance(X, v_end, lv);
      l2_x = lu * lv;
      if (!(d_x.sign() > 0 && 4 * d_x * d_x > l2_x)) {
        fail("opposite midpoints on adjoining segments meeting at an angle of 60 degrees or more");
        continue;
      }
      // tan ∠prq = C / D >= c / (2L - d), L = sqrt(l2_x); D > 0 since the angle is < 60°.
      exact::cross(P[rv], P[pv], P[qv], cross);
      if (cross.sign() < 0) cross = -cross;
      rhs = c_x * dot + cross * d_x;  // need 2 C L >= rhs
      bool holds = rhs.sign() <= 0;
      if (!holds) {
        lhs = 4 * cross * cross * l2_x;
        holds = lhs >= rhs * rhs;
      }
      const double theta = std::atan2(exact::approx(c_x), exact::approx(d_x));
      const double bound = std::atan(std::sin(theta) / (2 - std::cos(theta)));
      const double angle = std::atan2(exact::approx(cross), exact::approx(dot));
      if (!holds) {
        const double deficit_deg = (bound - angle) * 180 / M_PI;  // a reading, for the report
        const auto on_line = [&](Index v, const Segment& sg) {
          return exact::orient(in.input.points[sg.a], in.input.points[sg.b], P[v]) == 0;
        };
        if (!on_line(pv, a) || !on_line(qv, b)) {
          ++off_segment;
          worst_deficit_deg = std::max(worst_deficit_deg, deficit_deg);
          if (off_segment_witness.is_null()) {
            off_segment_witness = Json{{"triangle", static_cast<long long>(t) + in.mesh.first_index},
                                       {"corner", point_json(P, rv, in.mesh.first_index)},
                                       {"deficit_deg", deficit_deg}};
          }
          continue;
        }
        fail("smaller than arctan(sin theta / (2 - cos theta)) for the angle theta of its segments (exactly; "
             "about " + std::to_string(deficit_deg) + " degrees), its midpoints exactly on their segments");
        continue;
      }
      ++case_b;
      const double ratio = angle / bound;
      if (closest_ratio < 0 || ratio < closest_ratio) {
        closest_ratio = ratio;
        closest_witness = Json{{"triangle", static_cast<long long>(t) + in.mesh.first_index},
                               {"corner", point_json(P, rv, in.mesh.first_index)},
                               {"angle_deg", angle * 180 / M_PI},
                               {"theta_deg", theta * 180 / M_PI},
                               {"bound_deg", bound * 180 / M_PI}};
      }
    }
  }
  details.update({{"items", in.mesh.triangles.size() * 3}, {"angles_at_most_kappa_hat", small}, {"case_b", case_b},
                  {"failures", failures}, {"undecided", undecided}, {"below_bound_off_segment", off_segment},
                  {"worst_deficit_off_segment_deg", worst_deficit_deg}});
  if (!off_segment_witness.is_null()) details["below_bound_off_segment_witness"] = off_segment_witness;
  if (!failed_witnesses.empty()) details["failed"] = failed_witnesses;
  r.details = details;
  if (closest_ratio >= 0) r.worst = Json{{"smallest_angle_over_bound", closest_ratio}};
  r.witness = failures > 0 ? failed_witnesses[0] : closest_witness;
  r.passed = failures == 0;
  r.verdict = failures > 0 ? Verdict::Fails : undecided > 0 ? Verdict::Undecided : Verdict::Holds;
  char buf[320];
  std::snprintf(buf, sizeof buf, "%s; %zu angles <= kappa-hat, %zu of them case (b)%s%s",
                failures > 0 ? "FAILS" : undecided > 0 ? "UNDECIDED" : "holds", small, case_b,
                off_segment > 0 ? (" (" + std::to_string(off_segment) +
                                   " below the bound opposite a midpoint rounded off its segment: outside the lemma)")
                                      .c_str()
                                : "",
                failures > 0 ? (", " + std::to_string(failures) + " not").c_str() : "");
  r.summary = buf;
  return r;
}

}  // namespace drlab::verify
