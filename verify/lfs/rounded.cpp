#include "verify/lfs/rounded.h"

#include <bit>
#include <cmath>
#include <cstdint>

#include "verify/exact.h"
#include "verify/lfs/outward.h"

// Why every step below is exact (binary64, round to nearest even, the project's
// -ffp-contract=off so that no a * b + c is fused behind our back):
//
// Range. Every coordinate x is 0 or 2^-250 <= |x| <= 2^250 (in_range). A nonzero double of
// magnitude >= 2^-250 is an integer multiple of its ulp >= 2^-250-52 = 2^-302, so every
// coordinate is a multiple of 2^-302. Sums, differences and products of multiples of 2^-k are
// multiples of 2^-k (2^-2k for products), and rounding a multiple of 2^-k (nonzero, so of
// magnitude >= 2^-k) to 53 bits gives again a multiple of 2^-k: whatever the rounding drops
// lies below the 53rd significant bit, which is at or above 2^-k. So every value below is a
// multiple of 2^-604, and a nonzero one is at least 2^-604 in magnitude: far above the
// normal range's 2^-1022, so nothing is subnormal. From above: |differences| <= 2^251, their
// products <= 2^502, a sum of 16 of them < 2^507: no overflow.
//
// TwoSum (Knuth; Shewchuk 1997, Theorem 7): s = fl(a + b), e = (a - (s - (s - a))) +
// (b - (s - a)) gives a + b = s + e exactly for any doubles without overflow.
//
// TwoProduct: p = fl(a b), e = fma(a, b, -p) gives a b = p + e exactly when the error a b - p
// is representable, which holds whenever exponent(a) + exponent(b) >= -1022 + 52 (no
// underflow of the error term; Boldo & Muller). Here |a|, |b| >= 2^-302, so the sum is >= -604.
//
// Grow-Expansion (Shewchuk 1997, Theorem 10, zero-eliminating form grow_expansion_zeroelim):
// adding a double b to a nonoverlapping expansion e (components increasing in magnitude) by a
// chain of TwoSums gives a nonoverlapping expansion with the exact sum e + b. Its sign is the
// sign of its largest (last) nonzero component: the others add up to less in magnitude
// (nonoverlapping components below a component's lowest set bit sum to less than that bit).
//
// Rounding. For the exact value S != 0 and a candidate double d (normal, |d| >= 2^-900), the
// round-to-nearest-even of S is d iff S lies strictly between the midpoints of d with its two
// neighbours, or on one of them with d's significand even. S - d is an expansion (exact); the
// distance from d to the neighbour n toward S is the ulp n - d (a power of two, exact by
// Sterbenz: adjacent doubles of one sign), its half is exact (normal range); the sign of
// (S - d) - (n - d)/2 is again an exact expansion sign. Beyond the midpoint the rounding is on
// the other side of d: move d to n and decide again. d starts as the double sum of the
// components (within a few ulps of S), so this settles in one or two steps; after 8 the
// function gives up and the caller takes the Rational path.
//
// This is the rounding of exact::approx (Boost.Multiprecision's generic_convert_rational_to_float
// for mpq: integer division with the remainder as sticky bit, ties to even; exact below since
// the results are normal), which tests/verify/test_rounded.cpp checks on adversarial inputs.

namespace drlab::verify::rounded {

namespace {

constexpr double kMinCoord = 0x1p-250, kMaxCoord = 0x1p250;

inline bool coord_ok(double x) {
  const double a = std::fabs(x);
  return a == 0 || (a >= kMinCoord && a <= kMaxCoord);
}
inline bool in_range(const Point2& a) { return coord_ok(a.x) && coord_ok(a.y); }

inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  const double av = s - bv;
  e = (a - av) + (b - bv);
}
inline void two_product(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

// A nonoverlapping expansion, components increasing in magnitude, no zeros. At most 16 product
// components plus the two doubles the rounding subtracts: 24 is ample.
struct Expansion {
  double c[24];
  int n = 0;
  // Grow-Expansion with zero elimination.
  void add(double b) {
    if (b == 0) return;
    double q = b;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      double s, e;
      two_sum(q, c[i], s, e);
      q = s;
      if (e != 0) c[m++] = e;
    }
    if (q != 0) c[m++] = q;
    n = m;
  }
  // The exact product u v added, via TwoProduct.
  void add_product(double u, double v) {
    if (u == 0 || v == 0) return;
    double p, e;
    two_product(u, v, p, e);
    add(e);
    add(p);
  }
  [[nodiscard]] int sign() const { return n == 0 ? 0 : (c[n - 1] > 0 ? 1 : -1); }
};

// The exact value of e rounded to nearest, ties to even (see the top of the file).
bool round_nearest(const Expansion& e, double& out) {
  if (e.n == 0) {
    out = 0;
    return true;
  }
  double d = 0;
  for (int i = 0; i < e.n; ++i) d += e.c[i];
  for (int step = 0; step < 8; ++step) {
    if (!(std::fabs(d) >= 0x1p-900) || !(std::fabs(d) <= 0x1p900)) return false;
    Expansion r = e;
    r.add(-d);  // S - d, exactly
    const int s = r.sign();
    if (s == 0) {
      out = d;
      return true;
    }
    const double nb = s > 0 ? outward::up(d) : outward::down(d);  // the neighbour toward S
    const double half = (nb - d) * 0.5;                           // exact, signed like s
    r.add(-half);                                                 // (S - d) - (nb - d)/2
    const int beyond = r.sign() * s;                              // > 0: past the midpoint
    if (beyond < 0) {
      out = d;
      return true;
    }
    if (beyond == 0) {  // exactly on the midpoint: the even significand
      out = (std::bit_cast<std::uint64_t>(d) & 1) == 0 ? d : nb;
      return true;
    }
    d = nb;
  }
  return false;
}

// b - a = h + l exactly.
inline void difference(double b, double a, double& h, double& l) { two_sum(b, -a, h, l); }

}  // namespace

