#include "engine/mesh/triangulation.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "engine/kernel/predicates.h"

namespace drlab::mesh {

using kernel::Sign;
using kernel::orient2d;

namespace {
// Edge i of a triangle joins v[i+1] and v[i+2].
inline Index edge_from(const Tri& t, int i) { return t.v[next3(i)]; }
inline Index edge_to(const Tri& t, int i) { return t.v[prev3(i)]; }
}  // namespace

// ---------------------------------------------------------------------------------------
// Construction helpers
// ---------------------------------------------------------------------------------------

TriId Triangulation::new_tri(Index a, Index b, Index c) {
  const auto id = static_cast<TriId>(tris_.size());
  Tri t{};
  t.v[0] = a;
  t.v[1] = b;
  t.v[2] = c;
  t.n[0] = t.n[1] = t.n[2] = kNoTri;
  tris_.push_back(t);
  touch(id);
  return id;
}

int Triangulation::neighbor_index(TriId t, int i) const {
  const Tri& a = tris_[t];
  const Tri& b = tris_[a.n[i]];
  const Index from = edge_from(a, i), to = edge_to(a, i);
  for (int j = 0; j < 3; ++j) {
    if (edge_from(b, j) == to && edge_to(b, j) == from) return j;
  }
  throw std::logic_error("triangulation: neighbour does not share the edge");
}

void Triangulation::link_vertices(TriId t) {
  for (Index v : tris_[t].v) {
    if (v != kGhost) {
      journal_vtri(v);
      vtri_[v] = t;
    }
  }
}

void Triangulation::set_constrained(TriId t, int i, bool on) {
  const auto bit = static_cast<std::uint8_t>(1U << i);
  journal(t);
  Tri& a = tris_[t];
  a.constrained = on ? (a.constrained | bit) : (a.constrained & ~bit);
  const TriId u = a.n[i];
  if (u == kNoTri) return;
  const int j = neighbor_index(t, i);
  const auto bitj = static_cast<std::uint8_t>(1U << j);
  journal(u);
  Tri& b = tris_[u];
  b.constrained = on ? (b.constrained | bitj) : (b.constrained & ~bitj);
}

Index Triangulation::add_vertex(const Point2& p) {
  points_.push_back(p);
  vtri_.push_back(kNoTri);
  return static_cast<Index>(points_.size() - 1);
}

void Triangulation::open_journal() {
  journal_open_ = true;
  journal_tris_ = tris_.size();
  journal_points_ = points_.size();
  tri_journal_.clear();
  vtri_journal_.clear();
}

void Triangulation::close_journal() {
  journal_open_ = false;
  tri_journal_.clear();
  vtri_journal_.clear();
}

// Newest first, so that a slot written twice ends with the value it had when the journal
// opened; what was appended since (triangles, vertices) is cut off.
void Triangulation::undo_journal() {
  for (auto it = tri_journal_.rbegin(); it != tri_journal_.rend(); ++it) tris_[it->first] = it->second;
  for (auto it = vtri_journal_.rbegin(); it != vtri_journal_.rend(); ++it) vtri_[it->first] = it->second;
  tris_.resize(journal_tris_);
  vtri_.resize(journal_points_);
  points_.resize(journal_points_);
  close_journal();
}

InsertResult Triangulation::insert(const Point2& p, TriId hint) {
  // Reject a duplicate before allocating an id for it.
  if (has_triangles()) {
    const Location loc = locate(p, hint);
    if (loc.kind == Location::Kind::OnVertex) return {tris_[loc.tri].v[loc.index], false};
  } else {
    for (Index q : pending_) {
      if (points_[q] == p) return {q, false};
    }
  }
  const Index v = add_vertex(p);
  return insert_vertex(v, hint);
}

void Triangulation::build_first_triangle(Index a, Index b, Index c) {
  if (orient2d(points_[a], points_[b], points_[c]) == Sign::Negative) std::swap(b, c);
  // One finite triangle and three ghosts closing the hull (hull edges run clockwise,
  // each ghost (x, y, kGhost) lies to the left of x -> y).
  const TriId t = new_tri(a, b, c);
  const TriId g_ab = new_tri(b, a, kGhost);
  const TriId g_bc = new_tri(c, b, kGhost);
  const TriId g_ca = new_tri(a, c, kGhost);
  set_neighbors(t, 2, g_ab, 2);  // edge ab
  set_neighbors(t, 0, g_bc, 2);  // edge bc
  set_neighbors(t, 1, g_ca, 2);  // edge ca
  // Ghost-ghost edges (x, kGhost): g_ab = (b,a,G): edge opposite b is (a,G), shared with
  // g_ca = (a,c,G) whose edge opposite c is (G,a).
  set_neighbors(g_ab, 0, g_ca, 1);
  set_neighbors(g_ab, 1, g_bc, 0);  // (G,b) with g_bc's (b,G) opposite c
  set_neighbors(g_bc, 1, g_ca, 0);  // (G,c) with g_ca's (c,G)
  link_vertices(t);
  last_ = t;
}

InsertResult Triangulation::insert_vertex(Index v, TriId hint) {
  touched_.clear();
  const Point2& p = points_[v];
  if (!has_triangles()) {
    for (Index q : pending_) {
      if (points_[q] == p) return {q, false};
    }
    pending_.push_back(v);
    if (pending_.size() < 3) return {v, true};
    // The first two pending points are distinct; wait for one off their line.
    std::size_t k = 2;
    while (k < pending_.size() &&
           orient2d(points_[pending_[0]], points_[pending_[1]], points_[pending_[k]]) == Sign::Zero) {
      ++k;
    }
    if (k == pending_.size()) return {v, true};
    std::vector<Index> rest;
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      if (i != 0 && i != 1 && i != k) rest.push_back(pending_[i]);
    }
    build_first_triangle(pending_[0], pending_[1], pending_[k]);
    pending_.clear();
    for (Index q : rest) insert_vertex(q, last_);
    touched_.clear();  // the whole triangulation is new; callers see it via tri_slots()
    for (TriId t = 0; t < tris_.size(); ++t) touched_.push_back(t);
    debug_check("first triangle");
    return {v, true};
  }
  const Location loc = locate(p, hint);
  switch (loc.kind) {
    case Location::Kind::OnVertex:
      return {tris_[loc.tri].v[loc.index], false};
    case Location::Kind::OnEdge: {
      // Split from the side with the smaller slot, whichever side the walk arrived from:
      // the slot layout (and so the order of triangles in the output) must not depend on
      // the walk's hint, or a replay from the event log could number triangles differently.
      TriId t = loc.tri;
      int i = loc.index;
      const TriId u = tris_[t].n[i];
      if (u < t && !tris_[u].is_ghost()) {
        i = neighbor_index(t, i);
        t = u;
      }
      insert_on_edge(t, i, v);
      break;
    }
    case Location::Kind::InTriangle:
    case Location::Kind::Outside:  // a ghost triangle splits like any other
      insert_in_triangle(loc.tri, v);
      break;
    case Location::Kind::Empty:
      throw std::logic_error("triangulation: locate on an empty triangulation");
  }
  legalize(v);
  last_ = vtri_[v];
  debug_check("insert_vertex");
  return {v, true};
}

