// Rebuilds a refinement engine's mesh from its event log alone: the same setup as the
// engine (setup_refinement), then every committed point in logged order — splits with
// Triangulation::split_edge on the logged subsegment, circumcenters with insert. Because
// the triangulation is a deterministic function of its operation sequence, the result
// equals the engine's output exactly; a logged id that does not match the id the replay
// assigns is reported as an error (the log does not belong to this input).
#pragma once

#include <string>

#include "engine/core/pslg.h"

namespace drlab::engines {

struct ReplayResult {
  TriMesh mesh;
  std::size_t committed = 0;  // points re-inserted
  std::size_t rejected = 0;   // logged rejected circumcenters (nothing to insert)
};

// Throws InputError naming the events file and line for a malformed or mismatched log.
ReplayResult replay_events(const Pslg& input, const std::string& events_path, bool whole_hull);

}  // namespace drlab::engines
