// The exact predicates (engine/kernel/predicates.h) on near-degenerate inputs whose true
// signs are known: computed here with exact rational arithmetic (GMP's mpq through
// Boost.Multiprecision; every double converts to a rational exactly), or exactly zero by
// construction (collinear integers, cocircular Pythagorean points, Thales' theorem).
#include "engine/kernel/predicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/multiprecision/gmp.hpp>
#include <cmath>
#include <vector>

namespace drlab::kernel {
namespace {

using Q = boost::multiprecision::mpq_rational;

Sign sign_of(const Q& q) { return q > 0 ? Sign::Positive : (q < 0 ? Sign::Negative : Sign::Zero); }

Sign orient_truth(const Point2& a, const Point2& b, const Point2& c) {
  const Q ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y);
  return sign_of((ax - cx) * (by - cy) - (ay - cy) * (bx - cx));
}

Sign incircle_truth(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Q adx = Q(a.x) - Q(d.x), ady = Q(a.y) - Q(d.y);
  const Q bdx = Q(b.x) - Q(d.x), bdy = Q(b.y) - Q(d.y);
  const Q cdx = Q(c.x) - Q(d.x), cdy = Q(c.y) - Q(d.y);
  const Q det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return sign_of(det);
}

Sign dot_truth(const Point2& a, const Point2& p, const Point2& b) {
  return sign_of((Q(a.x) - Q(p.x)) * (Q(b.x) - Q(p.x)) + (Q(a.y) - Q(p.y)) * (Q(b.y) - Q(p.y)));
}

Point2 scaled(const Point2& p, int e) { return {std::ldexp(p.x, e), std::ldexp(p.y, e)}; }

// ---- orient2d ---------------------------------------------------------------------------

// Shewchuk's and Kettner et al.'s classic failure of naive evaluation: the 256 x 256
// grid of doubles next to (0.5, 0.5) against the line through (12, 12) and (24, 24).
TEST(Orient2d, GridNearHalfAgainstExactRationals) {
  const double u = std::ldexp(1.0, -53);
  const Point2 b{12, 12}, c{24, 24};
  int zeros = 0, positives = 0, negatives = 0;
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      const Point2 a{0.5 + i * u, 0.5 + j * u};
      const Sign truth = orient_truth(a, b, c);
      ASSERT_EQ(orient2d(a, b, c), truth) << "i=" << i << " j=" << j;
      ASSERT_EQ(orient2d(b, c, a), truth);  // cyclic permutation keeps the sign
      ASSERT_EQ(orient2d(b, a, c), static_cast<Sign>(-to_int(truth)));
      zeros += truth == Sign::Zero;
      positives += truth == Sign::Positive;
      negatives += truth == Sign::Negative;
    }
  }
  // All three outcomes occur, so the test exercises every branch of the exact path.
  EXPECT_GT(zeros, 0);
  EXPECT_GT(positives, 0);
  EXPECT_GT(negatives, 0);
}

TEST(Orient2d, ExactlyCollinearFarFromTheOrigin) {
  const double big = 1e15;  // below 2^53: big + small integers are exact doubles
  for (int k = 1; k <= 50; ++k) {
    const Point2 a{big, big}, b{big + k, big + 2 * k}, c{big + 3 * k, big + 6 * k};
    EXPECT_EQ(orient2d(a, b, c), Sign::Zero) << k;
    const Point2 off{big + 3 * k, big + 6 * k + 1};
    EXPECT_EQ(orient2d(a, b, off), Sign::Positive) << k;
    EXPECT_EQ(orient2d(a, b, off), orient_truth(a, b, off));
  }
  // Collinear points whose naive determinant is a rounding error, with mixed scales.
  const Point2 p{-1e15, 3}, q{1e15 + 2, 3 + 1}, r{3e15 + 4, 3 + 2};  // slope 1/(2e15+2)
  EXPECT_EQ(orient2d(p, q, r), orient_truth(p, q, r));
  EXPECT_EQ(orient2d(p, q, r), Sign::Zero);
}

TEST(Orient2d, UnderflowAndOverflowGoExact) {
  const Point2 a{0, 0}, b{1, 0}, c{0, 1};
  for (int e : {-1074 + 2, -1000, -600, 500, 1000}) {
    const Point2 sa = scaled(a, e), sb = scaled(b, e), sc = scaled(c, e);
    EXPECT_EQ(orient2d(sa, sb, sc), Sign::Positive) << e;
    EXPECT_EQ(orient2d(sa, sb, scaled(Point2{2, 0}, e)), Sign::Zero) << e;
  }
}

// ---- incircle ---------------------------------------------------------------------------

