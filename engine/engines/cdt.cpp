#include "engine/engines/cdt.h"

#include <chrono>
#include <stdexcept>

#include "engine/mesh/triangulation.h"

namespace drlab::engines {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

EngineRun run_cdt(const Pslg& input, const EngineOptions& options) {
  EngineRun run;
  const auto t0 = std::chrono::steady_clock::now();
  mesh::Triangulation tri;
  double t_points = 0, t_segments = 0, t_domain = 0;
  if (options.prebuilt_cdt && !options.whole_hull) {
    if (options.prebuilt_cdt->vertex_count() != input.points.size()) {
      throw std::logic_error("run_cdt: the prebuilt triangulation is not of this PSLG");
    }
    tri = std::move(*options.prebuilt_cdt);  // check_domain's: the same insertions, the same marks
  } else {
    const std::vector<Index> ids = tri.insert_points(input.points);
    t_points = seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    tri.reserve_constraints(input.segments.size());
    for (const Segment& s : input.segments) tri.insert_constraint(ids[s.a], ids[s.b], s.marker);
    t_segments = seconds_since(t1);
    const auto t2 = std::chrono::steady_clock::now();
    tri.mark_domain(input.holes, options.whole_hull);
    t_domain = seconds_since(t2);
  }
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


}  // namespace drlab::engines
