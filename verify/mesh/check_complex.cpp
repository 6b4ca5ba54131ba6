#include "verify/mesh/verifier.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace drlab::verify::basic {

// =========================================================================================
// complex: everything but the domain coverage, which needs the chains
// =========================================================================================

void Verifier::complex_local() {
  const std::size_t T = mesh_.triangles.size();

  Part indices{"indices", "corner indices in range and distinct, coordinates finite"};
  for (Index t = 0; t < T; ++t) {
    if (!topo_.triangle_valid(t)) indices.add([&] { return triangle_json(t); });
  }
  std::size_t nonfinite = 0;
  for (Index v = 0; v < P_.size(); ++v) nonfinite += !topo_.vertex_finite(v);
  indices.extra["non_finite_vertices"] = nonfinite;
  complex_parts_.push_back(std::move(indices));

  Part orientation{"orientation", "every triangle strictly counter-clockwise (exact orientation)"};
  std::size_t cw = 0, degenerate = 0;
  for (Index t = 0; t < T; ++t) {
    if (orient_[t] == 2 || orient_[t] > 0) continue;
    (orient_[t] < 0 ? cw : degenerate) += 1;
    orientation.add([&] {
      json w = triangle_json(t);
      w["orientation"] = orient_[t] < 0 ? "clockwise" : "degenerate";
      return w;
    });
  }
  orientation.extra["clockwise"] = cw;
  orientation.extra["degenerate"] = degenerate;
  complex_parts_.push_back(std::move(orientation));

  Part edges{"edges", "every edge in at most two triangles, and in opposite directions when in two"};
  std::size_t interior = 0, boundary = 0;
  for (const auto& e : topo_.edges()) {
    if (e.kind == MeshTopology::EdgeKind::Interior) ++interior;
    if (e.kind == MeshTopology::EdgeKind::Boundary) ++boundary;
    if (e.kind == MeshTopology::EdgeKind::SameDirection || e.kind == MeshTopology::EdgeKind::NonManifold) {
      edges.add([&] {
        json w = edge_json(e.u, e.v);
        w["triangles_using_it"] = e.uses;
        w["problem"] = e.kind == MeshTopology::EdgeKind::SameDirection ? "two triangles use it in the same direction"
                                                                       : "more than two triangles";
        return w;
      });
    }
  }
  edges.extra["interior_edges"] = interior;
  edges.extra["boundary_edges"] = boundary;
  complex_parts_.push_back(std::move(edges));

  // Vertex fans. Around v the triangles are ordered by adjacency (ccw / cw through shared
  // edges); each triangle turns the direction from v by an angle in (0, pi) (it is
  // counter-clockwise). The number of turns is counted exactly: a step from a direction
  // in the lower half-plane [pi, 2 pi) to one in the upper half-plane [0, pi) is the only
  // way to pass angle 0 with a turn below pi, and half-planes are decided by comparing
  // coordinates, so no arithmetic is involved at all.
  Part fans{"vertex_fans",
            "interior vertices: the fan winds exactly once around the vertex; boundary vertices: each fan "
            "turns less than once; never a closed fan together with another fan"};
  std::size_t interior_vertices = 0, boundary_vertices = 0, pinch_vertices = 0, skipped = 0;
  std::vector<std::uint8_t> seen(3 * T, 0);
  std::vector<Index> fan;
  for (Index v = 0; v < P_.size(); ++v) {
    if (!topo_.vertex_used(v)) continue;
    const Point2& pv = P_[v];
    const std::size_t deg = static_cast<std::size_t>(topo_.out_end(v) - topo_.out_begin(v));
    int cycles = 0, chains = 0;
    bool bad = false, unchecked = false;
    int worst_wraps = 0;
    for (const Index* it = topo_.out_begin(v); it != topo_.out_end(v); ++it) {
      if (seen[*it]) continue;
      // Rewind clockwise to the start of the fan (or detect that it is closed).
      Index start = *it;
      bool closed = false;
      for (std::size_t steps = 0; steps <= deg; ++steps) {
        const Index c = topo_.cw(start);
        if (c == kNoIndex) break;
        if (c == *it) {
          closed = true;
          break;
        }
        start = c;
      }
      if (closed) start = *it;
      fan.clear();
      Index h = start;
      do {
        seen[h] = 1;
        fan.push_back(h);
        h = topo_.ccw(h);
      } while (h != kNoIndex && h != start && fan.size() <= deg);
      closed = closed && h == start;
      (closed ? cycles : chains) += 1;

      bool all_ccw = true;
      int wraps = 0;
      for (Index f : fan) {
        all_ccw = all_ccw && orient_[MeshTopology::triangle_of(f)] == 1;
        const bool from_upper = exact::upper_half(pv, P_[topo_.dest(f)]);
        const bool to_upper = exact::upper_half(pv, P_[third(f)]);
        wraps += (!from_upper && to_upper);
      }
      if (!all_ccw) {
        unchecked = true;  // a turn is not known to be below pi; the orientation part fails
        continue;
      }
      worst_wraps = std::max(worst_wraps, wraps);
      if (closed) {
        if (wraps != 1) bad = true;
      } else if (wraps >= 2) {
        bad = true;
      } else if (wraps == 1) {
        // Total turn = 2 pi + angle(last) - angle(first): below one turn iff the last
        // direction comes strictly before the first one in angular order.
        const Point2& first = P_[topo_.dest(fan.front())];
        const Point2& last = P_[third(fan.back())];
        const bool uf = exact::upper_half(pv, first), ul = exact::upper_half(pv, last);
        const bool before = (ul != uf) ? ul : exact::orient(pv, last, first) > 0;
        if (!before) bad = true;
      }
    }
    if (unchecked) ++skipped;
    if (cycles >= 1 && cycles + chains >= 2) bad = true;
    if (cycles == 1 && chains == 0) ++interior_vertices;
    if (cycles == 0) ++boundary_vertices;
    if (cycles == 0 && chains >= 2) ++pinch_vertices;
    if (bad) {
      fans.add([&] {
        json w = vertex_json(v);
        w["closed_fans"] = cycles;
        w["open_fans"] = chains;
        w["max_turns"] = worst_wraps;
        return w;
      });
    }
  }
  fans.extra["interior_vertices"] = interior_vertices;
  fans.extra["boundary_vertices"] = boundary_vertices;
  fans.extra["pinch_vertices"] = pinch_vertices;
  fans.extra["vertices_with_non_ccw_triangles"] = skipped;
  complex_parts_.push_back(std::move(fans));

  Part dups{"duplicate_vertices", "no two vertices of triangles at the same point"};
  {
    // Each used vertex whose coordinates an earlier used vertex has, with the first such
    // vertex, in vertex order: found by sorting (coordinates' bits, index) instead of a hash
    // map of every vertex.
    std::vector<std::pair<std::pair<std::uint64_t, std::uint64_t>, Index>> keyed;
    keyed.reserve(P_.size());
    for (Index v = 0; v < P_.size(); ++v) {
      if (topo_.vertex_used(v)) keyed.push_back({{bits(P_[v].x), bits(P_[v].y)}, v});
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::pair<Index, Index>> repeats;  // (vertex, the first vertex at its point)
    for (std::size_t i = 1, g = 0; i < keyed.size(); ++i) {  // g: start of i's group
      if (keyed[i].first != keyed[g].first) {
        g = i;
        continue;
      }
      repeats.emplace_back(keyed[i].second, keyed[g].second);
    }
    std::sort(repeats.begin(), repeats.end());
    for (const auto& [v, earlier] : repeats) {
      const Index vv = v, ee = earlier;  // not structured bindings in the lambda (clang < 16, P1091)
      dups.add([&] { return json::array({vertex_json(ee), vertex_json(vv)}); });
    }
  }
  complex_parts_.push_back(std::move(dups));

  // A vertex in the relative interior of an interior edge would make the triangles
  // overlap (caught by the coverage argument); on a boundary edge it need not, so test it.
  Part tj{"t_junctions", "no vertex of a triangle in the relative interior of a boundary edge"};
  for (const auto& e : topo_.edges()) {
    if (e.kind != MeshTopology::EdgeKind::Boundary) continue;
    const Point2& a = P_[e.u];
    const Point2& b = P_[e.v];
    const Box box = segment_box(a, b);
    grid_used_->for_each_in_box(box.xlo, box.xhi, box.ylo, box.yhi, [&](Index p) {
      const Point2& q = P_[p];
      if (p == e.u || p == e.v || q == a || q == b) return;
      if (q.x < box.xlo || q.x > box.xhi || q.y < box.ylo || q.y > box.yhi) return;
      // Collinear and inside the closed bounding box, and not an endpoint: strictly inside.
      if (exact::orient(a, b, q) == 0) {
        tj.add([&] {
          json w = edge_json(e.u, e.v);
          w["vertex_inside"] = vertex_json(p);
          return w;
        });
      }
    });
  }
  complex_parts_.push_back(std::move(tj));

  Part iso{"isolated_vertices", "no vertex outside the triangles' corners lies in a closed triangle"};
  {
    std::vector<Index> unused;
    for (Index v = 0; v < P_.size(); ++v) {
      if (topo_.vertex_finite(v) && !topo_.vertex_used(v)) unused.push_back(v);
    }
    iso.extra["unused_vertices"] = unused.size();
    std::sort(unused.begin(), unused.end(), [&](Index a, Index b) { return P_[a].x < P_[b].x; });
    std::vector<std::uint8_t> reported(P_.size(), 0);
    if (!unused.empty()) {
      for (Index t = 0; t < T; ++t) {
        if (orient_[t] != 1) continue;
        const auto& v = mesh_.triangles[t].v;
        const Point2 &a = P_[v[0]], &b = P_[v[1]], &c = P_[v[2]];
        const double xlo = std::min({a.x, b.x, c.x}), xhi = std::max({a.x, b.x, c.x});
        const double ylo = std::min({a.y, b.y, c.y}), yhi = std::max({a.y, b.y, c.y});
        auto it = std::lower_bound(unused.begin(), unused.end(), xlo,
                                   [&](Index u, double x) { return P_[u].x < x; });
        for (; it != unused.end() && P_[*it].x <= xhi; ++it) {
          const Point2& q = P_[*it];
          if (reported[*it] || q.y < ylo || q.y > yhi) continue;
          if (exact::orient(a, b, q) >= 0 && exact::orient(b, c, q) >= 0 && exact::orient(c, a, q) >= 0) {
            reported[*it] = 1;
            iso.add([&] {
              json w = vertex_json(*it);
              w["in_triangle"] = triangle_json(t);
              return w;
            });
          }
        }
      }
    }
  }
  complex_parts_.push_back(std::move(iso));

  Part inputs{"input_points", "every input point is a mesh vertex (exact coordinate match)"};
  for (Index i = 0; i < in_.points.size(); ++i) {
    // A point present but in no triangle is fine outside the domain (Triangle keeps
    // input points in holes); inside the domain, isolated_vertices catches it.
    if (input_to_mesh_[i] == kNoIndex) {
      inputs.add([&] { return json{{"point", i + in_.first_index}, {"x", in_.points[i].x}, {"y", in_.points[i].y}}; });
    }
  }
  complex_parts_.push_back(std::move(inputs));
}


// =========================================================================================
// complex, finished: domain coverage (sides of subsegments, area)
// =========================================================================================

CheckResult Verifier::complex_finish() {
  // Each side of each subsegment: a triangle there exactly when that side faces the
  // domain. With every boundary edge a subsegment this makes deg >= 1 on domain faces
  // (see verify.h), which the area equality then pins to exactly 1.
  Part sides{"domain_sides",
             "each side of each subsegment has a triangle exactly when it faces the domain (computed from the input)"};
  std::size_t undetermined = 0;
  for (std::size_t s = 0; s < chain_.size(); ++s) {
    const auto& seg = dom_.segments[s];
    if (!seg.usable) continue;
    if (chain_[s].empty()) {
      if (face_in_domain(seg.left_face) || face_in_domain(seg.right_face)) ++undetermined;
      continue;
    }
    const bool want_left = face_in_domain(seg.left_face), want_right = face_in_domain(seg.right_face);
    const auto& ch = chain_[s];
    for (std::size_t i = 0; i + 1 < ch.size(); ++i) {
      const Index a = ch[i], b = ch[i + 1];
      const auto& e = topo_.edges()[topo_.find_edge(a, b)];
      const bool forward = (e.u == a ? e.h_uv : e.h_vu) != kNoIndex;  // a triangle left of a -> b
      const bool backward = (e.u == a ? e.h_vu : e.h_uv) != kNoIndex;
      if (forward != want_left || backward != want_right) {
        sides.add([&] {
          json w = segment_json(s);
          w["subsegment"] = edge_json(a, b)["edge"];
          w["left_faces_domain"] = want_left;
          w["triangle_on_left"] = forward;
          w["right_faces_domain"] = want_right;
          w["triangle_on_right"] = backward;
          return w;
        });
      }
    }
  }
  sides.extra["segments_without_chain"] = undetermined;
  sides.undecidable = undetermined > 0;
  complex_parts_.push_back(std::move(sides));

  // Area: the triangles' signed areas against the domain's area from the input alone.
  Part area{"area", "the triangles' areas sum to the domain's area (exact)"};
  const Rational mesh_area = mesh_area2_ / 2;
  const Rational domain_area = dom_.domain_area2 / 2;
  const Rational diff = mesh_area - domain_area;
  const bool exact_expected = segments_without_chain_ == 0 && chain_vertices_off_ == 0;
  Rational tolerance = 0;
  if (!exact_expected) {
    tolerance = Rational(opt_.segment_tol) * dom_.sum_squared_lengths;
    // The ulps allowance of the conformality check, over every input segment's length
    // (|dx| + |dy| >= |s|), at the ulp of the mesh's largest coordinate.
    double big = 0;
    for (const Point2& q : P_) big = std::max({big, std::fabs(q.x), std::fabs(q.y)});
    Rational l1 = 0;
    for (const Segment& sg : in_.segments) {
      if (sg.a >= in_.points.size() || sg.b >= in_.points.size()) continue;
      l1 += Rational(std::fabs(in_.points[sg.a].x - in_.points[sg.b].x)) * 2;  // the difference rounded: x2 covers it
      l1 += Rational(std::fabs(in_.points[sg.a].y - in_.points[sg.b].y)) * 2;
    }
    tolerance += Rational(opt_.segment_ulps * ulp_of(big)) * l1;
  }
  const Rational abs_diff = diff.sign() < 0 ? Rational(-diff) : diff;
  if (abs_diff > tolerance) {
    area.add([&] { return json{{"difference", rational_json(diff)}, {"tolerance", rational_json(tolerance)}}; });
  }
  area.extra["mesh_area"] = rational_json(mesh_area);
  area.extra["domain_area"] = rational_json(domain_area);
  area.extra["difference"] = rational_json(diff);
  area.extra["rule"] = exact_expected
                           ? "exact: every chain vertex lies on its segment, so the difference must be 0"
                           : "rounded Steiner points: |difference| <= segment_tol * sum |s|^2 + segment_ulps * "
                             "ulp(largest coordinate) * sum 2 (|dx| + |dy|) over input segments";
  area.extra["tolerance"] = rational_json(tolerance);
  area.extra["domain_faces"] = dom_.faces.size();
  area.extra["domain_faces_meshed"] =
      std::count_if(dom_.faces.begin(), dom_.faces.end(), [](const auto& f) { return f.in_domain; });
  complex_parts_.push_back(std::move(area));

  CheckResult r;
  r.name = "complex";
  r.what =
      "the triangles form a simplicial complex that covers exactly the input domain: strictly counter-clockwise, "
      "edges shared by <= 2 oppositely oriented triangles, vertex fans winding once (interior) or less (boundary), "
      "no duplicate vertices or T-junctions, input points present, areas summing to the domain's";
  r.passed = true;
  json parts = json::array();
  std::string failed;
  for (const Part& p : complex_parts_) {
    parts.push_back(p.to_json());
    if (!p.passed()) {
      r.passed = false;
      if (r.witness.is_null() && !p.witnesses.empty()) {
        // A part's witness is an object (a triangle, an edge) or, for duplicate vertices, the
        // array of the vertices that coincide; the check's witness names the part either way.
        if (p.witnesses[0].is_object()) {
          r.witness = p.witnesses[0];
          r.witness["part"] = p.name;
        } else {
          r.witness = json{{"part", p.name}, {"items", p.witnesses[0]}};
        }
      }
      failed += (failed.empty() ? "" : ", ") + p.name + " " + std::to_string(p.count);
      if (p.undecidable) failed += " (+undetermined)";
    }
  }
  r.worst = json{{"area_difference", rational_json(diff)}, {"defects", 0}};
  std::size_t defects = 0;
  for (const Part& p : complex_parts_) defects += p.count;
  r.worst["defects"] = defects;
  r.details = json{{"triangles", mesh_.triangles.size()}, {"parts", parts}};
  char buf[64];
  std::snprintf(buf, sizeof buf, "area difference %.3g", exact::approx(diff));
  r.summary = (r.passed ? std::string("no defects") : "defects: " + failed) + "; " + buf +
              (diff.sign() == 0 ? " (exact)" : "");
  return r;
}

}  // namespace drlab::verify::basic
