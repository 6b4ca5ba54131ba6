// Chapter VII checks (verify/theorems/theorems_ch7.h) and lfs_T (verify/lfs/lfs_t.h): lfs_T by the index
// equals the definition by brute force; each check passes on a triangulation that meets it; each
// measurement fails where its claim is broken (a larger alpha than the mesh's, a non-maximal T,
// the bounds of a larger n); the spiral mesh meets Mitchell's lemma with equality.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>

#include "tests/verify/mesh_builders.h"
#include "verify/hypotheses/constants.h"
#include "verify/lfs/lfs_t.h"
#include "verify/lfs/scaled_distance.h"
#include "verify/theorems/theorems_ch7.h"
#include "verify/verify.h"

namespace {

using drlab::Index;
using drlab::Point2;
using drlab::Pslg;
using drlab::TriMesh;
using drlab::verify::Options;
using drlab::verify::Rational;
namespace vt = drlab::verify::testing;
namespace constants = drlab::verify::constants;

const drlab::verify::CheckResult& find(const drlab::verify::Report& r, const std::string& name) {
  const auto* c = r.find(name);
  if (c == nullptr) throw std::logic_error("no check " + name);
  return *c;
}

// Every edge of the mesh as an input segment: T is then its own PSLG (what `drlab generate
// spiral-mesh` writes), verified in constrained mode (Chapter VII needs no diametral circles).
Pslg edges_as_pslg(const TriMesh& m) {
  Pslg g;
  g.first_index = m.first_index;
  g.points = m.points;
  const drlab::verify::LfsT t(m);
  for (const auto& [u, v] : t.edges()) g.segments.push_back({u, v, 0});
  return g;
}

drlab::verify::Report verify(const TriMesh& m, const std::vector<std::string>& theorems) {
  Options o;
  o.constrained = true;
  o.theorems = theorems;
  return drlab::verify::verify_mesh(edges_as_pslg(m), m, o);
}

// The square [0, k]^2 of unit cells with "/" diagonals: minimum angle 45 degrees, maximal.
TriMesh grid(int k) {
  std::vector<vt::Row> rows;
  for (int j = 0; j <= k; ++j) rows.push_back({static_cast<double>(j), vt::range(0, k, 1)});
  return vt::row_mesh(rows);
}

// Definition 7.3.1's spiral mesh on n, written here independently of generators/: p = origin,
// q_i = (alpha i, (2 cos alpha)^-i) in polar coordinates, triangles p q_i q_{i+1}, with the
// spoke (p, q_n) (needed for the last triangle).
TriMesh spiral(int n) {
  TriMesh m;
  m.first_index = 0;
  const double alpha = constants::kPi / n;
  m.points.push_back({0, 0});
  for (int i = 0; i <= n; ++i) {
    const double r = std::pow(2 * std::cos(alpha), -i);
    m.points.push_back({r * std::cos(alpha * i), r * std::sin(alpha * i)});
  }
  m.points[n + 1].y = 0;  // q_n at angle pi exactly (p, q_0, q_n collinear, as the definition has it)
  for (int i = 0; i < n; ++i) m.triangles.push_back({{0, static_cast<Index>(i + 1), static_cast<Index>(i + 2)}});
  return m;
}

// A random triangulation: rows of random x's between 0 and 8 (strips merged Delaunay-wise).
TriMesh random_rows(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.05, 0.95);
  std::vector<vt::Row> rows;
  for (int j = 0; j <= 5; ++j) {
    std::vector<double> xs{0};
    while (xs.back() < 7) xs.push_back(xs.back() + 0.25 + u(rng));
    xs.push_back(8);
    rows.push_back({j * 1.5 + (j > 0 ? u(rng) * 0.5 : 0), xs});
  }
  return vt::row_mesh(rows);
}

