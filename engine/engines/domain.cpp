#include "engine/engines/domain.h"

#include <cmath>

#include "engine/kernel/hull.h"
#include "engine/kernel/predicates.h"
#include "engine/kernel/validate.h"
#include "engine/mesh/triangulation.h"

namespace drlab::engines {

MeshedPslg meshed_pslg(Pslg input, const DomainSpec& spec) {
  MeshedPslg out{std::move(input), nlohmann::json::object()};
  out.report["kind"] = name_of(kDomainKindNames, spec.kind);
  out.report["box_margin"] = spec.box_margin > 0 ? nlohmann::json(spec.box_margin) : nlohmann::json(nullptr);
  out.report["box_points_added"] = 0;
  out.report["hull_segments_added"] = 0;
  out.report["holes_ignored"] = 0;
  if (spec.box_margin > 0) {
    // Markers: the rectangle's segments get 0 like the generators' box; a PSLG that had no
    // segment markers keeps none, so the markers of its own segments are not invented.
    kernel::add_bounding_box(out.pslg, spec.box_margin);
    if (!out.pslg.point_markers.empty()) out.pslg.point_markers.resize(out.pslg.points.size(), 0);
    if (out.pslg.attributes_per_point > 0) {
      out.pslg.point_attributes.resize(out.pslg.points.size() * static_cast<std::size_t>(out.pslg.attributes_per_point), 0.0);
    }
    out.report["box_points_added"] = 4;
  }
  if (spec.kind == DomainKind::Hull) {
    kernel::HullClosure closed = kernel::close_convex_hull(out.pslg);
    out.report["hull_segments_added"] = closed.added;
    out.report["holes_ignored"] = closed.pslg.holes.size();
    closed.pslg.holes.clear();
    out.pslg = std::move(closed.pslg);
  }
  return out;
}

DomainCheck check_domain(const Pslg& pslg, const SourceMap& where) {
  DomainCheck c;
  const std::string file = where.file.empty() ? "<in-memory PSLG>" : where.file;
  const std::string point_file = where.point_file.empty() ? file : where.point_file;
  const int first_point_line = where.point_lines.empty() ? 1 : where.point_lines[0];
  // Every point on one line: no triangle exists (the triangulation would hold no face at
  // all), whatever the segments and seeds say.
  bool flat = true;
  for (std::size_t i = 2; i < pslg.points.size() && flat; ++i) {
    flat = kernel::orient2d(pslg.points[0], pslg.points[1], pslg.points[i]) == kernel::Sign::Zero;
  }
  if (flat) {
    c.problems.add(point_file, first_point_line,
                   "the domain is empty: every input point lies on one line (" + std::to_string(pslg.points.size()) +
                       " point(s)), so there is no triangle to mesh");
    return c;
  }
  c.cdt = std::make_shared<mesh::Triangulation>();
  mesh::Triangulation& tri = *c.cdt;
  const std::vector<Index> ids = tri.insert_points(pslg.points);
  tri.reserve_constraints(pslg.segments.size());
  for (const Segment& s : pslg.segments) tri.insert_constraint(ids[s.a], ids[s.b], s.marker);
  tri.mark_domain(pslg.holes, false);
  for (mesh::TriId t = 0; t < tri.tri_slots(); ++t) {
    const mesh::Tri& tr = tri.tri(t);
    if (!tr.is_ghost() && !tr.outside) ++c.domain_triangles;
  }
  for (const Segment& s : pslg.segments) {
    mesh::TriId left = mesh::kNoTri, right = mesh::kNoTri;
    if (!tri.triangles_beside(ids[s.a], ids[s.b], left, right)) continue;
    const auto inside = [&](mesh::TriId t) { return t != mesh::kNoTri && !tri.tri(t).is_ghost() && !tri.tri(t).outside; };
    if (!inside(left) && !inside(right)) ++c.segments_outside_domain;
  }
  if (c.domain_triangles > 0) return c;
  if (!pslg.holes.empty()) {
    const int line = where.hole_lines.empty() ? 0 : where.hole_lines[0];
    c.problems.add(file, line,
                   "the domain is empty: the " + std::to_string(pslg.holes.size()) +
                       " hole seed(s) remove every region bounded by segments (a seed removes the whole region "
                       "around it, up to the segments; a hole needs segments of its own around it)");
  } else {
    c.problems.add(file, first_point_line,
                   "the domain is empty: no region is bounded by segments (the regions domain meshes only what "
                   "segments enclose; --domain hull meshes the convex hull of the points)");
  }
  return c;
}

Diagnostics input_problems(const Pslg& pslg, const SourceMap& where) {
  Diagnostics problems = kernel::validate_pslg(pslg, where);
  if (problems.empty()) problems = check_domain(pslg, where).problems;
  return problems;
}

}  // namespace drlab::engines
