// Exact local feature size (Definition 2.5.1) and d1 (Definition 2.5.5), verify/lfs/lfs.h: the
// R-tree query equals the brute force over every pair of features bit for bit, lfs is
// 1-Lipschitz exactly, and hand-computed configurations give their values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "verify/lfs/lfs.h"

namespace {

using drlab::Index;
using drlab::Point2;
using drlab::Pslg;
using drlab::Segment;
using drlab::verify::Feature;
using drlab::verify::LfsIndex;
using drlab::verify::Rational;

// A valid PSLG by construction: a star-shaped outer polygon (radii in [0.5, 1]), a star-shaped
// inner one (radii in [0.05, 0.2]), an axis-parallel square beside them (so that points lie
// exactly on its segments) and free points in the ring between the polygons.
Pslg random_pslg(std::mt19937_64& rng, int outer, int inner, int free_points) {
  std::uniform_real_distribution<double> u(0, 1);
  Pslg g;
  const auto star = [&](int n, double rmin, double rmax) {
    std::vector<double> angles(n);
    for (double& a : angles) a = u(rng) * 2 * M_PI;
    std::sort(angles.begin(), angles.end());
    const auto first = static_cast<Index>(g.points.size());
    for (double a : angles) {
      const double r = rmin + (rmax - rmin) * u(rng);
      g.points.push_back({r * std::cos(a), r * std::sin(a)});
    }
    for (int i = 0; i < n; ++i) g.segments.push_back({first + i, first + (i + 1) % n, 0});
  };
  star(outer, 0.5, 1.0);
  star(inner, 0.05, 0.2);
  const auto sq = static_cast<Index>(g.points.size());
  g.points.insert(g.points.end(), {{2, -0.5}, {3, -0.5}, {3, 0.5}, {2, 0.5}});
  for (Index i = 0; i < 4; ++i) g.segments.push_back({sq + i, sq + (i + 1) % 4, 0});
  for (int i = 0; i < free_points; ++i) {
    const double a = u(rng) * 2 * M_PI, r = 0.25 + 0.2 * u(rng);
    g.points.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return g;
}

std::vector<Point2> query_points(const Pslg& g, std::mt19937_64& rng, int random_count) {
  std::uniform_real_distribution<double> x(-1.5, 3.5), y(-1.5, 1.5), t(0, 1);
  std::vector<Point2> q;
  for (int i = 0; i < random_count; ++i) q.push_back({x(rng), y(rng)});
  for (const Point2& p : g.points) q.push_back(p);  // at input vertices
  for (const Segment& s : g.segments) {             // (rounded) midpoints
    const Point2 &a = g.points[s.a], &b = g.points[s.b];
    q.push_back({0.5 * (a.x + b.x), 0.5 * (a.y + b.y)});
  }
  for (int i = 0; i < 20; ++i) q.push_back({2 + t(rng), -0.5});  // exactly on the square's sides
  for (int i = 0; i < 20; ++i) q.push_back({3, -0.5 + t(rng)});
  return q;
}

TEST(Lfs, IndexedQueryEqualsTheBruteForceExactly) {
  std::mt19937_64 rng(20261215);
  std::size_t queries = 0, visited = 0, total = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Pslg g = random_pslg(rng, 8 + 7 * trial, 3 + trial, 2 + trial);
    const LfsIndex index(g);
    for (const Point2& x : query_points(g, rng, 60)) {
      const drlab::verify::LfsValue fast = index.query(x);
      const drlab::verify::LfsValue slow = drlab::verify::lfs_brute_force(index, g, x);
      ASSERT_EQ(fast.lfs2, slow.lfs2) << trial << " at (" << x.x << ", " << x.y << ")";
      ASSERT_EQ(fast.d1_2, slow.d1_2) << trial << " at (" << x.x << ", " << x.y << ")";
      ASSERT_GT(fast.lfs2, 0);
      ASSERT_LE(fast.d1_2, fast.lfs2);  // d1 <= lfs (Definition 2.5.5's remark)
      // The witnesses are what they claim: disjoint, and the farther one at distance lfs.
      EXPECT_TRUE(index.disjoint(fast.lfs_pair[0], fast.lfs_pair[1]));
      Rational a, b;
      index.squared_distance(x, fast.lfs_pair[0], a);
      index.squared_distance(x, fast.lfs_pair[1], b);
      EXPECT_EQ(a > b ? a : b, fast.lfs2);
      ++queries;
      visited += fast.features_visited;
      total += index.feature_count();
    }
  }
  // The index visits a small share of the features (it would not be an index otherwise).
  EXPECT_LT(visited * 3, total) << visited << " of " << total << " over " << queries << " queries";
}

// The fast enclosure the integrals use brackets the exact value (decided on rationals: lo^2 <=
// lfs^2 <= hi^2) and is tight, on the same random PSLGs and query points.
TEST(Lfs, DoubleEnclosureBracketsTheExactValue) {
  std::mt19937_64 rng(7);
  double worst = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Pslg g = random_pslg(rng, 8 + 7 * trial, 3 + trial, 2 + trial);
    const LfsIndex index(g);
    for (const Point2& x : query_points(g, rng, 60)) {
      const drlab::verify::LfsValue v = index.query(x);
      const auto [lo, hi] = index.enclose_lfs(x);
      ASSERT_LE(Rational(lo) * Rational(lo), v.lfs2) << trial << " at (" << x.x << ", " << x.y << ")";
      ASSERT_GE(Rational(hi) * Rational(hi), v.lfs2) << trial << " at (" << x.x << ", " << x.y << ")";
      worst = std::max(worst, (hi - lo) / hi);
    }
  }
  EXPECT_LT(worst, 1e-12);
}

