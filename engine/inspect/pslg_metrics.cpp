// Measurements for `drlab info` (see pslg_metrics.h for the JSON fields).
#include "engine/inspect/pslg_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "engine/kernel/predicates.h"

namespace drlab::inspect {

using kernel::lex_less;
using kernel::orient2d;
using kernel::Sign;

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BSegment = bg::model::segment<BPoint>;
using BBox = bg::model::box<BPoint>;
using PointEntry = std::pair<BPoint, Index>;
using SegmentEntry = std::pair<BSegment, Index>;

bool finite(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// The items a measurement can use: finite points, and segments with two existing finite
// endpoints at different coordinates (what validation calls proper).
struct Usable {
  std::vector<char> point;
  std::vector<char> segment;
};

Usable usable_items(const Pslg& g) {
  Usable u;
  u.point.resize(g.points.size());
  for (std::size_t i = 0; i < g.points.size(); ++i) u.point[i] = finite(g.points[i]);
  u.segment.resize(g.segments.size());
  for (std::size_t s = 0; s < g.segments.size(); ++s) {
    const Segment& seg = g.segments[s];
    u.segment[s] = seg.a < g.points.size() && seg.b < g.points.size() && u.point[seg.a] && u.point[seg.b] &&
                   g.points[seg.a] != g.points[seg.b];
  }
  return u;
}

nlohmann::json bounding_box(const Pslg& g, const Usable& u) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double xmin = inf, ymin = inf, xmax = -inf, ymax = -inf;
  bool any = false;
  for (std::size_t i = 0; i < g.points.size(); ++i) {
    if (!u.point[i]) continue;
    any = true;
    xmin = std::min(xmin, g.points[i].x);
    ymin = std::min(ymin, g.points[i].y);
    xmax = std::max(xmax, g.points[i].x);
    ymax = std::max(ymax, g.points[i].y);
  }
  if (!any) return nullptr;
  return {{"xmin", xmin}, {"ymin", ymin}, {"xmax", xmax}, {"ymax", ymax}};
}

// ---- the rotation system -----------------------------------------------------------------
//
// At each vertex, its segments ("spokes") in counter-clockwise order of direction. Half-edge
// h is segment h/2 traversed a->b (h even) or b->a (h odd); a spoke is a half-edge seen from
// its tail. Sector j is the angle swept counter-clockwise from spoke j to the next spoke at
// the same vertex; the sectors at a vertex are the corners of the faces around it.
//
// The order is decided exactly (direction_before below), never by atan2 of the rounded
// differences: at large coordinates two spokes whose directions differ by less than the
// rounding of dx, dy get equal or even swapped atan2 values, and a swapped rotation traces
// faces that do not exist. The faces decide which corners are in the domain, and so which
// corner drlab info reports, so they rest on the exact orient2d, as every decision does.

Index tail(const Pslg& g, Index h) { return h % 2 == 0 ? g.segments[h / 2].a : g.segments[h / 2].b; }
Index head(const Pslg& g, Index h) { return h % 2 == 0 ? g.segments[h / 2].b : g.segments[h / 2].a; }

struct Spoke {
  Point2 to;       // the head, for the exact order
  double dx, dy;   // rounded direction, for the reported angles only
  Index half_edge;
};

struct Rotation {
  std::vector<std::size_t> offset;  // spokes of vertex v: spokes[offset[v] .. offset[v + 1])
  std::vector<Spoke> spokes;
  std::vector<std::size_t> slot;    // per half-edge: its index in `spokes`
  std::vector<Index> vertex_of;     // per slot: the vertex it is at