void Triangulation::reserve(std::size_t vertices) {
  points_.reserve(vertices);
  vtri_.reserve(vertices);
  tris_.reserve(2 * vertices + 8);
}

std::vector<Index> Triangulation::insert_points(const std::vector<Point2>& pts) {
  // The sort only compares coordinates (Less_x_2, Less_y_2), which are exact on doubles in any
  // kernel: Simple_cartesian<double> gives the order that the filtered kernel gives, and its
  // header costs half the compile time of the filtered kernel's (3 s of CPU less for this file).
  using K = CGAL::Simple_cartesian<double>;
  const auto base = static_cast<Index>(points_.size());
  // A triangulation of n points has about 2n triangles (ghosts included): reserve once
  // instead of paying for reallocation and page faults while growing.
  points_.reserve(points_.size() + pts.size());
  vtri_.reserve(vtri_.size() + pts.size());
  tris_.reserve(tris_.size() + 2 * pts.size() + 8);
  std::vector<std::pair<K::Point_2, Index>> order;
  order.reserve(pts.size());
  for (const auto& p : pts) {
    order.emplace_back(K::Point_2(p.x, p.y), add_vertex(p));
  }
  using Map = CGAL::First_of_pair_property_map<std::pair<K::Point_2, Index>>;
  using Traits = CGAL::Spatial_sort_traits_adapter_2<K, Map>;
  // BRIO Hilbert order (Amenta, Choi, Rote), as CGAL's own range insertion uses: walks
  // stay short and the randomised rounds keep the expected cost of flipping linear.
  CGAL::spatial_sort(order.begin(), order.end(), Traits(Map()));
  std::vector<Index> ids(pts.size());
  TriId hint = last_;
  for (const auto& [cgp, v] : order) {
    (void)cgp;
    const InsertResult r = insert_vertex(v, hint);
    ids[v - base] = r.vertex;
    if (has_triangles() && vtri_[r.vertex] != kNoTri) hint = vtri_[r.vertex];
  }
  return ids;
}

InsertResult Triangulation::split_edge(Index a, Index b, const Point2& p) {
  TriId t = kNoTri;
  int i = -1;
  if (!find_edge(a, b, t, i)) return {};
  const TriId u = tris_[t].n[i];
  const Index c = tris_[t].v[i];
  const Index d = tris_[u].v[neighbor_index(t, i)];
  const Point2& pa = points_[a];
  const Point2& pb = points_[b];
  if (p == pa || p == pb) return {};  // a split point on an endpoint: nothing to split
  // The common case: the four triangles (c,a,p), (c,p,b), (d,b,p), (d,p,a) are all
  // counter-clockwise (a ghost apex contributes the hull side) and, on a hull edge, p is not
  // inside the hull line (outwards is fine: the flips of legalize() restore convexity at a
  // and b). Then the split is the plain edge split followed by Lawson's flips.
  auto ccw = [&](Index x, const Point2& q, const Point2& r) {
    return x == kGhost || orient2d(points_[x], q, r) == Sign::Positive;
  };
  bool plain = ccw(c, pa, p) && ccw(c, p, pb) && ccw(d, pb, p) && ccw(d, p, pa);
  if (plain && (c == kGhost || d == kGhost)) {
    const Sign side = orient2d(pa, pb, p);
    const Index apex = c == kGhost ? d : c;
    if (side != Sign::Zero && side == orient2d(pa, pb, points_[apex])) plain = false;
  }
  touched_.clear();
  flip_stack_.clear();
  if (plain) {
    const Index v = add_vertex(p);
    insert_on_edge(t, i, v);
    legalize(v);
    last_ = vtri_[v];
    debug_check("split_edge");
    return {v, true};
  }
  // The rounded point is off the line ab on the wrong side of a flat (or near-flat)
  // neighbour, or inside a hull edge. The split is still made combinatorially at p (it is
  // on the segment by construction, up to its rounding), and the star of p is then
  // repaired by flips decided by exact orientations (repair_star); a repair that cannot
  // succeed without crossing a constrained edge is undone, and only then does the split
  // fail. The undo reads the journal of what the split and the repair overwrote (journal() in
  // triangulation.h), so a failed repair costs what the repair did.
  // Only here can p coincide with an existing vertex: in the plain case p is strictly inside
  // the cones at c and d, so it is none of a, b, c, d, and the two triangles beside ab hold no
  // other vertex. A point that rounds onto a vertex (typically c or d: an input vertex less
  // than an ulp off the segment, which is the rounded midpoint) must not become a second
  // vertex at the same place (issue 26: the run ended `ok` with an isolated duplicate). The
  // caller gets the vertex it coincides with. It is found by point location from t, exact
  // orientations in a valid triangulation: a vertex at p is a corner of the triangle that holds
  // p, which the walk reports as OnVertex (the scan of every vertex it replaces made each such
  // split O(n)). The walk's random state is put back, so that the walks after it are the ones a
  // run made before.
  {
    const std::uint64_t rng = walk_rng_;
    const Location at = locate(p, t);
    walk_rng_ = rng;
    if (at.kind == Location::Kind::OnVertex) return {tris_[at.tri].v[at.index], false};
  }
  const bool was_constrained = tris_[t].is_constrained(i);
  const int* marker_it = constraint_marker_.find(a, b);
  const int marker = marker_it == nullptr ? 0 : *marker_it;
  const bool had_marker = marker_it != nullptr;
  open_journal();
  const Index v = add_vertex(p);
  insert_on_edge(t, i, v);
  flip_stack_.clear();
  if (!repair_flat()) {
    undo_journal();
    if (was_constrained) {
      constraint_marker_.erase(a, v);
      constraint_marker_.erase(v, b);
      if (had_marker) constraint_marker_.set(a, b, marker);
    }
    touched_.clear();
    debug_check("split_edge (undone)");
    return {};
  }
  close_journal();
  // Only edges of triangles the split and the repair rewrote can have lost the
  // (constrained) Delaunay property: Lawson's flips over them, as after insert_constraint.
  std::vector<std::pair<Index, Index>> edges;
  for (TriId r : touched_) {
    for (int k = 0; k < 3; ++k) edges.emplace_back(edge_from(tris_[r], k), edge_to(tris_[r], k));
  }
  legalize_edges(edges);
  last_ = vtri_[v];
  debug_check("split_edge (repaired)");
  return {v, true};
}

