// What each stage of `drlab mesh INPUT --engine ruppert --min-angle 20.7` costs on the two
// coastlines of issue #25 (Triangle 1.6 takes 0.31 s / 23 MB and 1.70 s / 83 MB for the whole
// process on them), with CGAL in the same process for the stages it has:
//   read       the .poly text parsed (engine/core/io.h read_poly)
//   validate   the exact input checks (kernel::validate_pslg)
//   domain     the constrained Delaunay triangulation with the domain marked (check_domain;
//              drlab mesh hands it to the engine, which does not build it again)
//   theta      θ* for the run's guarantee (inspect::pslg_min_input_angle)
//   refine     the ruppert engine from the prebuilt triangulation (counters: its setup and loop)
//   write      mesh.node / .ele / .poly
//   cgal_cdt   CGAL's Constrained_Delaunay_triangulation_2 of the same points and segments
//   cgal_mesh  the cgal engine (CGAL's Delaunay_mesher_2, child process) on the same input
// The inputs: `drlab generate lake --set vertices=N --set theta=60 --set corners=0 --seed 3`, N =
// 50,000 and 200,000 (range(0) = N / 1000).
#include <benchmark/benchmark.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <unistd.h>

#include <filesystem>
#include <map>

#include "engine/core/io.h"
#include "engine/engines/domain.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/inspect/pslg_metrics.h"
#include "engine/kernel/validate.h"
#include "engine/mesh/triangulation.h"
#include "generators/registry.h"

namespace {

namespace fs = std::filesystem;
using drlab::Pslg;

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("drlab-bench-stages-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The coastline with n thousand vertices, written once as a .poly file.
const fs::path& coastline_file(long thousands) {
  static std::map<long, fs::path> cache;
  auto it = cache.find(thousands);
  if (it == cache.end()) {
    const Pslg g = drlab::generators::generate(
                       "lake", {{"vertices", std::to_string(thousands * 1000)}, {"theta", "60"}, {"corners", "0"}}, 3)
                       .pslg;
    const fs::path p = scratch() / ("lake-" + std::to_string(thousands) + "k.poly");
    drlab::write_poly(p.string(), g);
    it = cache.emplace(thousands, p).first;
  }
  return it->second;
}

const Pslg& coastline(long thousands) {
  static std::map<long, Pslg> cache;
  auto it = cache.find(thousands);
  if (it == cache.end()) it = cache.emplace(thousands, drlab::read_poly(coastline_file(thousands).string())).first;
  return it->second;
}

drlab::engines::EngineOptions ruppert() {
  drlab::engines::EngineOptions o;
  o.engine = drlab::engines::EngineId::Ruppert;
  o.min_angle_deg = 20.7;
  o.time_limit_s = 600;
  o.order = "shortest-edge";  // Triangle's queue, as docs/performance.md's table
  return o;
}

void BM_read(benchmark::State& s) {
  const std::string path = coastline_file(s.range(0)).string();
  for (auto _ : s) benchmark::DoNotOptimize(drlab::read_poly(path));
}

void BM_validate(benchmark::State& s) {
  const Pslg& g = coastline(s.range(0));
  for (auto _ : s) {
    const auto d = drlab::kernel::validate_pslg(g);
    if (!d.empty()) s.SkipWithError("the coastline does not validate");
  }
}

void BM_domain(benchmark::State& s) {
  const Pslg& g = coastline(s.range(0));
  for (auto _ : s) benchmark::DoNotOptimize(drlab::engines::check_domain(g, drlab::SourceMap{}));
}

void BM_theta(benchmark::State& s) {
  const Pslg& g = coastline(s.range(0));
  for (auto _ : s) benchmark::DoNotOptimize(drlab::inspect::pslg_min_input_angle(g));
}

void BM_refine(benchmark::State& s) {
  const Pslg& g = coastline(s.range(0));
  double setup = 0, loop = 0;
  std::size_t triangles = 0;
  for (auto _ : s) {
    s.PauseTiming();
    drlab::engines::EngineOptions o = ruppert();
    o.prebuilt_cdt = drlab::engines::check_domain(g, drlab::SourceMap{}).cdt;
    s.ResumeTiming();
    const auto run = drlab::engines::run_engine(g, o);
    setup = run.report.at("timings_s").at("setup").get<double>();
    loop = run.report.at("timings_s").at("refine").get<double>();
    triangles = run.mesh.triangles.size();
    s.SetLabel(std::string(drlab::to_string(run.status)));
  }
  s.counters["setup_s"] = setup;
  s.counters["loop_s"] = loop;
  s.counters["triangles"] = static_cast<double>(triangles);
}

void BM_write(benchmark::State& s) {
  const Pslg& g = coastline(s.range(0));
  const auto run = drlab::engines::run_engine(g, ruppert());
  const std::string prefix = (scratch() / ("mesh-" + std::to_string(s.range(0)))).string();
  for (auto _ : s) drlab::write_mesh(prefix, run.mesh, "bench");
}

void BM_cgal_cdt(benchmark::State& s) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Default, CGAL::Exact_predicates_tag>;
  const Pslg& g = coastline(s.range(0));
  std::vector<K::Point_2> pts;
  for (const auto& p : g.points) pts.emplace_back(p.x, p.y);
  std::vector<std::pair<std::size_t, std::size_t>> segs;
  for (const auto& e : g.segments) segs.emplace_back(e.a, e.b);
  for (auto _ : s) {
    CDT cdt;
    cdt.insert_constraints(pts.begin(), pts.end(), segs.begin(), segs.end());
    benchmark::DoNotOptimize(cdt.number_of_faces());
  }
}

void BM_cgal_mesh(benchmark::State& s) {
  const Pslg& g = coastline(s.range(0));
  drlab::engines::EngineOptions o = ruppert();
  o.engine = drlab::engines::EngineId::Cgal;
  std::size_t triangles = 0;
  for (auto _ : s) {
    const auto run = drlab::engines::run_engine(g, o);
    triangles = run.mesh.triangles.size();
    s.SetLabel(std::string(drlab::to_string(run.status)));
  }
  s.counters["triangles"] = static_cast<double>(triangles);
}

// Medians of 5: single timings on this VM move by 10-30 % with the load beside them.
#define STAGE(fn) BENCHMARK(fn)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true)
STAGE(BM_read);
STAGE(BM_validate);
STAGE(BM_domain);
STAGE(BM_theta);
STAGE(BM_refine)->Iterations(1);
STAGE(BM_write);
STAGE(BM_cgal_cdt);
STAGE(BM_cgal_mesh)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