// The double enclosure of d1^2 (LfsIndex::enclose_d1_squared) brackets the exact value,
// says "no d1" exactly when the exact query does, and gives up ("undecided") only where x may
// lie on a feature: the points exactly on the square's sides (unless `on` names the side),
// the rounded midpoints of segments, and points an ulp off a segment.
TEST(Lfs, D1EnclosureBracketsTheExactValueAndDefersOnlyOnFeatures) {
  std::mt19937_64 rng(11);
  std::size_t decided = 0, undecided = 0, near_features = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const Pslg g = random_pslg(rng, 8 + 7 * trial, 3 + trial, 2 + trial);
    const LfsIndex index(g);
    const Index bottom = static_cast<Index>(g.segments.size() - 4);  // the square's side y = -0.5
    near_features += g.segments.size() + 40 + 10;
    std::vector<Point2> q = query_points(g, rng, 60);
    std::uniform_real_distribution<double> t(0, 1);
    for (int i = 0; i < 10; ++i) {  // one ulp above the side: on no feature, distance 2^-54
      q.push_back({2 + t(rng), std::nextafter(-0.5, 0.0)});
    }
    for (const Point2& x : q) {
      const drlab::verify::LfsValue v = index.query(x);
      const drlab::verify::D1Enclosure e = index.enclose_d1_squared(x);
      if (e.undecided) {
        ++undecided;
        continue;
      }
      ++decided;
      ASSERT_EQ(e.has_d1, v.has_d1) << trial << " at (" << x.x << ", " << x.y << ")";
      if (!e.has_d1) continue;
      ASSERT_LE(Rational(e.lo2), v.d1_2) << trial << " at (" << x.x << ", " << x.y << ")";
      ASSERT_GE(Rational(e.hi2), v.d1_2) << trial << " at (" << x.x << ", " << x.y << ")";
    }
    // On the bottom side, named: decided, and d1 is the exact query's with the same `on`.
    const Feature side{true, bottom};
    for (int i = 0; i < 10; ++i) {
      const Point2 x{2 + t(rng), -0.5};
      const drlab::verify::D1Enclosure e = index.enclose_d1_squared(x, &side);
      ASSERT_FALSE(e.undecided);
      const drlab::verify::LfsValue v = index.query(x, &side);
      ASSERT_TRUE(e.has_d1 && v.has_d1);
      ASSERT_LE(Rational(e.lo2), v.d1_2);
      ASSERT_GE(Rational(e.hi2), v.d1_2);
    }
  }
  EXPECT_LE(undecided, near_features);
  EXPECT_GE(decided, 6u * 60u);  // at least the random points
}

