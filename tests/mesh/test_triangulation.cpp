// The kernel's triangulation against CGAL (same edge set for points in general position,
// same constrained triangulation for random PSLGs) and on the degenerate inputs the
// foundation issue names. Every test runs the consistency self-check.
#include <gtest/gtest.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <random>
#include <set>

#include "engine/kernel/predicates.h"
#include "engine/mesh/triangulation.h"

namespace {

using drlab::Index;
using drlab::Point2;
using drlab::mesh::kGhost;
using drlab::mesh::Triangulation;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Coord = std::pair<double, double>;
using EdgeSet = std::set<std::pair<Coord, Coord>>;

std::pair<Coord, Coord> edge_of(Coord a, Coord b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); }

EdgeSet edges_of(const Triangulation& t, bool domain_only = false) {
  EdgeSet out;
  for (drlab::mesh::TriId i = 0; i < t.tri_slots(); ++i) {
    const auto& tr = t.tri(i);
    if (tr.is_ghost() || (domain_only && tr.outside)) continue;
    for (int k = 0; k < 3; ++k) {
      const Point2& a = t.point(tr.v[k]);
      const Point2& b = t.point(tr.v[(k + 1) % 3]);
      out.insert(edge_of({a.x, a.y}, {b.x, b.y}));
    }
  }
  return out;
}

template <class CgalTr>
EdgeSet edges_of_cgal(const CgalTr& tr) {
  EdgeSet out;
  for (auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e) {
    const auto s = tr.segment(*e);
    out.insert(edge_of({s.source().x(), s.source().y()}, {s.target().x(), s.target().y()}));
  }
  return out;
}

void expect_consistent(const Triangulation& t) {
  const auto problems = t.check_consistency();
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
}

std::vector<Point2> random_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Point2> pts(n);
  for (auto& p : pts) {
    p.x = static_cast<double>(rng() >> 11) * 0x1p-53;
    p.y = static_cast<double>(rng() >> 11) * 0x1p-53;
  }
  return pts;
}

TEST(Triangulation, MatchesCgalDelaunayOnRandomPoints) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto pts = random_points(seed == 1 ? 20000 : 2000, seed);
    Triangulation t;
    t.insert_points(pts);
    expect_consistent(t);
    CGAL::Delaunay_triangulation_2<K> dt;
    for (const auto& p : pts) dt.insert(K::Point_2(p.x, p.y));
    EXPECT_EQ(edges_of(t), edges_of_cgal(dt)) << "seed " << seed;
    EXPECT_EQ(t.finite_triangle_count(), dt.number_of_faces());
  }
}

TEST(Triangulation, IncrementalInsertionStaysConsistentAfterEveryOperation) {
  const auto pts = random_points(300, 42);
  Triangulation t;
  for (const auto& p : pts) {
    t.insert(p);
    expect_consistent(t);
  }
}

TEST(Triangulation, CollinearPointsThenOneOff) {
  Triangulation t;
  for (int i = 0; i < 50; ++i) t.insert({static_cast<double>(i) * 0.1, 0.0});
  EXPECT_FALSE(t.has_triangles());  // all collinear: nothing to triangulate yet
  t.insert({2.0, 1.0});
  expect_consistent(t);
  EXPECT_EQ(t.finite_triangle_count(), 49u);
  // More collinear points on the hull line, outside and inside the existing span.
  t.insert({-1.0, 0.0});
  t.insert({7.0, 0.0});
  t.insert({0.25, 0.0});
  expect_consistent(t);
  EXPECT_EQ(t.finite_triangle_count(), 52u);
}

TEST(Triangulation, GridOfCocircularQuadruples) {
  Triangulation t;
  std::vector<Point2> pts;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) pts.push_back({static_cast<double>(i), static_cast<double>(j)});
  t.insert_points(pts);
  expect_consistent(t);
  // A k x k grid has 2 (k-1)^2 triangles in any triangulation.
  EXPECT_EQ(t.finite_triangle_count(), 2u * 199u * 199u);
}

