#include "engine/engines/labels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>
#include <vector>

#include "engine/engines/engine.h"

namespace drlab::engines {

namespace {

struct PointHash {
  std::size_t operator()(const Point2& p) const noexcept {
    const auto h = [](double v) { return std::hash<double>{}(v == 0 ? 0.0 : v); };  // -0 == 0
    return h(p.x) * 1000003u ^ h(p.y);
  }
};

// Linear interpolation of the input's attributes at the new (interior) vertices, in the
// triangles of the input's constrained Delaunay triangulation, found through a bucket grid.
class AttributeField {
 public:
  explicit AttributeField(const Pslg& input) : input_(input) {
    EngineOptions o;
    o.engine = EngineId::Cdt;
    o.whole_hull = true;
    cdt_ = run_engine(input, o).mesh;
    for (const Point2& p : cdt_.points) {
      lo_x_ = std::min(lo_x_, p.x), hi_x_ = std::max(hi_x_, p.x);
      lo_y_ = std::min(lo_y_, p.y), hi_y_ = std::max(hi_y_, p.y);
    }
    side_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(cdt_.triangles.size()))));
    cells_.assign(side_ * side_, {});
    for (std::size_t t = 0; t < cdt_.triangles.size(); ++t) {
      double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
      for (Index v : cdt_.triangles[t].v) {
        x0 = std::min(x0, cdt_.points[v].x), x1 = std::max(x1, cdt_.points[v].x);
        y0 = std::min(y0, cdt_.points[v].y), y1 = std::max(y1, cdt_.points[v].y);
      }
      for (std::size_t i = cell_x(x0); i <= cell_x(x1); ++i) {
        for (std::size_t j = cell_y(y0); j <= cell_y(y1); ++j) cells_[j * side_ + i].push_back(t);
      }
    }
    for (std::size_t i = 0; i < input.points.size(); ++i) index_[input.points[i]] = static_cast<Index>(i);
  }

  // Appends the attributes at p to `out`.
  void at(const Point2& p, std::vector<double>& out) const {
    const std::size_t k = static_cast<std::size_t>(input_.attributes_per_point);
    double best = -HUGE_VAL, w[3] = {1, 0, 0};
    std::size_t best_t = 0;
    for (std::size_t t : cells_[cell_y(p.y) * side_ + cell_x(p.x)]) {
      const Point2 &a = cdt_.points[cdt_.triangles[t].v[0]], &b = cdt_.points[cdt_.triangles[t].v[1]],
                   &c = cdt_.points[cdt_.triangles[t].v[2]];
      const double d = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (d == 0) continue;
      const double l1 = ((p.x - a.x) * (c.y - a.y) - (p.y - a.y) * (c.x - a.x)) / d;
      const double l2 = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / d;
      const double l0 = 1 - l1 - l2;
      const double m = std::min({l0, l1, l2});
      if (m > best) best = m, best_t = t, w[0] = l0, w[1] = l1, w[2] = l2;
    }
    if (best == -HUGE_VAL) {  // no triangle (cannot happen for a point in the hull): zeros
      out.insert(out.end(), k, 0.0);
      return;
    }
    double sum = 0;
    for (double& x : w) sum += (x = std::max(0.0, x));
    for (std::size_t a = 0; a < k; ++a) {
      double v = 0;
      for (int i = 0; i < 3; ++i) {
        const Index q = input_index(cdt_.points[cdt_.triangles[best_t].v[i]]);
        if (q != kNoIndex) v += w[i] / sum * input_.point_attributes[q * k + a];
      }
      out.push_back(v);
    }
  }

 private:
  Index input_index(const Point2& p) const {
    const auto it = index_.find(p);
    return it == index_.end() ? kNoIndex : it->second;
  }
  std::size_t cell(double v, double lo, double hi) const {
    if (!(hi > lo)) return 0;
    const double f = (v - lo) / (hi - lo) * static_cast<double>(side_);
    return static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(side_ - 1)));
  }
  std::size_t cell_x(double x) const { return cell(x, lo_x_, hi_x_); }
  std::size_t cell_y(double y) const { return cell(y, lo_y_, hi_y_); }

  const Pslg& input_;
  TriMesh cdt_;
  double lo_x_ = HUGE_VAL, hi_x_ = -HUGE_VAL, lo_y_ = HUGE_VAL, hi_y_ = -HUGE_VAL;
  std::size_t side_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
  std::unordered_map<Point2, Index, PointHash> index_;
};

}  // namespace

