// Outward-rounded double intervals for the verifier's enclosures (verify/lfs/integrals.h and the
// fast lfs enclosure of verify/lfs/lfs.h): each operation is done in the default rounding (to
// nearest, error at most half an ulp) and its result moved one ulp outward, which contains
// the exact result of the operation on the exact endpoints.
//
// Why not Boost.Interval: it switches the FPU's rounding mode, which is sound only when every
// translation unit that inlines it is compiled with -frounding-math (GCC otherwise folds and
// reorders across the mode switches). One ulp of width is nothing beside the 1e-2 gaps these
// enclosures serve; decisions that must be exact still use verify/exact.h.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>

#include "verify/exact.h"

namespace drlab::verify::outward {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// One ulp toward +inf / -inf, as std::nextafter, but inline: the integrals round millions of
// operations and libm's nextafter was a sixth of the theorem checks' time. On the IEEE
// binary64 encoding the next double toward +inf of a finite nonzero x is the bit pattern
// plus one for x > 0 and minus one for x < 0 (this also takes -inf to -DBL_MAX); zero goes to
// the least subnormal; NaN and +inf stay.
// The primitives below are forced inline (DRLAB_OUTWARD_INLINE): gcc -O3 kept square and the
// operators out of line in LfsT's distance enclosures, a call per rounded operation, 40 % of
// theorem-7.2.2's time on a 10^5-triangle square.
#define DRLAB_OUTWARD_INLINE [[gnu::always_inline]] inline
DRLAB_OUTWARD_INLINE double up(double x) {
  if (!(x < kInf)) return x;
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  const auto b = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? b + 1 : b - 1);
}
DRLAB_OUTWARD_INLINE double down(double x) { return -up(-x); }

// [lo, hi] with lo <= hi; lo may be -inf and hi +inf.
struct Interval {
  double lo = 0, hi = 0;
};

DRLAB_OUTWARD_INLINE Interval point(double x) { return {x, x}; }
DRLAB_OUTWARD_INLINE Interval operator+(Interval a, Interval b) { return {down(a.lo + b.lo), up(a.hi + b.hi)}; }
DRLAB_OUTWARD_INLINE Interval operator-(Interval a, Interval b) { return {down(a.lo - b.hi), up(a.hi - b.lo)}; }
DRLAB_OUTWARD_INLINE Interval operator*(Interval a, Interval b) {
  const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
  return {down(*std::min_element(p, p + 4)), up(*std::max_element(p, p + 4))};
}
DRLAB_OUTWARD_INLINE Interval square(Interval a) {
  if (a.lo >= 0) return {std::max(0.0, down(a.lo * a.lo)), up(a.hi * a.hi)};
  if (a.hi <= 0) return {std::max(0.0, down(a.hi * a.hi)), up(a.lo * a.lo)};
  return {0, up(std::max(a.lo * a.lo, a.hi * a.hi))};
}
// a / b for b > 0 (b.lo > 0; otherwise the quotient is unbounded above).
DRLAB_OUTWARD_INLINE Interval divide_by_positive(Interval a, Interval b) {
  if (b.lo <= 0) return {-kInf, kInf};
  const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
  return {down(*std::min_element(p, p + 4)), up(*std::max_element(p, p + 4))};
}
// sqrt of a nonnegative interval (IEEE sqrt is correctly rounded).
DRLAB_OUTWARD_INLINE Interval sqrt(Interval a) {
  return {a.lo > 0 ? std::max(0.0, down(std::sqrt(a.lo))) : 0.0, up(std::sqrt(std::max(0.0, a.hi)))};
}

// |a - b|^2 for the exact points a, b.
DRLAB_OUTWARD_INLINE Interval squared_distance(double ax, double ay, double bx, double by) {
  return square(Interval{ax, ax} - Interval{bx, bx}) + square(Interval{ay, ay} - Interval{by, by});
}

// |a - b| for the exact points a, b, enclosed at any scale. sqrt(squared_distance) underflows
// for lengths below about 1e-154 (their squares leave the normal doubles) and the enclosure
// widens to [0, 1e-162]: runs to the precision floor reach 1e-307. The differences are exact
// or rounded outward, then scaled by a power of two (exact), squared, summed and rooted
// outward, and scaled back with one more ulp of outward rounding each way (the scaled-back
// ends may be subnormal).
inline Interval length(double ax, double ay, double bx, double by) {
  const Interval dx = Interval{ax, ax} - Interval{bx, bx}, dy = Interval{ay, ay} - Interval{by, by};
  const double m = std::max({std::fabs(dx.lo), std::fabs(dx.hi), std::fabs(dy.lo), std::fabs(dy.hi)});
  if (m == 0 || !std::isfinite(m) || (m >= 0x1p-250 && m <= 0x1p250)) return sqrt(square(dx) + square(dy));
  const int e = std::ilogb(m);
  const auto scale = [&](Interval x) { return Interval{std::ldexp(x.lo, -e), std::ldexp(x.hi, -e)}; };
  const Interval r = sqrt(square(scale(dx)) + square(scale(dy)));
  return {std::max(0.0, down(std::ldexp(r.lo, e))), up(std::ldexp(r.hi, e))};
}

// A double <= r (resp. >= r), exactly: the nearest double, stepped once when it lies on the
// wrong side.
inline double rational_down(const Rational& r) {
  double d = exact::approx(r);
  if (Rational(d) > r) d = down(d);
  return d;
}
inline double rational_up(const Rational& r) {
  double d = exact::approx(r);
  if (Rational(d) < r) d = up(d);
  return d;
}

}  // namespace drlab::verify::outward
