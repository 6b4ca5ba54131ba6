// Certified integrals of the local feature size (issue #11, "Certified integrals"): the
// measures the thesis's cardinality bounds are stated in,
//
//   ∫_Ω lfs⁻² dx       Ruppert's measure; Corollary 2.5.7 (1), Corollary 5.6.1 (8), and the
//                      right side of Mitchell's Theorem 11 as the proof of 2.5.7 quotes it;
//   ∫_S lfs⁻¹ ds       per input segment and in total, Corollary 5.6.1 (7);
//
// each as an interval [lower, upper] that contains the true value, whatever the input.
//
// How. lfs is 1-Lipschitz (|lfs(x) - lfs(y)| <= |x - y|, from Definition 2.5.1), so on a cell
// about a point c, lfs(x) ∈ [lfs(c) - |x - c|, lfs(c) + |x - c|]; lfs(c) is exact
// (verify/lfs/lfs.h). The integrand's enclosure over the cell follows. Cells are refined where
// the gap (upper - lower) is largest until the total gap is at most `gap` times the lower
// bound, or a budget ends the run (the interval is then still certified, only wider, and
// the result says which budget).
//  * Area: a quadtree over the input's bounding box. A cell that no boundary segment of Ω
//    meets (exact segment-box test) lies wholly inside or wholly outside Ω (exact crossing
//    parity of its center); a cell that one meets is "mixed" and counts [0, its upper bound]
//    until it is refined, so holes and the exterior are excluded exactly, never sampled.
//    Inside a cell the bound is summed over a 4x4 grid of pieces, each with its own
//    farthest distance from c (no extra lfs query): about 1.5x the resolution of one
//    half-diagonal for the same number of queries.
//  * Segments: each input segment is bisected in its parameter; on a piece of half-length w
//    about the exact point x_e, lfs(x_e) is within δ = |x_r - x_e| of lfs(x_r), x_r the
//    double nearest x_e, and ∫ over the piece of 1/(l ± u) du is 2 ln((l + w)/l) or
//    2 ln(l/(l - w)) exactly in closed form.
// lfs at a cell's center is LfsIndex::enclose_lfs's rigorous enclosure (1e-15 wide, from
// outward-rounded doubles; the exact rational query costs 10x more and buys nothing at a
// 1e-2 gap). Arithmetic on the bounds rounds outward (verify/lfs/outward.h); log1p is libm's
// (glibc documents 1-2 ulps) widened by three ulps each way. Exact predicates decide the
// classification of cells; δ² is an exact rational.
//
// The same machinery will bound ∫_E lfs_T⁻¹ along mesh edges (Chapter VII) once lfs_T is
// exact: integrate_lipschitz_1d below takes any 1-Lipschitz function with exact squares.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/exact.h"
#include "verify/lfs/lfs.h"