// Integer points on the circle x^2 + y^2 = 65^2 (from Pythagorean triples), shifted by an
// integer centre far away: every four of them are exactly cocircular.
std::vector<Point2> circle65(double cx, double cy) {
  const int triples[][2] = {{65, 0}, {63, 16}, {60, 25}, {56, 33}, {52, 39}, {39, 52}, {33, 56}, {25, 60}, {16, 63}};
  std::vector<Point2> pts;
  for (const auto& t : triples) {
    for (int sx : {1, -1}) {
      for (int sy : {1, -1}) {
        pts.push_back({cx + sx * t[0], cy + sy * t[1]});
        pts.push_back({cx + sy * t[1], cy + sx * t[0]});
      }
    }
  }
  std::sort(pts.begin(), pts.end(), lex_less);  // (65, 0) and (0, 65) come out twice
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  return pts;
}

TEST(Incircle, PythagoreanPointsAreExactlyCocircular) {
  for (double centre : {0.0, 1e6, -3e9}) {
    const std::vector<Point2> pts = circle65(centre, centre + 7);
    ASSERT_EQ(pts.size(), 36u);  // r2(65^2) = 4 * (number of divisors of 5^2 13^2) = 36
    for (std::size_t i = 0; i + 3 < pts.size(); ++i) {
      const Point2 &a = pts[i], &b = pts[(i + 5) % pts.size()], &c = pts[(i + 11) % pts.size()], &d = pts[i + 3];
      EXPECT_EQ(incircle(a, b, c, d), Sign::Zero) << centre << " " << i;
      EXPECT_EQ(incircle_truth(a, b, c, d), Sign::Zero);
    }
  }
}

TEST(Incircle, SquareScaledToUnderflowAndOverflow) {
  // The unit square is cocircular; scaled by 2^-1000 the determinant's terms (degree 4)
  // underflow to zero in double, scaled by 2^500 they overflow to infinity.
  for (int e : {-1000, -500, 0, 250, 500}) {
    const Point2 a = scaled({0, 0}, e), b = scaled({1, 0}, e), c = scaled({1, 1}, e), d = scaled({0, 1}, e);
    EXPECT_EQ(incircle(a, b, c, d), Sign::Zero) << e;
    // Points one unit in the last place inside and outside the circle, at the corner (1, 1).
    const Point2 inside = scaled({std::nextafter(1.0, 0.0), 1}, e);
    const Point2 outside = scaled({std::nextafter(1.0, 2.0), 1}, e);
    EXPECT_EQ(incircle(a, b, d, inside), Sign::Positive) << e;  // a, b, d is counter-clockwise
    EXPECT_EQ(incircle(a, b, d, inside), incircle_truth(a, b, d, inside)) << e;
    EXPECT_EQ(incircle(a, b, d, outside), incircle_truth(a, b, d, outside)) << e;
    EXPECT_EQ(incircle(a, b, d, outside), Sign::Negative) << e;
  }
}

TEST(Incircle, TinyDistanceInsideAndOutside) {
  const Point2 a{-5, 0}, b{5, 0}, c{3, 4};  // counter-clockwise, circle x^2 + y^2 = 25
  EXPECT_EQ(incircle(a, b, c, {0, 5}), Sign::Zero);
  EXPECT_EQ(incircle(a, b, c, {0, std::nextafter(5.0, 0.0)}), Sign::Positive);
  EXPECT_EQ(incircle(a, b, c, {0, std::nextafter(5.0, 6.0)}), Sign::Negative);
  EXPECT_EQ(incircle(a, c, b, {0, std::nextafter(5.0, 0.0)}), Sign::Negative);  // clockwise flips
  // A point whose exact offset from the circle is far below double precision relative to
  // the coordinates: (4 + 2^-50, 3) lies outside x^2 + y^2 = 25.
  const Point2 d{4 + std::ldexp(1.0, -50), 3};
  EXPECT_EQ(incircle(a, b, c, d), Sign::Negative);
  EXPECT_EQ(incircle(a, b, c, d), incircle_truth(a, b, c, d));
}

// ---- diametral --------------------------------------------------------------------------

