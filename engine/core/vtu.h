// VTK's XML unstructured grid (.vtu) for ParaView and meshio (issue #13, requirement 6): the
// mesh's triangles with, per triangle, its minimum angle in degrees ("min_angle_deg", a double
// computed with atan2: a picture's colouring, not a certificate) and, per vertex, the kind of
// operation that committed it ("vertex_kind", an Int32 code; the legend is kVtuKindCodes, in
// the file's own comment and docs/run-json.md). ASCII, so that a reader can diff it.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab {

// The codes of "vertex_kind": index in this list (unknown names: -1). New kinds go at the end,
// so that the codes files already written use keep their meaning.
inline constexpr std::string_view kVtuKindCodes[] = {"input",        "augment", "presplit", "midpoint", "segment-offcenter",
                                                     "circumcenter", "steiner", "offcenter"};

// Writes `mesh` as a .vtu; `kinds` has one name per mesh point (or is empty: every code -1).
void write_vtu(std::ostream& os, const TriMesh& mesh, const std::vector<std::string>& kinds);

}  // namespace drlab
