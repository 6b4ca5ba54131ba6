// What every engine takes and returns. An engine (one row of engine/engines/registry.h,
// named with `drlab mesh --engine NAME`) takes a validated PSLG and options and returns the
// mesh, a status and a JSON report; the CLI writes the files.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/pslg.h"
#include "engine/core/status.h"
#include "engine/engines/augment.h"
#include "engine/engines/domain.h"
#include "engine/kernel/predicates.h"

namespace drlab::engines {

// The engines; each one's name, and everything else about it, is its row in the registry
// (engine/engines/registry.h), which is this enum's string table.
enum class EngineId { Cdt, Ruppert, RuppertShells, RuppertOffCenter, Adaptive, AdaptiveShells, Miller, Chew, Cgal };

struct EngineOptions {
  EngineId engine = EngineId::Cdt;
  // Write every triangle of the convex hull, not only the domain's.
  bool whole_hull = false;
  // Which region is meshed: Triangle's regions (default) or the thesis's Ω, the convex hull,
  // optionally inside a bounding rectangle (engine/engines/domain.h). run_engine meshes
  // meshed_pslg(input, domain) and reports the choice as report["domain"].
  DomainSpec domain;
  // Refinement engines.
  double min_angle_deg = 20.7;    // κ (κ̂ for the adaptive engines)
  double max_area = 0;            // 0: no area bound
  double max_edge = 0;            // 0: no edge-length bound
  double h = 0;                   // chew: the uniform size (0: derived from the input)
  // The bad-triangle queue (refine/refiner.h BadOrder): fifo (the default) | shortest-edge
  // (Triangle 1.6's buckets of the shortest edge: 5 % fewer points than fifo on coastlines; not
  // the default yet, docs/engines.md) | lifo | worst-first. The thesis leaves the order free (§2.3).
  std::string order = "fifo";
  bool split_one_encroached = false;  // split only one segment a rejected circumcenter encroaches
  // The bad-triangle queue drops its stale entries, when it would grow, from this many on
  // (refine/refiner.h Refiner::live; RefineOptions::queue_compaction_from). No output depends
  // on it: tests run with 0 (at every chance) and SIZE_MAX (never) and compare.
  std::size_t queue_compaction_from = 4096;
  // miller (§6.2): where (CONFORMALITY') splits. "shells" (the default): §6.1's off-center
  // shell splits, which integrate the augmenting that §6.2.1's Assumption 5.4.1 asks for;
  // "midpoint": at midpoints, as the operation is stated, for inputs that already conform to
  // Assumption 5.4.1 (§6.2.1's preprocessor route) -- the runs Theorem 6.2.3 is about.
  std::string miller_split = "shells";
  // The shell splits' unit U (ruppert-shells, adaptive-shells, miller with shells): a subsegment
  // with one input endpoint is split at the distance U 2^k from it closest to its midpoint. 1 is
  // section 4.1's absolute powers of two (Triangle's); another U is an explicit option
  // (drlab mesh --shell-unit), never a default: with U the common length unit of an input whose
  // segments all have lengths U 2^j (generators' pythagorean-fans: U = M 2^-s, its sidecar's
  // shell_unit), every shell point is exact and the imaginary input keeps Assumption 5.4.1
  // (docs/exact-inputs.md). Any positive finite U; the proofs' constants do not depend on it.
  double shell_unit = 1;
  std::uint64_t max_steiner = 1000000;
  double time_limit_s = 60;
  // The cgal peer's memory limit: its child process may grow its address space by this
  // much beyond what it inherited (setrlimit RLIMIT_AS).
  std::uint64_t peer_memory_bytes = 8ULL << 30;
  std::uint64_t seed = 0;         // recorded; the engines are deterministic without it
  Augmenter augment = Augmenter::None;  // Chapter IV preprocessing (engine/engines/augment.h)
  // bra / bra-all: the augmenting pieces' unit U (|x - p| the largest U 2^k <= 0.4 |x - y|);
  // 1, absolute powers of two, unless drlab mesh --augment-unit says so (augment.h).
  double augment_unit = 1;
  // What "encroaches" means for the refinement engines: the open diametral disc (the
  // thesis's, §2.3) or the closed one (Triangle's, CGAL's). See kernel/predicates.h.
  kernel::DiametralDisc disc = kernel::DiametralDisc::Open;
  std::ostream* events = nullptr; // when set, the event log is written here (JSON lines)
  std::ostream* progress = nullptr;  // when set, a progress line every progress_interval_s of refinement
  double progress_interval_s = 1.0;
  // check_domain's triangulation of exactly the PSLG given to run_engine (DomainCheck::cdt),
  // or null. The refinement engines and cdt (without whole_hull) move it in instead of
  // building the same triangulation again: the same insertions in the same order made it, so
  // the run is the one they would have made (tests/engines/test_refinement.cpp checks the
  // outputs are byte-identical). It is consumed: run it once.
  std::shared_ptr<mesh::Triangulation> prebuilt_cdt;
};

struct EngineRun {
  TriMesh mesh;
  // ok, or for bounded refinement runs budget-exhausted / precision-floor, or for the cgal
  // peer peer-failed (engine/core/status.h).
  RunStatus status = RunStatus::Ok;
  nlohmann::json report = nlohmann::json::object();  // counts, timings, diagnostics
  // Per mesh vertex, the kind of operation that committed it (state::kVertexKindNames) for the
  // refinement engines; empty for the others (drlab mesh --vtu then writes input / steiner).
  std::vector<std::string_view> vertex_kinds;  // views of state::kVertexKindNames' static names
};

// Runs the registry's engine options.engine.
EngineRun run_engine(const Pslg& input, const EngineOptions& options);

}  // namespace drlab::engines