// Makes the triangulation valid again after a combinatorial split whose point is off its
// edge's line: every finite triangle the split (or this repair) rewrote counter-clockwise,
// and the hull convex at every ghost triangle it rewrote. Each defect is removed by one
// flip, decided by exact predicates only:
//  - a finite triangle that is clockwise or flat is nearly flat (its corners are within a
//    rounding of a line): its longest edge (exact distance comparisons), the one opposite
//    the corner that lies between the other two, is flipped, which puts that corner into
//    the triangle beyond; if that edge is constrained, the next longest unconstrained one;
//  - a hull reflex at a vertex r (the next hull vertex strictly beyond the hull edge
//    into r) means r lies inside the hull: the edge from r to the ghost vertex is flipped,
//    which makes a flat triangle outside the domain (Lawson's convexity repair).
// Never flips a constrained edge; false when a defect is left whose edges are all
// constrained (a point would have to cross a segment: the coordinates cannot resolve it)
// or after a bounded number of flips.
bool Triangulation::repair_flat() {
  for (int flips = 0; flips < 512; ++flips) {
    bool defect = false;
    bool fixed = false;
    for (std::size_t q = 0; q < touched_.size() && !fixed; ++q) {
      const TriId f = touched_[q];
      const Tri tr = tris_[f];
      const int g = tr.index_of(kGhost);
      if (g >= 0) {
        // Ghost (w, r, kGhost) rotated: its edges to the ghost vertex are opposite w and r.
        for (int e : {next3(g), prev3(g)}) {
          if (!in_conflict(f, apex_across(f, e)) || !flippable(f, e)) continue;
          defect = true;
          flip(f, e);
          fixed = true;
          break;
        }
        continue;
      }
      const Point2* c[3] = {&points_[tr.v[0]], &points_[tr.v[1]], &points_[tr.v[2]]};
      if (orient2d(*c[0], *c[1], *c[2]) == Sign::Positive) continue;
      defect = true;
      // Edges by decreasing length (edge k joins corners k+1 and k+2).
      int order[3] = {0, 1, 2};
      auto longer = [&](int e1, int e2) {
        // Edges e1 and e2 share corner s; edge e1 runs from s to corner e2, e2 from s to e1.
        if (e1 == e2) return false;
        const int shared = 3 - e1 - e2;
        return kernel::compare_distance(*c[shared], *c[e2], *c[e1]) == Sign::Positive;
      };
      std::sort(order, order + 3, [&](int x, int y) { return longer(x, y) || (!longer(y, x) && x < y); });
      for (int e : order) {
        if (tr.is_constrained(e) || !flippable(f, e)) continue;
        const TriId nb = tr.n[e];
        const bool ghost_beyond = tris_[nb].is_ghost();
        const std::uint8_t ghost_flag = tris_[nb].outside;
        flip(f, e);
        if (ghost_beyond) {
          // A hull edge flipped: both triangles are ghosts now, outside as ghosts are.
          journal(f);
          journal(nb);
          tris_[f].outside = ghost_flag;
          tris_[nb].outside = ghost_flag;
        }
        fixed = true;
        break;
      }
    }
    if (!defect) return true;
    if (!fixed) return false;
  }
  return false;
}

// Lawson's flips until every listed edge (and every edge a flip creates) is locally
// (constrained) Delaunay from both sides.
void Triangulation::legalize_edges(std::vector<std::pair<Index, Index>>& edges) {
  while (!edges.empty()) {
    auto [x, y] = edges.back();
    edges.pop_back();
    TriId e_t = kNoTri;
    int e_i = -1;
    if (x == kGhost || !find_edge(x, y, e_t, e_i)) {
      if (y == kGhost || !find_edge(y, x, e_t, e_i)) continue;  // flipped away meanwhile
      std::swap(x, y);
    }
    if (tris_[e_t].is_constrained(e_i)) continue;
    const TriId e_u = tris_[e_t].n[e_i];
    const Index q = tris_[e_u].v[neighbor_index(e_t, e_i)];
    const Index p = tris_[e_t].v[e_i];
    if (!in_conflict(e_t, q) && !in_conflict(e_u, p)) continue;
    flip(e_t, e_i);
    edges.emplace_back(p, x);
    edges.emplace_back(x, q);
    edges.emplace_back(q, y);
    edges.emplace_back(y, p);
  }
}

