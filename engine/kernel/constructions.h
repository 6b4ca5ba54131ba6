// Constructions of new points (inexact by nature: their coordinates are rounded to
// doubles) and the measurements the refinement policies make. Decisions that change the
// mesh's topology never use these numbers; they go through predicates.h.
#pragma once

#include <CGAL/Gmpq.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/core/pslg.h"

namespace drlab::kernel {

inline Point2 midpoint(const Point2& a, const Point2& b) { return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}; }

inline double squared_distance(const Point2& a, const Point2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}
inline double distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The point at distance d from a towards b.
inline Point2 point_towards(const Point2& a, const Point2& b, double d) {
  const double len = distance(a, b);
  const double t = d / len;
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

// An exact parameter t along a segment ab, the point a + t (b - a): a GMP rational. The
// refinement loop keeps one for each end of every subsegment, on its input segment
// (engine/state/refine_state.h): midpoint splits make dyadic rationals, Chew's pre-split
// i/n, the shells' off-center splits a double (itself a dyadic rational).
using SegmentParam = CGAL::Gmpq;

// The correctly rounded image of the exact point a + t (b - a): each coordinate computed
// exactly (GMP) and rounded once, to nearest with ties to even (MPFR), for results in the
// range of normal doubles (a subnormal result may be rounded twice). A split point made so
// from its input segment's endpoints lies within half a unit in the last place, in each
// coordinate, of a point of that segment, however deep the split.
Point2 point_on_segment(const Point2& a, const Point2& b, const SegmentParam& t);
// The same for t = t_num / 2^t_den_pow2.
Point2 point_on_segment(const Point2& a, const Point2& b, std::int64_t t_num, int t_den_pow2);

// The differences u = b - a, v = c - a, scaled by 2^-exponent when they are so small (or so
// large) that products of up to four of them leave the normal doubles: below 2^-250 a fourth
// power underflows, above 2^250 it overflows, although the triangle's circumcenter, angles
// and shape are perfectly representable. Scaling by a power of two is exact, and binary
// floating point is scale-invariant while nothing underflows, so a measure computed on the
// scaled differences is the one the unscaled formula gives in the safe range (exponent 0
// there: every result in that range is bit-identical to the plain formula's). Runs to the
// precision floor reach such sizes: recursion-1 (Figure 7) halves around its centre to 1e-300.
struct ScaledDifferences {
  double ux, uy, vx, vy;
  int exponent = 0;
  ScaledDifferences(const Point2& a, const Point2& b, const Point2& c)
      : ux(b.x - a.x), uy(b.y - a.y), vx(c.x - a.x), vy(c.y - a.y) {
    const double m = std::max({std::fabs(ux), std::fabs(uy), std::fabs(vx), std::fabs(vy)});
    if (m != 0 && std::isfinite(m) && (m < 0x1p-250 || m > 0x1p250)) {
      exponent = std::ilogb(m);
      ux = std::ldexp(ux, -exponent);
      uy = std::ldexp(uy, -exponent);
      vx = std::ldexp(vx, -exponent);
      vy = std::ldexp(vy, -exponent);
    }
  }
};

// Circumcenter of triangle abc, computed relative to a (Shewchuk's formulation in
// Triangle's findcircumcenter, which keeps the rounding error proportional to the
// triangle's size rather than to the coordinates' magnitude).
//
// The numerators are of degree three in the differences: for triangles smaller than about
// 2^-340 they underflow (larger than 2^340, overflow) although the circumcenter itself is
// representable. Found by verify's Corollary 5.3.4 check on recursion-1's run to the precision
// floor: at size 1e-108 the "circumcenter" was 2.1 times farther from one corner than from
// another. Such differences are first scaled (ScaledDifferences).
inline Point2 circumcenter(const Point2& a, const Point2& b, const Point2& c) {
  const ScaledDifferences s(a, b, c);
  const double bx = s.ux, by = s.uy, cx = s.vx, cy = s.vy;
  const int e = s.exponent;
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double d = 2.0 * (bx * cy - by * cx);
  return {a.x + std::ldexp((cy * b2 - by * c2) / d, e), a.y + std::ldexp((bx * c2 - cx * b2) / d, e)};
}

// The angle at vertex a of triangle abc, in radians, in [0, pi].
inline double angle_at(const Point2& a, const Point2& b, const Point2& c) {
  const ScaledDifferences s(a, b, c);
  const double ux = s.ux, uy = s.uy, vx = s.vx, vy = s.vy;
  return std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy);
}

// A bound on an angle, with its cosine precomputed for compare_angle().
struct AngleBound {
  double radians = 0;
  double cosine = 1;
  AngleBound() = default;
  explicit AngleBound(double r) : radians(r), cosine(std::cos(r)) {}
};

// Sign of angle_at(a, b, c) - bound.radians: the same answer as comparing the atan2 value
// itself, but without calling atan2 unless the angle is within about 1e-9 rad of the
// bound. Why it agrees: the computed cosine u.v / sqrt(|u|^2 |v|^2) and the computed atan2
// each lie within a few units in the last place (relative to |u||v|, so within ~1e-15
// absolutely) of the true cosine and angle, and |d cos / d theta| <= 1, so a cosine more
// than 1e-9 from cos(bound) puts both the true and the atan2 angle on the same side of
// the bound. When the product of squared lengths is not a normal double (overflow,
// underflow, NaN) the filter declines and atan2 decides. This is a measurement used by
// the quality policies, not a topological predicate (see the header comment).
inline int compare_angle(const Point2& a, const Point2& b, const Point2& c, const AngleBound& bound) {
  constexpr double kMargin = 1e-9;
  const ScaledDifferences s(a, b, c);
  const double ux = s.ux, uy = s.uy, vx = s.vx, vy = s.vy;
  const double nn = (ux * ux + uy * uy) * (vx * vx + vy * vy);
  if (std::isnormal(nn)) {
    const double cosine = (ux * vx + uy * vy) / std::sqrt(nn);
    if (cosine > bound.cosine + kMargin) return -1;  // larger cosine: smaller angle
    if (cosine < bound.cosine - kMargin) return 1;
  }
  const double angle = std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy);
  return angle < bound.radians ? -1 : (angle > bound.radians ? 1 : 0);
}

inline double triangle_area(const Point2& a, const Point2& b, const Point2& c) {
  return 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

inline constexpr double kPi = 3.14159265358979323846;
inline double degrees(double radians) { return radians * (180.0 / kPi); }
inline double radians(double degrees) { return degrees * (kPi / 180.0); }

}  // namespace drlab::kernel
