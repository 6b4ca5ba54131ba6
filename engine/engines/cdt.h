// The `cdt` engine: the constrained Delaunay triangulation of the input — every input point,
// every input segment a constrained edge, holes and (unless whole_hull) the exterior removed
// with Triangle's semantics — with no Steiner points: the starting point of every refinement
// engine (§2.3, Figure 4(o)'s picture).
#pragma once

#include "engine/engines/engine.h"

namespace drlab::engines {

EngineRun run_cdt(const Pslg& input, const EngineOptions& options);

}  // namespace drlab::engines