void Triangulation::rewrite(TriId x, Index v0, Index v1, Index v2, TriId m0, TriId m1, TriId m2, bool k0, bool k1,
                            bool k2) {
  journal(x);
  Tri& tr = tris_[x];
  tr.v[0] = v0;
  tr.v[1] = v1;
  tr.v[2] = v2;
  tr.n[0] = m0;
  tr.n[1] = m1;
  tr.n[2] = m2;
  tr.constrained = static_cast<std::uint8_t>((k0 ? 1 : 0) | (k1 ? 2 : 0) | (k2 ? 4 : 0));
}

// Splits triangle t = (a, b, c) into (a, b, p), (b, c, p), (c, a, p).
void Triangulation::insert_in_triangle(TriId t, Index p) {
  const Tri old = tris_[t];
  const Index a = old.v[0], b = old.v[1], c = old.v[2];
  const TriId t1 = new_tri(b, c, p);
  const TriId t2 = new_tri(c, a, p);
  touch(t);
  Tri& t0 = tris_[t];
  t0.v[0] = a;
  t0.v[1] = b;
  t0.v[2] = p;
  t0.constrained = static_cast<std::uint8_t>(old.is_constrained(2) ? 4 : 0);
  tris_[t1].constrained = static_cast<std::uint8_t>(old.is_constrained(0) ? 4 : 0);
  tris_[t2].constrained = static_cast<std::uint8_t>(old.is_constrained(1) ? 4 : 0);
  tris_[t1].outside = tris_[t2].outside = old.outside;
  // Outer neighbours.
  const TriId na = old.n[0], nb = old.n[1];
  // t0 keeps nc across ab (its index 2 is unchanged).
  const int ja = neighbor_index_raw(na, c, b);
  const int jb = neighbor_index_raw(nb, a, c);
  journal(na);
  journal(nb);
  tris_[t1].n[2] = na;
  tris_[na].n[ja] = t1;
  tris_[t2].n[2] = nb;
  tris_[nb].n[jb] = t2;
  // Inner edges around p.
  tris_[t].n[0] = t1;   // (b,p) opposite a
  tris_[t1].n[1] = t;   // (p,b) opposite c
  tris_[t1].n[0] = t2;  // (c,p) opposite b
  tris_[t2].n[1] = t1;  // (p,c) opposite a
  tris_[t2].n[0] = t;   // (a,p) opposite c
  tris_[t].n[1] = t2;   // (p,a) opposite b
  link_vertices(t);
  link_vertices(t1);
  link_vertices(t2);
  flip_stack_.push_back({t, 2});
  flip_stack_.push_back({t1, 2});
  flip_stack_.push_back({t2, 2});
}

// Splits edge i of t (and the neighbour across it) at p, which lies on the edge.
void Triangulation::insert_on_edge(TriId t, int i, Index p) {
  const TriId u = tris_[t].n[i];
  const int j = neighbor_index(t, i);
  const Tri ot = tris_[t], ou = tris_[u];
  const Index c = ot.v[i], a = ot.v[next3(i)], b = ot.v[prev3(i)];
  const Index d = ou.v[j];  // ou = (d, b, a)
  const bool split_constrained = ot.is_constrained(i);
  // Outer neighbours: t: (c,a) opposite b = n[prev3(i)], (b,c) opposite a = n[next3(i)].
  const TriId n_ca = ot.n[prev3(i)], n_bc = ot.n[next3(i)];
  const bool c_ca = ot.is_constrained(prev3(i)), c_bc = ot.is_constrained(next3(i));
  // u = (d, b, a): (a,d) opposite b = n[next3(j)], (d,b) opposite a = n[prev3(j)].
  const TriId n_ad = ou.n[next3(j)], n_db = ou.n[prev3(j)];
  const bool c_ad = ou.is_constrained(next3(j)), c_db = ou.is_constrained(prev3(j));

  const TriId t2 = new_tri(c, p, b);
  const TriId u2 = new_tri(d, p, a);
  touch(t);
  touch(u);
  rewrite(t, c, a, p, u2, t2, n_ca, split_constrained, false, c_ca);
  rewrite(t2, c, p, b, u, n_bc, t, split_constrained, c_bc, false);
  rewrite(u, d, b, p, t2, u2, n_db, split_constrained, false, c_db);
  rewrite(u2, d, p, a, t, n_ad, u, split_constrained, c_ad, false);
  tris_[t].outside = tris_[t2].outside = ot.outside;
  tris_[u].outside = tris_[u2].outside = ou.outside;
  journal(n_bc);
  journal(n_ad);
  tris_[n_bc].n[neighbor_index_raw(n_bc, c, b)] = t2;
  tris_[n_ad].n[neighbor_index_raw(n_ad, d, a)] = u2;
  link_vertices(t);
  link_vertices(t2);
  link_vertices(u);
  link_vertices(u2);
  if (split_constrained) {
    const int* it = constraint_marker_.find(a, b);
    const int marker = it == nullptr ? 0 : *it;
    if (it != nullptr) constraint_marker_.erase(a, b);
    constraint_marker_.set(a, p, marker);
    constraint_marker_.set(p, b, marker);
  }
  flip_stack_.push_back({t, 2});
  flip_stack_.push_back({t2, 1});
  flip_stack_.push_back({u, 2});
  flip_stack_.push_back({u2, 1});
}