  std::size_t degree(Index v) const { return offset[v + 1] - offset[v]; }
  // The slot after j at the same vertex, cyclically.
  std::size_t next_slot(std::size_t j) const {
    const Index v = vertex_of[j];
    return j + 1 < offset[v + 1] ? j + 1 : offset[v];
  }
  std::size_t prev_slot(std::size_t j) const {
    const Index v = vertex_of[j];
    return j > offset[v] ? j - 1 : offset[v + 1] - 1;
  }
};

Rotation rotation(const Pslg& g, const Usable& u) {
  Rotation rot;
  rot.offset.assign(g.points.size() + 1, 0);
  for (std::size_t s = 0; s < g.segments.size(); ++s) {
    if (!u.segment[s]) continue;
    ++rot.offset[g.segments[s].a + 1];
    ++rot.offset[g.segments[s].b + 1];
  }
  for (std::size_t v = 0; v < g.points.size(); ++v) rot.offset[v + 1] += rot.offset[v];
  rot.spokes.resize(rot.offset.back());
  rot.vertex_of.resize(rot.offset.back());
  std::vector<std::size_t> fill(rot.offset.begin(), rot.offset.end() - 1);
  for (Index h = 0; h < 2 * g.segments.size(); ++h) {
    if (!u.segment[h / 2]) continue;
    const Point2 &from = g.points[tail(g, h)], &to = g.points[head(g, h)];
    rot.spokes[fill[tail(g, h)]++] = {to, to.x - from.x, to.y - from.y, h};
  }
  rot.slot.assign(2 * g.segments.size(), 0);
  for (Index v = 0; v < g.points.size(); ++v) {
    const auto first = rot.spokes.begin() + static_cast<std::ptrdiff_t>(rot.offset[v]);
    const auto last = rot.spokes.begin() + static_cast<std::ptrdiff_t>(rot.offset[v + 1]);
    const Point2& from = g.points[v];
    // Equal directions (overlapping segments, which validation rejects) keep half-edge order.
    std::sort(first, last, [&from](const Spoke& a, const Spoke& b) {
      if (direction_before(from, a.to, b.to)) return true;
      if (direction_before(from, b.to, a.to)) return false;
      return a.half_edge < b.half_edge;
    });
    for (std::size_t j = rot.offset[v]; j < rot.offset[v + 1]; ++j) {
      rot.slot[rot.spokes[j].half_edge] = j;
      rot.vertex_of[j] = v;
    }
  }
  return rot;
}

constexpr double kDegrees = 180.0 / std::numbers::pi;

// A spoke's direction scaled by a power of two so that its larger component is in [1, 2).
// The scaling is exact and the angle does not depend on it; without it the products below
// overflow for directions beyond 1e154 (a corner of 14 degrees between spokes of length 1e200
// was measured 45 degrees, atan2 of infinities, and an adaptive run's guarantee claimed
// min(kappa-hat, ...) = 26.45 for a mesh whose true bound is 13.25: fuzz_mesh, 2026-12-24)
// and underflow below 1e-154.
std::pair<double, double> unit_scaled(const Spoke& s) {
  const double m = std::max(std::fabs(s.dx), std::fabs(s.dy));
  if (!(m > 0) || !std::isfinite(m)) return {s.dx, s.dy};
  const int e = std::ilogb(m);
  return {std::scalbn(s.dx, -e), std::scalbn(s.dy, -e)};
}

// The angle between two spokes in degrees, in [0, 180]. atan2 of |cross| and dot is
// accurate for small angles too, where acos of a normalised dot product is not.
double angle_between(const Spoke& a, const Spoke& b) {
  const auto [ax, ay] = unit_scaled(a);
  const auto [bx, by] = unit_scaled(b);
  return std::atan2(std::fabs(ax * by - ay * bx), ax * bx + ay * by) * kDegrees;
}

// Sector j swept counter-clockwise, in degrees, in [0, 360]. Whether the sweep is below or
// above a half turn is decided exactly; only its size is measured in double.
double sector_degrees(const Pslg& g, const Rotation& rot, std::size_t j) {
  const std::size_t k = rot.next_slot(j);
  if (k == j) return 360.0;  // a vertex with one segment
  const Spoke &a = rot.spokes[j], &b = rot.spokes[k];
  const double narrow = angle_between(a, b);
  const Point2& v = g.points[rot.vertex_of[j]];
  switch (orient2d(v, a.to, b.to)) {
    case Sign::Positive: return narrow;           // b turns left of a: a sweep below pi
    case Sign::Negative: return 360.0 - narrow;  // right: above pi
    case Sign::Zero: break;
  }
  // On one line: opposite directions sweep exactly pi; equal ones sweep 0, or the full turn
  // when the sector wraps past the direction (-1, 0) (every spoke then has that direction).
  const bool opposite = direction_before(v, a.to, b.to) || direction_before(v, b.to, a.to);
  return opposite || k > j ? narrow : 360.0 - narrow;
}

// The smallest corner found so far, and where.
struct Corner {
  bool found = false;
  double degrees = 0.0;
  Index vertex = 0, s = 0, t = 0;

