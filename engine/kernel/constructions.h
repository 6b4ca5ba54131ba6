// Constructions of new points (inexact by nature: their coordinates are rounded to
// doubles) and the measurements the refinement policies make. Decisions that change the
// mesh's topology never use these numbers; they go through predicates.h.
#pragma once

#include <CGAL/Gmpq.h>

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

// Circumcenter of triangle abc, computed relative to a (Shewchuk's formulation in
// Triangle's findcircumcenter, which keeps the rounding error proportional to the
// triangle's size rather than to the coordinates' magnitude).
inline Point2 circumcenter(const Point2& a, const Point2& b, const Point2& c) {
  const double bx = b.x - a.x, by = b.y - a.y;
  const double cx = c.x - a.x, cy = c.y - a.y;
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double d = 2.0 * (bx * cy - by * cx);
  return {a.x + (cy * b2 - by * c2) / d, a.y + (bx * c2 - cx * b2) / d};
}

// The angle at vertex a of triangle abc, in radians, in [0, pi].
inline double angle_at(const Point2& a, const Point2& b, const Point2& c) {
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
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
  const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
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
