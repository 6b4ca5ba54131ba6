// The reference peer: CGAL's Delaunay_mesher_2 (Shewchuk's cluster algorithm on CGAL's
// constrained Delaunay triangulation). The only place that includes CGAL's mesher.
#pragma once

#include "engine/engines/engine.h"

namespace drlab::engines {

// How long the parent waits beyond the time budget for the child to send its result (it
// checks the budget itself every 64 steps and then sends the mesh) before killing it.
inline constexpr double kPeerGraceS = 1.0;

// Runs CGAL's mesher in a child process (see cgal_engine.cpp); a crash, an exception, a
// memory runaway or an overrun of the time budget ends the run with RunStatus::PeerFailed.
EngineRun run_cgal(const Pslg& input, const EngineOptions& options);

}  // namespace drlab::engines