  void consider(double deg, Index v, const Spoke& a, const Spoke& b) {
    if (found && !(deg < degrees)) return;
    found = true;
    degrees = deg;
    vertex = v;
    s = std::min(a.half_edge / 2, b.half_edge / 2);
    t = std::max(a.half_edge / 2, b.half_edge / 2);
  }
  nlohmann::json json(const Pslg& g) const {
    if (!found) return nullptr;
    const long long f = g.first_index;
    return {{"degrees", degrees}, {"vertex", f + vertex}, {"segments", {f + s, f + t}}};
  }
};

// theta*: the smallest angle between two segments at a vertex is between two that are
// consecutive around it, so the sectors find it in O(d log d) per vertex.
nlohmann::json min_input_angle(const Pslg& g, const Rotation& rot) {
  Corner best;
  for (Index v = 0; v < g.points.size(); ++v) {
    const std::size_t d = rot.degree(v);
    if (d < 2) continue;
    // With two segments both sectors are the same pair; look at it once.
    const std::size_t sectors = d == 2 ? 1 : d;
    for (std::size_t j = rot.offset[v]; j < rot.offset[v] + sectors; ++j) {
      const Spoke &a = rot.spokes[j], &b = rot.spokes[rot.next_slot(j)];
      best.consider(angle_between(a, b), v, a, b);
    }
  }
  return best.json(g);
}

nlohmann::json max_degree(const Pslg& g, const Rotation& rot) {
  std::size_t best = 0;
  Index vertex = kNoIndex;
  for (Index v = 0; v < g.points.size(); ++v) {
    if (rot.degree(v) > best) {
      best = rot.degree(v);
      vertex = v;
    }
  }
  nlohmann::json j = {{"degree", best}, {"vertex", nullptr}};
  if (vertex != kNoIndex) j["vertex"] = static_cast<long long>(vertex) + g.first_index;
  return j;
}

// ---- faces: the region Triangle meshes ------------------------------------------------
//
// Tracing half-edges with the face on their left (after u->v comes v->w, w the spoke
// before u around v) splits them into boundary cycles. Each connected component has one
// outer cycle (the one at the corner of its lexicographically lowest vertex facing
// (-1, 0)); its other cycles bound its faces. A component's outer cycle lies in the
// innermost bounded cycle of another component that contains it, or in the unbounded
// exterior. Triangle removes the exterior and every face holding a hole seed; what is
// left is the domain. Containment is decided exactly (crossing number with orient2d).

struct Cycles {
  std::vector<Index> of_half_edge;      // cycle of each half-edge (kNoIndex: unused segment)
  std::vector<std::size_t> start;       // half-edges of cycle c: edges[start[c] .. start[c + 1])
  std::vector<Index> edges;
};

// The corner of sector j belongs to the cycle of the half-edge entering along spoke j+1.
Index cycle_of_sector(const Rotation& rot, const Cycles& cyc, std::size_t j) {
  return cyc.of_half_edge[rot.spokes[rot.next_slot(j)].half_edge ^ 1u];
}

Cycles trace_cycles(const Pslg& g, const Usable& u, const Rotation& rot) {
  Cycles cyc;
  cyc.of_half_edge.assign(2 * g.segments.size(), kNoIndex);
  for (Index h0 = 0; h0 < cyc.of_half_edge.size(); ++h0) {
    if (!u.segment[h0 / 2] || cyc.of_half_edge[h0] != kNoIndex) continue;
    const Index c = static_cast<Index>(cyc.start.size());
    cyc.start.push_back(cyc.edges.size());
    for (Index h = h0; cyc.of_half_edge[h] == kNoIndex;) {
      cyc.of_half_edge[h] = c;
      cyc.edges.push_back(h);
      h = rot.spokes[rot.prev_slot(rot.slot[h ^ 1u])].half_edge;  // the face stays on the left
    }
  }
  cyc.start.push_back(cyc.edges.size());
  return cyc;
}

bool inside_cycle(const Pslg& g, const Cycles& cyc, Index c, const Point2& p) {
  bool in = false;
  for (std::size_t k = cyc.start[c]; k < cyc.start[c + 1]; ++k) {
    const Point2 &a = g.points[tail(g, cyc.edges[k])], &b = g.points[head(g, cyc.edges[k])];
    if ((a.y > p.y) == (b.y > p.y)) continue;
    // The edge crosses the horizontal through p; count it if it does so right of p.
    const Sign o = orient2d(a, b, p);
    if (b.y > a.y ? o == Sign::Positive : o == Sign::Negative) in = !in;
  }
  return in;
}

double cycle_area(const Pslg& g, const Cycles& cyc, Index c) {
  double twice = 0.0;
  for (std::size_t k = cyc.start[c]; k < cyc.start[c + 1]; ++k) {
    const Point2 &a = g.points[tail(g, cyc.edges[k])], &b = g.points[head(g, cyc.edges[k])];
    twice += a.x * b.y - a.y * b.x;
  }
  return std::fabs(twice) / 2;
}

// Which faces are in the domain, keyed by cycle.
class Domain {
  using BoxEntry = std::pair<BBox, Index>;
  using BoxTree = bgi::rtree<BoxEntry, bgi::rstar<16>>;