TEST(LfsT, IndexedEqualsBruteForceOnRandomTriangulations) {
  std::mt19937_64 rng(20240611);
  std::uniform_int_distribution<int> k(0, 64);
  std::size_t compared = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const TriMesh m = random_rows(rng);
    const drlab::verify::LfsT lfs(m);
    for (std::size_t e = 0; e < lfs.edges().size(); e += 3) {
      const auto [a, b] = lfs.edges()[e];
      for (const Rational& t : {Rational(0), Rational(1, 2), Rational(k(rng), 64), Rational(1, 3)}) {
        const auto z = lfs.on_segment(a, b, t);
        const auto fast = lfs.query(z);
        const auto slow = drlab::verify::lfs_t_brute_force(lfs, z);
        ASSERT_TRUE(fast.has_lfs && slow.has_lfs);
        ASSERT_EQ(fast.lfs2, slow.lfs2) << "edge " << a << "-" << b << " t = " << t;
        ASSERT_TRUE(lfs.disjoint(fast.pair[0], fast.pair[1]));
        ++compared;
      }
    }
    // Points off the edges, too (lfs_T is defined everywhere).
    std::uniform_real_distribution<double> x(-1, 9);
    for (int i = 0; i < 40; ++i) {
      const drlab::verify::RationalPoint z{Rational(x(rng)), Rational(x(rng))};
      ASSERT_EQ(lfs.query(z).lfs2, drlab::verify::lfs_t_brute_force(lfs, z).lfs2);
      ++compared;
    }
  }
  EXPECT_GT(compared, 500u);
}

