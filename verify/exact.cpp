#include "verify/exact.h"

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>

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
  int ex = 0;
  const double f = std::frexp(x, &ex);  // x = f * 2^ex, 0.5 <= |f| < 1
  std::int64_t m = static_cast<std::int64_t>(std::ldexp(f, 53));
  long e = static_cast<long>(ex) - 53;
  const int tz = std::countr_zero(static_cast<std::uint64_t>(m < 0 ? -m : m));
  m /= (std::int64_t{1} << tz);  // exact: m is a multiple of 2^tz
  return {m, e + tz};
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

}  // namespace

int orient(const Point2& a, const Point2& b, const Point2& c) {
  Frame& f = frame();
  const double x[6] = {a.x, a.y, b.x, b.y, c.x, c.y};
  f.load(x, 6);
  cross_in_frame(f, 0, 2, 4, f.t[4]);
  return mpz_sgn(f.t[4]);
}

int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  // The lifted 3x3 determinant after translating d to the origin:
  // | adx ady adx^2+ady^2 ; bdx bdy ... ; cdx cdy ... |.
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
