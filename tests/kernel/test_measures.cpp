// The filtered measurements the refinement loop leans on, against their slow definitions:
// compare_angle() must give the answer of comparing the atan2 angle itself (quality
// decisions and the reported extremes must not change by being made faster), and
// compare_distance() the sign of exact rational arithmetic. Also the convex hull closure
// (`mesh --convex-hull`).
#include <gtest/gtest.h>

#include <boost/multiprecision/gmp.hpp>
#include <cmath>
#include <random>

#include "engine/kernel/constructions.h"
#include "engine/kernel/hull.h"
#include "engine/kernel/predicates.h"
#include "engine/kernel/validate.h"

namespace drlab::kernel {
namespace {

using Q = boost::multiprecision::mpq_rational;

int atan2_compare(const Point2& a, const Point2& b, const Point2& c, double bound) {
  const double t = angle_at(a, b, c);
  return t < bound ? -1 : (t > bound ? 1 : 0);
}

TEST(CompareAngle, AgreesWithAtan2OnRandomTriangles) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (double deg : {2.5, 20.7, 26.45, 30.0, 60.0, 120.0}) {
    const AngleBound bound(radians(deg));
    for (int i = 0; i < 20000; ++i) {
      const Point2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)};
      ASSERT_EQ(compare_angle(a, b, c, bound), atan2_compare(a, b, c, bound.radians)) << deg << " " << i;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 120000);
}

// Corners whose angle is the bound to within a few ulps: the filter must decline and
// atan2 decide, so the answer is still atan2's.
TEST(CompareAngle, AgreesWithAtan2WithinAnUlpOfTheBound) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> len(0.1, 10), rot(0, 6.283185307179586);
  for (double deg : {5.0, 20.7, 26.45, 45.0, 90.0}) {
    const AngleBound bound(radians(deg));
    for (int i = 0; i < 5000; ++i) {
      const double r0 = rot(rng), l1 = len(rng), l2 = len(rng);
      // Perturb the second ray's direction by -3..3 ulps of the bound.
      const double t = std::nextafter(bound.radians + (i % 7 - 3) * 4e-16, 0.0);
      const Point2 a{0.25, -0.5};
      const Point2 b{a.x + l1 * std::cos(r0), a.y + l1 * std::sin(r0)};
      const Point2 c{a.x + l2 * std::cos(r0 + t), a.y + l2 * std::sin(r0 + t)};
      ASSERT_EQ(compare_angle(a, b, c, bound), atan2_compare(a, b, c, bound.radians)) << deg << " " << i;
    }
  }
}

TEST(CompareAngle, ExtremeMagnitudesFallBackToAtan2) {
  const AngleBound bound(radians(20.7));
  for (int e : {-1070, -600, -300, 0, 300, 600, 1000}) {
    const Point2 a{0, 0}, b{std::ldexp(1.0, e), 0}, c{std::ldexp(1.0, e), std::ldexp(0.3, e)};
    EXPECT_EQ(compare_angle(a, b, c, bound), atan2_compare(a, b, c, bound.radians)) << e;
    EXPECT_EQ(compare_angle(b, c, a, bound), atan2_compare(b, c, a, bound.radians)) << e;
  }
}

Sign distance_truth(const Point2& p, const Point2& q, const Point2& r) {
  const Q dq = (Q(q.x) - Q(p.x)) * (Q(q.x) - Q(p.x)) + (Q(q.y) - Q(p.y)) * (Q(q.y) - Q(p.y));
  const Q dr = (Q(r.x) - Q(p.x)) * (Q(r.x) - Q(p.x)) + (Q(r.y) - Q(p.y)) * (Q(r.y) - Q(p.y));
  return dq < dr ? Sign::Negative : (dq > dr ? Sign::Positive : Sign::Zero);
}

