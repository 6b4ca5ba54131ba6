#include "verify/verifier.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <queue>

namespace drlab::verify::basic {

// =========================================================================================
// conformality
// =========================================================================================

CheckResult Verifier::conformality() {
  CheckResult r;
  r.name = "conformality";
  r.what =
      "every input segment is a chain of mesh edges from one endpoint to the other, each chain vertex within "
      "segment_tol * |s| of the segment (relative distance = |cross| / |s|^2, exact)";
  const std::size_t S = in_.segments.size();
  chain_.assign(S, {});

  // Exact bound on the deviation followed by the search, as a squared relative distance.
  const double cap = std::max(kChainSearchCap, 2 * opt_.segment_tol);
  const Rational cap2 = Rational(cap) * Rational(cap);
  const Rational tol2 = Rational(opt_.segment_tol) * Rational(opt_.segment_tol);

  std::size_t subsegments = 0, failed = 0, exceeded = 0;
  Rational worst_rel2 = -1;
  json worst_witness;
  json failures = json::array();

  // Per-vertex exact quantities of one search: t = (w - a).(b - a), c = |(b - a) x (w - a)|.
  struct VertexInfo {
    Rational t, c;
  };
  struct Node {
    Index v;
    Rational dev;  // largest |c| on the best path to v
  };

  for (std::size_t s = 0; s < S; ++s) {
    const auto& seg = dom_.segments[s];
    if (!seg.usable) continue;
    const Index A = input_to_mesh_[seg.a], B = input_to_mesh_[seg.b];
    auto fail = [&](const std::string& why) {
      ++failed;
      if (failures.size() < kMaxListed) {
        json w = segment_json(s);
        w["problem"] = why;
        failures.push_back(std::move(w));
      }
    };
    if (A == kNoIndex || B == kNoIndex) {
      fail("an endpoint is not a mesh vertex");
      continue;
    }
    const Point2& pa = P_[A];
    const Point2& pb = P_[B];
    Rational len2;
    exact::squared_distance(pa, pb, len2);
    const Rational limit = cap2 * len2 * len2;  // c^2 <= limit  <=>  relative distance <= cap

    // Best-first search minimising the largest deviation along the path (a bottleneck
    // shortest path), over mesh edges whose far end strictly progresses toward B: t
    // increases, so the search graph is acyclic. Ties prefer the vertex nearer to B.
    std::unordered_map<Index, VertexInfo> info;
    std::unordered_map<Index, Rational> best;
    std::unordered_map<Index, Index> parent;
    const auto info_of = [&](Index w) -> const VertexInfo& {
      auto it = info.find(w);
      if (it != info.end()) return it->second;
      VertexInfo vi;
      exact::dot(pa, pb, P_[w], vi.t);
      exact::cross(pa, pb, P_[w], vi.c);
      if (vi.c.sign() < 0) vi.c = -vi.c;
      return info.emplace(w, std::move(vi)).first->second;
    };
    std::vector<Node> nodes;
    const auto later = [&](std::size_t i, std::size_t j) {  // heap order: smallest dev on top
      const int c = nodes[i].dev.compare(nodes[j].dev);
      if (c != 0) return c > 0;
      return info_of(nodes[i].v).t < info_of(nodes[j].v).t;
    };
    std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(later)> open(later);
    nodes.push_back({A, Rational(0)});
    best[A] = 0;
    open.push(0);
    bool found = false;
    Rational cw2;
    while (!open.empty()) {
      const std::size_t ni = open.top();
      open.pop();
      const Index u = nodes[ni].v;
      if (nodes[ni].dev > best[u]) continue;  // superseded
      if (u == B) {
        found = true;
        break;
      }
      const Rational tu = info_of(u).t;
      const Rational du = nodes[ni].dev;
      for (const Index* it = topo_.adj_begin(u); it != topo_.adj_end(u); ++it) {
        const Index w = *it;
        const VertexInfo& vi = info_of(w);
        if (vi.t <= tu) continue;
        if (w != B) {
          if (vi.t >= len2) continue;
          cw2 = vi.c * vi.c;
          if (cw2 > limit) continue;
        }
        const Rational& nd = vi.c > du ? vi.c : du;
        const auto bt = best.find(w);
        if (bt != best.end() && bt->second <= nd) continue;
        best[w] = nd;
        parent[w] = u;
        nodes.push_back({w, nd});
        open.push(nodes.size() - 1);
      }
    }
    if (!found) {
      // A segment with the domain on neither side (computed from the input: inside a hole,
      // between two removed regions) bounds nothing that is meshed; no chain is asked of it.
      if (!face_in_domain(seg.left_face) && !face_in_domain(seg.right_face)) {
        ++segments_outside_domain_;
        continue;
      }
      fail("no chain of mesh edges from one endpoint to the other near the segment");
      continue;
    }
    std::vector<Index>& ch = chain_[s];
    for (Index v = B; v != A; v = parent[v]) ch.push_back(v);
    ch.push_back(A);
    std::reverse(ch.begin(), ch.end());
    subsegments += ch.size() - 1;
    for (std::size_t i = 0; i + 1 < ch.size(); ++i) subsegment_of_.try_emplace(edge_key(ch[i], ch[i + 1]), s);

    Index worst_v = kNoIndex;
    Rational worst_c = 0;
    bool beyond = false;      // some chain vertex beyond both allowances
    Index beyond_v = kNoIndex;
    const Rational rel_allow2 = tol2 * len2 * len2;  // c^2 <= this: within segment_tol * |s|
    for (std::size_t i = 1; i + 1 < ch.size(); ++i) {
      const VertexInfo& vi = info_of(ch[i]);
      if (vi.c.sign() != 0) ++chain_vertices_off_;
      if (vi.c.sign() != 0 && !beyond) {
        const Rational c2 = vi.c * vi.c;
        if (c2 > rel_allow2) {
          const Point2& w = P_[ch[i]];
          const Rational u(opt_.segment_ulps * ulp_of(std::max(std::fabs(w.x), std::fabs(w.y))));
          if (c2 > u * u * len2) {  // distance c / |s| > segment_ulps ulps
            beyond = true;
            beyond_v = ch[i];
          }
        }
      }
      if (worst_v == kNoIndex || vi.c > worst_c) {
        worst_c = vi.c;
        worst_v = ch[i];
      }
    }
    // Exact squared relative distance cross^2 / |s|^4.
    const Rational rel2 = worst_c * worst_c / (len2 * len2);
    if (beyond) {
      ++exceeded;
      if (failures.size() < kMaxListed) {
        json w = segment_json(s);
        w["problem"] = "a chain vertex is farther from the segment than segment_tol * |s| and segment_ulps ulps";
        w["relative_distance"] = std::sqrt(exact::approx(rel2));
        w["vertex"] = vertex_json(beyond_v);
        failures.push_back(std::move(w));
      }
    }
    if (rel2 > worst_rel2) {
      worst_rel2 = rel2;
      worst_witness = segment_json(s);
      worst_witness["subsegments"] = ch.size() - 1;
      if (worst_v != kNoIndex) worst_witness["vertex"] = vertex_json(worst_v);
    }
  }
  segments_without_chain_ = failed;

  // The mesh's own list of output segments (mesh.poly), compared with the mesh and the
  // chains: a declared segment that is not an edge of the mesh (or names a vertex that does
  // not exist) is a false claim about the output and fails the check; one that is an edge
  // but not a subsegment of an input segment is only counted.
  std::size_t declared_not_chain = 0, declared_not_edge = 0;
  json not_edge_witness = json::array();
  for (std::size_t i = 0; i < mesh_.segments.size(); ++i) {
    const Segment& sg = mesh_.segments[i];
    const bool exists = sg.a < P_.size() && sg.b < P_.size();
    if (!exists || !is_subsegment(sg.a, sg.b)) ++declared_not_chain;
    if (!exists || topo_.find_edge(sg.a, sg.b) == kNoIndex) {
      ++declared_not_edge;
      if (not_edge_witness.size() < 10) {
        not_edge_witness.push_back(json{{"output_segment", static_cast<long long>(i) + mesh_.first_index},
                                        {"vertices",
                                         {static_cast<long long>(sg.a) + mesh_.first_index,
                                          static_cast<long long>(sg.b) + mesh_.first_index}}});
      }
    }
  }

  r.passed = failed == 0 && exceeded == 0 && declared_not_edge == 0;
  if (worst_rel2.sign() >= 0) {
    r.worst = json{{"relative_distance", std::sqrt(exact::approx(worst_rel2))},
                   {"relative_distance_squared", rational_json(worst_rel2)}};
    r.witness = worst_witness;
  }
  r.details = json{{"segments", S},
                   {"segments_checked", S - static_cast<std::size_t>(std::count_if(
                                                dom_.segments.begin(), dom_.segments.end(),
                                                [](const auto& g) { return !g.usable; }))},
                   {"segments_without_chain", failed},
                   {"segments_outside_domain", segments_outside_domain_},
                   {"segments_beyond_tolerance", exceeded},
                   {"subsegments", subsegments},
                   {"chain_vertices_off_segment", chain_vertices_off_},
                   {"segment_tol", opt_.segment_tol},
                   {"segment_ulps", opt_.segment_ulps},
                   {"declared_output_segments", mesh_.segments.size()},
                   {"declared_output_segments_not_subsegments", declared_not_chain},
                   {"declared_output_segments_not_mesh_edges", declared_not_edge}};
  if (!failures.empty()) r.details["failures"] = failures;
  if (declared_not_edge > 0) r.details["declared_output_segments_not_mesh_edges_witness"] = not_edge_witness;
  if (!r.passed) {
    r.summary = std::to_string(failed) + " segment(s) without chain, " + std::to_string(exceeded) +
                " beyond tolerance";
    if (declared_not_edge > 0) r.summary += ", " + std::to_string(declared_not_edge) + " output segment(s) not mesh edges";
  } else {
    r.summary = std::to_string(subsegments) + " subsegments";
  }
  if (worst_rel2.sign() >= 0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "; max relative distance %.3g, %zu chain vertices off their segment",
                  std::sqrt(exact::approx(worst_rel2)), chain_vertices_off_);
    r.summary += buf;
  }
  return r;
}

}  // namespace drlab::verify::basic
