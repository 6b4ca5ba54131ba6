// Theorem checks on a finished mesh (issue #11, "Output theorems"): each claim of the thesis
// about an output, checked exactly against the input and the mesh, after the basic checks
// of verify.h (which decide the hypotheses most theorems share: a conforming Delaunay mesh,
// empty diametral circles). `drlab verify --theorems NAME[,NAME...]` or `--theorems output`
// (every check of this table) runs them; each becomes one more CheckResult of the report.
//
// A theorem check reports, in its details: `theorem` (where the thesis states it),
// `applicable` and, when not, `hypothesis_not_met` (the hypothesis that fails, so the claim
// says nothing: the check then passes, vacuously, and says so); `items` checked; `worst`
// beside `bound` with a `witness`. It fails only when its hypotheses hold and the claim does
// not: drlab verify then exits 1. Per-event checks along a run (issue #12) will reuse the
// same table shape and the same prepared values (verify/lfs/lfs.h's index).
#pragma once

#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/hypotheses/assumptions.h"
#include "verify/lfs/integrals.h"
#include "verify/lfs/lfs.h"
#include "verify/registry.h"
#include "verify/verify.h"

namespace drlab::verify {

// What every theorem check reads: the input, the mesh, the basic checks' results (for the
// hypotheses) and the exact lfs / d1 of the input, computed once.
struct TheoremInput {
  const Pslg& input;
  const TriMesh& mesh;
  const Report& basic;   // complex, delaunay, conformality, angles, holes
  const Options& options;
  const LfsIndex& lfs;
  // Per mesh vertex: the input segment whose chain (conformality check) it lies inside, or
  // kNoIndex. Such a vertex is on that segment for lfs and d1 (LfsIndex::query's `on`).
  const std::vector<Index>& on_segment;
  // The certified lfs integrals of the input (Corollaries 2.5.7 and 5.6.1, Mitchell's
  // Theorem 11), computed on first use at Options::integral_gap.
  IntegralCache& integrals;
  // Shared classification of the input's assumptions; null: each check classifies itself.
  const InputAssumptions* assumptions = nullptr;
};

// A row of verify/registry.h (its output theorems); kept as a name for the table's readers.
using TheoremCheck = CheckRow;

// Every theorem check, in the order `--theorems output` runs them (verify/registry.cpp's rows).
const std::vector<const CheckRow*>& theorem_checks();

// Runs `checks` on `in` and returns their results in the order given, each with its seconds.
// With `threads` >= 2 the checks that read the integrals run in one thread, in the given
// order, and the others in a second thread: every check reads only `in` (the LfsIndex is
// safe to query from several threads) and the integrals see the same sequence of requests as
// with one thread, so the results are the same (tests/verify/test_theorems.cpp); only the
// wall clock differs. 0 means std::thread::hardware_concurrency().
std::vector<std::pair<CheckResult, double>> run_theorem_checks(const std::vector<const TheoremCheck*>& checks,
                                                               const TheoremInput& in, unsigned threads);

// The named checks ("output" expands to all); throws std::invalid_argument naming an
// unknown one and the known names.
std::vector<const TheoremCheck*> select_theorems(const std::vector<std::string>& names);

// Lemma 2.5.6's measurement, without its hypotheses: for every point p of `points`, the
// nearest other point q and the exact ratio |p - q|^2 / (2 d1(p)^2) (the lemma claims <= 1;
// d1 relative to the input of `lfs`). Points with no d1 are skipped. For the check above and
// for tests that show the measurement fails on a configuration that breaks the claim.
struct NearestNeighbourRatio {
  std::size_t items = 0;
  Rational worst = -1;          // the largest ratio (-1: no item)
  Index worst_point = kNoIndex, worst_neighbour = kNoIndex;
  std::size_t above_bound = 0;  // points with ratio > 1
};
NearestNeighbourRatio lemma_2_5_6_ratios(const std::vector<Point2>& points, const LfsIndex& lfs,
                                         const std::vector<Index>& on_segment = {});

}  // namespace drlab::verify
