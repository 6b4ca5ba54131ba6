// CGAL's mesher driven one point at a time (Delaunay_mesher_2::step_by_step_refine_mesh),
// so that the same budgets as drlab's engines apply: CGAL's own refine_mesh() can spin
// forever for shape bounds above about 33.5°, and a run must always end with a status.
//
// Criteria: Delaunay_mesh_size_criteria_2(B, S) with B = sin²κ (CGAL's default 0.125 is
// κ ≈ 20.7°) and S = --max-edge (CGAL's size bound is on edge length; 0 means none).
// --max-area has no CGAL counterpart here and is refused rather than silently ignored.
// Hole seeds are passed as CGAL seeds with mark = false (their components are not meshed).
#include "engine/engines/cgal/cgal_engine.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "engine/kernel/constructions.h"

namespace drlab::engines {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Mesher = CGAL::Delaunay_mesher_2<CDT, Criteria>;
}  // namespace

EngineRun run_cgal(const Pslg& input, const EngineOptions& o) {
  if (o.max_area > 0) throw std::invalid_argument("engine cgal: --max-area is not supported (use --max-edge)");
  EngineRun run;
  const auto t0 = std::chrono::steady_clock::now();
  CDT cdt;
  std::vector<CDT::Vertex_handle> handles;
  handles.reserve(input.points.size());
  for (const Point2& p : input.points) handles.push_back(cdt.insert(K::Point_2(p.x, p.y)));
  for (const Segment& s : input.segments) cdt.insert_constraint(handles[s.a], handles[s.b]);
  const double s = std::sin(kernel::radians(o.min_angle_deg));
  Mesher mesher(cdt, Criteria(s * s, o.max_edge));
  std::vector<K::Point_2> seeds;
  for (const Point2& h : input.holes) seeds.emplace_back(h.x, h.y);
  mesher.set_seeds(seeds.begin(), seeds.end(), false);
  mesher.init(false);  // mark the domain from the seeds (and the exterior from infinity)
  const double t_init = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const std::size_t start_vertices = cdt.number_of_vertices();
  run.status = RunStatus::Ok;
  std::uint64_t steps = 0;
  double next_progress = o.progress_interval_s;
  while (!mesher.is_refinement_done()) {
    if (cdt.number_of_vertices() - start_vertices >= o.max_steiner) {
      run.status = RunStatus::BudgetExhausted;
      run.report["status_detail"] = "Steiner point limit reached";
      break;
    }
    if ((steps & 63) == 0) {
      const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      if (t > o.time_limit_s) {
        run.status = RunStatus::BudgetExhausted;
        run.report["status_detail"] = "time limit reached";
        break;
      }
      if (o.progress != nullptr && t >= next_progress) {
        *o.progress << "cgal: " << static_cast<long long>(t) << " s, step " << steps << ", "
                    << cdt.number_of_vertices() << " vertices\n"
                    << std::flush;
        next_progress = t + o.progress_interval_s;
      }
    }
    mesher.step_by_step_refine_mesh();
    ++steps;
  }
  const double t_refine = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  // Output: input vertices keep their ids, CGAL's new vertices follow in its iteration order.
  std::map<CDT::Vertex_handle, Index> id;
  for (Index i = 0; i < handles.size(); ++i) id.emplace(handles[i], i);
  run.mesh.points = input.points;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (id.emplace(v, static_cast<Index>(run.mesh.points.size())).second) {
      run.mesh.points.push_back({v->point().x(), v->point().y()});
    }
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!o.whole_hull && !f->is_in_domain()) continue;
    TriMesh::Triangle t;
    for (int i = 0; i < 3; ++i) t.v[i] = id.at(f->vertex(i));
    run.mesh.triangles.push_back(t);
  }
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    if (!cdt.is_constrained(*e)) continue;
    const Index a = id.at(e->first->vertex(CDT::cw(e->second)));
    const Index b = id.at(e->first->vertex(CDT::ccw(e->second)));
    run.mesh.segments.push_back({std::min(a, b), std::max(a, b), 0});
  }
  std::sort(run.mesh.segments.begin(), run.mesh.segments.end(),
            [](const Segment& x, const Segment& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  run.mesh.has_segment_markers = true;
  run.mesh.first_index = input.first_index;
  run.report["steiner_points"] = run.mesh.points.size() - input.points.size();
  run.report["steps"] = steps;
  run.report["criteria"] = {{"shape_bound_B", s * s}, {"size_bound", o.max_edge}};
  run.report["timings_s"] = {{"setup", t_init}, {"refine", t_refine}};
  return run;
}

}  // namespace drlab::engines
