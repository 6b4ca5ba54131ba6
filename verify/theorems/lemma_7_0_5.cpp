#include "verify/theorems/ch7_support.h"

namespace drlab::verify {

using namespace chapter7;  // verify/theorems/ch7_support.h

CheckResult lemma_7_0_5(const TheoremInput& in, Check& check) {
  CheckResult r = check.result();
  check.details["bound"] = "|ln(|e|/|f|)| <= h_alpha angle(ef), h_alpha = ln(2 cos alpha)/alpha";
  const double alpha = minimum_angle(in.mesh);  // > 0: the row's gate
  check.details["applicable"] = true;
  const MitchellMeasure m = lemma_7_0_5_measure(in.mesh, alpha);
  check.details["alpha_deg"] = constants::deg(alpha);
  check.details["h_alpha"] = constants::h_alpha(alpha);
  check.details["items"] = m.pairs;
  check.details["failures"] = m.fails;
  check.details["within_rounding"] = m.within_rounding;
  check.details["log_slack"] = kLogSlack;
  if (m.vertex != kNoIndex) {
    r.worst = Json{{"log_ratio_over_bound", m.worst_ratio},
                   {"length_ratio", m.length_ratio},
                   {"bound", std::exp(constants::h_alpha(alpha) * m.angle)},
                   {"angle_deg", constants::deg(m.angle)}};
    r.witness = Json{{"vertex", vertex_json(in.mesh, m.vertex)},
                     {"e_to", vertex_json(in.mesh, m.e_end)},
                     {"f_to", vertex_json(in.mesh, m.f_end)}};
  }
  if (m.fails > 0) {
    check.details["first_failure"] = Json{{"vertex", vertex_json(in.mesh, m.fail_vertex)},
                                    {"e_to", vertex_json(in.mesh, m.fail_e)},
                                    {"f_to", vertex_json(in.mesh, m.fail_f)}};
  }
  r.details = check.details;
  set_decided(r, m.fails, 0);
  char buf[220];
  std::snprintf(buf, sizeof buf,
                "%s; worst ln(|e|/|f|) / (h_alpha angle) = %.6g (bound 1) over %zu edge pairs, alpha = %.6g deg "
                "(%zu within rounding)",
                m.fails == 0 ? "holds" : "FAILS", m.worst_ratio, m.pairs, constants::deg(alpha), m.within_rounding);
  r.summary = buf;
  return r;
}

}  // namespace drlab::verify