 public:
  Domain(const Pslg& g, const Usable& u, const Rotation& rot) : g_(g), rot_(rot), cyc_(trace_cycles(g, u, rot)) {
    label_components();
    find_outer_cycles();
    index_bounded_cycles();
    const std::size_t n = cyc_.start.size() - 1;
    holed_.assign(n, 0);
    for (const Point2& seed : g.holes) {
      if (!finite(seed)) continue;
      const Index c = innermost_container(seed, kNoIndex);
      if (c != kNoIndex) holed_[c] = 1;
    }
    container_.assign(n, kNoIndex);
    for (Index c = 0; c < n; ++c) {
      if (outer_[c]) container_[c] = innermost_container(g.points[tail(g, cyc_.edges[cyc_.start[c]])], component_[c]);
    }
  }

  // Whether the corner of sector j lies in the domain.
  bool contains_sector(std::size_t j) const {
    Index c = cycle_of_sector(rot_, cyc_, j);
    if (outer_[c]) c = container_[c];
    return c != kNoIndex && !holed_[c];
  }

 private:
  void label_components() {
    // Union-find over vertices through segments; a cycle's component is its first tail's.
    std::vector<Index> parent(g_.points.size());
    for (Index v = 0; v < parent.size(); ++v) parent[v] = v;
    auto find = [&](Index v) {
      while (parent[v] != v) v = parent[v] = parent[parent[v]];
      return v;
    };
    for (Index h : cyc_.edges) parent[find(tail(g_, h))] = find(head(g_, h));
    component_.resize(cyc_.start.size() - 1);
    for (Index c = 0; c < component_.size(); ++c) component_[c] = find(tail(g_, cyc_.edges[cyc_.start[c]]));
  }