// Index, in triangle x, of the edge joining `from` -> `to` (x's own orientation).
int Triangulation::neighbor_index_raw(TriId x, Index from, Index to) const {
  const Tri& tr = tris_[x];
  for (int k = 0; k < 3; ++k) {
    if (edge_from(tr, k) == from && edge_to(tr, k) == to) return k;
  }
  throw std::logic_error("triangulation: edge not found in neighbour");
}

// Whether flip(t, i) yields a triangulation, combinatorially: the apexes p and q on the two
// sides differ and are not joined already (else the flip would double the edge pq), and
// neither end of the edge is left with fewer than three triangles (the triangles beyond
// edges pa and bp are not the pair itself). Lawson's flips of a valid Delaunay triangulation
// always are; the repair's flips of a flat star around a rounded split point need not be
// (issue 26: a vertex 0.06 ulp off a segment made repair_flat flip such an edge, and
// flip() found no edge in a neighbour, an internal error).
bool Triangulation::flippable(TriId t, int i) const {
  const Tri& ot = tris_[t];
  const TriId u = ot.n[i];
  if (u == kNoTri || u == t) return false;
  const int j = neighbor_index(t, i);
  const Tri& ou = tris_[u];
  const Index p = ot.v[i], q = ou.v[j];
  if (p == q) return false;
  const TriId n_pa = ot.n[prev3(i)], n_bp = ot.n[next3(i)];
  const TriId n_aq = ou.n[next3(j)], n_qb = ou.n[prev3(j)];
  for (TriId x : {n_pa, n_bp, n_aq, n_qb}) {
    if (x == t || x == u) return false;
  }
  // An edge appears in both directions (in the triangles on its two sides), so a walk around
  // the finite end finds it; an edge to the ghost vertex exists iff that end is on the hull.
  TriId e_t = kNoTri;
  int e_i = -1;
  const Index from = p == kGhost ? q : p, to = p == kGhost ? p : q;
  return !find_edge(from, to, e_t, e_i);
}

// Flips edge i of t: t = (p, a, b), u = (q, b, a) become (p, a, q) and (p, q, b).
void Triangulation::flip(TriId t, int i) {
  const TriId u = tris_[t].n[i];
  const int j = neighbor_index(t, i);
  const Tri ot = tris_[t], ou = tris_[u];
  const Index p = ot.v[i], a = ot.v[next3(i)], b = ot.v[prev3(i)];
  const Index q = ou.v[j];
  const TriId n_pa = ot.n[prev3(i)], n_bp = ot.n[next3(i)];
  const bool c_pa = ot.is_constrained(prev3(i)), c_bp = ot.is_constrained(next3(i));
  const TriId n_aq = ou.n[next3(j)], n_qb = ou.n[prev3(j)];  // ou = (q, b, a)
  const bool c_aq = ou.is_constrained(next3(j)), c_qb = ou.is_constrained(prev3(j));
  // The two triangles of a flipped edge lie in one region (the edge was not constrained),
  // so their `outside` flags agree and stay as they are.
  rewrite(t, p, a, q, n_aq, u, n_pa, c_aq, false, c_pa);
  rewrite(u, p, q, b, n_qb, n_bp, t, c_qb, c_bp, false);
  journal(n_aq);
  journal(n_bp);
  tris_[n_aq].n[neighbor_index_raw(n_aq, q, a)] = t;
  tris_[n_bp].n[neighbor_index_raw(n_bp, p, b)] = u;
  link_vertices(t);
  link_vertices(u);
  touch(t);
  touch(u);
}

bool Triangulation::in_conflict(TriId t, Index q) const {
  if (q == kGhost) return false;
  return in_conflict(t, points_[q]);
}

bool Triangulation::in_conflict(TriId t, const Point2& pq) const {
  const Tri& tr = tris_[t];
  for (int k = 0; k < 3; ++k) {
    if (tr.v[k] == kGhost) {
      // The circumcircle of a ghost triangle degenerates to the open half-plane beyond
      // its hull edge (CGAL's convention for infinite faces).
      return orient2d(points_[tr.v[next3(k)]], points_[tr.v[prev3(k)]], pq) == Sign::Positive;
    }
  }
  return kernel::incircle(points_[tr.v[0]], points_[tr.v[1]], points_[tr.v[2]], pq) == Sign::Positive;
}

// Lawson's flips around the new vertex p: each stacked (triangle, edge) has p opposite
// the edge; flip while the vertex across the edge is in conflict, never across a
// constrained edge.
void Triangulation::legalize(Index p) {
  while (!flip_stack_.empty()) {
    auto [t, i] = flip_stack_.back();
    flip_stack_.pop_back();
    const Tri& tr = tris_[t];
    if (tr.v[i] != p) {
      const int k = tr.index_of(p);
      if (k < 0) continue;
      i = k;
    }
    if (tr.is_constrained(i)) continue;
    const TriId u = tr.n[i];
    const int j = neighbor_index(t, i);
    const Index q = tris_[u].v[j];
    if (!in_conflict(t, q)) continue;
    flip(t, i);
    // After the flip t = (p, a, q) and u = (p, q, b): their edges opposite p are index 0.
    flip_stack_.push_back({t, 0});
    flip_stack_.push_back({u, 0});
  }
}

// ---------------------------------------------------------------------------------------
// Point location: a stochastic visibility walk (Devillers, Pion, Teillaud: "Walking in a
// triangulation"), which terminates in any triangulation, constrained ones included.
// ---------------------------------------------------------------------------------------

