// Which region an engine meshes: the domain, chosen explicitly (issue #9, README "Domains").
//
//   regions  Triangle's -p semantics: the regions bounded by segments, minus every region
//            that holds a hole seed; the unbounded face is never meshed. drlab's default,
//            what the shared inputs (superior.poly's islands) are written for.
//   hull     the thesis's Ω: the convex hull of the input (§2.2, Assumption 2.2.1(d): its
//            boundary is a union of segments, "typically a rectangle"). The hull's boundary
//            edges that are not segments are made segments (kernel::close_convex_hull,
//            Triangle's -c) and hole seeds are dropped (the thesis has none: every input
//            segment lies inside Ω, meshed on both sides), and counted.
//
// `box_margin` > 0 first surrounds the input by an axis-parallel rectangle (kernel::
// add_bounding_box, the generators' `box`): Figure 30's Lake Superior is the coastline in a
// rectangle ("522 vertices and 522 segments", 518 + 4), meshed whole. With `regions` the
// ring between the rectangle and the outermost segments joins the domain (hole seeds still
// apply); with `hull` the rectangle is Ω.
//
// The PSLG so made is the one the engine meshes and the one a mesh is verified against:
// `drlab mesh` writes it as DIR/domain.poly, so that `drlab verify DIR/domain.poly DIR/mesh`
// needs no domain option and the verifier's own (exact, independent) domain computation
// meets the engine's on the same input.
#pragma once

#include <memory>

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/core/diagnostics.h"
#include "engine/core/enum_table.h"
#include "engine/core/pslg.h"

namespace drlab::mesh {
class Triangulation;
}

namespace drlab::engines {

enum class DomainKind { Regions, Hull };
inline constexpr EnumName<DomainKind> kDomainKindNames[] = {{DomainKind::Regions, "regions"},
                                                            {DomainKind::Hull, "hull"}};

struct DomainSpec {
  DomainKind kind = DomainKind::Regions;
  double box_margin = 0;  // > 0: add the bounding rectangle first; 0: none
  [[nodiscard]] bool changes_input() const { return kind != DomainKind::Regions || box_margin > 0; }
};

struct MeshedPslg {
  Pslg pslg;
  // {"kind", "box_margin" (null: none), "box_points_added", "hull_segments_added",
  //  "holes_ignored"}: docs/run-json.md's `domain`.
  nlohmann::json report;
};

// The PSLG the engine meshes for this choice (the input itself, copied, for plain regions).
// A valid input gives a valid result: the rectangle clears every point (margin > 0), and
// the hull closure adds only edges that meet the input at their ends (kernel/hull.h).
MeshedPslg meshed_pslg(Pslg input, const DomainSpec& spec);

// What the domain of a (validated) PSLG holds, decided by the engine's own triangulation
// (mesh::Triangulation with Triangle's flood fill, engine/mesh/triangulation.h).
struct DomainCheck {
  Diagnostics problems;            // an empty domain, as an input problem naming file:line
  std::size_t domain_triangles = 0;  // in the constrained Delaunay triangulation of the PSLG
  // Segments with the domain on neither side (inside a hole, or between two removed
  // regions): they bound nothing that is meshed, so no engine writes them as output segments
  // and the verifier does not ask for their chains (README "Domains").
  std::size_t segments_outside_domain = 0;
  // The constrained Delaunay triangulation the check built (the PSLG's points and segments,
  // in order, the domain marked as the refinement engines mark it); null when the check
  // stopped before building it. drlab mesh hands it to the engine (EngineOptions::prebuilt_cdt)
  // so that the same triangulation is not built twice (7 % of meshing a 50,000-vertex coastline).
  std::shared_ptr<mesh::Triangulation> cdt;
};

// An empty domain is an input error (exit 2; README "The contract"): every point on one line
// (fewer than three points included), no region bounded by segments (a bare point set or an
// open polyline under `regions`), or hole seeds that remove every region. `where` gives the
// lines: the input's SourceMap serves for the PSLG meshed_pslg made of it, whose points,
// segments and holes begin with the input's, in order.
DomainCheck check_domain(const Pslg& pslg, const SourceMap& where);

// The checks drlab mesh applies to the input it reads, for a PSLG read from another kind of file
// (the input embedded in a reproducer, drlab verify --reproducer): exact validation
// (kernel::validate_pslg: duplicate points, crossing segments, ...) and, when that passes, a
// non-empty domain (check_domain), every problem at the lines of `where`. Empty: usable.
Diagnostics input_problems(const Pslg& pslg, const SourceMap& where);

}  // namespace drlab::engines
