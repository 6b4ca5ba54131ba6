#include "verify/mesh/verifier.h"

#include <cstdio>

namespace drlab::verify::basic {

// Assumption 2.2.2 (b): Delaunay (locally, edge by edge), and in conforming mode empty diametral discs.

CheckResult Verifier::delaunay() {
  CheckResult r;
  r.name = "delaunay";
  r.what = opt_.constrained
               ? "constrained mode: every edge not on an input segment is locally Delaunay (exact incircle; "
                 "cocircular ties counted, not failed)"
               : "every interior edge is locally Delaunay (exact incircle; cocircular ties counted, not failed) and "
                 "every subsegment's closed diametral disc contains no mesh vertex but its endpoints";
  Part local{"locally_delaunay", "the vertex opposite an interior edge is not strictly inside the circumcircle"};
  std::size_t ties = 0, tested = 0, segment_edges = 0, not_ccw = 0;
  double deepest = -1;
  json deepest_witness;
  for (const auto& e : topo_.edges()) {
    if (e.kind != MeshTopology::EdgeKind::Interior) continue;
    if (opt_.constrained && is_subsegment(e.u, e.v)) {
      ++segment_edges;
      continue;
    }
    const Index t1 = MeshTopology::triangle_of(e.h_uv), t2 = MeshTopology::triangle_of(e.h_vu);
    if (orient_[t1] != 1 || orient_[t2] != 1) {
      ++not_ccw;  // the incircle sign means nothing there; complex fails
      continue;
    }
    ++tested;
    const Index c = third(e.h_uv), d = third(e.h_vu);
    const int s = exact::incircle(P_[e.u], P_[e.v], P_[c], P_[d]);
    if (s == 0) ++ties;
    if (s <= 0) continue;
    // How deep d is inside, relative to the radius squared; for reading only.
    const long double ax = P_[e.u].x, ay = P_[e.u].y, bx = P_[e.v].x, by = P_[e.v].y;
    const long double cx = P_[c].x, cy = P_[c].y;
    const long double D = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by));
    const long double a2 = ax * ax + ay * ay, b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
    const long double ox = (a2 * (by - cy) + b2 * (cy - ay) + c2 * (ay - by)) / D;
    const long double oy = (a2 * (cx - bx) + b2 * (ax - cx) + c2 * (bx - ax)) / D;
    const long double r2 = (ax - ox) * (ax - ox) + (ay - oy) * (ay - oy);
    const long double d2 = (P_[d].x - ox) * (P_[d].x - ox) + (P_[d].y - oy) * (P_[d].y - oy);
    const double depth = static_cast<double>((r2 - d2) / r2);
    const auto witness = [&] {
      json w = edge_json(e.u, e.v);
      w["triangles"] = json::array({t1 + mesh_.first_index, t2 + mesh_.first_index});
      w["opposite_vertex_inside"] = vertex_json(d);
      w["depth"] = depth;
      return w;
    };
    if (depth > deepest) {
      deepest = depth;
      deepest_witness = witness();
    }
    local.add(witness);
  }
  local.extra["edges_tested"] = tested;
  local.extra["cocircular_ties"] = ties;
  local.extra["segment_edges_not_tested"] = segment_edges;
  local.extra["edges_beside_non_ccw_triangles"] = not_ccw;

  const bool open_disc = opt_.disc == Disc::Open;
  Part disc{"diametral_discs", open_disc
                                   ? "no mesh vertex other than its endpoints in a subsegment's open diametral disc "
                                     "(on the circle is allowed), wherever it lies"
                                   : "no mesh vertex other than its endpoints in a subsegment's closed diametral "
                                     "disc, wherever it lies"};
  std::size_t on_circle = 0;
  Rational worst_depth = -1;
  json worst_disc;
  std::size_t subsegments = 0;
  if (!opt_.constrained) {
    Rational dd, len2, depth;
    for (std::size_t s = 0; s < chain_.size(); ++s) {
      const auto& ch = chain_[s];
      for (std::size_t i = 0; i + 1 < ch.size(); ++i) {
        ++subsegments;
        const Index a = ch[i], b = ch[i + 1];
        const Box box = conservative_disc_box(P_[a], P_[b]);
        bool encroached = false;
        json w;
        grid_all_->for_each_in_box(box.xlo, box.xhi, box.ylo, box.yhi, [&](Index p) {
          if (p == a || p == b) return;
          // Outside the box that contains the closed disc: certainly outside (exact, no
          // arithmetic). The grid's cells only roughly cover the box.
          const Point2& q = P_[p];
          if (q.x < box.xlo || q.x > box.xhi || q.y < box.ylo || q.y > box.yhi) return;
          const int side = exact::diametral_sign(P_[a], P_[b], P_[p]);
          if (side > 0) return;
          if (side == 0 && open_disc) {
            ++on_circle;
            return;
          }
          exact::diametral(P_[a], P_[b], P_[p], dd);
          // Depth 1 at the midpoint, 0 on the circle: -4 (a - p).(b - p) / |ab|^2.
          exact::squared_distance(P_[a], P_[b], len2);
          depth = -4 * dd / len2;
          if (!encroached) {
            encroached = true;
            w = json{{"subsegment", edge_json(a, b)["edge"]}, {"segment", s + in_.first_index}};
            w["encroaching_vertex"] = vertex_json(p);
            w["depth"] = exact::approx(depth);
            w["vertex_in_a_triangle"] = topo_.vertex_used(p);
          }
          if (depth > worst_depth) {
            worst_depth = depth;
            worst_disc = json{{"subsegment", edge_json(a, b)["edge"]}, {"segment", s + in_.first_index}};
            worst_disc["encroaching_vertex"] = vertex_json(p);
            worst_disc["depth"] = rational_json(depth);
          }
        });
        if (encroached) disc.add([&] { return std::move(w); });
      }
    }
  }
  disc.extra["subsegments_tested"] = subsegments;
  disc.extra["disc"] = open_disc ? "open" : "closed";
  disc.extra["vertices_on_a_diametral_circle"] = on_circle;
  disc.extra["segments_without_chain_not_tested"] = segments_without_chain_;
  if (opt_.constrained) disc.extra["skipped"] = "constrained mode";

  r.passed = local.passed() && disc.passed();
  r.worst = json{{"not_locally_delaunay", local.count},
                 {"deepest_incircle_violation", deepest >= 0 ? json(deepest) : json(nullptr)},
                 {"encroached_subsegments", disc.count},
                 {"deepest_encroachment", worst_depth.sign() >= 0 ? rational_json(worst_depth) : json(nullptr)},
                 {"cocircular_ties", ties}};
  if (local.count > 0) r.witness = deepest_witness;
  else if (disc.count > 0) r.witness = worst_disc;
  r.details = json{{"mode", opt_.constrained ? "constrained" : "conforming"},
                   {"parts", json::array({local.to_json(), disc.to_json()})}};
  r.summary = std::to_string(local.count) + " non-locally-Delaunay edge(s) of " + std::to_string(tested) + ", " +
              std::to_string(ties) + " cocircular tie(s)";
  if (!opt_.constrained) r.summary += ", " + std::to_string(disc.count) + " encroached subsegment(s)";
  return r;
}

}  // namespace drlab::verify::basic
