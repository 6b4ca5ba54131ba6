// The starting point every refinement engine shares with `drlab replay`.
#include "engine/engines/refinement.h"

#include <stdexcept>
#include <string>

namespace drlab::engines {

RefinementSetup setup_refinement(const Pslg& input, const std::shared_ptr<mesh::Triangulation>& prebuilt) {
  RefinementSetup s;
  if (prebuilt) {
    if (prebuilt->vertex_count() != input.points.size() || prebuilt->constraint_count() > input.segments.size()) {
      throw std::logic_error("setup_refinement: the prebuilt triangulation is not of this PSLG");
    }
    s.tri = std::move(*prebuilt);
  } else {
    const std::vector<Index> ids = s.tri.insert_points(input.points);
    for (Index i = 0; i < ids.size(); ++i) {
      if (ids[i] != i) throw std::invalid_argument("duplicate input point " + std::to_string(i));
    }
  }
  // A run's final vertex count is not known before it ends; room for twice the input's points
  // is reserved now (the coastlines of docs/performance.md end at 1.88 times). Reserved room is
  // address space, resident only once written, so a run that makes fewer points pays nothing
  // for it, and one that makes more grows by doubling from there as before. Grown by doubling
  // from the input's size instead, the points, vertex records and their links left their
  // previous copies behind as holes in the heap while the loop ran.
  const std::size_t expected_vertices = 2 * input.points.size() + 64;
  s.tri.reserve(expected_vertices);
  s.state.vertices.reserve(expected_vertices);
  s.state.vertices.assign(input.points.size(), state::VertexInfo{});
  s.state.input_segments.reserve(input.segments.size());
  if (!prebuilt) s.tri.reserve_constraints(input.segments.size());
  for (const Segment& seg : input.segments) {
    s.state.input_segments.push_back({seg.a, seg.b, seg.marker, static_cast<int>(s.state.input_segments.size())});
    if (!prebuilt) s.tri.insert_constraint(seg.a, seg.b, seg.marker);
  }
  // The domain follows Triangle's semantics (exterior and holes flagged by flood fill from
  // the hull and the hole seeds, stopping at segments); the whole hull stays triangulated.
  // Assumption 2.2.1(d) (the hull boundary is a union of segments) is not enforced: a
  // circumcenter of a domain triangle that falls beyond the domain's boundary encroaches
  // the boundary segment it crossed (Claim 2.3.1's argument applied to that segment), so it
  // is rejected and the segment split, exactly as at the hull.
  s.state.start_from_input_segments();
  if (!prebuilt) s.tri.mark_domain(input.holes, false);
  return s;
}

}  // namespace drlab::engines