TEST(Triangulation, DuplicateInsertionIsRejected) {
  Triangulation t;
  const auto pts = random_points(100, 7);
  t.insert_points(pts);
  const auto before = t.vertex_count();
  const auto r = t.insert(pts[17]);
  EXPECT_FALSE(r.inserted);
  EXPECT_EQ(r.vertex, 17u);
  EXPECT_EQ(t.vertex_count(), before);
  // Duplicates inside insert_points map to the first vertex.
  Triangulation u;
  auto ids = u.insert_points({{0, 0}, {1, 0}, {0, 1}, {1, 0}, {0.5, 0.5}});
  EXPECT_EQ(ids[3], 1u);
  expect_consistent(u);
}

// Issue 26: a vertex c less than an ulp off the constrained edge ab, strictly inside its span,
// at exactly the rounded midpoint of ab. split_edge at that point must not add a second vertex
// with c's coordinates (the run ended `ok` with an isolated duplicate): it fails, names c, and
// leaves the triangulation as it was.
TEST(Triangulation, SplitEdgeOntoAnExistingVertexIsRefusedAndNamesIt) {
  const Point2 a{-0.2449309742605783, -0.004564912908059049}, b{-0.40074138846442003, 0.04661237527358732};
  const Point2 c{-0.32283618136249914, 0.021023731182764134};  // the rounded midpoint of ab
  ASSERT_NE(drlab::kernel::orient2d(a, b, c), drlab::kernel::Sign::Zero);  // not on ab
  Triangulation t;
  const auto ids = t.insert_points({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, a, b, c});
  t.insert_constraint(ids[4], ids[5]);
  ASSERT_TRUE(t.is_constrained_edge(ids[4], ids[5]));
  const std::size_t before = t.vertex_count();
  const auto r = t.split_edge(ids[4], ids[5], c);
  EXPECT_FALSE(r.inserted);
  EXPECT_EQ(r.vertex, ids[6]);
  EXPECT_EQ(t.vertex_count(), before);
  EXPECT_TRUE(t.is_constrained_edge(ids[4], ids[5]));
  expect_consistent(t);
}

TEST(Triangulation, PointsExtremelyCloseTogether) {
  Triangulation t;
  std::vector<Point2> pts = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  for (int i = 0; i < 50; ++i) pts.push_back({0.5 + i * 1e-12, 0.5 + (i % 3) * 1e-12});
  t.insert_points(pts);
  expect_consistent(t);
  CGAL::Delaunay_triangulation_2<K> dt;
  for (const auto& p : pts) dt.insert(K::Point_2(p.x, p.y));
  EXPECT_EQ(t.finite_triangle_count(), dt.number_of_faces());
}

TEST(Triangulation, HugeAndTinyCoordinates) {
  for (double scale : {1e150, 1e-150, 1e300, 1e-300}) {
    auto pts = random_points(500, 11);
    for (auto& p : pts) {
      p.x *= scale;
      p.y *= scale;
    }
    // Cocircular square corners at that scale too.
    pts.push_back({2 * scale, 2 * scale});
    pts.push_back({3 * scale, 2 * scale});
    pts.push_back({3 * scale, 3 * scale});
    pts.push_back({2 * scale, 3 * scale});
    Triangulation t;
    t.insert_points(pts);
    expect_consistent(t);
    CGAL::Delaunay_triangulation_2<K> dt;
    for (const auto& p : pts) dt.insert(K::Point_2(p.x, p.y));
    EXPECT_EQ(t.finite_triangle_count(), dt.number_of_faces()) << scale;
  }
}

