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
#pragma once

#include "engine/kernel/constructions.h"
#include "engine/kernel/predicates.h"

namespace drlab::policies {

struct DelaunayEncroachment {
  static constexpr const char* kName = "delaunay";
  static constexpr bool kSearchAcrossSegments = true;
  static constexpr bool kYieldRule = false;
};

struct VisibleEncroachment {
  static constexpr const char* kName = "visible-yield";
  static constexpr bool kSearchAcrossSegments = false;
  static constexpr bool kYieldRule = true;

  // Does triangle (t0, t1, t2) with circumcenter c yield to segment (a, b)? (Figure 31.)
  static bool yields(const Point2& t0, const Point2& t1, const Point2& t2, const Point2& c, const Point2& a,
                     const Point2& b) {
    const Point2 m = kernel::midpoint(a, b);
    if (kernel::incircle(t0, t1, t2, m) == kernel::Sign::Positive) return true;  // (a)
    return kernel::encroaches(c, a, m) || kernel::encroaches(c, m, b);          // (b)
  }
};

}  // namespace drlab::policies
