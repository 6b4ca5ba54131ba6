#include "verify/mesh/verifier.h"

#include <algorithm>
#include <cmath>

namespace drlab::verify::basic {

// Section 2.2's domain: holes are outside the mesh, and its boundary lies on the input.

CheckResult Verifier::holes() {
  CheckResult r = named_result("holes",
                                "no hole seed lies in a closed mesh triangle, and every mesh boundary edge (in exactly "
                                "one triangle) is a subsegment of an input segment");
  Part seeds{"hole_seeds", "no hole seed inside or on a mesh triangle"};
  for (std::size_t i = 0; i < in_.holes.size(); ++i) {
    const Point2& s = in_.holes[i];
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) continue;  // reported as an input problem
    for (Index t = 0; t < mesh_.triangles.size(); ++t) {
      if (!topo_.triangle_valid(t)) continue;
      const auto& v = mesh_.triangles[t].v;
      const Point2 &a = P_[v[0]], &b = P_[v[1]], &c = P_[v[2]];
      // Exact bounding-box rejection first (double comparisons), then exact orientation.
      if (s.x < std::min({a.x, b.x, c.x}) || s.x > std::max({a.x, b.x, c.x}) || s.y < std::min({a.y, b.y, c.y}) ||
          s.y > std::max({a.y, b.y, c.y})) {
        continue;
      }
      const int o1 = exact::orient(a, b, s), o2 = exact::orient(b, c, s), o3 = exact::orient(c, a, s);
      const bool pos = o1 > 0 || o2 > 0 || o3 > 0, neg = o1 < 0 || o2 < 0 || o3 < 0;
      if (pos && neg) continue;  // strictly outside (for either orientation of the triangle)
      seeds.add([&] {
        json w{{"hole", i + in_.first_index}, {"x", s.x}, {"y", s.y}};
        w["in_triangle"] = triangle_json(t);
        return w;
      });
    }
  }
  Part boundary{"boundary_edges", "every mesh boundary edge is a subsegment (an edge of an input segment's chain)"};
  std::size_t nb = 0;
  for (const auto& e : topo_.edges()) {
    if (e.kind != MeshTopology::EdgeKind::Boundary) continue;
    ++nb;
    if (!is_subsegment(e.u, e.v)) {
      boundary.add([&] {
        json w = edge_json(e.u, e.v);
        w["triangle"] = MeshTopology::triangle_of(e.h_uv != kNoIndex ? e.h_uv : e.h_vu) + mesh_.first_index;
        return w;
      });
    }
  }
  boundary.extra["boundary_edges"] = nb;
  boundary.extra["segments_without_chain"] = segments_without_chain_;
  r.passed = seeds.passed() && boundary.passed();
  r.worst = json{{"seeds_in_triangles", seeds.count}, {"boundary_edges_not_on_segments", boundary.count}};
  if (!seeds.witnesses.empty()) r.witness = seeds.witnesses[0];
  else if (!boundary.witnesses.empty()) r.witness = boundary.witnesses[0];
  r.details = json{{"hole_seeds", in_.holes.size()}, {"parts", json::array({seeds.to_json(), boundary.to_json()})}};
  r.summary = std::to_string(seeds.count) + " seed(s) in triangles, " + std::to_string(boundary.count) + " of " +
              std::to_string(nb) + " boundary edges not on segments";
  return r;
}

}  // namespace drlab::verify::basic