void carry_input_labels(const Pslg& input, TriMesh& mesh) {
  const bool markers = input.has_point_markers() || input.has_segment_markers;
  const std::size_t k = static_cast<std::size_t>(std::max(0, input.attributes_per_point));
  if (!markers && k == 0) return;
  const std::size_t n = mesh.points.size();
  std::unordered_map<Point2, Index, PointHash> input_index;
  for (std::size_t i = 0; i < input.points.size(); ++i) input_index.emplace(input.points[i], static_cast<Index>(i));
  std::vector<Index> from(n, kNoIndex);  // the input point at each output vertex
  for (std::size_t v = 0; v < n; ++v) {
    const auto it = input_index.find(mesh.points[v]);
    if (it != input_index.end()) from[v] = it->second;
  }
  // The output segments at each vertex, in file order.
  std::vector<std::vector<std::size_t>> at(n);
  for (std::size_t s = 0; s < mesh.segments.size(); ++s) {
    at[mesh.segments[s].a].push_back(s);
    at[mesh.segments[s].b].push_back(s);
  }
  // An input point's marker when it has none: the first nonzero marker of its input segments.
  std::vector<int> endpoint_marker(input.points.size(), 0);
  for (const Segment& s : input.segments) {
    for (Index e : {s.a, s.b}) {
      if (endpoint_marker[e] == 0) endpoint_marker[e] = s.marker;
    }
  }
  std::vector<int> marker(n, 0);
  std::vector<double> attrs(n * k, 0.0);
  std::vector<bool> done(n, false);
  for (std::size_t v = 0; v < n; ++v) {
    if (from[v] == kNoIndex) continue;
    const Index q = from[v];
    if (input.has_point_markers()) marker[v] = input.point_markers[q];
    if (marker[v] == 0 && input.has_segment_markers) marker[v] = endpoint_marker[q];
    for (std::size_t a = 0; a < k; ++a) attrs[v * k + a] = input.point_attributes[q * k + a];
    done[v] = true;
  }
  // The input segments by their endpoints, with their markers: an output segment or a chain of
  // them between two input points is a piece of the input segment between those points.
  std::map<std::pair<Index, Index>, int> input_marker;
  for (const Segment& s : input.segments) input_marker[{std::min(s.a, s.b), std::max(s.a, s.b)}] = s.marker;
  const auto marker_between = [&](std::size_t u, std::size_t w, int fallback) {
    if (from[u] == kNoIndex || from[w] == kNoIndex) return fallback;
    const auto it = input_marker.find({std::min(from[u], from[w]), std::max(from[u], from[w])});
    return it == input_marker.end() ? fallback : it->second;
  };
  for (auto& s : mesh.segments) {
    if (input.has_segment_markers) s.marker = marker_between(s.a, s.b, s.marker);
  }
  // A new vertex on a segment: walk its chain of subsegments to the input points at both
  // ends (new vertices on a segment have exactly two subsegments), then label the chain.
  const auto other = [&](std::size_t s, std::size_t v) {
    return static_cast<std::size_t>(mesh.segments[s].a == v ? mesh.segments[s].b : mesh.segments[s].a);
  };
  for (std::size_t v = 0; v < n; ++v) {
    if (done[v] || at[v].empty()) continue;
    std::vector<std::size_t> chain{v};
    std::vector<std::size_t> pieces;
    std::size_t ends[2] = {v, v};
    for (int side = 0; side < 2 && side < static_cast<int>(at[v].size()); ++side) {
      std::size_t prev = v, seg = at[v][static_cast<std::size_t>(side)], cur = other(seg, v);
      pieces.push_back(seg);
      while (from[cur] == kNoIndex && at[cur].size() == 2 && cur != v) {
        chain.push_back(cur);
        seg = other(at[cur][0], cur) == prev ? at[cur][1] : at[cur][0];
        pieces.push_back(seg);
        const std::size_t next = other(seg, cur);
        prev = cur, cur = next;
      }
      ends[side] = cur;
    }
    const bool ok = from[ends[0]] != kNoIndex && from[ends[1]] != kNoIndex;
    const int seg_marker = marker_between(ends[0], ends[1], mesh.segments[at[v][0]].marker);
    if (ok && input.has_segment_markers) {
      for (std::size_t p : pieces) mesh.segments[p].marker = seg_marker;
    }
    const Point2 a = mesh.points[ends[0]], b = mesh.points[ends[1]];
    const double len2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
    for (std::size_t w : chain) {
      if (done[w]) continue;
      marker[w] = seg_marker;
      if (!ok) continue;  // left to the interpolation below
      if (k > 0) {
        const Point2 p = mesh.points[w];
        const double t = len2 > 0 ? std::clamp(((p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y)) / len2, 0.0, 1.0) : 0;
        for (std::size_t c = 0; c < k; ++c) {
          attrs[w * k + c] = (1 - t) * input.point_attributes[from[ends[0]] * k + c] +
                             t * input.point_attributes[from[ends[1]] * k + c];
        }
      }
      done[w] = true;
    }
  }
  // New vertices inside the domain (and, defensively, a chain that did not end at input
  // points): marker 0, attributes interpolated in the input's CDT.
  if (k > 0) {
    std::optional<AttributeField> field;
    std::vector<double> value;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      if (!field) field.emplace(input);
      value.clear();
      field->at(mesh.points[v], value);
      std::copy(value.begin(), value.end(), attrs.begin() + static_cast<std::ptrdiff_t>(v * k));
    }
  }
  if (markers) mesh.point_markers = std::move(marker);
  mesh.attributes_per_point = static_cast<int>(k);
  mesh.point_attributes = std::move(attrs);
  if (input.has_segment_markers) mesh.has_segment_markers = true;
}

}  // namespace drlab::engines
