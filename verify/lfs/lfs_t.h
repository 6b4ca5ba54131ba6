// lfs_T, the local feature size of a triangulation T = (V, E) (thesis Chapter VII, eq. (10)):
// "lfs_T(z) is the distance from z to the second nearest disjoint neighbor among (V, E)", i.e.
// Definition 2.5.1's lfs with the features taken from T itself -- its vertices and its closed
// edges -- instead of from an input PSLG:
//
//   lfs_T(z)^2 = min over disjoint features f, g of T of max(d_f(z)^2, d_g(z)^2),
//
// the radius of the smallest closed disc about z that meets two disjoint features. In a
// triangulation two features are disjoint exactly when they share no vertex (edges meet only at
// common endpoints), so disjointness is combinatorial.
//
// Exact: z is a rational point (a point of an edge p + t (q - p) with rational t has rational
// but in general not double coordinates: Chapter VII integrates along edges), every d_f(z)^2 is
// a rational, and lfs_T(z)^2 is returned as a Rational, no rounding anywhere. Candidates come
// from a Boost.Geometry R-tree of the features' boxes, queried in square windows about z that
// double until the answer is within the window's half-width (a feature outside the outward-
// rounded window is farther, so it cannot change the answer), exactly as verify/lfs/lfs.h does for
// an input PSLG. lfs_t_brute_force is the quadratic definition, for the tests.
//
// lfs_T is 1-Lipschitz (a min of maxes of distance functions), which is what the integral
// enclosures of verify/theorems/theorems_ch7.cpp rest on.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"
#include "verify/exact.h"
#include "verify/lfs/outward.h"

namespace drlab::verify {

struct RationalPoint {
  Rational x, y;
};

// A feature of T: vertex i (edge == false) or edge i of LfsT::edges() (edge == true).
struct TFeature {
  bool edge = false;
  Index index = kNoIndex;
  friend bool operator==(const TFeature&, const TFeature&) = default;
};

struct LfsTValue {
  bool has_lfs = false;  // false when T has no two disjoint features
  Rational lfs2;         // lfs_T(z)^2
  TFeature pair[2];      // two disjoint features the disc of radius lfs_T(z) meets
  std::size_t features_visited = 0;
};

class LfsT {
 public:
  // Features: every vertex used by a triangle and every edge of a triangle (each once). Corner
  // indices must be in range (the verifier's complex check decides that first). `mesh` is kept
  // by reference.
  explicit LfsT(const TriMesh& mesh);
  ~LfsT();
  LfsT(const LfsT&) = delete;
  LfsT& operator=(const LfsT&) = delete;

  // lfs_T(z)^2, exactly. `start_radius` > 0 is a first guess of lfs_T(z) (a neighbour's value
  // along an integration); it changes the work, never the answer.
  [[nodiscard]] LfsTValue query(const RationalPoint& z, double start_radius = 0) const;
  // The point p + t (q - p) of the segment from vertex p to vertex q.
  [[nodiscard]] RationalPoint on_segment(Index p, Index q, const Rational& t) const;

  void squared_distance(const RationalPoint& z, const TFeature& f, Rational& out) const;
  // A box of doubles that contains z - (ox, oy), and an outward-rounded enclosure of d_f(z)^2
  // for every z in it (query's float filter). The origin (ox, oy), a double point, is where the
  // box is taken relative to: the enclosures' widths are then ulps of the distances about the
  // origin rather than of the coordinates, so near a vertex far from (0, 0) (a run to the
  // precision floor: lfs_T of 1e-10 at coordinates near 5) a box of z - p, p an end of the
  // edge being integrated, stays as narrow relative to lfs_T(z) as at the origin. Zero: z itself.
  struct ZBox {
    outward::Interval x, y;
    double ox = 0, oy = 0;
  };
  [[nodiscard]] outward::Interval squared_distance_enclosure(const ZBox& z, const TFeature& f) const;
  // An outward-rounded enclosure [lo, hi] of lfs_T(z)^2 valid for every z in the box, from the
  // same candidate search as query() but no rational (null when T has no two disjoint
  // features). lo is the least over disjoint pairs of the larger lower end, hi of the larger
  // upper end: min and max are monotone, so the exact value lies between. For the integrals
  // along edges, which need lfs_T at many interior points of a cell only within their widths.
  [[nodiscard]] std::optional<outward::Interval> enclose_squared(const ZBox& z, double start_radius = 0) const;
  [[nodiscard]] bool disjoint(const TFeature& f, const TFeature& g) const;
  [[nodiscard]] const std::vector<std::pair<Index, Index>>& edges() const { return edges_; }
  [[nodiscard]] const std::vector<Index>& vertices() const { return vertices_; }
  [[nodiscard]] std::size_t feature_count() const { return vertices_.size() + edges_.size(); }
  [[nodiscard]] const TriMesh& mesh() const { return mesh_; }

