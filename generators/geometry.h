// Small geometric helpers shared by the families: directions with exact symmetries, angle
// measurements, the optional bounding box, and the hull condition of Assumption 2.2.1(d).
//
// Constructions (a point at a given angle and length) use std::cos / std::sin, and the
// measurements std::atan2 / std::hypot (the lake's and random polygons' accept/reject tests on
// angles, the island sizes), std::pow in spiral's ratio bounds. Those are deterministic for a
// given libm (glibc's sin/cos are correctly rounded in practice), but the C++ standard does not
// require correct rounding: another libm could move a coordinate by an ulp, or flip a retry
// decision, which changes the output bytes though never the property a family guarantees
// (every family re-checks its property on the generated doubles, with exact predicates where
// possible). The golden-file test (tests/generators/test_output.cpp) is what detects it.
// Everything else is IEEE arithmetic (+, -, *, /, sqrt: correctly rounded) and is
// machine-independent as long as a * b + c is not contracted into an FMA (see random.h:
// true for baseline x86-64; other targets need -ffp-contract=off).
// To keep the special angles exact, directions at multiples of 90 degrees are produced
// exactly (cos(pi) is -1 and sin(pi) is 0, not 1.2e-16), and the octant symmetries
// (sin/cos swap at 45 degrees, mirror images) hold bit for bit.
//
// Decisions (orientation, on-segment, crossing) go through engine/kernel/predicates.h; the
// measurements here (angles, distances) are floating-point and used only to report and to
// choose parameters, never to decide validity.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::generators {

inline constexpr double kPi = 3.14159265358979323846;

// (cos(pi * num / den), sin(pi * num / den)) for integers num and den > 0, exact at multiples
// of pi/2 and exactly symmetric under the dihedral group of the square.
Point2 unit_pi_fraction(std::int64_t num, std::int64_t den);
// (cos d, sin d) for d in degrees; exact at multiples of 90 degrees, symmetric like the above.
Point2 unit_degrees(double degrees);
// (cos r, sin r) for r in radians (no special-casing).
Point2 unit_radians(double radians);

inline Point2 operator+(Point2 a, Point2 b) { return {a.x + b.x, a.y + b.y}; }
inline Point2 operator-(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
inline Point2 operator*(double s, Point2 a) { return {s * a.x, s * a.y}; }

double length(Point2 v);
double distance(Point2 a, Point2 b);
double cross(Point2 u, Point2 v);
double dot(Point2 u, Point2 v);
// Angle between vectors u and v in [0, pi], as atan2(|u x v|, u . v) (accurate for small angles).
double angle_between(Point2 u, Point2 v);
// Angle at vertex o between segments o-a and o-b, in [0, pi].
double angle_at(Point2 o, Point2 a, Point2 b);
double degrees(double radians);
double radians(double degrees);
// Distance from p to the closed segment ab.
double point_segment_distance(Point2 p, Point2 a, Point2 b);
// Distance between closed segments ab and cd that do not cross (min of endpoint distances).
double segment_segment_distance(Point2 a, Point2 b, Point2 c, Point2 d);
// Circumcenter of triangle abc (floating point).
Point2 circumcenter(Point2 a, Point2 b, Point2 c);

struct Box {
  double xmin, ymin, xmax, ymax;
};
Box bounding_box(const std::vector<Point2>& points);

// The smallest angle between two segments sharing an endpoint (the thesis's theta*,
// Assumption 2.2.1), in radians; nullopt when no two segments share an endpoint.
struct AngleAt {
  Index vertex = kNoIndex;
  double angle = 0.0;  // radians
};
std::optional<double> smallest_input_angle(const Pslg& g);
// For every vertex of degree >= 2, the smallest angle between two of its segments.
std::vector<AngleAt> vertex_angles(const Pslg& g);

// The bounding rectangle of the generators' `box` is kernel::add_bounding_box (kernel/hull.h),
// the one `drlab mesh --box` adds.

// Assumption 2.2.1(d): the boundary of the convex hull of the points is a union of segments.
// Decided exactly (orientation and on-segment predicates).
bool hull_is_union_of_segments(const Pslg& g);

}  // namespace drlab::generators
