// The domain of a PSLG, computed from the input alone (never from the mesh), in exact
// arithmetic: the faces of the planar graph of input segments, which of them Triangle
// would mesh, and their total area.
//
// Faces are traced with the face on the left of each directed segment: at vertex v,
// arriving from u, leave along the segment that comes first clockwise from v->u (the
// neighbours of v are sorted counter-clockwise by an exact comparator: half-plane first,
// then orientation). Every bounded face yields one counter-clockwise walk (positive
// area); every connected component also yields one walk of area <= 0, its outer
// boundary (zero for a tree). A component's outer walk is a hole in the innermost
// positive walk of another component that contains it strictly (exact point-in-polygon),
// or lies in the unbounded face.
//
// Domain (Triangle's -p semantics, Assumption 2.2.1): every bounded face, minus each
// face that contains a hole seed (a seed removes the region bounded by segments that
// contains it); the unbounded face is never meshed. The input is assumed to satisfy
// Assumption 2.2.1 (a)-(c); crossings are not searched for, but a component touching
// another, a seed on a segment, duplicate or zero-length segments and coincident points
// are detected and reported as input problems.
#pragma once

#include <string>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/exact.h"

namespace drlab::verify {

struct InputDomain {
  static constexpr int kUnbounded = -1;  // face id of the unbounded face
  static constexpr int kOnSegment = -2;  // a hole seed on a segment or vertex

  // Input point -> first input point with the same coordinates (exact match).
  std::vector<Index> canonical;
  // Per input segment: canonical endpoints; usable = distinct, in range, finite.
  struct Seg {
    Index a = kNoIndex, b = kNoIndex;
    bool usable = false;
    int left_face = kUnbounded;   // face on the left of a -> b
    int right_face = kUnbounded;  // face on the left of b -> a
  };
  std::vector<Seg> segments;

  struct Face {
    int outer_walk = -1;             // index into walk_area2
    std::vector<int> inner_walks;    // component outer walks nested directly inside
    Rational area2;                  // twice the face's area (outer + inner walks)
    bool has_hole_seed = false;
    bool in_domain = false;
  };
  std::vector<Face> faces;
  std::vector<Rational> walk_area2;  // twice the signed area of each traced walk
  std::vector<int> hole_face;        // per hole seed: face id, kUnbounded or kOnSegment

  Rational domain_area2;             // twice the domain's area
  Rational sum_squared_lengths;      // sum over usable segments of |s|^2
  std::vector<std::string> problems; // input problems found (capped)
};

InputDomain build_input_domain(const Pslg& input);

// Exact point-in-polygon for a closed walk of points: the winding number of the walk
// around p, and whether p lies on the walk itself.
struct WindingResult {
  int winding = 0;
  bool on_boundary = false;
};
WindingResult winding_number(const std::vector<Point2>& walk, const Point2& p);

}  // namespace drlab::verify
