#include "verify/lfs_t.h"

#include "verify/feature_pairs.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <utility>

#include "verify/rtree.h"

namespace drlab::verify {

namespace bg = rtree::bg;
namespace bgi = rtree::bgi;
using rtree::BBox;
using rtree::BPoint;
using rtree::box_of;
using Entry = std::pair<BBox, TFeature>;
using VertexEntry = std::pair<BPoint, Index>;

struct LfsT::Tree {
  bgi::rtree<Entry, bgi::rstar<16>> features;
  bgi::rtree<VertexEntry, bgi::rstar<16>> vertices;
};

LfsT::LfsT(const TriMesh& mesh) : mesh_(mesh), tree_(std::make_unique<Tree>()) {
  std::vector<char> used(mesh.points.size(), 0);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      used[t.v[k]] = 1;
      Index a = t.v[k], b = t.v[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      edges_.emplace_back(a, b);
    }
  }
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  for (Index v = 0; v < used.size(); ++v) {
    if (used[v]) vertices_.push_back(v);
  }
  std::vector<Entry> entries;
  std::vector<VertexEntry> vertex_entries;
  for (Index v : vertices_) {
    entries.emplace_back(box_of(mesh.points[v], mesh.points[v]), TFeature{false, v});
    vertex_entries.emplace_back(BPoint(mesh.points[v].x, mesh.points[v].y), v);
  }
  for (Index e = 0; e < edges_.size(); ++e) {
    entries.emplace_back(box_of(mesh.points[edges_[e].first], mesh.points[edges_[e].second]), TFeature{true, e});
  }
  tree_->features = bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end());
  tree_->vertices = bgi::rtree<VertexEntry, bgi::rstar<16>>(vertex_entries.begin(), vertex_entries.end());
}

LfsT::~LfsT() = default;

RationalPoint LfsT::on_segment(Index p, Index q, const Rational& t) const {
  const Point2& a = mesh_.points[p];
  const Point2& b = mesh_.points[q];
  const Rational ax(a.x), ay(a.y);
  return RationalPoint{ax + t * (Rational(b.x) - ax), ay + t * (Rational(b.y) - ay)};
}

namespace {
void sq_dist(const RationalPoint& z, const Point2& a, Rational& out) {
  const Rational dx = z.x - Rational(a.x), dy = z.y - Rational(a.y);
  out = dx * dx + dy * dy;
}
}  // namespace

void LfsT::squared_distance(const RationalPoint& z, const TFeature& f, Rational& out) const {
  if (!f.edge) {
    sq_dist(z, mesh_.points[f.index], out);
    return;
  }
  const Point2& a = mesh_.points[edges_[f.index].first];
  const Point2& b = mesh_.points[edges_[f.index].second];
  // The nearest point of the closed edge: an endpoint, or the foot of the perpendicular when
  // the projection parameter (z - a).(b - a) / |b - a|^2 lies in (0, 1).
  const Rational ux = Rational(b.x) - Rational(a.x), uy = Rational(b.y) - Rational(a.y);
  const Rational wx = z.x - Rational(a.x), wy = z.y - Rational(a.y);
  const Rational t = wx * ux + wy * uy;
  if (t.sign() <= 0) {
    out = wx * wx + wy * wy;
    return;
  }
  const Rational len2 = ux * ux + uy * uy;
  if (t >= len2) {
    sq_dist(z, b, out);
    return;
  }
  const Rational c = ux * wy - uy * wx;
  out = c * c / len2;
}

bool LfsT::disjoint(const TFeature& f, const TFeature& g) const {
  const auto ends = [&](const TFeature& h, Index& a, Index& b) {
    if (h.edge) {
      a = edges_[h.index].first;
      b = edges_[h.index].second;
    } else {
      a = b = h.index;
    }
  };
  Index fa, fb, ga, gb;
  ends(f, fa, fb);
  ends(g, ga, gb);
  return fa != ga && fa != gb && fb != ga && fb != gb;
}

