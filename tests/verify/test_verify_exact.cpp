// The integer path of verify/exact.h (coordinates over a common power of two) must agree
// with the plain mpq_rational evaluation of the same polynomials -- on random inputs, on
// exactly degenerate ones, and one ulp away from degenerate, across exponents from
// subnormal to huge.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "verify/mesh/angle_bound.h"
#include "verify/exact.h"

namespace drlab::verify {
namespace {

Rational Q(double x) { return Rational(x); }

int ref_orient(const Point2& a, const Point2& b, const Point2& c) {
  const Rational v = (Q(b.x) - Q(a.x)) * (Q(c.y) - Q(a.y)) - (Q(b.y) - Q(a.y)) * (Q(c.x) - Q(a.x));
  return v.sign();
}
int ref_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Rational adx = Q(a.x) - Q(d.x), ady = Q(a.y) - Q(d.y), bdx = Q(b.x) - Q(d.x), bdy = Q(b.y) - Q(d.y),
                 cdx = Q(c.x) - Q(d.x), cdy = Q(c.y) - Q(d.y);
  const Rational v = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                     (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return v.sign();
}
int ref_diametral(const Point2& a, const Point2& b, const Point2& p) {
  const Rational v = (Q(a.x) - Q(p.x)) * (Q(b.x) - Q(p.x)) + (Q(a.y) - Q(p.y)) * (Q(b.y) - Q(p.y));
  return v.sign();
}

// Random points at a chosen scale, plus degenerate configurations and their one-ulp
// neighbours.
struct Gen {
  std::mt19937_64 rng{20240611};
  double scale = 1;
  double coord() {
    std::uniform_real_distribution<double> u(-1, 1);
    return u(rng) * scale;
  }
  Point2 point() { return {coord(), coord()}; }
  static double nudge(double x, int ulps) {
    const double dir = ulps > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
    for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, dir);
    return x;
  }
};

TEST(verifyExact, IntegerPathAgreesWithRationals) {
  Gen g;
  int degenerate_seen = 0;
  for (double scale : {1e-310, 1e-200, 1e-20, 1.0, 3.0, 1e20, 1e200}) {
    g.scale = scale;
    for (int i = 0; i < 400; ++i) {
      const Point2 a = g.point(), b = g.point();
      Point2 c = g.point(), d = g.point();
      if (i % 4 == 1) {
        // c on the line ab (as nearly as doubles allow), then nudged by 0 or 1 ulp.
        c = {a.x + (b.x - a.x) * 0.5, a.y + (b.y - a.y) * 0.5};
        c.x = Gen::nudge(c.x, i % 3 - 1);
      }
      if (i % 4 == 2) {
        // a, b and the other two corners of their axis-aligned rectangle: cocircular exactly.
        c = {b.x, a.y};
        d = {a.x, b.y};
        d.y = Gen::nudge(d.y, i % 3 - 1);
      }
      ASSERT_EQ(exact::orient(a, b, c), ref_orient(a, b, c)) << a.x << " " << a.y;
      const bool ccw = ref_orient(a, b, c) > 0;
      const Point2& b2 = ccw ? b : c;
      const Point2& c2 = ccw ? c : b;
      ASSERT_EQ(exact::incircle(a, b2, c2, d), ref_incircle(a, b2, c2, d));
      ASSERT_EQ(exact::diametral_sign(a, b, d), ref_diametral(a, b, d));
      degenerate_seen += exact::orient(a, b, c) == 0 || exact::incircle(a, b2, c2, d) == 0;
    }
  }
  EXPECT_GT(degenerate_seen, 50);  // the degenerate cases really were degenerate
}

TEST(verifyExact, ZerosSignedZerosAndMixedExponents) {
  const Point2 a{0.0, -0.0}, b{1e-300, 0.0}, c{0.0, 1e300};
  EXPECT_EQ(exact::orient(a, b, c), 1);
  EXPECT_EQ(exact::orient(a, a, c), 0);
  const Point2 tiny{std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::denorm_min()};
  EXPECT_EQ(exact::orient(a, tiny, Point2{2 * tiny.x, 2 * tiny.y}), 0);
  EXPECT_EQ(exact::orient(a, tiny, Point2{2 * tiny.x, 3 * tiny.y}), 1);
  EXPECT_EQ(exact::diametral_sign({-1, 0}, {1, 0}, {0, 1}), 0);  // on the circle: closed disc
  EXPECT_EQ(exact::diametral_sign({-1, 0}, {1, 0}, {0, std::nextafter(1.0, 2.0)}), 1);
}

TEST(verifyExact, AreaAccumulatorIsTheExactSum) {
  Gen g;
  exact::AreaAccumulator acc;
  Rational ref = 0, c;
  for (double scale : {1e-30, 1.0, 1e30}) {
    g.scale = scale;
    for (int i = 0; i < 200; ++i) {
      const Point2 a = g.point(), b = g.point(), p = g.point();
      exact::cross(a, b, p, c);
      ref += c;
      EXPECT_EQ(acc.add_cross(a, b, p), c.sign());
    }
  }
  EXPECT_EQ(acc.value(), ref);
}

TEST(verifyExact, AngleFrameMatchesRationalDotsAndLengths) {
  Gen g;
  exact::AngleFrame f;
  Integer dot, len;
  Rational rdot, l1, l2;
  for (int i = 0; i < 300; ++i) {
    g.scale = i % 2 ? 1e-5 : 7.0;
    const Point2 p[3] = {g.point(), g.point(), g.point()};
    f.load(p[0], p[1], p[2]);
    for (int k = 0; k < 3; ++k) {
      f.dot(k, dot);
      f.len2_product(k, len);
      exact::dot(p[k], p[(k + 1) % 3], p[(k + 2) % 3], rdot);
      exact::squared_distance(p[k], p[(k + 1) % 3], l1);
      exact::squared_distance(p[k], p[(k + 2) % 3], l2);
      // Same angle: the integer and rational versions compare Equal against each other's
      // cosines, i.e. dot^2 / len agree exactly (and the signs of dot).
      EXPECT_EQ(dot.sign(), rdot.sign());
      const Rational ratio_int = Rational(dot) * Rational(dot) / Rational(len);
      const Rational ratio_rat = rdot * rdot / (l1 * l2);
      EXPECT_EQ(ratio_int, ratio_rat);
    }
  }
}

TEST(verifyExact, AngleLessOrdersAnglesAcrossScales) {
  // Angles of 30 (cos^2 = 3/4), 45, 90, 135 degrees given with different scales.
  const Integer d30 = 3, l30 = 12;    // cos = 3 / sqrt(12)
  const Integer d45 = 4, l45 = 32;    // cos = 4 / sqrt(32)
  const Integer d90 = 0, l90 = 5;
  const Integer d135 = -8, l135 = 128;
  EXPECT_TRUE(exact::angle_less(d30, l30, d45, l45));
  EXPECT_FALSE(exact::angle_less(d45, l45, d30, l30));
  EXPECT_TRUE(exact::angle_less(d45, l45, d90, l90));
  EXPECT_TRUE(exact::angle_less(d90, l90, d135, l135));
  EXPECT_FALSE(exact::angle_less(d45, l45, Integer(8), Integer(128)));  // equal angles
  EXPECT_EQ(AngleBound(30).compare(d30, l30), AngleBound::Order::Equal);
  EXPECT_EQ(AngleBound(135).compare(d135, l135), AngleBound::Order::Equal);
}

}  // namespace
}  // namespace drlab::verify
