// The floating-point filters of verify/exact.h (orient, incircle, diametral sign) must never
// decide a sign that the exact rational computation contradicts. They are tested where a
// filter can go wrong: a few ulps from degenerate (collinear, cocircular, on the diametral
// circle), across the admissible magnitudes and beyond them (subnormal, huge: the filters
// must then leave the decision to the exact path). The inputs are chosen so that the plain
// double evaluation gets the sign wrong on many of them (checked below): a bound that is
// too small lets such a wrong sign through, and the test fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "verify/exact.h"

namespace drlab::verify {
namespace {

Rational Q(double x) { return Rational(x); }

Rational ref_orient(const Point2& a, const Point2& b, const Point2& c) {
  return (Q(b.x) - Q(a.x)) * (Q(c.y) - Q(a.y)) - (Q(b.y) - Q(a.y)) * (Q(c.x) - Q(a.x));
}
Rational ref_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const Rational adx = Q(a.x) - Q(d.x), ady = Q(a.y) - Q(d.y), bdx = Q(b.x) - Q(d.x), bdy = Q(b.y) - Q(d.y),
                 cdx = Q(c.x) - Q(d.x), cdy = Q(c.y) - Q(d.y);
  return (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
         (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
}
Rational ref_diametral(const Point2& a, const Point2& b, const Point2& p) {
  return (Q(a.x) - Q(p.x)) * (Q(b.x) - Q(p.x)) + (Q(a.y) - Q(p.y)) * (Q(b.y) - Q(p.y));
}

// The naive double evaluations, to show that the inputs are hard.
int naive_orient(const Point2& a, const Point2& b, const Point2& c) {
  const double v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return (v > 0) - (v < 0);
}
int naive_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y, cdx = c.x - d.x, cdy = c.y - d.y;
  const double v = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                   (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) + (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
  return (v > 0) - (v < 0);
}

double nudge(double x, int ulps) {
  const double dir = ulps > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, dir);
  return x;
}

struct Tally {
  int decided = 0, uncertain = 0, naive_wrong = 0;
};

// Checks one filter answer against the exact sign; counts.
void expect_sound(int filtered, int exact_sign, int full, Tally& t) {
  ASSERT_EQ(full, exact_sign);  // the public predicate is always exact
  if (filtered == exact::kUncertain) {
    ++t.uncertain;
  } else {
    ++t.decided;
    ASSERT_EQ(filtered, exact_sign);
  }
}

const double kScales[] = {1e-300, 0x1p-151, 0x1p-149, 1e-40, 1e-3, 1.0, 7.5, 1e3, 1e40, 0x1p149, 0x1p151, 1e300};

TEST(verifyFilter, OrientNearCollinear) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), t01(0, 1);
  Tally t;
  for (double scale : kScales) {
    for (int i = 0; i < 3000; ++i) {
      const Point2 a{u(rng) * scale, u(rng) * scale};
      const Point2 b = i % 3 == 0 ? Point2{a.x + u(rng) * scale * 1e-6, a.y + u(rng) * scale * 1e-6}
                                  : Point2{u(rng) * scale, u(rng) * scale};
      const double s = i % 5 == 0 ? 2 + t01(rng) : t01(rng);  // beyond b, or between
      Point2 c{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};  // rounded: near the line
      c.x = nudge(c.x, static_cast<int>(i % 7) - 3);
      c.y = nudge(c.y, static_cast<int>(i / 7 % 5) - 2);
      for (const auto& [p, q, r] : {std::tuple{a, b, c}, std::tuple{c, a, b}, std::tuple{b, c, a}, std::tuple{b, a, c}}) {
        const int e = ref_orient(p, q, r).sign();
        expect_sound(exact::orient_filter(p, q, r), e, exact::orient(p, q, r), t);
        if (scale >= 1e-40 && scale <= 1e40 && naive_orient(p, q, r) != e) ++t.naive_wrong;
      }
    }
  }
  EXPECT_GT(t.naive_wrong, 100);  // the inputs are hard for plain doubles ...
  EXPECT_GT(t.decided, 10000);    // ... yet the filter decides many of them
}

// The classic case (Kettner et al., "Classroom examples of robustness problems in geometric
// computations"): p = (0.5 + x ulp, 0.5 + y ulp) against the line through (12, 12), (24, 24).
TEST(verifyFilter, OrientUlpGrid) {
  Tally t;
  const Point2 q{12, 12}, r{24, 24};
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      const Point2 p{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53};
      const int e = ref_orient(p, q, r).sign();
      expect_sound(exact::orient_filter(p, q, r), e, exact::orient(p, q, r), t);
      if (naive_orient(p, q, r) != e) ++t.naive_wrong;
    }
  }
  EXPECT_GT(t.naive_wrong, 1000);
}

