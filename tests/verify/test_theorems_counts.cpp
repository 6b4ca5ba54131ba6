// The count, angle and Mitchell checks of verify/theorems/theorems_counts.h: each holds on a mesh that
// meets its claim, fails on a hand-built mesh that breaks exactly its bound (the others still
// hold), comes close to its bound on a tight example, and is not applicable without its
// hypotheses. Meshes are square grids with "/" diagonals (mesh_builders.h), never the engine's.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/verify/mesh_builders.h"
#include "verify/hypotheses/constants.h"
#include "verify/theorems/theorems.h"
#include "verify/theorems/theorems_counts.h"
#include "verify/registry.h"
#include "verify/verify.h"

namespace {

using drlab::Pslg;
using drlab::TriMesh;
using drlab::verify::CheckResult;
using drlab::verify::Options;
using drlab::verify::Report;
namespace T = drlab::verify::testing;

const CheckResult& find(const Report& r, const std::string& name) {
  const auto* c = r.find(name);
  if (c == nullptr) throw std::logic_error("no check " + name);
  return *c;
}

// The square [0, s]^2 as four input segments, meshed by an n x n grid of cells (w x h cells
// when the grid is stretched: then the square is [0, n w] x [0, n h]).
struct Grid {
  Pslg input;
  TriMesh mesh;
};
Grid grid(int n, double w = 1, double h = 1) {
  std::vector<T::Row> rows;
  std::vector<double> xs;
  for (int i = 0; i <= n; ++i) xs.push_back(i * w);
  for (int j = 0; j <= n; ++j) rows.push_back({j * h, xs});
  Grid g;
  g.mesh = T::row_mesh(rows);
  T::PslgBuilder b;
  b.polygon({{0, 0}, {n * w, 0}, {n * w, n * h}, {0, n * h}});
  g.input = b.g;
  return g;
}

// The checks of this file and Lemma 2.5.6 (not Chapter VII's, which cost seconds on a 72 x 72 grid).
Report verify_with(const Grid& g, Options o) {
  o.theorems = {"lemma-2.5.6",           "corollary-2.5.7", "corollary-5.6.1-counts",
                "corollary-5.6.1-angles", "corollary-5.5.4", "mitchell-11"};
  return drlab::verify::verify_mesh(g.input, g.mesh, o);
}

// Corollary 2.5.7 (1) on the unit square (θ* = 90°, d = 2), read at θ* ∧ π/3 (Definition
// 2.5.3's ρ >= 1, verify/hypotheses/constants.cpp): Theorem 3.2.7's ρ = 1, β = 5 and Theorem 3.3.8's
// ρ = 1, β = 1 + 5.62 both apply, the first gives the smaller factor. At κ = 5°:
// C₂ = (1 + 12 sin κ)/(1 − 2√2 sin κ) = 2.715, C₁ = 1 + √2 C₂ = 4.840, factor
// 2(2(β + C₁) + 3)²/π = 327.5, and ∫ lfs⁻² = 8(1 - ln 2) = 2.455 (test_integrals): the bound is
// 804 Steiner points. A 6 x 6 grid has 45 (passes), a 30 x 30 one 957 (fails: too many points
// for the theorem, whatever the run).
TEST(TheoremCounts, Corollary257BoundsTheSteinerPointsOfTheSquare) {
  Options o;
  o.kappa_deg = 5;
  o.engine = "ruppert";  // Corollary 2.5.7 is the Delaunay Refinement Algorithm's (section 2.3)
  const double sk = std::sin(5 * M_PI / 180);
  const double c2 = (1 + 2 * (5 + 1) * sk) / (1 - 2 * std::sqrt(2.0) * sk);
  const double c1 = 1 + std::sqrt(2.0) * c2;
  const double factor = 2 * std::pow(2 * (5 + c1) + 3, 2) / M_PI;
  {
    const Grid g = grid(6);
    const Report r = verify_with(g, o);
    const auto& c = find(r, "corollary-2.5.7");
    ASSERT_TRUE(c.details.at("applicable").get<bool>()) << c.summary;
    EXPECT_TRUE(c.passed) << c.summary;
    EXPECT_EQ(c.details.at("steiner_points"), 45);
    EXPECT_NEAR(c.details.at("factor").get<double>(), factor, 1e-9 * factor);
  }
  {
    const Grid g = grid(30);
    const Report r = verify_with(g, o);
    const auto& c = find(r, "corollary-2.5.7");
    EXPECT_EQ(c.details.at("steiner_points"), 957);
    EXPECT_GT(957, factor * 8 * (1 - std::log(2.0)));
    EXPECT_FALSE(c.passed) << c.summary;
    EXPECT_EQ(c.details.at("verdict"), "fails");
    EXPECT_TRUE(find(r, "mitchell-11").passed);  // only the count's bound is broken
    EXPECT_TRUE(find(r, "lemma-2.5.6").passed);
  }
  // Without κ the corollary is about no known run: not applicable, vacuously passing.
  const Report r = verify_with(grid(12), Options{});
  EXPECT_FALSE(find(r, "corollary-2.5.7").details.at("applicable").get<bool>());
  EXPECT_TRUE(find(r, "corollary-2.5.7").passed);
}

// Corollary 5.6.1 (7) on the unit square at κ̂ = 20°: μ = 4η(1 + 1/sin 90°), η = 1 + √2/(1 - 2 sin 20°),
// and ∫_S lfs⁻¹ = 8 ln 2. An n x n grid has 4(n - 1) midpoints and (n - 1)² circumcenters: at
// n = 60 the midpoints are close to their bound and hold; at n = 72 they exceed it while the
// circumcenters stay below (8): exactly (7) fails.
TEST(TheoremCounts, Corollary561MidpointBoundIsTightOnAFineGridAndBreaksOnAFiner) {
  namespace K = drlab::verify::constants;
  const double mu = *K::mu_5_4_3(M_PI / 2, K::rad(20));
  const double bound_m = 1.02 * (mu + 1) * 8 * std::log(2.0);
  const double bound_t = (2 * mu + 3) * (2 * mu + 3) / M_PI * 8 * (1 - std::log(2.0));
  ASSERT_LT(4 * 59, bound_m);
  ASSERT_GT(4 * 71, bound_m * 1.03);
  ASSERT_LT(71 * 71, bound_t);
  Options o;
  o.kappa_hat_deg = 20;
  o.engine = "adaptive";  // (7), (8) are the Adaptive Delaunay Refinement Algorithm's
  {
    const Report r = verify_with(grid(60), o);
    const auto& c = find(r, "corollary-5.6.1-counts");
    ASSERT_TRUE(c.details.at("applicable").get<bool>()) << c.summary;
    EXPECT_TRUE(c.passed) << c.summary;
    EXPECT_EQ(c.details.at("midpoints").at("count"), 4 * 59);
    EXPECT_GT(c.worst.at("midpoints_over_bound").get<double>(), 0.85);  // tight
  }
  {
    const Report r = verify_with(grid(72), o);
    const auto& c = find(r, "corollary-5.6.1-counts");
    EXPECT_FALSE(c.passed) << c.summary;
    EXPECT_EQ(c.details.at("midpoints").at("verdict"), "fails");
    EXPECT_EQ(c.details.at("circumcenters").at("verdict"), "holds");
  }
}

// A grid of 0.3 x 1 cells on the square [0, 3]^2: conforming Delaunay (the subsegments' discs are
// empty), Assumption 5.4.1 holds (equal sides), and its smallest angle arctan 0.3 = 16.7° is below
// Corollary 5.6.1's α = min{20°, 30°}: the angle check fails, Corollary 5.5.4's maximum (140°)
// holds. The square grid has 45° and passes both.
TEST(TheoremCounts, Corollary561AnglesFailBelowAlphaAndCorollary554Holds) {
  Options o;
  o.kappa_hat_deg = 20;
  o.engine = "adaptive";  // Corollary 5.6.1 is the Adaptive Delaunay Refinement Algorithm's
  // 10 x 3 cells of 0.3 x 1 make the square [0, 3] x [0, 3].
  std::vector<T::Row> rows;
  std::vector<double> xs;
  for (int i = 0; i <= 10; ++i) xs.push_back(i * 0.3);
  xs.back() = 3;
  for (int j = 0; j <= 3; ++j) rows.push_back({static_cast<double>(j), xs});
  Grid g;
  g.mesh = T::row_mesh(rows);
  T::PslgBuilder b;
  b.polygon({{0, 0}, {3, 0}, {3, 3}, {0, 3}});
  g.input = b.g;
  const Report r = verify_with(g, o);
  ASSERT_TRUE(find(r, "delaunay").passed) << find(r, "delaunay").summary;
  const auto& a = find(r, "corollary-5.6.1-angles");
  ASSERT_TRUE(a.details.at("applicable").get<bool>()) << a.summary;
  EXPECT_FALSE(a.passed) << a.summary;
  EXPECT_GT(a.details.at("below_min").get<int>(), 0);
  EXPECT_EQ(a.details.at("above_max"), 0);
  EXPECT_NEAR(a.worst.at("min_angle_deg").get<double>(), std::atan(0.3) * 180 / M_PI, 1e-9);
  EXPECT_TRUE(find(r, "corollary-5.5.4").passed);
  const Report ok = verify_with(grid(4), o);
  EXPECT_TRUE(find(ok, "corollary-5.6.1-angles").passed) << find(ok, "corollary-5.6.1-angles").summary;
}

// The maximum-angle and Mitchell claims are theorems about every valid mesh, so no valid mesh
// breaks them; their measurements are shown to fail by giving the checks a TheoremInput whose
// basic checks are declared passed: a triangle with a 152° angle (Corollary 5.5.4's 140° broken)
// and a 3-vertex "mesh" of an input with a tiny feature (∫ lfs⁻² huge against 3 (21.5/α + 11.9)).
drlab::verify::Report passing_basics() {
  Report r;
  for (const char* n : {"complex", "delaunay", "conformality", "angles", "holes"}) {
    CheckResult c;
    c.name = n;
    c.passed = true;
    // The meshes below are their inputs' own triangles: no chain vertex, so none off a segment.
    if (std::string(n) == "conformality") c.details = drlab::verify::Json{{"chain_vertices_off_segment", 0}};
    r.checks.push_back(c);
  }
  return r;
}

TEST(TheoremCounts, MaximumAngleAndMitchellMeasurementsFailWhereTheirClaimsAreBroken) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {0.5, 0.13}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  TriMesh m;
  m.points = g.points;
  m.triangles = {{{0, 1, 2}}};
  m.segments = g.segments;
  Options o;
  o.kappa_hat_deg = 20;
  const Report basic = passing_basics();
  const drlab::verify::LfsIndex lfs(g);
  const std::vector<drlab::Index> on(3, drlab::kNoIndex);
  drlab::verify::IntegralCache integrals(g, lfs, {});
  const drlab::verify::TheoremInput in{g, m, basic, o, lfs, on, integrals};
  const CheckResult c = drlab::verify::run_check(*drlab::verify::find_check("corollary-5.5.4"), in);
  EXPECT_FALSE(c.passed) << c.summary;
  EXPECT_EQ(c.details.at("above_max"), 1);
  EXPECT_NEAR(c.worst.at("max_angle_deg").get<double>(), 2 * std::atan(0.5 / 0.13) * 180 / M_PI, 1e-9);

