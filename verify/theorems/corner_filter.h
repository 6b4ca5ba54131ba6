// A corner's angle and cosine in plain double arithmetic with a proven absolute error bound, for
// skipping corners that surely cannot be a mesh's smallest angle before the correctly rounded
// (verify/lfs/rounded.h) or exact (verify/theorems/exact_alpha.h) computation. Never a decision
// and never a reported value: a corner is skipped only when its angle is farther from the
// running minimum than the bound, so the minimum found and its witness (the first corner that
// attains it) are bit for bit those of the scan over every corner.
//
// The bound. Let u = p - r, v = q - r exactly, R = |u| |v| > 0; cross C = ux vy - uy vx, dot
// D = ux vx + uy vy, and C^2 + D^2 = R^2 (Lagrange's identity), cos = D / R. In binary64 round to
// nearest (eps = 2^-53; -ffp-contract=off, no fused operations), each difference is
// fl(p.x - r.x) = ux (1 + d), |d| <= eps; each rounded product of two of them carries a relative
// error of at most 3 eps + 3 eps^2, and the final sum or difference one more rounding, so
//   |fl(C) - C| <= 4.01 eps (|ux vy| + |uy vx|) <= 4.01 eps R   (Cauchy-Schwarz),
// and the same for D. So (|fl(C)|, fl(D)) is within E = 4.01 sqrt(2) eps R < 6 eps R of the
// point (|C|, D) of norm R, and their directions differ by at most arcsin(E / R) < 10 eps radians;
// atan2 (glibc: within 2 ulps, the result <= pi) adds at most 2^-50. rounded::corner_angle is
// atan2 of the correctly rounded C and D, within 2 eps R of (|C|, D): at most 4 eps + 2^-50 from
// the exact angle. The two readings therefore differ by less than 2^-46 < 2e-14 radians (and
// the conversion to degrees, a product and a quotient, by a relative 2 eps more); kAngleMargin
// is 1e-11 radians, kDegreeMargin 1e-9 degrees: far outside. The cosine: |u|^2 = ux^2 + uy^2 in
// double within 4.01 eps |u|^2, its square root within 2.01 eps + eps relative, R's within
// about 7 eps, so fl(D) / fl(R) is within 4.01 eps + 8 eps < 2^-49 of D / R (|D| <= R);
// kCosineMargin is 1e-12.
//
// Range. The relative error model needs every nonzero difference and product to be normal and
// finite: admitted are coordinates 0 or of magnitude in [2^-400, 2^400] (every such coordinate
// is a multiple of 2^-452, so a nonzero difference is at least 2^-452, a product of two at least
// 2^-904 > 2^-1022; at most 2^401 and 2^802: finite), and corners with p != r and q != r (then
// both differences are nonzero vectors and R > 0). Anything else returns false: the caller
// computes that corner the full way.
#pragma once

#include <cmath>

#include "engine/core/pslg.h"

namespace drlab::verify::corner_filter {

inline constexpr double kAngleMargin = 1e-11;   // radians
inline constexpr double kDegreeMargin = 1e-9;   // degrees
inline constexpr double kCosineMargin = 1e-12;

inline bool admissible(double x) {
  const double a = std::fabs(x);
  return a == 0 || (a >= 0x1p-400 && a <= 0x1p400);  // false for NaN and infinities
}

// The angle at r of the triangle r p q (radians) within kAngleMargin / 10 of
// rounded::corner_angle(r, p, q), and its cosine within kCosineMargin / 10 of the exact one;
// false when the corner is outside the bound's range (then nothing is written).
inline bool approx_corner(const Point2& r, const Point2& p, const Point2& q, double& angle, double& cosine) {
  if (!admissible(r.x) || !admissible(r.y) || !admissible(p.x) || !admissible(p.y) || !admissible(q.x) ||
      !admissible(q.y)) {
    return false;
  }
  if (p == r || q == r) return false;
  const double ux = p.x - r.x, uy = p.y - r.y, vx = q.x - r.x, vy = q.y - r.y;
  const double c = ux * vy - uy * vx;
  const double d = ux * vx + uy * vy;
  angle = std::atan2(std::fabs(c), d);
  const double len = std::sqrt(ux * ux + uy * uy) * std::sqrt(vx * vx + vy * vy);
  cosine = d / len;
  return true;
}

}  // namespace drlab::verify::corner_filter
