// Chew's first algorithm has no encroachment (§1.2 of the thesis; L. P. Chew,
// "Guaranteed-quality triangular meshes", TR 89-983, Cornell 1989): it maintains a
// Constrained Delaunay Triangulation and never splits a segment after the pre-split, and it
// never rejects a circumcenter. NoEncroachment is that rule as the loop's encroachment
// policy: no point encroaches anything, so (CONFORMALITY) never runs and every circumcenter
// is committed (EncroachDecision::Commit); the triangulation stays the constrained Delaunay
// triangulation of the points throughout (Lawson's flips never cross a constrained edge),
// and the output is verified as such.
//
// Where the thesis is silent — a circumcenter beyond a segment. Chew's lemma: when all
// vertices are at least h apart and every segment piece is at most √3 h long, no triangle of
// circumradius > h has its circumcenter beyond a segment. (For the triangle beside segment
// piece s whose apex angle opposite s is above 90°, the law of cosines gives
// |s|² >= a² + b² + ab >= 3h² with its other sides a, b >= h; yet |s| <= √3 h, and equality
// makes the circumradius at most h. The general case reduces to that one through the chain
// of triangles the segment from the triangle to its circumcenter crosses.) So in exact
// arithmetic, on inputs meeting those hypotheses, it does not happen. When it happens anyway
// — input vertices closer than h (a vertex near a segment, a corner below 60°, a pre-split
// that could not keep its pieces >= h), or the rounding of a circumcenter or of h at
// |s| = √3 h — the loop (engine/refine/refiner.h, kReportHidden) does this, and counts it in
// run.json's engine_report.chew:
//   * "hidden" here means exactly: the triangle is not in the conflict region of its
//     circumcenter c as the constrained insertion sees it (the triangles whose circumcircle
//     strictly contains c, reached from the triangle containing c without crossing a
//     constrained edge), i.e. committing c would not remove the triangle;
//   * c inside the domain: c is committed all the same (Chew adds the circumcenter to the
//     point set; the constrained insertion is well defined wherever c lies in the domain)
//     and counted as `hidden_committed`; the triangle survives and is not retried;
//   * c outside the domain (a hole, the exterior, beyond the hull) or exactly on a segment:
//     c is not committed (an event `rejected`, reason outside-domain / outside-hull /
//     on-segment), counted in engine_report.chew.rejected by reason; the triangle survives.
//     (A c beyond the hull need not be hidden: on input whose hull edges are not segments,
//     against Assumption 2.2.1(d), it is reached across an unconstrained hull edge.)
//   * never a segment split, never Ruppert's rejection-and-split: there is no fallback.
// The run still ends by the loop's rules (ok when no bad triangle is queued, or a budget, or
// the precision floor); engine_report.chew.triangles_above_h counts the domain triangles of
// the output whose circumradius still exceeds h (decided exactly), 0 whenever no hidden
// circumcenter occurred, and the status_detail of an `ok` run names them when there are any.
#pragma once

#include <span>

#include "engine/kernel/predicates.h"
#include "engine/policies/encroachment.h"

namespace drlab::policies {

struct NoEncroachment {
  static constexpr const char* kName = "none";
  // The conflict search stops at constrained edges, so the region it visits is the
  // constrained insertion's: the loop reads off it whether the triangle is hidden.
  static constexpr bool kSearchAcrossSegments = false;
  static constexpr bool kReportHidden = true;
  static NoEncroachment from(const PolicyParams&) { return {}; }

  [[nodiscard]] bool encroaches(const Point2&, const Point2&, const Point2&) const { return false; }
  [[nodiscard]] EncroachDecision decide(const Point2 (&)[3], const Point2&, std::span<const EncroachedSegment>) const {
    return EncroachDecision::Commit;
  }
};

}  // namespace drlab::policies
