#include "engine/engines/engine.h"

#include <chrono>
#include <stdexcept>

#include "engine/engines/augment.h"
#include "engine/engines/cgal/cgal_engine.h"
#include "engine/engines/refinement.h"
#include "engine/kernel/hull.h"
#include "engine/mesh/triangulation.h"

namespace drlab::engines {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The constrained Delaunay triangulation of the input: every input point, every input
// segment as a constrained edge, holes and (unless whole_hull) the exterior removed with
// Triangle's semantics. No Steiner points.
EngineRun run_cdt(const Pslg& input, const EngineOptions& options) {
  EngineRun run;
  const auto t0 = std::chrono::steady_clock::now();
  mesh::Triangulation tri;
  const std::vector<Index> ids = tri.insert_points(input.points);
  const double t_points = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  for (const Segment& s : input.segments) tri.insert_constraint(ids[s.a], ids[s.b], s.marker);
  const double t_segments = seconds_since(t1);
  const auto t2 = std::chrono::steady_clock::now();
  tri.mark_domain(input.holes, options.whole_hull);
  const double t_domain = seconds_since(t2);
  run.mesh = tri.to_mesh(options.whole_hull);
  // Input vertices keep their markers and attributes (the mesh's first vertices are the
  // input's, in order).
  run.mesh.point_markers = input.point_markers;
  run.mesh.attributes_per_point = input.attributes_per_point;
  run.mesh.point_attributes = input.point_attributes;
  run.mesh.has_segment_markers = input.has_segment_markers;
  run.mesh.first_index = input.first_index;
  run.report["timings_s"] = {{"insert_points", t_points}, {"insert_segments", t_segments}, {"mark_domain", t_domain}};
  run.report["steiner_points"] = 0;
  return run;
}

}  // namespace

const std::vector<EngineInfo>& engine_list() {
  static const std::vector<EngineInfo> list = {
      {"cdt", "constrained Delaunay triangulation of the input, no Steiner points"},
      {"ruppert", "Delaunay Refinement Algorithm (§2.3): (CONFORMALITY) before (QUALITY), midpoint splits"},
      {"ruppert-shells", "the same with Ruppert's concentric circular shells (§4.1)"},
      {"adaptive", "Adaptive Delaunay Refinement Algorithm (§5.1): (QUALITY') skips angles opposite "
                   "midpoint-midpoint edges across input angles <= 60°"},
      {"adaptive-shells", "adaptive with off-center shell splits on the imaginary input (§6.1)"},
      {"miller", "the runtime-analyzable variant (§6.2): constrained Delaunay throughout, visible encroachment, "
                 "(QUALITY') with the yield conditions of Figure 31, shell splits for Assumption 5.4.1"},
      {"cgal", "reference peer: CGAL's Delaunay_mesher_2 driven step by step, B = sin²κ, size bound --max-edge"},
      {"chew", "Chew's uniform baseline: segments pre-split to [h, √3 h], circumradius > h attacked"},
  };
  return list;
}

EngineRun run_engine(const Pslg& input, const EngineOptions& options) {
  if (options.convex_hull) {
    kernel::HullClosure closed = kernel::close_convex_hull(input);
    EngineOptions rest = options;
    rest.convex_hull = false;
    EngineRun run = run_engine(closed.pslg, rest);
    run.report["convex_hull"] = {{"segments_added", closed.added}, {"marker", 1}};
    return run;
  }
  if (is_refinement_engine(options.engine)) return run_refinement(input, options);
  // cdt and cgal mesh the augmented PSLG itself (Chapter IV), when an augmenter is named.
  const Pslg augmented = augmented_pslg(input, plan_augmentation(input, options.augment));
  if (options.engine == "cdt") return run_cdt(augmented, options);
  if (options.engine == "cgal") return run_cgal(augmented, options);
  std::string known;
  for (const auto& e : engine_list()) known += (known.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("unknown engine '" + options.engine + "' (known: " + known + ")");
}

}  // namespace drlab::engines
