// A mesh's minimum angle alpha, known exactly and enclosed rigorously (Lemma 7.0.5, Mitchell's
// Theorem 11). alpha itself is transcendental in general, but the corner it is the angle of is
// found exactly: the corner with the largest cosine dot / sqrt(|u|^2 |v|^2), compared in
// rationals (signs and squares). Then cos^2 alpha = c = dot^2 / (|u|^2 |v|^2) is a rational, the
// cosine sqrt(c) (dot > 0: a minimum angle is at most 60 degrees), and alpha = arccos sqrt(c)
// is enclosed with MPFR's directed rounding at any precision.
#pragma once

#include <mpfr.h>

#include "engine/core/pslg.h"
#include "verify/exact.h"

namespace drlab::verify {

struct ExactMinAngle {
  bool found = false;  // false: no triangle
  Index triangle = kNoIndex;
  int corner = 0;         // the corner's index in the triangle (its vertex: triangles[t].v[corner])
  Rational dot, len2;     // cos alpha = dot / sqrt(len2), len2 = |u|^2 |v|^2 > 0
  Rational cos2;          // c = cos^2 alpha = dot^2 / len2 (1 for a degenerate corner: alpha = 0)
};

// The corner of smallest angle, exactly. Candidates are chosen with verify/lfs/rounded.h's
// rigorous double enclosures of the cosines (no libm): a corner whose cosine's upper bound is
// below the largest lower bound cannot be the minimum; the others are compared exactly.
ExactMinAngle exact_minimum_angle(const TriMesh& mesh);

// lo <= alpha <= hi (radians) at the precisions of lo and hi, directed rounding: with
// s_lo <= sqrt(c) <= s_hi, alpha = arccos sqrt(c) lies in [arccos s_hi, arccos s_lo] (arccos is
// decreasing). Calls free_mpfr_cache_at_thread_exit() first.
void enclose_alpha(const ExactMinAngle& a, mpfr_ptr lo, mpfr_ptr hi);
// The same as doubles (from a 128-bit enclosure, rounded outward).
void enclose_alpha(const ExactMinAngle& a, double& lo, double& hi);

// x's exact value (a dyadic rational) and r rounded in a direction, for the enclosures.
void mpfr_set_rational(mpfr_ptr x, const Rational& r, mpfr_rnd_t rnd);

}  // namespace drlab::verify
