// The output-angle guarantees the thesis proves, as functions of the engine's angle
// parameter and the input's smallest angle θ* — the claim an `ok` run makes and the exact
// verifier checks (`drlab mesh` writes it into run.json's "guarantee", the main job passes
// it to `drlab verify --min-angle/--max-angle`). Pure arithmetic on the thesis's constants:
// no geometry, so every module may include it.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "engine/core/enum_table.h"

namespace drlab {

enum class AngleGuarantee {
  None,
  // §1.1, §2.5 (Ruppert, with Shewchuk's π/3 input bound): no output angle below κ when
  // κ < arcsin(1/(2√2)) ≈ 20.7° and θ* ≥ π/3.
  Ruppert,
  // §5.5 (Lemma 5.5.3 and its corollary on the largest angle), for the adaptive engines with
  // κ̂ ≤ arcsin 2^(−7/6) ≈ 26.45°: no angle below min(κ̂, arctan(sin θ*/(2 − cos θ*))), and
  // none above π − 2 min(κ̂, arcsin((√3 − 1)/2)) (≈ 137.1° at κ̂ = 26.45°).
  Adaptive,
  // CGAL's documentation of Delaunay_mesher_2 (MeshingCriteria_2): termination for shape
  // bounds up to B = 1/8 (κ ≈ 20.7°), but "in the presence of input angles smaller than 60
  // degrees, some bad shaped triangles can appear": κ when κ <= 20.7° and θ* >= π/3.
  CgalDocumented,
  // Chew's first algorithm (§1.2; L. P. Chew, TR 89-983, 1989): every triangle has
  // circumradius <= h and every edge length >= h, so every angle is >= arcsin(1/2) = 30° and
  // <= 180° − 2·30° = 120°. It holds when θ* >= 30° (a smaller input angle is an output
  // angle) and Chew's hypotheses hold on the pre-split input: pieces in [h, √3 h] and no two
  // vertices closer than h (engine_report.chew.hypotheses_hold; at an input corner below
  // 60° the first pre-split points can be closer than h, and then the corpus finds angles
  // down to 26°, so there is no exemption for corners).
  Chew,
};

inline constexpr EnumName<AngleGuarantee> kAngleGuaranteeNames[] = {
    {AngleGuarantee::None, "none"},
    {AngleGuarantee::Ruppert, "ruppert"},
    {AngleGuarantee::Adaptive, "adaptive"},
    {AngleGuarantee::CgalDocumented, "cgal-documented"},
    {AngleGuarantee::Chew, "chew"},
};
constexpr std::string_view to_string(AngleGuarantee g) { return name_of(kAngleGuaranteeNames, g); }

struct AngleBounds {
  std::optional<double> min_deg, max_deg;  // none: nothing is guaranteed
  std::string why;                          // the theorem, or which hypothesis fails
};

namespace guarantees {
inline constexpr double kPi = 3.14159265358979323846;
inline double deg(double rad) { return rad * 180.0 / kPi; }
inline double rad(double deg) { return deg * kPi / 180.0; }
// arcsin(1/(2√2)) ≈ 20.705°: Ruppert's bound on κ.
inline double ruppert_kappa_max_deg() { return deg(std::asin(1.0 / (2.0 * std::sqrt(2.0)))); }
// arcsin 2^(−7/6) ≈ 26.45°: the adaptive algorithm's bound on κ̂.
inline double adaptive_kappa_max_deg() { return deg(std::asin(std::pow(2.0, -7.0 / 6.0))); }
// arctan(sin θ / (2 − cos θ)): Lemma 5.5.3's bound on angles at or opposite an input angle θ.
inline double lemma_553_deg(double theta_deg) {
  const double t = rad(theta_deg);
  return deg(std::atan(std::sin(t) / (2.0 - std::cos(t))));
}
// arcsin((√3 − 1)/2) ≈ 21.47°: where the two upper bounds of §5.5's corollary cross.
inline double max_angle_crossover_deg() { return deg(std::asin((std::sqrt(3.0) - 1.0) / 2.0)); }
}  // namespace guarantees

// theta_star_deg: the input's smallest angle between two segments at a common endpoint
// (90 when no two segments meet; anything above 60 is read as π/3, as the thesis does). Bounds are the theorem's values, not rounded; a checker
// comparing measured angles with them should allow for the rounding of the bound itself.
// chew_hypotheses: for AngleGuarantee::Chew, whether the run found Chew's hypotheses to hold
// on its pre-split input (engine_report.chew.hypotheses_hold); ignored otherwise.
inline AngleBounds guaranteed_angles(AngleGuarantee g, double kappa_deg, double theta_star_deg,
                                     bool chew_hypotheses = true) {
  using namespace guarantees;
  AngleBounds b;
  switch (g) {
    case AngleGuarantee::None:
      b.why = "this engine proves no output angle bound";
      return b;
    case AngleGuarantee::Ruppert:
      if (kappa_deg > ruppert_kappa_max_deg()) {
        b.why = "kappa above arcsin(1/(2 sqrt 2)) = 20.7 deg: no guarantee (section 1.1)";
      } else if (theta_star_deg < 60.0) {
        b.why = "theta* below pi/3: no guarantee (section 1.1)";
      } else {
        b.min_deg = kappa_deg;
        b.why = "kappa <= 20.7 deg and theta* >= pi/3 (section 1.1, Lemma 2.5.4)";
      }
      return b;
    case AngleGuarantee::CgalDocumented:
      if (kappa_deg > ruppert_kappa_max_deg() || theta_star_deg < 60.0) {
        b.why = "CGAL documents its shape bound for B <= 1/8 (kappa <= 20.7 deg) away from input angles below 60 deg";
      } else {
        b.min_deg = kappa_deg;
        b.why = "CGAL's Delaunay_mesher_2 documentation: kappa <= 20.7 deg, input angles >= 60 deg";
      }
      return b;
    case AngleGuarantee::Chew:
      if (theta_star_deg < 30.0) {
        b.why = "theta* below 30 deg: no guarantee (Chew 1989)";
      } else if (!chew_hypotheses) {
        b.why = "Chew's hypotheses fail after the pre-split (vertices closer than h, or pieces outside [h, sqrt 3 h])";
      } else {
        b.min_deg = 30.0;
        b.max_deg = 120.0;
        b.why = "Chew 1989 (section 1.2): circumradius <= h and edges >= h give angles in [30, 120] deg";
      }
      return b;
    case AngleGuarantee::Adaptive:
      if (kappa_deg > adaptive_kappa_max_deg()) {
        b.why = "kappa-hat above arcsin 2^(-7/6) = 26.45 deg: no guarantee (section 5.5)";
        return b;
      }
      // The thesis's θ* is a lower bound with 0 < θ* ≤ π/3 (Assumption 2.2.1: "asserting a
      // larger lower bound does not give any better results"), and arctan(sin θ/(2 − cos θ))
      // is largest, 30°, at θ = π/3: an input whose smallest angle exceeds π/3 has θ* = π/3.
      b.min_deg = std::fmin(kappa_deg, lemma_553_deg(std::fmin(theta_star_deg, 60.0)));
      b.max_deg = 180.0 - 2.0 * std::fmin(kappa_deg, max_angle_crossover_deg());
      b.why = "section 5.5: min(kappa-hat, arctan(sin theta*/(2 - cos theta*))) <= angles <= "
              "pi - 2 min(kappa-hat, arcsin((sqrt 3 - 1)/2))";
      return b;
  }
  return b;
}

}  // namespace drlab