bool fast_cross(const Point2& a, const Point2& b, const Point2& c, double& out) {
  if (!in_range(a) || !in_range(b) || !in_range(c)) return false;
  double bx[2], by[2], cx[2], cy[2];
  difference(b.x, a.x, bx[0], bx[1]);
  difference(b.y, a.y, by[0], by[1]);
  difference(c.x, a.x, cx[0], cx[1]);
  difference(c.y, a.y, cy[0], cy[1]);
  // (b - a) x (c - a) = bx cy - by cx, each factor the exact sum of its two parts.
  Expansion e;
  for (int i = 1; i >= 0; --i) {  // small parts first: a shorter expansion while it grows
    for (int j = 1; j >= 0; --j) {
      e.add_product(bx[i], cy[j]);
      e.add_product(-by[i], cx[j]);
    }
  }
  return round_nearest(e, out);
}

bool fast_dot(const Point2& a, const Point2& b, const Point2& c, double& out) {
  if (!in_range(a) || !in_range(b) || !in_range(c)) return false;
  double bx[2], by[2], cx[2], cy[2];
  difference(b.x, a.x, bx[0], bx[1]);
  difference(b.y, a.y, by[0], by[1]);
  difference(c.x, a.x, cx[0], cx[1]);
  difference(c.y, a.y, cy[0], cy[1]);
  Expansion e;
  for (int i = 1; i >= 0; --i) {
    for (int j = 1; j >= 0; --j) {
      e.add_product(bx[i], cx[j]);
      e.add_product(by[i], cy[j]);
    }
  }
  return round_nearest(e, out);
}

bool fast_squared_distance(const Point2& a, const Point2& b, double& out) {
  if (!in_range(a) || !in_range(b)) return false;
  double dx[2], dy[2];
  difference(b.x, a.x, dx[0], dx[1]);
  difference(b.y, a.y, dy[0], dy[1]);
  // (h + l)^2 = l^2 + 2 h l + h^2; 2 l is exact (a multiple of 2^-302 doubled, far from overflow).
  Expansion e;
  e.add_product(dx[1], dx[1]);
  e.add_product(dy[1], dy[1]);
  e.add_product(2 * dx[0], dx[1]);
  e.add_product(2 * dy[0], dy[1]);
  e.add_product(dx[0], dx[0]);
  e.add_product(dy[0], dy[0]);
  return round_nearest(e, out);
}

double cross(const Point2& a, const Point2& b, const Point2& c) {
  double d;
  if (fast_cross(a, b, c, d)) return d;
  Rational r;
  exact::cross(a, b, c, r);
  return exact::approx(r);
}

double dot(const Point2& a, const Point2& b, const Point2& c) {
  double d;
  if (fast_dot(a, b, c, d)) return d;
  Rational r;
  exact::dot(a, b, c, r);
  return exact::approx(r);
}

double squared_distance(const Point2& a, const Point2& b) {
  double d;
  if (fast_squared_distance(a, b, d)) return d;
  Rational r;
  exact::squared_distance(a, b, r);
  return exact::approx(r);
}

double corner_angle(const Point2& r, const Point2& p, const Point2& q) {
  return std::atan2(std::fabs(cross(r, p, q)), dot(r, p, q));
}

bool cosine_enclosure(const Point2& r, const Point2& p, const Point2& q, double& lo, double& hi) {
  double d, la, lb;
  if (!fast_dot(r, p, q, d) || !fast_squared_distance(r, p, la) || !fast_squared_distance(r, q, lb)) return false;
  if (!(la > 0) || !(lb > 0)) return false;
  // Each value is the exact one rounded to nearest, so the exact one lies within half the gap to
  // the neighbour on its side: inside [down(x), up(x)] (x = 0 only for an exact 0: the nonzero
  // values are >= 2^-604, normal, and round to nonzero doubles).
  using outward::Interval;
  const Interval D{outward::down(d), outward::up(d)};
  const Interval A{outward::down(la), outward::up(la)}, B{outward::down(lb), outward::up(lb)};
  // sqrt(la) sqrt(lb) rather than sqrt(la lb): no product below 2^-1022 or above 2^1023.
  const Interval den = outward::sqrt(A) * outward::sqrt(B);
  const Interval c = outward::divide_by_positive(D, den);
  if (!std::isfinite(c.lo) || !std::isfinite(c.hi)) return false;
  lo = c.lo;
  hi = c.hi;
  return true;
}

}  // namespace drlab::verify::rounded
