// Chapter VII's bounds enclosed with MPFR intervals (verify/theorems/mpfr_interval.h,
// verify/theorems/ch7_bounds.cpp): each interval operation contains the value it encloses; an
// argument outside a function's domain encloses to the whole line; Theorem 7.2.2's min{(18),
// (19)} and Theorem 7.3.2's two lower bounds are enclosed tightly about the double formulas of
// verify/hypotheses/constants.cpp (which a wrong transcription of either would leave).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <mpfr.h>

#include "verify/hypotheses/constants.h"
#include "verify/theorems/ch7_support.h"
#include "verify/theorems/exact_alpha.h"
#include "verify/theorems/mpfr_interval.h"
#include "verify/theorems/theorems_ch7.h"

namespace {

using drlab::verify::chapter7::BoundInterval;
using drlab::verify::chapter7::MpfrInterval;
namespace constants = drlab::verify::constants;
namespace ch7 = drlab::verify::chapter7;

// lo <= x <= hi for a value x computed at 512 bits, as far as 512 bits tell (x's own error is
// ~1e-154 relative, far inside the 128-bit interval's width, ~1e-38).
bool contains(const MpfrInterval& i, mpfr_srcptr x) { return mpfr_lessequal_p(i.lo(), x) && mpfr_lessequal_p(x, i.hi()); }

struct Exact {
  mpfr_t x;
  Exact() { mpfr_init2(x, 512); }
  ~Exact() { mpfr_clear(x); }
};

TEST(MpfrInterval, EachOperationContainsTheValueItEncloses) {
  Exact e;
  const MpfrInterval two(2.0), three(3.0), half(0.5);
  mpfr_sqrt_ui(e.x, 2, MPFR_RNDN);
  const MpfrInterval s = sqrt(two);
  EXPECT_TRUE(contains(s, e.x));
  EXPECT_TRUE(mpfr_less_p(s.lo(), s.hi()));  // irrational: a true interval, not a point
  mpfr_set_ui(e.x, 3, MPFR_RNDN);
  mpfr_log(e.x, e.x, MPFR_RNDN);
  mpfr_div_ui(e.x, e.x, 8, MPFR_RNDN);
  mpfr_sin(e.x, e.x, MPFR_RNDN);
  EXPECT_TRUE(contains(sin(log(three) / MpfrInterval(8.0)), e.x));
  mpfr_const_pi(e.x, MPFR_RNDN);
  mpfr_div_ui(e.x, e.x, 7, MPFR_RNDN);
  mpfr_cos(e.x, e.x, MPFR_RNDN);
  EXPECT_TRUE(contains(cos(MpfrInterval::pi() / MpfrInterval(7.0)), e.x));
  // Subtraction and multiplication across signs: (0.5 - 3) * (2 - 3) = 2.5, exactly.
  const MpfrInterval p = (half - three) * (two - three);
  EXPECT_EQ(p.lo_double(), 2.5);
  EXPECT_EQ(p.hi_double(), 2.5);
  EXPECT_EQ(sqr(half - three).lo_double(), 6.25);
  // Outside a domain: the whole line, which decides nothing.
  EXPECT_FALSE((two / (half - half)).bounded());
  EXPECT_FALSE(log(half - three).bounded());
  EXPECT_FALSE(cos(MpfrInterval(4.0)).bounded());
  EXPECT_FALSE(sin(MpfrInterval(-0.25)).bounded());
}

drlab::TriMesh one_triangle(drlab::Point2 a, drlab::Point2 b, drlab::Point2 c) {
  drlab::TriMesh m;
  m.points = {a, b, c};
  m.triangles.push_back({{0, 1, 2}});
  return m;
}

TEST(Ch7Bounds, TheWhirlBoundIsEnclosedTightlyAboutItsDoubleFormula) {
  // Minimum angles from 45 degrees (the grid) down to the precision floor's thin triangles.
  const std::vector<drlab::TriMesh> meshes = {one_triangle({0, 0}, {1, 0}, {0, 1}),
                                              one_triangle({0, 0}, {1, 0}, {0.5, 0.7}),
                                              one_triangle({0, 0}, {1, 0}, {0.5, 0.2}),
                                              one_triangle({0, 0}, {3, 0}, {1.1, 0.05})};
  int smaller_18 = 0, smaller_19 = 0;  // which of (18), (19) is the minimum: both must be met
  for (const drlab::TriMesh& m : meshes) {
    const double alpha = drlab::verify::minimum_angle(m);
    const double d = ch7::whirl_bound(alpha);
    (constants::whirl_bound_18(alpha) < constants::whirl_bound_19(alpha) ? smaller_18 : smaller_19) += 1;
    const BoundInterval b = ch7::enclose_whirl_bound(drlab::verify::exact_minimum_angle(m));
    ASSERT_TRUE(std::isfinite(b.lo) && std::isfinite(b.hi)) << alpha;
    EXPECT_LE(b.lo, b.hi);
    EXPECT_LE(b.hi - b.lo, 4e-16 * std::fabs(b.hi)) << "a few ulps wide at alpha " << alpha;
    // The double formula errs by far less than 1e-12 relative; a wrong transcription by more.
    EXPECT_NEAR(d, 0.5 * (b.lo + b.hi), 1e-12 * std::fabs(d)) << "alpha " << constants::deg(alpha) << " deg";
  }
  EXPECT_GT(smaller_18, 0);  // the thin triangles: (19) grows like h^3, (18) like h ln h
  EXPECT_GT(smaller_19, 0);  // the grid's 45 degrees
}

TEST(Ch7Bounds, TheSpiralLowerBoundsAreEnclosedTightlyAboutTheirDoubleFormulas) {
  for (const std::size_t n : {10u, 11u, 20u, 64u, 1000u}) {
    const drlab::verify::SpiralBounds d = drlab::verify::spiral_lower_bounds(n);
    const ch7::SpiralBoundEnclosures b = ch7::enclose_spiral_lower_bounds(n);
    for (const auto& [value, e] : {std::pair{d.theorem, b.theorem}, std::pair{d.proof_23, b.proof_23}}) {
      EXPECT_LE(e.lo, e.hi);
      EXPECT_LE(e.hi - e.lo, 1e-15 * std::fabs(e.hi) + 1e-300) << n;
      EXPECT_NEAR(value, 0.5 * (e.lo + e.hi), 1e-12 * std::fabs(value) + 1e-15) << "n = " << n;
    }
  }
}

}  // namespace
