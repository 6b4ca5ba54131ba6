#include "verify/theorems/ch7_support.h"

namespace drlab::verify {

using namespace chapter7;  // verify/theorems/ch7_support.h

double minimum_angle(const TriMesh& mesh) {
  double lo = kInf;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      lo = std::min(lo, corner_angle(mesh.points[t.v[k]], mesh.points[t.v[(k + 1) % 3]], mesh.points[t.v[(k + 2) % 3]]));
    }
  }
  return lo;
}

// ---- Lemma 7.0.5 ---------------------------------------------------------------------------

// Mitchell's proof walks from e to f through the triangles at the common endpoint: across a
// triangle with angle beta at the vertex the edge length changes by at most
// sin(beta + alpha)/sin(alpha) <= (2 cos alpha)^(beta/alpha), and the betas add up to the
// angle swept. So angle ef is the angle swept through the fan (for a closed fan the shorter
// way round: the geometric angle; for a boundary vertex of a maximal T, also the geometric
// angle). In logs: |ln(|e|/|f|)| <= h_alpha angle ef, h_alpha = ln(2 cos alpha)/alpha.
MitchellMeasure lemma_7_0_5_measure(const TriMesh& mesh, double alpha) {
  MitchellMeasure m;
  const MeshTopology topo(mesh);
  const double h = constants::h_alpha(alpha);
  for (Index v = 0; v < mesh.points.size(); ++v) {
    if (!topo.vertex_used(v)) continue;
    for (const Fan& fan : fans_of(topo, v)) {
      const std::size_t k = fan.spokes.size();
      std::vector<double> log_len(k), sweep(k, 0.0);
      for (std::size_t i = 0; i < k; ++i) {
        log_len[i] = 0.5 * std::log(rounded::squared_distance(mesh.points[v], mesh.points[fan.spokes[i]]));
        if (i > 0) sweep[i] = sweep[i - 1] + corner_angle(mesh.points[v], mesh.points[fan.spokes[i - 1]], mesh.points[fan.spokes[i]]);
      }
      const std::size_t distinct = k;  // each spoke once (a closed fan does not repeat its first)
      for (std::size_t i = 0; i < distinct; ++i) {
        for (std::size_t j = i + 1; j < distinct; ++j) {
          double angle = sweep[j] - sweep[i];
          if (fan.closed) angle = corner_angle(mesh.points[v], mesh.points[fan.spokes[i]], mesh.points[fan.spokes[j]]);
          const double lr = std::fabs(log_len[i] - log_len[j]);
          const double margin = h * angle - lr;
          ++m.pairs;
          if (margin < -kLogSlack) {
            if (m.fails++ == 0) {
              m.fail_vertex = v;
              m.fail_e = fan.spokes[i];
              m.fail_f = fan.spokes[j];
            }
          } else if (margin <= kLogSlack) {
            ++m.within_rounding;
          }
          const double bound = h * angle;
          const double ratio = bound > 0 ? lr / bound : (lr > 0 ? kInf : 0);
          if (ratio > m.worst_ratio) {
            m.worst_ratio = ratio;
            m.vertex = v;
            const bool i_longer = log_len[i] >= log_len[j];
            m.e_end = i_longer ? fan.spokes[i] : fan.spokes[j];
            m.f_end = i_longer ? fan.spokes[j] : fan.spokes[i];
            m.angle = angle;
            m.length_ratio = std::exp(lr);
          }
        }
      }
    }
  }
  return m;
}


SpiralBounds spiral_lower_bounds(std::size_t n_int) {
  SpiralBounds b{};
  const double n = static_cast<double>(n_int);
  b.alpha = constants::kPi / n;  // Definition 7.3.1's alpha
  b.h_alpha = constants::h_alpha(b.alpha);
  b.eps_n = std::max(10 * constants::kPi / (n * std::log(2.0)), -2 * std::log2(std::cos(b.alpha)));
  b.scale = std::log(2.0) / b.alpha * std::log(1 / b.alpha);
  b.theorem = (1 - b.eps_n) * b.scale;
  b.proof_23 = (b.h_alpha - 5) * std::log(1 / b.alpha);
  return b;
}

}  // namespace drlab::verify
