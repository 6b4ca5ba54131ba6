#include "verify/theorems/counts_support.h"

#include <stdexcept>

namespace drlab::verify {

using namespace counts;  // verify/theorems/counts_support.h

// Corollary 5.6.1 (7) and (8) on an adaptive run's output (Assumption 5.4.1, κ̂ <= arcsin 2^(-7/6)).
CheckResult corollary_5_6_1_counts(const TheoremInput& in, Check& check) {
  const RunAngles k = corollary_5_6_1_angles_of(in, check.details);
  // Finite: the row's gate has kappa-hat <= arcsin 2^(-7/6) < 30 degrees.
  const std::optional<double> mu = K::mu_5_4_3(std::min(k.theta, K::kPi / 3), k.kappa_hat);
  if (!mu) throw std::logic_error("mu of Lemma 5.4.3 infinite at kappa-hat <= arcsin 2^(-7/6)");
  const double fm = K::midpoint_packing_5_6_1(*mu), ft = K::circumcenter_packing_5_6_1(*mu);
  // Decided against the factors' enclosures (verify/hypotheses/constants_enclosed.h).
  namespace E = K::enclosed;
  const outward::Interval mu_e = E::mu_5_4_3(
      E::min(E::theta_star_from_degrees(input_assumptions(in).at("theta_star_deg").get<double>()),
             E::divide(E::pi(), outward::point(3))),
      E::from_degrees(*in.options.kappa_hat_deg));
  // Unbounded only where theta*'s enclosure reaches 0: decide_at_most is then undecided.
  const outward::Interval fm_e = E::midpoint_packing_5_6_1(mu_e), ft_e = E::circumcenter_packing_5_6_1(mu_e);
  const SteinerCounts c = steiner_counts(in);
  const CertifiedIntegral* sp = nullptr;
  const CertifiedIntegral* ap = nullptr;
  const char* vm = "undecided";
  const char* vt = "undecided";
  for (double g : gap_ladder(in)) {
    sp = &in.integrals.segments(g).total;
    vm = decide_at_most(static_cast<double>(c.midpoints), fm_e, *sp);
    if (std::string_view(vm) != "undecided" || !sp->converged()) break;
  }
  ap = &in.integrals.area_until([&](const CertifiedIntegral& i) {
    return std::string_view(decide_at_most(static_cast<double>(c.circumcenters), ft_e, i)) != "undecided";
  });
  vt = decide_at_most(static_cast<double>(c.circumcenters), ft_e, *ap);
  const CertifiedIntegral& seg = *sp;
  const CertifiedIntegral& area = *ap;
  check.details["applicable"] = true;
  check.details["items"] = c.vertices;
  check.details["mu"] = *mu;
  check.details["midpoints"] = Json{{"count", c.midpoints},
                              {"factor", fm},
                              {"integral_lfs_inverse_along_segments", integral_json(seg)},
                              {"verdict", vm}};
  check.details["circumcenters"] = Json{{"count", c.circumcenters},
                                  {"factor", ft},
                                  {"integral_lfs_inverse_squared", integral_json(area)},
                                  {"verdict", vt}};
  CheckResult r = check.result();
  const double qm = seg.lower > 0 ? c.midpoints / (fm * seg.lower) : 0.0;
  const double qt = area.lower > 0 ? c.circumcenters / (ft * area.lower) : 0.0;
  r.worst = Json{{"midpoints_over_bound", qm}, {"circumcenters_over_bound", qt}};
  r.details = check.details;
  char buf[240];
  std::snprintf(buf, sizeof buf, "midpoints %zu / bound >= %.4g: %s (<= %.3g); circumcenters %zu / bound >= %.4g: %s "
                "(<= %.3g); mu = %.4g", c.midpoints, fm * seg.lower, vm, qm, c.circumcenters, ft * area.lower, vt, qt, *mu);
  finish(r, check, {vm, vt}, buf);
  return r;
}

}  // namespace drlab::verify
