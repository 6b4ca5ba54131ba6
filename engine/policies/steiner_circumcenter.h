// The point (QUALITY) proposes for a bad triangle: its circumcenter (§2.3: "attempt to
// commit the circumcenter p of the triangle"). The Steiner point is a policy so that another
// rule — Üngör's off-centers of triangles, say — is one new header of this shape:
//
//   struct X { static constexpr const char* kName; static constexpr state::VertexKind kKind;
//              Point2 choose(const TriangleView&) const; };
//
// The loop treats a non-finite result as the precision floor (the triangle is too small or
// too flat for its point to be represented).
#pragma once

#include "engine/kernel/constructions.h"
#include "engine/policies/quality.h"

namespace drlab::policies {

struct CircumcenterPoint {
  static constexpr const char* kName = "circumcenter";
  static constexpr state::VertexKind kKind = state::VertexKind::Circumcenter;
  [[nodiscard]] Point2 choose(const TriangleView& t) const { return kernel::circumcenter(t.p[0], t.p[1], t.p[2]); }
};

}  // namespace drlab::policies
