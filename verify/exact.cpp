#include "verify/exact.h"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace drlab::verify::exact {

namespace {

// x = m * 2^e exactly, m odd (or x = m = 0). frexp and ldexp by 53 are exact for every
// finite double, subnormals included.
struct Dyadic {
  std::int64_t m = 0;
  long e = 0;
};
Dyadic decompose(double x) {
  if (x == 0.0) return {};
  // From the bit pattern (the same m and e as frexp / ldexp, without the library calls):
  // a normal x is (2^52 + fraction) 2^(exponent - 1075), a subnormal fraction 2^-1074.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t mag = bits & ((std::uint64_t{1} << 52) - 1);
  long e = -1074;
  if (biased != 0) {
    mag |= std::uint64_t{1} << 52;
    e = biased - 1075;
  }
  const int tz = std::countr_zero(mag);  // mag != 0: x != 0
  mag >>= tz;
  const std::int64_t m = static_cast<std::int64_t>(mag);
  return {(bits >> 63) != 0 ? -m : m, e + tz};
}

// Up to eight coordinates as integers over their common power of two: X[i] = x[i] *
// 2^-exponent. Scratch integers live per thread and keep their limbs between calls.
struct Frame {
  mpz_t X[8];
  mpz_t t[12];
  long exponent = 0;
  Frame() {
    for (auto& z : X) mpz_init(z);
    for (auto& z : t) mpz_init(z);
  }
  ~Frame() {
    for (auto& z : X) mpz_clear(z);
    for (auto& z : t) mpz_clear(z);
  }
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  void load(const double* x, int n) {
    Dyadic d[8];
    long emin = LONG_MAX;
    for (int i = 0; i < n; ++i) {
      d[i] = decompose(x[i]);
      if (d[i].m != 0) emin = std::min(emin, d[i].e);
    }
    if (emin == LONG_MAX) emin = 0;  // all zero
    exponent = emin;
    for (int i = 0; i < n; ++i) {
      mpz_set_si(X[i], static_cast<long>(d[i].m));
      if (d[i].m != 0) mpz_mul_2exp(X[i], X[i], static_cast<mp_bitcnt_t>(d[i].e - emin));
    }
  }
};

Frame& frame() {
  thread_local Frame f;
  return f;
}

// out = (X[b] - X[a]) * (X[c+1] - X[a+1]) - (X[b+1] - X[a+1]) * (X[c] - X[a]) for the
// points stored at (a, a+1), (b, b+1), (c, c+1).
void cross_in_frame(Frame& f, int a, int b, int c, mpz_t out) {
  mpz_sub(f.t[0], f.X[b], f.X[a]);
  mpz_sub(f.t[1], f.X[c + 1], f.X[a + 1]);
  mpz_sub(f.t[2], f.X[b + 1], f.X[a + 1]);
  mpz_sub(f.t[3], f.X[c], f.X[a]);
  mpz_mul(out, f.t[0], f.t[1]);
  mpz_submul(out, f.t[2], f.t[3]);
}

// Rational scratch for the value functions.
struct RScratch {
  Rational ax, ay, bx, by, cx, cy, t1, t2;
};
RScratch& rscratch() {
  thread_local RScratch s;
  return s;
}
// bx.. = b - a, cx.. = c - a, exactly.
void differences(const Point2& a, const Point2& b, const Point2& c, RScratch& s) {
  s.ax = a.x;
  s.ay = a.y;
  s.bx = b.x;
  s.bx -= s.ax;
  s.by = b.y;
  s.by -= s.ay;
  s.cx = c.x;
  s.cx -= s.ax;
  s.cy = c.y;
  s.cy -= s.ay;
}


// --- floating-point filters -------------------------------------------------------------
//
// Each sign below is first evaluated in double precision with a forward error bound; when
// the computed value is farther from 0 than the bound, its sign is the exact sign and is
// returned; otherwise the exact integer computation decides. The answer is therefore always
// the exact one: the filter only skips GMP when the double value cannot be wrong.
//
// The bounds are J. R. Shewchuk's, "Adaptive Precision Floating-Point Arithmetic and Fast
// Robust Geometric Predicates", Discrete & Computational Geometry 18:305-363 (1997),
// section 4 and predicates.c (orient2d, incircle: the "A" error bounds of the first,
// non-adaptive stage), with eps = 2^-53 the unit roundoff of IEEE binary64 round-to-nearest:
//
//   orient2d: det = (ax - cx)(by - cy) - (ay - cy)(bx - cx) computed as
//     detleft = fl(fl(ax - cx) * fl(by - cy)), detright = fl(fl(ay - cy) * fl(bx - cx)),
//     det = fl(detleft - detright):
//     |det - DET| <= (3 + 16 eps) eps * (|detleft| + |detright|)   (ccwerrboundA)
//     (each of the two products carries 3 roundings -- two differences and the product --
//     the final difference one more; the 16 eps term covers the second-order terms and the
//     rounding of computing the bound itself, Shewchuk section 4.3).
//   incircle: det = alift (bdx cdy - cdx bdy) + blift (cdx ady - adx cdy)
//                   + clift (adx bdy - bdx ady), with adx = ax - dx etc. and
//     alift = adx^2 + ady^2, and permanent = (|bdx cdy| + |cdx bdy|) alift + ... :
//     |det - DET| <= (10 + 96 eps) eps * permanent                 (iccerrboundA)
//   diametral: (ax - px)(bx - px) + (ay - py)(by - py) has exactly orient2d's shape (two
//     products of two differences, then one addition instead of a subtraction; a rounding
//     error bound depends only on magnitudes, not on the sign of the terms), so orient2d's
//     derivation and constant apply verbatim with |p1| + |p2|.
//
// Shewchuk's analysis assumes that no operation overflows and that no nonzero product is
// subnormal (the relative error model fl(x op y) = (x op y)(1 + d), |d| <= eps; additions
// and subtractions are exact when their result is subnormal, products are not). That is
// guaranteed here by admitting only coordinates that are 0 or have magnitude in
// [2^-150, 2^150]; anything else (subnormal, huge, infinite, NaN) goes straight to the exact
// computation. Why that suffices: every such coordinate is an integer multiple of
// 2^(-150-52), so every nonzero difference of two of them, and every nonzero rounded
// product of k such differences, is at least 2^(-202k) in magnitude (a product of
// multiples of g1, g2 is a multiple of g1 g2, and rounding a multiple of g that is >= g to
// 53 bits keeps it a multiple of g), and the same holds for differences of such products:
// the smallest nonzero degree-4 term of incircle is >= 2^-808 and its bound >= 2^-808 *
// 10 * 2^-53, both far inside the normal range (>= 2^-1022). At the other end differences
// are <= 2^151 and the largest degree-4 quantity is below 2^(4*151 + 4): finite.
// The evaluation order is fixed (the build uses -ffp-contract=off, so no fused
// multiply-add changes the rounding) and the rounding mode is the default round-to-nearest
// (nothing in the verifier changes it).
namespace filter {

constexpr double kEps = 0x1p-53;
constexpr double kOrientBound = (3.0 + 16.0 * kEps) * kEps;
constexpr double kIncircleBound = (10.0 + 96.0 * kEps) * kEps;

inline bool admissible(double v) {
  const double m = std::fabs(v);
  return v == 0.0 || (m >= 0x1p-150 && m <= 0x1p150);  // false for NaN and infinities
}
inline bool admissible(const Point2& p) { return admissible(p.x) && admissible(p.y); }

// The sign of l - r, l = fl(l1 * l2), r = fl(r1 * r2) the rounded products of rounded
// differences, or kUncertain.
inline int difference_of_products(double l, double r) {
  const double det = l - r;
  // Opposite (or zero) signs: no cancellation, the sign of det is exact (no underflow).
  if (l > 0.0) {
    if (r <= 0.0) return 1;
  } else if (l < 0.0) {
    if (r >= 0.0) return -1;
  } else {
    return r > 0.0 ? -1 : (r < 0.0 ? 1 : 0);  // l = 0 exactly: det = -r
  }
  const double bound = kOrientBound * (std::fabs(l) + std::fabs(r));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return kUncertain;
}

}  // namespace filter

}  // namespace

