// Chapter VII's transcendental bounds, enclosed with MPFR intervals (verify/theorems/mpfr_interval.h)
// so that Theorems 7.2.2 and 7.3.2 compare their certified integrals with them exactly. Before,
// the bounds were evaluated in double and widened by a relative 1e-9 (and the minimum angle by
// 1e-12), an error bound argued in a comment, not proven.
#include "verify/theorems/ch7_support.h"
#include "verify/theorems/exact_alpha.h"
#include "verify/theorems/mpfr_interval.h"

namespace drlab::verify::chapter7 {

namespace {

BoundInterval to_doubles(const MpfrInterval& x) { return {x.lo_double(), x.hi_double()}; }

// Theorem 7.2.2's (19) and (18) as functions of h = h_alpha (constants.cpp's whirl_bound_19/18,
// the same expressions, with ln 3, ln 1.5 and pi enclosed rather than rounded).
MpfrInterval bound_19(const MpfrInterval& h) {
  const MpfrInterval one(1.0), two(2.0);
  const MpfrInterval h2p1 = sqr(h) + one;
  const MpfrInterval c = two * sin(log(MpfrInterval(3.0)) / MpfrInterval(4.0));  // 2 sin(ln 3 / 4)
  return log(MpfrInterval(1.5)) + h * MpfrInterval::pi() + sqrt(h2p1) * (h2p1 / c - h);
}
MpfrInterval bound_18(const MpfrInterval& h) {
  const MpfrInterval one(1.0), two(2.0);
  const MpfrInterval c = two * sin(log(MpfrInterval(3.0)) / MpfrInterval(8.0));  // 2 sin(ln 3 / 8)
  return log(MpfrInterval(1.5)) + h * MpfrInterval::pi() + sqrt(sqr(h) + one) * (log(h + one / h) - log(c));
}

}  // namespace

BoundInterval enclose_whirl_bound(const ExactMinAngle& a) {
  // alpha at most 60 degrees has dot > 0; anything else is no triangle's minimum angle.
  if (!a.found || a.dot.sign() <= 0) return {-kInf, kInf};
  const MpfrInterval alpha = MpfrInterval::filled([&](mpfr_ptr lo, mpfr_ptr hi) { enclose_alpha(a, lo, hi); });
  // h_alpha = ln(2 cos alpha)/alpha = (1/2) ln(4c) / alpha, c = cos^2 alpha the exact rational.
  // Its sign is that of 4c - 1, decided exactly: (18) is taken only where h > 0, and h = 0
  // exactly at alpha = 60 degrees (an equilateral corner) rather than an interval about 0.
  const Rational four_c = 4 * a.cos2;
  const int sign = four_c.compare(Rational(1));
  if (sign == 0) return to_doubles(bound_19(MpfrInterval(0.0)));
  const MpfrInterval fc = MpfrInterval::filled([&](mpfr_ptr lo, mpfr_ptr hi) {
    mpfr_set_rational(lo, four_c, MPFR_RNDD);
    mpfr_set_rational(hi, four_c, MPFR_RNDU);
  });
  const MpfrInterval h = log(fc) / MpfrInterval(2.0) / alpha;
  const MpfrInterval b19 = bound_19(h);
  // h > 0 exactly, though its lower end may round to 0 at 128 bits when alpha is within ~1e-38
  // of 60 degrees: then (18) encloses to the whole line and min{(18), (19)} has no lower end
  // (holds is undecidable, FAILS still decidable). Never a slack.
  return to_doubles(sign > 0 ? min(bound_18(h), b19) : b19);
}

SpiralBoundEnclosures enclose_spiral_lower_bounds(std::size_t n_int) {
  // Definition 7.3.1's alpha = pi/n; eps_n = max{10 pi/(n ln 2), -2 log2 cos(pi/n)};
  // theorem: (1 - eps_n) ln 2 (1/alpha) ln(1/alpha); (23): (h_alpha - 5) ln(1/alpha).
  const MpfrInterval one(1.0), two(2.0), n(static_cast<double>(n_int));
  const MpfrInterval pi = MpfrInterval::pi(), ln2 = log(two);
  const MpfrInterval alpha = pi / n;
  const MpfrInterval ln_inv_alpha = log(one / alpha);
  const MpfrInterval cos_a = cos(alpha);
  const MpfrInterval eps_n = max(MpfrInterval(10.0) * pi / (n * ln2), MpfrInterval(-2.0) * log(cos_a) / ln2);
  const MpfrInterval h = log(two * cos_a) / alpha;
  SpiralBoundEnclosures b;
  b.theorem = to_doubles((one - eps_n) * (ln2 / alpha * ln_inv_alpha));
  b.proof_23 = to_doubles((h - MpfrInterval(5.0)) * ln_inv_alpha);
  return b;
}

}  // namespace drlab::verify::chapter7
