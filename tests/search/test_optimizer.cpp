// The optimisers (experiments/search/) on functions whose optimum is known: each method of the
// registry converges within a stated budget, the plan (global then local restarts) is
// deterministic for a seed whatever the threads' timing, and an exception of the objective ends
// the search.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "experiments/search/optimizer.h"
#include "experiments/search/plan.h"

namespace drlab::search {
namespace {

// Rosenbrock's valley shifted so that its minimum, 0, is at (1.3, 0.3), inside [-2, 3]^2 and not
// at its centre.
double shifted_rosenbrock(const std::vector<double>& x) {
  const double a = x[0] - 0.3, b = x[1] + 0.7;
  return 100 * (b - a * a) * (b - a * a) + (1 - a) * (1 - a);
}
const std::vector<double> kArgmin{1.3, 0.3};
Box rosenbrock_box() { return Box{{-2, -2}, {3, 3}}; }

// A quadratic bowl in 3 dimensions with its minimum at (0.25, -0.5, 0.75).
double bowl(const std::vector<double>& x) {
  return (x[0] - 0.25) * (x[0] - 0.25) + 2 * (x[1] + 0.5) * (x[1] + 0.5) + 3 * (x[2] - 0.75) * (x[2] - 0.75);
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

BatchObjective batch_of(double (*f)(const std::vector<double>&)) {
  return [f](const std::vector<Request>& rs) {
    std::vector<double> v;
    for (const Request& r : rs) v.push_back(f(r.x));
    return v;
  };
}

TEST(Optimizers, TheRegistryHasThreeGlobalAndThreeLocalMethods) {
  std::size_t global = 0, local = 0;
  for (const OptimizerRow& r : optimizers()) {
    const auto m = make_optimizer(r.name);
    ASSERT_NE(m, nullptr) << r.name;
    EXPECT_EQ(m->name(), r.name);
    EXPECT_EQ(m->global(), r.global) << r.name;
    (r.global ? global : local)++;
  }
  EXPECT_EQ(global, 3u);
  EXPECT_EQ(local, 3u);
  EXPECT_EQ(make_optimizer("gradient-descent"), nullptr);
}

// Each local method from inside the box to the bowl's minimum in at most 400 evaluations, to
// 1e-4. (From (-0.9, 0.9, -0.9) Nelder-Mead's simplex, projected onto the bound x3 = 1, collapses
// there and stops by xtol at 0.25 from the minimum: why a search restarts its local method.)
TEST(Optimizers, EachLocalMethodFindsTheBowlsMinimumWithin400Evaluations) {
  const Box box{{-1, -1, -1}, {1, 1, 1}};
  for (const char* name : {"bobyqa", "nelder-mead", "sbplx"}) {
    const auto m = make_optimizer(name);
    Budget b;
    b.max_evaluations = 400;
    b.x_tolerance = 1e-9;
    const RunResult r = m->minimise(bowl, box, {-0.5, 0.5, -0.5}, b, 1);
    EXPECT_LE(r.evaluations, 400u) << name;
    EXPECT_LT(distance(r.x, {0.25, -0.5, 0.75}), 1e-4) << name << ": stopped by " << r.stop;
    EXPECT_LT(r.value, 1e-8) << name;
  }
}

// The plan a search uses: CRS2 (2 runs x 600 evaluations) then Sbplx from the best point and two
// seeded restarts (3 x 600): at most 3,000 evaluations, and the shifted Rosenbrock's argmin to
// 1e-5, from no start at all.
TEST(Plan, GlobalThenLocalConvergesOnTheShiftedRosenbrockWithinItsBudget) {
  Plan p;
  p.global = {"crs2", 2, Budget{600, 1e-12, 0}};
  p.local = {"sbplx", 3, Budget{600, 1e-12, 0}};
  p.seed = 7;
  const PlanResult r = run_plan(p, rosenbrock_box(), batch_of(shifted_rosenbrock));
  EXPECT_LE(r.evaluations, 3000u);
  EXPECT_LT(distance(r.x, kArgmin), 1e-5) << "best " << r.x[0] << ", " << r.x[1] << " value " << r.value;
  EXPECT_LT(r.value, 1e-9);
  ASSERT_EQ(r.runs.size(), 5u);
  EXPECT_EQ(r.runs[0].phase, "global");
  EXPECT_EQ(r.runs[2].phase, "local");
  // Restart 0 starts where the global phase's best was.
  const RunRecord* best_global = r.runs[0].result.value <= r.runs[1].result.value ? &r.runs[0] : &r.runs[1];
  EXPECT_EQ(r.runs[2].start, best_global->result.x);
  // The two other restarts start at distinct seeded points of the box.
  EXPECT_NE(r.runs[3].start, r.runs[4].start);
  for (const auto& s : {r.runs[3].start, r.runs[4].start}) {
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_GE(s[i], -2);
      EXPECT_LE(s[i], 3);
    }
  }
}

TEST(Plan, ISRESAndESCHThenBOBYQAFindTheBowlsMinimum) {
  for (const char* global : {"isres", "esch"}) {
    Plan p;
    p.global = {global, 2, Budget{500, 1e-12, 0}};
    p.local = {"bobyqa", 2, Budget{300, 1e-12, 0}};
    p.seed = 3;
    const PlanResult r = run_plan(p, Box{{-1, -1, -1}, {1, 1, 1}}, batch_of(bowl));
    EXPECT_LE(r.evaluations, 1600u);
    EXPECT_LT(distance(r.x, {0.25, -0.5, 0.75}), 1e-4) << global;
  }
}

// Every request of every run, in batch order: what a trace records.
std::vector<std::pair<std::size_t, std::vector<double>>> requests_of(const Plan& p, bool jitter) {
  std::vector<std::pair<std::size_t, std::vector<double>>> out;
  std::atomic<unsigned> tick{0};
  const BatchObjective f = [&](const std::vector<Request>& rs) {
    std::vector<double> v;
    for (const Request& r : rs) {
      out.emplace_back(r.run, r.x);
      v.push_back(shifted_rosenbrock(r.x));
    }
    // Disturb the threads' timing: the batches must not depend on it.
    if (jitter && ++tick % 7 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return v;
  };
  run_plan(p, rosenbrock_box(), f);
  return out;
}

TEST(Plan, TheSameSeedGivesTheSameEvaluationsInTheSameOrderAndAnotherSeedOthers) {
  Plan p;
  p.global = {"crs2", 3, Budget{150, 1e-12, 0}};
  p.local = {"nelder-mead", 3, Budget{100, 1e-12, 0}};
  p.seed = 11;
  const auto a = requests_of(p, false);
  const auto b = requests_of(p, true);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);
  p.seed = 12;
  const auto c = requests_of(p, false);
  EXPECT_NE(a, c);
}

TEST(Plan, AnExceptionOfTheObjectiveEndsEveryRunAndIsRethrown) {
  Plan p;
  p.global = {"crs2", 2, Budget{1000, 1e-12, 0}};
  p.local = {"sbplx", 2, Budget{1000, 1e-12, 0}};
  std::size_t batches = 0;
  const BatchObjective f = [&](const std::vector<Request>& rs) {
    if (++batches == 5) throw std::runtime_error("interrupted");
    std::vector<double> v;
    for (const Request& r : rs) v.push_back(shifted_rosenbrock(r.x));
    return v;
  };
  EXPECT_THROW(run_plan(p, rosenbrock_box(), f), std::runtime_error);
  EXPECT_EQ(batches, 5u);
}

TEST(Plan, AMethodOfTheWrongKindIsRefused) {
  Plan p;
  p.global = {"sbplx", 1, Budget{}};
  EXPECT_THROW(run_plan(p, rosenbrock_box(), batch_of(bowl)), std::invalid_argument);
  p.global = {"no-such", 1, Budget{}};
  EXPECT_THROW(run_plan(p, rosenbrock_box(), batch_of(bowl)), std::invalid_argument);
}

}  // namespace
}  // namespace drlab::search
