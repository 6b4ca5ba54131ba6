// verify/lfs/rounded.h must give exactly exact::approx of the Rational corner quantities, and the
// double fast path of AngleBound (compare_enclosure on rounded::cosine_enclosure) exactly the
// Order of AngleBound::compare whenever it decides -- on adversarial corners: rounding ties
// (both parities), one unit beyond a tie in the last of 16 components, the gap change at
// powers of two, nearly collinear points one ulp off, corners within an ulp of a bound (the
// 60 degrees of an equilateral triangle rounded to doubles, an exact 45, 20.7 degrees), and
// coordinates from 2^-250 to 2^250; beyond that range the fallback must agree as well.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "verify/mesh/angle_bound.h"
#include "verify/exact.h"
#include "verify/lfs/rounded.h"

namespace drlab::verify {
namespace {

double ref_cross(const Point2& a, const Point2& b, const Point2& c) {
  Rational r;
  exact::cross(a, b, c, r);
  return exact::approx(r);
}
double ref_dot(const Point2& a, const Point2& b, const Point2& c) {
  Rational r;
  exact::dot(a, b, c, r);
  return exact::approx(r);
}
double ref_len2(const Point2& a, const Point2& b) {
  Rational r;
  exact::squared_distance(a, b, r);
  return exact::approx(r);
}

// Bitwise equality (so that -0 vs +0 or a NaN would show).
::testing::AssertionResult same(double x, double y) {
  if (std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::hexfloat << x << " vs " << y;
}

// verify/lfs/rounded.cpp's range: every coordinate 0 or of magnitude in [2^-250, 2^250].
bool in_range(const Point2& p) {
  for (double x : {p.x, p.y}) {
    if (x != 0 && !(std::fabs(x) >= 0x1p-250 && std::fabs(x) <= 0x1p250)) return false;
  }
  return true;
}

std::size_t fast_taken = 0, fast_skipped = 0;

// Every quantity on the fast path, which must be taken in range and agree with the Rationals;
// out of range (a random coordinate may be tiny) the fallback must agree.
void expect_fast(const Point2& a, const Point2& b, const Point2& c) {
  double v = 0;
  if (!in_range(a) || !in_range(b) || !in_range(c)) {
    ++fast_skipped;
    EXPECT_FALSE(rounded::fast_cross(a, b, c, v));
    EXPECT_TRUE(same(rounded::cross(a, b, c), ref_cross(a, b, c)));
    EXPECT_TRUE(same(rounded::dot(a, b, c), ref_dot(a, b, c)));
    EXPECT_TRUE(same(rounded::squared_distance(a, b), ref_len2(a, b)));
    return;
  }
  ++fast_taken;
  ASSERT_TRUE(rounded::fast_cross(a, b, c, v));
  EXPECT_TRUE(same(v, ref_cross(a, b, c))) << "cross " << a.x << "," << a.y << " " << b.x << "," << b.y << " " << c.x << "," << c.y;
  ASSERT_TRUE(rounded::fast_dot(a, b, c, v));
  EXPECT_TRUE(same(v, ref_dot(a, b, c))) << "dot";
  ASSERT_TRUE(rounded::fast_squared_distance(a, b, v));
  EXPECT_TRUE(same(v, ref_len2(a, b))) << "len2";
  ASSERT_TRUE(rounded::fast_squared_distance(a, c, v));
  EXPECT_TRUE(same(v, ref_len2(a, c))) << "len2";
  EXPECT_TRUE(same(rounded::cross(a, b, c), ref_cross(a, b, c)));
  EXPECT_TRUE(same(rounded::corner_angle(a, b, c), std::atan2(std::fabs(ref_cross(a, b, c)), ref_dot(a, b, c))));
}

Point2 scaled(const Point2& p, double s) { return {p.x * s, p.y * s}; }

TEST(Rounded, TiesRoundToEvenBothWays) {
  // dot = 2^53 + 1: halfway between 2^53 (even) and 2^53 + 2: rounds down.
  EXPECT_TRUE(same(rounded::dot({0, 0}, {0x1p27, 1}, {0x1p26, 1}), 0x1p53));
  // dot = 2^53 + 3: halfway between 2^53 + 2 (odd significand) and 2^53 + 4: rounds up.
  EXPECT_TRUE(same(rounded::dot({0, 0}, {0x1p27, 1}, {0x1p26, 3}), 0x1p53 + 4));
  // 2^53 + 1 + 2^-40: just past the midpoint, decided by the smallest component only.
  EXPECT_TRUE(same(rounded::dot({0, 0}, {0x1p27, 1}, {0x1p26, 1 + 0x1p-40}), 0x1p53 + 2));
  // 2^53 + 1 - 2^-40: just before it.
  EXPECT_TRUE(same(rounded::dot({0, 0}, {0x1p27, 1}, {0x1p26, 1 - 0x1p-41}), 0x1p53));
  // Below a power of two the gap halves: 2^53 - 1/2 is the midpoint of 2^53 - 1 (odd) and 2^53.
  EXPECT_TRUE(same(rounded::dot({0, 0}, {0x1p27, 1}, {0x1p26, -0.5}), 0x1p53));
  EXPECT_TRUE(same(rounded::dot({0, 0}, {0x1p27, 1}, {0x1p26, -0.75}), 0x1p53 - 1));
  EXPECT_TRUE(same(rounded::dot({0, 0}, {0x1p27, 1}, {0x1p26, -0.25}), 0x1p53));
  // The same as cross products and squared lengths: (2^26 + 1)^2 + ... etc.
  EXPECT_TRUE(same(rounded::cross({0, 0}, {0x1p27, -1}, {1, 0x1p26}), ref_cross({0, 0}, {0x1p27, -1}, {1, 0x1p26})));
  EXPECT_TRUE(same(rounded::squared_distance({0, 0}, {0x1p26 + 1, 0}), ref_len2({0, 0}, {0x1p26 + 1, 0})));
  for (double s : {0x1p-200, 0x1p-100, 1.0, 0x1p100, 0x1p200}) {
    for (double y : {1.0, 3.0, 1 + 0x1p-40, 1 - 0x1p-41, -0.5, -0.75, -0.25, 5.0, 7.0}) {
      expect_fast({0, 0}, scaled({0x1p27, 1}, s), scaled({0x1p26, y}, s));
      // Off the origin: the differences are then themselves inexact in double (two parts each).
      const Point2 o{0.1 * s, -0.3 * s};
      expect_fast(o, {o.x + 0x1p27 * s, o.y + s}, {o.x + 0x1p26 * s, o.y + y * s});
    }
  }
}

TEST(Rounded, NearlyCollinearOneUlpApart) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int e : {-240, -120, -30, 0, 30, 120, 240}) {
    const double s = std::ldexp(1.0, e);
    for (int i = 0; i < 300; ++i) {
      const Point2 a{u(rng) * s, u(rng) * s}, d{u(rng) * s, u(rng) * s};
      const double t = u(rng);
      Point2 b{a.x + d.x, a.y + d.y}, c{a.x + t * d.x, a.y + t * d.y};
      expect_fast(a, b, c);
      for (int k = -3; k <= 3; ++k) {  // c moved by k ulps in y: orientations both ways, tiny crosses
        Point2 c2 = c;
        for (int j = 0; j < std::abs(k); ++j) c2.y = std::nextafter(c2.y, k > 0 ? 1e300 : -1e300);
        expect_fast(a, b, c2);
        expect_fast(c2, a, b);
      }
      expect_fast(a, a, b);  // a zero edge
    }
  }
}

TEST(Rounded, RandomAcrossScales) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> ex(-240, 240);
  for (int i = 0; i < 20000; ++i) {
    // Mixed exponents inside one triangle: a point near the origin, others far.
    const double s1 = std::ldexp(1.0, ex(rng)), s2 = std::ldexp(1.0, ex(rng)), s3 = std::ldexp(1.0, ex(rng));
    const Point2 a{u(rng) * s1, u(rng) * s1}, b{u(rng) * s2, u(rng) * s3}, c{u(rng) * s3, u(rng) * s1};
    expect_fast(a, b, c);
  }
  EXPECT_GT(fast_taken, 10 * fast_skipped);
}