  // A triangle with 21 x 21 free input points 0.015 apart inside it, which the "mesh" (the
  // triangle alone) ignores: lfs is about the spacing there, so ∫ lfs⁻² is in the hundreds
  // against 3 (21.5/α + 11.9) ≈ 100.
  Pslg h;
  h.points = {{0, 0}, {1, 0}, {0.5, 0.8}};
  h.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 20; ++j) h.points.push_back({0.35 + 0.015 * i, 0.05 + 0.015 * j});
  }
  TriMesh mh;
  mh.points = {h.points[0], h.points[1], h.points[2]};
  mh.triangles = {{{0, 1, 2}}};
  const drlab::verify::LfsIndex lh(h);
  drlab::verify::IntegralCache ih(h, lh, {});
  const drlab::verify::TheoremInput hin{h, mh, basic, Options{}, lh, on, ih};
  const CheckResult mc = drlab::verify::run_check(*drlab::verify::find_check("mitchell-11"), hin);
  EXPECT_FALSE(mc.passed) << mc.summary;
  EXPECT_EQ(mc.details.at("verdict"), "fails");
}

// Mitchell's Theorem 11's two sides bracket the true left side |P'| (21.5/alpha + 11.9) of the
// true alpha: on a grid alpha = pi/4 exactly, so the true side is n (86/pi + 11.9), and with
// 3.14159265358979323846 < pi < 3.14159265358979323847 the check's "left_side" (the holds side)
// must be below it and "left_side_upper" (the fails side) above. Before, alpha was read in double
// and lowered by 1e-12 relative for both: the holds side was then ~2.7e-11 n too high (lenient).
TEST(TheoremCounts, Mitchell11BracketsTheTrueLeftSideFromBothSides) {
  using drlab::verify::Rational;
  const Grid g = grid(6);
  const Report r = verify_with(g, Options{});
  const auto& c = find(r, "mitchell-11");
  ASSERT_TRUE(c.details.at("applicable").get<bool>()) << c.summary;
  EXPECT_TRUE(c.passed) << c.summary;
  const Rational n(static_cast<long long>(g.mesh.points.size()));
  const Rational pi_lo("314159265358979323846/100000000000000000000"),
      pi_hi("314159265358979323847/100000000000000000000");
  const Rational true_lower = n * (Rational(86) / pi_hi + Rational(119, 10));
  const Rational true_upper = n * (Rational(86) / pi_lo + Rational(119, 10));
  const double lhs = c.details.at("left_side").get<double>(), rhs = c.details.at("left_side_upper").get<double>();
  EXPECT_LE(Rational(lhs), true_lower) << lhs;
  EXPECT_GE(Rational(rhs), true_upper) << rhs;
  EXPECT_LT(rhs - lhs, 1e-12 * lhs);  // and tight
  const auto alpha = c.details.at("alpha_rad_enclosure");
  EXPECT_LE(alpha.at(0).get<double>(), M_PI / 4);
  EXPECT_GE(alpha.at(1).get<double>(), M_PI / 4);
  // The two-sided bracketing itself: alpha's upper end for the holds side, lower for the fails side.
  const auto s = drlab::verify::mitchell_11_sides(10, 0.5, 0.5 * (1 + 1e-9));
  EXPECT_LE(s.lhs, 10 * (21.5 / (0.5 * (1 + 1e-9)) + 11.9));
  EXPECT_GT(s.rhs, 10 * (21.5 / 0.5 + 11.9));
  EXPECT_GT(s.rhs - s.lhs, 10 * 43 * 0.9e-9);
}

