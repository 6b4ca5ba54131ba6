// Certified integrals of lfs (verify/lfs/integrals.h): closed forms derived by hand lie inside the
// intervals, holes are excluded (additivity over a partition of the same PSLG's domain), the
// interval narrows as the gap is tightened, and a budget leaves a wider interval that still
// contains the value.
//
// The closed forms. Unit square [0,1]²: lfs(x, y) = min(max(x, 1-x), max(y, 1-y)) (opposite
// sides are the nearest disjoint features; a corner and a side not through it are never
// nearer), so with u = |x - 1/2|, v = |y - 1/2|, lfs = 1/2 + min(u, v) and
//   ∫ lfs⁻² = 8 ∫_0^{1/2} (1/2 - v) / (1/2 + v)² dv = 8 (1 - ln 2);
// on a side lfs = max(t, 1 - t), so ∫ lfs⁻¹ = 2 ln 2 per side. Rectangle [0,3]×[0,1]:
// max(x, 3-x) >= 1.5 > max(y, 1-y), so lfs = max(y, 1-y) inside and ∫ lfs⁻² = 3 · 2 = 6; the long
// sides have lfs = 1 (∫ = 3), the short ones 2 ln 2. Two parallel segments of length 3 at
// distance 1: lfs = 1 on both (∫ = 3 each) and no domain (∫_Ω = 0). A right-angled wedge
// O=(0,0), A=(1,0), B=(0,1) with segments OA, OB (not disjoint: they share O): on OA the nearest
// disjoint pairs are the points O, A (radius max(t, 1-t)) and A with segment OB (the same), so
// lfs(t, 0) = max(t, 1 - t) and ∫ = 2 ln 2 per segment.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "verify/lfs/integrals.h"
#include "verify/lfs/lfs.h"

namespace {

using drlab::Point2;
using drlab::Pslg;
using drlab::verify::CertifiedIntegral;
using drlab::verify::IntegralOptions;
using drlab::verify::LfsIndex;
using drlab::verify::Rational;

Pslg polygon(std::vector<Point2> pts) {
  Pslg g;
  g.points = std::move(pts);
  for (drlab::Index i = 0; i < g.points.size(); ++i) g.segments.push_back({i, static_cast<drlab::Index>((i + 1) % g.points.size()), 0});
  return g;
}

void expect_contains(const CertifiedIntegral& r, double value, double gap) {
  EXPECT_LE(r.lower, value) << "lower " << r.lower << " upper " << r.upper;
  EXPECT_GE(r.upper, value) << "lower " << r.lower << " upper " << r.upper;
  EXPECT_TRUE(r.converged()) << r.status;
  EXPECT_LE(r.upper - r.lower, gap * r.lower * (1 + 1e-12));
}

TEST(CertifiedIntegrals, UnitSquareContainsTheClosedForms) {
  const Pslg g = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const LfsIndex lfs(g);
  const auto area = drlab::verify::integrate_area_lfs_inverse_squared(g, lfs);
  expect_contains(area, 8 * (1 - std::log(2.0)), 0.01);
  EXPECT_GT(area.cells, 100u);
  const auto seg = drlab::verify::integrate_segments_lfs_inverse(g, lfs);
  ASSERT_EQ(seg.per_segment.size(), 4u);
  for (const auto& s : seg.per_segment) expect_contains(s, 2 * std::log(2.0), 0.01);
  expect_contains(seg.total, 8 * std::log(2.0), 0.01);
}

TEST(CertifiedIntegrals, RectangleThreeByOne) {
  const Pslg g = polygon({{0, 0}, {3, 0}, {3, 1}, {0, 1}});
  const LfsIndex lfs(g);
  IntegralOptions o;
  o.gap = 0.02;
  expect_contains(drlab::verify::integrate_area_lfs_inverse_squared(g, lfs, o), 6.0, 0.02);
  const auto seg = drlab::verify::integrate_segments_lfs_inverse(g, lfs);
  expect_contains(seg.per_segment[0], 3.0, 0.01);
  expect_contains(seg.per_segment[1], 2 * std::log(2.0), 0.01);
  expect_contains(seg.per_segment[2], 3.0, 0.01);
  expect_contains(seg.per_segment[3], 2 * std::log(2.0), 0.01);
}

TEST(CertifiedIntegrals, TwoParallelSegmentsHaveNoDomainAndLfsOne) {
  Pslg g;
  g.points = {{0, 0}, {3, 0}, {0, 1}, {3, 1}};
  g.segments = {{0, 1, 0}, {2, 3, 0}};
  const LfsIndex lfs(g);
  const auto area = drlab::verify::integrate_area_lfs_inverse_squared(g, lfs);
  EXPECT_EQ(area.lower, 0);
  EXPECT_EQ(area.upper, 0);
  const auto seg = drlab::verify::integrate_segments_lfs_inverse(g, lfs);
  for (const auto& s : seg.per_segment) expect_contains(s, 3.0, 0.01);
}

TEST(CertifiedIntegrals, RightAngledWedge) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {0, 1}};
  g.segments = {{0, 1, 0}, {0, 2, 0}};
  const LfsIndex lfs(g);
  const auto seg = drlab::verify::integrate_segments_lfs_inverse(g, lfs);
  for (const auto& s : seg.per_segment) expect_contains(s, 2 * std::log(2.0), 0.01);
}

