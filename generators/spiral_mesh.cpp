// spiral-mesh: the spiral mesh on n (thesis Definition 7.3.1, Figure 35), a triangulation with
// minimum angle alpha = pi/n, for the Chapter VII checks.
//
// Thesis: "Let n >= 4 be some large even integer, and let alpha = pi/n. Let V_n = {p} u
// {q_i}_{i=0}^n, where p is the origin of a polar coordinate system, and q_i is the point, in
// polar coordinates, (alpha i, g_alpha(alpha i)). Let E_n = {(p, q_i)}_{i=0}^{n-1} u
// {(q_i, q_{i+1})}_{i=0}^{n-1}. Then the spiral mesh on n is the triangulation T_n = (V_n, E_n).
// The spiral mesh is a triangulation with minimum angle alpha." with (Definition 7.1.1)
// g_alpha(theta) = (2 cos alpha)^(-theta/alpha), so |p q_i| = (2 cos alpha)^(-i).
//
// One correction, and why: as printed, E_n stops the spokes at i = n - 1, which leaves q_n with
// the single edge (q_{n-1}, q_n) -- not a triangulation. The triangles of T_n are
// Delta p q_i q_{i+1}, i = 0..n-1 (|q_i q_{i+1}| = |p q_{i+1}|, so each is isosceles with angles
// alpha at p and at q_i and pi - 2 alpha at q_{i+1}), and the last of them needs the spoke
// (p, q_n); we include it (n + 1 spokes, 2n + 1 edges, n triangles). q_n lies at polar angle pi
// exactly (y = 0), so q_n, p, q_0 are collinear as the definition says and p is on the hull edge
// q_n q_0; the boundary is convex (angle pi - alpha at each q_i).
//
// The output is the TriMesh (for .node/.ele) and, as the PSLG, all 2n + 1 edges as segments.
// Radii are computed by repeated division by 2 cos alpha (deterministic IEEE operations); n is
// capped at 512, beyond which |p q_n| ~ 2^-n approaches the underflow range.
#include <cmath>

#include "generators/families.h"
#include "generators/geometry.h"

namespace drlab::generators {

FamilyInfo spiral_mesh_family() {
  FamilyInfo f;
  f.name = "spiral-mesh";
  f.figure = "Figure 35 (Definition 7.3.1, section 7.3)";
  f.description = "the spiral mesh on n: triangles p q_i q_{i+1}, q_i = (alpha i, (2cos alpha)^-i) polar, alpha = pi/n";
  f.thesis_sentence =
      "\"Let n >= 4 be some large even integer, and let alpha = pi/n. Let V_n = {p} u {q_i}_{i=0}^n, where p is "
      "the origin of a polar coordinate system, and q_i is the point, in polar coordinates, (alpha i, "
      "g_alpha(alpha i)). ... Then the spiral mesh on n is the triangulation T_n = (V_n, E_n). The spiral mesh is "
      "a triangulation with minimum angle alpha.\" (Definition 7.3.1). The spoke (p, q_n), missing from the "
      "printed E_n, is included so that Delta p q_{n-1} q_n is a triangle.";
  ParamSpec n = int_param("n", "6", 4, 512, "alpha = pi/n (Figure 35 uses n = 6)");
  n.even = true;
  f.params = {n};
  f.make = make_spiral_mesh;
  return f;
}

Built make_spiral_mesh(const Params& p, std::uint64_t) {
  const std::int64_t n = p.integer("n");
  const double alpha = kPi / static_cast<double>(n);
  const double c = 2 * std::cos(alpha);
  Built b;
  TriMesh m;
  m.points.push_back({0, 0});
  double r = 1;
  for (std::int64_t i = 0; i <= n; ++i) {
    m.points.push_back(r * unit_pi_fraction(i, n));  // exact at i = 0, n/2, n
    r /= c;
  }
  const auto N = static_cast<Index>(n);
  // Vertex 0 is p, vertex i + 1 is q_i. Triangles p q_i q_{i+1} are counter-clockwise.
  for (Index i = 0; i < N; ++i) m.triangles.push_back({{0, i + 1, i + 2}});
  // Edges: spokes (p, q_i), i = 0..n, then the chain (q_i, q_{i+1}). Marker 1 on the boundary
  // (the chain and the two spokes along the x-axis), 0 inside, as Triangle marks them.
  for (Index i = 0; i <= N; ++i) m.segments.push_back({0, i + 1, (i == 0 || i == N) ? 1 : 0});
  for (Index i = 0; i < N; ++i) m.segments.push_back({i + 1, i + 2, 1});
  m.has_segment_markers = true;
  m.point_markers.assign(m.points.size(), 1);  // every vertex is on the boundary
  b.pslg.points = m.points;
  b.pslg.point_markers = m.point_markers;
  b.pslg.segments = m.segments;
  b.pslg.has_segment_markers = true;
  double lo = kPi;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      lo = std::min(lo, angle_at(m.points[t.v[k]], m.points[t.v[(k + 1) % 3]], m.points[t.v[(k + 2) % 3]]));
  b.properties["alpha_deg"] = 180.0 / static_cast<double>(n);
  b.properties["min_angle_deg"] = degrees(lo);
  b.properties["triangles"] = m.triangles.size();
  b.mesh = std::move(m);
  return b;
}

}  // namespace drlab::generators
