#include "verify/mesh/verifier.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace drlab::verify::basic {

// Assumption 2.2.2 (c): the mesh conforms to the input -- each input segment a chain of edges.

CheckResult Verifier::conformality() {
  CheckResult r = named_result("conformality",
                                "every input segment is a chain of mesh edges from one endpoint to the other, each "
                                "chain vertex within segment_tol * |s| of the segment (relative distance = |cross| / "
                                "|s|^2, exact)");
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

  // The search's exact quantity per vertex is c = |(b - a) x (w - a)| (|s| times its distance
  // from the segment's line), computed only for the vertices the search may step to; the
  // order along the segment, t = (w - a).(b - a), is only ever compared, by the sign of a dot
  // product of differences (t_w - t_u = (b - a).(w - u)). Every decision is exact; the
  // filters of verify/exact.h only make most of them cheap.
  struct Node {
    Index v;
    Rational dev;  // largest |c| on the best path to v
  };
  // Per-segment state, reused (cleared) from segment to segment.
  std::unordered_map<Index, Rational> info;  // c per vertex
  std::unordered_map<Index, Rational> best;
  std::unordered_map<Index, Index> parent;
  std::vector<Node> nodes;
  std::vector<std::size_t> open;  // a binary heap, as std::priority_queue keeps it
  Rational len2, limit, rel_allow2, cw2, du, worst_c, rel2, c2, ulps;
  // The tolerance is for split points, which are rounded constructions; an input point is
  // exact, and a valid input has none inside a segment (kernel validation, exactly). So an input
  // point off the segment is never one of its chain vertices, however near: a chain through it
  // would reroute the segment through a vertex it misses (issue 26: chew's pre-split midpoint of
  // a segment and an input point 0.04 ulp beside it, both within the tolerance; the search took
  // the input point, and the segment's true piece was then judged as an unconstrained edge).
  std::vector<bool> input_vertex(P_.size(), false);
  for (const Index v : input_to_mesh_) {
    if (v != kNoIndex) input_vertex[v] = true;
  }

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
    // |s|^2 and what depends on it, exactly, only when needed.
    bool have_len2 = false;
    const auto need_len2 = [&] {
      if (have_len2) return;
      exact::squared_distance(pa, pb, len2);
      limit = cap2 * len2 * len2;       // c^2 <= limit  <=>  relative distance <= cap
      rel_allow2 = tol2 * len2 * len2;  // c^2 <= this: within segment_tol * |s|
      have_len2 = true;
    };

    // Best-first search minimising the largest deviation along the path (a bottleneck
    // shortest path), over mesh edges whose far end strictly progresses toward B: t
    // increases, so the search graph is acyclic. Ties prefer the vertex nearer to B.
    info.clear();
    best.clear();
    parent.clear();
    nodes.clear();
    open.clear();
    const auto info_of = [&](Index w) -> const Rational& {  // references stay valid on rehash
      auto it = info.find(w);
      if (it != info.end()) return it->second;
      Rational& c = info[w];
      // On the segment's line (most chain vertices): 0 without rational arithmetic.
      if (exact::orient(pa, pb, P_[w]) == 0) return c;  // a fresh Rational is 0
      exact::cross(pa, pb, P_[w], c);
      if (c.sign() < 0) c = -c;
      return c;
    };
    const auto later = [&](std::size_t i, std::size_t j) {  // heap order: smallest dev on top
      const int c = nodes[i].dev.compare(nodes[j].dev);
      if (c != 0) return c > 0;
      // t_i < t_j  <=>  (b - a) . (v_j - v_i) > 0
      return exact::dot_sign(pa, pb, P_[nodes[i].v], P_[nodes[j].v]) > 0;
    };
    nodes.push_back({A, Rational(0)});
    best[A] = 0;
    open.push_back(0);
    std::push_heap(open.begin(), open.end(), later);
    bool found = false;
    while (!open.empty()) {
      const std::size_t ni = open.front();
      std::pop_heap(open.begin(), open.end(), later);
      open.pop_back();
      const Index u = nodes[ni].v;
      if (nodes[ni].dev > best[u]) continue;  // superseded
      if (u == B) {
        found = true;
        break;
      }
      du = nodes[ni].dev;  // a copy: nodes grows below
      for (const Index* it = topo_.adj_begin(u); it != topo_.adj_end(u); ++it) {
        const Index w = *it;
        // t_w <= t_u  <=>  (b - a) . (w - u) <= 0: no progress toward B.
        if (exact::dot_sign(pa, pb, P_[u], P_[w]) <= 0) continue;
        if (w != B) {
          // t_w >= |s|^2  <=>  (b - a) . (w - b) >= 0: not before B.
          if (exact::dot_sign(pa, pb, pb, P_[w]) >= 0) continue;
          if (input_vertex[w] && exact::orient(pa, pb, P_[w]) != 0) continue;  // see input_vertex
          // c^2 > limit  <=>  |c| > cap |s|^2: too far from the segment.
          int far = exact::cross_vs_len2_filter(pa, pb, P_[w], cap);
          if (far == exact::kUncertain) {
            need_len2();
            const Rational& c = info_of(w);
            cw2 = c * c;
            far = cw2 > limit ? 1 : -1;
          }
          if (far > 0) continue;
        }
        const Rational& cw = info_of(w);
        const Rational& nd = cw > du ? cw : du;
        const auto bt = best.find(w);
        if (bt != best.end() && bt->second <= nd) continue;
        best[w] = nd;
        parent[w] = u;
        nodes.push_back({w, nd});
        open.push_back(nodes.size() - 1);
        std::push_heap(open.begin(), open.end(), later);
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
    worst_c = 0;
    bool beyond = false;      // some chain vertex beyond both allowances
    Index beyond_v = kNoIndex;
    for (std::size_t i = 1; i + 1 < ch.size(); ++i) {
      const Rational& c = info_of(ch[i]);
      if (c.sign() != 0) ++chain_vertices_off_;
      if (c.sign() != 0 && !beyond) {
        need_len2();
        c2 = c * c;
        if (c2 > rel_allow2) {
          const Point2& w = P_[ch[i]];
          ulps = opt_.segment_ulps * ulp_of(std::max(std::fabs(w.x), std::fabs(w.y)));
          if (c2 > ulps * ulps * len2) {  // distance c / |s| > segment_ulps ulps
            beyond = true;
            beyond_v = ch[i];
          }
        }
      }
      if (worst_v == kNoIndex || c > worst_c) {
        worst_c = c;
        worst_v = ch[i];
      }
    }
    // Exact squared relative distance cross^2 / |s|^4 (0 without |s| when every chain vertex
    // is on the segment).
    if (worst_c.sign() == 0) {
      rel2 = 0;
    } else {
      need_len2();
      rel2 = worst_c * worst_c / (len2 * len2);
    }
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
