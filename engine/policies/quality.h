// Which triangles (QUALITY) attacks. Shared pieces: the angles of a triangle and the
// optional size bounds (--max-area, --max-edge) that users of Triangle and CGAL expect;
// the angle tests themselves are in quality_ruppert.h, quality_adaptive.h, quality_chew.h.
// Quality is a measurement, made in floating point; it never decides topology.
#pragma once

#include <algorithm>

#include "engine/kernel/constructions.h"
#include "engine/refine/state.h"

namespace drlab::policies {

struct TriangleView {
  Index v[3];
  Point2 p[3];
  double angle[3];  // angle at corner i, radians
  int min_corner;   // corner of the smallest angle
  [[nodiscard]] double min_angle() const { return angle[min_corner]; }
  static TriangleView make(const Index v[3], const Point2 p[3]) {
    TriangleView t{};
    for (int i = 0; i < 3; ++i) {
      t.v[i] = v[i];
      t.p[i] = p[i];
    }
    for (int i = 0; i < 3; ++i) t.angle[i] = kernel::angle_at(p[i], p[(i + 1) % 3], p[(i + 2) % 3]);
    t.min_corner = 0;
    for (int i = 1; i < 3; ++i) {
      if (t.angle[i] < t.angle[t.min_corner]) t.min_corner = i;
    }
    return t;
  }
};

struct SizeBounds {
  double max_area = 0;  // 0: none
  double max_edge = 0;  // 0: none
  [[nodiscard]] bool too_big(const TriangleView& t) const {
    if (max_area > 0 && kernel::triangle_area(t.p[0], t.p[1], t.p[2]) > max_area) return true;
    if (max_edge > 0) {
      const double m2 = max_edge * max_edge;
      for (int i = 0; i < 3; ++i) {
        if (kernel::squared_distance(t.p[i], t.p[(i + 1) % 3]) > m2) return true;
      }
    }
    return false;
  }
};

struct Verdict {
  bool bad = false;
  int corner = -1;  // the angle that made it bad (or the smallest angle)
};

}  // namespace drlab::policies
