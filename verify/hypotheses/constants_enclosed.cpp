#include "verify/hypotheses/constants_enclosed.h"

#include <algorithm>
#include <cmath>

namespace drlab::verify::constants::enclosed {

namespace {

using outward::down;
using outward::kInf;
using outward::point;
using outward::up;

// Two ulps outward of a libm result documented within one (see the header).
double widen_down(double v) { return std::isfinite(v) ? down(down(v)) : v; }
double widen_up(double v) { return std::isfinite(v) ? up(up(v)) : v; }

const Interval kWhole{-kInf, kInf};

}  // namespace

// The double nearest π is within half an ulp of it: one ulp each way holds it.
Interval pi() { return {down(3.14159265358979323846), up(3.14159265358979323846)}; }

Interval from_degrees(double deg) { return divide(point(deg) * pi(), point(180)); }

Interval theta_star_from_degrees(double deg) {
  double lo = deg, hi = deg;
  for (int i = 0; i < 8; ++i) lo = down(lo), hi = up(hi);
  return divide(Interval{std::max(0.0, lo), hi} * pi(), point(180));
}

// sin on [0, π]: increasing up to π/2, decreasing after it, 1 at its top (θ* reaches beyond π/2
// on inputs whose smallest angle is obtuse; κ never does).
Interval sin(Interval x) {
  const double half_pi_lo = down(pi().lo * 0.5), half_pi_hi = up(pi().hi * 0.5);
  const double a = std::sin(x.lo), b = std::sin(x.hi);
  if (x.hi <= half_pi_lo) return {std::max(-1.0, widen_down(a)), std::min(1.0, widen_up(b))};
  if (x.lo >= half_pi_hi) return {std::max(-1.0, widen_down(b)), std::min(1.0, widen_up(a))};
  return {std::max(-1.0, std::min(widen_down(a), widen_down(b))), 1.0};
}
Interval cos(Interval x) { return {std::max(-1.0, widen_down(std::cos(x.hi))), std::min(1.0, widen_up(std::cos(x.lo)))}; }
Interval min(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
Interval max(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Interval divide(Interval a, Interval b) {
  if (!(b.lo > 0)) return kWhole;
  return outward::divide_by_positive(a, b);
}

namespace {
Interval sqrt2() { return outward::sqrt(point(2)); }
// θ* ∧ π/3, as constants.cpp's ρ's read it (Definition 2.5.3's 1 <= ρ).
Interval capped(Interval theta) { return min(theta, divide(pi(), point(3))); }
}  // namespace

Interval rho_cosines(Interval theta_star, int degree) {
  const Interval base = point(2) * cos(capped(theta_star));
  Interval r = point(1);
  for (int i = 1; i < degree; ++i) r = r * base;
  return r;
}

Interval rho_lengths(Interval theta_star) {
  return divide(point(1), point(2) * sin(divide(capped(theta_star), point(2))));
}

Interval beta_lengths(Interval theta_star) {
  return point(1) + rho_lengths(theta_star) * (point(1) + divide(point(4), sin(capped(theta_star))));
}

Interval c2_denominator(Interval rho, Interval kappa) { return point(1) - point(2) * rho * sqrt2() * sin(kappa); }

Interval c2_generic(Interval beta, Interval rho, Interval kappa) {
  return divide(point(1) + point(2) * (beta + rho) * sin(kappa), c2_denominator(rho, kappa));
}

Interval c1_generic(Interval beta, Interval rho, Interval kappa) {
  const Interval c2 = c2_generic(beta, rho, kappa);
  if (!bounded(c2)) return kWhole;
  return rho * (point(1) + sqrt2() * c2);
}

Interval eta(Interval kappa_hat) { return point(1) + divide(sqrt2(), point(1) - point(2) * sin(kappa_hat)); }

Interval mu_5_4_3(Interval theta_star, Interval kappa_hat) {
  const Interval e = eta(kappa_hat);
  if (!bounded(e)) return kWhole;
  return point(4) * e * (point(1) + divide(point(1), sin(theta_star)));
}

Interval mu_augmented(Interval theta_star, Interval kappa_hat, Interval gamma) {
  const Interval e = eta(kappa_hat);
  if (!bounded(e)) return kWhole;
  return (point(2) * gamma + point(1)) * (e + divide(point(3) * e, sin(theta_star)));
}

Interval c_5_4_4(Interval kappa_hat, Interval mu) {
  const Interval s = sin(kappa_hat);
  return max(divide(point(1), point(1) - point(2) * s), point(1) + point(2) * s * (point(1) + mu));
}

Interval c_6_2_3(Interval kappa_hat, Interval mu) { return point(1) + point(2) * sin(kappa_hat) * (point(1) + mu); }

Interval adjoining_5_4_4(Interval theta_star, Interval mu) {
  return point(1) + divide(mu, point(2) * sin(divide(theta_star, point(2))));
}

Interval cardinality_2_5_7(Interval beta, Interval rho, Interval kappa) {
  const Interval c1 = c1_generic(beta, rho, kappa);
  if (!bounded(c1)) return kWhole;
  const Interval k = point(2) * (beta + c1) + point(3);
  return divide(point(2) * outward::square(k), pi());
}

// 1.02 is the decimal the thesis states: the double nearest it is within half an ulp.
Interval midpoint_packing_5_6_1(Interval mu) { return Interval{down(1.02), up(1.02)} * (mu + point(1)); }

Interval circumcenter_packing_5_6_1(Interval mu) {
  return divide(outward::square(point(2) * mu + point(3)), pi());
}

}  // namespace drlab::verify::constants::enclosed