// Section 7.4's ζ(α) for Ruppert's algorithm, on the unit square (θ* = 90°, non-acute) at
// κ = α = 8°. Of the three certified lower bounds on any conforming mesh with angles >= 8°
// (|P| = 4, ∫_S lfs⁻¹/(6 W(α)) = 8 ln 2/(6 W) ≈ 0.03, ∫ lfs⁻²/(21.5/α + 11.9) ≈ 0.015) the
// input's four corners win, so the check certifies |P'| <= 4 ζ exactly: the largest grid
// with (n + 1)² <= 4 ζ holds and the next one is not certified. ζ is computed here from the
// section's formulas, independently of verify/hypotheses/constants.cpp's.
TEST(TheoremCounts, Section74CertifiesRuppertsOptimalityUpToFourZetaVerticesOnTheSquare) {
  const double a = 8 * M_PI / 180;
  const double h = std::log(2 * std::cos(a)) / a;
  const double w = std::log(1.5) + h * M_PI + std::sqrt(h * h + 1) * (std::log(h + 1 / h) - std::log(2 * std::sin(std::log(3.0) / 8)));
  const double den = 1 - 2 * std::sqrt(2.0) * std::sin(a);
  const double ct = (1 + 2 * std::sin(a)) / den, cs = (1 + std::sqrt(2.0)) / den;
  const double zeta_m = 6 / (2 * std::log(1 + 1 / (2 * (cs + 1)))) * w;
  const double zeta_t = (2 * ct + 3) * (2 * ct + 3) / M_PI * (21.5 / a + 11.9);
  const double zeta = 1 + zeta_m + zeta_t;
  ASSERT_GT(zeta_m, 900);   // Figure 37: ζ_m below 1000 between 8° and 16°
  ASSERT_LT(zeta_m, 1000);
  const int n = static_cast<int>(std::floor(std::sqrt(4 * zeta))) - 1;  // (n + 1)² <= 4 ζ < (n + 2)²
  Options o;
  o.kappa_deg = 8;
  o.engine = "ruppert";
  o.theorems = {"section-7.4-optimality"};
  {
    const Grid g = grid(n);
    const Report r = drlab::verify::verify_mesh(g.input, g.mesh, o);
    const auto& c = find(r, "section-7.4-optimality");
    ASSERT_TRUE(c.details.at("applicable").get<bool>()) << c.summary;
    EXPECT_TRUE(c.passed) << c.summary;
    EXPECT_NEAR(c.details.at("thesis").at("zeta").get<double>(), zeta, 1e-9 * zeta);
    EXPECT_NEAR(c.details.at("thesis").at("zeta_m").get<double>(), zeta_m, 1e-9 * zeta_m);
    EXPECT_EQ(c.details.at("lower_bounds_on_any_conforming_mesh").at("best").get<double>(), 4);
    // A lower bound from the integral's lower enclosure, at the coarsest gap (upper <= 9 x lower).
    const double seg = c.details.at("lower_bounds_on_any_conforming_mesh").at("segments_corollary_7_2_3").get<double>();
    EXPECT_LE(seg, 8 * std::log(2.0) / (6 * w));
    EXPECT_GE(seg, 8 * std::log(2.0) / (6 * w) / 9);
    EXPECT_EQ(c.worst.at("empirical_constant").get<double>(), (n + 1) * (n + 1) / 4.0);
    EXPECT_EQ(c.details.at("counts").at("circumcenters"), (n - 1) * (n - 1));
  }
  {
    const Grid g = grid(n + 1);
    const Report r = drlab::verify::verify_mesh(g.input, g.mesh, o);
    const auto& c = find(r, "section-7.4-optimality");
    EXPECT_FALSE(c.passed) << c.summary;
    EXPECT_EQ(c.details.at("verdict"), "not certified");
    EXPECT_GT(c.worst.at("ratio").get<double>(), 1);
    // |P'| > 4 zeta refutes nothing (4 is only a lower bound on |P''|): undecided, with the
    // reason, and the report does not fail.
    ASSERT_TRUE(c.verdict.has_value());
    EXPECT_EQ(*c.verdict, drlab::verify::Verdict::Undecided) << c.summary;
    EXPECT_EQ(c.summary.rfind("undecided: not certified", 0), 0u) << c.summary;
    EXPECT_NE(c.summary.find("nothing is refuted"), std::string::npos) << c.summary;
    EXPECT_FALSE(r.failed());
  }
  // Another engine's output, an acute input, or kappa past 20.7 degrees: not about this theorem.
  Options other = o;
  other.engine = "adaptive";
  EXPECT_FALSE(find(drlab::verify::verify_mesh(grid(4).input, grid(4).mesh, other), "section-7.4-optimality")
                   .details.at("applicable").get<bool>());
  other = o;
  other.kappa_deg = 21;
  EXPECT_FALSE(find(drlab::verify::verify_mesh(grid(4).input, grid(4).mesh, other), "section-7.4-optimality")
                   .details.at("applicable").get<bool>());
  // Acute input: n/a naming theta*, decided from the exact sign of the smallest angle's dot
  // product, not from its reading in degrees. A right isosceles triangle (45 degrees), and a
  // quadrilateral whose corner at (1e-17, 1) is acute by about 1e-17 rad, which reads as
  // exactly 90.0 degrees (its Delaunay diagonal is (1, 0)-(1e-17, 1)).
  {
    Pslg t;
    t.points = {{0, 0}, {1, 0}, {0, 1}};
    t.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
    TriMesh tm;
    tm.points = t.points;
    tm.triangles = {{{0, 1, 2}}};
    Pslg q;
    q.points = {{0, 0}, {1, 0}, {1, 1}, {1e-17, 1}};
    q.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
    TriMesh qm;
    qm.points = q.points;
    qm.triangles = {{{0, 1, 3}}, {{1, 2, 3}}};
    for (const auto& [in, mesh] : {std::pair{t, tm}, std::pair{q, qm}}) {
      const Report r = drlab::verify::verify_mesh(in, mesh, o);
      for (const char* basic : {"complex", "delaunay", "conformality", "holes"}) {
        ASSERT_TRUE(find(r, basic).passed) << basic << ": " << find(r, basic).summary;
      }
      const auto& c = find(r, "section-7.4-optimality");
      ASSERT_TRUE(c.verdict.has_value());
      EXPECT_EQ(*c.verdict, drlab::verify::Verdict::NotApplicable) << c.summary;
      EXPECT_EQ(c.unmet.hypothesis, "theta*") << c.unmet.to_json().dump();
    }
  }
  // kappa < arcsin(1/(2 sqrt 2)) decided exactly at the limit's own doubles: the double above it
  // is outside (n/a, naming kappa), the double below inside (a verdict or undecided, never n/a).
  const double limit = std::asin(1 / (2 * std::sqrt(2.0))) * 180 / M_PI;
  for (const double k : {std::nextafter(limit, 0.0), limit, std::nextafter(limit, 90.0)}) {
    other = o;
    other.kappa_deg = k;
    const Report rk = drlab::verify::verify_mesh(grid(4).input, grid(4).mesh, other);
    const auto& c = find(rk, "section-7.4-optimality");
    ASSERT_TRUE(c.verdict.has_value());
    if (k > limit) {
      EXPECT_TRUE(*c.verdict == drlab::verify::Verdict::NotApplicable) << c.summary;
      EXPECT_EQ(c.unmet.hypothesis, "kappa") << c.unmet.to_json().dump();
    } else if (k < limit) {
      EXPECT_FALSE(*c.verdict == drlab::verify::Verdict::NotApplicable) << c.summary;
    }
  }
}