int orient_filter(const Point2& a, const Point2& b, const Point2& c) {
  if (!filter::admissible(a) || !filter::admissible(b) || !filter::admissible(c)) return kUncertain;
  // Shewchuk's orient2d with c as the origin: the same determinant as (b - a) x (c - a).
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  return filter::difference_of_products(detleft, detright);
}

int incircle_filter(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  if (!filter::admissible(a) || !filter::admissible(b) || !filter::admissible(c) || !filter::admissible(d)) {
    return kUncertain;
  }
  // Shewchuk's incircle, first stage, term by term the polynomial of incircle() below.
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double bound = filter::kIncircleBound * permanent;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return kUncertain;
}

int diametral_filter(const Point2& a, const Point2& b, const Point2& p) {
  if (!filter::admissible(a) || !filter::admissible(b) || !filter::admissible(p)) return kUncertain;
  const double p1 = (a.x - p.x) * (b.x - p.x);
  const double p2 = (a.y - p.y) * (b.y - p.y);
  return filter::difference_of_products(p1, -p2);  // p1 + p2; negation is exact
}

int dot_filter(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  if (!filter::admissible(a) || !filter::admissible(b) || !filter::admissible(c) || !filter::admissible(d)) {
    return kUncertain;
  }
  const double p1 = (b.x - a.x) * (d.x - c.x);
  const double p2 = (b.y - a.y) * (d.y - c.y);
  return filter::difference_of_products(p1, -p2);
}

