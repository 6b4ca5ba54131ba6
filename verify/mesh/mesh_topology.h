// Combinatorics of a TriMesh as the verifier sees it: half-edges, edges, vertex fans.
// Nothing here trusts the mesh: out-of-range or repeated corner indices and non-finite
// coordinates are recorded, such triangles are left out of every later structure, and an
// edge used by more than two triangles (or twice in the same direction) has no twins, so
// the fan walks below can never loop or run off.
//
// Half-edge h = 3 t + k runs from corner k of triangle t to corner k + 1; a
// counter-clockwise triangle has its interior on the left of its three half-edges.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::verify {

class MeshTopology {
 public:
  explicit MeshTopology(const TriMesh& mesh);

  enum class EdgeKind : std::uint8_t {
    Interior,         // two triangles, opposite directions: twins
    Boundary,         // one triangle
    SameDirection,    // two triangles using it in the same direction (a fold or overlap)
    NonManifold,      // three or more triangles
  };
  struct Edge {
    Index u = kNoIndex, v = kNoIndex;  // u < v
    Index h_uv = kNoIndex;             // a half-edge u -> v, if any
    Index h_vu = kNoIndex;             // a half-edge v -> u, if any
    std::uint32_t uses = 0;            // triangles using the edge
    EdgeKind kind = EdgeKind::Boundary;
  };

  [[nodiscard]] std::size_t num_vertices() const { return num_vertices_; }
  [[nodiscard]] std::size_t num_triangles() const { return num_triangles_; }
  [[nodiscard]] bool vertex_finite(Index v) const { return vertex_finite_[v] != 0; }
  // Indices in range, three distinct corners, finite coordinates.
  [[nodiscard]] bool triangle_valid(Index t) const { return triangle_valid_[t] != 0; }
  [[nodiscard]] bool vertex_used(Index v) const { return used_[v] != 0; }

  [[nodiscard]] Index origin(Index h) const { return tri_[h / 3].v[h % 3]; }
  [[nodiscard]] Index dest(Index h) const { return tri_[h / 3].v[(h % 3 + 1) % 3]; }
  [[nodiscard]] static Index triangle_of(Index h) { return h / 3; }
  [[nodiscard]] static Index next(Index h) { return h - h % 3 + (h % 3 + 1) % 3; }
  [[nodiscard]] static Index prev(Index h) { return h - h % 3 + (h % 3 + 2) % 3; }
  // The neighbour's half-edge dest -> origin, or kNoIndex (boundary or broken edge).
  [[nodiscard]] Index twin(Index h) const { return twin_[h]; }
  // Outgoing half-edges of v rotated about v: ccw(h) is the next one counter-clockwise
  // (through the triangle of h), cw(h) the previous; kNoIndex at a boundary.
  [[nodiscard]] Index ccw(Index h) const { return twin_[prev(h)]; }
  [[nodiscard]] Index cw(Index h) const {
    const Index t = twin_[h];
    return t == kNoIndex ? kNoIndex : next(t);
  }

  [[nodiscard]] const std::vector<Edge>& edges() const { return edges_; }
  // Index into edges() of the edge {a, b}, or kNoIndex.
  [[nodiscard]] Index find_edge(Index a, Index b) const;

  // Outgoing half-edges of v (from valid triangles).
  [[nodiscard]] const Index* out_begin(Index v) const { return out_.data() + out_start_[v]; }
  [[nodiscard]] const Index* out_end(Index v) const { return out_.data() + out_start_[v + 1]; }
  // Neighbours of v along edges of valid triangles, each once.
  [[nodiscard]] const Index* adj_begin(Index v) const { return adj_.data() + adj_start_[v]; }
  [[nodiscard]] const Index* adj_end(Index v) const { return adj_.data() + adj_start_[v + 1]; }

 private:
  std::size_t num_vertices_ = 0, num_triangles_ = 0;
  const std::vector<TriMesh::Triangle>& tri_;
  std::vector<std::uint8_t> vertex_finite_, triangle_valid_, used_;
  std::vector<Index> twin_;
  std::vector<Edge> edges_;
  std::vector<std::uint64_t> edge_keys_;  // parallel to edges_, sorted, for find_edge
  std::vector<Index> out_start_, out_;
  std::vector<Index> adj_start_, adj_;
};

}  // namespace drlab::verify