TEST(Triangulation, LocateAndLocalQueries) {
  Triangulation t;
  t.insert_points({{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}});
  using Kind = drlab::mesh::Location::Kind;
  EXPECT_EQ(t.locate({1, 1}).kind, Kind::OnVertex);
  EXPECT_EQ(t.locate({0.5, 0.5}).kind, Kind::OnEdge);
  EXPECT_EQ(t.locate({1.5, 0.2}).kind, Kind::InTriangle);
  EXPECT_EQ(t.locate({3, 3}).kind, Kind::Outside);
  std::vector<drlab::mesh::TriId> fan;
  t.triangles_around(4, fan);
  EXPECT_EQ(fan.size(), 4u);  // the centre has four triangles, no ghosts
  t.triangles_around(0, fan);
  ASSERT_EQ(fan.size(), 4u);  // a hull corner: two finite triangles and two ghosts
  int ghosts = 0;
  for (auto f : fan) ghosts += t.tri(f).is_ghost();
  EXPECT_EQ(ghosts, 2);
  drlab::mesh::TriId left = 0, right = 0;
  ASSERT_TRUE(t.triangles_beside(0, 4, left, right));
  EXPECT_FALSE(t.tri(left).is_ghost());
  EXPECT_FALSE(t.tri(right).is_ghost());
  ASSERT_TRUE(t.triangles_beside(0, 1, left, right));
  EXPECT_TRUE(t.tri(left).is_ghost() != t.tri(right).is_ghost());
}

// Random non-crossing segments among random points (checked exactly).
struct RandomPslg {
  std::vector<Point2> points;
  std::vector<std::pair<Index, Index>> segments;
};

RandomPslg random_pslg(std::size_t n, std::size_t tries, std::uint64_t seed) {
  RandomPslg g;
  g.points = random_points(n, seed);
  std::mt19937_64 rng(seed * 977 + 1);
  for (std::size_t k = 0; k < tries; ++k) {
    const Index a = static_cast<Index>(rng() % n), b = static_cast<Index>(rng() % n);
    if (a == b) continue;
    bool ok = true;
    for (Index c = 0; c < n && ok; ++c) {
      if (c != a && c != b && drlab::kernel::on_segment(g.points[a], g.points[b], g.points[c])) ok = false;
    }
    for (const auto& [c, d] : g.segments) {
      if (!ok) break;
      const auto rel = drlab::kernel::classify(g.points[a], g.points[b], g.points[c], g.points[d]);
      ok = rel == drlab::kernel::SegmentRelation::Disjoint || rel == drlab::kernel::SegmentRelation::ShareEndpoint;
    }
    if (ok) g.segments.emplace_back(a, b);
  }
  return g;
}

TEST(Triangulation, MatchesCgalConstrainedDelaunayOnRandomPslgs) {
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Default, CGAL::Exact_predicates_tag>;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const auto g = random_pslg(400, 300, seed);
    Triangulation t;
    t.insert_points(g.points);
    for (const auto& [a, b] : g.segments) {
      t.insert_constraint(a, b);
      if (seed == 1) expect_consistent(t);
    }
    expect_consistent(t);
    CDT cdt;
    std::vector<CDT::Vertex_handle> vh;
    for (const auto& p : g.points) vh.push_back(cdt.insert(K::Point_2(p.x, p.y)));
    for (const auto& [a, b] : g.segments) cdt.insert_constraint(vh[a], vh[b]);
    EXPECT_EQ(edges_of(t), edges_of_cgal(cdt)) << "seed " << seed << ", " << g.segments.size() << " segments";
    for (const auto& [a, b] : g.segments) EXPECT_TRUE(t.is_constrained_edge(a, b));
  }
}

TEST(Triangulation, ConstraintThroughCollinearVertexIsSplit) {
  Triangulation t;
  t.insert_points({{0, 0}, {4, 0}, {2, 0}, {2, 3}, {2, -3}, {1, 1}, {1, -2}});
  t.insert_constraint(0, 1);
  expect_consistent(t);
  EXPECT_TRUE(t.is_constrained_edge(0, 2));
  EXPECT_TRUE(t.is_constrained_edge(2, 1));
  EXPECT_FALSE(t.is_constrained_edge(0, 1));
  // A crossing constraint is refused.
  EXPECT_THROW(t.insert_constraint(5, 6), std::invalid_argument);
}

