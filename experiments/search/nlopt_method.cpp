#include "experiments/search/nlopt_method.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

namespace drlab::search {

namespace {

std::string stop_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval";
    case nlopt::FTOL_REACHED: return "ftol";
    case nlopt::XTOL_REACHED: return "xtol";
    case nlopt::MAXEVAL_REACHED: return "maxeval";
    case nlopt::MAXTIME_REACHED: return "maxtime";
    case nlopt::FAILURE: return "failure";
    case nlopt::INVALID_ARGS: return "invalid-args";
    case nlopt::OUT_OF_MEMORY: return "out-of-memory";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff-limited";
    case nlopt::FORCED_STOP: return "forced-stop";
    default: return "nlopt-" + std::to_string(static_cast<int>(r));
  }
}

struct Call {
  const ObjectiveFunction* f;
  const Box* box;
  RunResult* best;
  std::size_t max_evaluations;
  std::exception_ptr error;
};

// NLopt's C callback. The best point is kept here, from the values the objective returned, not
// from NLopt's own record (its last point after a forced stop is not the best one). A call past
// the budget is refused (some methods evaluate once more than maxeval asks).
double callback(unsigned n, const double* x, double* /*grad*/, void* data) {
  Call& c = *static_cast<Call*>(data);
  std::vector<double> p(x, x + n);
  // NLopt's global methods sample inside the box, its local ones may step onto a bound plus a
  // rounding: the objective sees points of the box only.
  for (unsigned i = 0; i < n; ++i) p[i] = std::clamp(p[i], c.box->lower[i], c.box->upper[i]);
  if (c.best->evaluations >= c.max_evaluations) throw nlopt::forced_stop();
  double v;
  try {
    v = (*c.f)(p);
  } catch (...) {
    c.error = std::current_exception();
    throw nlopt::forced_stop();
  }
  ++c.best->evaluations;
  if (c.best->evaluations == 1 || v < c.best->value) {
    c.best->value = v;
    c.best->x = p;
  }
  return v;
}

}  // namespace

RunResult NloptMethod::minimise(const ObjectiveFunction& f, const Box& box, const std::vector<double>& start,
                                const Budget& budget, std::uint64_t seed) const {
  const unsigned n = static_cast<unsigned>(box.dimension());
  RunResult best;
  best.value = std::numeric_limits<double>::infinity();
  if (budget.max_evaluations == 0) {
    best.stop = "maxeval";
    return best;
  }
  // NLopt's generator lives in thread-local storage: seeded here, it is this run's alone.
  nlopt::srand(static_cast<unsigned long>(seed));
  nlopt::opt opt(algorithm_, n);
  opt.set_lower_bounds(box.lower);
  opt.set_upper_bounds(box.upper);
  Call call{&f, &box, &best, budget.max_evaluations, nullptr};
  opt.set_min_objective(callback, &call);
  opt.set_maxeval(static_cast<int>(std::min<std::size_t>(budget.max_evaluations, 1u << 30)));
  if (budget.f_tolerance > 0) opt.set_ftol_abs(budget.f_tolerance);
  // x_tolerance is relative to the box: NLopt's xtol_abs per coordinate.
  std::vector<double> xtol(n);
  for (unsigned i = 0; i < n; ++i) xtol[i] = budget.x_tolerance * (box.upper[i] - box.lower[i]);
  opt.set_xtol_abs(xtol);
  configure(opt, box);
  std::vector<double> x = start;
  if (x.size() != n) {
    x.resize(n);
    for (unsigned i = 0; i < n; ++i) x[i] = (box.lower[i] + box.upper[i]) / 2;
  }
  for (unsigned i = 0; i < n; ++i) x[i] = std::clamp(x[i], box.lower[i], box.upper[i]);
  double v = 0;
  nlopt::result r = nlopt::FAILURE;
  try {
    r = opt.optimize(x, v);
  } catch (const nlopt::forced_stop&) {
    r = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::runtime_error&) {
    // NLopt's generic failure (a method that cannot go on from where it is): the run's best so
    // far stands.
    r = nlopt::FAILURE;
  }
  if (call.error) std::rethrow_exception(call.error);
  best.stop = r == nlopt::FORCED_STOP && best.evaluations >= budget.max_evaluations ? "maxeval" : stop_name(r);
  return best;
}

}  // namespace drlab::search
