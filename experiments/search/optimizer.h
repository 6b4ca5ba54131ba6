// drlab search's optimisers (issue 23): one small interface in front of NLopt's derivative-free
// methods, so that a method is one file and its row in registry.cpp.
//
// An optimiser minimises an objective over a box. The search (search.h) turns "maximise a check's
// worst ratio" into "minimise its negation" and an infeasible evaluation (the hypotheses of the
// check failed, decided exactly) into a value worse than any feasible one; nothing here knows of
// meshes or checks. Every method is deterministic for a seed: NLopt's random number generator is
// thread-local (libnlopt 2.7 keeps its Mersenne twister in TLS), and each run seeds it with
// nlopt_srand before it starts, so runs in concurrent threads do not disturb each other.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace drlab::search {

// The search space, after the configuration's parameters are mapped to coordinates: a box.
struct Box {
  std::vector<double> lower, upper;
  std::size_t dimension() const { return lower.size(); }
};

// When a run stops: after max_evaluations calls of the objective (a cached evaluation counts), or
// when a step changes every coordinate by less than x_tolerance (relative to the box's width) or
// the value by less than f_tolerance (absolute; 0: not used).
struct Budget {
  std::size_t max_evaluations = 100;
  double x_tolerance = 1e-10;
  double f_tolerance = 0;
};

// The objective of one run: minimised. It may block (an evaluation is a suite case) and may throw
// (an interrupt); the exception ends the run and is rethrown by minimise.
using ObjectiveFunction = std::function<double(const std::vector<double>& x)>;

struct RunResult {
  std::vector<double> x;  // the best point the run evaluated (the first of equal values)
  double value = 0;       // its objective
  std::size_t evaluations = 0;
  std::string stop;       // why NLopt stopped: maxeval, xtol, ftol, ...
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  virtual std::string_view name() const = 0;
  // A global method samples the whole box (start is ignored but for its dimension); a local one
  // descends from start.
  virtual bool global() const = 0;
  virtual RunResult minimise(const ObjectiveFunction& f, const Box& box, const std::vector<double>& start, const Budget& budget,
                             std::uint64_t seed) const = 0;
};

// The rows of registry.cpp: the methods `drlab search` configurations may name.
struct OptimizerRow {
  std::string_view name;
  bool global;
  std::string_view what;  // the method and its reference, for docs/search.md and errors
  std::unique_ptr<Optimizer> (*make)();
};
const std::vector<OptimizerRow>& optimizers();
// The method named `name`; nullptr when there is none.
std::unique_ptr<Optimizer> make_optimizer(std::string_view name);

}  // namespace drlab::search
