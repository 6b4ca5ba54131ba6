// A study's "bisect" block (suite.h, Bisection): the search replayed from the probes that have
// finished. Replaying from scratch each round, rather than keeping state, is what makes a
// resumed, sharded or merged suite see the same search: the probes' values are a function of
// the outcomes of the probes before them, and those are on disk.
#include <optional>

#include "experiments/suite/suite_internal.h"

namespace drlab::suite {

using json = nlohmann::json;

namespace {

// A probe's verdict: the engine ended ok (terminates), or ran into its budget or the precision
// floor (does not). Anything else (a crash, a usage error, a verification that disagreed with
// the engine's ok) says nothing about termination and ends the search as an error.
enum class Verdict { Terminates, DoesNot, Error };

Verdict verdict_of(const std::string& outcome) {
  if (outcome == "ok") return Verdict::Terminates;
  if (outcome == "budget-exhausted" || outcome == "precision-floor") return Verdict::DoesNot;
  return Verdict::Error;
}

}  // namespace

BisectionState replay_bisection(const Bisection& b, std::size_t first_index,
                                const std::function<json(const Case&)>& finished) {
  BisectionState st;
  json probes = json::array();
  std::size_t ordinal = 0;
  // The probe at `value`: its case.json's outcome, or empty while it has not run (then it is
  // the next to run).
  const auto probe = [&](double value) -> std::string {
    json o = b.options;
    o[b.option] = value;
    Case c = make_case(b.study, b.input, b.engine, o, b.checks, first_index + ordinal++);
    const json k = finished(c);
    if (k.is_null()) {
      st.needed.push_back(std::move(c));
      return {};
    }
    const std::string outcome = k.value("outcome", "");
    probes.push_back({{"value", value}, {"id", c.id}, {"outcome", outcome}});
    st.ran.push_back(k);
    return outcome;
  };
  json& r = st.record;
  r = {{"study", b.study},   {"input", b.input},         {"engine", b.engine},       {"options", b.options},
       {"option", b.option}, {"low", b.low},             {"high", b.high},           {"tolerance", b.tolerance},
       {"max_probes", b.max_probes}, {"terminating", nullptr}, {"failing", nullptr}, {"width", nullptr}};
  const std::string at_low = probe(b.low);
  const std::string at_high = probe(b.high);
  const auto done = [&](const char* status, std::optional<double> lo, std::optional<double> hi) {
    r["status"] = status;
    if (lo) r["terminating"] = *lo;
    if (hi) r["failing"] = *hi;
    if (lo && hi) r["width"] = *hi - *lo;
    r["probes"] = probes;
    return st;
  };
  if (at_low.empty() || at_high.empty()) return done("running", std::nullopt, std::nullopt);
  const Verdict vl = verdict_of(at_low), vh = verdict_of(at_high);
  if (vl == Verdict::Error || vh == Verdict::Error) return done("error", std::nullopt, std::nullopt);
  if (vl == Verdict::DoesNot) return done("fails-at-low", std::nullopt, b.low);
  if (vh == Verdict::Terminates) return done("terminates-at-high", b.high, std::nullopt);
  double lo = b.low, hi = b.high;
  while (hi - lo > b.tolerance) {
    if (ordinal >= b.max_probes) return done("probe-limit", lo, hi);
    const double mid = lo + (hi - lo) / 2;
    const std::string o = probe(mid);
    if (o.empty()) return done("running", lo, hi);
    const Verdict v = verdict_of(o);
    if (v == Verdict::Error) return done("error", lo, hi);
    (v == Verdict::Terminates ? lo : hi) = mid;
  }
  return done("bracketed", lo, hi);
}

}  // namespace drlab::suite
