// The one geometric predicates layer of the engine. Every orientation, in-circle and
// in-diametral-disc decision anywhere in engine/, generators/ (via validation) and cli/
// goes through these functions; nothing else compares floating-point geometry.
//
// Each predicate is exact for all finite double inputs. The fast path is a semi-static
// filter with Shewchuk's first-stage error bounds ("Adaptive Precision Floating-Point
// Arithmetic and Fast Robust Geometric Predicates", 1997: ccwerrboundA, iccerrboundA);
// when the filter cannot certify the sign (near-degenerate input, overflow to inf/NaN,
// or magnitudes small enough that underflow could void the error analysis) the call
// goes to a second stage, the same filter on the differences scaled up by a power of two
// (which decides the small-magnitude cases: predicates.cpp says why it is exact), and what that
// cannot certify falls through to CGAL's filtered-exact predicates (interval arithmetic, then
// exact multiprecision), so a sign is never guessed. No epsilon appears anywhere.
#pragma once

#include <cmath>
#include <cstdint>

#include "engine/core/enum_table.h"
#include "engine/core/pslg.h"

namespace drlab::kernel {

enum class Sign : int { Negative = -1, Zero = 0, Positive = 1 };

inline int to_int(Sign s) { return static_cast<int>(s); }

// Counters of predicate calls and of exact fallbacks (as geogram's CDT counts its
// predicates), per thread so that runs on different threads do not mix. They count only in
// a build configured with -DDRLAB_COUNT_PREDICATES=ON (an increment in the hottest code is
// not free, and the default build is the one benchmarked); such a build reports a run's
// counts in run.json's engine_report.predicates — how often the filter failed is how
// near-degenerate the run's geometry was.
struct PredicateCounters {
  std::uint64_t orient = 0, orient_exact = 0;
  std::uint64_t incircle = 0, incircle_exact = 0;
  std::uint64_t diametral = 0, diametral_exact = 0;
};
PredicateCounters& predicate_counters();

namespace detail {
Sign orient2d_exact(const Point2& a, const Point2& b, const Point2& c);
Sign incircle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
Sign dot_exact(const Point2& a, const Point2& p, const Point2& b);
Sign distance_exact(const Point2& p, const Point2& q, const Point2& r);
// Below this a product of rounded terms may be a denormal, where the relative error
// analysis of the filter no longer holds; such calls go exact.
inline constexpr double kFilterFloor = 1e-280;
inline constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
inline constexpr double kCcwErrBoundA = (3.0 + 16.0 * kEps) * kEps;
inline constexpr double kIccErrBoundA = (10.0 + 96.0 * kEps) * kEps;
inline constexpr double kDotErrBoundA = (3.0 + 16.0 * kEps) * kEps;  // same shape as orient
inline constexpr double kDistErrBoundA = 8.0 * kEps;
}  // namespace detail

// The filters, each a function of the differences it reads (so that the exact fallback can run
// the same filter again on the differences scaled by a power of two, detail:: in
// predicates.cpp). Each returns true and sets `out` when its error bound certifies the sign.
namespace detail {
// NaN/inf make both comparisons false: the filter then certifies nothing.
inline bool certified(double det, double errbound, Sign& out) {
  if ((det > errbound || -det > errbound) && errbound > kFilterFloor) {
    out = det > 0 ? Sign::Positive : Sign::Negative;
    return true;
  }
  return false;
}
// (acx, acy) = a - c, (bcx, bcy) = b - c.
inline bool orient2d_filter(double acx, double acy, double bcx, double bcy, Sign& out) {
  const double detleft = acx * bcy;
  const double detright = acy * bcx;
  return certified(detleft - detright, kCcwErrBoundA * (std::fabs(detleft) + std::fabs(detright)), out);
}
// a - d, b - d, c - d.
inline bool incircle_filter(double adx, double ady, double bdx, double bdy, double cdx, double cdy, Sign& out) {
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  return certified(det, kIccErrBoundA * permanent, out);
}
// a - p, b - p.
inline bool dot_filter(double apx, double apy, double bpx, double bpy, Sign& out) {
  const double t1 = apx * bpx;
  const double t2 = apy * bpy;
  return certified(t1 + t2, kDotErrBoundA * (std::fabs(t1) + std::fabs(t2)), out);
}
// q - p, r - p. Each squared distance carries a relative error below 4 eps (a rounded
// difference, squared, summed with non-negative terms); 8 eps of their sum bounds both with room.
inline bool distance_filter(double qx, double qy, double rx, double ry, Sign& out) {
  const double dq = qx * qx + qy * qy, dr = rx * rx + ry * ry;
  return certified(dq - dr, kDistErrBoundA * (dq + dr), out);
}
}  // namespace detail

// Sign of the area of triangle abc: Positive when a, b, c turn counter-clockwise.
inline Sign orient2d(const Point2& a, const Point2& b, const Point2& c) {
#ifdef DRLAB_COUNT_PREDICATES
  ++predicate_counters().orient;
#endif
  Sign s;
  if (detail::orient2d_filter(a.x - c.x, a.y - c.y, b.x - c.x, b.y - c.y, s)) return s;
  return detail::orient2d_exact(a, b, c);
}

// Positive when d lies strictly inside the circle through a, b, c (which must be
// counter-clockwise; for clockwise abc the sign flips), Zero when cocircular.
inline Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
#ifdef DRLAB_COUNT_PREDICATES
  ++predicate_counters().incircle;
#endif
  Sign s;
  if (detail::incircle_filter(a.x - d.x, a.y - d.y, b.x - d.x, b.y - d.y, c.x - d.x, c.y - d.y, s)) return s;
  return detail::incircle_exact(a, b, c, d);
}

