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
  s.state.vertices.assign(input.points.size(), state::VertexInfo{});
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