TEST(CertifiedIntegrals, OneDimensionalBuildingBlockOnADistanceFunction) {
  // f(x) = |x - (0, 1)| on [-1, 1] x {0}: ∫ dx / sqrt(x² + 1) = 2 asinh(1).
  const Point2 p{0, 1};
  const auto f2 = [&](const Point2& x) {
    Rational d2;
    drlab::verify::exact::squared_distance(x, p, d2);
    return drlab::verify::sqrt_enclosure(d2);
  };
  IntegralOptions o;
  o.gap = 1e-3;
  const auto r = drlab::verify::integrate_lipschitz_1d({-1, 0}, {1, 0}, f2, o);
  expect_contains(r, 2 * std::asinh(1.0), 1e-3);
}

// The same PSLG (a square inside a square), three domains: everything, the ring (a hole seed in
// the inner square) and the inner square (a hole seed in the ring). Holes are excluded exactly
// when ring + inner = everything, interval-wise; counting a hole's area would make ring + inner
// about twice the whole.
TEST(CertifiedIntegrals, HolesAreExcludedTheDomainsAdd) {
  Pslg g = polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const Pslg inner = polygon({{1, 1}, {3, 1.5}, {3, 3}, {1.5, 3}});
  for (const auto& p : inner.points) g.points.push_back(p);
  for (const auto& s : inner.segments) g.segments.push_back({s.a + 4, s.b + 4, 0});
  const LfsIndex lfs(g);
  IntegralOptions o;
  o.gap = 0.05;
  const auto full = drlab::verify::integrate_area_lfs_inverse_squared(g, lfs, o);
  Pslg ring = g;
  ring.holes = {{2, 2}};
  const auto r = drlab::verify::integrate_area_lfs_inverse_squared(ring, lfs, o);
  Pslg in = g;
  in.holes = {{0.5, 0.5}};
  const auto i = drlab::verify::integrate_area_lfs_inverse_squared(in, lfs, o);
  ASSERT_TRUE(full.converged() && r.converged() && i.converged());
  EXPECT_GT(i.lower, 0.05 * full.lower);  // both parts matter
  EXPECT_GT(r.lower, 0.05 * full.lower);
  EXPECT_LE(r.lower + i.lower, full.upper);
  EXPECT_GE(r.upper + i.upper, full.lower);
}