// A rounded circumcenter is all but equidistant from its triangle's corners: which is
// nearest is decided exactly.
TEST(CompareDistance, CircumcentersAgainstExactRationals) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int ties_resolved = 0;
  for (int i = 0; i < 20000; ++i) {
    const Point2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)};
    const Point2 o = circumcenter(a, b, c);
    if (!std::isfinite(o.x) || !std::isfinite(o.y)) continue;
    for (auto [q, r] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      const Sign s = compare_distance(o, q, r);
      ASSERT_EQ(s, distance_truth(o, q, r)) << i;
      ties_resolved += squared_distance(o, q) == squared_distance(o, r) && s != Sign::Zero;
    }
  }
  // Rounded squared distances tie where the exact ones do not, often enough to matter.
  EXPECT_GT(ties_resolved, 0);
  EXPECT_EQ(compare_distance({0, 0}, {3, 4}, {5, 0}), Sign::Zero);
  EXPECT_EQ(compare_distance({0, 0}, {std::ldexp(3.0, -1060), 0}, {std::ldexp(4.0, -1060), 0}), Sign::Negative);
  EXPECT_EQ(compare_distance({0, 0}, {1e300, 1e300}, {-1e300, 1e300}), Sign::Zero);
}

// A triangle scaled by a power of two has its circumcenter scaled by the same power, exactly:
// binary floating point is scale-invariant until a product underflows or overflows. The
// numerators are cubic in the triangle's size, so at 2^-360 (recursion-1's precision-floor run
// reaches 1e-108 = 2^-358) and at 2^360 they would, and the unscaled formula's "circumcenter"
// is no longer equidistant from the corners; the construction scales there.
TEST(Circumcenter, IsExactlyScaleInvariantFarBelowAndAboveUnitSize) {
  const Point2 a{0, 0}, b{1, 0}, c{0.3, 0.8};
  const Point2 o = circumcenter(a, b, c);
  for (int e : {-360, -1000, 360, 900}) {
    const auto s = [&](const Point2& p) { return Point2{std::ldexp(p.x, e), std::ldexp(p.y, e)}; };
    const Point2 os = circumcenter(s(a), s(b), s(c));
    EXPECT_EQ(os.x, s(o).x) << e;
    EXPECT_EQ(os.y, s(o).y) << e;
  }
  // Away from the origin too: the offset from a is what is scaled.
  const Point2 d{std::ldexp(1.0, -400), std::ldexp(3.0, -400)};
  const Point2 od = circumcenter(d, {d.x + std::ldexp(1.0, -360), d.y}, {d.x, d.y + std::ldexp(1.0, -360)});
  EXPECT_EQ(od.x, d.x + std::ldexp(0.5, -360));
  EXPECT_EQ(od.y, d.y + std::ldexp(0.5, -360));
}

// ---- convex hull ----------------------------------------------------------------------

TEST(ConvexHull, KeepsCollinearBoundaryPointsCounterClockwise) {
  // A 3 x 3 grid: the boundary has 8 points, the centre is interior.
  std::vector<Point2> pts;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) pts.push_back({double(x), double(y)});
  const std::vector<Index> h = convex_hull_boundary(pts);
  const std::vector<Index> expected = {0, 1, 2, 5, 8, 7, 6, 3};
  EXPECT_EQ(h, expected);
  EXPECT_TRUE(convex_hull_boundary({{0, 0}, {1, 1}, {2, 2}}).empty());  // collinear: no interior
  EXPECT_TRUE(convex_hull_boundary({{0, 0}, {1, 1}}).empty());
}

TEST(ConvexHull, ClosingAFanAddsItsHullEdgesAndStaysValid) {
  // Three spokes from the origin and a point inside the hull; S0 already on the hull side.
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {0, 1}, {-1, -1}, {0.1, 0.1}};
  g.segments = {{0, 1, 0}, {0, 2, 0}, {0, 3, 0}};
  const HullClosure closed = close_convex_hull(g);
  EXPECT_EQ(closed.added, 3u);  // (1,0)-(0,1), (0,1)-(-1,-1), (-1,-1)-(1,0)
  EXPECT_TRUE(closed.pslg.has_segment_markers);
  EXPECT_TRUE(validate_pslg(closed.pslg).empty());
  for (std::size_t s = g.segments.size(); s < closed.pslg.segments.size(); ++s) {
    EXPECT_EQ(closed.pslg.segments[s].marker, 1);
  }
  // A hull edge that is already a segment is not added twice.
  Pslg square;
  square.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0.5}};
  square.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  const HullClosure sq = close_convex_hull(square);
  EXPECT_EQ(sq.added, 2u);  // (1,0)-(2,0.5) and (2,0.5)-(1,1); (1,0)-(1,1) is now interior
  EXPECT_TRUE(validate_pslg(sq.pslg).empty());
}

}  // namespace
}  // namespace drlab::kernel