LfsTValue LfsT::query(const RationalPoint& z, double start_radius) const {
  // The double box [zx_lo, zx_hi] x [zy_lo, zy_hi] contains z (one ulp either side of the
  // correctly rounded approximation); windows are that box grown by r, rounded outward.
  const double zx = exact::approx(z.x), zy = exact::approx(z.y);
  const double zx_lo = std::nextafter(zx, -HUGE_VAL), zx_hi = std::nextafter(zx, HUGE_VAL);
  const double zy_lo = std::nextafter(zy, -HUGE_VAL), zy_hi = std::nextafter(zy, HUGE_VAL);
  double r = start_radius;
  if (!(r > 0)) {
    // Two distinct vertices are disjoint features, so lfs_T(z) is at most the distance to the
    // second nearest vertex: a first radius that usually needs no doubling.
    std::vector<VertexEntry> near;
    const BPoint at(zx, zy);
    tree_->vertices.query(bgi::nearest(at, 2), std::back_inserter(near));
    for (const auto& e : near) r = std::max(r, std::sqrt(bg::comparable_distance(at, e.first)));
    r *= 1 + 0x1p-20;
  }
  const double scale = std::max({std::fabs(zx), std::fabs(zy), 1e-300});
  r = std::max(r, scale * 0x1p-40);
  std::vector<Entry> candidates;
  std::vector<std::pair<TFeature, Rational>> visited;
  Rational d2, r2;
  for (;;) {
    const BBox window(BPoint(std::nextafter(zx_lo - r, -HUGE_VAL), std::nextafter(zy_lo - r, -HUGE_VAL)),
                      BPoint(std::nextafter(zx_hi + r, HUGE_VAL), std::nextafter(zy_hi + r, HUGE_VAL)));
    candidates.clear();
    tree_->features.query(bgi::intersects(window), std::back_inserter(candidates));
    // Deterministic order (vertices, then edges, by index), so witnesses do not depend on the
    // R-tree's internal order.
    std::sort(candidates.begin(), candidates.end(), [](const Entry& a, const Entry& b) {
      return a.second.edge != b.second.edge ? !a.second.edge : a.second.index < b.second.index;
    });
    visited.clear();
    for (const Entry& e : candidates) {
      squared_distance(z, e.second, d2);
      visited.emplace_back(e.second, d2);
    }
    LfsTValue v;
    std::optional<Rational> lfs2;
    const auto pair =
        nearest_disjoint_pair(visited, [&](const TFeature& f, const TFeature& g) { return disjoint(f, g); });
    if (pair) {
      lfs2 = visited[pair->second].second;
      v.pair[0] = visited[pair->first].first;
      v.pair[1] = visited[pair->second].first;
    }
    v.features_visited = candidates.size();
    r2 = Rational(r) * Rational(r);
    const bool all_inside = candidates.size() == feature_count();
    if (all_inside || (lfs2 && *lfs2 <= r2)) {
      v.has_lfs = lfs2.has_value();
      if (lfs2) v.lfs2 = *lfs2;
      return v;
    }
    r *= 2;
    if (!std::isfinite(r)) r = HUGE_VAL;
  }
}

LfsTValue lfs_t_brute_force(const LfsT& index, const RationalPoint& z) {
  std::vector<std::pair<TFeature, Rational>> all;
  for (Index v : index.vertices()) all.emplace_back(TFeature{false, v}, Rational());
  for (Index e = 0; e < index.edges().size(); ++e) all.emplace_back(TFeature{true, e}, Rational());
  for (auto& [f, d2] : all) index.squared_distance(z, f, d2);
  LfsTValue v;
  std::optional<Rational> lfs2;
  for (std::size_t i = 0; i < all.size(); ++i) {
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      if (!index.disjoint(all[i].first, all[j].first)) continue;
      const Rational& m = all[i].second > all[j].second ? all[i].second : all[j].second;
      if (!lfs2 || m < *lfs2) {
        lfs2 = m;
        v.pair[0] = all[i].first;
        v.pair[1] = all[j].first;
      }
    }
  }
  v.features_visited = all.size();
  v.has_lfs = lfs2.has_value();
  if (lfs2) v.lfs2 = *lfs2;
  return v;
}

void sqrt_bounds(const Rational& r, double& lo, double& hi) {
  const double s = std::sqrt(std::max(0.0, exact::approx(r)));
  lo = s;
  hi = s;
  while (lo > 0 && Rational(lo) * Rational(lo) > r) lo = std::nextafter(lo, 0.0);
  while (Rational(hi) * Rational(hi) < r) hi = std::nextafter(hi, HUGE_VAL);
}

}  // namespace drlab::verify
