// The corner quantities of verify/exact.h -- (b - a) x (c - a), (b - a) . (c - a), |b - a|^2 --
// rounded to the nearest double (ties to even), computed without GMP: exactly the doubles that
// exact::approx gives for the Rationals of exact::cross / exact::dot / exact::squared_distance,
// at a tenth of the cost. Used where the verifier only reads a corner's angle or a length in
// double (the angle scans of verify/theorems/theorems_counts.cpp, Lemma 7.0.5 and the minimum angle of
// verify/theorems/theorems_ch7.cpp), so their reports stay bit-for-bit what the rational path gives.
//
// How (verify/lfs/rounded.cpp has the proofs):
//  1. Each coordinate difference b.x - a.x is split exactly into two doubles (Knuth's TwoSum)
//     and each product of two doubles exactly into two (TwoProduct with fma); the polynomial is
//     then the exact sum of at most 16 doubles, accumulated without error into a nonoverlapping
//     expansion (Shewchuk's Grow-Expansion). No step rounds.
//  2. The expansion's value is rounded to nearest-even by deciding, exactly (signs of
//     expansions), on which side of the midpoints to its neighbours the true value lies.
// Both steps are exact only without overflow and underflow; they are taken only when every
// coordinate is 0 or of magnitude in [2^-250, 2^250] (then every intermediate is a multiple of
// 2^-604 and below 2^510). Otherwise (or if the rounding loop does not settle, which it always
// does in range) the functions fall back to the Rational path of verify/exact.h, so they are
// correct for every finite input.
//
// This is still no engine code and no floating-point *estimate*: the double returned is a
// function of the exact value only.
#pragma once

#include "engine/core/pslg.h"

namespace drlab::verify::rounded {

// exact::approx of exact::cross(a, b, c, .), exact::dot(a, b, c, .), exact::squared_distance(a, b, .).
double cross(const Point2& a, const Point2& b, const Point2& c);
double dot(const Point2& a, const Point2& b, const Point2& c);
double squared_distance(const Point2& a, const Point2& b);

// The same without the fallback: true and the value when the expansion path applies (the
// coordinates in range), false otherwise. For the tests, which must see the fast path taken.
bool fast_cross(const Point2& a, const Point2& b, const Point2& c, double& out);
bool fast_dot(const Point2& a, const Point2& b, const Point2& c, double& out);
bool fast_squared_distance(const Point2& a, const Point2& b, double& out);

// The corner angle at r of the triangle r p q, in radians in [0, pi]: atan2(|cross|, dot) of the
// rounded values above, i.e. bit-for-bit atan2(|approx(cross)|, approx(dot)).
double corner_angle(const Point2& r, const Point2& p, const Point2& q);

// An enclosure [lo, hi] of cos(angle at r of r p q) = dot / sqrt(|p - r|^2 |q - r|^2), from the
// correctly rounded dot and squared lengths widened one ulp and outward-rounded arithmetic
// (verify/lfs/outward.h). False when it cannot be given (a zero length, or out of range); the caller
// then decides exactly.
bool cosine_enclosure(const Point2& r, const Point2& p, const Point2& q, double& lo, double& hi);

}  // namespace drlab::verify::rounded
