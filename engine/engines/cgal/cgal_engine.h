// The reference peer: CGAL's Delaunay_mesher_2 (Shewchuk's cluster algorithm on CGAL's
// constrained Delaunay triangulation). The only place that includes CGAL's mesher.
#pragma once

#include "engine/engines/engine.h"

namespace drlab::engines {

EngineRun run_cgal(const Pslg& input, const EngineOptions& options);

}  // namespace drlab::engines
