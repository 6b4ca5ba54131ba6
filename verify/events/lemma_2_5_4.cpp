#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "verify/events/support.h"
#include "verify/hypotheses/constants.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/augmentation.h"

namespace drlab::verify::per_event {

namespace K = constants;

// ---- Lemma 2.5.4 ---------------------------------------------------------------------------

CheckResult lemma_2_5_4(const EventCheckInput& in, Check& check) {
  const nlohmann::json& a = in.assumptions.get();
  if (a.at("theta_star_deg").is_null()) return not_applicable(check, "an input angle (theta*)");
  const double theta = K::rad(a.at("theta_star_deg").get<double>());
  const int degree = a.at("max_degree").at("degree").get<int>();
  const double kappa = K::rad(*in.options.kappa_deg);
  check.details["kappa_deg"] = *in.options.kappa_deg;
  check.details["theta_star_deg"] = K::deg(theta);
  // ρ, β from each route whose hypothesis holds at this κ; both claims must hold, so the
  // check uses the smaller constant of each case. Each constant is also enclosed
  // (verify/hypotheses/constants_enclosed.h): the events are decided against the enclosures,
  // and whether κ < arcsin(1/(2ρ√2)) (C₂'s denominator positive) is decided on its enclosure.
  namespace E = K::enclosed;
  const outward::Interval theta_e = E::theta_star_from_degrees(a.at("theta_star_deg").get<double>());
  const outward::Interval kappa_e = E::from_degrees(*in.options.kappa_deg);
  std::optional<double> c_provoked, c_other, c_circ;
  std::optional<outward::Interval> e_provoked, e_other, e_circ;
  bool limit_undecided = false;  // a route whose hypothesis holds, with κ within rounding of its limit
  Json routes = Json::array();
  const auto route = [&](const char* theorem, const char* assumption, double rho, double beta, outward::Interval rho_e,
                         outward::Interval beta_e) {
    const bool holds = assumption_holds(a, assumption);
    const std::optional<double> c1 = K::c1_generic(beta, rho, kappa), c2 = K::c2_generic(beta, rho, kappa);
    const outward::Interval den = E::c2_denominator(rho_e, kappa_e);
    const bool below_limit = den.lo > 0, above_limit = den.hi <= 0;
    Json j{{"theorem", theorem}, {"assumption", assumption}, {"assumption_holds", holds}, {"rho", rho}, {"beta", beta}};
    j["kappa_max_deg"] = std::isfinite(K::kappa_max_generic(rho)) ? Json(K::deg(K::kappa_max_generic(rho))) : Json(nullptr);
    j["C1"] = c1 ? Json(*c1) : Json(nullptr);
    j["C2"] = c2 ? Json(*c2) : Json(nullptr);
    if (!below_limit && !above_limit) j["kappa_below_limit"] = "undecided (within the enclosures' rounding)";
    routes.push_back(j);
    if (!holds) return;
    if (!below_limit) {
      limit_undecided = limit_undecided || !above_limit;
      return;
    }
    const outward::Interval c1e = E::c1_generic(beta_e, rho_e, kappa_e), c2e = E::c2_generic(beta_e, rho_e, kappa_e);
    const double c1v = c1 ? *c1 : mid(c1e), c2v = c2 ? *c2 : mid(c2e);
    const auto take = [](std::optional<double>& c, double v) { c = c ? std::min(*c, v) : v; };
    const auto take_e = [](std::optional<outward::Interval>& c, outward::Interval v) { c = c ? E::min(*c, v) : v; };
    take(c_provoked, beta + c1v);
    take_e(e_provoked, beta_e + c1e);
    take(c_other, 1 + std::sqrt(2.0) * c2v);
    take_e(e_other, outward::point(1) + outward::sqrt(outward::point(2)) * c2e);
    take(c_circ, c2v);
    take_e(e_circ, c2e);
  };
  const int d = std::max(1, degree);
  const double rho_c = K::rho_cosines(theta, d);
  const outward::Interval rho_ce = E::rho_cosines(theta_e, d);
  route("Theorem 3.2.7", "Assumption 3.2.1", rho_c, 3 + 2 * rho_c, rho_ce, outward::point(3) + outward::point(2) * rho_ce);
  route("Theorem 3.3.8", "Assumption 3.3.3", K::rho_lengths(theta), K::beta_lengths(theta), E::rho_lengths(theta_e),
        E::beta_lengths(theta_e));
  check.details["routes"] = routes;
  if (!c_provoked && limit_undecided) {
    return undecided_hypothesis(check, "kappa < arcsin(1/(2 rho sqrt 2)) (the Encroachment Sequence Bound Hypothesis)");
  }
  if (!c_provoked) {
    return not_applicable(check,
                          "Assumption 3.2.1 or 3.3.3 with kappa < arcsin(1/(2 rho sqrt 2)) (the Encroachment Sequence "
                          "Bound Hypothesis through Theorem 3.2.7 or 3.3.8)");
  }
  std::vector<Case> cases(3);
  cases[0] = {"midpoint, q a midpoint on an adjoining input segment that encroached its subsegment",
              "lfs(p) <= (beta + C1) |p - q|", *c_provoked, *e_provoked};
  cases[1] = {"midpoint, q not such a midpoint", "lfs(p) <= (1 + sqrt2 C2) |p - q|", *c_other, *e_other};
  cases[2] = {"circumcenter (committed, or rejected because it encroaches)", "lfs(p) <= C2 |p - q|", *c_circ, *e_circ};
  Part radius{"nearest_within_radius", "for a midpoint of a subsegment of radius r, |p - q| <= r (the lemma's second "
                                       "inequality)"};
  const EventReplay& r = in.replay;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    const ReplayedEvent& x = r.events[i];
    const bool midpoint = e.kind == LoggedKind::Midpoint;
    if ((!midpoint && !is_circumcenter_attempt(e)) || x.nearest == kNoIndex) continue;
    Case& c = !midpoint ? cases[2]
              : provokes_as_adjoining_midpoint(in.input, r, x.nearest, e.input_segment, e.sub_a, e.sub_b) ? cases[0]
                                                                                                         : cases[1];
    const outward::Interval lfs = lfs_of(in, e.p);
    const Index q = x.nearest;
    c.observe(
        e, lfs, sqrt_of(x.nearest_d2), RhsSpec{e.p, r.points[q]}, in.lfs,
        [&] {
          Json w = event_witness(e, lfs);
          w["q"] = point_json(r, q);
          w["distance"] = sqrt_of(x.nearest_d2).lo;
          return w;
        });
    if (midpoint) {
      Rational d2, l2;
      exact::squared_distance(e.p, r.points[q], d2);
      exact::squared_distance(r.points[e.sub_a], r.points[e.sub_b], l2);
      if (4 * d2 > l2) radius.add([&] { return event_witness(e, lfs); });
    }
  }
  // A route whose hypothesis is within rounding of its limit: its claim is not decided, so
  // the check holds for no event (it can still FAIL on the decided routes).
  return finish(check, cases, {&radius}, limit_undecided);
}

}  // namespace drlab::verify::per_event
