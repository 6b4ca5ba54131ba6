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
