#include "verify/mesh/verifier.h"

#include <cmath>
#include <memory>

namespace drlab::verify::basic {

// =========================================================================================
// Preparation
// =========================================================================================

CheckResult Verifier::named_result(const char* name, const char* what) {
  CheckResult r;
  r.name = name;
  r.what = what;
  return r;
}

void Verifier::compute_orientations() {
  // One exact cross product per triangle gives both its orientation and its share of
  // the area sum.
  orient_.assign(mesh_.triangles.size(), 2);
  exact::AreaAccumulator area;
  for (Index t = 0; t < mesh_.triangles.size(); ++t) {
    if (!topo_.triangle_valid(t)) continue;
    const auto& v = mesh_.triangles[t].v;
    orient_[t] = static_cast<std::int8_t>(area.add_cross(P_[v[0]], P_[v[1]], P_[v[2]]));
  }
  mesh_area2_ = area.value();
}

void Verifier::index_vertices() {
  // Coordinates -> vertex, vertices of triangles first so that an input point matches a
  // vertex the mesh actually uses when an unused copy also exists.
  vertex_at_.reserve(P_.size());
  for (int pass = 0; pass < 2; ++pass) {
    for (Index v = 0; v < P_.size(); ++v) {
      if (!topo_.vertex_finite(v) || topo_.vertex_used(v) != (pass == 0)) continue;
      vertex_at_.try_emplace({bits(P_[v].x), bits(P_[v].y)}, v);
    }
  }
  input_to_mesh_.assign(in_.points.size(), kNoIndex);
  for (Index i = 0; i < in_.points.size(); ++i) {
    const Point2& p = in_.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const auto it = vertex_at_.find({bits(p.x), bits(p.y)});
    if (it != vertex_at_.end()) input_to_mesh_[i] = it->second;
  }
}

void Verifier::build_grid() {
  std::vector<std::uint8_t> finite(P_.size()), used(P_.size());
  for (Index v = 0; v < P_.size(); ++v) {
    finite[v] = topo_.vertex_finite(v);
    used[v] = topo_.vertex_used(v);
  }
  grid_all_ = std::make_unique<PointGrid>(P_, finite);
  grid_used_ = std::make_unique<PointGrid>(P_, used);
}

}  // namespace drlab::verify::basic
