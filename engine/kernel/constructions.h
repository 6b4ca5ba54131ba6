// Constructions of new points (inexact by nature: their coordinates are rounded to
// doubles) and the measurements the refinement policies make. Decisions that change the
// mesh's topology never use these numbers; they go through predicates.h.
#pragma once

#include <cmath>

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

inline double triangle_area(const Point2& a, const Point2& b, const Point2& c) {
  return 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

inline constexpr double kPi = 3.14159265358979323846;
inline double degrees(double radians) { return radians * (180.0 / kPi); }
inline double radians(double degrees) { return degrees * (kPi / 180.0); }

}  // namespace drlab::kernel
