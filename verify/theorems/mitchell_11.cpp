#include "verify/theorems/counts_support.h"
#include "verify/theorems/exact_alpha.h"
#include "verify/theorems/corner_filter.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

// Mitchell's Theorem 11 as the proof of Corollary 2.5.7 quotes it, on our own output: a
// triangulation of the domain respecting the input with smallest angle α (radians) has
// |P'|(21.5/α + 11.9) >= ∫_Ω lfs⁻². A consistency check of the integral and the mesh.
Mitchell11Sides mitchell_11_sides(double n, double alpha_lo, double alpha_hi) {
  Mitchell11Sides s;
  const double c_lo = outward::down(11.9), c_hi = 11.9;  // 11.9 the double is above 11.9
  s.lhs = outward::down(n * outward::down(outward::down(21.5 / alpha_hi) + c_lo));
  s.rhs = outward::up(n * outward::up(outward::up(21.5 / alpha_lo) + c_hi));
  return s;
}

namespace {

// scan_angles(in, nullptr, nullptr)'s corners, min_deg and min_witness (all this check reads),
// skipping the correctly rounded angle of corners that surely exceed the minimum so far
// (verify/theorems/corner_filter.h): the same minimum and the same first witness.
AngleScan smallest_angle(const TheoremInput& in) {
  AngleScan s;
  const auto& P = in.mesh.points;
  for (std::size_t t = 0; t < in.mesh.triangles.size(); ++t) {
    const auto& tri = in.mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const Index r = tri.v[k], p = tri.v[(k + 1) % 3], q = tri.v[(k + 2) % 3];
      ++s.corners;
      double angle = 0, cosine = 0;
      if (corner_filter::approx_corner(P[r], P[p], P[q], angle, cosine) &&
          angle * 180 / K::kPi - corner_filter::kDegreeMargin > s.min_deg) {
        continue;
      }
      const double deg = rounded::corner_angle(P[r], P[p], P[q]) * 180 / K::kPi;
      if (deg < s.min_deg) {
        s.min_deg = deg;
        s.min_witness = Json{{"triangle", static_cast<long long>(t) + in.mesh.first_index},
                             {"corner", static_cast<long long>(r) + in.mesh.first_index},
                             {"at", {P[r].x, P[r].y}},
                             {"angle_deg", deg}};
      }
    }
  }
  return s;
}

}  // namespace

CheckResult mitchell_11(const TheoremInput& in, Check& check) {
  const AngleScan s = smallest_angle(in);
  if (s.corners == 0) return not_applicable(check, "a mesh with at least one triangle");
  // α enclosed rigorously: the exact minimum corner (its cos^2 a rational, compared exactly),
  // arccos sqrt(cos^2) with MPFR's directed rounding (verify/theorems/exact_alpha.h), rounded
  // outward to doubles. s.min_deg (atan2 of rounded values, in degrees) is only the reading.
  const ExactMinAngle exact_alpha = exact_minimum_angle(in.mesh);
  double alpha_lo = 0, alpha_hi = 0;
  enclose_alpha(exact_alpha, alpha_lo, alpha_hi);
  // The holds side needs a lower bound of the true left side (so α's upper bound), the fails
  // side an upper bound (α's lower bound).
  const Mitchell11Sides sides = mitchell_11_sides(static_cast<double>(in.mesh.points.size()), alpha_lo, alpha_hi);
  const double lhs = sides.lhs, rhs = sides.rhs;
  const auto verdict = [&](const CertifiedIntegral& i) {
    return i.upper <= lhs ? "holds" : i.lower > rhs ? "fails" : "undecided";
  };
  const CertifiedIntegral& area =
      in.integrals.area_until([&](const CertifiedIntegral& i) { return std::string_view(verdict(i)) != "undecided"; });
  const char* v = verdict(area);
  check.details["applicable"] = true;
  check.details["items"] = in.mesh.points.size();
  check.details["alpha_deg"] = s.min_deg;
  check.details["alpha_rad_enclosure"] = {alpha_lo, alpha_hi};
  check.details["left_side"] = lhs;
  check.details["left_side_upper"] = rhs;
  check.details["integral_lfs_inverse_squared"] = integral_json(area);
  check.details["verdict"] = v;
  CheckResult r = check.result();
  r.details = check.details;
  r.worst = Json{{"integral_over_left_side", area.upper / lhs}};
  r.witness = Json{{"smallest_angle", s.min_witness}};
  char buf[200];
  std::snprintf(buf, sizeof buf, "integral <= %.4g against |P'|(21.5/alpha + 11.9) = %.4g (ratio <= %.3g), alpha = %.4g deg",
                area.upper, lhs, area.upper / lhs, s.min_deg);
  finish(r, {v}, buf);
  return r;
}

}  // namespace drlab::verify
