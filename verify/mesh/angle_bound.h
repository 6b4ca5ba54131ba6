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

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <mpfr.h>

#include "verify/exact.h"

namespace drlab::verify {

class AngleBound {
 public:
  enum class Order { Below, Equal, Above, Undecided };

  // degrees must be finite and in [0, 180]; throws std::invalid_argument otherwise.
  explicit AngleBound(double degrees);

  // A bound the thesis states in closed form, not as a number of degrees (issue 22, requirement
  // 4: no slack for the double value of a transcendental bound). `cosine(prec, lo, hi)` must set
  // lo <= cos(bound) <= hi with lo, hi of precision prec (directed rounding); the bracket must
  // shrink as prec grows. cos(bound) must not have a rational square (else use the degrees
  // constructor, whose Niven table decides equality): a triangle's cos^2 is rational, so the
  // two are never equal and more bits separate them, or the comparison is Undecided.
  // `degrees` is the bound's reading, for reports only. Examples: cosine_of_* below.
  using Cosine = std::function<void(mpfr_prec_t prec, mpfr_t lo, mpfr_t hi)>;
  AngleBound(Cosine cosine, double degrees, std::string what);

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
    Rational lo_q, hi_q;  // the same two rationals
  };
  friend Order compare_bounds(const AngleBound& a, const AngleBound& b);
  // sign(cos(bound) - x) when the bound is exact_.
  int exact_minus(const Rational& x) const;
  const Bracket& bracket(std::size_t level) const;
  static int compare_cosine(const Integer& dot, const Integer& len2, const Signed2& r);
  static Signed2 signed_square(const Rational& r);
  // Doubles lo <= sign(r) sqrt(r^2) <= hi.
  static void enclose(const Signed2& r, double& lo, double& hi);

  double degrees_;
  Cosine cosine_;     // the closed form's bracket; empty for a number of degrees
  std::string what_;  // the closed form, for certification()
  bool exact_ = false;
  Signed2 cos_;       // cos(bound) when exact_
  mutable std::vector<Bracket> brackets_;  // filled lazily, one per precision level
  mutable int max_precision_used_ = 0;
  // Doubles enclosing cos(bound) (exact_) or the first bracket [lo, hi]; filled lazily.
  mutable bool enclosure_ready_ = false;
  mutable double enclosure_lo_ = 0, enclosure_hi_ = 0;
};

// Which of two bounds is the larger, exactly: Below (a < b), Above (a > b), Equal (both exact
// and equal), Undecided when their brackets still overlap at the last precision. Decides
// hypotheses such as kappa-hat <= arcsin 2^(-7/6) without a double.
AngleBound::Order compare_bounds(const AngleBound& a, const AngleBound& b);

// The thesis's closed-form bounds (Chapter V):
//   arcsin 2^(-7/6), the largest kappa-hat of Lemma 5.4.3 / Corollary 5.6.1:   cos = sqrt(1 - 2^(-7/3));
//   pi - 2 arcsin((sqrt 3 - 1)/2), Corollary 5.5.4's largest angle:            cos = 1 - sqrt 3
//     (cos(pi - 2a) = 2 sin^2 a - 1 and sin^2 a = 1 - sqrt(3)/2).
AngleBound kappa_hat_limit_bound();
AngleBound largest_angle_bound();
// arcsin(1/(2 sqrt 2)), Ruppert's largest kappa (section 7.4, Lemma 2.5.4 at rho = 1):
// cos = sqrt(7/8). For compare_bounds only (its cos^2 is rational: see the .cpp).
AngleBound ruppert_kappa_limit_bound();
// 180 - 2 kappa degrees (Corollary 5.5.4's other term), exact for any double kappa in [0, 90].
AngleBound supplement_of_twice(double kappa_deg);

// Lemma 5.5.3's bound arctan(sin theta / (2 - cos theta)), theta the angle at x between xu and xv
// (0 < theta): the sign of (the angle at r between rp and rq) minus it, exactly -- -1 below, 0
// equal, +1 above. With C, D the cross and dot at r, c, d at x and L = |x - u| |x - v|:
// tan(bound) = c / (2L - d) (2L - d > 0), so for D > 0 the comparison is that of C (2L - d) with
// c D, i.e. of 2 C L with R = c D + C d, squared where both sides are positive. D <= 0: the
// angle is at least 90 degrees, above every value of the bound (at most 30 degrees).
int compare_arctan_bound(const Point2& r, const Point2& p, const Point2& q, const Point2& x, const Point2& u,
                         const Point2& v);

// MPFR keeps pi (and the constants behind mpfr_cos) in a per-thread cache that it frees only
// when asked. The verifier's worker threads (theorems.cpp, verify.cpp) would leave one cache
// each behind them: every function here that calls mpfr_const_pi or mpfr_cos first calls this,
// which frees the calling thread's cache when that thread ends (once per thread).
void free_mpfr_cache_at_thread_exit();

}  // namespace drlab::verify