// Sign of (a - p) . (b - p). Negative: p strictly inside the diametral circle of ab
// (the angle apb is obtuse); Zero: p on the circle (or p equals a or b); Positive:
// strictly outside. "p encroaches s" is tested by encroaches() below, on the open or the
// closed disc.
inline Sign diametral(const Point2& a, const Point2& p, const Point2& b) {
#ifdef DRLAB_COUNT_PREDICATES
  ++predicate_counters().diametral;
#endif
  Sign s;
  if (detail::dot_filter(a.x - p.x, a.y - p.y, b.x - p.x, b.y - p.y, s)) return s;
  return detail::dot_exact(a, p, b);
}

// Sign of |pq|^2 - |pr|^2: Negative when q is strictly nearer to p than r is.
inline Sign compare_distance(const Point2& p, const Point2& q, const Point2& r) {
  Sign s;
  if (detail::distance_filter(q.x - p.x, q.y - p.y, r.x - p.x, r.y - p.y, s)) return s;
  return detail::distance_exact(p, q, r);
}

// Which diametral disc "encroaches" means. The thesis's definition (§2.3: "p is inside the
// diametral circumball of the segment") and its proofs (Claim 3.1.2's strict inequality
// |x − a| < |x − p| cos θ) use the open disc; Triangle and CGAL treat a point on the circle
// as encroaching, the closed disc. Both are decided exactly; the engines take the choice as
// an option (--disc), the thesis's by default.
enum class DiametralDisc : std::uint8_t { Open, Closed };
inline constexpr EnumName<DiametralDisc> kDiametralDiscNames[] = {{DiametralDisc::Open, "open"},
                                                                  {DiametralDisc::Closed, "closed"}};

// p lies in the (open or closed) diametral disc of segment ab, and is not one of its endpoints.
inline bool encroaches(const Point2& p, const Point2& a, const Point2& b, DiametralDisc disc) {
  if (p == a || p == b) return false;
  const Sign s = diametral(a, p, b);
  return disc == DiametralDisc::Closed ? s != Sign::Positive : s == Sign::Negative;
}

// Exact comparisons of coordinates (trivially exact, named for readability).
inline bool lex_less(const Point2& a, const Point2& b) {
  return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// Point c lies on the closed segment ab (a != b), decided exactly.
bool on_segment(const Point2& a, const Point2& b, const Point2& c);
// c lies strictly inside segment ab (on it and distinct from both endpoints).
bool in_segment_interior(const Point2& a, const Point2& b, const Point2& c);

// How two closed segments ab and cd meet, decided exactly.
enum class SegmentRelation {
  Disjoint,         // no common point
  ShareEndpoint,    // meet only at a common endpoint (equal coordinates)
  Cross,            // interiors cross at a single point
  Touch,            // an endpoint of one lies in the other's interior
  Overlap,          // collinear with a common sub-segment of positive length
};
SegmentRelation classify(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

}  // namespace drlab::kernel
