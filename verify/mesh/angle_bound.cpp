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

void free_mpfr_cache_at_thread_exit() {
  struct Release {
    ~Release() { mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE); }
  };
  thread_local Release release;
  (void)release;  // odr-use: constructs it, so its destructor runs at the thread's end
}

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

AngleBound::AngleBound(Cosine cosine, double degrees, std::string what)
    : degrees_(degrees), cosine_(std::move(cosine)), what_(std::move(what)) {}

const AngleBound::Bracket& AngleBound::bracket(std::size_t level) const {
  while (brackets_.size() <= level && cosine_) {
    const mpfr_prec_t prec = kPrecisions[brackets_.size()];
    mpfr_t lo, hi;
    mpfr_inits2(prec, lo, hi, static_cast<mpfr_ptr>(nullptr));
    cosine_(prec, lo, hi);
    Bracket b;
    b.lo_q = to_rational(lo);
    b.hi_q = to_rational(hi);
    b.lo = signed_square(b.lo_q);
    b.hi = signed_square(b.hi_q);
    mpfr_clears(lo, hi, static_cast<mpfr_ptr>(nullptr));
    brackets_.push_back(std::move(b));
  }
  while (brackets_.size() <= level) {
    const mpfr_prec_t prec = kPrecisions[brackets_.size()];
    free_mpfr_cache_at_thread_exit();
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
    b.lo_q = to_rational(c);
    b.lo = signed_square(b.lo_q);
    mpfr_cos(c, lo_rad, MPFR_RNDU);
    b.hi_q = to_rational(c);
    b.hi = signed_square(b.hi_q);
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
  if (cosine_) {
    return "MPFR bracket of cos(" + what_ + ") with directed rounding, refined from " +
           std::to_string(kPrecisions[0]) + " up to " + std::to_string(kPrecisions[std::size(kPrecisions) - 1]) +
           " bits";
  }
  if (exact_) {
    return "exact: cos(bound) = " + std::string(cos_.sign < 0 ? "-" : "") + "sqrt(" +
           exact::str(Rational(cos_.num, cos_.den)) +
           ") (Niven: rational cos^2 only at multiples of 30 and 45 degrees)";
  }
  return "MPFR bracket of cos(bound) with directed rounding, refined from " +
         std::to_string(kPrecisions[0]) + " up to " +
         std::to_string(kPrecisions[std::size(kPrecisions) - 1]) + " bits";
}

int AngleBound::exact_minus(const Rational& x) const {
  // cos(bound) = sign sqrt(num/den) = sign num / sqrt(num den) for num > 0: compare_cosine's
  // form (dot / sqrt(len2) against x), reversed.
  if (cos_.num == 0) return x.sign() == 0 ? 0 : -x.sign();
  const Integer dot = cos_.sign * cos_.num, len2 = cos_.num * cos_.den;
  return compare_cosine(dot, len2, signed_square(x));
}

AngleBound::Order compare_bounds(const AngleBound& a, const AngleBound& b) {
  using Order = AngleBound::Order;
  // a < b  <=>  cos a > cos b.
  if (a.exact_ && b.exact_) {
    // Both of Niven's table: compare sign sqrt(n/d) exactly, by signs and squares.
    if (a.cos_.sign != b.cos_.sign) return a.cos_.sign > b.cos_.sign ? Order::Below : Order::Above;
    const Integer l = a.cos_.num * b.cos_.den, r = b.cos_.num * a.cos_.den;
    if (l == r) return Order::Equal;
    return ((l > r) == (a.cos_.sign > 0)) ? Order::Below : Order::Above;
  }
  for (std::size_t level = 0; level < std::size(AngleBound::kPrecisions); ++level) {
    if (a.exact_ || b.exact_) {
      const AngleBound& e = a.exact_ ? a : b;
      const AngleBound::Bracket& k = (a.exact_ ? b : a).bracket(level);
      // cos e against the other's bracket [lo, hi].
      int s = 0;
      if (e.exact_minus(k.hi_q) > 0) s = 1;        // cos e > cos other
      else if (e.exact_minus(k.lo_q) < 0) s = -1;  // cos e < cos other
      if (s != 0) {
        const bool e_smaller = s > 0;  // larger cosine, smaller angle
        return (e_smaller == a.exact_) ? Order::Below : Order::Above;
      }
      continue;
    }
    const AngleBound::Bracket& x = a.bracket(level);
    const AngleBound::Bracket& y = b.bracket(level);
    if (x.lo_q > y.hi_q) return Order::Below;
    if (x.hi_q < y.lo_q) return Order::Above;
  }
  return Order::Undecided;
}

AngleBound kappa_hat_limit_bound() {
  return AngleBound(
      [](mpfr_prec_t, mpfr_t lo, mpfr_t hi) {
        // sqrt(1 - 2^(-7/3)): 2^(-7/3) rounded up (down) gives a lower (upper) bound.
        mpfr_set_si(lo, -7, MPFR_RNDN);
        mpfr_div_ui(lo, lo, 3, MPFR_RNDU);  // -7/3 rounded up: 2^x larger, 1 - 2^x smaller
        mpfr_exp2(lo, lo, MPFR_RNDU);
        mpfr_ui_sub(lo, 1, lo, MPFR_RNDD);
        mpfr_sqrt(lo, lo, MPFR_RNDD);
        mpfr_set_si(hi, -7, MPFR_RNDN);
        mpfr_div_ui(hi, hi, 3, MPFR_RNDD);
        mpfr_exp2(hi, hi, MPFR_RNDD);
        mpfr_ui_sub(hi, 1, hi, MPFR_RNDU);
        mpfr_sqrt(hi, hi, MPFR_RNDU);
      },
      std::asin(std::pow(2.0, -7.0 / 6.0)) * 180 / M_PI, "arcsin 2^(-7/6)");
}

AngleBound ruppert_kappa_limit_bound() {
  return AngleBound(
      [](mpfr_prec_t, mpfr_t lo, mpfr_t hi) {
        // cos(arcsin(1/(2 sqrt 2))) = sqrt(7/8). Its square is rational, which the closed-form
        // constructor excludes for comparisons with triangle angles (whose cos^2 is rational
        // too); this bound is only compared with other bounds (compare_bounds), as kappa's:
        // a double number of degrees has an irrational cos^2 except at Niven's angles, whose
        // cos^2 (0, 1/4, 1/2, 3/4, 1) is not 7/8, so the brackets always separate.
        mpfr_set_ui(lo, 7, MPFR_RNDN);
        mpfr_div_ui(lo, lo, 8, MPFR_RNDD);  // exact: 7/8 is dyadic
        mpfr_sqrt(lo, lo, MPFR_RNDD);
        mpfr_set_ui(hi, 7, MPFR_RNDN);
        mpfr_div_ui(hi, hi, 8, MPFR_RNDU);
        mpfr_sqrt(hi, hi, MPFR_RNDU);
      },
      std::asin(1 / (2 * std::sqrt(2.0))) * 180 / M_PI, "arcsin(1/(2 sqrt 2))");
}

AngleBound largest_angle_bound() {
  return AngleBound(
      [](mpfr_prec_t, mpfr_t lo, mpfr_t hi) {
        // 1 - sqrt 3: sqrt 3 rounded up gives the lower bound.
        mpfr_sqrt_ui(lo, 3, MPFR_RNDU);
        mpfr_ui_sub(lo, 1, lo, MPFR_RNDD);
        mpfr_sqrt_ui(hi, 3, MPFR_RNDD);
        mpfr_ui_sub(hi, 1, hi, MPFR_RNDU);
      },
      180 - 2 * std::asin((std::sqrt(3.0) - 1) / 2) * 180 / M_PI, "pi - 2 arcsin((sqrt 3 - 1)/2)");
}

AngleBound supplement_of_twice(double kappa_deg) {
  if (!(kappa_deg >= 0 && kappa_deg <= 90)) throw std::invalid_argument("kappa must be in [0, 90] degrees");
  // 180 - 2 kappa as a double, when exact (the Niven table then applies); else its exact value's
  // cosine, cos(180 - 2k) = -cos(2k) bracketed from the exact 2 kappa (a double: exact doubling).
  const double d = 180 - 2 * kappa_deg;
  if (Rational(d) == Rational(180) - 2 * Rational(kappa_deg)) return AngleBound(d);
  const double twice = 2 * kappa_deg;
  return AngleBound(
      [twice](mpfr_prec_t prec, mpfr_t lo, mpfr_t hi) {
        free_mpfr_cache_at_thread_exit();
        mpfr_t pi, rad;
        mpfr_inits2(prec, pi, rad, static_cast<mpfr_ptr>(nullptr));
        // 2 kappa in radians, in [0, pi]; cos decreasing there: -cos(larger) is larger.
        mpfr_const_pi(pi, MPFR_RNDU);
        mpfr_mul_d(rad, pi, twice, MPFR_RNDU);
        mpfr_div_ui(rad, rad, 180, MPFR_RNDU);
        mpfr_cos(hi, rad, MPFR_RNDD);
        mpfr_neg(hi, hi, MPFR_RNDU);  // exact
        mpfr_const_pi(pi, MPFR_RNDD);
        mpfr_mul_d(rad, pi, twice, MPFR_RNDD);
        mpfr_div_ui(rad, rad, 180, MPFR_RNDD);
        mpfr_cos(lo, rad, MPFR_RNDU);
        mpfr_neg(lo, lo, MPFR_RNDD);
        mpfr_clears(pi, rad, static_cast<mpfr_ptr>(nullptr));
      },
      d, "180 - 2 kappa-hat degrees");
}

int compare_arctan_bound(const Point2& r, const Point2& p, const Point2& q, const Point2& x, const Point2& u,
                         const Point2& v) {
  Rational D, C, d, c, lu, lv;
  exact::dot(r, p, q, D);
  if (D.sign() <= 0) return 1;
  exact::cross(r, p, q, C);
  if (C.sign() < 0) C = -C;
  exact::dot(x, u, v, d);
  exact::cross(x, u, v, c);
  if (c.sign() < 0) c = -c;
  exact::squared_distance(x, u, lu);
  exact::squared_distance(x, v, lv);
  const Rational R = c * D + C * d;  // compare 2 C L with R, L = sqrt(lu lv) > 0
  if (R.sign() < 0) return 1;
  if (R.sign() == 0) return C.sign();
  const Rational lhs = 4 * C * C * lu * lv, rhs = R * R;
  return lhs > rhs ? 1 : (lhs < rhs ? -1 : 0);
}

}  // namespace drlab::verify
