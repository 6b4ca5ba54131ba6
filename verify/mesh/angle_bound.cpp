#include "verify/mesh/angle_bound.h"

#include <mpfr.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "verify/lfs/outward.h"

namespace drlab::verify {

namespace {

// The exact value of an MPFR number (a dyadic rational) as a Rational.
Rational to_rational(const mpfr_t x) {
  mpz_t z;
  mpz_init(z);
  const mpfr_exp_t e = mpfr_get_z_2exp(z, x);
  Rational r;
  mpq_set_z(r.backend().data(), z);
  if (e >= 0) {
    mpq_mul_2exp(r.backend().data(), r.backend().data(), static_cast<mp_bitcnt_t>(e));
  } else {
    mpq_div_2exp(r.backend().data(), r.backend().data(), static_cast<mp_bitcnt_t>(-e));
  }
  mpz_clear(z);
  return r;
}

}  // namespace

// sign(dot / sqrt(len2) - r), exactly, for len2 > 0 and r given by its sign and r^2.
int AngleBound::compare_cosine(const Integer& dot, const Integer& len2, const Signed2& r) {
  const int d_sign = dot.sign();
  if (d_sign != r.sign) return d_sign > r.sign ? 1 : -1;
  if (d_sign == 0) return 0;
  // Same strict sign: compare squares, dot^2 den vs num len2, reversed for negatives.
  thread_local Integer lhs, rhs;
  mpz_mul(lhs.backend().data(), dot.backend().data(), dot.backend().data());
  mpz_mul(lhs.backend().data(), lhs.backend().data(), r.den.backend().data());
  mpz_mul(rhs.backend().data(), r.num.backend().data(), len2.backend().data());
  const int c = mpz_cmp(lhs.backend().data(), rhs.backend().data());
  const int s = c < 0 ? -1 : (c > 0 ? 1 : 0);
  return d_sign > 0 ? s : -s;
}

AngleBound::Signed2 AngleBound::signed_square(const Rational& r) {
  Signed2 s;
  s.sign = r.sign();
  s.num = numerator(r) * numerator(r);
  s.den = denominator(r) * denominator(r);
  return s;
}

AngleBound::AngleBound(double degrees) : degrees_(degrees) {
  if (!std::isfinite(degrees) || degrees < 0.0 || degrees > 180.0) {
    throw std::invalid_argument("angle bound must be a number of degrees in [0, 180]");
  }
  // Niven's theorem: the only rational-degree angles in [0, 180] with rational cos^2.
  struct Special {
    double deg;
    int sign;
    int num, den;
  };
  static constexpr Special kSpecial[] = {
      {0, 1, 1, 1},   {30, 1, 3, 4},   {45, 1, 1, 2},   {60, 1, 1, 4},   {90, 0, 0, 1},
      {120, -1, 1, 4}, {135, -1, 1, 2}, {150, -1, 3, 4}, {180, -1, 1, 1},
  };
  for (const Special& s : kSpecial) {
    if (degrees == s.deg) {
      exact_ = true;
      cos_.sign = s.sign;
      cos_.num = s.num;
      cos_.den = s.den;
    }
  }
}

const AngleBound::Bracket& AngleBound::bracket(std::size_t level) const {
  while (brackets_.size() <= level) {
    const mpfr_prec_t prec = kPrecisions[brackets_.size()];
    mpfr_t pi, lo_rad, hi_rad, c;
    mpfr_inits2(prec, pi, lo_rad, hi_rad, c, static_cast<mpfr_ptr>(nullptr));
    // degrees * pi / 180 bracketed: degrees >= 0, so rounding every step down (up)
    // gives a lower (upper) bound of the angle in radians.
    mpfr_const_pi(pi, MPFR_RNDD);
    mpfr_mul_d(lo_rad, pi, degrees_, MPFR_RNDD);
    mpfr_div_ui(lo_rad, lo_rad, 180, MPFR_RNDD);
    mpfr_const_pi(pi, MPFR_RNDU);
    mpfr_mul_d(hi_rad, pi, degrees_, MPFR_RNDU);
    mpfr_div_ui(hi_rad, hi_rad, 180, MPFR_RNDU);
    // cos is decreasing on [0, pi] (hi_rad stays below pi: degrees < 180 here and the
    // rounding error at >= 64 bits is far below the gap to the largest double < 180).
    Bracket b;
    mpfr_cos(c, hi_rad, MPFR_RNDD);
    b.lo = signed_square(to_rational(c));
    mpfr_cos(c, lo_rad, MPFR_RNDU);
    b.hi = signed_square(to_rational(c));
    mpfr_clears(pi, lo_rad, hi_rad, c, static_cast<mpfr_ptr>(nullptr));
    brackets_.push_back(std::move(b));
  }
  return brackets_[level];
}

AngleBound::Order AngleBound::compare(const Rational& dot, const Rational& len2) const {
  // dot = a/b, len2 = c/d (b, d > 0): dot / sqrt(len2) = (a d) / sqrt(b^2 c d).
  const Integer a = numerator(dot), b = denominator(dot), c = numerator(len2), d = denominator(len2);
  return compare(Integer(a * d), Integer(b * b * c * d));
}

AngleBound::Order AngleBound::compare(const Integer& dot, const Integer& len2) const {
  if (exact_) {
    const int s = compare_cosine(dot, len2, cos_);
    return s > 0 ? Order::Below : (s < 0 ? Order::Above : Order::Equal);
  }
  for (std::size_t level = 0; level < std::size(kPrecisions); ++level) {
    const Bracket& b = bracket(level);
    if (kPrecisions[level] > max_precision_used_) max_precision_used_ = kPrecisions[level];
    // cos theta > hi >= cos bound: the angle is certainly below the bound.
    if (compare_cosine(dot, len2, b.hi) > 0) return Order::Below;
    // cos theta < lo <= cos bound: certainly above.
    if (compare_cosine(dot, len2, b.lo) < 0) return Order::Above;
    // Inside the bracket: cos bound is irrational and cos theta is not, so more bits will
    // separate them unless they are closer than the last precision can see.
  }
  return Order::Undecided;
}

void AngleBound::enclose(const Signed2& r, double& lo, double& hi) {
  if (r.sign == 0) {
    lo = hi = 0;
    return;
  }
  // r^2 = num/den between two doubles, then the correctly rounded sqrt stepped one ulp out.
  const Rational q(r.num, r.den);
  const double a = exact::approx(q);
  const double q_lo = Rational(a) > q ? outward::down(a) : a;
  const double q_hi = Rational(a) < q ? outward::up(a) : a;
  const double s_lo = q_lo > 0 ? outward::down(std::sqrt(q_lo)) : 0.0;
  const double s_hi = outward::up(std::sqrt(q_hi));
  if (r.sign > 0) {
    lo = s_lo;
    hi = s_hi;
  } else {
    lo = -s_hi;
    hi = -s_lo;
  }
}

std::optional<AngleBound::Order> AngleBound::compare_enclosure(double cos_lo, double cos_hi) const {
  if (!enclosure_ready_) {
    double lo = 0, hi = 0;
    if (exact_) {
      enclose(cos_, lo, hi);
    } else {
      const Bracket& b = bracket(0);
      double unused = 0;
      enclose(b.lo, lo, unused);
      enclose(b.hi, unused, hi);
    }
    enclosure_lo_ = lo;
    enclosure_hi_ = hi;
    enclosure_ready_ = true;
  }
  // Exact bound: cos theta >= cos_lo > hi >= cos(bound) means compare_cosine > 0: Below; and
  // cos theta <= cos_hi < lo <= cos(bound): Above. First bracket [b.lo, b.hi] (lo <= b.lo,
  // b.hi <= hi): cos theta > b.hi is compare()'s first test at level 0 (Below); cos theta < b.lo
  // fails that test and passes the second (Above). Anything else: let compare() decide.
  std::optional<Order> o;
  if (cos_lo > enclosure_hi_) o = Order::Below;
  else if (cos_hi < enclosure_lo_) o = Order::Above;
  if (o && !exact_ && kPrecisions[0] > max_precision_used_) max_precision_used_ = kPrecisions[0];
  return o;
}

std::string AngleBound::certification() const {
  if (exact_) {
    return "exact: cos(bound) = " + std::string(cos_.sign < 0 ? "-" : "") + "sqrt(" +
           exact::str(Rational(cos_.num, cos_.den)) +
           ") (Niven: rational cos^2 only at multiples of 30 and 45 degrees)";
  }
  return "MPFR bracket of cos(bound) with directed rounding, refined from " +
         std::to_string(kPrecisions[0]) + " up to " +
         std::to_string(kPrecisions[std::size(kPrecisions) - 1]) + " bits";
}

}  // namespace drlab::verify
