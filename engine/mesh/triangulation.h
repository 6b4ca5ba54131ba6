// An index-based (constrained) Delaunay triangulation with exact predicates.
//
// Representation. Triangles hold three vertex ids in counter-clockwise order and, for
// each corner i, the neighbour across the edge opposite that corner (edge i joins
// v[i+1] and v[i+2]). The convex hull is closed off with "ghost" triangles that share one
// symbolic vertex at infinity (kGhost), as in CGAL's TDS: every vertex then has a closed
// fan of triangles, hull walks need no special cases, and a point outside the hull is
// simply inside a ghost triangle. Combinatorics never look at coordinates; every
// geometric decision is a call into engine/kernel/predicates.h (geogram's CDT_2d takes
// the same stance).
//
// Insertion is Lawson's: split the triangle (or the two triangles of the edge) containing
// the point, then flip edges that fail the (constrained) Delaunay test, never across a
// constrained edge. Lawson flipping converges to the constrained Delaunay triangulation
// for any set of constraints, which Bowyer–Watson cavities do not guarantee when a
// constrained edge hides part of the conflict region (the cavity need not be star-shaped).
// Triangles are never deleted: a split adds two, a flip reuses two, so TriIds are stable
// and no free list is needed. Hole and exterior removal only set a per-triangle flag.
//
// Segments are inserted as constrained edges by flipping away crossed edges (Sloan's
// method) and then restoring the constrained Delaunay property by Lawson flips.
//
// Degeneracies: points are buffered until three of them are not collinear (a set of
// collinear points has no triangles), duplicates are rejected (the existing vertex is
// returned), and cocircular quadruples are resolved by the strict incircle test (no
// flip on a tie), so a 200×200 grid triangulates without cycling.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/pslg.h"
#include "engine/mesh/edge_map.h"

namespace drlab::mesh {

using TriId = std::uint32_t;
inline constexpr TriId kNoTri = static_cast<TriId>(-1);
// The vertex at infinity shared by all ghost triangles.
inline constexpr Index kGhost = static_cast<Index>(-2);

inline constexpr int next3(int i) { return i == 2 ? 0 : i + 1; }
inline constexpr int prev3(int i) { return i == 0 ? 2 : i - 1; }

struct Tri {
  Index v[3];
  TriId n[3];
  std::uint8_t constrained = 0;  // bit i: edge opposite v[i] is a constrained edge
  std::uint8_t outside = 0;      // 1: not part of the domain (exterior or a hole)
  // How often the slot has been written as a new triangle (created, split, flipped: each time
  // it is reported in last_touched()), modulo 2^16. A reference to a triangle kept elsewhere
  // with its version (the refiner's queue of bad triangles) is stale once they differ. It
  // fills what was padding: the record stays 28 bytes.
  std::uint16_t version = 0;
  [[nodiscard]] bool is_ghost() const { return v[0] == kGhost || v[1] == kGhost || v[2] == kGhost; }
  [[nodiscard]] int index_of(Index vert) const {
    return v[0] == vert ? 0 : (v[1] == vert ? 1 : (v[2] == vert ? 2 : -1));
  }
  [[nodiscard]] bool is_constrained(int i) const { return (constrained >> i) & 1U; }
};

// Where a point lies relative to the triangulation.
struct Location {
  enum class Kind { Empty, InTriangle, OnEdge, OnVertex, Outside } kind = Kind::Empty;
  TriId tri = kNoTri;  // containing triangle (a ghost triangle when Outside)
  int index = -1;      // OnEdge: the edge index in tri; OnVertex: the corner index
};

struct InsertResult {
  Index vertex = kNoIndex;  // the new vertex, or the existing one at the same position
  bool inserted = false;    // false: a vertex already has these coordinates
};

class Triangulation {
 public:
  Triangulation() = default;