  void find_outer_cycles() {
    // The lowest vertex of each component (lexicographic, exact) has every neighbour at an
    // angle in (-pi/2, pi/2]; the rotation runs over (-pi, pi] (direction_before), so its
    // last sector faces (-1, 0): the outside.
    std::vector<Index> lowest(g_.points.size(), kNoIndex);
    for (Index v = 0; v < g_.points.size(); ++v) {
      if (rot_.degree(v) == 0) continue;
      Index& low = lowest[component_of_vertex(v)];
      if (low == kNoIndex || lex_less(g_.points[v], g_.points[low])) low = v;
    }
    outer_.assign(cyc_.start.size() - 1, 0);
    for (Index v : lowest) {
      if (v != kNoIndex) outer_[cycle_of_sector(rot_, cyc_, rot_.offset[v + 1] - 1)] = 1;
    }
  }

  Index component_of_vertex(Index v) const {
    return component_[cyc_.of_half_edge[rot_.spokes[rot_.offset[v]].half_edge]];
  }

  void index_bounded_cycles() {
    std::vector<BoxEntry> boxes;
    area_.assign(cyc_.start.size() - 1, 0.0);
    for (Index c = 0; c < area_.size(); ++c) {
      if (outer_[c]) continue;
      area_[c] = cycle_area(g_, cyc_, c);
      BBox box;
      bg::assign_inverse(box);
      for (std::size_t k = cyc_.start[c]; k < cyc_.start[c + 1]; ++k) {
        const Point2& p = g_.points[tail(g_, cyc_.edges[k])];
        bg::expand(box, BPoint(p.x, p.y));
      }
      boxes.emplace_back(box, c);
    }
    bounded_ = BoxTree(boxes.begin(), boxes.end());
  }

  // The smallest bounded cycle, not of component `skip`, containing p; kNoIndex if none.
  Index innermost_container(const Point2& p, Index skip) const {
    std::vector<BoxEntry> hits;
    bounded_.query(bgi::intersects(BPoint(p.x, p.y)), std::back_inserter(hits));
    Index best = kNoIndex;
    for (const BoxEntry& hit : hits) {
      const Index c = hit.second;
      if (component_[c] == skip || (best != kNoIndex && !(area_[c] < area_[best]))) continue;
      if (inside_cycle(g_, cyc_, c, p)) best = c;
    }
    return best;
  }

  const Pslg& g_;
  const Rotation& rot_;
  Cycles cyc_;
  std::vector<Index> component_;  // per cycle
  std::vector<char> outer_;       // per cycle: the outer boundary of its component
  std::vector<double> area_;      // per bounded cycle
  BoxTree bounded_;
  std::vector<char> holed_;       // per bounded cycle: its face holds a hole seed
  std::vector<Index> container_;  // per outer cycle: the bounded cycle around it, or none
};

// The smallest corner of the domain (the region Triangle meshes), measured inside it.
nlohmann::json min_domain_angle(const Pslg& g, const Usable& u, const Rotation& rot) {
  const Domain domain(g, u, rot);
  Corner best;
  for (Index v = 0; v < g.points.size(); ++v) {
    if (rot.degree(v) < 2) continue;
    for (std::size_t j = rot.offset[v]; j < rot.offset[v + 1]; ++j) {
      if (domain.contains_sector(j)) {
        best.consider(sector_degrees(g, rot, j), v, rot.spokes[j], rot.spokes[rot.next_slot(j)]);
      }
    }
  }
  return best.json(g);
}

double point_segment_distance(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
  if (!std::isfinite(t)) {  // squared length under- or overflowed: fall back to the endpoints
    return std::min(std::hypot(p.x - a.x, p.y - a.y), std::hypot(p.x - b.x, p.y - b.y));
  }
  const double c = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + c * dx), p.y - (a.y + c * dy));
}