TEST(CertifiedIntegrals, TighterGapNarrowsTheIntervalAroundTheSameValue) {
  const Pslg g = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const LfsIndex lfs(g);
  IntegralOptions coarse, fine;
  coarse.gap = 0.1;
  fine.gap = 0.01;
  const auto a = drlab::verify::integrate_area_lfs_inverse_squared(g, lfs, coarse);
  const auto b = drlab::verify::integrate_area_lfs_inverse_squared(g, lfs, fine);
  EXPECT_LT(b.upper - b.lower, 0.2 * (a.upper - a.lower));
  EXPECT_GT(b.cells, a.cells);
  EXPECT_LE(b.upper - b.lower, 0.01 * b.lower * (1 + 1e-12));
  const double exact = 8 * (1 - std::log(2.0));
  EXPECT_TRUE(a.lower <= exact && exact <= a.upper);
  EXPECT_TRUE(b.lower <= exact && exact <= b.upper);
}

TEST(CertifiedIntegrals, ABudgetLeavesACertifiedWiderInterval) {
  const Pslg g = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const LfsIndex lfs(g);
  IntegralOptions o;
  o.max_cells = 200;
  o.max_pieces = 20;
  const auto area = drlab::verify::integrate_area_lfs_inverse_squared(g, lfs, o);
  EXPECT_EQ(area.status, "cell-budget");
  EXPECT_LE(area.lower, 8 * (1 - std::log(2.0)));
  EXPECT_GE(area.upper, 8 * (1 - std::log(2.0)));
  EXPECT_GT(area.relative_gap(), 0.01);
  const auto seg = drlab::verify::integrate_segments_lfs_inverse(g, lfs, o);
  EXPECT_EQ(seg.total.status, "cell-budget");
  EXPECT_LE(seg.total.lower, 8 * std::log(2.0));
  EXPECT_GE(seg.total.upper, 8 * std::log(2.0));
}

// Issue 26: the segment integrals keep the deadline as the area integral does. On a fan of 300
// spokes from one apex (each spoke's lfs small near the others' ends, every query visiting many
// features) the whole integral takes minutes; with a deadline 0.3 s away it returns at once
// after it, the segment it was in with its interval so far and the rest not reached, [0, inf]
// -- every interval still certified.
TEST(CertifiedIntegrals, TheSegmentIntegralsStopAtTheDeadline) {
  Pslg g;
  g.points.push_back({0, 0});
  constexpr int kSpokes = 300;
  for (int i = 0; i < kSpokes; ++i) {
    const double t = 1.5 * i / (kSpokes - 1);
    g.points.push_back({std::cos(t), std::sin(t)});
    g.segments.push_back({0, static_cast<drlab::Index>(i + 1), 0});
  }
  const LfsIndex lfs(g);
  IntegralOptions o;
  const auto t0 = std::chrono::steady_clock::now();
  o.deadline = t0 + std::chrono::milliseconds(300);
  const auto seg = drlab::verify::integrate_segments_lfs_inverse(g, lfs, o);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(elapsed, 2.0);
  EXPECT_EQ(seg.total.status, "time-budget");
  ASSERT_EQ(seg.per_segment.size(), g.segments.size());
  EXPECT_GT(seg.not_reached, 0u);
  std::size_t unreached = 0;
  for (const auto& s : seg.per_segment) {
    EXPECT_LE(s.lower, s.upper);
    if (s.cells == 0) {
      ++unreached;
      EXPECT_EQ(s.status, "time-budget");
      EXPECT_EQ(s.lower, 0);
      EXPECT_TRUE(std::isinf(s.upper));
    }
  }
  EXPECT_EQ(unreached, seg.not_reached);
  EXPECT_TRUE(std::isinf(seg.total.upper));
  // The first segment, integrated alone to the gap, lies inside what the cut run certified for it.
  IntegralOptions unbounded;
  const auto alone = drlab::verify::integrate_lipschitz_1d(
      g.points[0], g.points[1], [&](const Point2& x) { return lfs.enclose_lfs(x); }, unbounded);
  ASSERT_TRUE(alone.converged()) << alone.status;
  EXPECT_LE(seg.per_segment[0].lower, alone.upper);
  EXPECT_GE(seg.per_segment[0].upper, alone.lower);
}

}  // namespace

