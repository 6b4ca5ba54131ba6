// A search's plan: a global method, then a local one with seeded restarts (issue 23, requirement
// 1), each phase a set of concurrent runs whose evaluations go out in lockstep batches.
//
// Why lockstep: NLopt calls its objective one point at a time, and an evaluation here is a suite
// case of a second or more. Runs of a phase are independent (each its own thread and seed), so
// their evaluations can run at once; but a batch made of "whatever was asked so far" would depend
// on thread timing. Instead every live run posts exactly one point and waits; when each live run
// has posted (or ended), the caller's thread evaluates the batch -- the points in the order of
// their runs -- and releases them. The batches, and so every run's path, are then a function of
// the plan, the box and the objective's values: the same for --jobs 1 and --jobs 8.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiments/search/optimizer.h"

namespace drlab::search {

struct Phase {
  std::string method;   // a row of optimizers(); empty: the phase is skipped
  std::size_t runs = 1; // concurrent runs (global: independent seeds; local: restarts)
  Budget budget;        // per run
};

struct Plan {
  Phase global;
  // Restart 0 starts from the best point of the global phase (or the box's centre without one),
  // restart k >= 1 from a point drawn uniformly from the box by the plan's seed.
  Phase local;
  std::uint64_t seed = 0;
};

// One evaluation asked for by a run: its run (global runs 0..G-1, then restarts G..), its
// ordinal within the run, and the point.
struct Request {
  std::size_t run = 0;
  std::size_t ordinal = 0;
  std::size_t batch = 0;  // the lockstep round it went out in
  std::vector<double> x;
};

// Evaluates one batch and returns the values (minimised) in the requests' order. Called on the
// thread that called run_plan, never concurrently.
using BatchObjective = std::function<std::vector<double>(const std::vector<Request>&)>;

struct RunRecord {
  std::size_t run = 0;
  std::string phase;   // "global" or "local"
  std::string method;
  std::uint64_t seed = 0;
  std::vector<double> start;
  RunResult result;
};

struct PlanResult {
  std::vector<double> x;
  double value = 0;
  std::size_t evaluations = 0;  // over every run
  std::size_t batches = 0;
  std::vector<RunRecord> runs;
};

// The seed of run k of a plan seeded `seed` (SplitMix64 of both: nearby seeds give unrelated runs).
std::uint64_t run_seed(std::uint64_t seed, std::size_t run);

// Runs the plan. An exception of the objective (an interrupt) ends every run and is rethrown.
// Throws std::invalid_argument for a method that does not exist or a phase of the wrong kind.
PlanResult run_plan(const Plan& plan, const Box& box, const BatchObjective& objective);

}  // namespace drlab::search
