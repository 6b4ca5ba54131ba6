// The setup every refinement engine (engine/engines/registry.cpp) shares with `drlab replay`.
#pragma once

#include "engine/engines/engine.h"
#include "engine/mesh/triangulation.h"
#include "engine/state/refine_state.h"

namespace drlab::engines {

// The starting point of every refinement run: the constrained Delaunay triangulation of
// the whole convex hull with the input segments, the domain flagged (Triangle's
// semantics), each input segment its own current segment. Replay rebuilds exactly this before re-inserting the logged points.
struct RefinementSetup {
  mesh::Triangulation tri;
  state::RefineState state;
};
// With `prebuilt` (check_domain's triangulation of this very PSLG, EngineOptions::prebuilt_cdt)
// its triangulation is moved in instead of built again.
RefinementSetup setup_refinement(const Pslg& input, const std::shared_ptr<mesh::Triangulation>& prebuilt = nullptr);

}  // namespace drlab::engines
