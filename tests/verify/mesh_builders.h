// Hand-built meshes for the verifier's tests: structured triangulations made row by row,
// never by the engine, so a verifier test cannot pass because the engine and the verifier
// share a mistake.
#pragma once

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "engine/core/pslg.h"

namespace drlab::verify::testing {

struct Row {
  double y;
  std::vector<double> xs;  // increasing
};
struct Rect {
  double xlo, xhi, ylo, yhi;
  [[nodiscard]] bool contains(double x, double y) const { return xlo < x && x < xhi && ylo < y && y < yhi; }
};

inline std::vector<double> range(double from, double to, double step) {
  std::vector<double> v;
  for (double x = from; x <= to; x += step) v.push_back(x);
  return v;
}

// Incircle in plain doubles: the builders only use small dyadic coordinates (multiples of
// 1/8 below 100), for which every product and sum here is exact.
inline double incircle_double(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y, cdx = c.x - d.x, cdy = c.y - d.y;
  return (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
         (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
}

// Triangulates the strips between consecutive rows by a merge that takes the Delaunay
// diagonal of each quadrilateral (ties: the "/" diagonal), then drops every triangle whose
// centroid is inside a hole rectangle, and every vertex no triangle uses.
inline TriMesh row_mesh(const std::vector<Row>& rows, const std::vector<Rect>& holes = {}) {
  TriMesh m;
  m.first_index = 0;
  std::vector<std::vector<Index>> id(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (double x : rows[r].xs) {
      id[r].push_back(static_cast<Index>(m.points.size()));
      m.points.push_back({x, rows[r].y});
    }
  }
  std::vector<TriMesh::Triangle> tris;
  const auto P = [&](Index v) { return m.points[v]; };
  for (std::size_t r = 0; r + 1 < rows.size(); ++r) {
    const auto& B = id[r];
    const auto& T = id[r + 1];
    std::size_t i = 0, j = 0;
    while (i + 1 < B.size() || j + 1 < T.size()) {
      bool advance_bottom;
      if (i + 1 == B.size()) advance_bottom = false;
      else if (j + 1 == T.size()) advance_bottom = true;
      else advance_bottom = incircle_double(P(B[i]), P(B[i + 1]), P(T[j]), P(T[j + 1])) < 0;
      if (advance_bottom) {
        tris.push_back({{B[i], B[i + 1], T[j]}});
        ++i;
      } else {
        tris.push_back({{B[i], T[j + 1], T[j]}});
        ++j;
      }
    }
  }
  for (const auto& t : tris) {
    const double cx = (P(t.v[0]).x + P(t.v[1]).x + P(t.v[2]).x) / 3;
    const double cy = (P(t.v[0]).y + P(t.v[1]).y + P(t.v[2]).y) / 3;
    if (std::none_of(holes.begin(), holes.end(), [&](const Rect& h) { return h.contains(cx, cy); })) {
      m.triangles.push_back(t);
    }
  }
  // Compact away unused vertices.
  std::vector<Index> remap(m.points.size(), kNoIndex);
  std::vector<Point2> pts;
  for (auto& t : m.triangles) {
    for (Index& v : t.v) {
      if (remap[v] == kNoIndex) {
        remap[v] = static_cast<Index>(pts.size());
        pts.push_back(m.points[v]);
      }
      v = remap[v];
    }
  }
  m.points = std::move(pts);
  return m;
}

inline Index vertex_at(const TriMesh& m, double x, double y) {
  for (Index v = 0; v < m.points.size(); ++v) {
    if (m.points[v].x == x && m.points[v].y == y) return v;
  }
  throw std::logic_error("no mesh vertex there");
}

// The triangle whose interior contains (x, y) (a point well inside one, for tests).
inline std::size_t triangle_containing(const TriMesh& m, double x, double y) {
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles[t].v;
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const Point2 a = m.points[v[k]], b = m.points[v[(k + 1) % 3]];
      inside = inside && (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x) > 0;
    }
    if (inside) return t;
  }
  throw std::logic_error("no triangle there");
}

// Flips the edge ab shared by triangles (a, b, c) and (b, a, d) into cd.
inline void flip_edge(TriMesh& m, Index a, Index b) {
  std::size_t t1 = m.triangles.size(), t2 = m.triangles.size();
  Index c = kNoIndex, d = kNoIndex;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& v = m.triangles[t].v;
    for (int k = 0; k < 3; ++k) {
      if (v[k] == a && v[(k + 1) % 3] == b) {
        t1 = t;
        c = v[(k + 2) % 3];
      }
      if (v[k] == b && v[(k + 1) % 3] == a) {
        t2 = t;
        d = v[(k + 2) % 3];
      }
    }
  }
  if (t1 == m.triangles.size() || t2 == m.triangles.size()) throw std::logic_error("not an interior edge");
  m.triangles[t1] = {{a, d, c}};
  m.triangles[t2] = {{d, b, c}};
}