// LfsIndex::exact_d1_squared is query()'s d1 without its lfs: the same "no d1" and the same
// exact value everywhere -- on random points, on the input's points and segment midpoints
// (which contain some features), an ulp off a side, and on a side named as the point's `on`.
TEST(Lfs, ExactD1EqualsTheQuerysD1Exactly) {
  std::mt19937_64 rng(13);
  std::size_t compared = 0, without = 0;
  std::uniform_real_distribution<double> t(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    const Pslg g = random_pslg(rng, 8 + 7 * trial, 3 + trial, 2 + trial);
    const LfsIndex index(g);
    const Index bottom = static_cast<Index>(g.segments.size() - 4);  // the square's side y = -0.5
    std::vector<Point2> q = query_points(g, rng, 60);
    for (const Point2& p : g.points) q.push_back(p);
    for (int i = 0; i < 10; ++i) q.push_back({2 + t(rng), std::nextafter(-0.5, 0.0)});
    Rational d1;
    for (const Point2& x : q) {
      const drlab::verify::LfsValue v = index.query(x);
      ASSERT_EQ(index.exact_d1_squared(x, nullptr, d1), v.has_d1) << trial << " at (" << x.x << ", " << x.y << ")";
      if (!v.has_d1) {
        ++without;
        continue;
      }
      ASSERT_EQ(d1, v.d1_2) << trial << " at (" << x.x << ", " << x.y << ")";
      ++compared;
    }
    const Feature side{true, bottom};
    for (int i = 0; i < 10; ++i) {
      const Point2 x{2 + t(rng), -0.5};
      const drlab::verify::LfsValue v = index.query(x, &side);
      ASSERT_EQ(index.exact_d1_squared(x, &side, d1), v.has_d1);
      ASSERT_TRUE(v.has_d1);
      ASSERT_EQ(d1, v.d1_2);
      ++compared;
    }
  }
  EXPECT_GE(compared, 6u * 70u);
  // The one-point input: every feature contains its only point, neither has a d1.
  Pslg one;
  one.points = {{0.25, 0.5}};
  const LfsIndex single(one);
  Rational d1;
  EXPECT_FALSE(single.exact_d1_squared({0.25, 0.5}, nullptr, d1));
  EXPECT_FALSE(single.query({0.25, 0.5}).has_d1);
  EXPECT_TRUE(single.exact_d1_squared({1, 1}, nullptr, d1));
  EXPECT_EQ(d1, Rational(13, 16));
  (void)without;
}

// lfs(x) <= |x - y| + lfs(y), decided exactly on the squares: with A = lfs(x)^2, B =
// lfs(y)^2, D = |x - y|^2, it holds iff A <= B, or A + B - D <= 0, or (A + B - D)^2 <= 4AB.
TEST(Lfs, IsOneLipschitzExactlyOnSampledPairs) {
  std::mt19937_64 rng(7);
  const Pslg g = random_pslg(rng, 30, 6, 5);
  const LfsIndex index(g);
  const std::vector<Point2> q = query_points(g, rng, 80);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < q.size(); i += 3) {
    for (std::size_t j = 1; j < q.size(); j += 7) {
      const Rational A = index.query(q[i]).lfs2, B = index.query(q[j]).lfs2;
      Rational D;
      drlab::verify::exact::squared_distance(q[i], q[j], D);
      const Rational s = A + B - D;
      const bool holds = A <= B || s.sign() <= 0 || s * s <= 4 * A * B;
      ASSERT_TRUE(holds) << i << " " << j;
      ++pairs;
    }
  }
  EXPECT_GT(pairs, 500u);
}

Pslg unit_square() {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  return g;
}

