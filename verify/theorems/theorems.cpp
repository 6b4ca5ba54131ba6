#include "verify/theorems/theorems.h"

#include "verify/theorems/output_checks.h"

#include "verify/events/event_checks.h"
#include "verify/theorems/theorems_counts.h"

#include "verify/mesh/angle_bound.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <thread>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <string>

#include "verify/lfs/outward.h"
#include "verify/lfs/rtree.h"
#include "verify/theorems/theorem_support.h"
#include "verify/theorems/theorems_ch7.h"
#include "verify/theorems/augmentation.h"


namespace drlab::verify {

const std::vector<const CheckRow*>& theorem_checks() { return output_checks(); }

std::vector<std::pair<CheckResult, double>> run_theorem_checks(const std::vector<const TheoremCheck*>& checks,
                                                               const TheoremInput& in, unsigned threads) {
  std::vector<std::pair<CheckResult, double>> out(checks.size());
  const auto run = [&](bool integrals) {
    for (std::size_t i = 0; i < checks.size(); ++i) {
      if (checks[i]->reads_integrals != integrals) continue;
      const auto t0 = std::chrono::steady_clock::now();
      out[i].first = run_check(*checks[i], in);
      out[i].second = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  };
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  if (threads < 2) {
    // One thread: in the given order (the integral checks' relative order is the same).
    for (std::size_t i = 0; i < checks.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      out[i].first = run_check(*checks[i], in);
      out[i].second = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return out;
  }
  // A check that throws (std::bad_alloc) rethrows here, after both threads are joined.
  std::exception_ptr failure;
  std::thread integral_thread([&] {
    try {
      run(true);
    } catch (...) {
      failure = std::current_exception();
    }
  });
  std::exception_ptr own;
  try {
    run(false);
  } catch (...) {
    own = std::current_exception();
  }
  integral_thread.join();
  if (own) std::rethrow_exception(own);
  if (failure) std::rethrow_exception(failure);
  return out;
}

std::vector<const TheoremCheck*> select_theorems(const std::vector<std::string>& names) {
  std::vector<const TheoremCheck*> out;
  const auto add = [&](const TheoremCheck* t) {
    if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(t);
  };
  for (const std::string& n : names) {
    if (n == "output" || n == "all") {
      for (const TheoremCheck* t : theorem_checks()) add(t);
      continue;
    }
    if (is_event_check_name(n)) continue;  // verify/events/event_checks.h's
    const auto it = std::find_if(theorem_checks().begin(), theorem_checks().end(),
                                 [&](const TheoremCheck* t) { return t->name == n; });
    if (it == theorem_checks().end()) {
      std::string known = "output, events, all";
      for (const TheoremCheck* t : theorem_checks()) known += ", " + t->name;
      for (const EventCheck* t : event_checks()) known += ", " + t->name;
      throw std::invalid_argument("unknown theorem check '" + n + "' (known: " + known + ")");
    }
    add(*it);
  }
  return out;
}

}  // namespace drlab::verify
