#include "verify/theorems/mpfr_interval.h"

#include "verify/mesh/angle_bound.h"  // free_mpfr_cache_at_thread_exit

namespace drlab::verify::chapter7 {

namespace {
// A NaN end (inf - inf, 0 * inf) means the operation's result is not known: the whole line.
MpfrInterval checked(MpfrInterval r) { return mpfr_nan_p(r.lo()) || mpfr_nan_p(r.hi()) ? MpfrInterval::whole() : r; }
}  // namespace

MpfrInterval::MpfrInterval() {
  mpfr_inits2(kPrecision, lo_, hi_, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_zero(lo_, 1);
  mpfr_set_zero(hi_, 1);
}

MpfrInterval::MpfrInterval(double x) : MpfrInterval() {
  mpfr_set_d(lo_, x, MPFR_RNDD);  // exact at 128 bits
  mpfr_set_d(hi_, x, MPFR_RNDU);
}

MpfrInterval::MpfrInterval(const MpfrInterval& o) : MpfrInterval() {
  mpfr_set(lo_, o.lo_, MPFR_RNDD);
  mpfr_set(hi_, o.hi_, MPFR_RNDU);
}

MpfrInterval& MpfrInterval::operator=(const MpfrInterval& o) {
  if (this != &o) {
    mpfr_set(lo_, o.lo_, MPFR_RNDD);
    mpfr_set(hi_, o.hi_, MPFR_RNDU);
  }
  return *this;
}

MpfrInterval::~MpfrInterval() { mpfr_clears(lo_, hi_, static_cast<mpfr_ptr>(nullptr)); }

MpfrInterval MpfrInterval::pi() {
  free_mpfr_cache_at_thread_exit();  // mpfr_const_pi caches per thread (angle_bound.h)
  MpfrInterval r;
  mpfr_const_pi(r.lo_, MPFR_RNDD);
  mpfr_const_pi(r.hi_, MPFR_RNDU);
  return r;
}

MpfrInterval MpfrInterval::whole() {
  MpfrInterval r;
  mpfr_set_inf(r.lo_, -1);
  mpfr_set_inf(r.hi_, 1);
  return r;
}

bool MpfrInterval::bounded() const { return mpfr_number_p(lo_) && mpfr_number_p(hi_); }

MpfrInterval operator+(const MpfrInterval& a, const MpfrInterval& b) {
  MpfrInterval r;
  mpfr_add(r.lo_, a.lo_, b.lo_, MPFR_RNDD);
  mpfr_add(r.hi_, a.hi_, b.hi_, MPFR_RNDU);
  return checked(r);
}

MpfrInterval operator-(const MpfrInterval& a, const MpfrInterval& b) {
  MpfrInterval r;
  mpfr_sub(r.lo_, a.lo_, b.hi_, MPFR_RNDD);
  mpfr_sub(r.hi_, a.hi_, b.lo_, MPFR_RNDU);
  return checked(r);
}

MpfrInterval operator*(const MpfrInterval& a, const MpfrInterval& b) {
  // The extremes of the four end products, each rounded in its own direction.
  MpfrInterval r, t;
  mpfr_srcptr as[2] = {a.lo_, a.hi_}, bs[2] = {b.lo_, b.hi_};
  bool first = true;
  for (mpfr_srcptr x : as) {
    for (mpfr_srcptr y : bs) {
      mpfr_mul(t.lo_, x, y, MPFR_RNDD);
      mpfr_mul(t.hi_, x, y, MPFR_RNDU);
      if (mpfr_nan_p(t.lo_) || mpfr_nan_p(t.hi_)) return MpfrInterval::whole();
      if (first || mpfr_less_p(t.lo_, r.lo_)) mpfr_set(r.lo_, t.lo_, MPFR_RNDD);
      if (first || mpfr_greater_p(t.hi_, r.hi_)) mpfr_set(r.hi_, t.hi_, MPFR_RNDU);
      first = false;
    }
  }
  return r;
}

MpfrInterval operator/(const MpfrInterval& a, const MpfrInterval& b) {
  if (!(mpfr_sgn(b.lo_) > 0 || mpfr_sgn(b.hi_) < 0)) return MpfrInterval::whole();  // 0 in b (or NaN)
  MpfrInterval inv;  // 1/b, decreasing on each side of 0
  mpfr_ui_div(inv.lo_, 1, b.hi_, MPFR_RNDD);
  mpfr_ui_div(inv.hi_, 1, b.lo_, MPFR_RNDU);
  return a * inv;
}

MpfrInterval sqr(const MpfrInterval& a) {
  if (mpfr_sgn(a.lo_) >= 0) return a * a;  // both ends >= 0: [lo^2, hi^2]
  MpfrInterval r;
  if (mpfr_sgn(a.hi_) <= 0) {
    mpfr_sqr(r.lo_, a.hi_, MPFR_RNDD);
    mpfr_sqr(r.hi_, a.lo_, MPFR_RNDU);
  } else {  // 0 inside: [0, max(lo^2, hi^2)]
    MpfrInterval t;
    mpfr_sqr(t.hi_, a.lo_, MPFR_RNDU);
    mpfr_sqr(r.hi_, a.hi_, MPFR_RNDU);
    if (mpfr_greater_p(t.hi_, r.hi_)) mpfr_set(r.hi_, t.hi_, MPFR_RNDU);
  }
  return checked(r);
}

MpfrInterval sqrt(const MpfrInterval& a) {
  if (mpfr_sgn(a.hi_) < 0 || mpfr_nan_p(a.lo_) || mpfr_nan_p(a.hi_)) return MpfrInterval::whole();
  MpfrInterval r;
  if (mpfr_sgn(a.lo_) > 0) mpfr_sqrt(r.lo_, a.lo_, MPFR_RNDD);  // else 0: sqrt of the non-negative part
  mpfr_sqrt(r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

MpfrInterval log(const MpfrInterval& a) {
  if (!(mpfr_sgn(a.lo_) > 0)) return MpfrInterval::whole();  // (a NaN end compares false too)
  MpfrInterval r;
  mpfr_log(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_log(r.hi_, a.hi_, MPFR_RNDU);
  return checked(r);
}

MpfrInterval sin(const MpfrInterval& a) {
  free_mpfr_cache_at_thread_exit();
  // Increasing on [0, pi/2]; 1.5707 < pi/2, so a.hi <= 1.5707 suffices to stay there.
  if (!(mpfr_sgn(a.lo_) >= 0) || !(mpfr_cmp_d(a.hi_, 1.5707) <= 0)) return MpfrInterval::whole();
  MpfrInterval r;
  mpfr_sin(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_sin(r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

MpfrInterval cos(const MpfrInterval& a) {
  free_mpfr_cache_at_thread_exit();
  // Decreasing on [0, pi]; 3.1415 < pi.
  if (!(mpfr_sgn(a.lo_) >= 0) || !(mpfr_cmp_d(a.hi_, 3.1415) <= 0)) return MpfrInterval::whole();
  MpfrInterval r;
  mpfr_cos(r.lo_, a.hi_, MPFR_RNDD);
  mpfr_cos(r.hi_, a.lo_, MPFR_RNDU);
  return r;
}

MpfrInterval min(const MpfrInterval& a, const MpfrInterval& b) {
  MpfrInterval r;
  mpfr_min(r.lo_, a.lo_, b.lo_, MPFR_RNDD);
  mpfr_min(r.hi_, a.hi_, b.hi_, MPFR_RNDU);
  return checked(r);
}

MpfrInterval max(const MpfrInterval& a, const MpfrInterval& b) {
  MpfrInterval r;
  mpfr_max(r.lo_, a.lo_, b.lo_, MPFR_RNDD);
  mpfr_max(r.hi_, a.hi_, b.hi_, MPFR_RNDU);
  return checked(r);
}

}  // namespace drlab::verify::chapter7
