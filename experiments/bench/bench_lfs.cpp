// Exact local feature size queries (verify/lfs/lfs.h, Definition 2.5.1) on a 50,000-vertex lake
// (generators' `lake`, islands included): queries per second at random points of the
// bounding box and at the input's vertices (where the nearest features are incident ones,
// excluded pair by pair). No competitor: no library we link computes lfs. Issue #11 (7).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "generators/registry.h"
#include "verify/lfs/lfs.h"

namespace {

const drlab::Pslg& lake() {
  static const drlab::Pslg g = drlab::generators::generate("lake", {{"vertices", "50000"}}).pslg;
  return g;
}

std::vector<drlab::Point2> random_points(const drlab::Pslg& g, std::size_t n) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : g.points) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  std::vector<drlab::Point2> q(n);
  for (auto& p : q) p = {ux(rng), uy(rng)};
  return q;
}

void BM_lfs_random_points(benchmark::State& state) {
  const drlab::Pslg& g = lake();
  const drlab::verify::LfsIndex index(g);
  const auto q = random_points(g, 4096);
  std::size_t i = 0, visited = 0, n = 0;
  for (auto _ : state) {
    const auto v = index.query(q[i++ % q.size()]);
    visited += v.features_visited;
    ++n;
    benchmark::DoNotOptimize(v.lfs2);
  }
  state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
  state.counters["features_visited"] = static_cast<double>(visited) / static_cast<double>(std::max<std::size_t>(n, 1));
}

void BM_lfs_input_vertices(benchmark::State& state) {
  const drlab::Pslg& g = lake();
  const drlab::verify::LfsIndex index(g);
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    const auto v = index.query(g.points[(i++ * 7919) % g.points.size()]);
    ++n;
    benchmark::DoNotOptimize(v.lfs2);
  }
  state.counters["queries_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}

void BM_lfs_index_build(benchmark::State& state) {
  const drlab::Pslg& g = lake();
  for (auto _ : state) {
    const drlab::verify::LfsIndex index(g);
    benchmark::DoNotOptimize(&index);
  }
  state.counters["features"] = static_cast<double>(g.points.size() + g.segments.size());
}

}  // namespace

BENCHMARK(BM_lfs_random_points)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_lfs_input_vertices)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_lfs_index_build)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
