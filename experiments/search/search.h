// drlab search CONFIG --out DIR (issue 23): hunt for the worst case of a theorem. A configuration
// (drlab.search-config/1, docs/search.md) names an objective -- a check's worst ratio, or a value
// of its report, or a run metric -- maximised or minimised, a space -- a generator family's
// numeric parameters, the free coordinates of a seed input's vertices, mesh options, each within
// bounds and optionally on a grid of integer steps -- and an optimiser plan (plan.h).
//
// Every evaluation is an ordinary suite case (experiments/suite/suite.h: run_cases): the input
// generated (drlab generate) or written (DIR/inputs/HASH.poly), meshed, verified, each step a
// bounded and isolated child process, --jobs at once; its directory DIR/cases/ID/ is named by the
// hash of the case, which for a written input is the hash of its bytes, so an input met twice
// runs once. The hypotheses of the objective's check are decided by the verifier, exactly, at
// every evaluation: an evaluation whose run did not end ok, or whose check is n/a, measured or
// undecided, is infeasible -- recorded in the trace, never a sample of the objective.
//
// Outputs: DIR/trace.jsonl (one line per evaluation, in the plan's batch order: deterministic for
// a seed whatever --jobs), DIR/best.poly and DIR/best.json (the best feasible evaluation's input
// and its case), DIR/summary.json (drlab.search-summary/1 with the context block). An interrupted
// search resumes: the same command re-reads trace.jsonl (and the finished cases), replays the
// plan, and runs only what is missing.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "engine/core/pslg.h"
#include "experiments/search/plan.h"
#include "experiments/suite/suite.h"

