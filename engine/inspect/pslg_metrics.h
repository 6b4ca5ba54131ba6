// Descriptive measurements of an input PSLG, for `drlab info`. They live above the kernel
// (engine/inspect/, library drlab_inspect), which keeps the predicates and constructions
// only: this layer uses the kernel's exact predicates and adds nothing the engine decides
// on. These are reported
// numbers, not decisions: angles and distances are computed in double (atan2, hypot) and
// nothing in the engine branches on them. Validation (validate.h) is what decides whether
// an input is acceptable; on an invalid PSLG these measurements skip the items validation
// would reject (missing or non-finite endpoints, zero-length segments) and still return.
//
// The JSON object of `drlab info`, schema "drlab.info/3" (consumers should ignore unknown
// fields). pslg_info returns the measurements; drlab info puts them in the envelope of
// engine/core/envelope.h beside "input", the path as given, and adds "assumptions", the
// verifier's classification of the thesis's input assumptions (verify/hypotheses/assumptions.h; not
// computed here: engine/inspect does not depend on the verifier). Version 2: the provenance
// block became the envelope's "context". Version 3: the "assumptions" block.
//   "schema"          "drlab.info/3"
//   "context"         engine/core/envelope.h
//   "input"           the input path as given
//   "first_index"     numbering of every vertex/segment id below: as in the file (0 or 1)
//   "points"          number of input points
//   "segments"        number of input segments
//   "holes"           number of hole seeds
//   "regions"         number of regional attribute / area constraint seeds
//   "attributes_per_point", "point_markers", "segment_markers"
//                     what else the file carries (an int and two booleans)
//   "bounding_box"    {"xmin","ymin","xmax","ymax"} over the finite points; null if none
//   "min_input_angle" theta*, the smallest angle between two segments sharing an endpoint
//                     (whichever side it faces: the thesis meshes the convex hull):
//                     {"degrees": in [0, 180], "vertex": the shared endpoint,
//                      "segments": [s, t], the two segments}; null when no vertex has
//                     two segments
//   "min_domain_angle"
//                     the smallest corner of the domain, i.e. of the region Triangle meshes:
//                     the faces of the PSLG minus the unbounded exterior and minus every face
//                     holding a hole seed, each corner measured inside its face, in (0, 360)
//                     degrees; same shape as "min_input_angle", null when no corner is in the
//                     domain. It differs from theta* where the smallest angle faces a hole or
//                     the outside: A.poly has theta* 45.38 (its triangular hole) but smallest
//                     domain corner 90; face.poly 26.57 (an eye) against 94.8. The figures in
//                     shared/data/PROVENANCE.md are this measure. Corners are found by tracing
//                     the faces; which face contains a point is decided exactly (orient2d).
//   "max_degree"      {"degree": the largest number of segments at one vertex,
//                      "vertex": the (first) vertex with it, null when there are no segments}
//   "min_feature_distance"
//                     the smallest distance between disjoint features: over pairs of
//                     distinct vertices and over (vertex, segment) pairs where the vertex
//                     is not an endpoint of the segment (two segments that do not meet are
//                     as far apart as an endpoint of one from the other, since valid
//                     segments do not cross):
//                     {"distance", "kind": "vertex-vertex" | "vertex-segment",
//                      "vertex": v, and "other_vertex": w or "segment": s}; null when
//                     there is no such pair (fewer than two points)
//   "assumptions"     (added by drlab info, not by pslg_info) verify/hypotheses/assumptions.h:
//                     {"theta_star_deg", "theta_star", "max_degree", "assumptions": [one object
//                      per assumption with "name", "holds", "exact", "parts"], "theorems"};
//                     README.md "Input assumptions"
#pragma once

#include <nlohmann/json.hpp>

#include "engine/core/pslg.h"

namespace drlab::inspect {

inline constexpr const char* kInfoSchema = "drlab.info/3";

// The measurements (every field above but "schema", "context" and "input").
nlohmann::json pslg_info(const Pslg& g);
// pslg_info(g)["min_input_angle"] alone (what drlab mesh needs for θ*), without the other
// measurements: the feature distances are an R-tree query per point, a tenth of a meshing run
// on a 50,000-vertex coastline.
nlohmann::json pslg_min_input_angle(const Pslg& g);

// The order of the rotation system the faces are traced with: whether the direction from
// `from` to `a` comes strictly before the direction from `from` to `b` counter-clockwise,
// starting just past (-1, 0) -- atan2's range (-pi, pi] -- decided exactly (coordinate
// comparisons and the kernel's orient2d), never by atan2 of rounded differences. a and b
// differ from `from`; equal directions are not ordered (false both ways).
bool direction_before(const Point2& from, const Point2& a, const Point2& b);

}  // namespace drlab::inspect
