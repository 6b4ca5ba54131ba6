// Angle bounds are certified: an angle exactly at a bound passes, one a hair below a
// lower bound (or above an upper one) fails, even when the hair is one ulp of the bound.
#include <gtest/gtest.h>
#include <mpfr.h>

#include <cmath>

#include "tests/verify/mesh_builders.h"
#include "verify/mesh/angle_bound.h"
#include "verify/verify.h"

namespace drlab::verify {
namespace {

const CheckResult& angles_of(const Report& r) { return *r.find("angles"); }

Report run(const testing::Case& c, std::optional<double> lo, std::optional<double> hi, bool constrained = false) {
  Options o;
  o.constrained = constrained;
  o.min_angle_deg = lo;
  o.max_angle_deg = hi;
  return verify_mesh(c.input, c.mesh, o);
}

TEST(verifyAngles, RightIsoscelesAtExactly45And90) {
  // Every triangle of the unit grid is right isosceles: angles exactly 45, 45, 90.
  const testing::Case c = testing::ring_with_bar();
  const Report r = run(c, 45.0, 90.0);
  EXPECT_TRUE(angles_of(r).passed) << angles_of(r).to_json().dump(2);
  EXPECT_NEAR(angles_of(r).worst.at("min_angle_deg").get<double>(), 45.0, 1e-12);
  EXPECT_NEAR(angles_of(r).worst.at("max_angle_deg").get<double>(), 90.0, 1e-12);
  const auto& b = angles_of(r).details.at("bounds");
  EXPECT_EQ(b.at("min_angle_deg").at("max_mpfr_bits_used"), 0);  // decided exactly, no MPFR

  const Report below = run(c, 45.0000001, std::nullopt);
  EXPECT_FALSE(angles_of(below).passed);
  EXPECT_EQ(angles_of(below).details.at("parts")[0].at("count"), 120);  // every triangle
  EXPECT_EQ(angles_of(below).details.at("parts")[2].at("count"), 0);    // none undecided

  EXPECT_TRUE(angles_of(run(c, 44.9999999, std::nullopt)).passed);
  EXPECT_FALSE(angles_of(run(c, std::nullopt, 89.9999999)).passed);
  EXPECT_TRUE(angles_of(run(c, std::nullopt, 90.0000001)).passed);
  // The largest double below 45 (a bound irrationally close to, but not at, 45 degrees).
  EXPECT_TRUE(angles_of(run(c, std::nextafter(45.0, 0.0), std::nullopt)).passed);
  EXPECT_FALSE(angles_of(run(c, std::nextafter(45.0, 90.0), std::nullopt)).passed);
}

// atan(1/2) in degrees, bracketed by the two doubles around it (computed here with MPFR's
// atan, independently of the verifier's cosine brackets).
std::pair<double, double> atan_half_degrees() {
  mpfr_t x, pi;
  mpfr_inits2(256, x, pi, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_d(x, 0.5, MPFR_RNDN);
  mpfr_atan(x, x, MPFR_RNDN);
  mpfr_const_pi(pi, MPFR_RNDN);
  mpfr_mul_ui(x, x, 180, MPFR_RNDN);
  mpfr_div(x, x, pi, MPFR_RNDN);
  const double lo = mpfr_get_d(x, MPFR_RNDD), hi = mpfr_get_d(x, MPFR_RNDU);
  mpfr_clears(x, pi, static_cast<mpfr_ptr>(nullptr));
  return {lo, hi};
}

TEST(verifyAngles, BoundOneUlpEitherSideOfAnIrrationalAngle) {
  // Cells 2 x 1: every triangle has angles atan(1/2), atan(2), 90 degrees.
  const testing::Case c = testing::grid_with_hole(6, 2, 1);
  const auto [lo, hi] = atan_half_degrees();
  ASSERT_EQ(std::nextafter(lo, 90.0), hi);
  EXPECT_TRUE(run(c, std::nullopt, std::nullopt).passed());
  EXPECT_TRUE(angles_of(run(c, lo, std::nullopt)).passed);   // atan(1/2) > lo
  EXPECT_FALSE(angles_of(run(c, hi, std::nullopt)).passed);  // atan(1/2) < hi
  const Report r = run(c, hi, std::nullopt);
  EXPECT_EQ(angles_of(r).details.at("parts")[2].at("count"), 0);  // decided, not undecided
  EXPECT_GT(angles_of(r).details.at("bounds").at("min_angle_deg").at("max_mpfr_bits_used"), 0);
  EXPECT_NEAR(angles_of(r).worst.at("min_angle_deg").get<double>(), lo, 1e-12);
}

TEST(verifyAngles, AngleBoundComparesExactly) {
  // (dot, len2) of the corner of a 3-4-5 triangle at the origin between (4,0) and (4,3):
  // cos = 16 / sqrt(16 * 25) = 4/5, the angle is atan(3/4) = 36.869897645844...
  const Rational dot = 16, len2 = 16 * 25;
  EXPECT_EQ(AngleBound(36.8698976458).compare(dot, len2), AngleBound::Order::Above);
  EXPECT_EQ(AngleBound(36.8698976459).compare(dot, len2), AngleBound::Order::Below);
  // Exact special values: 60 degrees against cos = 1/2, 90 against a right angle.
  EXPECT_EQ(AngleBound(60).compare(Rational(1), Rational(4)), AngleBound::Order::Equal);
  EXPECT_EQ(AngleBound(90).compare(Rational(0), Rational(7)), AngleBound::Order::Equal);
  EXPECT_EQ(AngleBound(120).compare(Rational(-1), Rational(4)), AngleBound::Order::Equal);
  EXPECT_EQ(AngleBound(135).compare(Rational(-1), Rational(3)), AngleBound::Order::Below);  // 125.26 deg
  EXPECT_THROW(AngleBound(-1), std::invalid_argument);
  EXPECT_THROW(AngleBound(std::nan("")), std::invalid_argument);
}

TEST(verifyAngles, ObtuseMaximumIsFound) {
  // A row of vertices spaced 1 under a row spaced 0.5, a quarter higher: the triangles
  // between have an apex angle of 2 atan(2) = 126.87 degrees. Those apexes encroach the
  // bases on the boundary, so this is a constrained Delaunay mesh, checked as one.
  const std::vector<testing::Row> rows = {{0, testing::range(0, 4, 1)},
                                          {0.25, testing::range(0, 4, 0.5)},
                                          {1.25, testing::range(0, 4, 0.5)}};
  testing::Case c;
  c.mesh = testing::row_mesh(rows);
  testing::PslgBuilder b;
  b.polygon({{0, 0}, {4, 0}, {4, 1.25}, {0, 1.25}});
  c.input = b.g;
  const Report r = run(c, std::nullopt, std::nullopt, true);
  EXPECT_TRUE(r.passed()) << r.to_json().dump(2);
  EXPECT_FALSE(run(c, std::nullopt, std::nullopt, false).find("delaunay")->passed);
  const double mx = angles_of(r).worst.at("max_angle_deg").get<double>();
  EXPECT_NEAR(mx, 2 * std::atan(2.0) * 180 / 3.14159265358979323846, 1e-9);
  EXPECT_FALSE(angles_of(run(c, std::nullopt, 120.0, true)).passed);
  EXPECT_TRUE(angles_of(run(c, std::nullopt, 127.0, true)).passed);
}

}  // namespace
}  // namespace drlab::verify

// The closed-form bounds of Chapter V are decided without a double (issue 22, requirement 4):
// kappa-hat <= arcsin 2^(-7/6) for the doubles on either side of the limit, and Lemma 5.5.3's
// arctan(sin theta / (2 - cos theta)) equal to a triangle's angle where it is (an exact
// equality no bracket could decide).
namespace drlab::verify::closed_forms {

TEST(verifyAngles, KappaHatLimitSeparatesTheDoublesOnEitherSideOfIt) {
  const AngleBound limit = kappa_hat_limit_bound();
  // The limit's reading, and the doubles around it: the exact limit lies strictly between two
  // adjacent doubles, so one is Below and the next Above, whichever the reading is.
  const double d = limit.degrees();
  const double down = std::nextafter(d, 0.0), up = std::nextafter(d, 90.0);
  const AngleBound::Order od = compare_bounds(AngleBound(down), limit);
  const AngleBound::Order ou = compare_bounds(AngleBound(up), limit);
  EXPECT_EQ(od, AngleBound::Order::Below);
  EXPECT_EQ(ou, AngleBound::Order::Above);
  const AngleBound::Order o = compare_bounds(AngleBound(d), limit);
  EXPECT_TRUE(o == AngleBound::Order::Below || o == AngleBound::Order::Above);
  // sin^2 of the limit is 2^(-7/3): an angle of 26 degrees is below it, 27 above (independent
  // of the bracket: 2^(-7/3) = 0.19843... and sin^2 26 = 0.19217..., sin^2 27 = 0.20611...).
  EXPECT_EQ(compare_bounds(AngleBound(26.0), limit), AngleBound::Order::Below);
  EXPECT_EQ(compare_bounds(AngleBound(27.0), limit), AngleBound::Order::Above);
  // Against Niven's exact bounds both ways round.
  EXPECT_EQ(compare_bounds(AngleBound(30.0), limit), AngleBound::Order::Above);
  EXPECT_EQ(compare_bounds(limit, AngleBound(30.0)), AngleBound::Order::Below);
  EXPECT_EQ(compare_bounds(AngleBound(30.0), AngleBound(45.0)), AngleBound::Order::Below);
  EXPECT_EQ(compare_bounds(AngleBound(45.0), AngleBound(45.0)), AngleBound::Order::Equal);
}

TEST(verifyAngles, LargestAngleBoundIsArccosOfOneMinusSqrt3) {
  const AngleBound b = largest_angle_bound();
  EXPECT_NEAR(b.degrees(), 137.0586, 1e-4);
  // 1 - sqrt 3 = -0.7320508... = cos(137.0586 deg): a corner with cos = -0.7320 (dot
  // -7320, |u|^2 |v|^2 = 10^8) is below the bound, one with cos = -0.7321 above.
  EXPECT_EQ(b.compare(Rational(-7320), Rational(100000000)), AngleBound::Order::Below);
  EXPECT_EQ(b.compare(Rational(-7321), Rational(100000000)), AngleBound::Order::Above);
  // 180 - 2 kappa exact for a kappa whose double 180 - 2 kappa rounds, and Niven's 120 for 30.
  EXPECT_EQ(supplement_of_twice(30.0).compare(Rational(-1), Rational(4)), AngleBound::Order::Equal);
  const double k = 26.449999999999999;
  const AngleBound s = supplement_of_twice(k);
  EXPECT_NEAR(s.degrees(), 180 - 2 * k, 1e-12);
}

TEST(verifyAngles, ArctanBoundOfLemma553IsDecidedExactlyAtEquality) {
  // theta at x = (0, 0) between (5, 0) and (3, 4): cos theta = 3/5, sin theta = 4/5, so
  // tan(bound) = (4/5) / (2 - 3/5) = 4/7. The corner at r = (0, 0) between (7, 0) and (7, 4)
  // has tan = 4/7 exactly: equal; (7, 4) moved by one ulp either way is below / above.
  const Point2 x{0, 0}, u{5, 0}, v{3, 4}, r{0, 0}, p{7, 0};
  EXPECT_EQ(compare_arctan_bound(r, p, Point2{7, 4}, x, u, v), 0);
  EXPECT_EQ(compare_arctan_bound(r, p, Point2{7, std::nextafter(4.0, 0.0)}, x, u, v), -1);
  EXPECT_EQ(compare_arctan_bound(r, p, Point2{7, std::nextafter(4.0, 5.0)}, x, u, v), 1);
  // An obtuse corner is above every value of the bound.
  EXPECT_EQ(compare_arctan_bound(r, p, Point2{-1, 1e-9}, x, u, v), 1);
}

}  // namespace drlab::verify::closed_forms
