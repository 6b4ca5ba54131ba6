// How (QUALITY) treats the current segments a circumcenter encroaches.
//
// DelaunayEncroachment (§2.3, §5.1, §6.1; Chew's baseline): every committed point counts,
// whatever lies between it and the segment, and a circumcenter that encroaches any current
// segment is not committed; those segments are split instead. The search for them crosses
// constrained edges (see engine/refine/refiner.h for why the conflict region suffices).
//
// VisibleEncroachment (§6.2, Miller's runtime-analyzable variant): the triangulation is a
// constrained Delaunay triangulation throughout, only segments visible to the triangle
// count (the search stops at constrained edges), and the circumcenter is rejected only when
// the triangle "yields" to one of them (Figure 31): (a) the segment's midpoint is inside the
// triangle's circumcircle, or (b) the circumcenter is inside the diametral circle of one of
// the segment's two halves. Otherwise the circumcenter is committed and then every segment
// of the set is split. (CONFORMALITY') — split only for visible encroaching points — is the
// loop's apex test, which in a constrained Delaunay triangulation finds exactly the visible
// encroachers.
//
// The decision is a value the loop acts on, in the spirit of CGAL Mesh_2's
// Mesher_level::test_point_conflict (NO_CONFLICT / CONFLICT_BUT_ELEMENT_CAN_BE_RECONSIDERED /
// CONFLICT_AND_ELEMENT_SHOULD_BE_DROPPED): the policy says what to do with the point, the loop
// does it and never asks which rule decided.
#pragma once

#include <cstdint>
#include <span>

#include "engine/kernel/constructions.h"
#include "engine/kernel/predicates.h"
#include "engine/policies/quality.h"

namespace drlab::policies {

enum class EncroachDecision : std::uint8_t {
  // No current segment is encroached: commit the point (CGAL: NO_CONFLICT).
  Commit,
  // Do not commit; split the encroached segments and reconsider the triangle once they are
  // split (§2.3, Figure 4(l); CGAL: CONFLICT_BUT_ELEMENT_CAN_BE_RECONSIDERED).
  RejectAndSplit,
  // §6.2, the triangle does not yield: "commit to p, and then split every segment" it
  // encroaches (no CGAL counterpart: CGAL never commits an encroaching point).
  CommitThenSplit,
};

// The segments a candidate point encroaches, as the policy sees them.
struct EncroachedSegment {
  Point2 a, b;
};

// Both policies carry the diametral disc "encroaches" is decided on (kernel::DiametralDisc:
// open, the thesis's, by default).
struct DelaunayEncroachment {
  static constexpr const char* kName = "delaunay";
  static constexpr bool kSearchAcrossSegments = true;
  // While no current segment is encroached the triangulation is Delaunay (refiner.h's header,
  // (2)), and a committed circumcenter encroaches nothing, so it keeps it Delaunay: the loop
  // may then take a new vertex's nearest neighbour from its fan alone (Refiner::nearest_neighbour).
  static constexpr bool kDelaunayWhenNoneEncroached = true;
  kernel::DiametralDisc disc = kernel::DiametralDisc::Open;
  static DelaunayEncroachment from(const PolicyParams& p) { return {p.disc}; }

  [[nodiscard]] bool encroaches(const Point2& p, const Point2& a, const Point2& b) const {
    return kernel::encroaches(p, a, b, disc);
  }
  [[nodiscard]] EncroachDecision decide(const Point2 (&)[3], const Point2&,
                                        std::span<const EncroachedSegment> encroached) const {
    return encroached.empty() ? EncroachDecision::Commit : EncroachDecision::RejectAndSplit;
  }
};

struct VisibleEncroachment {
  static constexpr const char* kName = "visible-yield";
  static constexpr bool kSearchAcrossSegments = false;
  kernel::DiametralDisc disc = kernel::DiametralDisc::Open;
  static VisibleEncroachment from(const PolicyParams& p) { return {p.disc}; }

  [[nodiscard]] bool encroaches(const Point2& p, const Point2& a, const Point2& b) const {
    return kernel::encroaches(p, a, b, disc);
  }
  // Figure 31: the triangle yields to one of the segments -> reject; otherwise commit and split.
  [[nodiscard]] EncroachDecision decide(const Point2 (&t)[3], const Point2& c,
                                        std::span<const EncroachedSegment> encroached) const {
    if (encroached.empty()) return EncroachDecision::Commit;
    for (const EncroachedSegment& s : encroached) {
      if (yields(t[0], t[1], t[2], c, s.a, s.b)) return EncroachDecision::RejectAndSplit;
    }
    return EncroachDecision::CommitThenSplit;
  }

  // Does triangle (t0, t1, t2) with circumcenter c yield to segment (a, b)? (Figure 31.)
  // (a) is "inside the circumcircle", strictly (a midpoint on the circle does not make the
  // triangle yield); (b) is encroachment of a half, on the policy's disc.
  [[nodiscard]] bool yields(const Point2& t0, const Point2& t1, const Point2& t2, const Point2& c, const Point2& a,
                            const Point2& b) const {
    const Point2 m = kernel::midpoint(a, b);
    if (kernel::incircle(t0, t1, t2, m) == kernel::Sign::Positive) return true;  // (a)
    return encroaches(c, a, m) || encroaches(c, m, b);                          // (b)
  }
};

}  // namespace drlab::policies
