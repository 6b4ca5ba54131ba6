#include "verify/mesh/input_domain.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace drlab::verify {

namespace {

constexpr std::size_t kMaxProblems = 50;

void add_problem(InputDomain& d, std::string message) {
  if (d.problems.size() < kMaxProblems) d.problems.push_back(std::move(message));
}

// Bit pattern of a coordinate with -0 folded into +0, so equal numbers hash equally.
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x == 0.0 ? 0.0 : x); }

struct PointKeyHash {
  std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& k) const {
    return std::hash<std::uint64_t>()(k.first * 0x9E3779B97F4A7C15ull ^ k.second);
  }
};

struct UnionFind {
  std::vector<Index> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), Index{0}); }
  Index find(Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(Index a, Index b) { parent[find(a)] = find(b); }
};

bool in_closed_box(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

}  // namespace

WindingResult winding_number(const std::vector<Point2>& walk, const Point2& p) {
  // Sunday's crossing rule with exact orientation: an upward edge with p strictly left
  // counts +1, a downward edge with p strictly right counts -1. A point on the walk is
  // reported as such (the winding number is then meaningless).
  WindingResult r;
  const std::size_t m = walk.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Point2& a = walk[i];
    const Point2& b = walk[(i + 1) % m];
    const bool up = a.y <= p.y && b.y > p.y;
    const bool down = a.y > p.y && b.y <= p.y;
    const bool boxed = in_closed_box(a, b, p);
    if (!up && !down && !boxed) continue;
    const int o = exact::orient(a, b, p);
    if (boxed && o == 0) {
      r.on_boundary = true;
      return r;
    }
    if (up && o > 0) ++r.winding;
    if (down && o < 0) --r.winding;
  }
  return r;
}