TEST(Triangulation, PointOnConstrainedEdgeSplitsIt) {
  Triangulation t;
  t.insert_points({{0, 0}, {4, 0}, {2, 3}, {2, -3}});
  t.insert_constraint(0, 1, 7);
  const auto r = t.insert({1.0, 0.0});
  ASSERT_TRUE(r.inserted);
  expect_consistent(t);
  EXPECT_TRUE(t.is_constrained_edge(0, r.vertex));
  EXPECT_TRUE(t.is_constrained_edge(r.vertex, 1));
  const auto m = t.to_mesh(true);
  for (const auto& s : m.segments) EXPECT_EQ(s.marker, 7);
  EXPECT_EQ(m.segments.size(), 2u);
}

TEST(Triangulation, HolesAndExteriorAreRemovedWithTriangleSemantics) {
  // A square with a square hole; the exterior of an L-shaped outer boundary is removed.
  Triangulation t;
  t.insert_points({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}, {0.5, 0.5}, {1.5, 0.5}, {1.5, 1.5}, {0.5, 1.5}});
  for (Index i = 0; i < 6; ++i) t.insert_constraint(i, (i + 1) % 6);
  for (Index i = 0; i < 4; ++i) t.insert_constraint(6 + i, 6 + (i + 1) % 4);
  t.mark_domain({{1.0, 1.0}}, false);
  expect_consistent(t);
  // Domain area: L shape (12) minus hole (1) = 11; sum the kept triangles' areas.
  double area = 0;
  const auto m = t.to_mesh();
  for (const auto& tr : m.triangles) {
    const auto& a = m.points[tr.v[0]];
    const auto& b = m.points[tr.v[1]];
    const auto& c = m.points[tr.v[2]];
    area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  EXPECT_DOUBLE_EQ(area, 11.0);
  // keep_hull keeps the hull's notch triangle (2,2)-(4,2)-(2,4): hull 14, minus the hole.
  t.mark_domain({{1.0, 1.0}}, true);
  area = 0;
  for (const auto& tr : t.to_mesh().triangles) {
    const auto& a = m.points[tr.v[0]];
    const auto& b = m.points[tr.v[1]];
    const auto& c = m.points[tr.v[2]];
    area += 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  }
  EXPECT_DOUBLE_EQ(area, 13.0);
}

}  // namespace

namespace {

TEST(Triangulation, SplitEdgeAtRoundedMidpointKeepsTheConstraintChain) {
  // A segment whose midpoint is not exactly representable on its line.
  Triangulation t;
  t.insert_points({{0.1, 0.3}, {0.7, 0.9000000000000001}, {0.0, 1.0}, {1.0, 0.0}});
  t.insert_constraint(0, 1, 3);
  const Point2 a = t.point(0), b = t.point(1);
  const Point2 m{(a.x + b.x) / 2, (a.y + b.y) / 2};
  const auto r = t.split_edge(0, 1, m);
  ASSERT_TRUE(r.inserted);
  expect_consistent(t);
  EXPECT_TRUE(t.is_constrained_edge(0, r.vertex));
  EXPECT_TRUE(t.is_constrained_edge(r.vertex, 1));
  // Splitting an edge that does not exist, or at an endpoint, is refused.
  EXPECT_FALSE(t.split_edge(2, 3, {0.5, 0.5}).inserted);
  EXPECT_FALSE(t.split_edge(0, r.vertex, a).inserted);
}

}  // namespace

