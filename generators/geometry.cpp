#include "generators/geometry.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "engine/kernel/predicates.h"

namespace drlab::generators {

namespace {

// (cos, sin) of an angle in the first octant's closure, given as a fraction `num/den` of a
// right angle with 0 <= num/den <= 1, and `rad` its value in radians; the 45-degree case is
// sqrt(1/2) for both (correctly rounded by IEEE 754), so that the reflection about 45 degrees
// is exact.
Point2 rotate_quadrant(double c, double s, int quadrant) {
  switch (quadrant & 3) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

}  // namespace

Point2 unit_pi_fraction(std::int64_t num, std::int64_t den) {
  // Work in units of pi / (2 den): a quarter turn is `den` units.
  const std::int64_t full = 4 * den;
  std::int64_t t = (2 * num) % full;
  if (t < 0) t += full;
  const int quadrant = static_cast<int>(t / den);
  const std::int64_t rem = t % den;
  double c, s;
  if (2 * rem == den) {
    c = s = std::sqrt(0.5);
  } else if (2 * rem < den) {
    const double a = static_cast<double>(rem) * kPi / (2.0 * static_cast<double>(den));
    c = std::cos(a), s = std::sin(a);
  } else {
    const double b = static_cast<double>(den - rem) * kPi / (2.0 * static_cast<double>(den));
    c = std::sin(b), s = std::cos(b);
  }
  if (rem == 0) c = 1.0, s = 0.0;
  return rotate_quadrant(c, s, quadrant);
}

Point2 unit_degrees(double d) {
  double r = std::fmod(d, 360.0);  // exact
  if (r < 0) r += 360.0;
  if (r >= 360.0) r = 0.0;
  int quadrant = 0;
  // Each subtraction is exact (Sterbenz: r / 2 <= 90 q <= r).
  if (r >= 270.0) quadrant = 3, r -= 270.0;
  else if (r >= 180.0) quadrant = 2, r -= 180.0;
  else if (r >= 90.0) quadrant = 1, r -= 90.0;
  double c, s;
  if (r == 45.0) {
    c = s = std::sqrt(0.5);
  } else if (r < 45.0) {
    const double a = r * (kPi / 180.0);
    c = std::cos(a), s = std::sin(a);
  } else {
    const double b = (90.0 - r) * (kPi / 180.0);  // 90 - r exact (Sterbenz)
    c = std::sin(b), s = std::cos(b);
  }
  if (r == 0.0) c = 1.0, s = 0.0;
  return rotate_quadrant(c, s, quadrant);
}

Point2 unit_radians(double r) { return {std::cos(r), std::sin(r)}; }

double length(Point2 v) { return std::hypot(v.x, v.y); }
double distance(Point2 a, Point2 b) { return length(a - b); }
double cross(Point2 u, Point2 v) { return u.x * v.y - u.y * v.x; }
double dot(Point2 u, Point2 v) { return u.x * v.x + u.y * v.y; }
double angle_between(Point2 u, Point2 v) { return std::atan2(std::fabs(cross(u, v)), dot(u, v)); }
double angle_at(Point2 o, Point2 a, Point2 b) { return angle_between(a - o, b - o); }
double degrees(double r) { return r * (180.0 / kPi); }
double radians(double d) { return d * (kPi / 180.0); }

double point_segment_distance(Point2 p, Point2 a, Point2 b) {
  const Point2 ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 == 0.0) return distance(p, a);
  double t = dot(p - a, ab) / len2;
  t = std::clamp(t, 0.0, 1.0);
  return distance(p, a + t * ab);
}

double segment_segment_distance(Point2 a, Point2 b, Point2 c, Point2 d) {
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

Point2 circumcenter(Point2 a, Point2 b, Point2 c) {
  const Point2 u = b - a, v = c - a;
  const double d = 2.0 * cross(u, v);
  const double uu = dot(u, u), vv = dot(v, v);
  return {a.x + (v.y * uu - u.y * vv) / d, a.y + (u.x * vv - v.x * uu) / d};
}

Box bounding_box(const std::vector<Point2>& points) {
  Box b{0, 0, 0, 0};
  if (points.empty()) return b;
  b = {points[0].x, points[0].y, points[0].x, points[0].y};
  for (const Point2& p : points) {
    b.xmin = std::min(b.xmin, p.x), b.xmax = std::max(b.xmax, p.x);
    b.ymin = std::min(b.ymin, p.y), b.ymax = std::max(b.ymax, p.y);
  }
  return b;
}

std::vector<AngleAt> vertex_angles(const Pslg& g) {
  std::vector<std::vector<Point2>> dirs(g.points.size());
  for (const Segment& s : g.segments) {
    dirs[s.a].push_back(g.points[s.b] - g.points[s.a]);
    dirs[s.b].push_back(g.points[s.a] - g.points[s.b]);
  }
  std::vector<AngleAt> out;
  for (Index v = 0; v < dirs.size(); ++v) {
    auto& d = dirs[v];
    if (d.size() < 2) continue;
    std::sort(d.begin(), d.end(), [](Point2 p, Point2 q) { return std::atan2(p.y, p.x) < std::atan2(q.y, q.x); });
    // Consecutive directions in angular order; for the one gap that may exceed pi,
    // angle_between gives 2 pi minus it, the sum of the other gaps, never below their minimum.
    double best = kPi;
    for (std::size_t i = 0; i < d.size(); ++i) best = std::min(best, angle_between(d[i], d[(i + 1) % d.size()]));
    out.push_back({v, best});
  }
  return out;
}

std::optional<double> smallest_input_angle(const Pslg& g) {
  std::optional<double> best;
  for (const AngleAt& a : vertex_angles(g))
    if (!best || a.angle < *best) best = a.angle;
  return best;
}

bool hull_is_union_of_segments(const Pslg& g) {
  using kernel::Sign;
  const std::size_t n = g.points.size();
  if (n < 2) return true;
  std::vector<Index> idx(n);
  for (Index i = 0; i < n; ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](Index a, Index b) { return kernel::lex_less(g.points[a], g.points[b]); });
  // Andrew's monotone chain keeping only strict hull vertices (collinear points dropped).
  std::vector<Index> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = pass == 0 ? idx[k] : idx[n - 1 - k];
      while (hull.size() >= start + 2 &&
             kernel::orient2d(g.points[hull[hull.size() - 2]], g.points[hull.back()], g.points[i]) != Sign::Positive)
        hull.pop_back();
      hull.push_back(i);
    }
    hull.pop_back();  // the last point starts the other chain
  }
  std::set<std::pair<Index, Index>> segs;
  for (const Segment& s : g.segments) segs.insert(std::minmax(s.a, s.b));
  if (hull.size() < 2) return true;
  const std::size_t edges = hull.size() == 2 ? 1 : hull.size();
  for (std::size_t e = 0; e < edges; ++e) {
    const Point2 a = g.points[hull[e]], b = g.points[hull[(e + 1) % hull.size()]];
    std::vector<Index> on;
    for (Index i = 0; i < n; ++i)
      if (kernel::on_segment(a, b, g.points[i])) on.push_back(i);
    // Collinear points sort along the edge by lexicographic order (reversed if b < a).
    const bool forward = kernel::lex_less(a, b);
    std::sort(on.begin(), on.end(), [&](Index p, Index q) {
      return forward ? kernel::lex_less(g.points[p], g.points[q]) : kernel::lex_less(g.points[q], g.points[p]);
    });
    for (std::size_t k = 0; k + 1 < on.size(); ++k)
      if (!segs.count(std::minmax(on[k], on[k + 1]))) return false;
  }
  return true;
}

}  // namespace drlab::generators