InputDomain build_input_domain(const Pslg& in) {
  InputDomain d;
  const std::size_t n = in.points.size();
  const auto finite = [&](Index i) { return std::isfinite(in.points[i].x) && std::isfinite(in.points[i].y); };

  // 1. Coincident input points are one vertex of the planar graph.
  d.canonical.resize(n);
  {
    std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, Index, PointKeyHash> first;
    first.reserve(n);
    for (Index i = 0; i < n; ++i) {
      d.canonical[i] = i;
      if (!finite(i)) {
        add_problem(d, "input point " + std::to_string(i + in.first_index) + " is not finite");
        continue;
      }
      const auto [it, fresh] = first.try_emplace({bits(in.points[i].x), bits(in.points[i].y)}, i);
      if (!fresh) {
        d.canonical[i] = it->second;
        add_problem(d, "input point " + std::to_string(i + in.first_index) + " coincides with point " +
                           std::to_string(it->second + in.first_index));
      }
    }
  }

  // 2. Segments -> edges of the graph (duplicates share one edge).
  struct GEdge {
    Index p, q;
  };
  std::vector<GEdge> edges;
  std::vector<Index> seg_edge(in.segments.size(), kNoIndex);
  std::vector<int> seg_dir(in.segments.size(), 0);
  {
    std::unordered_map<std::uint64_t, Index> by_key;
    d.segments.resize(in.segments.size());
    for (std::size_t s = 0; s < in.segments.size(); ++s) {
      const Segment& sg = in.segments[s];
      auto& out = d.segments[s];
      const std::string name = "input segment " + std::to_string(s + in.first_index);
      if (sg.a >= n || sg.b >= n) {
        add_problem(d, name + " has an endpoint index out of range");
        continue;
      }
      if (!finite(sg.a) || !finite(sg.b)) continue;
      out.a = d.canonical[sg.a];
      out.b = d.canonical[sg.b];
      if (out.a == out.b) {
        add_problem(d, name + " has zero length");
        continue;
      }
      out.usable = true;
      const Index lo = std::min(out.a, out.b), hi = std::max(out.a, out.b);
      const std::uint64_t key = (static_cast<std::uint64_t>(lo) << 32) | hi;
      const auto [it, fresh] = by_key.try_emplace(key, static_cast<Index>(edges.size()));
      if (fresh) {
        edges.push_back({out.a, out.b});
      } else {
        add_problem(d, name + " duplicates an earlier segment");
      }
      seg_edge[s] = it->second;
      seg_dir[s] = edges[it->second].p == out.a ? 0 : 1;
      Rational l2;
      exact::squared_distance(in.points[out.a], in.points[out.b], l2);
      d.sum_squared_lengths += l2;
    }
  }

  // 3. Half-edges 2e (p -> q) and 2e + 1 (q -> p), sorted counter-clockwise about their
  // origins. The comparator is exact: upper half-plane [0, pi) before lower, then by
  // orientation within a half-plane (a strict weak order there).
  const std::size_t nh = 2 * edges.size();
  const auto org = [&](Index h) { return (h & 1) ? edges[h >> 1].q : edges[h >> 1].p; };
  const auto dst = [&](Index h) { return (h & 1) ? edges[h >> 1].p : edges[h >> 1].q; };
  std::vector<Index> out_start(n + 1, 0), out(nh), pos(nh);
  for (Index h = 0; h < nh; ++h) ++out_start[org(h) + 1];
  for (std::size_t v = 0; v < n; ++v) out_start[v + 1] += out_start[v];
  {
    std::vector<Index> fill(out_start.begin(), out_start.end() - 1);
    for (Index h = 0; h < nh; ++h) out[fill[org(h)]++] = h;
  }
  for (Index v = 0; v < n; ++v) {
    const Point2& pv = in.points[v];
    auto* first = out.data() + out_start[v];
    auto* last = out.data() + out_start[v + 1];
    std::sort(first, last, [&](Index h1, Index h2) {
      const Point2& a = in.points[dst(h1)];
      const Point2& b = in.points[dst(h2)];
      const bool ua = exact::upper_half(pv, a), ub = exact::upper_half(pv, b);
      if (ua != ub) return ua;
      return exact::orient(pv, a, b) > 0;
    });
    // Indices, not `it + 1 < last`: with no segment at all out.data() is null, and null + 1
    // is undefined behaviour (UBSan, on a PSLG of a single point).
    for (Index i = out_start[v]; i + 1 < out_start[v + 1]; ++i) {
      const Point2& a = in.points[dst(out[i])];
      const Point2& b = in.points[dst(out[i + 1])];
      if (exact::upper_half(pv, a) == exact::upper_half(pv, b) && exact::orient(pv, a, b) == 0) {
        add_problem(d, "two input segments overlap along a ray from point " + std::to_string(v + in.first_index));
      }
    }
    for (Index i = out_start[v]; i < out_start[v + 1]; ++i) pos[out[i]] = i - out_start[v];
  }

  // 4. Trace walks with the face on the left.
  std::vector<int> walk_of(nh, -1);
  std::vector<std::vector<Point2>> walk_points;
  std::vector<Index> walk_first_vertex;
  for (Index h0 = 0; h0 < nh; ++h0) {
    if (walk_of[h0] >= 0) continue;
    const int w = static_cast<int>(walk_points.size());
    walk_points.emplace_back();
    walk_first_vertex.push_back(org(h0));
    exact::AreaAccumulator area2;  // exact, as an integer over a power of two
    Index h = h0;
    do {
      walk_of[h] = w;
      const Point2& a = in.points[org(h)];
      const Point2& b = in.points[dst(h)];
      walk_points.back().push_back(a);
      // a.x * b.y - b.x * a.y, the shoelace term, exactly.
      area2.add_cross(Point2{0, 0}, a, b);
      const Index v = dst(h);
      const Index deg = out_start[v + 1] - out_start[v];
      const Index r = h ^ 1;  // v -> a
      h = out[out_start[v] + (pos[r] + deg - 1) % deg];
    } while (h != h0);
    d.walk_area2.push_back(area2.value());
  }
  const std::size_t nw = walk_points.size();

  // 5. Components, and bounding boxes of the walks for a cheap containment pre-test.
  UnionFind uf(n);
  for (const GEdge& e : edges) uf.unite(e.p, e.q);
  struct BBox {
    double xlo, xhi, ylo, yhi;
    [[nodiscard]] bool contains(const Point2& p) const {
      return xlo <= p.x && p.x <= xhi && ylo <= p.y && p.y <= yhi;
    }
  };
  std::vector<BBox> box(nw);
  for (std::size_t w = 0; w < nw; ++w) {
    BBox b{walk_points[w][0].x, walk_points[w][0].x, walk_points[w][0].y, walk_points[w][0].y};
    for (const Point2& p : walk_points[w]) {
      b.xlo = std::min(b.xlo, p.x);
      b.xhi = std::max(b.xhi, p.x);
      b.ylo = std::min(b.ylo, p.y);
      b.yhi = std::max(b.yhi, p.y);
    }
    box[w] = b;
  }
  std::vector<int> face_of_walk(nw, InputDomain::kUnbounded);
  std::vector<int> positive;
  for (std::size_t w = 0; w < nw; ++w) {
    if (d.walk_area2[w].sign() > 0) {
      face_of_walk[w] = static_cast<int>(d.faces.size());
      positive.push_back(static_cast<int>(w));
      InputDomain::Face f;
      f.outer_walk = static_cast<int>(w);
      f.area2 = d.walk_area2[w];
      d.faces.push_back(std::move(f));
    }
  }
  // The innermost positive walk (of another component) strictly containing p: since such
  // walks are nested or disjoint, the one of least area among those containing p.
  const auto innermost = [&](const Point2& p, Index exclude_component, bool& touches) {
    int best = -1;
    touches = false;
    for (int w : positive) {
      if (exclude_component != kNoIndex && uf.find(walk_first_vertex[w]) == exclude_component) continue;
      if (!box[w].contains(p)) continue;
      if (best >= 0 && d.walk_area2[w] >= d.walk_area2[best]) continue;
      const WindingResult r = winding_number(walk_points[w], p);
      if (r.on_boundary) {
        touches = true;
        continue;
      }
      if (r.winding != 0) best = w;
    }
    return best;
  };

  // 6. Nest component outer walks in faces.
  for (std::size_t w = 0; w < nw; ++w) {
    if (d.walk_area2[w].sign() > 0) continue;
    const Index comp = uf.find(walk_first_vertex[w]);
    bool touches = false;
    const int host = innermost(in.points[walk_first_vertex[w]], comp, touches);
    if (touches) {
      add_problem(d, "an input component touches another at point " +
                         std::to_string(walk_first_vertex[w] + in.first_index));
    }
    if (host >= 0) {
      const int f = face_of_walk[host];
      face_of_walk[w] = f;
      d.faces[f].inner_walks.push_back(static_cast<int>(w));
      d.faces[f].area2 += d.walk_area2[w];
    }
  }

  // 7. Hole seeds remove the face containing them.
  d.hole_face.assign(in.holes.size(), InputDomain::kUnbounded);
  for (std::size_t i = 0; i < in.holes.size(); ++i) {
    const Point2& s = in.holes[i];
    const std::string name = "hole " + std::to_string(i + in.first_index);
    if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
      add_problem(d, name + " is not finite");
      d.hole_face[i] = InputDomain::kOnSegment;
      continue;
    }
    bool on_segment = false;
    for (const GEdge& e : edges) {
      const Point2& a = in.points[e.p];
      const Point2& b = in.points[e.q];
      if (in_closed_box(a, b, s) && exact::orient(a, b, s) == 0) {
        on_segment = true;
        break;
      }
    }
    if (on_segment) {
      add_problem(d, name + " lies on an input segment; it removes no face here, and the holes check "
                            "fails if it touches a mesh triangle");
      d.hole_face[i] = InputDomain::kOnSegment;
      continue;
    }
    bool touches = false;
    const int w = innermost(s, kNoIndex, touches);
    if (w >= 0) {
      d.hole_face[i] = face_of_walk[w];
      d.faces[face_of_walk[w]].has_hole_seed = true;
    }
  }
  for (auto& f : d.faces) {
    f.in_domain = !f.has_hole_seed;
    if (f.in_domain) d.domain_area2 += f.area2;
  }

  // 8. Faces on either side of each input segment.
  for (std::size_t s = 0; s < in.segments.size(); ++s) {
    if (seg_edge[s] == kNoIndex) continue;
    const Index h_ab = 2 * seg_edge[s] + static_cast<Index>(seg_dir[s]);
    d.segments[s].left_face = face_of_walk[walk_of[h_ab]];
    d.segments[s].right_face = face_of_walk[walk_of[h_ab ^ 1]];
  }
  return d;
}

}  // namespace drlab::verify
