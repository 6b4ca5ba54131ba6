// Validation of an input PSLG against Assumption 2.2.1 (and the glossary's definition):
// segments meet at most at a common endpoint, every segment endpoint is an input point,
// and input points meet segments only at their ends. Every geometric decision is made by
// the exact predicates of predicates.h (orient2d, classify, in_segment_interior); there is
// no epsilon and no raw floating-point geometric test, so a PSLG that validates is a PSLG
// for exact arithmetic, whatever the coordinates.
//
// Problems are reported, not thrown: each names the file and the line of the offending
// item (from the SourceMap; 0 when unknown, e.g. for a PSLG built in memory; a problem at a
// point names the file the points came from, the .node beside a .poly whose vertex section
// is empty) and the items
// involved, numbered as in the file (first_index-based):
//   "file.poly:40: segment 7 (vertices 3-9) crosses segment 12 (vertices 5-6, line 45)"
// The order is deterministic: by kind of problem, in the order listed below, then by item.
//   1. inconsistent Pslg arrays (markers, attributes)
//   2. non-finite vertex coordinates
//   3. non-finite hole and region seeds
//   4. segments with an endpoint that does not exist, or of zero length (in segment order)
//   5. duplicate points (same coordinates)
//   6. duplicate segments (same two vertices)
//   7. crossing, touching and overlapping segments
//   8. input points inside a segment's interior
//   9. hole seeds on a segment or at an input point (the side they remove is undefined)
// Candidate pairs for 7 and 8 come from Boost.Geometry R-trees over bounding boxes (exact:
// a box is a min/max of coordinates, no arithmetic), so 50,000 segments take milliseconds.
#pragma once

#include "engine/core/budget.h"
#include "engine/core/diagnostics.h"
#include "engine/core/pslg.h"

namespace drlab::kernel {

// Every problem of g, up to the Diagnostics cap (beyond it, problems are only counted).
// An empty result means g is a valid PSLG. `where.file` names the file in messages;
// when empty, "<in-memory PSLG>" is used.
//
// With a deadline set, the pair tests of 7 and 8 (quadratic in the worst case: a fan of n
// spokes puts n^2/4 segment pairs in overlapping boxes) check it every few thousand
// predicate calls and throw TimeBudgetExceeded("validate") once it has passed, so the
// command's --time-limit covers validation (README, "The contract").
Diagnostics validate_pslg(const Pslg& g, const SourceMap& where = SourceMap{}, const Deadline& deadline = Deadline{});

}  // namespace drlab::kernel