Location Triangulation::locate(const Point2& p, TriId hint) const {
  Location loc;
  if (!has_triangles()) return loc;
  TriId t = hint < tris_.size() ? hint : (last_ < tris_.size() ? last_ : 0);
  if (tris_[t].is_ghost()) {
    const int g = tris_[t].index_of(kGhost);
    t = tris_[t].n[g];
  }
  const std::size_t limit = 4 * tris_.size() + 64;
  for (std::size_t steps = 0; steps < limit; ++steps) {
    const Tri& tr = tris_[t];
    const int g = tr.index_of(kGhost);
    if (g >= 0) {
      // Entered a ghost across its hull edge, so p is strictly outside that edge.
      loc.kind = Location::Kind::Outside;
      loc.tri = t;
      return loc;
    }
    walk_rng_ ^= walk_rng_ << 13;
    walk_rng_ ^= walk_rng_ >> 7;
    walk_rng_ ^= walk_rng_ << 17;
    const int start = static_cast<int>(walk_rng_ % 3);
    int zeros[3];
    int nzeros = 0;
    bool moved = false;
    for (int k = 0; k < 3; ++k) {
      const int i = (start + k) % 3;
      const Sign s = orient2d(points_[tr.v[next3(i)]], points_[tr.v[prev3(i)]], p);
      if (s == Sign::Negative) {
        t = tr.n[i];
        moved = true;
        break;
      }
      if (s == Sign::Zero) zeros[nzeros++] = i;
    }
    if (moved) continue;
    loc.tri = t;
    if (nzeros == 0) {
      loc.kind = Location::Kind::InTriangle;
    } else if (nzeros == 1) {
      loc.kind = Location::Kind::OnEdge;
      loc.index = zeros[0];
    } else {
      // On two edge lines inside the closed triangle: the corner they share.
      loc.kind = Location::Kind::OnVertex;
      loc.index = 3 - zeros[0] - zeros[1];
    }
    return loc;
  }
  throw std::logic_error("triangulation: point location did not terminate");
}

// ---------------------------------------------------------------------------------------
// Queries
// ---------------------------------------------------------------------------------------

void Triangulation::triangles_around(Index v, std::vector<TriId>& out) const {
  out.clear();
  const TriId start = vtri_[v];
  if (start == kNoTri) return;
  TriId t = start;
  do {
    out.push_back(t);
    const int i = tris_[t].index_of(v);
    t = tris_[t].n[next3(i)];
  } while (t != start && out.size() <= tris_.size());
}

bool Triangulation::find_edge(Index a, Index b, TriId& tri, int& i) const {
  if (a >= vtri_.size() || vtri_[a] == kNoTri) return false;
  const TriId start = vtri_[a];
  TriId t = start;
  std::size_t guard = 0;
  do {
    const Tri& tr = tris_[t];
    const int ia = tr.index_of(a);
    if (tr.v[next3(ia)] == b) {
      tri = t;
      i = prev3(ia);
      return true;
    }
    t = tr.n[next3(ia)];
  } while (t != start && ++guard <= tris_.size());
  return false;
}

bool Triangulation::triangles_beside(Index a, Index b, TriId& left, TriId& right) const {
  int i = -1;
  if (!find_edge(a, b, left, i)) return false;
  right = tris_[left].n[i];
  return true;
}

bool Triangulation::is_constrained_edge(Index a, Index b) const {
  return constraint_marker_.contains(a, b);
}

std::size_t Triangulation::finite_triangle_count() const {
  std::size_t n = 0;
  for (const Tri& t : tris_) n += t.is_ghost() ? 0 : 1;
  return n;
}

// ---------------------------------------------------------------------------------------
// Constrained edges
// ---------------------------------------------------------------------------------------

void Triangulation::insert_constraint(Index a, Index b, int marker) {
  if (a >= points_.size() || b >= points_.size() || !is_triangulated(a) || !is_triangulated(b)) {
    throw std::invalid_argument("insert_constraint: endpoint is not a triangulated vertex");
  }
  insert_constraint_impl(a, b, marker, 0);
  debug_check("insert_constraint");
}

