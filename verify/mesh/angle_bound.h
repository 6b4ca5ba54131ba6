// Certified comparison of an exact triangle angle with a bound given in degrees.
//
// An angle theta in [0, pi] at a corner with edge vectors u, v is represented exactly by
// dot = u.v and len2 = |u|^2 |v|^2 (both rational): cos theta = dot / sqrt(len2). Since cos
// is strictly decreasing on [0, pi], theta < beta  <=>  cos theta > cos beta, and comparing
// dot / sqrt(len2) with a rational r is exact by signs and squares (dot^2 vs r^2 len2).
// (Equivalent to comparing sin^2 = cross^2 / len2 together with the sign of u.v, since
// cos^2 = 1 - sin^2; the cosine is simply monotone over the whole range, obtuse included.)
//
// cos beta itself is transcendental in general. By Niven's theorem, for a rational number
// of degrees (every double is one) cos^2 beta is rational only at multiples of 30 and 45
// degrees: {0, 30, 45, 60, 90, 120, 135, 150, 180}. For those the bound is known exactly
// (cos^2 in {1, 3/4, 1/2, 1/4, 0}), so a right isosceles triangle's 45-degree angle
// compares EQUAL to a 45-degree bound. For every other double, cos beta is irrational, so
// it never equals a triangle's cosine; MPFR brackets it between two rationals with
// directed rounding, and the bracket is narrowed (more bits) until it separates the two.
// If it still does not at the last precision, the answer is Undecided, which callers
// count as a failure, never as a pass.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "verify/exact.h"

namespace drlab::verify {

class AngleBound {
 public:
  enum class Order { Below, Equal, Above, Undecided };

  // degrees must be finite and in [0, 180]; throws std::invalid_argument otherwise.
  explicit AngleBound(double degrees);

  // Where the angle with cos = dot / sqrt(len2) lies relative to the bound; len2 > 0.
  [[nodiscard]] Order compare(const Integer& dot, const Integer& len2) const;
  [[nodiscard]] Order compare(const Rational& dot, const Rational& len2) const;

  // The fast path of compare: given doubles cos_lo <= cos theta <= cos_hi (a rigorous
  // enclosure, e.g. verify/lfs/rounded.h cosine_enclosure), the Order that compare() returns for
  // that angle when the enclosure alone decides it, and nullopt when it does not (then call
  // compare). Never Equal or Undecided. cos(bound) is enclosed in doubles too: for the exact
  // bounds from their cos^2, for the others from the 64-bit MPFR bracket, so a decision here is
  // the one compare() takes at its first precision level (max_precision_used is updated alike).
  [[nodiscard]] std::optional<Order> compare_enclosure(double cos_lo, double cos_hi) const;

  [[nodiscard]] double degrees() const { return degrees_; }
  // One line saying how cos(bound) is known ("exact: cos^2 = 1/2" or "MPFR bracket").
  [[nodiscard]] std::string certification() const;
  // Largest MPFR precision (bits) any comparison needed; 0 when the bound is exact.
  [[nodiscard]] int max_precision_used() const { return max_precision_used_; }

  // Precision levels tried in turn; after the last one a comparison is Undecided.
  static constexpr int kPrecisions[] = {64, 256, 1024, 4096, 16384};

 private:
  // A rational r as sign and r^2 = num / den, for exact tests of dot / sqrt(len2) vs r.
  struct Signed2 {
    int sign = 0;
    Integer num, den;
  };
  struct Bracket {
    Signed2 lo, hi;  // lo <= cos(bound) <= hi
  };
  const Bracket& bracket(std::size_t level) const;
  static int compare_cosine(const Integer& dot, const Integer& len2, const Signed2& r);
  static Signed2 signed_square(const Rational& r);
  // Doubles lo <= sign(r) sqrt(r^2) <= hi.
  static void enclose(const Signed2& r, double& lo, double& hi);

  double degrees_;
  bool exact_ = false;
  Signed2 cos_;       // cos(bound) when exact_
  mutable std::vector<Bracket> brackets_;  // filled lazily, one per precision level
  mutable int max_precision_used_ = 0;
  // Doubles enclosing cos(bound) (exact_) or the first bracket [lo, hi]; filled lazily.
  mutable bool enclosure_ready_ = false;
  mutable double enclosure_lo_ = 0, enclosure_hi_ = 0;
};

}  // namespace drlab::verify