// The float filter of LfsT::query: the interval of every feature's squared distance contains
// the exact one, for points on edges (the projection's end cases included), off them, and at
// scales where squares leave the normal doubles; and the filtered query keeps the exact value
// where distances tie (grid cell centres, equidistant from four vertices and four edges).
// LfsT::enclose_squared (theorem-7.2.2's interior knots) contains the exact lfs_T(z)^2, on
// the grid and the spiral at several scales and at dyadic points of every edge, and is narrow
// where the coordinates are not far coarser than lfs_T (the integrations use it only then).
TEST(LfsT, EnclosureContainsTheExactValue) {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<int> k(1, 255);
  std::size_t checked = 0, narrow = 0;
  for (const double scale : {1.0, 0x1p-600, 0x1p480, 3.0}) {
    for (TriMesh m : {grid(3), spiral(12)}) {
      for (auto& p : m.points) p = {p.x * scale, p.y * scale};
      const drlab::verify::LfsT lfs(m);
      for (const auto& [a, b] : lfs.edges()) {
        for (const Rational& t : {Rational(k(rng), 256), Rational(1, 8), Rational(3, 8)}) {
          const auto z = lfs.on_segment(a, b, t);
          const double td = drlab::verify::exact::approx(t);
          namespace ow = drlab::verify::outward;
          const auto& P = m.points[a];
          const auto& Q = m.points[b];
          const drlab::verify::LfsT::ZBox box{ow::point(P.x) + ow::point(td) * (ow::point(Q.x) - ow::point(P.x)),
                                              ow::point(P.y) + ow::point(td) * (ow::point(Q.y) - ow::point(P.y))};
          const auto e = lfs.enclose_squared(box);
          const auto v = lfs.query(z);
          ASSERT_EQ(e.has_value(), v.has_lfs);
          if (!e) continue;
          ASSERT_LE(Rational(e->lo), v.lfs2) << "scale " << scale;
          ASSERT_GE(Rational(e->hi), v.lfs2) << "scale " << scale;
          narrow += e->lo > 0 && e->hi - e->lo <= 1e-12 * e->lo;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 300u);
  EXPECT_GT(narrow, checked / 2);
}

// The same about an origin (ZBox's ox, oy: the box holds z - p, p the edge's end), as
// theorem-7.2.2's interior knots take it: a grid of cell 2^-30 placed at (5, 3), where the
// coordinates' ulps are 2^-50 and the box of z itself cannot be narrow against lfs_T; the box
// about p must contain the exact lfs_T(z)^2 and be narrow (1e-12 relative) at every knot.
TEST(LfsT, EnclosureAboutAnEdgeEndContainsTheExactValueFarFromTheOrigin) {
  namespace ow = drlab::verify::outward;
  TriMesh m = grid(3);
  for (auto& p : m.points) p = {5 + p.x * 0x1p-30, 3 + p.y * 0x1p-30};
  const drlab::verify::LfsT lfs(m);
  std::size_t checked = 0, narrow = 0, narrow_absolute = 0;
  for (const auto& [a, b] : lfs.edges()) {
    for (const Rational& t : {Rational(1, 8), Rational(3, 8), Rational(5, 16), Rational(77, 256)}) {
      const auto& P = m.points[a];
      const auto& Q = m.points[b];
      const double td = drlab::verify::exact::approx(t);
      const ow::Interval T = ow::point(td);
      const drlab::verify::LfsT::ZBox about_p{T * (ow::point(Q.x) - ow::point(P.x)),
                                              T * (ow::point(Q.y) - ow::point(P.y)), P.x, P.y};
      const drlab::verify::LfsT::ZBox absolute{ow::point(P.x) + T * (ow::point(Q.x) - ow::point(P.x)),
                                               ow::point(P.y) + T * (ow::point(Q.y) - ow::point(P.y))};
      const auto v = lfs.query(lfs.on_segment(a, b, t));
      ASSERT_TRUE(v.has_lfs);
      for (const auto* box : {&about_p, &absolute}) {
        const auto e = lfs.enclose_squared(*box);
        ASSERT_TRUE(e.has_value());
        ASSERT_LE(Rational(e->lo), v.lfs2) << "edge " << a << "-" << b << " t " << t;
        ASSERT_GE(Rational(e->hi), v.lfs2) << "edge " << a << "-" << b << " t " << t;
        const bool is_narrow = e->lo > 0 && e->hi - e->lo <= 1e-12 * e->lo;
        (box == &about_p ? narrow : narrow_absolute) += is_narrow;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
  EXPECT_EQ(narrow, checked);
  EXPECT_EQ(narrow_absolute, 0u);  // what the origin is for
}

TEST(LfsT, FilteredQueryEnclosuresContainTheExactDistances) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> k(0, 256);
  std::size_t checked = 0;
  for (const double scale : {1.0, 0x1p-600, 0x1p-1000, 0x1p480, 3.0}) {
    TriMesh m = grid(3);
    for (auto& p : m.points) p = {p.x * scale, p.y * scale};
    const drlab::verify::LfsT lfs(m);
    for (const auto& [a, b] : lfs.edges()) {
      for (const Rational& t : {Rational(0), Rational(1), Rational(k(rng), 256), Rational(1, 3), Rational(-1, 5),
                                Rational(7, 5)}) {
        const auto z = lfs.on_segment(a, b, t);
        const double zx = drlab::verify::exact::approx(z.x), zy = drlab::verify::exact::approx(z.y);
        const drlab::verify::LfsT::ZBox box{{std::nextafter(zx, -HUGE_VAL), std::nextafter(zx, HUGE_VAL)},
                                            {std::nextafter(zy, -HUGE_VAL), std::nextafter(zy, HUGE_VAL)}};
        for (Index v : lfs.vertices()) {
          Rational d2;
          lfs.squared_distance(z, {false, v}, d2);
          const auto e = lfs.squared_distance_enclosure(box, {false, v});
          ASSERT_LE(Rational(e.lo), d2);
          ASSERT_TRUE(e.hi == HUGE_VAL || Rational(e.hi) >= d2);
          ++checked;
        }
        for (Index f = 0; f < lfs.edges().size(); ++f) {
          Rational d2;
          lfs.squared_distance(z, {true, f}, d2);
          const auto e = lfs.squared_distance_enclosure(box, {true, f});
          ASSERT_LE(Rational(e.lo), d2) << "scale " << scale << " edge " << f;
          // (+inf where |b - a|^2 underflows: the perpendicular's quotient is then unbounded)
          ASSERT_TRUE(e.hi == HUGE_VAL || Rational(e.hi) >= d2) << "scale " << scale << " edge " << f;
          ++checked;
        }
        if (t >= 0 && t <= 1) {
          ASSERT_EQ(lfs.query(z).lfs2, drlab::verify::lfs_t_brute_force(lfs, z).lfs2);
        }
      }
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const drlab::verify::RationalPoint c{Rational(scale) * Rational(2 * i + 1, 2), Rational(scale) * Rational(2 * j + 1, 2)};
        const auto fast = lfs.query(c);
        ASSERT_EQ(fast.lfs2, drlab::verify::lfs_t_brute_force(lfs, c).lfs2);
        ASSERT_TRUE(lfs.disjoint(fast.pair[0], fast.pair[1]));
      }
    }
  }
  EXPECT_GT(checked, 5000u);
}

// outward::scaled_squared_distance (the event replay's nearest-point filter) contains the exact
// |a - b|^2 2^(2e), and at the precision floor it separates distances an unscaled square
// cannot (both underflow to [0, 1e-323]).
TEST(Outward, ScaledSquaredDistanceContainsTheExactValueAndSeparatesAtTheFloor) {
  namespace outward = drlab::verify::outward;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const double s : {1.0, 0x1p-1000, 0x1p-60, 0x1p500}) {
    for (int i = 0; i < 200; ++i) {
      const double ax = u(rng) * s, ay = u(rng) * s, bx = u(rng) * s, by = u(rng) * s;
      const int e = -std::ilogb(std::max(std::fabs(ax - bx), std::fabs(ay - by)) + 0x1p-1074);
      const auto d = outward::scaled_squared_distance(ax, ay, bx, by, e);
      const Rational dx = Rational(ax) - Rational(bx), dy = Rational(ay) - Rational(by);
      Rational exact = dx * dx + dy * dy;
      exact *= e >= 0 ? Rational(boost::multiprecision::mpz_int(1) << (2 * e))
                      : Rational(1) / Rational(boost::multiprecision::mpz_int(1) << (-2 * e));
      ASSERT_LE(Rational(d.lo), exact) << s;
      ASSERT_GE(Rational(d.hi), exact) << s;
    }
  }
  // Two points 3 and 5 ulps from x = 1 (distances about 7e-16, squares about 5e-31, fine
  // unscaled); then the same at 2^-1000, where the unscaled squares leave the doubles.
  for (const double s : {1.0, 0x1p-1000}) {
    const double x = s, near = x + 3 * (std::nextafter(x, 2 * x) - x), far = x + 5 * (std::nextafter(x, 2 * x) - x);
    const int e = -std::ilogb(far - x);
    const auto a = outward::scaled_squared_distance(x, 0, near, 0, e);
    const auto b = outward::scaled_squared_distance(x, 0, far, 0, e);
    EXPECT_LT(a.hi, b.lo) << s;
  }
}

TEST(LfsT, ExactValuesOnTheGrid) {
  const TriMesh m = grid(2);
  const drlab::verify::LfsT lfs(m);
  // z = (1/2, 0), the midpoint of the bottom edge (0,0)-(1,0): the two vertices (0,0) and (1,0)
  // are disjoint features 1/2 away, and every feature nearer than 1/2 contains z (only the edge
  // itself): lfs_T(z)^2 = 1/4 exactly.
  const auto v = lfs.query(lfs.on_segment(vt::vertex_at(m, 0, 0), vt::vertex_at(m, 1, 0), Rational(1, 2)));
  EXPECT_EQ(v.lfs2, Rational(1, 4));
  const auto c = lfs.query(drlab::verify::RationalPoint{Rational(1), Rational(1)});
  EXPECT_EQ(c.lfs2, drlab::verify::lfs_t_brute_force(lfs, drlab::verify::RationalPoint{Rational(1), Rational(1)}).lfs2);
}

// The integral's enclosure contains the value computed by hand: on the two stacked unit squares
// below, along the bottom square's top edge lfs_T = delta exactly (the top square's bottom edge
// is delta away, disjoint), so int over half the edge is (1/2)/delta.
TriMesh stacked_squares(double delta) {
  TriMesh m;
  m.first_index = 0;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 1 + delta}, {1, 1 + delta}, {1, 2 + delta}, {0, 2 + delta}};
  m.triangles = {{{0, 1, 2}}, {{0, 2, 3}}, {{4, 5, 6}}, {{4, 6, 7}}};
  return m;
}

TEST(Theorem722, TheIntegralEnclosureContainsTheExactValue) {
  const TriMesh m = stacked_squares(1.0 / 64);
  const drlab::verify::LfsT lfs(m);
  const auto I = drlab::verify::integrate_inverse_lfs_t(
      lfs, 3, 2, Rational(0), Rational(1, 2), [](double lo, double hi) { return hi - lo < 1e-2 * lo; }, 1 << 13);
  EXPECT_LE(I.lo, 32.0);
  EXPECT_GE(I.hi, 32.0);
  EXPECT_LT(I.hi - I.lo, 0.32);
}

// Theorem 7.2.2's shared knots (every vertex and every edge's midpoint) are cached as the first
// half-edge to reach them found them, now mostly as filtered enclosures (about the vertex, or
// about the edge's lower-numbered end for a midpoint, whichever direction asks first): every
// cached enclosure must contain the exact lfs_T(z)^2, and the integrals with the cache must
// meet those without it (two enclosures of one value). On random triangulations, and on a grid
// of cell 2^-30 at (5, 3), where a box about the wrong end or of z itself would not be narrow.
TEST(Theorem722, TheCachedKnotsContainTheExactValuesAndTheIntegralsMeetTheUncachedOnes) {
  std::mt19937_64 rng(29);
  std::vector<TriMesh> meshes{random_rows(rng), random_rows(rng), grid(3)};
  for (auto& p : meshes.back().points) p = {5 + p.x * 0x1p-30, 3 + p.y * 0x1p-30};
  const Rational zero(0), half(1, 2);
  const auto decide = [](double lo, double hi) { return hi - lo <= 1e-2 * lo; };
  std::size_t enclosures = 0, exact = 0, halves = 0;
  for (const TriMesh& m : meshes) {
    const drlab::verify::LfsT lfs(m);
    drlab::verify::LfsTKnotCache cache;
    std::size_t e = 0;
    for (const auto& [u, v] : lfs.edges()) {
      // Every other edge from its higher-numbered end first (theorem-7.2.2 takes the lower
      // first): the midpoint's box is about the lower end whichever direction asks.
      const bool reversed = e++ % 2 == 1;
      for (int dir = 0; dir < 2; ++dir) {
        const Index p = (dir == 0) != reversed ? u : v, q = (dir == 0) != reversed ? v : u;
        const auto with = drlab::verify::integrate_inverse_lfs_t(lfs, p, q, zero, half, decide, 1 << 10, &cache);
        const auto without = drlab::verify::integrate_inverse_lfs_t(lfs, p, q, zero, half, decide, 1 << 10);
        ASSERT_LE(with.lo, without.hi) << p << "-" << q;
        ASSERT_LE(without.lo, with.hi) << p << "-" << q;
        ++halves;
      }
    }
    const auto check = [&](Index a, Index b, const drlab::verify::RationalPoint& z) {
      const auto* k = cache.find(a, b);
      ASSERT_NE(k, nullptr) << a << "-" << b;
      const auto value = lfs.query(z);
      ASSERT_EQ(k->has_lfs, value.has_lfs);
      if (k->exact) {
        EXPECT_EQ(k->lfs2, value.lfs2);
        ++exact;
        return;
      }
      ASSERT_LE(Rational(k->lo2), value.lfs2) << a << "-" << b;
      ASSERT_GE(Rational(k->hi2), value.lfs2) << a << "-" << b;
      ASSERT_LE(k->hi2 - k->lo2, 1e-12 * k->lo2);
      ++enclosures;
    };
    for (const Index v : lfs.vertices()) check(v, v, lfs.on_segment(v, v, zero));
    for (const auto& [a, b] : lfs.edges()) check(a, b, lfs.on_segment(a, b, half));
  }
  EXPECT_GT(halves, 300u);
  EXPECT_GT(enclosures, 200u);  // the filtered path is the one exercised
  std::cout << "cached knots: " << enclosures << " enclosures, " << exact << " exact, over " << halves << " half-edges\n";
}

TEST(Lemma705, HoldsOnTheGridWithEqualityAndTheMeasurementFailsAtALargerAlpha) {
  const TriMesh m = grid(4);
  const auto r = verify(m, {"lemma-7.0.5"});
  const auto& c = find(r, "lemma-7.0.5");
  ASSERT_TRUE(c.details.at("applicable").get<bool>()) << r.to_json().dump(1);
  EXPECT_TRUE(c.passed) << c.summary;
  EXPECT_EQ(c.verdict, drlab::verify::Verdict::Holds) << c.summary;
  EXPECT_NEAR(c.details.at("alpha_deg").get<double>(), 45, 1e-12);
  // Legs 1 and sqrt 2 at 45 degrees: sqrt 2 = 2 cos 45 degrees, the bound exactly. Those pairs have
  // margin exactly 0: no enclosure decides them, the exact equality test does.
  EXPECT_NEAR(c.worst.at("log_ratio_over_bound").get<double>(), 1, 1e-12);
  EXPECT_GT(c.details.at("decided_equal_exactly").get<int>(), 0) << c.details.dump(1);
  EXPECT_GT(c.details.at("decided_by_double").get<int>(), 0) << c.details.dump(1);
  EXPECT_EQ(c.details.at("undecided").get<int>(), 0) << c.details.dump(1);
  EXPECT_EQ(c.details.at("decided_by_double").get<std::size_t>() + c.details.at("decided_equal_exactly").get<std::size_t>() +
                c.details.at("decided_by_mpfr").get<std::size_t>(),
            c.details.at("items").get<std::size_t>());
  EXPECT_FALSE(c.details.contains("within_rounding"));
  EXPECT_FALSE(c.details.contains("log_slack"));
  // At 50 degrees (more than the grid's 45) the claim is false for the grid: the measurement says so.
  const auto bad = drlab::verify::lemma_7_0_5_measure(m, constants::rad(50));
  EXPECT_GT(bad.fails, 0u);
  EXPECT_NE(bad.fail_vertex, drlab::kNoIndex);
}

// No slack: the grid's 45-degree pairs (|e|/|f| = sqrt 2) measured against alpha = pi/4 + delta.
// margin = h_alpha pi/4 - ln(sqrt 2) is about -1.44 delta: delta = 6.94e-12 violates the lemma by
// 1e-11 on the log scale (a factor 1 + 1e-11 in the length ratio, 100 times inside the old 1e-9
// slack), delta = -6.94e-12 holds by 1e-11; and +-6.94e-14 (+-1e-13) is below the double filter's
// error bound, so MPFR decides.
TEST(Lemma705, AViolationBelowOneInAHundredBillionFailsAndAMarginAsSmallHolds) {
  const TriMesh m = grid(4);
  const double quarter_pi = constants::rad(45);
  const auto margin = [](double a) { return constants::h_alpha(a) * constants::kPi / 4 - 0.5 * std::log(2.0); };
  const auto exact = drlab::verify::lemma_7_0_5_measure(m);
  ASSERT_EQ(exact.undecided, 0u);
  ASSERT_EQ(exact.fails, 0u);
  for (const double delta : {6.94e-12, 6.94e-14}) {
    const double over = quarter_pi + delta, under = quarter_pi - delta;
    // A reading, not a decision: the violation is tiny and negative, the other margin positive.
    EXPECT_LT(margin(over), 0);
    EXPECT_GT(margin(over), -1e-10);
    EXPECT_GT(margin(under), 0);
    EXPECT_LT(margin(under), 1e-10);
    const auto bad = drlab::verify::lemma_7_0_5_measure(m, over);
    EXPECT_EQ(bad.undecided, 0u) << delta;
    EXPECT_GT(bad.fails, 0u) << delta;
    EXPECT_NE(bad.fail_vertex, drlab::kNoIndex);
    const auto good = drlab::verify::lemma_7_0_5_measure(m, under);
    EXPECT_EQ(good.undecided, 0u) << delta;
    EXPECT_EQ(good.fails, 0u) << delta;
    // The grid's pairs on the bound (margin 0, decided equal exactly at its own alpha) are its
    // 45-degree pairs with |e|/|f| = sqrt 2, and exactly those fail at alpha + delta.
    EXPECT_EQ(bad.fails, exact.decided_equal_exactly);
    EXPECT_EQ(bad.decided_equal_exactly, 0u);  // a double alpha: no equality test
    if (delta < 1e-12) {
      EXPECT_GT(bad.decided_by_mpfr, 0u);
      EXPECT_GT(good.decided_by_mpfr, 0u);
    }
  }
}

// Chapter VII is about triangulations: a grid with one triangle turned clockwise is not one (the
// complex check fails), and Lemma 7.0.5 is then n/a, naming that hypothesis -- not a pass.
TEST(Lemma705, IsNotApplicableWhereTheMeshIsNotATriangulation) {
  TriMesh m = grid(2);
  std::swap(m.triangles[0].v[1], m.triangles[0].v[2]);
  const auto r = verify(m, {"lemma-7.0.5"});
  const auto& c = find(r, "lemma-7.0.5");
  ASSERT_TRUE(c.verdict.has_value());
  EXPECT_EQ(*c.verdict, drlab::verify::Verdict::NotApplicable) << c.summary;
  EXPECT_EQ(c.unmet.hypothesis, "mesh: triangulation") << c.unmet.requires_;
}

TEST(Lemma705, TheSpiralMeshIsTight) {
  const TriMesh m = spiral(24);
  const auto r = verify(m, {"lemma-7.0.5"});
  const auto& c = find(r, "lemma-7.0.5");
  ASSERT_TRUE(c.details.at("applicable").get<bool>()) << r.to_json().dump(1);
  EXPECT_TRUE(c.passed) << c.summary;
  EXPECT_EQ(c.verdict, drlab::verify::Verdict::Holds) << c.summary;
  EXPECT_EQ(c.details.at("undecided").get<int>(), 0) << c.details.dump(1);
  // |p q_0| / |p q_i| = (2 cos alpha)^i with angle alpha i: every spoke pair is on the bound (up to
  // the rounding of the spiral's points, which MPFR sees).
  EXPECT_GT(c.details.at("decided_by_mpfr").get<int>(), 0) << c.details.dump(1);
  EXPECT_NEAR(c.worst.at("log_ratio_over_bound").get<double>(), 1, 1e-9);
  EXPECT_NEAR(c.details.at("alpha_deg").get<double>(), 180.0 / 24, 1e-9);
}

TEST(Theorem722, HoldsOnTheGridAndTheSpiral) {
  for (const TriMesh& m : {grid(3), spiral(16)}) {
    const auto r = verify(m, {"theorem-7.2.2"});
    const auto& c = find(r, "theorem-7.2.2");
    ASSERT_TRUE(c.details.at("applicable").get<bool>()) << r.to_json().dump(1);
    EXPECT_TRUE(c.passed) << c.summary;
    EXPECT_EQ(c.details.at("undecided"), 0);
    EXPECT_LT(c.worst.at("integral_hi").get<double>(), c.worst.at("bound").get<double>());
    EXPECT_GT(c.worst.at("integral_lo").get<double>(), 0);
  }
}

// A half-edge the time budget leaves unchecked is not a pass: with a budget already spent when
// the check starts (integral_seconds 0) every half-edge is left unchecked and the verdict is
// undecided, not holds -- the claim is about every half-edge (at 10^6 triangles the budget
// ended with 86 % of them unchecked, and the check said holds).
TEST(Theorem722, HalfEdgesLeftUncheckedAtTheTimeBudgetMakeItUndecided) {
  const TriMesh m = grid(3);
  Options o;
  o.constrained = true;
  o.theorems = {"theorem-7.2.2"};
  o.integral_seconds = 0;
  const auto r = drlab::verify::verify_mesh(edges_as_pslg(m), m, o);
  const auto& c = find(r, "theorem-7.2.2");
  ASSERT_TRUE(c.details.at("applicable").get<bool>()) << r.to_json().dump(1);
  EXPECT_GT(c.details.at("unchecked_time_budget").get<int>(), 0) << c.details.dump(1);
  EXPECT_EQ(c.details.at("failures").get<int>(), 0);
  ASSERT_TRUE(c.verdict.has_value());
  EXPECT_EQ(*c.verdict, drlab::verify::Verdict::Undecided) << c.summary;
  EXPECT_FALSE(c.passed);
  EXPECT_NE(c.summary.find("UNDECIDED"), std::string::npos) << c.summary;
}

// Two unit squares delta apart: minimum angle 45 degrees, but not maximal (two boundary loops),
// and along the facing edges lfs_T = delta, so int_p^m 1/lfs_T = 1/(2 delta) = 32 far above
// min{(18), (19)} at 45 degrees (3.71): the measurement breaks the bound, and the check, whose
// hypothesis (maximality, Lemma 7.2.1's fan) fails, says not applicable.
TEST(Theorem722, TheMeasurementBreaksTheBoundOnANonMaximalTriangulationAndTheCheckSaysWhy) {
  const TriMesh m = stacked_squares(1.0 / 64);
  const double bound = std::min(constants::whirl_bound_18(constants::rad(45)), constants::whirl_bound_19(constants::rad(45)));
  const drlab::verify::LfsT lfs(m);
  const auto I = drlab::verify::integrate_inverse_lfs_t(
      lfs, 3, 2, Rational(0), Rational(1, 2), [&](double lo, double) { return lo > bound; }, 1 << 12);
  EXPECT_GT(I.lo, bound);
  const auto r = verify(m, {"theorem-7.2.2"});
  const auto& c = find(r, "theorem-7.2.2");
  EXPECT_FALSE(c.details.at("applicable").get<bool>()) << r.to_json().dump(1);
  EXPECT_TRUE(c.passed);
  EXPECT_NE(c.details.at("hypothesis_not_met").get<std::string>().find("maximal"), std::string::npos);
}

// The spiral's points are transcendental (tan(pi/n) is irrational: Niven), so a mesh of doubles
// is their rounding and Theorem 7.3.2 is measured there, never decided: its certified integrals
// against both bounds, with no verdict.
TEST(Theorem732, IsMeasuredOnTheRoundedSpiralMeshAndTheMeasurementFallsBelowALargerNsBound) {
  const int n = 40;
  const TriMesh m = spiral(n);
  const auto r = verify(m, {"theorem-7.3.2"});
  const auto& c = find(r, "theorem-7.3.2");
  ASSERT_TRUE(c.verdict.has_value());
  EXPECT_TRUE(*c.verdict == drlab::verify::Verdict::Measured) << r.to_json().dump(1);
  EXPECT_TRUE(c.passed) << c.summary;
  EXPECT_NE(c.details.at("hypothesis_not_met").get<std::string>().find("Definition 7.3.1's points"), std::string::npos)
      << c.details.dump(1);
  EXPECT_EQ(c.details.at("failures_theorem"), 0) << c.summary;  // measured: every spoke above both bounds
  EXPECT_EQ(c.details.at("failures_23"), 0) << c.summary;
  EXPECT_EQ(c.details.at("n"), n);
  EXPECT_EQ(c.details.at("items"), n / 2 + 1);
  const double smallest = c.worst.at("integral_lo").get<double>();
  EXPECT_GE(smallest, drlab::verify::spiral_lower_bounds(n).proof_23);
  // The bounds for n = 160 (alpha four times smaller) are above this mesh's integrals: against
  // them the measurement fails -- the check can fail.
  const auto big = drlab::verify::spiral_lower_bounds(160);
  EXPECT_LT(c.worst.at("integral_hi").get<double>(), big.proof_23);
  // Not a spiral mesh: not applicable, and it says why.
  const auto g = verify(grid(2), {"theorem-7.3.2"});
  EXPECT_FALSE(find(g, "theorem-7.3.2").details.at("applicable").get<bool>());
  EXPECT_TRUE(find(g, "theorem-7.3.2").passed);
}

}  // namespace
