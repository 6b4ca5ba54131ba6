#include "verify/theorems/ch7_support.h"
#include "verify/theorems/exact_alpha.h"

namespace drlab::verify {

using namespace chapter7;  // verify/theorems/ch7_support.h

// Theorem 7.2.2, per half-edge (p, m) of every edge pq (both directions): int_p^m 1/lfs_T <= min{(18), (19)}
// at T's minimum angle alpha. Hypotheses: T a triangulation, maximal (Chapter VII's standing
// assumption, used by Lemma 7.2.1: every triangle at p is one of p's fan, and nothing lies
// outside the triangulated region).
CheckResult theorem_7_2_2(const TheoremInput& in, Check& check) {
  CheckResult r = check.result();
  Json& details = check.details;
  details["bound"] = "min{(18), (19)} (verify/hypotheses/constants.h whirl_bound_18/19)";
  details["applicable"] = true;
  const double alpha = minimum_angle(in.mesh);  // for the report; the decisions use B
  const BoundInterval B = enclose_whirl_bound(exact_minimum_angle(in.mesh));
  details["alpha_deg"] = constants::deg(alpha);
  details["bound_value"] = whirl_bound(alpha);
  details["bound_18"] = constants::h_alpha(alpha) > 0 ? Json(constants::whirl_bound_18(alpha)) : Json(nullptr);
  details["bound_19"] = constants::whirl_bound_19(alpha);
  details["bound_enclosure"] = {B.lo, B.hi};
  const LfsT lfs(in.mesh);
  std::size_t items = 0, fails = 0, undecided = 0, queries = 0;
  struct Worst {
    Index p = kNoIndex, q = kNoIndex;
    EdgeIntegral I;
  } worst;
  std::vector<Worst> halves;
  Json failed = Json::array();
  const Rational zero(0), half(1, 2);
  const auto decide = [&](double lo, double hi) { return hi <= B.lo || lo > B.hi; };
  // Bounded like every run: after Options::integral_seconds the remaining half-edges are left
  // unchecked and counted (`unchecked`; the summary says so): they are neither passes nor failures.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(in.options.integral_seconds));
  std::size_t unchecked = 0;
  // lfs_T at the vertices and midpoints, met by every half-edge at a vertex and by both halves
  // of an edge: evaluated once (the same exact values: only the work changes).
  LfsTKnotCache knots;
  for (const auto& [u, v] : lfs.edges()) {
    for (int dir = 0; dir < 2; ++dir) {
      const Index p = dir == 0 ? u : v, q = dir == 0 ? v : u;
      if (unchecked > 0 || ((items & 63) == 0 && std::chrono::steady_clock::now() >= deadline)) {
        ++unchecked;
        continue;
      }
      constexpr std::size_t kMaxCells = 1 << 12;  // per half-edge: its upper end is what is bounded
      const EdgeIntegral I = integrate_inverse_lfs_t(lfs, p, q, zero, half, decide, kMaxCells, &knots);
      ++items;
      queries += I.queries;
      const bool fail = I.lo > B.hi, holds = I.hi <= B.lo;
      if (fail || !holds) {
        fail ? ++fails : ++undecided;
        if (failed.size() < 10) {
          failed.push_back(Json{{"p", vertex_json(in.mesh, p)}, {"q", vertex_json(in.mesh, q)},
                                {"integral_lo", I.lo}, {"integral_hi", I.hi}, {"decided", fail}});
        }
      }
      halves.push_back({p, q, I});
    }
  }
  // The largest integral, for the report: refine the half-edge with the largest upper end to
  // 1e-3 relative until it stays the largest (at most 8 rounds). Then max I lies in
  // [lo of the chosen half-edge, max over half-edges of hi], both rigorous. Never changes a decision.
  std::vector<char> refined(halves.size(), 0);
  const auto by_hi = [](const Worst& a, const Worst& b) { return a.I.hi < b.I.hi; };
  for (int round = 0; round < 8 && !halves.empty(); ++round) {
    const std::size_t i = static_cast<std::size_t>(std::max_element(halves.begin(), halves.end(), by_hi) - halves.begin());
    if (refined[i]) break;
    const EdgeIntegral I = integrate_inverse_lfs_t(
        lfs, halves[i].p, halves[i].q, zero, half, [](double lo, double hi) { return hi - lo <= 1e-3 * lo; }, 1 << 14);
    halves[i].I.lo = std::max(halves[i].I.lo, I.lo);
    halves[i].I.hi = std::min(halves[i].I.hi, I.hi);
    refined[i] = 1;
  }
  if (!halves.empty()) {
    const double max_hi = std::max_element(halves.begin(), halves.end(), by_hi)->I.hi;
    std::size_t best = 0;
    for (std::size_t i = 0; i < halves.size(); ++i) {
      if (halves[i].I.lo > halves[best].I.lo) best = i;
    }
    worst = halves[best];
    worst.I.hi = max_hi;  // [largest lower end, largest upper end] encloses max I
    r.worst = Json{{"integral_lo", worst.I.lo}, {"integral_hi", worst.I.hi}, {"bound", whirl_bound(alpha)},
                   {"integral_over_bound", worst.I.hi / whirl_bound(alpha)}};
    r.witness = Json{{"p", vertex_json(in.mesh, worst.p)}, {"q", vertex_json(in.mesh, worst.q)}};
  }
  details.update({{"items", items}, {"failures", fails}, {"undecided", undecided}, {"unchecked_time_budget", unchecked},
                  {"lfs_queries", queries},
                  {"bound_arithmetic", "MPFR intervals (128 bits, directed rounding) at the exact minimum angle; no slack"}});
  if (!failed.empty()) details["failed"] = failed;
  r.details = details;
  // A half-edge left unchecked at the time budget is an integral not decided: with any such,
  // and no failure, the verdict is undecided, never holds (holds claims every half-edge).
  set_decided(r, fails, undecided + unchecked);
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "%s; worst int_p^m 1/lfs_T in [%.6g, %.6g] (bound %.6g at alpha = %.6g deg) over %zu half-edges%s",
                fails > 0 ? "FAILS" : (undecided + unchecked > 0 ? "UNDECIDED" : "holds"), worst.I.lo, worst.I.hi,
                whirl_bound(alpha), constants::deg(alpha), items,
                (std::string(undecided > 0 ? ", " + std::to_string(undecided) + " undecided" : "") +
                 (unchecked > 0 ? ", " + std::to_string(unchecked) + " left unchecked at the time budget" : ""))
                    .c_str());
  r.summary = buf;
  return r;
}

}  // namespace drlab::verify