namespace drlab::search {

inline constexpr const char* kConfigSchema = "drlab.search-config/1";
inline constexpr const char* kTraceSchema = "drlab.search-trace/1";
inline constexpr const char* kSummarySchema = "drlab.search-summary/1";

// One coordinate of the search space.
struct Coordinate {
  enum class Kind { Param, Option, VertexX, VertexY };
  Kind kind = Kind::Param;
  std::string name;        // the parameter's or option's name
  std::size_t vertex = 0;  // VertexX / VertexY: the seed input's vertex (0-based)
  double low = 0, high = 1;
  double step = 0;         // > 0: the values low + k step (k an integer) only
  std::string label() const;  // params.NAME, options.NAME, vertices.I.x, vertices.I.y
  // The value of x on this coordinate's grid (the nearest grid point in [low, high]).
  double snap(double x) const;
  bool integral() const;   // low and step integers: the value is written as an integer
};

// What is optimised. A check's value: the number at `pointer` in the check's entry of verify.json
// (default /worst/ratio; /details/gamma/gamma_lower is Theorem 4.2.2's certified gamma); the
// evaluation is feasible when the run ended ok and the check's verdict is holds or FAILS. A run
// metric: min-angle, max-angle (the mesh's extremes, run.json), steiner-points, or a threshold:
// terminates-up-to (the largest value of `coordinate` at which the engine still ends ok: feasible
// when it does; terminates-down-to the smallest, the smallest input angle at which it still
// terminates), fails-up-to (the largest value at which it does not), and stops-terminating-at
// (the smallest value at which it ends budget-exhausted
// or precision-floor: feasible when it does). vertices-over-lower-bound is the check objective
// |P'| over the certified lower bound on |P''| (the optimality check of the engine's theorem,
// /worst/empirical_constant): Section 7.4's for ruppert, Corollary 5.7.3's for adaptive.
// The threshold metrics: the coordinate's extreme value (max or min) among the evaluations whose
// engine ends ok (`terminates`) or ends budget-exhausted / precision-floor (not).
struct Threshold {
  const char* metric;
  bool terminates;
  bool maximise;
};
inline constexpr Threshold kThresholds[] = {{"terminates-up-to", true, true},
                                            {"terminates-down-to", true, false},
                                            {"stops-terminating-at", false, false},
                                            {"fails-up-to", false, true}};
// The row of a threshold metric, or nullptr.
const Threshold* threshold_of(const std::string& metric);

struct Objective {
  std::string check;    // or empty, and then metric
  std::string pointer = "/worst/ratio";
  std::string metric;
  std::string coordinate;  // a threshold's coordinate label
  bool maximise = true;
  // Which of the check's verdicts are samples: holds and FAILS always (every hypothesis decided
  // exactly); with "samples": "measured too", also measured -- the check computed its quantity
  // without a verdict, as a γ of an augmenter's output whose points are rounded off their
  // segments (the γ of what the engine wrote, not of the exact construction). Each trace line
  // keeps its verdict, so a reader sees which samples were decided.
  bool measured_samples = false;
  // The thesis's constant the value is compared with (summary.json): optional.
  std::optional<double> constant;
  std::string constant_what;
};

// What a configuration may name, supplied by the CLI (which knows the registries).
struct Known {
  std::vector<std::string> engines;
  std::vector<std::string> families;
  std::vector<std::string> checks;        // drlab verify --list-checks
  std::vector<std::string> event_checks;  // of them, the per-event ones (need the run's log)
  std::vector<std::string> mesh_checks;   // and those drlab verify always runs (no --theorems name)
};

struct Config {
  std::string path, name, description, hash;
  Objective objective;
  // The input: a generator family with its fixed parameters and seed, or a seed input file.
  std::string generator;
  nlohmann::json params = nlohmann::json::object();
  std::uint64_t generator_seed = 0;
  std::string file;          // as written in the configuration
  std::string file_path;     // resolved
  Pslg seed_input;
  std::string engine;
  nlohmann::json options = nlohmann::json::object();  // fixed mesh options
  nlohmann::json checks;     // the suite's checks block (suite::Case::checks), completed
  std::vector<Coordinate> coordinates;
  Plan plan;
};

// Parses a configuration. Throws InputError naming the file, the line and the JSON pointer of
// every wrong field (the suite's conventions: experiments/suite/config.cpp).
Config load_config(const std::string& path, const Known& known);
Config parse_config(const std::string& text, const std::string& path, const Known& known);

struct RunOptions {
  std::string drlab;   // the executable the steps run (default: this process's)
  std::string out;
  unsigned jobs = 0;   // 0: every core
  // Shard I of N: each shard replays the same plan and runs the N-th part of each batch's cases
  // (the k-th distinct case of a batch is shard k mod N's), then waits for the others' cases in
  // DIR/cases (a shared file system) before the batch's values are read. The shards of a search
  // must run at the same time (mpirun -n N drlab-suite-mpi --search, or a Slurm array with every
  // task running); shard 0 writes trace.jsonl, summary.json and best.poly, the others write only
  // cases. In a sharded search the trace is not a cache (every shard must see the same cases
  // to run): the finished cases' case.json are.
  suite::Shard shard;
  double shard_wait_s = 3600;  // how long a shard waits for another's case before it gives up
  bool quiet = false;
  double grace_s = 30;
};

struct Outcome {
  nlohmann::json summary;
  std::size_t evaluations = 0, infeasible = 0, violations = 0, ran = 0, cached = 0;
  bool found = false;  // a feasible evaluation exists
  double best = 0;
};

// Runs (or resumes) the search into options.out. Throws suite::Interrupted, OutputError.
Outcome run_search(const Config& config, const RunOptions& options, std::ostream& log);

// One evaluation's verdict read from its finished case (exposed for tests): feasible, the value
// (objective units, not negated), why not feasible, the check's verdict.
struct Evaluation {
  bool feasible = false;
  double value = 0;
  std::string why;      // when infeasible
  std::string outcome;  // the case's outcome
  std::string verdict;  // the check's, when a check objective
};
Evaluation evaluate_case(const Config& config, const nlohmann::json& case_json, const std::string& case_dir,
                         const nlohmann::json& parameters);

}  // namespace drlab::search