// A PSLG from points and a closed or open list of point-index chains.
struct PslgBuilder {
  Pslg g;
  PslgBuilder() { g.first_index = 0; }
  Index point(double x, double y) {
    for (Index i = 0; i < g.points.size(); ++i) {
      if (g.points[i].x == x && g.points[i].y == y) return i;
    }
    g.points.push_back({x, y});
    return static_cast<Index>(g.points.size() - 1);
  }
  void segment(double ax, double ay, double bx, double by) {
    g.segments.push_back({point(ax, ay), point(bx, by), 0});
  }
  // Closed polygon through the given corners, one segment per side.
  void polygon(const std::vector<std::pair<double, double>>& corners) {
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const auto& [ax, ay] = corners[i];
      const auto& [bx, by] = corners[(i + 1) % corners.size()];
      segment(ax, ay, bx, by);
    }
  }
  void hole(double x, double y) { g.holes.push_back({x, y}); }
};

// The main test case: the square [0,8]^2 of unit cells split by "/" diagonals, a square
// hole [3,5]^2 (seed at its centre), and an interior segment y = 6 across the domain, so
// the input has two faces. Segments are split into 2 to 8 subsegments (48 in all), and
// every vertex lies exactly on the grid. The diagonal of cell [7,8]x[1,2] is flipped to
// the other (equally Delaunay, cocircular) one so that the Steiner vertex (8,2) on the
// right boundary is on no diagonal: moving it outward then keeps every edge Delaunay.
struct Case {
  Pslg input;
  TriMesh mesh;
};

inline Case ring_with_bar() {
  std::vector<Row> rows;
  for (int j = 0; j <= 8; ++j) rows.push_back({static_cast<double>(j), range(0, 8, 1)});
  Case c;
  c.mesh = row_mesh(rows, {{3, 5, 3, 5}});
  flip_edge(c.mesh, vertex_at(c.mesh, 7, 1), vertex_at(c.mesh, 8, 2));
  PslgBuilder b;
  b.segment(0, 0, 8, 0);
  b.segment(8, 0, 8, 6);
  b.segment(8, 6, 8, 8);
  b.segment(8, 8, 0, 8);
  b.segment(0, 8, 0, 6);
  b.segment(0, 6, 0, 0);
  b.segment(0, 6, 8, 6);  // interior: both sides are domain
  b.polygon({{3, 3}, {5, 3}, {5, 5}, {3, 5}});
  b.hole(4, 4);
  c.input = b.g;
  return c;
}

// A thin slot hole [1,5]x[1,1.25] in the rectangle [0,6]x[0,3.25]: below the slot the
// rows are spaced 1 in x, above it 0.5, so each unit subsegment of the slot's lower side
// has the vertex (k + 0.5, 1.25) of the upper side 0.25 away from its midpoint: inside
// its diametral disc, across the hole. A constrained Delaunay triangulation, not a
// conforming one.
inline Case slot() {
  const std::vector<Row> rows = {{0, range(0, 6, 1)},
                                 {1, range(0, 6, 1)},
                                 {1.25, range(0, 6, 0.5)},
                                 {2.25, range(0, 6, 0.5)},
                                 {3.25, range(0, 6, 0.5)}};
  Case c;
  c.mesh = row_mesh(rows, {{1, 5, 1, 1.25}});
  PslgBuilder b;
  b.polygon({{0, 0}, {6, 0}, {6, 3.25}, {0, 3.25}});
  b.polygon({{1, 1}, {5, 1}, {5, 1.25}, {1, 1.25}});
  b.hole(3, 1.125);
  c.input = b.g;
  return c;
}

// An n x n grid of cells w x h with a hole of the middle third of the cells (rounded),
// one input segment per side of the outer square and of the hole. 2 n^2 (1 - 1/9)
// triangles or so; used for the angle tests (w != h) and for timing (large n).
inline Case grid_with_hole(int n, double w = 1, double h = 1) {
  std::vector<Row> rows;
  std::vector<double> xs;
  for (int i = 0; i <= n; ++i) xs.push_back(i * w);
  for (int j = 0; j <= n; ++j) rows.push_back({j * h, xs});
  const int h0 = n / 3, h1 = n - n / 3;
  Case c;
  c.mesh = row_mesh(rows, {{h0 * w, h1 * w, h0 * h, h1 * h}});
  PslgBuilder b;
  b.polygon({{0, 0}, {n * w, 0}, {n * w, n * h}, {0, n * h}});
  b.polygon({{h0 * w, h0 * h}, {h1 * w, h0 * h}, {h1 * w, h1 * h}, {h0 * w, h1 * h}});
  b.hole((h0 + 0.5) * w, (h0 + 0.5) * h);
  c.input = b.g;
  return c;
}

}  // namespace drlab::verify::testing
