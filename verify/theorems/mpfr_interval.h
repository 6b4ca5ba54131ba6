// A closed interval [lo, hi] of MPFR numbers with outward (directed) rounding: the transcendental
// bounds of Chapter VII (Theorem 7.2.2's (18) and (19), Theorem 7.3.2's (1 - eps_n) ln 2 (1/alpha)
// ln(1/alpha) and (23)) enclosed rigorously, so that comparing a certified integral with them
// needs no slack. Every operation returns an interval containing f(x) for every x in its
// arguments (the fundamental property of interval arithmetic); each end is rounded away from
// the interval's inside. An argument outside a function's domain (log of a non-positive
// interval, a division by an interval containing 0) gives the whole line [-inf, +inf], which no
// comparison can decide: the check then says undecided, never holds.
// Internal to verify/theorems/.
#pragma once

#include <mpfr.h>

namespace drlab::verify::chapter7 {

class MpfrInterval {
 public:
  static constexpr mpfr_prec_t kPrecision = 128;  // ~1e-38 relative: far below any integral's width

  MpfrInterval();                      // [0, 0]
  explicit MpfrInterval(double x);     // [x, x], exact (x has 53 bits)
  MpfrInterval(const MpfrInterval& o);
  MpfrInterval& operator=(const MpfrInterval& o);
  ~MpfrInterval();

  static MpfrInterval pi();
  static MpfrInterval whole();  // [-inf, +inf]: nothing known
  // The interval whose ends fill(lo, hi) sets at kPrecision, each rounded outward by fill
  // (enclose_alpha, a rational rounded down and up); a NaN end gives whole().
  template <class Fill>
  static MpfrInterval filled(Fill&& fill) {
    MpfrInterval r;
    fill(r.lo_, r.hi_);
    return mpfr_nan_p(r.lo_) || mpfr_nan_p(r.hi_) ? whole() : r;
  }

  [[nodiscard]] mpfr_srcptr lo() const { return lo_; }
  [[nodiscard]] mpfr_srcptr hi() const { return hi_; }
  [[nodiscard]] double lo_double() const { return mpfr_get_d(lo_, MPFR_RNDD); }
  [[nodiscard]] double hi_double() const { return mpfr_get_d(hi_, MPFR_RNDU); }
  [[nodiscard]] bool positive() const { return mpfr_sgn(lo_) > 0; }
  [[nodiscard]] bool bounded() const;  // both ends finite (not NaN, not infinite)

  friend MpfrInterval operator+(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval operator-(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval operator*(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval operator/(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval sqr(const MpfrInterval& a);
  friend MpfrInterval sqrt(const MpfrInterval& a);
  friend MpfrInterval log(const MpfrInterval& a);
  friend MpfrInterval sin(const MpfrInterval& a);  // a within [0, pi/2], where sin increases
  friend MpfrInterval cos(const MpfrInterval& a);  // a within [0, pi], where cos decreases
  friend MpfrInterval min(const MpfrInterval& a, const MpfrInterval& b);
  friend MpfrInterval max(const MpfrInterval& a, const MpfrInterval& b);

 private:
  mpfr_t lo_, hi_;
};

}  // namespace drlab::verify::chapter7
