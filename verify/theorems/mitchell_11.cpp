#include "verify/theorems/counts_support.h"

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

// Mitchell's Theorem 11 as the proof of Corollary 2.5.7 quotes it, on our own output: a
// triangulation of the domain respecting the input with smallest angle α (radians) has
// |P'|(21.5/α + 11.9) >= ∫_Ω lfs⁻². A consistency check of the integral and the mesh.
CheckResult mitchell_11(const TheoremInput& in, Check& check) {
  const AngleScan s = scan_angles(in, nullptr, nullptr);
  if (s.corners == 0) return not_applicable(check, "a mesh with at least one triangle");
  // α read in double, then rounded down by a relative 1e-12: a smaller α only raises the
  // left side, so the check never passes on the rounding of α.
  const double alpha = s.min_deg * K::kPi / 180 * (1 - 1e-12);
  const double n = static_cast<double>(in.mesh.points.size());
  const double lhs = outward::down(outward::down(n * outward::down(outward::down(21.5 / alpha) + 11.9)));
  const double rhs = outward::up(n * (21.5 / alpha + 11.9)) * (1 + 1e-12);
  const auto verdict = [&](const CertifiedIntegral& i) {
    return i.upper <= lhs ? "holds" : i.lower > rhs ? "fails" : "undecided";
  };
  const CertifiedIntegral& area =
      in.integrals.area_until([&](const CertifiedIntegral& i) { return std::string_view(verdict(i)) != "undecided"; });
  const char* v = verdict(area);
  check.details["applicable"] = true;
  check.details["items"] = in.mesh.points.size();
  check.details["alpha_deg"] = s.min_deg;
  check.details["left_side"] = lhs;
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