void Triangulation::insert_constraint_impl(Index a, Index b, int marker, int depth) {
  if (a == b) return;
  if (depth > 1000000) throw std::logic_error("insert_constraint: runaway recursion");
  TriId t = kNoTri;
  int i = -1;
  if (find_edge(a, b, t, i)) {
    set_constrained(t, i, true);
    constraint_marker_.set(a, b, marker);
    return;
  }
  const Point2& pa = points_[a];
  const Point2& pb = points_[b];
  // Find the triangle around a whose wedge contains the direction a -> b; stop at a
  // vertex lying exactly on the segment (split the constraint there).
  std::vector<TriId> fan;
  triangles_around(a, fan);
  TriId start = kNoTri;
  int start_edge = -1;
  for (TriId f : fan) {
    const Tri& tr = tris_[f];
    if (tr.is_ghost()) continue;
    const int ia = tr.index_of(a);
    const Index u = tr.v[next3(ia)], w = tr.v[prev3(ia)];
    for (Index x : {u, w}) {
      if (kernel::in_segment_interior(pa, pb, points_[x])) {
        insert_constraint_impl(a, x, marker, depth + 1);
        insert_constraint_impl(x, b, marker, depth + 1);
        return;
      }
    }
    if (orient2d(pa, pb, points_[u]) == Sign::Negative && orient2d(pa, pb, points_[w]) == Sign::Positive) {
      start = f;
      start_edge = ia;
      break;
    }
  }
  if (start == kNoTri) throw std::logic_error("insert_constraint: no triangle around a faces b");
  // Walk along ab collecting crossed edges (right endpoint, left endpoint).
  std::deque<std::pair<Index, Index>> crossed;
  TriId cur = start;
  int edge = start_edge;
  for (;;) {
    const Tri& tr = tris_[cur];
    if (tr.is_constrained(edge)) {
      throw std::invalid_argument("insert_constraint: segment crosses a constrained edge");
    }
    crossed.emplace_back(edge_from(tr, edge), edge_to(tr, edge));
    const TriId nxt = tr.n[edge];
    const int j = neighbor_index(cur, edge);
    const Index q = tris_[nxt].v[j];
    if (q == b) break;
    if (q == kGhost) throw std::logic_error("insert_constraint: walked out of the hull");
    const Sign s = orient2d(pa, pb, points_[q]);
    if (s == Sign::Zero) {
      // A vertex exactly on the segment: constrain up to it, then on from it.
      insert_constraint_impl(a, q, marker, depth + 1);
      insert_constraint_impl(q, b, marker, depth + 1);
      return;
    }
    // nxt = (q, from, to) with the crossed edge (to, from) seen from nxt: leave through the
    // edge whose endpoints straddle ab.
    const Tri& tn = tris_[nxt];
    const int iq = j;  // corner of q in nxt
    // Edges of nxt other than the crossed one: opposite next3(iq) joins (prev3(iq), iq) and
    // opposite prev3(iq) joins (iq, next3(iq)).
    const Index after_q = tn.v[next3(iq)];  // endpoint following q
    const bool after_q_right = orient2d(pa, pb, points_[after_q]) == Sign::Negative;
    // If q is left of ab, the segment leaves through the edge joining q and the right endpoint.
    if (s == Sign::Positive) {
      edge = after_q_right ? prev3(iq) : next3(iq);
    } else {
      edge = after_q_right ? next3(iq) : prev3(iq);
    }
    cur = nxt;
  }
  // Sloan's edge recovery: flip crossed edges whose quadrilateral is strictly convex until
  // none crosses ab; remember the new edges for the Delaunay restoration.
  std::vector<std::pair<Index, Index>> created;
  std::size_t stall = 0;
  touched_.clear();
  while (!crossed.empty()) {
    auto [x, y] = crossed.front();
    crossed.pop_front();
    TriId e_t = kNoTri;
    int e_i = -1;
    if (!find_edge(x, y, e_t, e_i)) throw std::logic_error("insert_constraint: crossed edge vanished");
    const Index p = tris_[e_t].v[e_i];
    const TriId e_u = tris_[e_t].n[e_i];
    const Index q = tris_[e_u].v[neighbor_index(e_t, e_i)];
    const Sign sx = orient2d(points_[p], points_[q], points_[x]);
    const Sign sy = orient2d(points_[p], points_[q], points_[y]);
    if (kernel::to_int(sx) * kernel::to_int(sy) < 0) {
      flip(e_t, e_i);
      stall = 0;
      const Sign sp = orient2d(pa, pb, points_[p]);
      const Sign sq = orient2d(pa, pb, points_[q]);
      if (p != a && p != b && q != a && q != b && kernel::to_int(sp) * kernel::to_int(sq) < 0) {
        crossed.emplace_back(p, q);
      } else {
        created.emplace_back(p, q);
      }
    } else {
      crossed.emplace_back(x, y);
      if (++stall > 2 * crossed.size() + 8) throw std::logic_error("insert_constraint: edge recovery stalled");
    }
  }
  if (!find_edge(a, b, t, i)) throw std::logic_error("insert_constraint: edge not recovered");
  set_constrained(t, i, true);
  constraint_marker_.set(a, b, marker);
  // Every edge of a triangle rewritten by the recovery may have lost the Delaunay
  // property (the new edges and the rim of the region of crossed triangles alike).
  for (TriId r : touched_) {
    for (int k = 0; k < 3; ++k) created.emplace_back(edge_from(tris_[r], k), edge_to(tris_[r], k));
  }
  // Restore the constrained Delaunay property with Lawson flips seeded by the new edges.
  while (!created.empty()) {
    auto [x, y] = created.back();
    created.pop_back();
    TriId e_t = kNoTri;
    int e_i = -1;
    if (!find_edge(x, y, e_t, e_i)) continue;  // flipped away meanwhile
    if (tris_[e_t].is_constrained(e_i)) continue;
    const TriId e_u = tris_[e_t].n[e_i];
    const Index q = tris_[e_u].v[neighbor_index(e_t, e_i)];
    if (!in_conflict(e_t, q) && !in_conflict(e_u, tris_[e_t].v[e_i])) continue;
    const Index p = tris_[e_t].v[e_i];
    flip(e_t, e_i);
    created.emplace_back(p, x);
    created.emplace_back(x, q);
    created.emplace_back(q, y);
    created.emplace_back(y, p);
  }
}

// ---------------------------------------------------------------------------------------
// Domain
// ---------------------------------------------------------------------------------------

void Triangulation::mark_domain(const std::vector<Point2>& holes, bool keep_hull) {
  std::vector<TriId> stack;
  for (TriId t = 0; t < tris_.size(); ++t) {
    Tri& tr = tris_[t];
    tr.outside = tr.is_ghost() ? 1 : 0;
    if (!keep_hull && tr.is_ghost()) {
      const int g = tr.index_of(kGhost);
      if (!tr.is_constrained(g)) stack.push_back(tr.n[g]);
    }
  }
  for (const Point2& h : holes) {
    if (!std::isfinite(h.x) || !std::isfinite(h.y)) continue;
    const Location loc = locate(h);
    if (loc.kind == Location::Kind::InTriangle || loc.kind == Location::Kind::OnEdge ||
        loc.kind == Location::Kind::OnVertex) {
      stack.push_back(loc.tri);
    }
  }
  while (!stack.empty()) {
    const TriId t = stack.back();
    stack.pop_back();
    Tri& tr = tris_[t];
    if (tr.outside) continue;
    tr.outside = 1;
    for (int i = 0; i < 3; ++i) {
      if (!tr.is_constrained(i) && !tris_[tr.n[i]].outside) stack.push_back(tr.n[i]);
    }
  }
}