int cross_vs_len2_filter(const Point2& a, const Point2& b, const Point2& w, double k) {
  const double km = std::fabs(k);
  if (!(k >= 0.0) || !(k == 0.0 || (km >= 0x1p-150 && km <= 0x1p150))) return kUncertain;
  if (!filter::admissible(a) || !filter::admissible(b) || !filter::admissible(w)) return kUncertain;
  // C = (b - a) x (w - a) as in orient2d: |c - C| <= E (Shewchuk's ccwerrboundA).
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double l = dx * (w.y - a.y), r = dy * (w.x - a.x);
  const double c = std::fabs(l - r);
  const double e = filter::kOrientBound * (std::fabs(l) + std::fabs(r));
  // L = |b - a|^2: dx, dy carry one rounding each, the squares one more, the sum one:
  // |len2 - L| <= ((1 + eps)^4 - 1) L < 4.0001 eps L.
  const double len2 = dx * dx + dy * dy;
  // Conservative ends, every rounding of their own computation included:
  //  hi = fl(fl(k len2) (1 + 2^-40)) >= k len2 (1 + 2^-40)(1 - eps)^2 > k L, and
  //  lo = fl(fl(k len2) (1 - 2^-40)) <= k len2 (1 - 2^-40)(1 + eps)^2 < k L (when k L > 0);
  //  c_lo = fl(c - 2e) <= c - e <= |C| when positive, c_hi = fl(c + 2e) >= c + e >= |C|
  //  (the rounding of c -+ 2e is at most eps (c + 2e) <= e: e >= 3 eps (|l| + |r|) and
  //  c <= (1 + eps)(|l| + |r|)).
  const double kl = k * len2;
  const double hi = kl * (1.0 + 0x1p-40), lo = kl * (1.0 - 0x1p-40);
  const double c_lo = c - 2.0 * e, c_hi = c + 2.0 * e;
  if (c_lo > hi) return 1;
  if (c_hi < lo) return -1;
  return kUncertain;
}

bool cosines_filter(const Point2& a, const Point2& b, const Point2& c, double cos[3]) {
  if (!filter::admissible(a) || !filter::admissible(b) || !filter::admissible(c)) return false;
  // Edge k = v[k+2] - v[k+1] (opposite corner k), as AngleFrame; corner k's vectors are
  // u = edge k+2 and w = -edge k+1. The error of cos[k] against the exact cos(u, w):
  //  * the computed edges û, ŵ have componentwise relative error <= eps, so |û - u| <= eps |u|
  //    and the direction of û is within asin(eps) < 1.01 eps of u's (same for w): the angle
  //    moves by < 2.02 eps and its cosine by as much (|d cos| <= |d angle|);
  //  * D = fl(ûx ŵx + ûy ŵy) is within 2 eps / (1 - 2 eps) (|ûx ŵx| + |ûy ŵy|) <=
  //    2.01 eps |û| |ŵ| of û.ŵ (Cauchy-Schwarz); fl(|û|^2), fl(|ŵ|^2) carry 2 roundings each,
  //    their product 1 more, the square root halves those and adds 1, the division 1 more:
  //    a relative error < 4.6 eps on |cos| <= 1.
  //  Total < 2.02 eps + 2.01 eps + 4.6 eps + O(eps^2) < 9 eps < 2^-49 = kCosineError.
  //  No operation overflows or is subnormal: nonzero edge components are >= 2^-202 (see
  //  above), squared lengths >= 2^-404 and their products >= 2^-808; all <= 2^606.
  const Point2* p[3] = {&a, &b, &c};
  double ex[3], ey[3], len2[3];
  for (int k = 0; k < 3; ++k) {
    const Point2& from = *p[(k + 1) % 3];
    const Point2& to = *p[(k + 2) % 3];
    ex[k] = to.x - from.x;
    ey[k] = to.y - from.y;
    len2[k] = ex[k] * ex[k] + ey[k] * ey[k];
    if (len2[k] == 0.0) return false;  // exactly: coincident corners
  }
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 2) % 3, j = (k + 1) % 3;
    const double d = -(ex[i] * ex[j] + ey[i] * ey[j]);
    cos[k] = d / std::sqrt(len2[j] * len2[i]);
  }
  return true;
}