namespace {

// A hull segment z-a-m whose middle vertex a lies 2^-60 inside the hull line zm (so the
// hull edge is z-m and a flat triangle (z, m, a) fills the pocket outside the chain), with
// an apex c above. A split point of a-m off its line on the far side of zm makes the
// triangle (z, m, p) of the plain edge split clockwise; no double within a few units in
// the last place of p lies inside the sliver. The split is made at p as it is and repaired.
TEST(Triangulation, SplitEdgeBesideAFlatTriangleIsRepairedNotRefused) {
  const double tiny = std::ldexp(1.0, -60);
  Triangulation t;
  t.insert_points({{0, 0}, {1, tiny}, {2, 0}, {1, 1}});
  t.insert_constraint(0, 1);
  t.insert_constraint(1, 2);
  t.insert_constraint(2, 3);
  t.insert_constraint(3, 0);
  t.mark_domain({}, false);
  expect_consistent(t);
  for (const Point2 p : {Point2{1.5, -std::ldexp(1.0, -70)}, Point2{1.5, 0.0}, Point2{1.5, std::ldexp(1.0, -59)}}) {
    Triangulation u = t;
    const auto r = u.split_edge(1, 2, p);
    ASSERT_TRUE(r.inserted) << p.y;
    expect_consistent(u);
    EXPECT_EQ(u.point(r.vertex), p);  // used as it is, never moved
    EXPECT_TRUE(u.is_constrained_edge(1, r.vertex));
    EXPECT_TRUE(u.is_constrained_edge(r.vertex, 2));
    // The domain is still the quadrilateral's three triangles' worth: nothing outside the
    // chain was added to it, nothing inside lost.
    std::size_t inside = 0;
    for (drlab::mesh::TriId k = 0; k < u.tri_slots(); ++k) inside += !u.tri(k).is_ghost() && !u.tri(k).outside;
    EXPECT_EQ(inside, 3u) << p.y;
  }
}

// A split point that rounding would put across another segment cannot be resolved: the
// split is refused and the triangulation is left exactly as it was.
TEST(Triangulation, SplitEdgeAcrossAnotherSegmentIsRefusedAndUndone) {
  const double below = -std::ldexp(1.0, -200);
  Triangulation t;
  t.insert_points({{0, 0}, {2, 0}, {0.5, below}, {1.5, below}, {1, 1}, {1, -1}});
  t.insert_constraint(0, 1);
  t.insert_constraint(2, 3);
  expect_consistent(t);
  const auto before = t.to_mesh(true);
  // Every slot as it was, field for field (the undo journal restores each write the split and
  // its repair made, the versions the refiner's queue reads among them), and every vertex's
  // incident triangle.
  std::vector<drlab::mesh::Tri> slots;
  for (drlab::mesh::TriId k = 0; k < t.tri_slots(); ++k) slots.push_back(t.tri(k));
  std::vector<drlab::mesh::TriId> incident;
  for (drlab::Index v = 0; v < t.vertex_count(); ++v) incident.push_back(t.vertex_triangle(v));
  const auto r = t.split_edge(0, 1, {1, 2 * below});
  EXPECT_FALSE(r.inserted);
  expect_consistent(t);
  ASSERT_EQ(t.tri_slots(), slots.size());
  for (drlab::mesh::TriId k = 0; k < t.tri_slots(); ++k) {
    const auto& x = t.tri(k);
    const auto& y = slots[k];
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(x.v[j], y.v[j]) << k;
      EXPECT_EQ(x.n[j], y.n[j]) << k;
    }
    EXPECT_EQ(x.constrained, y.constrained) << k;
    EXPECT_EQ(x.outside, y.outside) << k;
    EXPECT_EQ(x.version, y.version) << k;
  }
  ASSERT_EQ(t.vertex_count(), incident.size());
  for (drlab::Index v = 0; v < t.vertex_count(); ++v) EXPECT_EQ(t.vertex_triangle(v), incident[v]) << v;
  const auto after = t.to_mesh(true);
  EXPECT_EQ(after.points.size(), before.points.size());
  ASSERT_EQ(after.triangles.size(), before.triangles.size());
  for (std::size_t k = 0; k < after.triangles.size(); ++k) {
    for (int j = 0; j < 3; ++j) EXPECT_EQ(after.triangles[k].v[j], before.triangles[k].v[j]);
  }
  EXPECT_TRUE(t.is_constrained_edge(0, 1));
}

}  // namespace
