// The cost of the proof checks (issue #11 (7)): `drlab verify --theorems output` on the
// refinement benchmark's 50,000-vertex coastline (`lake`, θ* = 60°, Ruppert's algorithm at
// κ = 20.7°: the run that terminates by §3.2) beside the time to mesh it, in the same process
// (counter `verify_over_meshing`, the issue asks for at most 5); and the certified lfs
// integrals (verify/lfs/integrals.h) at a 1 % gap on the unit square and at 50 % (where the count
// checks start) on the coastline's domain. Timings are wall clock of one iteration each; the
// README quotes the ratios.
#include <benchmark/benchmark.h>

#include <chrono>

#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "generators/registry.h"
#include "verify/lfs/integrals.h"
#include "verify/lfs/lfs.h"
#include "verify/verify.h"

namespace {

using Clock = std::chrono::steady_clock;

const drlab::Pslg& coastline() {
  static const drlab::Pslg g =
      drlab::generators::generate("lake", {{"vertices", "50000"}, {"islands", "20"}, {"theta", "60"}}, 7).pslg;
  return g;
}

void BM_coast60_ruppert_mesh_then_verify_theorems(benchmark::State& state) {
  drlab::engines::EngineOptions o;
  o.engine = drlab::engines::engine_id("ruppert");
  o.max_steiner = 5000000;
  o.time_limit_s = 600;
  double mesh_s = 0, verify_s = 0, basic_s = 0;
  std::size_t triangles = 0;
  bool passed = false;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const auto run = drlab::engines::run_engine(coastline(), o);
    const auto t1 = Clock::now();
    drlab::verify::Options vo;
    const auto basic = drlab::verify::verify_mesh(coastline(), run.mesh, vo);
    const auto t2 = Clock::now();
    vo.theorems = {"output"};
    vo.kappa_deg = o.min_angle_deg;
    const auto full = drlab::verify::verify_mesh(coastline(), run.mesh, vo);
    const auto t3 = Clock::now();
    mesh_s = std::chrono::duration<double>(t1 - t0).count();
    basic_s = std::chrono::duration<double>(t2 - t1).count();
    verify_s = std::chrono::duration<double>(t3 - t2).count();
    triangles = run.mesh.triangles.size();
    passed = full.passed() && basic.passed();
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["mesh_s"] = mesh_s;
  state.counters["verify_basic_s"] = basic_s;
  state.counters["verify_theorems_output_s"] = verify_s;
  state.counters["verify_over_meshing"] = verify_s / mesh_s;
  state.SetLabel(passed ? "verified" : "VERIFY FAILED");
}

void integral(benchmark::State& state, const drlab::Pslg& g, double gap) {
  const drlab::verify::LfsIndex lfs(g);
  drlab::verify::IntegralOptions o;
  o.gap = gap;
  o.max_cells = 20'000'000;
  drlab::verify::CertifiedIntegral a;
  drlab::verify::SegmentIntegrals s;
  for (auto _ : state) {
    a = drlab::verify::integrate_area_lfs_inverse_squared(g, lfs, o);
    s = drlab::verify::integrate_segments_lfs_inverse(g, lfs, o);
  }
  state.counters["area_cells"] = static_cast<double>(a.cells);
  state.counters["area_s"] = a.seconds;
  state.counters["area_gap"] = a.relative_gap();
  state.counters["segment_pieces"] = static_cast<double>(s.total.cells);
  state.counters["segments_s"] = s.total.seconds;
  state.SetLabel(a.status + "/" + s.total.status);
}

void BM_integrals_unit_square_1pct(benchmark::State& state) {
  drlab::Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  integral(state, g, 0.01);
}
void BM_integrals_coast60_50pct(benchmark::State& state) { integral(state, coastline(), 0.5); }

}  // namespace

BENCHMARK(BM_coast60_ruppert_mesh_then_verify_theorems)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_integrals_unit_square_1pct)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_integrals_coast60_50pct)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
