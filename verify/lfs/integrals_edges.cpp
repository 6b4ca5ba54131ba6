#include "verify/lfs/integrals_edges.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "verify/lfs/lfs_t.h"
#include "verify/lfs/outward.h"

namespace drlab::verify {

EdgeLfsTIntegrals integrate_edges_lfs_t_inverse(const TriMesh& mesh, const IntegralOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  EdgeLfsTIntegrals out;
  const LfsT lfs(mesh);
  out.edges = lfs.edges().size();
  double lo = 0, hi = 0;
  std::size_t pieces = 0;
  // Per edge at most what is left of the piece budget, and never more than 1 << 16 (an edge
  // whose lfs_T is tiny somewhere along it needs one piece per halving of the distance).
  constexpr std::size_t kMaxPerEdge = std::size_t{1} << 16;
  for (const auto& [p, q] : lfs.edges()) {
    const bool late = options.deadline && std::chrono::steady_clock::now() >= *options.deadline;
    if (late || pieces >= options.max_pieces) {
      out.total.status = late ? "time-budget" : "cell-budget";
      ++out.edges_unfinished;
      hi = outward::kInf;
      continue;
    }
    const std::size_t cap = std::min(kMaxPerEdge, options.max_pieces - pieces);
    const EdgeIntegral e = integrate_inverse_lfs_t(
        lfs, p, q, Rational(0), Rational(1),
        [&](double l, double h) { return std::isfinite(h) && h - l <= options.gap * l; }, cap);
    pieces += e.cells;
    out.total.lfs_queries += e.queries;
    lo = outward::down(lo + e.lo);
    hi = std::isfinite(e.hi) && std::isfinite(hi) ? outward::up(hi + e.hi) : outward::kInf;
    if (!(std::isfinite(e.hi) && e.hi - e.lo <= options.gap * e.lo) && out.total.status == "converged") {
      out.total.status = "cell-budget";  // this edge's interval is wider than the gap
    }
    if (out.widest_p == kNoIndex || e.hi > out.widest_upper) {
      out.widest_p = p;
      out.widest_q = q;
      out.widest_lower = e.lo;
      out.widest_upper = e.hi;
    }
  }
  out.total.lower = std::max(0.0, lo);
  out.total.upper = hi;
  out.total.cells = pieces;
  out.total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace drlab::verify
