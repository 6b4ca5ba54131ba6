#include "verify/verify.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <functional>
#include <memory>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "engine/core/envelope.h"
#include "verify/angle_bound.h"
#include "verify/exact.h"
#include "verify/input_domain.h"
#include "verify/mesh_topology.h"
#include "verify/point_grid.h"
#include "verify/theorems.h"
#include "verify/theorems_augment.h"

namespace drlab::verify {

using json = Json;

namespace {

// Witness lists are capped; counts never are.
constexpr std::size_t kMaxListed = 20;
// The chain search never follows a vertex farther than this (relative to |s|) from the
// segment, or 2 * segment_tol if that is larger: far enough to find and report badly
// placed Steiner points, near enough to keep a failed search local.
constexpr double kChainSearchCap = 1e-2;

// The spacing of doubles at |x| (x >= 0): 2^(e - 52) for 2^e <= x < 2^(e+1), the smallest
// subnormal below the normal range.
double ulp_of(double x) {
  if (!(x >= std::numeric_limits<double>::min())) return std::numeric_limits<double>::denorm_min();
  int e = 0;
  std::frexp(x, &e);  // x = m 2^e, m in [0.5, 1)
  return std::ldexp(1.0, e - 53);
}

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x == 0.0 ? 0.0 : x); }
struct PointKeyHash {
  std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& k) const {
    return std::hash<std::uint64_t>()(k.first * 0x9E3779B97F4A7C15ull ^ k.second);
  }
};

json rational_json(const Rational& r) { return json{{"exact", exact::str(r)}, {"approx", exact::approx(r)}}; }

// One named part of a check: a count of defects, the first few witnesses, and extras.
struct Part {
  std::string name, what;
  std::size_t count = 0;
  bool undecidable = false;  // could not be decided: fails like a defect
  json witnesses = json::array();
  json extra = json::object();
  // Counts a defect; builds its witness only while the list is short (a mesh of a
  // million clockwise triangles must not build a million witnesses).
  template <class MakeWitness>
  void add(MakeWitness&& make) {
    ++count;
    if (witnesses.size() < kMaxListed) witnesses.push_back(make());
  }
  [[nodiscard]] bool passed() const { return count == 0 && !undecidable; }
  [[nodiscard]] json to_json() const {
    json j{{"part", name}, {"what", what}, {"passed", passed()}, {"count", count}};
    for (const auto& [k, v] : extra.items()) j[k] = v;
    if (!witnesses.empty()) j["witnesses"] = witnesses;
    return j;
  }
};

// Everything the checks share, built once.
class Verifier {
 public:
  Verifier(const Pslg& input, const TriMesh& mesh, const Options& options)
      : in_(input), mesh_(mesh), opt_(options), start_(std::chrono::steady_clock::now()), topo_(mesh), P_(mesh.points) {}

  Report run();

 private:
  // --- shared preparation ---------------------------------------------------------------
  void compute_orientations();
  void index_vertices();
  void build_grid();

  // --- checks, in the order they run (the area part of complex needs the chains) --------
  void complex_local();
  CheckResult conformality();
  CheckResult delaunay();
  CheckResult angles();
  CheckResult holes();
  CheckResult complex_finish();

