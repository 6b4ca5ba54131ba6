// Exact geometry for the verifier: every finite double is a dyadic rational m * 2^e, so
// every sign and value below is the true one for the points as written in the files. This
// is deliberately NOT engine/kernel: no shared code, so the verifier is a second opinion on
// the engine, not a mirror of it. The signs try a floating-point filter with a proven
// forward error bound first (exact.cpp, after Shewchuk): it answers only when the double
// value cannot have the wrong sign, and the exact computation decides everything else, so
// the answer is the exact one either way.
//
// Two exact representations, one meaning:
//  * Rational (GMP mpq via Boost.Multiprecision) for every value that is reported or
//    accumulated: areas, distances, depths, the chain search.
//  * For the predicates run once per triangle or edge (orientation, incircle, diametral
//    sign, the angle quantities of AngleFrame), the points' coordinates are first
//    written over a common power-of-two denominator -- X = x * 2^-e with e the smallest
//    binary exponent among them -- which makes them exact integers; the polynomial is then
//    evaluated in GMP integers. A positive common factor changes no sign and cancels in
//    every ratio, so this is the same rational computation, minus the gcd that mpq pays
//    after every operation (about 6x faster: 1 us instead of 6.5 us per incircle on
//    full-mantissa coordinates). tests/verify/test_verify_exact.cpp checks the two
//    against each other, degenerate cases included.
#pragma once

#include <boost/multiprecision/gmp.hpp>
#include <string>

#include "engine/core/pslg.h"

namespace drlab::verify {

using Rational = boost::multiprecision::mpq_rational;
using Integer = boost::multiprecision::mpz_int;

namespace exact {

// --- signs (integer path) -----------------------------------------------------------
// Sign of (b - a) x (c - a): +1 when a, b, c turn counter-clockwise, 0 when collinear.
int orient(const Point2& a, const Point2& b, const Point2& c);
// Sign of the incircle determinant of a, b, c, d: +1 when d lies strictly inside the
// circle through a, b, c (which must turn counter-clockwise), 0 when cocircular.
int incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
// Sign of (a - p) . (b - p): <= 0 exactly when p lies in the CLOSED disc with diameter ab
// (Thales: the angle apb is at least 90 degrees).
int diametral_sign(const Point2& a, const Point2& b, const Point2& p);

// Sign of (b - a) . (d - c).
int dot_sign(const Point2& a, const Point2& b, const Point2& c, const Point2& d);

// The floating-point filters the signs above try first (exact.cpp: the error bounds, after
// Shewchuk, and why overflow and underflow cannot break them): the exact sign when the
// double evaluation certifies it, kUncertain otherwise (then the integer path decides).
// Exposed for the tests; the signs above are exact either way.
inline constexpr int kUncertain = 2;
int orient_filter(const Point2& a, const Point2& b, const Point2& c);
int incircle_filter(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
int diametral_filter(const Point2& a, const Point2& b, const Point2& p);
int dot_filter(const Point2& a, const Point2& b, const Point2& c, const Point2& d);
// Sign of |(b - a) x (w - a)| - k |b - a|^2 for k >= 0 (a point's distance from line ab
// against k |b - a|), or kUncertain; the caller decides the uncertain cases exactly.
int cross_vs_len2_filter(const Point2& a, const Point2& b, const Point2& w, double k);
// The cosines of the corners of triangle abc in double precision, each within
// kCosineError of the exact cosine (exact.cpp proves the bound), or false when a
// coordinate is outside the filters' range or two corners coincide. For choosing which
// triangles an exact angle comparison is needed for; never itself a decision.
inline constexpr double kCosineError = 0x1p-49;
bool cosines_filter(const Point2& a, const Point2& b, const Point2& c, double cos[3]);

// --- values (Rational) --------------------------------------------------------------
// (b - a) x (c - a) (twice the signed area of abc).
void cross(const Point2& a, const Point2& b, const Point2& c, Rational& out);
// (b - a) . (c - a).
void dot(const Point2& a, const Point2& b, const Point2& c, Rational& out);
// |b - a|^2.
void squared_distance(const Point2& a, const Point2& b, Rational& out);
// (a - p) . (b - p).
void diametral(const Point2& a, const Point2& b, const Point2& p, Rational& out);
// The circumcenter (x, y) of abc; a, b, c must not be collinear.
void circumcenter(const Point2& a, const Point2& b, const Point2& c, Rational& x, Rational& y);

// An exact sum of many cross products (twice the signed area of many triangles), kept as
// an integer over a power of two so that adding is a shift and an add.
class AreaAccumulator {
 public:
  // Adds (b - a) x (c - a) and returns its sign.
  int add_cross(const Point2& a, const Point2& b, const Point2& c);
  [[nodiscard]] Rational value() const;

 private:
  Integer sum_;
  long exponent_ = 0;  // sum_ * 2^exponent_ is the value
  bool empty_ = true;
};

// The angle quantities of one triangle v0 v1 v2, in integers over the triangle's own
// power-of-two scale s (unknown and irrelevant: every use is a sign or a ratio of equal
// degree): len2[k] = |edge opposite corner k|^2 * s^2, and for a corner k,
// dot(k) = (v[k+1] - v[k]) . (v[k+2] - v[k]) * s^2 and len2_product(k) =
// len2[k+1] len2[k+2] = |u|^2 |v|^2 * s^4, so cos(angle k) = dot(k) / sqrt(len2_product(k)).
struct AngleFrame {
  void load(const Point2& a, const Point2& b, const Point2& c);
  Integer len2[3];
  void dot(int corner, Integer& out) const;
  void len2_product(int corner, Integer& out) const;

 private:
  Integer ex_[3], ey_[3];  // edge k = v[k+2] - v[k+1] (opposite corner k)
};

// True when the angle with cos = dot1 / sqrt(len1) is smaller than the one with
// cos = dot2 / sqrt(len2) (angles in [0, pi]); each pair may have its own positive scale.
bool angle_less(const Integer& dot1, const Integer& len1, const Integer& dot2, const Integer& len2);

// Exactly x1 < x2 etc. are plain double comparisons; this names the half-plane test used
// for exact angular order: true when the direction q - p has angle in [0, pi), i.e. it
// points up, or exactly right. Decided by comparing coordinates: no arithmetic at all.
inline bool upper_half(const Point2& p, const Point2& q) {
  return q.y > p.y || (q.y == p.y && q.x > p.x);
}

// "p/q" (or "p" when q = 1): the exact value, for the report.
std::string str(const Rational& r);
// Nearest double (correctly rounded), for reading; never used in a decision.
double approx(const Rational& r);
Rational to_rational(const Integer& z);

}  // namespace exact
}  // namespace drlab::verify