// Corollary 5.7.3 with section 5.8's ζ(θ*): the square "augmented" by itself (it conforms to
// Assumption 5.4.1) under fsa's γ = (5 + √13)/2 (Claim 4.2.3's (3 + √13)/2 is false:
// verify/hypotheses/constants.h), κ̂ = 20°. Every number is recomputed here:
// θ* = 90° read as 60°, η = 1 + √2/(1 − 2 sin κ̂), μ = (2γ + 1)(η + 3η/sin θ*), α = min(κ̂,
// arctan(sin θ*/(2 − cos θ*))) = 20°. ζ is in the millions, so a grid holds; without the
// augmenter or with bra's γ = 5 the numbers change as the lemmas say.
TEST(TheoremCounts, Corollary573OptimalityUsesTheAugmentersGammaAndTheInputsThetaStar) {
  const double k = 20 * M_PI / 180, t = M_PI / 3;
  const double eta = 1 + std::sqrt(2.0) / (1 - 2 * std::sin(k));
  const auto mu_of = [&](double gamma) { return (2 * gamma + 1) * (eta + 3 * eta / std::sin(t)); };
  const double h = std::log(2 * std::cos(k)) / k;
  const double w = std::log(1.5) + h * M_PI + std::sqrt(h * h + 1) * (std::log(h + 1 / h) - std::log(2 * std::sin(std::log(3.0) / 8)));
  const Grid g = grid(10);
  Options o;
  o.kappa_hat_deg = 20;
  o.engine = "adaptive";
  o.augmented = &g.input;
  o.augmenter = "fsa";
  o.theorems = {"corollary-5.7.3-optimality"};
  for (const char* aug : {"fsa", "bra-all"}) {
    o.augmenter = aug;
    const double mu = mu_of(std::string(aug) == "fsa" ? (5 + std::sqrt(13.0)) / 2 : 5);
    const double zeta_m = 1.02 * (mu + 1) * 6 * w, zeta_t = (2 * mu + 3) * (2 * mu + 3) / M_PI * (21.5 / k + 11.9);
    const Report r = drlab::verify::verify_mesh(g.input, g.mesh, o);
    const auto& c = find(r, "corollary-5.7.3-optimality");
    ASSERT_TRUE(c.details.at("applicable").get<bool>()) << c.summary;
    EXPECT_TRUE(c.passed) << c.summary;
    EXPECT_NEAR(c.details.at("mu").get<double>(), mu, 1e-9 * mu);
    EXPECT_NEAR(c.details.at("thesis").at("zeta").get<double>(), 1 + zeta_m + zeta_t, 1e-9 * zeta_t);
    EXPECT_NEAR(c.details.at("alpha_deg").get<double>(), 20, 1e-9);
    EXPECT_EQ(c.worst.at("empirical_constant").get<double>(), 121 / 4.0);
  }
  Options none = o;
  none.augmented = nullptr;
  none.augmenter.clear();
  EXPECT_FALSE(find(drlab::verify::verify_mesh(g.input, g.mesh, none), "corollary-5.7.3-optimality")
                   .details.at("applicable").get<bool>());
  Options ruppert = o;
  ruppert.engine = "ruppert";
  EXPECT_FALSE(find(drlab::verify::verify_mesh(g.input, g.mesh, ruppert), "corollary-5.7.3-optimality")
                   .details.at("applicable").get<bool>());
}

}  // namespace