  // --- vertices ------------------------------------------------------------------------
  // Adds a vertex without triangulating it yet (ids follow the order of add_vertex).
  Index add_vertex(const Point2& p);
  // Triangulates a previously added vertex. Returns the existing vertex when one with the
  // same coordinates is already triangulated (the new id then stays isolated).
  InsertResult insert_vertex(Index v, TriId hint = kNoTri);
  // add_vertex + insert_vertex.
  InsertResult insert(const Point2& p, TriId hint = kNoTri);
  // Splits the existing edge ab at p, combinatorially, even when p's rounded coordinates
  // are not exactly on the line ab (a segment midpoint rarely is): the edge is replaced by
  // a-p and p-b (constrained if ab was) and the result is re-legalised. Triangle splits
  // subsegments the same way. When rounding puts p beyond a flat neighbour of ab or inside
  // a hull edge, the star of p is repaired by flips decided by exact orientations (a
  // clockwise triangle around p has its far edge flipped; a hull reflex at p has its ghost
  // edge flipped, leaving a flat triangle outside the domain), so p is used as it is, never
  // moved. Fails (returns inserted = false, vertex kNoIndex, the triangulation unchanged)
  // only when ab is not an edge, p is an endpoint, or the repair would have to cross a
  // constrained edge (p's coordinates put it on the other side of another segment): the
  // caller's precision floor. When p has the coordinates of an existing vertex (other than a
  // and b) it also fails, returning that vertex (inserted = false, vertex = the existing one).
  InsertResult split_edge(Index a, Index b, const Point2& p);
  // Adds and triangulates many points in a spatially sorted order (Hilbert/BRIO, CGAL's
  // spatial_sort), keeping ids in input order. Returns, for each input point, its vertex
  // (the earlier vertex for a duplicate).
  std::vector<Index> insert_points(const std::vector<Point2>& points);
  // Room for this many vertices (and their triangles, about two each) before any array grows.
  void reserve(std::size_t vertices);

  // --- constraints ---------------------------------------------------------------------
  // Makes the segment between two triangulated vertices a constrained edge (split at any
  // vertex lying exactly on it). Throws std::invalid_argument when it would cross an
  // existing constrained edge. `marker` is kept for output.
  void insert_constraint(Index a, Index b, int marker = 0);
  // Room for about n constrained edges (and splits of an eighth of them) in the marker map,
  // which otherwise grows by half, rehashing, while a PSLG's segments are inserted.
  void reserve_constraints(std::size_t n) { constraint_marker_.reserve(n + n / 8 + 16); }
  [[nodiscard]] bool is_constrained_edge(Index a, Index b) const;
  [[nodiscard]] std::size_t constraint_count() const { return constraint_marker_.size(); }

  // --- domain ---------------------------------------------------------------------------
  // Triangle's semantics: flood-fill from each hole seed, and (unless keep_hull) from the
  // hull, without crossing constrained edges; reached triangles are marked outside.
  void mark_domain(const std::vector<Point2>& holes, bool keep_hull);

  // --- queries --------------------------------------------------------------------------
  [[nodiscard]] Location locate(const Point2& p, TriId hint = kNoTri) const;
  // A triangle having edge (a, b) in this direction (a then b counter-clockwise), with i
  // the index of the edge in it; false when ab is not an edge.
  bool find_edge(Index a, Index b, TriId& tri, int& i) const;
  // All triangles (ghosts included) around a triangulated vertex, counter-clockwise.
  void triangles_around(Index v, std::vector<TriId>& out) const;
  // The two triangles beside edge ab (either may be a ghost); false when not an edge.
  bool triangles_beside(Index a, Index b, TriId& left, TriId& right) const;

  [[nodiscard]] const Point2& point(Index v) const { return points_[v]; }
  [[nodiscard]] const std::vector<Point2>& points() const { return points_; }
  [[nodiscard]] std::size_t vertex_count() const { return points_.size(); }
  [[nodiscard]] const Tri& tri(TriId t) const { return tris_[t]; }
  [[nodiscard]] std::size_t tri_slots() const { return tris_.size(); }
  [[nodiscard]] std::size_t tri_capacity() const { return tris_.capacity(); }
  [[nodiscard]] bool is_triangulated(Index v) const { return v < vtri_.size() && vtri_[v] != kNoTri; }
  [[nodiscard]] TriId vertex_triangle(Index v) const { return vtri_[v]; }
  [[nodiscard]] std::size_t finite_triangle_count() const;
  // Is there any triangle yet (false while all points are collinear)?
  [[nodiscard]] bool has_triangles() const { return !tris_.empty(); }

  // Triangles whose slot was created or rewritten by the last insert_vertex call.
  [[nodiscard]] const std::vector<TriId>& last_touched() const { return touched_; }

  // --- output and checks ----------------------------------------------------------------
  // Vertices (all of them, in id order), the finite triangles (inside the domain only,
  // unless whole_hull), and the constrained edges with their markers as segments.
  [[nodiscard]] TriMesh to_mesh(bool whole_hull = false) const;
  // The same mesh, with this triangulation's points moved into it rather than copied and every
  // other array freed: the triangulation is empty afterwards. For a run's output, built while
  // the triangulation is the largest thing alive (the points of the 200,000-vertex coastline's
  // mesh are 6 MB).
  [[nodiscard]] TriMesh release_to_mesh(bool whole_hull = false);

