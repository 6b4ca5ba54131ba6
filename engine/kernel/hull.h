// The convex hull of an input's points and the PSLG whose hull boundary is a union of
// segments. The thesis meshes Ω, the convex hull of the input, and assumes its boundary
// is made of input segments (Assumption 2.2.1(d)); Triangle's -c switch does the same to a
// PSLG ("the whole convex hull of the PSLG should be triangulated"). `mesh --convex-hull`
// applies it, so that a figure given as bare segments (the failure inputs of §2.4) can be
// meshed as the thesis states it, without a surrounding box that changes the picture.
#pragma once

#include <vector>

#include "engine/core/pslg.h"

namespace drlab::kernel {

// The input points on the boundary of their convex hull, counter-clockwise from the
// lexicographically smallest, *including* points in the relative interior of hull edges
// (decided exactly with orient2d). Empty when the points are fewer than three or all
// collinear (the hull then has no interior to mesh).
std::vector<Index> convex_hull_boundary(const std::vector<Point2>& points);

struct HullClosure {
  Pslg pslg;              // the input with the missing hull edges appended as segments
  std::size_t added = 0;  // how many segments were appended
};

// Appends every edge between consecutive hull-boundary points that is not already an
// input segment, with boundary marker `marker` (Triangle marks hull segments 1; the
// result then carries segment markers). On a
// valid PSLG the result is valid: such an edge meets the input only at its endpoints, since
// any other input point on it would be a hull-boundary point between them, and an input
// segment along the hull boundary joins consecutive boundary points.
HullClosure close_convex_hull(const Pslg& input, int marker = 1);

// Appends an axis-parallel rectangle (4 points, 4 segments of marker 0, counter-clockwise)
// around the current points: their bounding box grown by margin * D on every side, where D is
// the larger side of that bounding box (1 if the points are a single point). The thesis's
// Lake Superior (Figure 30, "522 vertices and 522 segments") is the coastline in such a
// rectangle. margin >= 0.75 keeps every box vertex outside the diametral disc of every
// segment inside (a segment of length l has its disc within l/2 <= D*sqrt(2)/2 of the
// bounding box); any margin > 0 keeps the rectangle clear of every point. The generators'
// `box` and `drlab mesh --box` both call this.
void add_bounding_box(Pslg& g, double margin);

}  // namespace drlab::kernel