namespace drlab::verify {

struct IntegralOptions {
  double gap = 0.01;                      // stop when upper - lower <= gap * lower
  std::size_t max_cells = 4'000'000;      // area cells (segment pieces count separately)
  std::size_t max_pieces = 2'000'000;     // segment pieces, over all segments
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

// How a certified integral ended: `converged` (the gap was reached), `decided` (the check
// that asked had its verdict: AreaIntegral::refine), or a budget (`cell-budget`,
// `time-budget`), or `precision` (a cell can no longer be halved in doubles).
struct CertifiedIntegral {
  double lower = 0, upper = 0;  // lower <= the integral <= upper, rigorously
  std::size_t cells = 0;        // leaves (area) or pieces (segments) at the end
  std::size_t lfs_queries = 0;
  double seconds = 0;
  std::string status = "converged";
  [[nodiscard]] double relative_gap() const { return lower > 0 ? (upper - lower) / lower : (upper > 0 ? 1e300 : 0); }
  [[nodiscard]] bool converged() const { return status == "converged"; }
};

// ∫_Ω lfs⁻² dx over the input's domain (verify/mesh/input_domain.h: Triangle's -p semantics).
// `input` is the PSLG whose lfs and whose domain are meant (for a run meshed with --domain
// hull or --box, the run's domain.poly).
CertifiedIntegral integrate_area_lfs_inverse_squared(const Pslg& input, const LfsIndex& lfs,
                                                     const IntegralOptions& options = {});

struct SegmentIntegrals {
  CertifiedIntegral total;               // sum over the segments (gap reached on each one)
  std::vector<CertifiedIntegral> per_segment;
  // Segments the deadline came before: each [0, inf] with status time-budget (a segment the
  // deadline interrupts keeps the interval it had, certified, with that status).
  std::size_t not_reached = 0;
};
// ∫_s lfs⁻¹ ds for every input segment s, within options.deadline as the area integral is: at
// the deadline the segment being integrated stops, the rest are not reached, and the total's
// status is time-budget.
SegmentIntegrals integrate_segments_lfs_inverse(const Pslg& input, const LfsIndex& lfs,
                                                const IntegralOptions& options = {});

// ∫ over the segment [a, b] of 1/f, f 1-Lipschitz and positive on it, given at double points
// by a rigorous enclosure [lo, hi] of f(x). The building block of the segment integrals
// (f = lfs) and of the mesh-edge integrals of Chapter VII (f = lfs_T).
using Enclosure = std::function<std::pair<double, double>(const Point2&)>;
CertifiedIntegral integrate_lipschitz_1d(const Point2& a, const Point2& b, const Enclosure& f,
                                         const IntegralOptions& options, std::size_t* pieces_budget = nullptr);

// The area integral refined on demand. A check asks for the interval at a gap, or until its
// verdict is decided (`decided` returns true on an interval that settles it: the thesis's
// bounds are so loose that an interval 10x wide usually does, at a fraction of the cells of
// a tight one); each request continues from the cells the last one left, so the checks that
// share the integral pay for the finest of their needs once, not for each.
class AreaIntegral {
 public:
  using Decided = std::function<bool(const CertifiedIntegral&)>;
  AreaIntegral(const Pslg& input, const LfsIndex& lfs, IntegralOptions options);
  ~AreaIntegral();
  AreaIntegral(const AreaIntegral&) = delete;
  AreaIntegral& operator=(const AreaIntegral&) = delete;
  // Refines until the relative gap is at most `gap` or `decided` holds (checked at each
  // recount of the certified sum, every 1.5 % of growth) or a budget of the options ends it.
  const CertifiedIntegral& refine(double gap, const Decided& decided = {});

 private:
  struct State;
  std::unique_ptr<State> state_;
  CertifiedIntegral result_;
};

// The integrals of one input, computed only when a check asks and shared by the checks of
// verify/theorems/theorems_counts.cpp (the area integral is the costly one).
class IntegralCache {
 public:
  IntegralCache(const Pslg& input, const LfsIndex& lfs, IntegralOptions options)
      : input_(input), lfs_(lfs), options_(options) {}
  // Refined until `decided` holds, or to the options' gap; with `to_gap`, to the gap always.
  const CertifiedIntegral& area_until(const AreaIntegral::Decided& decided) {
    if (!area_) area_ = std::make_unique<AreaIntegral>(input_, lfs_, options_);
    return to_gap_ ? area_->refine(options_.gap) : area_->refine(options_.gap, decided);
  }
  void set_to_gap(bool to_gap) { to_gap_ = to_gap; }
  // At the options' gap, or at a coarser `gap` when a check can decide with less. A result
  // at a gap at least as tight is reused.
  const SegmentIntegrals& segments(std::optional<double> gap = std::nullopt) {
    const double g = gap.value_or(options_.gap);
    if (!segments_ || segments_gap_ > g) {
      IntegralOptions o = options_;
      o.gap = g;
      segments_ = integrate_segments_lfs_inverse(input_, lfs_, o);
      segments_gap_ = g;
    }
    return *segments_;
  }
  [[nodiscard]] const IntegralOptions& options() const { return options_; }

 private:
  const Pslg& input_;
  const LfsIndex& lfs_;
  IntegralOptions options_;
  std::unique_ptr<AreaIntegral> area_;
  bool to_gap_ = false;
  std::optional<SegmentIntegrals> segments_;
  double segments_gap_ = 0;
};

// An enclosure of sqrt(r) for an exact r >= 0 (for an f given by exact squares).
std::pair<double, double> sqrt_enclosure(const Rational& r);

}  // namespace drlab::verify