  // --- witnesses ------------------------------------------------------------------------
  [[nodiscard]] json vertex_json(Index v) const {
    return json{{"vertex", v + mesh_.first_index}, {"x", P_[v].x}, {"y", P_[v].y}};
  }
  [[nodiscard]] json triangle_json(Index t) const {
    json vs = json::array();
    for (Index v : mesh_.triangles[t].v) {
      if (v < P_.size()) vs.push_back(vertex_json(v));
      else vs.push_back(json{{"vertex", static_cast<long long>(v) + mesh_.first_index}, {"out_of_range", true}});
    }
    return json{{"triangle", t + mesh_.first_index}, {"vertices", vs}};
  }
  [[nodiscard]] json edge_json(Index a, Index b) const {
    return json{{"edge", json::array({vertex_json(a), vertex_json(b)})}};
  }
  [[nodiscard]] json segment_json(std::size_t s) const {
    const Segment& sg = in_.segments[s];
    json j{{"segment", s + in_.first_index}};
    if (sg.a < in_.points.size() && sg.b < in_.points.size()) {
      j["from"] = json{{"point", sg.a + in_.first_index}, {"x", in_.points[sg.a].x}, {"y", in_.points[sg.a].y}};
      j["to"] = json{{"point", sg.b + in_.first_index}, {"x", in_.points[sg.b].x}, {"y", in_.points[sg.b].y}};
    }
    return j;
  }
  [[nodiscard]] Index third(Index h) const { return topo_.origin(MeshTopology::prev(h)); }
  [[nodiscard]] bool is_subsegment(Index a, Index b) const { return subsegment_of_.count(edge_key(a, b)) != 0; }

  const Pslg& in_;
  const TriMesh& mesh_;
  const Options& opt_;
  std::chrono::steady_clock::time_point start_;  // before topo_: its construction is timed
  MeshTopology topo_;
  const std::vector<Point2>& P_;
  InputDomain dom_;

  std::vector<std::int8_t> orient_;  // per triangle: sign of its area, or 2 when invalid
  Rational mesh_area2_;              // twice the signed area sum of valid triangles
  std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, Index, PointKeyHash> vertex_at_;
  std::vector<Index> input_to_mesh_;  // input point -> mesh vertex at the same coordinates
  std::unique_ptr<PointGrid> grid_all_;   // every finite vertex
  std::unique_ptr<PointGrid> grid_used_;  // vertices of valid triangles

  // Conformality results used by the other checks.
  std::vector<std::vector<Index>> chain_;  // per input segment, empty when none was found
  std::unordered_map<std::uint64_t, Index> subsegment_of_;  // mesh edge -> input segment
  std::size_t chain_vertices_off_ = 0;
  std::size_t segments_without_chain_ = 0;
  std::size_t segments_outside_domain_ = 0;  // no chain, and the domain on neither side
  [[nodiscard]] bool face_in_domain(int f) const { return f >= 0 && dom_.faces[f].in_domain; }

  std::vector<Part> complex_parts_;
};

// =========================================================================================
// Preparation
// =========================================================================================

void Verifier::compute_orientations() {
  // One exact cross product per triangle gives both its orientation and its share of
  // the area sum.
  orient_.assign(mesh_.triangles.size(), 2);
  exact::AreaAccumulator area;
  for (Index t = 0; t < mesh_.triangles.size(); ++t) {
    if (!topo_.triangle_valid(t)) continue;
    const auto& v = mesh_.triangles[t].v;
    orient_[t] = static_cast<std::int8_t>(area.add_cross(P_[v[0]], P_[v[1]], P_[v[2]]));
  }
  mesh_area2_ = area.value();
}

void Verifier::index_vertices() {
  // Coordinates -> vertex, vertices of triangles first so that an input point matches a
  // vertex the mesh actually uses when an unused copy also exists.
  vertex_at_.reserve(P_.size());
  for (int pass = 0; pass < 2; ++pass) {
    for (Index v = 0; v < P_.size(); ++v) {
      if (!topo_.vertex_finite(v) || topo_.vertex_used(v) != (pass == 0)) continue;
      vertex_at_.try_emplace({bits(P_[v].x), bits(P_[v].y)}, v);
    }
  }
  input_to_mesh_.assign(in_.points.size(), kNoIndex);
  for (Index i = 0; i < in_.points.size(); ++i) {
    const Point2& p = in_.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    const auto it = vertex_at_.find({bits(p.x), bits(p.y)});
    if (it != vertex_at_.end()) input_to_mesh_[i] = it->second;
  }
}

