#include "verify/mesh/mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace drlab::verify {

namespace {

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

MeshTopology::MeshTopology(const TriMesh& mesh)
    : num_vertices_(mesh.points.size()), num_triangles_(mesh.triangles.size()), tri_(mesh.triangles) {
  const std::size_t n = num_vertices_;
  vertex_finite_.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    vertex_finite_[v] = std::isfinite(mesh.points[v].x) && std::isfinite(mesh.points[v].y);
  }
  triangle_valid_.assign(num_triangles_, 0);
  used_.assign(n, 0);
  for (std::size_t t = 0; t < num_triangles_; ++t) {
    const auto& tr = tri_[t];
    bool ok = true;
    for (Index v : tr.v) ok = ok && v < n && vertex_finite_[v];
    ok = ok && tr.v[0] != tr.v[1] && tr.v[1] != tr.v[2] && tr.v[0] != tr.v[2];
    triangle_valid_[t] = ok;
    if (ok) {
      for (Index v : tr.v) used_[v] = 1;
    }
  }

  // Edges by sorting (key, half-edge) pairs: O(n log n), deterministic, and groups of
  // equal keys show at once how many triangles use an edge and in which directions.
  // The pairs are distinct (h is), so the sorted order is unique: it is made by a counting
  // sort on the key's high half (the smaller vertex) and then a sort of each vertex's few
  // pairs, the same order as one std::sort of them all, in linear time.
  std::vector<std::pair<std::uint64_t, Index>> hs;
  {
    std::vector<std::size_t> start(n + 1, 0);
    std::size_t total = 0;
    for (std::size_t t = 0; t < num_triangles_; ++t) {
      if (!triangle_valid_[t]) continue;
      for (Index k = 0; k < 3; ++k) {
        const Index h = static_cast<Index>(3 * t + k);
        ++start[std::min(origin(h), dest(h)) + 1];
        ++total;
      }
    }
    for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
    hs.resize(total);
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < num_triangles_; ++t) {
      if (!triangle_valid_[t]) continue;
      for (Index k = 0; k < 3; ++k) {
        const Index h = static_cast<Index>(3 * t + k);
        hs[fill[std::min(origin(h), dest(h))]++] = {edge_key(origin(h), dest(h)), h};
      }
    }
    for (std::size_t v = 0; v < n; ++v) {
      std::sort(hs.begin() + static_cast<std::ptrdiff_t>(start[v]),
                hs.begin() + static_cast<std::ptrdiff_t>(start[v + 1]));
    }
  }
  edges_.reserve(hs.size() / 2 + 1);
  edge_keys_.reserve(hs.size() / 2 + 1);
  twin_.assign(3 * num_triangles_, kNoIndex);
  for (std::size_t i = 0; i < hs.size();) {
    std::size_t j = i;
    while (j < hs.size() && hs[j].first == hs[i].first) ++j;
    Edge e;
    e.u = static_cast<Index>(hs[i].first >> 32);
    e.v = static_cast<Index>(hs[i].first & 0xffffffffu);
    e.uses = static_cast<std::uint32_t>(j - i);
    std::uint32_t n_uv = 0, n_vu = 0;
    for (std::size_t k = i; k < j; ++k) {
      const Index h = hs[k].second;
      if (origin(h) == e.u) {
        if (e.h_uv == kNoIndex) e.h_uv = h;
        ++n_uv;
      } else {
        if (e.h_vu == kNoIndex) e.h_vu = h;
        ++n_vu;
      }
    }
    if (e.uses == 1) {
      e.kind = EdgeKind::Boundary;
    } else if (e.uses == 2 && n_uv == 1 && n_vu == 1) {
      e.kind = EdgeKind::Interior;
      twin_[e.h_uv] = e.h_vu;
      twin_[e.h_vu] = e.h_uv;
    } else if (e.uses == 2) {
      e.kind = EdgeKind::SameDirection;
    } else {
      e.kind = EdgeKind::NonManifold;
    }
    edges_.push_back(e);
    edge_keys_.push_back(hs[i].first);
    i = j;
  }

  // Outgoing half-edges and neighbours per vertex, as compressed rows.
  out_start_.assign(n + 1, 0);
  for (const auto& [key, h] : hs) ++out_start_[origin(h) + 1];
  for (std::size_t v = 0; v < n; ++v) out_start_[v + 1] += out_start_[v];
  out_.resize(hs.size());
  {
    std::vector<Index> fill(out_start_.begin(), out_start_.end() - 1);
    for (const auto& [key, h] : hs) out_[fill[origin(h)]++] = h;
  }
  adj_start_.assign(n + 1, 0);
  for (const Edge& e : edges_) {
    ++adj_start_[e.u + 1];
    ++adj_start_[e.v + 1];
  }
  for (std::size_t v = 0; v < n; ++v) adj_start_[v + 1] += adj_start_[v];
  adj_.resize(2 * edges_.size());
  {
    std::vector<Index> fill(adj_start_.begin(), adj_start_.end() - 1);
    for (const Edge& e : edges_) {
      adj_[fill[e.u]++] = e.v;
      adj_[fill[e.v]++] = e.u;
    }
  }
}

Index MeshTopology::find_edge(Index a, Index b) const {
  const std::uint64_t key = edge_key(a, b);
  const auto it = std::lower_bound(edge_keys_.begin(), edge_keys_.end(), key);
  if (it == edge_keys_.end() || *it != key) return kNoIndex;
  return static_cast<Index>(it - edge_keys_.begin());
}

}  // namespace drlab::verify