TEST(verifyFilter, IncircleNearCocircular) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ang(0, 6.283185307179586), u(-1, 1);
  Tally t;
  for (double scale : kScales) {
    for (int i = 0; i < 2000; ++i) {
      // Four points rounded from one circle, then nudged: cocircular up to rounding.
      const double cx = u(rng) * scale, cy = u(rng) * scale, rad = (0.5 + std::fabs(u(rng))) * scale;
      Point2 p[4];
      double th[4];
      for (double& x : th) x = ang(rng);
      std::sort(th, th + 3);  // a, b, c counter-clockwise
      for (int k = 0; k < 4; ++k) p[k] = {cx + rad * std::cos(th[k]), cy + rad * std::sin(th[k])};
      if (i % 2 == 0) {  // integer-ish cocircular points, exactly: (±3, ±4), (±5, 0), (0, ±5)
        const Point2 c5[] = {{3, 4}, {-4, 3}, {-5, 0}, {0, -5}, {5, 0}, {4, -3}};
        for (int k = 0; k < 4; ++k) p[k] = {c5[(i / 2 + k) % 6].x * scale, c5[(i / 2 + k) % 6].y * scale};
        if (ref_orient(p[0], p[1], p[2]).sign() < 0) std::swap(p[0], p[1]);
      }
      p[3].x = nudge(p[3].x, static_cast<int>(i % 5) - 2);
      p[3].y = nudge(p[3].y, static_cast<int>(i / 5 % 3) - 1);
      const int e = ref_incircle(p[0], p[1], p[2], p[3]).sign();
      expect_sound(exact::incircle_filter(p[0], p[1], p[2], p[3]), e, exact::incircle(p[0], p[1], p[2], p[3]), t);
      if (scale >= 1e-40 && scale <= 1e40 && naive_incircle(p[0], p[1], p[2], p[3]) != e) ++t.naive_wrong;
    }
  }
  EXPECT_GT(t.naive_wrong, 50);
  EXPECT_GT(t.decided, 0);
}

TEST(verifyFilter, DiametralNearCircle) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> ang(0, 6.283185307179586), u(-1, 1);
  Tally t;
  int naive_wrong = 0;
  for (double scale : kScales) {
    for (int i = 0; i < 3000; ++i) {
      const Point2 a{u(rng) * scale, u(rng) * scale}, b{u(rng) * scale, u(rng) * scale};
      const double mx = 0.5 * (a.x + b.x), my = 0.5 * (a.y + b.y);
      const double rad = 0.5 * std::hypot(b.x - a.x, b.y - a.y), th = ang(rng);
      Point2 p{mx + rad * std::cos(th), my + rad * std::sin(th)};  // on the circle up to rounding
      if (i % 3 == 0) p = a;                                        // an endpoint: exactly 0
      p.x = nudge(p.x, static_cast<int>(i % 5) - 2);
      p.y = nudge(p.y, static_cast<int>(i / 5 % 5) - 2);
      const int e = ref_diametral(a, b, p).sign();
      expect_sound(exact::diametral_filter(a, b, p), e, exact::diametral_sign(a, b, p), t);
      const double v = (a.x - p.x) * (b.x - p.x) + (a.y - p.y) * (b.y - p.y);
      if (scale >= 1e-40 && scale <= 1e40 && ((v > 0) - (v < 0)) != e) ++naive_wrong;
    }
  }
  EXPECT_GT(naive_wrong, 50);
  EXPECT_GT(t.decided, 5000);
}

// Outside the admissible magnitudes the filters never decide: the exact path does.
TEST(verifyFilter, OutOfRangeFallsBackToExact) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double sub = std::numeric_limits<double>::denorm_min();
  const Point2 o{0, 0}, x{1, 0}, y{0, 1};
  for (const Point2& bad : {Point2{sub, 0}, Point2{0, 1e-300}, Point2{1e300, 1}, Point2{0x1p151, 0},
                            Point2{inf, 0}, Point2{0, nan}}) {
    EXPECT_EQ(exact::orient_filter(o, x, bad), exact::kUncertain);
    EXPECT_EQ(exact::incircle_filter(o, x, y, bad), exact::kUncertain);
    EXPECT_EQ(exact::diametral_filter(o, x, bad), exact::kUncertain);
  }
  // Just inside the range they decide easy cases.
  EXPECT_EQ(exact::orient_filter(o, {0x1p150, 0}, {0, 0x1p-150}), 1);
  EXPECT_EQ(exact::incircle_filter(o, x, y, {0.5, 0.5}), 1);
  EXPECT_EQ(exact::diametral_filter(o, x, {0.5, 0.25}), -1);
  // Huge and tiny coordinates whose products would overflow or be subnormal: exact answers.
  const Point2 h1{1e300, 1e300}, h2{-1e300, 1e300}, h3{-1e300, -1e300}, h4{1e300, nudge(-1e300, 1)};
  EXPECT_EQ(exact::incircle(h1, h2, h3, h4), ref_incircle(h1, h2, h3, h4).sign());
  const Point2 t1{1e-310, 0}, t2{0, 1e-310}, t3{-1e-310, 0}, t4{0, nudge(-1e-310, 1)};
  EXPECT_EQ(exact::incircle(t1, t2, t3, t4), ref_incircle(t1, t2, t3, t4).sign());
}

}  // namespace
}  // namespace drlab::verify