TEST(Diametral, ThalesRightAngleIsExactlyZero) {
  const Point2 a{-5, 0}, b{5, 0};
  for (const Point2 p : {Point2{3, 4}, Point2{-3, 4}, Point2{4, -3}, Point2{0, 5}, Point2{-5, 0}}) {
    EXPECT_EQ(diametral(a, p, b), Sign::Zero) << p.x << "," << p.y;
  }
  EXPECT_EQ(diametral(a, {3, std::nextafter(4.0, 0.0)}, b), Sign::Negative);  // inside: obtuse
  EXPECT_EQ(diametral(a, {3, std::nextafter(4.0, 5.0)}, b), Sign::Positive);  // outside: acute
  // The same right angle scaled to underflow and to overflow of the products.
  for (int e : {-1060, -700, 600, 1000}) {
    const Point2 sa = scaled(a, e), sb = scaled(b, e), sp = scaled({3, 4}, e);
    EXPECT_EQ(diametral(sa, sp, sb), Sign::Zero) << e;
    EXPECT_EQ(dot_truth(sa, sp, sb), Sign::Zero);
  }
  // (3, 4) is on the circle: in the closed disc, not in the open one.
  EXPECT_TRUE(encroaches({3, 4}, a, b, DiametralDisc::Closed));
  EXPECT_FALSE(encroaches({3, 4}, a, b, DiametralDisc::Open));
  EXPECT_TRUE(encroaches({3, std::nextafter(4.0, 0.0)}, a, b, DiametralDisc::Open));  // just inside
  for (const DiametralDisc d : {DiametralDisc::Open, DiametralDisc::Closed}) {
    EXPECT_FALSE(encroaches(a, a, b, d));  // an endpoint does not encroach its own segment
    EXPECT_FALSE(encroaches({3, 4.5}, a, b, d));
  }
}

TEST(Diametral, AgainstExactRationalsNearTheCircle) {
  const double u = std::ldexp(1.0, -52);
  const Point2 a{0.1, 0.3}, b{0.7, 0.9};  // inexact decimals: the circle has no exact points nearby
  const Point2 centre{0.4, 0.6};
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) {
      const Point2 p{centre.x + 0.3 + i * u, centre.y - 0.3 + j * u};
      ASSERT_EQ(diametral(a, p, b), dot_truth(a, p, b)) << i << " " << j;
    }
  }
}

// ---- the second stage: the filters on differences scaled up by a power of two ------------

Sign distance_truth(const Point2& p, const Point2& q, const Point2& r) {
  const Q qx = Q(q.x) - Q(p.x), qy = Q(q.y) - Q(p.y), rx = Q(r.x) - Q(p.x), ry = Q(r.y) - Q(p.y);
  return sign_of(qx * qx + qy * qy - (rx * rx + ry * ry));
}

// Near-degenerate configurations (a grid of ulps around a circle and a line, every sign
// present) moved towards the origin by 2^-e, down to differences of a few hundred least
// doubles: the first stage declines every one of them (its products are below kFilterFloor),
// so the second stage or the exact fallback decides each, and each sign must be the exact
// rational one. A second stage that scaled the wrong way, paired the differences wrongly or
// certified a tie fails here; the counts show that all three signs occur at every scale.
TEST(ScaledStage, TinyMagnitudesAgainstExactRationals) {
  const double u = std::ldexp(1.0, -52);
  for (int e : {0, 600, 1000, 1020}) {  // 0.6 · 2^-1020 is still a normal double: no ulp of the grid lost
    int signs[4][3] = {};
    for (int i = -6; i <= 6; ++i) {
      for (int j = -6; j <= 6; ++j) {
        // At i = j = 0: p = (0, 1) on the unit circle through a, c, b (so incircle is zero),
        // at a right angle over ab (Thales: the dot product is zero) and as far from o as b;
        // q = (1/2, 1/2) on the line through b and (0, 1).
        const Point2 a = scaled({-1, 0}, -e), b = scaled({1, 0}, -e), c = scaled({0, -1}, -e);
        const Point2 p = scaled({i * u, 1 + j * u}, -e), o = scaled({0, 0}, -e), top = scaled({0, 1}, -e);
        const Point2 q = scaled({0.5 + i * u, 0.5 + j * u}, -e);
        const Sign s[4] = {orient2d(b, top, q), incircle(a, c, b, p), diametral(a, p, b), compare_distance(o, p, b)};
        const Sign t[4] = {orient_truth(b, top, q), incircle_truth(a, c, b, p), dot_truth(a, p, b),
                           distance_truth(o, p, b)};
        for (int k = 0; k < 4; ++k) {
          ASSERT_EQ(s[k], t[k]) << "predicate " << k << " e=" << e << " i=" << i << " j=" << j;
          ++signs[k][to_int(t[k]) + 1];
        }
      }
    }
    for (int k = 0; k < 4; ++k) {
      EXPECT_GT(signs[k][0], 0) << "predicate " << k << " e=" << e;
      EXPECT_GT(signs[k][1], 0) << "predicate " << k << " e=" << e;
      EXPECT_GT(signs[k][2], 0) << "predicate " << k << " e=" << e;
    }
  }
}