  // Consistency self-check: adjacency symmetry, counter-clockwise finite triangles,
  // vertex-to-triangle links, constrained flags on both sides and every recorded
  // constraint present, and the constrained Delaunay property on every edge. Returns a
  // list of problems (empty when consistent). O(n); tests call it after every operation
  // in debug builds (DRLAB_CHECK_CONSISTENCY).
  [[nodiscard]] std::vector<std::string> check_consistency() const;

  // The corner of t's neighbour across edge i that is not on that edge (kGhost beyond the hull).
  [[nodiscard]] Index apex_across(TriId t, int i) const { return tris_[tris_[t].n[i]].v[neighbor_index(t, i)]; }

  // Conflict test used by Lawson flips: is q strictly inside the circumcircle of t (for a
  // ghost triangle: strictly on the outer side of its hull edge)?
  [[nodiscard]] bool in_conflict(TriId t, Index q) const;
  // The same for a point that is not (yet) a vertex.
  [[nodiscard]] bool in_conflict(TriId t, const Point2& q) const;

 private:
  TriId new_tri(Index a, Index b, Index c);
  // Slot t is written as a new triangle: reported in last_touched(), its version bumped.
  void touch(TriId t) {
    journal(t);
    ++tris_[t].version;
    touched_.push_back(t);
  }
  void set_neighbors(TriId t, int i, TriId u, int j) {
    journal(t);
    journal(u);
    tris_[t].n[i] = u;
    tris_[u].n[j] = t;
  }
  // The undo journal of split_edge's repair (see there): while it is open, every write to a
  // triangle or a vertex's incident triangle that existed when it opened first records the old
  // value, so that a repair that fails is undone in the time it took, not by copying the
  // whole triangulation (which made each such split O(n): 64 % of a fan run at the precision
  // floor, where rounded split points off their segment's line are the rule). Every writer
  // below calls these before it writes; closed, each is one untaken branch.
  void journal(TriId t) {
    if (journal_open_ && t < journal_tris_) tri_journal_.emplace_back(t, tris_[t]);
  }
  void journal_vtri(Index v) {
    if (journal_open_ && v < journal_points_) vtri_journal_.emplace_back(v, vtri_[v]);
  }
  void open_journal();
  void undo_journal();  // restores the state open_journal() saw, and closes the journal
  void close_journal();
  [[nodiscard]] int neighbor_index(TriId t, int i) const;  // index in n[i] of the edge shared with t
  void build_first_triangle(Index a, Index b, Index c);
  // Sets triangle x's corners, neighbours and constrained flags (edge i opposite v[i]).
  void rewrite(TriId x, Index v0, Index v1, Index v2, TriId m0, TriId m1, TriId m2, bool k0, bool k1, bool k2);
  void insert_in_triangle(TriId t, Index p);
  void insert_on_edge(TriId t, int i, Index p);
  void flip(TriId t, int i);
  [[nodiscard]] bool flippable(TriId t, int i) const;  // see flip()
  void legalize(Index p);
  bool repair_flat();  // see split_edge
  void legalize_edges(std::vector<std::pair<Index, Index>>& edges);
  void link_vertices(TriId t);
  [[nodiscard]] int neighbor_index_raw(TriId x, Index from, Index to) const;
  void insert_constraint_impl(Index a, Index b, int marker, int depth);
  void set_constrained(TriId t, int i, bool on);
  void debug_check(const char* where) const;
  void mesh_cells(TriMesh& m, bool whole_hull) const;  // to_mesh's triangles and segments

  std::vector<Point2> points_;
  std::vector<TriId> vtri_;          // one triangle incident to each vertex, kNoTri if none
  std::vector<Tri> tris_;
  std::vector<Index> pending_;       // collinear prefix waiting for a first triangle
  std::vector<std::pair<TriId, int>> flip_stack_;
  std::vector<TriId> touched_;
  EdgeMap<int> constraint_marker_;   // constrained edges -> marker (flat: edge_map.h)
  TriId last_ = kNoTri;              // hint: a triangle near the last insertion
  bool journal_open_ = false;        // the undo journal (journal(), above)
  std::size_t journal_tris_ = 0, journal_points_ = 0;  // the sizes when it opened
  std::vector<std::pair<TriId, Tri>> tri_journal_;
  std::vector<std::pair<Index, TriId>> vtri_journal_;
  mutable std::uint64_t walk_rng_ = 0x9E3779B97F4A7C15ULL;  // deterministic stochastic walk
};

}  // namespace drlab::mesh
