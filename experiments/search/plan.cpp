#include "experiments/search/plan.h"

#include <signal.h>

#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

namespace drlab::search {

std::uint64_t run_seed(std::uint64_t seed, std::size_t run) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(run) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {

// Points of the box from a seed, by SplitMix64 steps and the top 53 bits (no library
// distribution: their algorithms are the implementation's, and the points must not change with it).
std::vector<double> random_point(const Box& box, std::uint64_t seed) {
  std::vector<double> x(box.dimension());
  std::uint64_t s = seed;
  for (std::size_t i = 0; i < x.size(); ++i) {
    s = run_seed(s, i);
    const double u = static_cast<double>(s >> 11) * 0x1.0p-53;
    x[i] = box.lower[i] + u * (box.upper[i] - box.lower[i]);
  }
  return x;
}

// The lockstep of one phase (plan.h). Runs post a point and wait; the coordinator (the caller of
// run_plan) evaluates a batch once every live run has posted.
class Lockstep {
 public:
  explicit Lockstep(std::size_t runs) : pending_(runs), values_(runs), live_(runs) {}

  double evaluate(std::size_t slot, Request r) {
    std::unique_lock lk(m_);
    if (error_) throw nlopt_stop();
    pending_[slot] = std::move(r);
    const std::uint64_t gen = generation_;
    cv_.notify_all();
    cv_.wait(lk, [&] { return generation_ != gen || error_; });
    if (error_) throw nlopt_stop();
    return values_[slot];
  }
  void ended(std::size_t slot) {
    std::lock_guard lk(m_);
    pending_[slot].reset();
    --live_;
    cv_.notify_all();
  }
  // The coordinator's loop: returns when every run has ended.
  void coordinate(const BatchObjective& f, std::size_t& batches) {
    for (;;) {
      std::vector<Request> batch;
      std::vector<std::size_t> slots;
      {
        std::unique_lock lk(m_);
        cv_.wait(lk, [&] { return live_ == 0 || posted() == live_; });
        if (live_ == 0) return;
        for (std::size_t s = 0; s < pending_.size(); ++s) {
          if (!pending_[s]) continue;
          pending_[s]->batch = batches;
          batch.push_back(std::move(*pending_[s]));
          pending_[s].reset();
          slots.push_back(s);
        }
      }
      std::vector<double> v;
      try {
        v = f(batch);
        if (v.size() != batch.size()) throw std::logic_error("a batch objective returned the wrong number of values");
      } catch (...) {
        std::lock_guard lk(m_);
        error_ = std::current_exception();
        ++generation_;
        cv_.notify_all();
        // The runs end (each throws from evaluate); wait for them before the rethrow.
        continue;
      }
      ++batches;
      std::lock_guard lk(m_);
      for (std::size_t k = 0; k < slots.size(); ++k) values_[slots[k]] = v[k];
      ++generation_;
      cv_.notify_all();
    }
  }
  std::exception_ptr error() const { return error_; }

 private:
  // What a run sees when the phase is being ended: NLopt's own forced stop, caught by minimise's
  // caller below (the real exception is the coordinator's).
  struct nlopt_stop : std::runtime_error {
    nlopt_stop() : std::runtime_error("the search was stopped") {}
  };
  std::size_t posted() const {
    std::size_t n = 0;
    for (const auto& p : pending_) n += p.has_value();
    return n;
  }
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<std::optional<Request>> pending_;
  std::vector<double> values_;
  std::size_t live_;
  std::uint64_t generation_ = 0;
  std::exception_ptr error_;
};

// Starts f in a thread with SIGCHLD, SIGINT and SIGTERM blocked: the suite runner that evaluates
// batches takes them with sigtimedwait on the coordinator's thread, and a run's thread must not
// be the one the kernel delivers them to (a SIGCHLD delivered there is discarded).
std::thread blocked_thread(std::function<void()> f) {
  sigset_t set, old;
  sigemptyset(&set);
  sigaddset(&set, SIGCHLD);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, &old);
  std::thread t(std::move(f));
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return t;
}

void run_phase(const std::string& phase, const Phase& p, bool want_global, const Plan& plan, const Box& box,
               const std::vector<std::vector<double>>& starts, const BatchObjective& f, PlanResult& out) {
  if (p.method.empty() || p.runs == 0) return;
  const auto method = make_optimizer(p.method);
  if (!method) throw std::invalid_argument("no optimiser named " + p.method);
  if (method->global() != want_global) {
    throw std::invalid_argument(p.method + " is a " + (method->global() ? "global" : "local") + " method, not a " +
                                phase + " one");
  }
  const std::size_t first = out.runs.size();
  for (std::size_t k = 0; k < p.runs; ++k) {
    RunRecord r;
    r.run = first + k;
    r.phase = phase;
    r.method = p.method;
    r.seed = run_seed(plan.seed, r.run);
    r.start = starts[k];
    out.runs.push_back(std::move(r));
  }
  Lockstep step(p.runs);
  std::vector<std::thread> threads;
  std::vector<std::exception_ptr> errors(p.runs);
  for (std::size_t k = 0; k < p.runs; ++k) {
    threads.push_back(blocked_thread([&, k] {
      RunRecord& r = out.runs[first + k];
      std::size_t ordinal = 0;
      const ObjectiveFunction obj = [&](const std::vector<double>& x) {
        return step.evaluate(k, Request{r.run, ordinal++, 0, x});
      };
      try {
        r.result = method->minimise(obj, box, r.start, p.budget, r.seed);
      } catch (...) {
        errors[k] = std::current_exception();
      }
      step.ended(k);
    }));
  }
  step.coordinate(f, out.batches);
  for (std::thread& t : threads) t.join();
  if (step.error()) std::rethrow_exception(step.error());
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace

PlanResult run_plan(const Plan& plan, const Box& box, const BatchObjective& f) {
  for (std::size_t i = 0; i < box.dimension(); ++i) {
    if (!(box.lower[i] < box.upper[i])) throw std::invalid_argument("an empty box side");
  }
  PlanResult out;
  out.value = std::numeric_limits<double>::infinity();
  std::vector<double> centre(box.dimension());
  for (std::size_t i = 0; i < box.dimension(); ++i) centre[i] = (box.lower[i] + box.upper[i]) / 2;
  run_phase("global", plan.global, true, plan, box, std::vector<std::vector<double>>(plan.global.runs, centre), f, out);
  // The best of the global phase, the first of equal values in run order.
  const auto best_so_far = [&] {
    const RunRecord* b = nullptr;
    for (const RunRecord& r : out.runs) {
      if (r.result.evaluations > 0 && (!b || r.result.value < b->result.value)) b = &r;
    }
    return b;
  };
  std::vector<std::vector<double>> starts;
  for (std::size_t k = 0; k < plan.local.runs; ++k) {
    const RunRecord* b = best_so_far();
    if (k == 0) {
      starts.push_back(b ? b->result.x : centre);
    } else {
      starts.push_back(random_point(box, run_seed(plan.seed ^ 0x5deece66dULL, k)));
    }
  }
  run_phase("local", plan.local, false, plan, box, starts, f, out);
  if (const RunRecord* b = best_so_far()) {
    out.x = b->result.x;
    out.value = b->result.value;
  }
  for (const RunRecord& r : out.runs) out.evaluations += r.result.evaluations;
  return out;
}

}  // namespace drlab::search
