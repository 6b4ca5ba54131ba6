// Üngör's off-centers (A. Üngör, "Off-centers: a new type of Steiner points for computing
// size-optimal quality-guaranteed Delaunay triangulations", LATIN 2004; Computational
// Geometry 42, 2009), the point Triangle 1.6 inserts by default (findcircumcenter with
// `offconstant`). For a bad triangle with shortest edge pq the candidates lie on the
// bisector of pq, on the triangle's side: its circumcenter c, and the off-center o at
// distance k |pq| from pq's midpoint, where the triangle p q o has the angle
// 2 arctan(1 / (2k)) at o. Üngör takes k = cot(κ/2) / 2, so that p q o has exactly the angle κ at o
// and two angles of 90° - κ/2; Triangle takes 0.95 of that (its 0.475 cot(κ/2)), so that p q o
// is a little better than the bound (at κ = 20.7°: 21.76° at o) and is not attacked again
// for rounding. The point inserted is whichever of o and c is nearer to p: the off-center
// when the triangle is so skinny that its circumcenter lies beyond o, else the circumcenter.
// So every point is a circumcenter or a point of the segment from the shortest edge's midpoint
// to it. Üngör proves that Delaunay refinement with off-centers keeps Ruppert's guarantee
// (termination with no angle below κ, for the same κ and input angles as Ruppert's algorithm)
// and its size optimality, with fewer points in practice; the engine row records that
// guarantee (AngleGuarantee::Ruppert), and `drlab verify --min-angle κ` checks its angle bound.
//
// The construction is the documented one, in doubles, as Triangle computes it: the shortest
// edge chosen with Triangle's strict comparisons, the circumcenter as
// kernel::circumcenter (relative to a corner), the off-center relative to the shortest
// edge's first endpoint; `drlab verify`'s replay re-derives it (verify/events/event_replay.cpp).
#pragma once

#include <cmath>

#include "engine/kernel/constructions.h"
#include "engine/policies/quality.h"

namespace drlab::policies {

struct OffCenterPoint {
  static constexpr const char* kName = "offcenter";
  static constexpr state::VertexKind kKind = state::VertexKind::OffCenter;
  // Triangle's factor on Üngör's distance: 0.475 = 0.95 x 0.5.
  static constexpr double kTriangleFactor = 0.95;
  double k = 0;  // the off-center's distance from the shortest edge's midpoint, over |pq|

  static OffCenterPoint from(const PolicyParams& p) { return OffCenterPoint{offcenter_constant(p.kappa.radians)}; }
  // 0.475 cot(κ/2), written as Triangle computes it: 0.475 sqrt((1 + cos κ) / (1 - cos κ)).
  static double offcenter_constant(double kappa_radians) {
    const double c = std::cos(kappa_radians);
    return c >= 1 ? 0 : 0.5 * kTriangleFactor * std::sqrt((1.0 + c) / (1.0 - c));
  }

  [[nodiscard]] Point2 choose(const TriangleView& t) const { return offcenter(t.p[0], t.p[1], t.p[2], k); }

  // The point for the counter-clockwise triangle (a, b, c) (the loop's triangles are).
  static Point2 offcenter(const Point2& a, const Point2& b, const Point2& c, double k) {
    const Point2 cc = kernel::circumcenter(a, b, c);
    if (!(k > 0) || !std::isfinite(cc.x) || !std::isfinite(cc.y)) return cc;
    // Triangle's names: origin o = a, destination d = b, apex = c.
    const double xdo = b.x - a.x, ydo = b.y - a.y, xao = c.x - a.x, yao = c.y - a.y;
    const double dodist = xdo * xdo + ydo * ydo, aodist = xao * xao + yao * yao;
    const double dadist = (b.x - c.x) * (b.x - c.x) + (b.y - c.y) * (b.y - c.y);
    const double dx = cc.x - a.x, dy = cc.y - a.y;  // the circumcenter relative to a
    if (dodist < aodist && dodist < dadist) {       // shortest edge ab: the point a + (0.5 d - k perp)
      const double ox = 0.5 * xdo - k * ydo, oy = 0.5 * ydo + k * xdo;
      if (ox * ox + oy * oy < dx * dx + dy * dy) return {a.x + ox, a.y + oy};
    } else if (aodist < dadist) {  // shortest edge ca
      const double ox = 0.5 * xao + k * yao, oy = 0.5 * yao - k * xao;
      if (ox * ox + oy * oy < dx * dx + dy * dy) return {a.x + ox, a.y + oy};
    } else {  // shortest edge bc, relative to b
      const double ox = 0.5 * (c.x - b.x) - k * (c.y - b.y), oy = 0.5 * (c.y - b.y) + k * (c.x - b.x);
      const double ex = dx - xdo, ey = dy - ydo;  // the circumcenter relative to b
      if (ox * ox + oy * oy < ex * ex + ey * ey) return {b.x + ox, b.y + oy};
    }
    return cc;
  }
};

}  // namespace drlab::policies