// Smallest distance between disjoint features, each vertex asking two R-trees for its
// nearest other vertex and its nearest non-incident segment: O(n log n).
nlohmann::json min_feature_distance(const Pslg& g, const Usable& u) {
  std::vector<PointEntry> points;
  for (Index i = 0; i < g.points.size(); ++i) {
    if (u.point[i]) points.emplace_back(BPoint(g.points[i].x, g.points[i].y), i);
  }
  std::vector<SegmentEntry> segments;
  for (Index s = 0; s < g.segments.size(); ++s) {
    if (!u.segment[s]) continue;
    const Point2 &a = g.points[g.segments[s].a], &b = g.points[g.segments[s].b];
    segments.emplace_back(BSegment(BPoint(a.x, a.y), BPoint(b.x, b.y)), s);
  }
  const bgi::rtree<PointEntry, bgi::rstar<16>> point_tree(points.begin(), points.end());
  const bgi::rtree<SegmentEntry, bgi::rstar<16>> segment_tree(segments.begin(), segments.end());

  bool found = false, to_segment = false;
  double best = 0.0;
  Index best_vertex = 0, best_other = 0;
  auto consider = [&](double d, Index v, Index other, bool is_segment) {
    if (found && !(d < best)) return;
    found = true;
    best = d;
    best_vertex = v;
    best_other = other;
    to_segment = is_segment;
  };
  std::vector<PointEntry> near_point;
  std::vector<SegmentEntry> near_segment;
  for (const PointEntry& entry : points) {
    const Index v = entry.second;
    const Point2& p = g.points[v];
    near_point.clear();
    point_tree.query(bgi::nearest(entry.first, 1) && bgi::satisfies([v](const PointEntry& e) { return e.second != v; }),
                     std::back_inserter(near_point));
    for (const PointEntry& e : near_point) {
      const Point2& q = g.points[e.second];
      consider(std::hypot(p.x - q.x, p.y - q.y), std::min(v, e.second), std::max(v, e.second), false);
    }
    near_segment.clear();
    segment_tree.query(bgi::nearest(entry.first, 1) && bgi::satisfies([&g, v](const SegmentEntry& e) {
                         return g.segments[e.second].a != v && g.segments[e.second].b != v;
                       }),
                       std::back_inserter(near_segment));
    for (const SegmentEntry& e : near_segment) {
      const Segment& seg = g.segments[e.second];
      consider(point_segment_distance(p, g.points[seg.a], g.points[seg.b]), v, e.second, true);
    }
  }
  if (!found) return nullptr;
  const long long f = g.first_index;
  nlohmann::json j = {{"distance", best}, {"kind", to_segment ? "vertex-segment" : "vertex-vertex"},
                      {"vertex", f + best_vertex}};
  j[to_segment ? "segment" : "other_vertex"] = f + best_other;
  return j;
}

}  // namespace

bool direction_before(const Point2& from, const Point2& a, const Point2& b) {
  // The half-turn (-pi, 0] -- below `from`, or level with it and to its right -- comes
  // first; the coordinates themselves are compared, exactly.
  const auto lower = [&from](const Point2& p) { return p.y < from.y || (p.y == from.y && p.x > from.x); };
  const bool la = lower(a), lb = lower(b);
  if (la != lb) return la;
  // Within one half-turn two directions are less than pi apart, so b comes after a exactly
  // when from, a, b turn counter-clockwise.
  return orient2d(from, a, b) == Sign::Positive;
}

nlohmann::json pslg_info(const Pslg& g) {
  const Usable u = usable_items(g);
  const Rotation rot = rotation(g, u);
  nlohmann::json j;
  j["first_index"] = g.first_index;
  j["points"] = g.points.size();
  j["segments"] = g.segments.size();
  j["holes"] = g.holes.size();
  j["regions"] = g.regions.size();
  j["attributes_per_point"] = g.attributes_per_point;
  j["point_markers"] = g.has_point_markers();
  j["segment_markers"] = g.has_segment_markers;
  j["bounding_box"] = bounding_box(g, u);
  j["min_input_angle"] = min_input_angle(g, rot);
  j["min_domain_angle"] = min_domain_angle(g, u, rot);
  j["max_degree"] = max_degree(g, rot);
  j["min_feature_distance"] = min_feature_distance(g, u);
  return j;
}

nlohmann::json pslg_min_input_angle(const Pslg& g) { return min_input_angle(g, rotation(g, usable_items(g))); }

}  // namespace drlab::inspect
