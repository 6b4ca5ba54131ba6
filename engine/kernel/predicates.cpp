// Exact fallbacks of the predicates layer. CGAL's Exact_predicates_inexact_constructions
// kernel evaluates its predicates with interval arithmetic and, when the interval cannot
// decide, with exact multiprecision arithmetic; doubles convert exactly, so the returned
// sign is the true sign for any finite input. Only this file includes CGAL's kernel, to
// keep the cost of its headers out of every other translation unit.
#include "engine/kernel/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <initializer_list>

namespace drlab::kernel {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
inline K::Point_2 cg(const Point2& p) { return {p.x, p.y}; }
inline Sign from_cgal(CGAL::Sign s) {
  return s == CGAL::POSITIVE ? Sign::Positive : (s == CGAL::NEGATIVE ? Sign::Negative : Sign::Zero);
}
}  // namespace

PredicateCounters& predicate_counters() {
  thread_local PredicateCounters counters;
  return counters;
}

// The second stage, before the exact arithmetic: the same filter on the differences scaled by
// a power of two. A run that reaches the precision floor near the origin (Refinement
// Recursion (I), the fans, the spirals: points 1e-307 apart) makes every product of its
// differences fall below kFilterFloor, where the first stage declines; the exact fallback
// then allocated GMP rationals for most predicates of the run (4.9 million allocations in
// 0.23 s on recursion-1 at κ = 15°, and twelve times the normal build's time under the
// sanitizers' allocator: issue 25, the test command). Scaled so that the largest difference is
// in [1, 2), the filter's products are far above the floor again. It decides the same sign:
// each difference is the rounded difference of two doubles (relative error at most 2^-53; a
// difference below the normal range is exact), multiplying it by 2^k is exact (no bits are
// lost scaling up, and the largest result is below 2), and the determinant of the scaled
// differences is the unscaled one times 2^(k·degree) > 0, so the filter's error analysis
// (Shewchuk's first-stage bounds) applies to the scaled values unchanged. What the filter
// still cannot certify (a true tie, a near-degenerate configuration) goes exact as before.
namespace {
// 2^-ilogb(max |v|) when the largest |v| is non-zero and below 1, else 0: only scaling up is
// exact (scaling down could push the smallest differences below the least double), and only
// small differences are what the first stage declines for lack of magnitude.
double scale_for(std::initializer_list<double> values) {
  double m = 0;
  for (double v : values) m = std::max(m, std::fabs(v));
  if (!(m > 0) || !(m < 1)) return 0;  // zero, NaN, or large enough already
  return std::ldexp(1.0, -std::ilogb(m));
}
}  // namespace

namespace detail {

Sign orient2d_exact(const Point2& a, const Point2& b, const Point2& c) {
  const double acx = a.x - c.x, acy = a.y - c.y, bcx = b.x - c.x, bcy = b.y - c.y;
  if (const double k = scale_for({acx, acy, bcx, bcy}); k != 0) {
    Sign s;
    if (orient2d_filter(acx * k, acy * k, bcx * k, bcy * k, s)) return s;
  }
#ifdef DRLAB_COUNT_PREDICATES
  ++predicate_counters().orient_exact;
#endif
  return from_cgal(CGAL::orientation(cg(a), cg(b), cg(c)));
}

Sign incircle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  if (const double k = scale_for({adx, ady, bdx, bdy, cdx, cdy}); k != 0) {
    Sign s;
    if (incircle_filter(adx * k, ady * k, bdx * k, bdy * k, cdx * k, cdy * k, s)) return s;
  }
#ifdef DRLAB_COUNT_PREDICATES
  ++predicate_counters().incircle_exact;
#endif
  // side_of_oriented_circle: ON_POSITIVE_SIDE when d is inside the circle of a
  // counter-clockwise abc, matching our convention.
  return from_cgal(CGAL::side_of_oriented_circle(cg(a), cg(b), cg(c), cg(d)));
}

Sign dot_exact(const Point2& a, const Point2& p, const Point2& b) {
  const double apx = a.x - p.x, apy = a.y - p.y, bpx = b.x - p.x, bpy = b.y - p.y;
  if (const double k = scale_for({apx, apy, bpx, bpy}); k != 0) {
    Sign s;
    if (dot_filter(apx * k, apy * k, bpx * k, bpy * k, s)) return s;
  }
#ifdef DRLAB_COUNT_PREDICATES
  ++predicate_counters().diametral_exact;
#endif
  // CGAL::angle(a, p, b) is the sign of (a - p).(b - p): ACUTE > 0, RIGHT = 0, OBTUSE < 0.
  const CGAL::Angle ang = CGAL::angle(cg(a), cg(p), cg(b));
  return ang == CGAL::ACUTE ? Sign::Positive : (ang == CGAL::OBTUSE ? Sign::Negative : Sign::Zero);
}

Sign distance_exact(const Point2& p, const Point2& q, const Point2& r) {
  const double qx = q.x - p.x, qy = q.y - p.y, rx = r.x - p.x, ry = r.y - p.y;
  if (const double k = scale_for({qx, qy, rx, ry}); k != 0) {
    Sign s;
    if (distance_filter(qx * k, qy * k, rx * k, ry * k, s)) return s;
  }
  const CGAL::Comparison_result c = CGAL::compare_distance_to_point(cg(p), cg(q), cg(r));
  return c == CGAL::SMALLER ? Sign::Negative : (c == CGAL::LARGER ? Sign::Positive : Sign::Zero);
}

}  // namespace detail

bool on_segment(const Point2& a, const Point2& b, const Point2& c) {
  if (orient2d(a, b, c) != Sign::Zero) return false;
  // Collinear: c on the closed segment iff (a - c).(b - c) <= 0.
  return diametral(a, c, b) != Sign::Positive;
}

bool in_segment_interior(const Point2& a, const Point2& b, const Point2& c) {
  if (c == a || c == b) return false;
  return on_segment(a, b, c);
}

SegmentRelation classify(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Sign o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const Sign o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 == Sign::Zero && o2 == Sign::Zero) {
    // Collinear: compare the overlap of the two intervals along the line exactly
    // through the on-segment tests.
    const bool c_in = in_segment_interior(a, b, c), d_in = in_segment_interior(a, b, d);
    const bool a_in = in_segment_interior(c, d, a), b_in = in_segment_interior(c, d, b);
    const int shared = (a == c) + (a == d) + (b == c) + (b == d);
    if (shared == 2) return SegmentRelation::Overlap;  // identical segments
    if (c_in || d_in || a_in || b_in) return SegmentRelation::Overlap;
    if (shared == 1) return SegmentRelation::ShareEndpoint;
    return SegmentRelation::Disjoint;
  }
  const bool share = a == c || a == d || b == c || b == d;
  if (share) {
    // Not collinear, so a shared endpoint is the only common point.
    return SegmentRelation::ShareEndpoint;
  }
  if (to_int(o1) * to_int(o2) < 0 && to_int(o3) * to_int(o4) < 0) return SegmentRelation::Cross;
  if ((o1 == Sign::Zero && in_segment_interior(a, b, c)) || (o2 == Sign::Zero && in_segment_interior(a, b, d)) ||
      (o3 == Sign::Zero && in_segment_interior(c, d, a)) || (o4 == Sign::Zero && in_segment_interior(c, d, b))) {
    return SegmentRelation::Touch;
  }
  return SegmentRelation::Disjoint;
}

}  // namespace drlab::kernel