int orient(const Point2& a, const Point2& b, const Point2& c) {
  if (const int s = orient_filter(a, b, c); s != kUncertain) return s;
  Frame& f = frame();
  const double x[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  f.load(x, 6);
  cross_in_frame(f, 0, 2, 4, f.t[4]);
  return mpz_sgn(f.t[4]);
}

int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  // The lifted 3x3 determinant after translating d to the origin:
  // | adx ady adx^2+ady^2 ; bdx bdy ... ; cdx cdy ... |.
  if (const int s = incircle_filter(a, b, c, d); s != kUncertain) return s;
  Frame& f = frame();
  const double x[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  f.load(x, 8);
  mpz_t* t = f.t;
  mpz_sub(t[0], f.X[0], f.X[6]);  // adx
  mpz_sub(t[1], f.X[1], f.X[7]);  // ady
  mpz_sub(t[2], f.X[2], f.X[6]);  // bdx
  mpz_sub(t[3], f.X[3], f.X[7]);  // bdy
  mpz_sub(t[4], f.X[4], f.X[6]);  // cdx
  mpz_sub(t[5], f.X[5], f.X[7]);  // cdy
  mpz_mul(t[6], t[0], t[0]);
  mpz_addmul(t[6], t[1], t[1]);  // alift
  mpz_mul(t[7], t[2], t[2]);
  mpz_addmul(t[7], t[3], t[3]);  // blift
  mpz_mul(t[8], t[4], t[4]);
  mpz_addmul(t[8], t[5], t[5]);  // clift
  mpz_mul(t[9], t[2], t[5]);
  mpz_submul(t[9], t[4], t[3]);  // bdx cdy - cdx bdy
  mpz_mul(t[10], t[6], t[9]);
  mpz_mul(t[9], t[4], t[1]);
  mpz_submul(t[9], t[0], t[5]);  // cdx ady - adx cdy
  mpz_addmul(t[10], t[7], t[9]);
  mpz_mul(t[9], t[0], t[3]);
  mpz_submul(t[9], t[2], t[1]);  // adx bdy - bdx ady
  mpz_addmul(t[10], t[8], t[9]);
  return mpz_sgn(t[10]);
}

int diametral_sign(const Point2& a, const Point2& b, const Point2& p) {
  if (const int s = diametral_filter(a, b, p); s != kUncertain) return s;
  Frame& f = frame();
  const double x[6] = {a.x, a.y, b.x, b.y, p.x, p.y};
  f.load(x, 6);
  mpz_sub(f.t[0], f.X[0], f.X[4]);
  mpz_sub(f.t[1], f.X[2], f.X[4]);
  mpz_sub(f.t[2], f.X[1], f.X[5]);
  mpz_sub(f.t[3], f.X[3], f.X[5]);
  mpz_mul(f.t[4], f.t[0], f.t[1]);
  mpz_addmul(f.t[4], f.t[2], f.t[3]);
  return mpz_sgn(f.t[4]);
}

int dot_sign(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  if (const int s = dot_filter(a, b, c, d); s != kUncertain) return s;
  Frame& f = frame();
  const double x[8] = {a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y};
  f.load(x, 8);
  mpz_sub(f.t[0], f.X[2], f.X[0]);
  mpz_sub(f.t[1], f.X[6], f.X[4]);
  mpz_sub(f.t[2], f.X[3], f.X[1]);
  mpz_sub(f.t[3], f.X[7], f.X[5]);
  mpz_mul(f.t[4], f.t[0], f.t[1]);
  mpz_addmul(f.t[4], f.t[2], f.t[3]);
  return mpz_sgn(f.t[4]);
}

void cross(const Point2& a, const Point2& b, const Point2& c, Rational& out) {
  RScratch& s = rscratch();
  differences(a, b, c, s);
  s.t1 = s.bx * s.cy;
  s.t2 = s.by * s.cx;
  out = s.t1 - s.t2;
}

void dot(const Point2& a, const Point2& b, const Point2& c, Rational& out) {
  RScratch& s = rscratch();
  differences(a, b, c, s);
  s.t1 = s.bx * s.cx;
  s.t2 = s.by * s.cy;
  out = s.t1 + s.t2;
}

void squared_distance(const Point2& a, const Point2& b, Rational& out) {
  RScratch& s = rscratch();
  differences(a, b, b, s);
  s.t1 = s.bx * s.bx;
  s.t2 = s.by * s.by;
  out = s.t1 + s.t2;
}

void diametral(const Point2& a, const Point2& b, const Point2& p, Rational& out) {
  // (a - p) . (b - p) = dot with origin p.
  dot(p, a, b, out);
}

void circumcenter(const Point2& a, const Point2& b, const Point2& c, Rational& x, Rational& y) {
  const Rational bx = Rational(b.x) - Rational(a.x), by = Rational(b.y) - Rational(a.y);
  const Rational cx = Rational(c.x) - Rational(a.x), cy = Rational(c.y) - Rational(a.y);
  const Rational d = 2 * (bx * cy - by * cx), b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  x = Rational(a.x) + (cy * b2 - by * c2) / d;
  y = Rational(a.y) + (bx * c2 - cx * b2) / d;
}

int AreaAccumulator::add_cross(const Point2& a, const Point2& b, const Point2& c) {
  Frame& f = frame();
  const double x[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  f.load(x, 6);
  cross_in_frame(f, 0, 2, 4, f.t[4]);
  const int sign = mpz_sgn(f.t[4]);
  if (sign == 0) return 0;
  // The cross product has degree 2: its value is t[4] * 2^(2 * exponent).
  const long e = 2 * f.exponent;
  mpz_ptr sum = sum_.backend().data();
  if (empty_) {
    mpz_set(sum, f.t[4]);
    exponent_ = e;
    empty_ = false;
  } else if (e < exponent_) {
    mpz_mul_2exp(sum, sum, static_cast<mp_bitcnt_t>(exponent_ - e));
    exponent_ = e;
    mpz_add(sum, sum, f.t[4]);
  } else {
    mpz_mul_2exp(f.t[5], f.t[4], static_cast<mp_bitcnt_t>(e - exponent_));
    mpz_add(sum, sum, f.t[5]);
  }
  return sign;
}

Rational AreaAccumulator::value() const {
  Rational r = to_rational(sum_);
  mpq_ptr q = r.backend().data();
  if (exponent_ >= 0) mpq_mul_2exp(q, q, static_cast<mp_bitcnt_t>(exponent_));
  else mpq_div_2exp(q, q, static_cast<mp_bitcnt_t>(-exponent_));
  return r;
}

void AngleFrame::load(const Point2& a, const Point2& b, const Point2& c) {
  Frame& f = frame();
  const double x[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  f.load(x, 6);
  for (int k = 0; k < 3; ++k) {
    const int from = 2 * ((k + 1) % 3), to = 2 * ((k + 2) % 3);
    mpz_sub(ex_[k].backend().data(), f.X[to], f.X[from]);
    mpz_sub(ey_[k].backend().data(), f.X[to + 1], f.X[from + 1]);
    mpz_ptr l = len2[k].backend().data();
    mpz_mul(l, ex_[k].backend().data(), ex_[k].backend().data());
    mpz_addmul(l, ey_[k].backend().data(), ey_[k].backend().data());
  }
}

void AngleFrame::dot(int corner, Integer& out) const {
  // u = v[k+1] - v[k] is edge k+2; w = v[k+2] - v[k] is minus edge k+1.
  const int i = (corner + 2) % 3, j = (corner + 1) % 3;
  mpz_ptr o = out.backend().data();
  mpz_mul(o, ex_[i].backend().data(), ex_[j].backend().data());
  mpz_addmul(o, ey_[i].backend().data(), ey_[j].backend().data());
  mpz_neg(o, o);
}

void AngleFrame::len2_product(int corner, Integer& out) const {
  mpz_mul(out.backend().data(), len2[(corner + 1) % 3].backend().data(), len2[(corner + 2) % 3].backend().data());
}

bool angle_less(const Integer& dot1, const Integer& len1, const Integer& dot2, const Integer& len2) {
  const int s1 = dot1.sign(), s2 = dot2.sign();
  if (s1 != s2) return s1 > s2;  // the larger cosine is the smaller angle
  if (s1 == 0) return false;
  thread_local Integer l, r;
  // cos1^2 > cos2^2  <=>  dot1^2 len2 > dot2^2 len1; reversed for obtuse angles.
  mpz_mul(l.backend().data(), dot1.backend().data(), dot1.backend().data());
  mpz_mul(l.backend().data(), l.backend().data(), len2.backend().data());
  mpz_mul(r.backend().data(), dot2.backend().data(), dot2.backend().data());
  mpz_mul(r.backend().data(), r.backend().data(), len1.backend().data());
  const int c = mpz_cmp(l.backend().data(), r.backend().data());
  return s1 > 0 ? c > 0 : c < 0;
}

std::string str(const Rational& r) { return r.str(); }

double approx(const Rational& r) { return r.convert_to<double>(); }

Rational to_rational(const Integer& z) { return Rational(z); }

}  // namespace drlab::verify::exact
