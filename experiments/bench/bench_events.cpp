// The cost of the per-event proof checks (issue #12 (5)): adaptive-shells on the refinement
// benchmark's 50,000-vertex coastline (`lake`, θ* = 60°), meshed with its event log on, then the
// log read by the verifier's own reader (verify/events/event_log.h), replayed with exact structures
// (verify/events/event_replay.h) and every per-event check run on it (verify/events/event_checks.h), in the
// same process. Counters: mesh_s (the run, log included), mesh_nolog_s (the same run without a
// log), read_s, replay_s, checks_s (from the report's setup.timings_s), and
// events_over_meshing = (read + replay + checks) / mesh_s, which the issue asks to keep within
// 10. The basic checks of the output mesh (verify_basic_s) are issue #11's and reported apart.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <sstream>

#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "generators/registry.h"
#include "verify/events/event_log.h"
#include "verify/events/event_replay.h"
#include "verify/verify.h"

namespace {

using Clock = std::chrono::steady_clock;

const drlab::Pslg& coastline() {
  static const drlab::Pslg g =
      drlab::generators::generate("lake", {{"vertices", "50000"}, {"islands", "20"}, {"theta", "60"}}, 7).pslg;
  return g;
}

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

void events_benchmark(benchmark::State& state, const char* engine) {
  drlab::engines::EngineOptions o;
  o.engine = drlab::engines::engine_id(engine);
  o.min_angle_deg = 26.45;
  o.max_steiner = 5000000;
  o.time_limit_s = 600;
  double mesh_s = 0, nolog_s = 0, read_s = 0, replay_s = 0, checks_s = 0, basic_s = 0;
  std::size_t events = 0;
  bool passed = false;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    (void)drlab::engines::run_engine(coastline(), o);
    const auto t1 = Clock::now();
    std::ostringstream log;
    o.events = &log;
    const auto run = drlab::engines::run_engine(coastline(), o);
    o.events = nullptr;
    const auto t2 = Clock::now();
    const drlab::verify::EventLog parsed = drlab::verify::parse_event_log(log.str(), "events.jsonl");
    const auto t3 = Clock::now();
    drlab::verify::Options vo;
    vo.events = &parsed;
    vo.engine = engine;
    vo.kappa_hat_deg = o.min_angle_deg;
    vo.theorems = {"events"};
    const auto report = drlab::verify::verify_mesh(coastline(), run.mesh, vo);
    nolog_s = seconds(t0, t1);
    mesh_s = seconds(t1, t2);
    read_s = seconds(t2, t3);
    const auto& t = report.setup.at("timings_s");
    replay_s = t.at("event_replay").get<double>();
    checks_s = t.at("event_checks").get<double>();
    basic_s = 0;
    for (const char* k : {"mesh_topology", "input_domain", "preparation", "complex_local", "conformality", "delaunay",
                          "angles", "holes", "complex_coverage"}) {
      basic_s += t.at(k).get<double>();
    }
    events = parsed.events.size();
    passed = report.passed();
  }
  state.counters["events"] = static_cast<double>(events);
  state.counters["mesh_s"] = mesh_s;
  state.counters["mesh_nolog_s"] = nolog_s;
  state.counters["read_s"] = read_s;
  state.counters["replay_s"] = replay_s;
  state.counters["checks_s"] = checks_s;
  state.counters["verify_basic_s"] = basic_s;
  state.counters["events_over_meshing"] = (read_s + replay_s + checks_s) / mesh_s;
  state.SetLabel(passed ? "verified" : "VERIFY FAILED");
}

// Issue #22 req 1: the replay alone (every event re-derived: circumcenters, their triangles in
// the replay's CGAL triangulation, quality tests, reasons, the final state of a run that ended
// ok) against the meshing time. Counters: mesh_nolog_s (the process's first run), mesh_s (with
// the log), replay_s, and replay_over_meshing = replay_s / min(mesh_nolog_s, mesh_s), which the
// issue asks to keep within 5.
void BM_coast60_adaptive_shells_replay(benchmark::State& state) {
  drlab::engines::EngineOptions o;
  o.engine = drlab::engines::engine_id("adaptive-shells");
  o.min_angle_deg = 26.45;
  o.max_steiner = 5000000;
  o.time_limit_s = 600;
  double mesh_s = 0, nolog_s = 0, replay_s = 0;
  std::size_t events = 0;
  bool passed = false;
  std::string status;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    (void)drlab::engines::run_engine(coastline(), o);
    const auto t1 = Clock::now();
    std::ostringstream log;
    o.events = &log;
    const auto run = drlab::engines::run_engine(coastline(), o);
    o.events = nullptr;
    const auto t2 = Clock::now();
    const drlab::verify::EventLog parsed = drlab::verify::parse_event_log(log.str(), "events.jsonl");
    drlab::verify::Options vo;
    vo.events = &parsed;
    vo.engine = "adaptive-shells";
    vo.kappa_hat_deg = o.min_angle_deg;
    status = std::string(drlab::to_string(run.status));
    vo.run_status = status;
    const auto t3 = Clock::now();
    const drlab::verify::EventReplay r = drlab::verify::replay_event_log(coastline(), run.mesh, parsed, vo);
    const auto t4 = Clock::now();
    nolog_s = seconds(t0, t1);
    mesh_s = seconds(t1, t2);
    replay_s = seconds(t3, t4);
    events = parsed.events.size();
    passed = r.check.passed;
  }
  state.counters["events"] = static_cast<double>(events);
  state.counters["mesh_nolog_s"] = nolog_s;
  state.counters["mesh_s"] = mesh_s;
  state.counters["replay_s"] = replay_s;
  // Against the faster of the two meshing runs (the first run of the process pays its warm-up):
  // the conservative ratio.
  state.counters["replay_over_meshing"] = replay_s / std::min(nolog_s, mesh_s);
  state.SetLabel(std::string(passed ? "replay holds" : "REPLAY FAILED") + ", run " + status);
}

// The run. Of the per-event checks only claim-2.3.1 applies to adaptive-shells so far
// (its Claim 6.1.2 / Lemma 6.1.4 / Theorem 6.1.5 are not yet checked), so this measures the
// reader and the replay.
void BM_coast60_adaptive_shells_events(benchmark::State& state) { events_benchmark(state, "adaptive-shells"); }
// adaptive: Lemma 5.4.3 and Theorem 5.4.4 read lfs at every midpoint and circumcenter (measured
// without a verdict when the coastline breaks Assumption 5.4.1, as it does).
void BM_coast60_adaptive_events(benchmark::State& state) { events_benchmark(state, "adaptive"); }

}  // namespace

BENCHMARK(BM_coast60_adaptive_shells_replay)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_coast60_adaptive_shells_events)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_coast60_adaptive_events)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