 private:
  // The first search radius about (zx, zy): start_radius when positive, else from the two
  // nearest vertices; never below 2^-40 of the coordinates' size.
  [[nodiscard]] double first_radius(double zx, double zy, double start_radius) const;
  struct Tree;
  const TriMesh& mesh_;
  std::vector<Index> vertices_;                     // used vertices, increasing
  std::vector<std::pair<Index, Index>> edges_;      // (u, v), u < v, sorted
  std::unique_ptr<Tree> tree_;
};

// The definition by brute force over every pair of features (tests: quadratic).
LfsTValue lfs_t_brute_force(const LfsT& index, const RationalPoint& z);

// Rigorous double bounds lo <= sqrt(r) <= hi for a rational r >= 0 (decided exactly on lo^2,
// hi^2 as rationals).
void sqrt_bounds(const Rational& r, double& lo, double& hi);

// A rigorous enclosure lo <= I <= hi of I = int over z from p + t0 (q - p) to p + t1 (q - p)
// of dz / lfs_T(z). With L = |p - q| and mu(t) = lfs_T(p + t (q - p)) / L (mu^2 an exact
// rational), I = int_{t0}^{t1} dt / mu(t), and mu is 1-Lipschitz in t. On a cell [a, b] of
// width h with mu(a) in [A-, A+], mu(b) in [B-, B+] (exact bounds of the square roots),
// (A- + B- - h)/2 <= mu <= (A+ + B+ + h)/2, which bounds the cell's integral; sums are
// rounded outward. Cells with the widest enclosures are bisected (dyadic t, so every point is
// exact) until `stop(lo, hi)` or `max_cells`.
struct EdgeIntegral {
  double lo = 0, hi = 0;  // hi = +inf while some cell has no positive lower bound on mu
  std::size_t cells = 0, queries = 0;
};
// lfs_T at the points that integrations along many edges meet again: the vertices (t = 0 or
// t = 1 of every edge at one) and the edges' midpoints (t = 1/2, where the half-edges (p, m)
// and (q, m) both end). A value is kept as the integration first found it: an outward-rounded
// enclosure of lfs_T(z)^2 (LfsT::enclose_squared, about the vertex itself or about the edge's
// lower-numbered end, whichever half-edge asks first: the same box) or, where that is not
// 1e-12 narrow, the exact lfs_T(z)^2. Either contains the one exact value, so a cached value
// changes nothing but the work (EdgeIntegral::queries still counts every knot evaluated).
struct LfsTKnot {
  bool has_lfs = false;
  bool exact = false;        // lfs2 is exact; else [lo2, hi2] encloses it
  Rational lfs2;
  double lo2 = 0, hi2 = 0;
};
class LfsTKnotCache {
 public:
  // The cached value at vertex v (p == q) or at the midpoint of edge pq, or null.
  const LfsTKnot* find(Index p, Index q) const {
    const auto it = map_.find(key(p, q));
    return it == map_.end() ? nullptr : &it->second;
  }
  void put(Index p, Index q, LfsTKnot v) { map_.emplace(key(p, q), std::move(v)); }

 private:
  static std::uint64_t key(Index p, Index q) {
    if (p > q) std::swap(p, q);
    return (static_cast<std::uint64_t>(p) << 32) | static_cast<std::uint64_t>(q);
  }
  std::unordered_map<std::uint64_t, LfsTKnot> map_;
};

EdgeIntegral integrate_inverse_lfs_t(const LfsT& lfs, Index p, Index q, const Rational& t0, const Rational& t1,
                                     const std::function<bool(double lo, double hi)>& stop, std::size_t max_cells,
                                     LfsTKnotCache* cache = nullptr);

}  // namespace drlab::verify