// ---------------------------------------------------------------------------------------
// Output and checks
// ---------------------------------------------------------------------------------------

TriMesh Triangulation::to_mesh(bool whole_hull) const {
  TriMesh m;
  m.points = points_;
  mesh_cells(m, whole_hull);
  return m;
}

TriMesh Triangulation::release_to_mesh(bool whole_hull) {
  TriMesh m;
  mesh_cells(m, whole_hull);
  m.points = std::move(points_);
  *this = Triangulation();
  return m;
}

void Triangulation::mesh_cells(TriMesh& m, bool whole_hull) const {
  m.first_index = 1;
  const auto written = [whole_hull](const Tri& t) { return !t.is_ghost() && (whole_hull || !t.outside); };
  // Sized exactly: grown by doubling, the array would pass through twice its size.
  m.triangles.reserve(static_cast<std::size_t>(std::count_if(tris_.begin(), tris_.end(), written)));
  for (const Tri& t : tris_) {
    if (!written(t)) continue;
    TriMesh::Triangle out;
    out.v[0] = t.v[0];
    out.v[1] = t.v[1];
    out.v[2] = t.v[2];
    m.triangles.push_back(out);
  }
  std::vector<std::pair<std::uint64_t, int>> edges;
  edges.reserve(constraint_marker_.size());
  constraint_marker_.for_each([&](Index a, Index b, int marker) { edges.emplace_back(EdgeMap<int>::key(a, b), marker); });
  std::sort(edges.begin(), edges.end());  // the map's order is its history's: sorted by edge
  m.has_segment_markers = true;
  m.segments.reserve(edges.size());
  for (const auto& [key, marker] : edges) {
    const Index a = EdgeMap<int>::key_from(key), b = EdgeMap<int>::key_to(key);
    if (!whole_hull) {
      // A subsegment with the domain on neither side (inside a hole, between two removed
      // regions) bounds nothing that is written: it is not an output segment (README
      // "Domains"; the verifier asks no chain of such a segment either).
      TriId left = kNoTri, right = kNoTri;
      if (triangles_beside(a, b, left, right)) {
        const auto in_domain = [&](TriId t) { return t != kNoTri && !tris_[t].is_ghost() && !tris_[t].outside; };
        if (!in_domain(left) && !in_domain(right)) continue;
      }
    }
    m.segments.push_back({a, b, marker});
  }
}

std::vector<std::string> Triangulation::check_consistency() const {
  std::vector<std::string> problems;
  auto fail = [&](const std::string& s) {
    if (problems.size() < 20) problems.push_back(s);
  };
  for (TriId t = 0; t < tris_.size(); ++t) {
    const Tri& tr = tris_[t];
    int ghosts = 0;
    for (int i = 0; i < 3; ++i) {
      ghosts += tr.v[i] == kGhost;
      if (tr.v[i] != kGhost && tr.v[i] >= points_.size()) fail("triangle " + std::to_string(t) + ": bad vertex");
      const TriId u = tr.n[i];
      if (u >= tris_.size()) {
        fail("triangle " + std::to_string(t) + ": missing neighbour");
        continue;
      }
      const Tri& tu = tris_[u];
      int back = -1;
      for (int j = 0; j < 3; ++j) {
        if (tu.n[j] == t && edge_from(tu, j) == edge_to(tr, i) && edge_to(tu, j) == edge_from(tr, i)) back = j;
      }
      if (back < 0) {
        fail("triangle " + std::to_string(t) + " edge " + std::to_string(i) + ": adjacency not symmetric");
        continue;
      }
      if (tr.is_constrained(i) != tu.is_constrained(back)) {
        fail("triangle " + std::to_string(t) + ": constrained flag differs across edge");
      }
      if (tr.is_constrained(i) && !is_constrained_edge(edge_from(tr, i), edge_to(tr, i))) {
        fail("triangle " + std::to_string(t) + ": constrained edge not recorded");
      }
      // (Constrained) Delaunay: an unconstrained edge is locally Delaunay from both sides.
      if (!tr.is_constrained(i) && in_conflict(t, tu.v[back])) {
        fail("edge " + std::to_string(edge_from(tr, i)) + "-" + std::to_string(edge_to(tr, i)) +
             " is not locally Delaunay");
      }
    }
    if (ghosts > 1) fail("triangle " + std::to_string(t) + ": more than one ghost vertex");
    if (ghosts == 0 &&
        orient2d(points_[tr.v[0]], points_[tr.v[1]], points_[tr.v[2]]) != Sign::Positive) {
      fail("triangle " + std::to_string(t) + " is not counter-clockwise");
    }
  }
  for (Index v = 0; v < vtri_.size(); ++v) {
    if (vtri_[v] == kNoTri) continue;
    if (vtri_[v] >= tris_.size() || tris_[vtri_[v]].index_of(v) < 0) {
      fail("vertex " + std::to_string(v) + ": its triangle does not contain it");
    }
  }
  constraint_marker_.for_each([&](Index a, Index b, int) {
    TriId t = kNoTri;
    int i = -1;
    if (!find_edge(a, b, t, i) && !find_edge(b, a, t, i)) {
      fail("constraint " + std::to_string(a) + "-" + std::to_string(b) + " is not an edge");
    } else if (!tris_[t].is_constrained(i)) {
      fail("constraint " + std::to_string(a) + "-" + std::to_string(b) + " is not flagged");
    }
  });
  return problems;
}

void Triangulation::debug_check([[maybe_unused]] const char* where) const {
#ifdef DRLAB_CHECK_CONSISTENCY
  const auto problems = check_consistency();
  if (!problems.empty()) {
    throw std::logic_error(std::string("triangulation inconsistent after ") + where + ": " + problems.front());
  }
#endif
}

}  // namespace drlab::mesh
