#include <stdexcept>

#include "verify/theorems/ch7_support.h"

namespace drlab::verify {

using namespace chapter7;  // verify/theorems/ch7_support.h

// The cells one spoke's certified integral may refine into (its lower end is what is bounded).
constexpr std::size_t kMaxCells732 = 1 << 15;

// Theorem 7.3.2, the lower bound: on the spiral mesh on n (Figure 31, alpha = pi/n) the spokes
// (p, q_i), i <= n/2, carry int 1/lfs_T of order (1/alpha) ln(1/alpha), so Theorem 7.2.2's
// upper bound is tight up to a constant; both the theorem's bound and the proof's (23) are
// checked per spoke, each on a certified enclosure of the integral. The spiral's points are
// transcendental, so on any mesh drlab can read this is a measurement (`measured`), never a
// verdict: see the end of the function.
CheckResult theorem_7_3_2(const TheoremInput& in, Check& check) {
  CheckResult r = check.result();
  Json& details = check.details;
  details["bound"] = "max{(1 - eps_n) ln 2 (1/alpha) ln(1/alpha), (h_alpha - 5) ln(1/alpha)}; eps_n = "
                     "max{10 pi/(n ln 2), -2 log2 cos(pi/n)}, the smallest eps with N(eps) <= n";
  const Spiral s = recognise_spiral(in.mesh);  // the spiral mesh on n >= 10: the row's gate
  details["applicable"] = true;
  const SpiralBounds sb = spiral_lower_bounds(s.n);
  const double alpha = sb.alpha, h = sb.h_alpha, eps_n = sb.eps_n, scale = sb.scale;
  const double b_thm = sb.theorem, b_23 = sb.proof_23;
  // Both bounds enclosed with MPFR intervals at alpha = pi/n (ch7_bounds.cpp); the doubles above
  // are for the report.
  const SpiralBoundEnclosures enclosed = enclose_spiral_lower_bounds(s.n);
  const BoundInterval Bt = enclosed.theorem, B23 = enclosed.proof_23;
  const double need_hi = std::max(Bt.hi, B23.hi), need_lo = std::max(Bt.lo, B23.lo);
  details["n"] = s.n;
  details["alpha_deg"] = constants::deg(alpha);
  details["h_alpha"] = h;
  details["eps_n"] = eps_n;
  details["bound_theorem"] = b_thm;
  details["bound_23"] = b_23;
  details["ln2_over_alpha_ln_inv_alpha"] = scale;
  const LfsT lfs(in.mesh);
  const Rational zero(0), one(1);
  std::size_t items = 0, fails_thm = 0, fails_23 = 0, undecided = 0, queries = 0;
  Json spokes = Json::array();
  double min_lo = kInf, min_hi = kInf;
  std::size_t min_i = 0;
  // Stop as soon as the claim is decided; the smallest spoke is refined afterwards for the report.
  const auto stop = [&](double lo, double hi) { return lo >= need_hi || hi < need_lo; };
  for (std::size_t i = 0; i <= s.n / 2; ++i) {
    const EdgeIntegral I = integrate_inverse_lfs_t(lfs, s.p, s.q[i], zero, one, stop, kMaxCells732);
    ++items;
    queries += I.queries;
    const bool thm_fail = I.hi < Bt.lo, thm_holds = I.lo >= Bt.hi;
    const bool f23 = I.hi < B23.lo, h23 = I.lo >= B23.hi;
    fails_thm += thm_fail;
    fails_23 += f23;
    undecided += (!thm_fail && !thm_holds) || (!f23 && !h23);
    spokes.push_back(Json{{"i", i}, {"lo", I.lo}, {"hi", I.hi}, {"cells", I.cells}});
    if (I.lo < min_lo || (I.lo == min_lo && I.hi < min_hi)) {  // the worst: smallest lower end
      min_hi = I.hi;
      min_lo = I.lo;
      min_i = i;
    }
  }
  // The smallest integral, for the report: refine the spoke with the smallest lower end to 3%
  // until that spoke stays the smallest. Then min_i I_i lies in
  // [min over spokes of lo, hi of the chosen spoke], both rigorous. Never changes a decision.
  std::vector<double> lo_of(items), hi_of(items);
  std::vector<char> refined(items, 0);
  for (std::size_t i = 0; i < items; ++i) {
    lo_of[i] = spokes[i]["lo"].get<double>();
    hi_of[i] = spokes[i]["hi"].get<double>();
  }
  for (std::size_t round = 0; round < items; ++round) {
    const std::size_t i = static_cast<std::size_t>(std::min_element(lo_of.begin(), lo_of.end()) - lo_of.begin());
    if (refined[i]) break;
    const EdgeIntegral I = integrate_inverse_lfs_t(
        lfs, s.p, s.q[i], zero, one, [](double lo, double hi) { return hi - lo <= 0.03 * lo; }, kMaxCells732);
    queries += I.queries;
    lo_of[i] = std::max(lo_of[i], I.lo);
    hi_of[i] = std::min(hi_of[i], I.hi);
    refined[i] = 1;
  }
  min_i = static_cast<std::size_t>(std::min_element(hi_of.begin(), hi_of.end()) - hi_of.begin());
  for (std::size_t i = 0; i < items; ++i) {
    if (refined[i] && hi_of[i] <= hi_of[min_i]) min_i = i;
  }
  min_lo = *std::min_element(lo_of.begin(), lo_of.end());
  min_hi = hi_of[min_i];
  details.update({{"items", items}, {"failures_theorem", fails_thm}, {"failures_23", fails_23}, {"undecided", undecided},
                  {"lfs_queries", queries},
                  {"bound_theorem_enclosure", {Bt.lo, Bt.hi}}, {"bound_23_enclosure", {B23.lo, B23.hi}},
                  {"bound_arithmetic", "MPFR intervals (128 bits, directed rounding); no slack"}, {"spokes", spokes}});
  r.worst = Json{{"spoke", min_i}, {"integral_lo", min_lo}, {"integral_hi", min_hi}, {"bound_theorem", b_thm},
                 {"bound_23", b_23}, {"integral_over_ln2_inv_alpha_ln_inv_alpha", min_lo / scale}};
  r.witness = Json{{"p", vertex_json(in.mesh, s.p)}, {"q_i", vertex_json(in.mesh, s.q[min_i])}, {"i", min_i}};
  r.details = details;
  char buf[260];
  std::snprintf(buf, sizeof buf,
                "n = %zu, smallest int_p^q_i 1/lfs_T in [%.6g, %.6g] (i = %zu) vs bounds %.6g (theorem, eps_n = "
                "%.3g) and %.6g ((23)); ratio to ln2 (1/a) ln(1/a) >= %.4g",
                s.n, min_lo, min_hi, min_i, b_thm, eps_n, b_23, min_lo / scale);
  // A mesh with double coordinates is the spiral mesh rounded, never the spiral mesh itself
  // (registry.cpp, ch7_spiral_points: decided exactly, by Niven's theorem): the integrals are
  // certified and compared with the bounds exactly, but they are this mesh's, so the comparison
  // is a measurement, not a verdict on the theorem. The counts of spokes below the bounds
  // (failures_theorem, failures_23) and not decided stay in the details.
  if (!check.measured_only) throw std::logic_error("theorem-7.3.2 decided without its hypothesis on the spiral's points");
  set_measured(r, *check.measured_only);
  r.summary = std::string("measured, no verdict (the vertices are the spiral's points rounded); ") +
              ((fails_thm + fails_23) > 0 ? "some spoke below a bound; "
                                          : (undecided > 0 ? "some spoke not decided; " : "every spoke at or above both bounds; ")) +
              buf;
  return r;
}

}  // namespace drlab::verify