void Verifier::build_grid() {
  std::vector<std::uint8_t> finite(P_.size()), used(P_.size());
  for (Index v = 0; v < P_.size(); ++v) {
    finite[v] = topo_.vertex_finite(v);
    used[v] = topo_.vertex_used(v);
  }
  grid_all_ = std::make_unique<PointGrid>(P_, finite);
  grid_used_ = std::make_unique<PointGrid>(P_, used);
}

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
    std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, Index, PointKeyHash> first;
    first.reserve(P_.size());
    for (Index v = 0; v < P_.size(); ++v) {
      if (!topo_.vertex_used(v)) continue;
      // Not a structured binding: clang before 16 cannot capture one in a lambda (P1091).
      const auto emplaced = first.try_emplace({bits(P_[v].x), bits(P_[v].y)}, v);
      const Index earlier = emplaced.first->second;
      if (!emplaced.second) dups.add([&] { return json::array({vertex_json(earlier), vertex_json(v)}); });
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

// =========================================================================================
// delaunay
// =========================================================================================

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

// =========================================================================================
// angles
// =========================================================================================

namespace {

// The angle in degrees from its exact cos = dot / sqrt(len2), for reading: atan2(|cross|,
// dot) with cross^2 = len2 - dot^2 computed exactly, so small angles keep their relative
// precision.
double degrees_of(const Integer& dot, const Integer& len2) {
  const Integer cross2 = len2 - dot * dot;  // >= 0 (Cauchy-Schwarz)
  // Mantissa and exponent separately: the integers may be far outside the double range.
  long ed = 0, ec = 0;
  const double d = mpz_get_d_2exp(&ed, dot.backend().data());     // dot = d 2^ed
  double c = mpz_get_d_2exp(&ec, cross2.backend().data());        // cross^2 = c 2^ec
  if (ec % 2 != 0) {
    c *= 2;
    --ec;
  }
  const double y = std::sqrt(c);  // |cross| = y 2^(ec / 2)
  const double x = std::ldexp(d, static_cast<int>(std::clamp(ed - ec / 2, -100000L, 100000L)));
  return std::atan2(y, x) * (180.0 / 3.14159265358979323846);
}

}  // namespace

CheckResult Verifier::angles() {
  CheckResult r;
  r.name = "angles";
  r.what =
      "smallest and largest angle over the triangles; certified exact/MPFR comparison with min_angle_deg / "
      "max_angle_deg when given (an angle equal to a bound passes)";
  std::optional<AngleBound> lo, hi;
  if (opt_.min_angle_deg) lo.emplace(*opt_.min_angle_deg);
  if (opt_.max_angle_deg) hi.emplace(*opt_.max_angle_deg);

  Part below{"below_min_angle", "triangles whose smallest angle is certainly below min_angle_deg"};
  Part above{"above_max_angle", "triangles whose largest angle is certainly above max_angle_deg"};
  Part undecided{"undecided", "comparisons the MPFR bracket could not settle at the highest precision"};
  std::size_t measured = 0, unmeasured = 0;

  exact::AngleFrame f;
  Integer dmin, dmax, lmin, lmax;
  Integer best_min_dot, best_min_len, best_max_dot, best_max_len;
  Index best_min_t = kNoIndex, best_max_t = kNoIndex, best_min_corner = 0, best_max_corner = 0;
  for (Index t = 0; t < mesh_.triangles.size(); ++t) {
    if (!topo_.triangle_valid(t)) {
      ++unmeasured;
      continue;
    }
    const auto& v = mesh_.triangles[t].v;
    f.load(P_[v[0]], P_[v[1]], P_[v[2]]);
    if (f.len2[0].sign() == 0 || f.len2[1].sign() == 0 || f.len2[2].sign() == 0) {
      ++unmeasured;  // coincident corners: no angle
      continue;
    }
    ++measured;
    // The smallest angle is opposite the shortest edge, the largest opposite the longest
    // (law of sines; all lengths share the triangle's scale, so integers compare).
    int ks = 0, kl = 0;
    for (int k = 1; k < 3; ++k) {
      if (f.len2[k] < f.len2[ks]) ks = k;
      if (f.len2[k] > f.len2[kl]) kl = k;
    }
    f.dot(ks, dmin);
    f.len2_product(ks, lmin);
    f.dot(kl, dmax);
    f.len2_product(kl, lmax);

    if (best_min_t == kNoIndex || exact::angle_less(dmin, lmin, best_min_dot, best_min_len)) {
      best_min_dot = dmin;
      best_min_len = lmin;
      best_min_t = t;
      best_min_corner = static_cast<Index>(ks);
    }
    if (best_max_t == kNoIndex || exact::angle_less(best_max_dot, best_max_len, dmax, lmax)) {
      best_max_dot = dmax;
      best_max_len = lmax;
      best_max_t = t;
      best_max_corner = static_cast<Index>(kl);
    }
    const auto witness = [&](int corner, const Integer& d, const Integer& len) {
      return [&, corner] {
        json w = triangle_json(t);
        w["corner"] = vertex_json(v[corner]);
        w["angle_deg"] = degrees_of(d, len);
        return w;
      };
    };
    if (lo) {
      const auto o = lo->compare(dmin, lmin);
      if (o == AngleBound::Order::Below) below.add(witness(ks, dmin, lmin));
      if (o == AngleBound::Order::Undecided) undecided.add(witness(ks, dmin, lmin));
    }
    if (hi) {
      const auto o = hi->compare(dmax, lmax);
      if (o == AngleBound::Order::Above) above.add(witness(kl, dmax, lmax));
      if (o == AngleBound::Order::Undecided) undecided.add(witness(kl, dmax, lmax));
    }
  }

  const bool bounded = lo.has_value() || hi.has_value();
  r.passed = below.passed() && above.passed() && undecided.passed() && !(bounded && unmeasured > 0);
  json worst = json::object();
  json witness = json::object();
  if (best_min_t != kNoIndex) {
    const double mn = degrees_of(best_min_dot, best_min_len), mx = degrees_of(best_max_dot, best_max_len);
    worst["min_angle_deg"] = mn;
    worst["max_angle_deg"] = mx;
    witness["min"] = triangle_json(best_min_t);
    witness["min"]["corner"] = vertex_json(mesh_.triangles[best_min_t].v[best_min_corner]);
    witness["max"] = triangle_json(best_max_t);
    witness["max"]["corner"] = vertex_json(mesh_.triangles[best_max_t].v[best_max_corner]);
    char buf[128];
    std::snprintf(buf, sizeof buf, "min angle %.10g deg (triangle %lld), max angle %.10g deg (triangle %lld)", mn,
                  static_cast<long long>(best_min_t) + mesh_.first_index, mx,
                  static_cast<long long>(best_max_t) + mesh_.first_index);
    r.summary = buf;
  } else {
    worst["min_angle_deg"] = nullptr;
    worst["max_angle_deg"] = nullptr;
    r.summary = "no triangle to measure";
  }
  if (lo) r.summary += "; " + std::to_string(below.count) + " below " + json(lo->degrees()).dump();
  if (hi) r.summary += "; " + std::to_string(above.count) + " above " + json(hi->degrees()).dump();
  if (undecided.count) r.summary += "; " + std::to_string(undecided.count) + " undecided";
  r.worst = worst;
  r.witness = witness;
  json bounds = json::object();
  if (lo) bounds["min_angle_deg"] = json{{"value", lo->degrees()}, {"certification", lo->certification()},
                                         {"max_mpfr_bits_used", lo->max_precision_used()}};
  if (hi) bounds["max_angle_deg"] = json{{"value", hi->degrees()}, {"certification", hi->certification()},
                                         {"max_mpfr_bits_used", hi->max_precision_used()}};
  r.details = json{{"triangles_measured", measured},
                   {"triangles_unmeasured", unmeasured},
                   {"angles_note", "reported degrees are rounded for reading; decisions are exact"},
                   {"bounds", bounds},
                   {"parts", json::array({below.to_json(), above.to_json(), undecided.to_json()})}};
  return r;
}

// =========================================================================================
// holes
// =========================================================================================

CheckResult Verifier::holes() {
  CheckResult r;
  r.name = "holes";
  r.what =
      "no hole seed lies in a closed mesh triangle, and every mesh boundary edge (in exactly one triangle) is a "
      "subsegment of an input segment";
  Part seeds{"hole_seeds", "no hole seed inside or on a mesh triangle"};
  for (std::size_t i = 0; i < in_.holes.size(); ++i) {
    const Point2& s = in_.holes[i];
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) continue;  // reported as an input problem
    for (Index t = 0; t < mesh_.triangles.size(); ++t) {
      if (!topo_.triangle_valid(t)) continue;
      const auto& v = mesh_.triangles[t].v;
      const Point2 &a = P_[v[0]], &b = P_[v[1]], &c = P_[v[2]];
      // Exact bounding-box rejection first (double comparisons), then exact orientation.
      if (s.x < std::min({a.x, b.x, c.x}) || s.x > std::max({a.x, b.x, c.x}) || s.y < std::min({a.y, b.y, c.y}) ||
          s.y > std::max({a.y, b.y, c.y})) {
        continue;
      }
      const int o1 = exact::orient(a, b, s), o2 = exact::orient(b, c, s), o3 = exact::orient(c, a, s);
      const bool pos = o1 > 0 || o2 > 0 || o3 > 0, neg = o1 < 0 || o2 < 0 || o3 < 0;
      if (pos && neg) continue;  // strictly outside (for either orientation of the triangle)
      seeds.add([&] {
        json w{{"hole", i + in_.first_index}, {"x", s.x}, {"y", s.y}};
        w["in_triangle"] = triangle_json(t);
        return w;
      });
    }
  }
  Part boundary{"boundary_edges", "every mesh boundary edge is a subsegment (an edge of an input segment's chain)"};
  std::size_t nb = 0;
  for (const auto& e : topo_.edges()) {
    if (e.kind != MeshTopology::EdgeKind::Boundary) continue;
    ++nb;
    if (!is_subsegment(e.u, e.v)) {
      boundary.add([&] {
        json w = edge_json(e.u, e.v);
        w["triangle"] = MeshTopology::triangle_of(e.h_uv != kNoIndex ? e.h_uv : e.h_vu) + mesh_.first_index;
        return w;
      });
    }
  }
  boundary.extra["boundary_edges"] = nb;
  boundary.extra["segments_without_chain"] = segments_without_chain_;
  r.passed = seeds.passed() && boundary.passed();
  r.worst = json{{"seeds_in_triangles", seeds.count}, {"boundary_edges_not_on_segments", boundary.count}};
  if (!seeds.witnesses.empty()) r.witness = seeds.witnesses[0];
  else if (!boundary.witnesses.empty()) r.witness = boundary.witnesses[0];
  r.details = json{{"hole_seeds", in_.holes.size()}, {"parts", json::array({seeds.to_json(), boundary.to_json()})}};
  r.summary = std::to_string(seeds.count) + " seed(s) in triangles, " + std::to_string(boundary.count) + " of " +
              std::to_string(nb) + " boundary edges not on segments";
  return r;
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

// =========================================================================================

Report Verifier::run() {
  if (!std::isfinite(opt_.segment_ulps) || opt_.segment_ulps < 0) {
    throw std::invalid_argument("segment_ulps must be a finite number >= 0");
  }
  if (!std::isfinite(opt_.segment_tol) || opt_.segment_tol < 0) {
    throw std::invalid_argument("segment_tol must be a finite number >= 0");
  }
  // Unknown theorem names and bad angle bounds throw std::invalid_argument before any work.
  const std::vector<const TheoremCheck*> theorems = select_theorems(opt_.theorems);
  if (!known_augmenter(opt_.augmenter)) {
    throw std::invalid_argument("unknown augmenter '" + opt_.augmenter + "' (bra, bra-all, fsa, fsa-all)");
  }
  // AngleBound validates the bounds (throws std::invalid_argument): fail before any work.
  for (const auto& bound : {opt_.min_angle_deg, opt_.max_angle_deg}) {
    if (bound) {
      [[maybe_unused]] const AngleBound check(*bound);
    }
  }

  // Wall-clock seconds per phase, reported in the setup (what a 10^6-triangle run
  // spends where).
  json timings = json::object();
  auto clock = start_;
  const auto lap = [&](const char* phase) {
    const auto now = std::chrono::steady_clock::now();
    timings[phase] = std::chrono::duration<double>(now - clock).count();
    clock = now;
  };
  lap("mesh_topology");
  dom_ = build_input_domain(in_);
  lap("input_domain");
  // What the input does not define, the verifier does not judge (README "The contract"): a
  // hole seed on a segment or an input point removes an undefined side, and an empty domain
  // has nothing to cover. Both are input errors (drlab verify exits 2), as they are for
  // drlab mesh, decided here from the input alone.
  for (std::size_t h = 0; h < dom_.hole_face.size(); ++h) {
    if (dom_.hole_face[h] == InputDomain::kOnSegment) {
      throw std::invalid_argument("hole " + std::to_string(static_cast<long long>(h) + in_.first_index) +
                                  " of the input lies on a segment or an input point: which side it removes is "
                                  "undefined");
    }
  }
  if (dom_.domain_area2.sign() == 0) {
    throw std::invalid_argument("the input's domain is empty (its area, computed from the input, is 0): there is "
                                "nothing for a mesh to cover");
  }
  compute_orientations();
  index_vertices();
  build_grid();
  lap("preparation");
  complex_local();
  lap("complex_local");
  CheckResult conf = conformality();
  lap("conformality");
  CheckResult del = delaunay();
  lap("delaunay");
  CheckResult ang = angles();
  lap("angles");
  CheckResult hol = holes();
  lap("holes");
  CheckResult cpx = complex_finish();
  lap("complex_coverage");

  Report report;
  report.checks = {std::move(cpx), std::move(del), std::move(conf), std::move(ang), std::move(hol)};
  json input_assumptions = nullptr;  // with theorem checks: the input's classification
  if (!theorems.empty()) {
    const LfsIndex lfs(in_);
    lap("lfs_index");
    std::vector<Index> on_segment(P_.size(), kNoIndex);
    for (std::size_t s = 0; s < chain_.size(); ++s) {
      for (std::size_t i = 1; i + 1 < chain_[s].size(); ++i) on_segment[chain_[s][i]] = static_cast<Index>(s);
    }
    IntegralOptions io;
    io.gap = opt_.integral_gap;
    io.deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(opt_.integral_seconds));
    IntegralCache integrals(in_, lfs, io);
    integrals.set_to_gap(opt_.integral_to_gap);
    const InputAssumptions assumptions(in_);
    const TheoremInput ti{in_, mesh_, report, opt_, lfs, on_segment, integrals, &assumptions};
    auto results = run_theorem_checks(theorems, ti, opt_.threads);
    for (std::size_t i = 0; i < results.size(); ++i) {
      timings[std::string(theorems[i]->name)] = results[i].second;
      report.checks.push_back(std::move(results[i].first));
    }
    // The hypotheses about the input that the checks read, in the report (drlab info has the
    // witnesses): theta*, the largest degree, each assumption and the theorems they open.
    const nlohmann::json& a = assumptions.get();
    json held = json::object();
    for (const auto& x : a.at("assumptions")) held[x.at("name").get<std::string>()] = x.at("holds");
    json opened = json::object();
    for (const auto& t : a.at("theorems")) opened[t.at("name").get<std::string>()] = t.at("input_hypotheses_hold");
    input_assumptions = json{{"theta_star_deg", a.at("theta_star_deg")},
                             {"max_degree", a.at("max_degree").at("degree")},
                             {"assumptions_hold", held},
                             {"theorems_input_hypotheses_hold", opened},
                             {"witnesses", "drlab info INPUT (its \"assumptions\" block)"}};
    lap("theorem_checks");
  }
  std::size_t used = 0, boundary = 0;
  for (Index v = 0; v < P_.size(); ++v) used += topo_.vertex_used(v);
  for (const auto& e : topo_.edges()) boundary += e.kind == MeshTopology::EdgeKind::Boundary;
  json options{{"constrained", opt_.constrained},
               {"segment_tol", opt_.segment_tol},
               {"segment_ulps", opt_.segment_ulps},
               {"min_angle_deg", opt_.min_angle_deg ? json(*opt_.min_angle_deg) : json(nullptr)},
               {"max_angle_deg", opt_.max_angle_deg ? json(*opt_.max_angle_deg) : json(nullptr)},
               {"theorems", opt_.theorems},
               {"kappa_hat_deg", opt_.kappa_hat_deg ? json(*opt_.kappa_hat_deg) : json(nullptr)},
               {"kappa_deg", opt_.kappa_deg ? json(*opt_.kappa_deg) : json(nullptr)},
               {"integral_gap", opt_.integral_gap},
               {"integral_seconds", opt_.integral_seconds},
               {"integral_to_gap", opt_.integral_to_gap},

               {"augmented", opt_.augmented != nullptr},
               {"augmenter", opt_.augmenter.empty() ? json(nullptr) : json(opt_.augmenter)}};
  report.setup = json{
      {"options", options},
      {"arithmetic",
       "exact, on the coordinates as written: GMP rationals for every reported value, GMP integers over a common "
       "power of two for per-triangle and per-edge signs; angle bounds via MPFR brackets with directed rounding"},
      {"numbering", {{"mesh_first_index", mesh_.first_index}, {"input_first_index", in_.first_index}}},
      {"mesh",
       {{"vertices", P_.size()},
        {"vertices_in_triangles", used},
        {"triangles", mesh_.triangles.size()},
        {"edges", topo_.edges().size()},
        {"boundary_edges", boundary}}},
      {"input",
       {{"points", in_.points.size()},
        {"segments", in_.segments.size()},
        {"holes", in_.holes.size()},
        {"faces", dom_.faces.size()},
        {"domain_area", rational_json(dom_.domain_area2 / 2)},
        {"problems", dom_.problems}}},
      {"input_assumptions", input_assumptions},
      {"timings_s", timings}};
  return report;
}

}  // namespace

// =========================================================================================
// Public API
// =========================================================================================

json CheckResult::to_json() const {
  return json{{"name", name},       {"what", what},   {"status", passed ? "PASS" : "FAIL"}, {"passed", passed},
              {"summary", summary}, {"worst", worst}, {"witness", witness},                 {"details", details}};
}

bool Report::passed() const {
  return !checks.empty() && std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.passed; });
}

const CheckResult* Report::find(const std::string& name) const {
  for (const auto& c : checks) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

json Report::to_json() const {
  json cs = json::array();
  for (const auto& c : checks) cs.push_back(c.to_json());
  json j = envelope<json>(kReportSchema);
  j["what"] =
      "exact verification of a triangle mesh against its input PSLG (thesis Assumption 2.2.2: complex, "
      "Delaunay, conformality, quality), independent of the meshing engine";
  j["passed"] = passed();
  j["setup"] = setup;
  j["checks"] = cs;
  return j;
}

Report verify_mesh(const Pslg& input, const TriMesh& mesh, const Options& options) {
  Verifier v(input, mesh, options);
  return v.run();
}

}  // namespace drlab::verify
