// Delaunay triangulation of random points: drlab's kernel against CGAL's
// Delaunay_triangulation_2 in the same process, on the same points, both with spatial
// sorting (CGAL's range insert sorts with spatial_sort; ours uses the same BRIO Hilbert
// order). Report the ratio drlab / CGAL of the real times; the foundation requires
// drlab <= 1.5x CGAL at 10^6 points.
#include <benchmark/benchmark.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <random>

#include "engine/mesh/triangulation.h"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

const std::vector<drlab::Point2>& points(std::size_t n) {
  static std::map<std::size_t, std::vector<drlab::Point2>> cache;
  auto& v = cache[n];
  if (v.empty()) {
    std::mt19937_64 rng(20261214);
    v.resize(n);
    for (auto& p : v) {
      p.x = static_cast<double>(rng() >> 11) * 0x1p-53;
      p.y = static_cast<double>(rng() >> 11) * 0x1p-53;
    }
  }
  return v;
}

void BM_drlab_delaunay(benchmark::State& state) {
  const auto& pts = points(static_cast<std::size_t>(state.range(0)));
  std::size_t faces = 0;
  for (auto _ : state) {
    drlab::mesh::Triangulation t;
    t.insert_points(pts);
    faces = t.finite_triangle_count();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["triangles"] = static_cast<double>(faces);
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(pts.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_cgal_delaunay(benchmark::State& state) {
  const auto& pts = points(static_cast<std::size_t>(state.range(0)));
  std::vector<K::Point_2> cg;
  cg.reserve(pts.size());
  for (const auto& p : pts) cg.emplace_back(p.x, p.y);
  std::size_t faces = 0;
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_2<K> dt;
    dt.insert(cg.begin(), cg.end());  // spatially sorted range insertion
    faces = dt.number_of_faces();
    benchmark::DoNotOptimize(faces);
  }
  state.counters["triangles"] = static_cast<double>(faces);
  state.counters["points_per_s"] = benchmark::Counter(static_cast<double>(pts.size()), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_drlab_delaunay)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_cgal_delaunay)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