namespace {

// The area integral refined on demand (AreaIntegral, IntegralCache::area_until): a request
// that names its verdict stops as soon as the interval settles it ("decided", fewer cells than
// the gap needs), a later request continues from those cells to the gap, and every interval
// on the way contains the closed form 8 (1 - ln 2) of the unit square.
TEST(CertifiedIntegrals, RefinementOnDemandStopsAtTheVerdictAndContinuesFromThere) {
  const Pslg g = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const LfsIndex lfs(g);
  const double exact = 8 * (1 - std::log(2.0));
  IntegralOptions o;
  o.gap = 0.01;
  drlab::verify::IntegralCache cache(g, lfs, o);
  // "Is the integral at most 100?": decided once the upper bound is finite and below 100.
  const CertifiedIntegral a = cache.area_until([](const CertifiedIntegral& i) { return i.upper <= 100; });
  EXPECT_EQ(a.status, "decided");
  EXPECT_LE(a.upper, 100);
  EXPECT_TRUE(a.lower <= exact && exact <= a.upper) << a.lower << " " << a.upper;
  // Never decided: refined to the options' gap, from where the first request stopped.
  const CertifiedIntegral b = cache.area_until([](const CertifiedIntegral&) { return false; });
  expect_contains(b, exact, 0.01);
  EXPECT_GT(b.cells, a.cells);
  // The same as integrating to the gap from scratch.
  const CertifiedIntegral c = drlab::verify::integrate_area_lfs_inverse_squared(g, lfs, o);
  expect_contains(c, exact, 0.01);
  EXPECT_LT(a.cells, c.cells / 4);
}

}  // namespace

#include "verify/lfs/integrals_edges.h"

namespace {

// ∫_E lfs_T⁻¹ over the right triangle A = (0,0), B = (1,0), C = (0,1) (one triangle, three
// edges). Features: the three vertices and the three closed edges; edges pairwise share a
// vertex, so the disjoint pairs are two vertices or a vertex and its opposite edge. On AB at
// (t, 0) the smallest is A with BC: lfs_T = max(t, (1 - t)/√2); on BC at (1 - s, s), s <= 1/2,
// it is B with CA: max(s√2, 1 - s) (and symmetric). With t* = s* = √2 - 1 where the two
// meet: ∫_AB = √2 ln(1/(2 - √2)) + ln(1 + √2) (the same on CA) and ∫_BC = 2√2 ln(1/(2 - √2))
// + 2 ln((1 + √2)/2), in all −4√2 ln(2 − √2) + 4 ln(1 + √2) − 2 ln 2 ≈ 5.1645.
TEST(CertifiedIntegrals, EdgeIntegralOfInverseLfsTOnARightTriangle) {
  drlab::TriMesh m;
  m.points = {{0, 0}, {1, 0}, {0, 1}};
  m.triangles = {{{0, 1, 2}}};
  const double r2 = std::sqrt(2.0);
  const double exact = -4 * r2 * std::log(2 - r2) + 4 * std::log(1 + r2) - 2 * std::log(2.0);
  IntegralOptions coarse, fine;
  coarse.gap = 0.1;
  fine.gap = 1e-3;
  const auto a = drlab::verify::integrate_edges_lfs_t_inverse(m, coarse);
  const auto b = drlab::verify::integrate_edges_lfs_t_inverse(m, fine);
  EXPECT_EQ(a.edges, 3u);
  expect_contains(a.total, exact, 0.1);
  expect_contains(b.total, exact, 1e-3);
  EXPECT_LT(b.total.upper - b.total.lower, 0.05 * (a.total.upper - a.total.lower));
  // The widest edge is the hypotenuse (its integral is the largest of the three).
  EXPECT_EQ(std::min(b.widest_p, b.widest_q), 1u);
  EXPECT_EQ(std::max(b.widest_p, b.widest_q), 2u);
}

}  // namespace
