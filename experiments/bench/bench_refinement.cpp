// Refinement engines against CGAL's mesher (the `cgal` engine: Delaunay_mesher_2 driven
// step by step) in the same process on the same inputs:
//  - the unit square refined with a size bound to about 10^6 triangles
//    (`--max-edge` 1/450 for drlab, CGAL's size bound the same length);
//  - a 50,000-vertex Lake-Superior-like coastline (`drlab generate lake`) at κ = 20.7°;
//  - ruppert with and without the event log (written to a discarding stream), for its cost.
// Report ratios of real times (ruppert / cgal) and triangles per second.
#include <benchmark/benchmark.h>

#include <map>
#include <ostream>
#include <streambuf>

#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "generators/registry.h"

namespace {

using drlab::engines::EngineOptions;

drlab::Pslg unit_square() {
  drlab::Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1, 1}, {1, 2, 1}, {2, 3, 1}, {3, 0, 1}};
  return g;
}

// The lake family at 50,000 vertices: with its default θ* = 15.02° (Lake Superior's) and,
// as a second input, with θ* = 60°, where Ruppert's algorithm at κ = 20.7° is guaranteed to
// terminate (§3.2); at 15.02° it may not, and the run then ends at a budget or the floor.
const drlab::Pslg& coastline(const char* theta) {
  static std::map<std::string, drlab::Pslg> cache;
  auto it = cache.find(theta);
  if (it == cache.end()) {
    it = cache.emplace(theta, drlab::generators::generate(
                                  "lake", {{"vertices", "50000"}, {"islands", "20"}, {"theta", theta}}, 7)
                                  .pslg)
             .first;
  }
  return it->second;
}

struct NullBuf : std::streambuf {
  int overflow(int c) override { return c; }
  std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

void run(benchmark::State& state, const drlab::Pslg& in, EngineOptions o, bool events) {
  NullBuf buf;
  std::ostream sink(&buf);
  if (events) o.events = &sink;
  std::size_t triangles = 0;
  std::string status;
  for (auto _ : state) {
    auto r = drlab::engines::run_engine(in, o);
    triangles = r.mesh.triangles.size();
    status = std::string(drlab::to_string(r.status));
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles_per_s"] =
      benchmark::Counter(static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(status);
}

EngineOptions opts(const char* engine, double max_edge) {
  EngineOptions o;
  o.engine = drlab::engines::engine_id(engine);
  o.max_edge = max_edge;
  o.max_steiner = 5000000;
  o.time_limit_s = 600;
  return o;
}

void BM_square_ruppert(benchmark::State& s) { run(s, unit_square(), opts("ruppert", 1.0 / s.range(0)), false); }
void BM_square_ruppert_events(benchmark::State& s) { run(s, unit_square(), opts("ruppert", 1.0 / s.range(0)), true); }
void BM_square_cgal(benchmark::State& s) { run(s, unit_square(), opts("cgal", 1.0 / s.range(0)), false); }
void BM_coast15_ruppert(benchmark::State& s) { run(s, coastline("15.02"), opts("ruppert", 0), false); }
void BM_coast15_ruppert_events(benchmark::State& s) { run(s, coastline("15.02"), opts("ruppert", 0), true); }
void BM_coast15_cgal(benchmark::State& s) { run(s, coastline("15.02"), opts("cgal", 0), false); }
void BM_coast60_ruppert(benchmark::State& s) { run(s, coastline("60"), opts("ruppert", 0), false); }
void BM_coast60_ruppert_events(benchmark::State& s) { run(s, coastline("60"), opts("ruppert", 0), true); }
void BM_coast60_cgal(benchmark::State& s) { run(s, coastline("60"), opts("cgal", 0), false); }

// Each run is repeated and the median reported: on this class of machine (a VM whose page
// faults are dear) the first run of a process and background load move single timings by
// 20% or more.
constexpr int kRepetitions = 5;

}  // namespace

// range(0) = 1 / max_edge; 450 gives about 10^6 triangles on the unit square.
BENCHMARK(BM_square_ruppert)->Arg(100)->Arg(450)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_square_ruppert_events)->Arg(100)->Arg(450)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_square_cgal)->Arg(100)->Arg(450)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_coast15_ruppert)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_coast15_ruppert_events)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_coast15_cgal)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_coast60_ruppert)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_coast60_ruppert_events)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK(BM_coast60_cgal)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(kRepetitions)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