TEST(Rounded, OutOfRangeFallsBackToTheRationals) {
  const double tiny = 0x1p-300, huge = 0x1p300, sub = std::numeric_limits<double>::denorm_min() * 3;
  const std::vector<Point2> pts{{tiny, 0}, {huge, 1}, {sub, -sub}, {0, 1}, {1e308, -1e308}, {0x1p-251, 0x1p251}};
  double v;
  EXPECT_FALSE(rounded::fast_cross(pts[0], pts[3], pts[1], v));
  for (const Point2& a : pts) {
    for (const Point2& b : pts) {
      for (const Point2& c : pts) {
        EXPECT_TRUE(same(rounded::cross(a, b, c), ref_cross(a, b, c)));
        EXPECT_TRUE(same(rounded::dot(a, b, c), ref_dot(a, b, c)));
        EXPECT_TRUE(same(rounded::squared_distance(a, b), ref_len2(a, b)));
      }
    }
  }
}

// compare_enclosure, where it decides, equals compare; over a corner family that it decides
// for most members, and whose cosines come within an ulp of the bound's.
void expect_filter_agrees(const AngleBound& bound, const Point2& r, const Point2& p, const Point2& q,
                          std::size_t& decided) {
  double lo, hi;
  Rational dot, la, lb;
  exact::dot(r, p, q, dot);
  exact::squared_distance(r, p, la);
  exact::squared_distance(r, q, lb);
  const AngleBound::Order exact_order = bound.compare(dot, la * lb);
  if (!rounded::cosine_enclosure(r, p, q, lo, hi)) return;
  ASSERT_LE(lo, hi);
  const auto o = bound.compare_enclosure(lo, hi);
  if (!o) return;
  ++decided;
  EXPECT_EQ(static_cast<int>(*o), static_cast<int>(exact_order))
      << "bound " << bound.degrees() << " corner " << r.x << "," << r.y << " " << p.x << "," << p.y << " " << q.x
      << "," << q.y;
}

