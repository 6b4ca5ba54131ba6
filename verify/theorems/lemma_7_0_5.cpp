#include "verify/theorems/ch7_support.h"

namespace drlab::verify {

using namespace chapter7;  // verify/theorems/ch7_support.h

CheckResult lemma_7_0_5(const TheoremInput& in, Check& check) {
  CheckResult r = check.result();
  check.details["bound"] = "|ln(|e|/|f|)| <= h_alpha angle(ef), h_alpha = ln(2 cos alpha)/alpha";
  const double alpha = minimum_angle(in.mesh);  // > 0: the row's gate; a reading
  check.details["applicable"] = true;
  const MitchellMeasure m = lemma_7_0_5_measure(in.mesh);  // at the exact minimum angle
  check.details["alpha_deg"] = constants::deg(alpha);
  check.details["alpha_rad_enclosure"] = {m.alpha_lo, m.alpha_hi};
  check.details["h_alpha"] = constants::h_alpha(alpha);
  check.details["decided"] =
      "exactly, per pair: the double evaluation only beyond its proven error bound (decided_by_double), else "
      "angle ef = k alpha shown exactly and |e|^2/|f|^2 <= (4 cos^2 alpha)^k in rationals "
      "(decided_equal_exactly), else MPFR intervals with directed rounding at 128 to 1024 bits "
      "(decided_by_mpfr); alpha is the exact minimum corner's arccos sqrt(cos^2), cos^2 rational";
  check.details["items"] = m.pairs;
  check.details["failures"] = m.fails;
  check.details["decided_by_double"] = m.decided_by_double;
  check.details["decided_equal_exactly"] = m.decided_equal_exactly;
  check.details["decided_by_mpfr"] = m.decided_by_mpfr;
  check.details["undecided"] = m.undecided;
  check.details["mpfr_max_precision_bits"] = m.max_precision;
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
  if (m.undecided > 0) {
    check.details["first_undecided"] = Json{{"vertex", vertex_json(in.mesh, m.undecided_vertex)},
                                            {"e_to", vertex_json(in.mesh, m.undecided_e)},
                                            {"f_to", vertex_json(in.mesh, m.undecided_f)}};
  }
  r.details = check.details;
  set_decided(r, m.fails, m.undecided);
  char buf[300];
  std::snprintf(buf, sizeof buf,
                "%s; worst ln(|e|/|f|) / (h_alpha angle) = %.6g (bound 1) over %zu edge pairs, alpha = %.6g deg "
                "(decided: %zu by double, %zu equal exactly, %zu by MPFR; %zu undecided)",
                m.fails > 0 ? "FAILS" : m.undecided > 0 ? "UNDECIDED" : "holds", m.worst_ratio, m.pairs,
                constants::deg(alpha), m.decided_by_double, m.decided_equal_exactly, m.decided_by_mpfr, m.undecided);
  r.summary = buf;
  return r;
}

}  // namespace drlab::verify
