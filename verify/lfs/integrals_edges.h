// ∫_E lfs_T⁻¹ ds: the integral of 1/lfs_T along every edge of a triangulation T, Chapter VII's
// measure (lfs_T of verify/lfs/lfs_t.h, the local feature size of T itself, eq. (10)). Theorem
// 7.2.2 bounds it per half-edge and Theorem 7.3.2 from below on the spiral mesh; this is the
// total over E as a certified interval, for `drlab lfs --mesh PREFIX --integrals`.
//
// Each edge is integrated by verify/theorems/theorems_ch7.h's integrate_inverse_lfs_t (exact lfs_T at
// rational knots along the edge, 1-Lipschitz bounds between them) until its own interval
// meets the relative gap, so the sum meets it too.
#pragma once

#include <cstddef>

#include "engine/core/pslg.h"
#include "verify/lfs/integrals.h"

namespace drlab::verify {

struct EdgeLfsTIntegrals {
  CertifiedIntegral total;         // the sum over the edges; cells = pieces over all edges
  std::size_t edges = 0;           // edges of T (each once)
  std::size_t edges_unfinished = 0;  // not integrated before a budget: [0, +inf) each
  // The edge with the largest upper bound (vertex indices as in the mesh, 0-based).
  Index widest_p = kNoIndex, widest_q = kNoIndex;
  double widest_lower = 0, widest_upper = 0;
};

// Corner indices of `mesh` must be in range. options.gap per edge; options.deadline ends it
// (status time-budget, the edges left counted in edges_unfinished); options.max_pieces caps
// the pieces over all edges (status cell-budget).
EdgeLfsTIntegrals integrate_edges_lfs_t_inverse(const TriMesh& mesh, const IntegralOptions& options);

}  // namespace drlab::verify