TEST(Rounded, AngleFilterAgreesAtTheBound) {
  struct Case {
    double deg;
    double corner_deg;  // the corner family's angle
  };
  for (const Case cs : {Case{60, 60}, Case{45, 45}, Case{90, 90}, Case{20.7, 20.7}, Case{20.7 - 1e-9, 20.7},
                        Case{120, 120}, Case{30, 30}, Case{150, 150}, Case{0, 0.01}, Case{180, 179.99},
                        Case{133.4, 133.4}}) {
    const AngleBound bound(cs.deg);
    std::size_t decided = 0, total = 0;
    const double th = cs.corner_deg * 3.14159265358979323846 / 180;
    for (double s : {0x1p-240, 0x1p-60, 1.0, 0x1p60, 0x1p240}) {
      const Point2 r{0.375 * s, -1.25 * s};
      const Point2 p{r.x + s, r.y};
      const Point2 q0{r.x + std::cos(th) * s, r.y + std::sin(th) * s};
      for (int kx = -4; kx <= 4; ++kx) {
        for (int ky = -4; ky <= 4; ++ky) {
          Point2 q = q0;
          for (int j = 0; j < std::abs(kx); ++j) q.x = std::nextafter(q.x, kx > 0 ? 1e300 : -1e300);
          for (int j = 0; j < std::abs(ky); ++j) q.y = std::nextafter(q.y, ky > 0 ? 1e300 : -1e300);
          ++total;
          expect_filter_agrees(bound, r, p, q, decided);
          // 1e-6 relative further out: decided there, in the right direction.
          const Point2 far{r.x + (q.x - r.x) * (1 + 1e-6 * kx), r.y + (q.y - r.y) * (1 - 1e-6 * ky)};
          ++total;
          expect_filter_agrees(bound, r, p, far, decided);
        }
      }
    }
    // The fast path must actually be taken on the corners 1e-6 away (else this tests nothing).
    EXPECT_GT(decided, total / 4) << cs.deg;
  }
  // Exact 45 and 90 degrees (right isosceles): Equal under compare; the filter must not decide.
  for (double deg : {45.0, 90.0}) {
    const AngleBound bound(deg);
    double lo, hi;
    const Point2 r{3, 5}, p{7, 5}, q = deg == 45 ? Point2{7, 9} : Point2{3, 9};
    ASSERT_TRUE(rounded::cosine_enclosure(r, p, q, lo, hi));
    EXPECT_FALSE(bound.compare_enclosure(lo, hi).has_value()) << deg;
  }
}

TEST(Rounded, AngleFilterRandomCornersAgainstManyBounds) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double deg : {0.0, 1e-9, 5.0, 20.7, 30.0, 44.999999999, 60.0, 90.0, 120.000000001, 147.3, 180.0}) {
    const AngleBound bound(deg);
    std::size_t decided = 0;
    for (int i = 0; i < 3000; ++i) {
      const Point2 r{u(rng), u(rng)}, p{u(rng), u(rng)}, q{u(rng), u(rng)};
      expect_filter_agrees(bound, r, p, q, decided);
    }
    EXPECT_GT(decided, 2900u) << deg;
  }
}

}  // namespace
}  // namespace drlab::verify