namespace drlab::verify {
namespace {

// Each count and angle corollary decides only for the algorithm the thesis states it for (issue
// 22, requirement 4): on the 30 x 30 grid, whose 957 Steiner points break Corollary 2.5.7's bound,
// a ruppert run FAILS and a ruppert-shells run is measured (no verdict, the engine named as the
// unmet hypothesis); Corollary 5.6.1's counts are measured on miller and adaptive-shells; its
// angle bounds are stated alike by Corollaries 6.1.6 (adaptive-shells, Assumption 2.2.1) and
// 6.2.4 (miller, Assumption 5.4.1) and are n/a for ruppert.
TEST(TheoremCounts, TheCountCorollariesDecideOnlyForTheirAlgorithm) {
  const Grid g = grid(30, 0.1, 0.1);
  const auto run = [&](const char* engine, bool kappa_hat) {
    Options o;
    o.engine = engine;
    if (kappa_hat) o.kappa_hat_deg = 20;
    else o.kappa_deg = 5;
    return verify_with(g, o);
  };
  const Report ruppert = run("ruppert", false);
  EXPECT_EQ(find(ruppert, "corollary-2.5.7").verdict, Verdict::Fails) << find(ruppert, "corollary-2.5.7").summary;
  EXPECT_EQ(find(ruppert, "corollary-5.6.1-angles").verdict, Verdict::NotApplicable);
  const Report shells = run("ruppert-shells", false);
  const CheckResult& c257 = find(shells, "corollary-2.5.7");
  EXPECT_EQ(c257.verdict, Verdict::Measured) << c257.summary;
  EXPECT_EQ(c257.unmet.hypothesis, "engine");
  EXPECT_EQ(c257.details.at("verdict_if_applicable"), "fails");
  EXPECT_FALSE(c257.details.contains("verdict"));  // no field of a measured check reads as a verdict
  for (const char* engine : {"miller", "adaptive-shells"}) {
    const Report r = run(engine, true);
    const CheckResult& counts = find(r, "corollary-5.6.1-counts");
    EXPECT_EQ(counts.verdict, Verdict::Measured) << engine << ": " << counts.summary;
    const CheckResult& angles = find(r, "corollary-5.6.1-angles");
    EXPECT_NE(angles.verdict, Verdict::NotApplicable) << engine << ": " << angles.summary;
    EXPECT_EQ(angles.details.at("corollary"),
              std::string(engine) == "miller" ? "Corollary 6.2.4" : "Corollary 6.1.6");
  }
  const Report adaptive = run("adaptive", true);
  EXPECT_NE(find(adaptive, "corollary-5.6.1-counts").verdict, Verdict::Measured);
  EXPECT_EQ(find(adaptive, "corollary-5.6.1-angles").details.at("corollary"), "Corollary 5.6.1");
}

}  // namespace
}  // namespace drlab::verify
