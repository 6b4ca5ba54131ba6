// Which triangles (QUALITY) attacks. Shared pieces: the angles of a triangle and the
// optional size bounds (--max-area, --max-edge) that users of Triangle and CGAL expect;
// the angle tests themselves are in quality_ruppert.h, quality_adaptive.h, quality_chew.h.
// Quality is a measurement, made in floating point; it never decides topology.
#pragma once

#include <algorithm>
#include <cassert>

#include "engine/kernel/constructions.h"
#include "engine/kernel/predicates.h"
#include "engine/state/refine_state.h"

namespace drlab::policies {

// A triangle as the quality policies see it. Its angles (atan2, radians) are computed
// only when asked for: most triangles the loop examines are good, and angle_below() settles
// those with a filtered cosine comparison that gives the same answer as the atan2 value
// (kernel::compare_angle), so the policies' decisions are those of the exact-as-computed
// angles at a fraction of the cost.
struct TriangleView {
  Index v[3];
  Point2 p[3];
  static TriangleView make(const Index v[3], const Point2 p[3]) {
    TriangleView t{};
    for (int i = 0; i < 3; ++i) {
      t.v[i] = v[i];
      t.p[i] = p[i];
    }
    return t;
  }
  // Is the angle at corner i below the bound?
  [[nodiscard]] bool angle_below(int i, const kernel::AngleBound& bound) const {
    return kernel::compare_angle(p[i], p[(i + 1) % 3], p[(i + 2) % 3], bound) < 0;
  }
  // Sign of |edge opposite x|^2 - |edge opposite y|^2 (x != y), exactly. The two edges share
  // the third corner m: they are (m, y) and (m, x), so this is one filtered distance
  // comparison from m (kernel::compare_distance).
  [[nodiscard]] kernel::Sign compare_opposite_edges(int x, int y) const {
    assert(x != y && x >= 0 && x < 3 && y >= 0 && y < 3);
    const int m = 3 - x - y;
    return kernel::compare_distance(p[m], p[y], p[x]);
  }
  // The corner opposite the shortest edge, decided exactly (the first of exactly equal ones):
  // by the law of sines the corner of the smallest angle, which is what the event log names as
  // `short_edge` and the replay re-derives with no tolerance. The atan2 values of min_corner()
  // can misorder two edges whose lengths differ by less than their rounding.
  [[nodiscard]] int shortest_edge_corner() const {
    int m = 0;
    for (int i = 1; i < 3; ++i) {
      if (compare_opposite_edges(i, m) == kernel::Sign::Negative) m = i;
    }
    return m;
  }
  // The angle at corner i.
  [[nodiscard]] double angle(int i) const { return angles()[i]; }
  // The corner of the smallest angle (the first of equal ones).
  [[nodiscard]] int min_corner() const {
    const double* a = angles();
    int m = 0;
    for (int i = 1; i < 3; ++i) {
      if (a[i] < a[m]) m = i;
    }
    return m;
  }
  [[nodiscard]] double min_angle() const { return angle(min_corner()); }

 private:
  const double* angles() const {
    if (!have_angles_) {
      for (int i = 0; i < 3; ++i) angle_[i] = kernel::angle_at(p[i], p[(i + 1) % 3], p[(i + 2) % 3]);
      have_angles_ = true;
    }
    return angle_;
  }
  mutable double angle_[3] = {0, 0, 0};  // a cache of the atan2 values, filled on first use
  mutable bool have_angles_ = false;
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

// What the engine's options give the policies: κ (κ̂), the size bounds, Chew's h. Each
// policy that needs them is built by its static from(params).
struct PolicyParams {
  kernel::AngleBound kappa{0};
  SizeBounds size;
  double h = 0;
  kernel::DiametralDisc disc = kernel::DiametralDisc::Open;
  // The shell splits' unit U (engine/policies/split_shells.h): shells at distances U 2^k from
  // the input endpoint. 1 (absolute powers of two) unless EngineOptions::shell_unit says so.
  double shell_unit = 1;
};

struct Verdict {
  bool bad = false;
  // For a bad triangle: the corner whose angle made it bad, or -1 for "its smallest angle"
  // (resolved with TriangleView::shortest_edge_corner() only when the event log asks for it).
  int corner = -1;
};

}  // namespace drlab::policies