// Values computed by hand. In the unit square: at the centre the disc of radius 1/2 meets
// two opposite sides (disjoint); at a corner every feature through the corner is excluded
// from one side of each pair, so lfs is 1 (the corner with the far side); at a side's
// midpoint the disc of radius 1/2 meets the two sides next to it, which are disjoint.
TEST(Lfs, HandComputedValuesInTheUnitSquareAndBetweenTwoParallelSegments) {
  const Pslg sq = unit_square();
  const LfsIndex index(sq);
  EXPECT_EQ(index.query({0.5, 0.5}).lfs2, Rational(1, 4));
  EXPECT_EQ(index.query({0.5, 0.5}).d1_2, Rational(1, 4));
  EXPECT_EQ(index.query({0, 0}).lfs2, Rational(1));
  EXPECT_EQ(index.query({0, 0}).d1_2, Rational(1));  // the nearest feature not through (0, 0)
  EXPECT_EQ(index.query({0.5, 0}).lfs2, Rational(1, 4));
  EXPECT_EQ(index.query({0.5, 0}).d1_2, Rational(1, 4));
  EXPECT_EQ(index.query({0.25, 0}).lfs2, Rational(9, 16));  // left side at 1/4, right at 3/4
  EXPECT_EQ(index.query({0.25, 0}).d1_2, Rational(1, 16));
  // Outside, at (2, 0.5): the right side is 1 away, but what it is disjoint from (the left
  // side, the far corners) is farther; the top and bottom sides (disjoint) are both
  // sqrt(1 + 1/4) away, as are the corners (1, 0) and (1, 1) (disjoint points).
  EXPECT_EQ(index.query({2, 0.5}).lfs2, Rational(5, 4));
  EXPECT_EQ(index.query({2, 0.5}).d1_2, Rational(1));
  Pslg two;
  two.points = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  two.segments = {{0, 1, 0}, {2, 3, 0}};
  const LfsIndex parallel(two);
  EXPECT_EQ(parallel.query({0.5, 0.5}).lfs2, Rational(1, 4));
  // On the lower segment's midpoint its two endpoints, disjoint points, are 1/2 away.
  EXPECT_EQ(parallel.query({0.5, 0}).lfs2, Rational(1, 4));
  EXPECT_EQ(parallel.query({0.5, 0}).d1_2, Rational(1, 4));
  EXPECT_EQ(parallel.query({3, 0.5}).lfs2, Rational(17, 4));  // both segments at sqrt(4 + 1/4)
}

// Figure 9's configurations (the figure draws circles of radius lfs about points u, ..., z of
// an input; u is an input point): two parallel segments A = (0,0)-(4,0), B = (0,2)-(4,2) and
// a free input point u = (2,1). At u its own disc of radius 0 already meets u, and A is
// disjoint from u: lfs(u) = 1. At v on A, A and u: 1. At w between u and B, both 1/2 away: 1/2.
// At x below A's endpoint (0,0), the endpoint and A are not disjoint, so the disc must grow to
// u (sqrt 8 < 3, the distance to B). At y beyond the right ends, the two endpoints (4,0), (4,2)
// (disjoint points) at sqrt 5. At z far above, B's two endpoints at sqrt 68 come before u (9).
TEST(Lfs, Figure9ConfigurationsGiveTheirValues) {
  Pslg g;
  g.points = {{0, 0}, {4, 0}, {0, 2}, {4, 2}, {2, 1}};
  g.segments = {{0, 1, 0}, {2, 3, 0}};
  const LfsIndex index(g);
  const std::vector<std::pair<Point2, Rational>> want = {{{2, 1}, Rational(1)},      {{2, 0}, Rational(1)},
                                                         {{2, 1.5}, Rational(1, 4)}, {{0, -1}, Rational(8)},
                                                         {{6, 1}, Rational(5)},      {{2, 10}, Rational(68)}};
  for (const auto& [x, lfs2] : want) {
    EXPECT_EQ(index.query(x).lfs2, lfs2) << "(" << x.x << ", " << x.y << ")";
    EXPECT_EQ(drlab::verify::lfs_brute_force(index, g, x).lfs2, lfs2) << "(" << x.x << ", " << x.y << ")";
  }
  // u is an input point: d1(u) is the distance to the nearest feature not containing it.
  EXPECT_EQ(index.query({2, 1}).d1_2, Rational(1));
}

}  // namespace
