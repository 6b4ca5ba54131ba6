#include "engine/kernel/uniform.h"

#include <CGAL/Interval_nt.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace drlab::kernel {

namespace {
using Q = CGAL::Gmpq;
Q sq(const Q& x) { return x * x; }
}  // namespace

Sign compare_circumradius(const Point2& a, const Point2& b, const Point2& c, double h) {
  {
    // Filter: the same polynomial in interval arithmetic (rounding upwards, CGAL's
    // Protect_FPU_rounding); a certified sign is the exact sign.
    CGAL::Protect_FPU_rounding<true> guard;
    using I = CGAL::Interval_nt<false>;
    const I abx = I(b.x) - I(a.x), aby = I(b.y) - I(a.y);
    const I acx = I(c.x) - I(a.x), acy = I(c.y) - I(a.y);
    const I bcx = I(c.x) - I(b.x), bcy = I(c.y) - I(b.y);
    const I ab2 = CGAL::square(abx) + CGAL::square(aby);
    const I ac2 = CGAL::square(acx) + CGAL::square(acy);
    const I bc2 = CGAL::square(bcx) + CGAL::square(bcy);
    const I d = abx * acy - aby * acx;
    const I diff = ab2 * bc2 * ac2 - I(4) * CGAL::square(I(h)) * CGAL::square(d);
    if (std::isfinite(diff.inf()) && std::isfinite(diff.sup())) {
      if (diff.inf() > 0) return Sign::Positive;
      if (diff.sup() < 0) return Sign::Negative;
    }
  }
  const Q ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y);
  const Q abx = bx - ax, aby = by - ay, acx = cx - ax, acy = cy - ay, bcx = cx - bx, bcy = cy - by;
  const Q d = abx * acy - aby * acx;
  const Q diff = (sq(abx) + sq(aby)) * (sq(bcx) + sq(bcy)) * (sq(acx) + sq(acy)) - Q(4) * sq(Q(h)) * sq(d);
  const int s = CGAL::sign(diff);
  return s > 0 ? Sign::Positive : (s < 0 ? Sign::Negative : Sign::Zero);
}

CGAL::Gmpq squared_distance_exact(const Point2& a, const Point2& b) {
  return sq(Q(b.x) - Q(a.x)) + sq(Q(b.y) - Q(a.y));
}

double sqrt_down(const CGAL::Gmpq& q) {
  if (CGAL::sign(q) <= 0) return 0;
  // A start within an ulp or two below the answer, whatever q's magnitude (q may be far
  // beyond the doubles, 10^400 for a square of side 10^200, where to_double is infinite):
  // q rounded down to 53 bits, then its square root rounded down (MPFR); the loops below
  // settle the last ulp exactly.
  mpfr_t r;
  mpfr_init2(r, 53);
  mpfr_set_q(r, q.mpq(), MPFR_RNDD);
  mpfr_sqrt(r, r, MPFR_RNDD);
  double d = mpfr_get_d(r, MPFR_RNDD);
  mpfr_clear(r);
  if (!std::isfinite(d)) d = std::numeric_limits<double>::max();
  while (d > 0 && sq(Q(d)) > q) d = std::nextafter(d, 0.0);
  for (;;) {
    const double up = std::nextafter(d, std::numeric_limits<double>::infinity());
    if (!std::isfinite(up) || sq(Q(up)) > q) break;
    d = up;
  }
  return d;
}

UniformPieces uniform_pieces(const CGAL::Gmpq& squared_length, double h) {
  UniformPieces out;
  const Q H = sq(Q(h));
  if (CGAL::sign(H) <= 0) return out;  // no size: one piece (callers pass h > 0)
  constexpr std::uint64_t kMax = std::uint64_t{1} << 62;
  // L / (√3 h) from the ratio of the squares, which is well scaled whatever the magnitudes
  // (L² itself overflows a double for coordinates beyond 10^154).
  const double approx = std::ceil(std::sqrt(CGAL::to_double(squared_length / (Q(3) * H))));
  if (!(approx < static_cast<double>(kMax))) {
    out.n = kMax;
    out.saturated = true;
    out.within = true;  // unknown, and irrelevant: no budget admits this many points
    return out;
  }
  std::uint64_t n = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(approx));
  // The rounded quotient may be one off either way: settle n exactly.
  const auto fits = [&](std::uint64_t k) {  // L <= k √3 h
    return Q(3) * sq(Q(static_cast<long>(k))) * H >= squared_length;
  };
  while (n > 1 && fits(n - 1)) --n;
  while (!fits(n)) ++n;
  out.n = n;
  out.within = sq(Q(static_cast<long>(n))) * H <= squared_length;
  return out;
}

bool uniform_h_allowed(const std::vector<CGAL::Gmpq>& sorted, double h) {
  if (sorted.empty()) return true;
  if (!(h > 0)) return false;
  const Q H = sq(Q(h));
  if (H > sorted.front()) return false;  // a segment shorter than h
  const Q lo = Q(3) * H, hi = Q(4) * H;
  const auto it = std::upper_bound(sorted.begin(), sorted.end(), lo);  // first L² > 3h²
  return it == sorted.end() || *it >= hi;
}

double largest_uniform_h(std::vector<CGAL::Gmpq> squared_lengths) {
  if (squared_lengths.empty()) return 0;
  std::sort(squared_lengths.begin(), squared_lengths.end());
  const Q& shortest = squared_lengths.front();
  std::vector<double> candidates{sqrt_down(shortest)};
  const Q limit = Q(4) * shortest;  // L_i / 2 <= L_min
  for (const Q& l2 : squared_lengths) {
    if (l2 > limit) break;
    candidates.push_back(sqrt_down(l2 / Q(4)));
  }
  std::sort(candidates.begin(), candidates.end(), std::greater<>());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (const double c : candidates) {
    if (uniform_h_allowed(squared_lengths, c)) return c;
  }
  return candidates.back();  // not reached: L_min/2 rounded down is always allowed
}

}  // namespace drlab::kernel
