// Triangle's conventions for the labels of an output mesh: the input's vertex attributes and
// boundary markers flow through to mesh.node (and mesh.poly's segments keep their input
// segment's marker, which the engines do already). Engines work on geometry only; `drlab
// mesh` and `drlab replay` apply this to what an engine returns, so the engines' own output
// (tests/engines/golden) is unchanged.
//
// The rules, as Triangle (triangle.c, "Boundary markers" and "-p" of its documentation):
//  - an output vertex at an input point keeps that point's attributes, and its marker when
//    the marker is nonzero; a zero-marked input point at the end of a marked input segment
//    takes that segment's marker (the first in the input's order);
//  - a new vertex on a segment (a split, an augmenting point) takes the marker of the
//    segment it splits, and attributes interpolated linearly between that input segment's
//    endpoints; every output segment gets the marker of the input segment it is part of
//    (the cgal peer returns some without one);
//  - a new vertex inside the domain gets marker 0 and attributes interpolated linearly in
//    the triangle of the input's constrained Delaunay triangulation that contains it
//    (Triangle interpolates in the triangle that held the vertex when it was inserted, so
//    its values inside the domain may differ; on segments they agree).
// Markers are written when the input has point or segment markers, attributes when it has
// attributes; an input with neither gets a mesh without either, as before.
#pragma once

#include "engine/core/pslg.h"

namespace drlab::engines {

// `input` is the PSLG the engine meshed (domain applied); `mesh` its output.
void carry_input_labels(const Pslg& input, TriMesh& mesh);

}  // namespace drlab::engines
