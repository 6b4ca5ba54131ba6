// The verifier's Boost.Geometry R-tree vocabulary, shared by its spatial queries (verify/lfs/lfs.h,
// verify/theorems/theorems.h): plain double boxes used only to choose candidates, never to decide; every
// decision on a candidate is exact. Kept apart from engine/kernel's own (the verifier shares
// no geometric code with the engine).
#pragma once

#include <algorithm>
#include <cmath>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "engine/core/pslg.h"

namespace drlab::verify::rtree {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;

inline BBox box_of(const Point2& a, const Point2& b) {
  return BBox(BPoint(std::min(a.x, b.x), std::min(a.y, b.y)), BPoint(std::max(a.x, b.x), std::max(a.y, b.y)));
}

// The square [x - r, x + r]^2 with its corners rounded outward by one ulp, so that it contains
// the exact square: a feature whose box misses it is farther than r from x.
inline BBox outward_window(const Point2& x, double r) {
  return BBox(BPoint(std::nextafter(x.x - r, -HUGE_VAL), std::nextafter(x.y - r, -HUGE_VAL)),
              BPoint(std::nextafter(x.x + r, HUGE_VAL), std::nextafter(x.y + r, HUGE_VAL)));
}

}  // namespace drlab::verify::rtree