// Differences of very different sizes in one call: the largest scaled into [1, 2), the least
// a subnormal that stays exact (scaling up loses no bits); and differences already large,
// which the second stage leaves alone (scaling down could lose the small ones).
TEST(ScaledStage, MixedMagnitudesAgainstExactRationals) {
  const double tiny = std::ldexp(1.0, -1074);
  const Point2 o{0, 0};
  for (int k = 1; k <= 40; ++k) {
    const Point2 a{std::ldexp(1.0, -900), 0}, b{0, std::ldexp(1.0, -900)};
    const Point2 c{k * tiny, std::ldexp(1.0, -900) - k * tiny};  // just inside the line ab, or on it
    EXPECT_EQ(orient2d(a, b, c), orient_truth(a, b, c)) << k;
    EXPECT_EQ(diametral(a, c, b), dot_truth(a, c, b)) << k;
    const Point2 r{k * tiny, 0}, s{0, k * tiny};
    EXPECT_EQ(compare_distance(o, r, s), Sign::Zero) << k;
    EXPECT_EQ(compare_distance(o, r, {0, (k + 1) * tiny}), Sign::Negative) << k;
    const Point2 big1{1e300, k * tiny}, big2{-1e300, 0};
    EXPECT_EQ(compare_distance(o, big1, big2), distance_truth(o, big1, big2)) << k;
  }
}

// ---- segments ---------------------------------------------------------------------------

TEST(Classify, TheFiveRelations) {
  using R = SegmentRelation;
  // Crossing at (1, 1).
  EXPECT_EQ(classify({0, 0}, {2, 2}, {0, 2}, {2, 0}), R::Cross);
  // Touching: (1, 1) is an endpoint of the second and interior to the first.
  EXPECT_EQ(classify({0, 0}, {2, 2}, {1, 1}, {3, 0}), R::Touch);
  EXPECT_EQ(classify({1, 1}, {3, 0}, {0, 0}, {2, 2}), R::Touch);
  // Overlapping collinear, contained, and identical (in either direction).
  EXPECT_EQ(classify({0, 0}, {2, 0}, {1, 0}, {3, 0}), R::Overlap);
  EXPECT_EQ(classify({0, 0}, {3, 0}, {1, 0}, {2, 0}), R::Overlap);
  EXPECT_EQ(classify({0, 0}, {3, 0}, {3, 0}, {0, 0}), R::Overlap);
  EXPECT_EQ(classify({0, 0}, {2, 0}, {0, 0}, {1, 0}), R::Overlap);  // shares an end and overlaps
  // Collinear but disjoint; collinear meeting only at an end.
  EXPECT_EQ(classify({0, 0}, {1, 0}, {2, 0}, {3, 0}), R::Disjoint);
  EXPECT_EQ(classify({0, 0}, {1, 0}, {1, 0}, {3, 0}), R::ShareEndpoint);
  // Sharing an endpoint at an angle.
  EXPECT_EQ(classify({0, 0}, {1, 0}, {0, 0}, {0, 1}), R::ShareEndpoint);
  // Disjoint, though their lines cross (outside both segments).
  EXPECT_EQ(classify({0, 0}, {1, 1}, {2, 0}, {3, -5}), R::Disjoint);
}

TEST(Classify, NearDegenerateDecidedExactly) {
  using R = SegmentRelation;
  const double third = 1.0 / 3.0;  // the double nearest 1/3: exactly on y = x
  // (third, third) is exactly on the diagonal, and strictly inside it.
  EXPECT_EQ(classify({0, 0}, {1, 1}, {third, third}, {1, 0}), R::Touch);
  EXPECT_TRUE(in_segment_interior({0, 0}, {1, 1}, {third, third}));
  // One unit in the last place off the diagonal: no contact at all, on either side.
  EXPECT_EQ(classify({0, 0}, {1, 1}, {third, std::nextafter(third, 0.0)}, {1, 0}), R::Disjoint);
  EXPECT_EQ(classify({0, 0}, {1, 1}, {third, std::nextafter(third, 1.0)}, {1, 0}), R::Cross);
  // Far from the origin (1e15 plus small integers, all exact doubles).
  const double big = 1e15;
  EXPECT_EQ(classify({big, big}, {big + 4, big + 4}, {big + 2, big + 2}, {big + 9, big}), R::Touch);
  EXPECT_EQ(classify({big, big}, {big + 4, big + 4}, {big + 2, big + 3}, {big + 9, big}), R::Cross);
  EXPECT_EQ(classify({big, big}, {big + 4, big + 4}, {big + 3, big + 2}, {big + 9, big}), R::Disjoint);
}

}  // namespace
}  // namespace drlab::kernel
