// Theorem checks on finished meshes (verify/theorems/theorems.h): each passes on a mesh that meets its
// hypotheses, reports itself not applicable (and passes vacuously) where a hypothesis fails,
// and its measurement fails on a configuration that breaks the claim.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

#include "verify/exact.h"
#include "verify/lfs/lfs.h"

#include "verify/theorems/theorems.h"
#include "verify/verify.h"

namespace {

using drlab::Pslg;
using drlab::TriMesh;
using drlab::verify::Options;
using drlab::verify::Rational;

const drlab::verify::CheckResult& find(const drlab::verify::Report& r, const std::string& name) {
  const auto* c = r.find(name);
  if (c == nullptr) throw std::logic_error("no check " + name);
  return *c;
}

// The unit square as input, and its mesh of two triangles (a conforming Delaunay mesh).
std::pair<Pslg, TriMesh> unit_square_mesh() {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  TriMesh m;
  m.points = g.points;
  m.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
  m.segments = g.segments;
  return {g, m};
}

TEST(Theorems, Lemma256HoldsOnAConformingDelaunayMeshOfTheSquare) {
  const auto [g, m] = unit_square_mesh();
  Options o;
  o.theorems = {"output"};
  const drlab::verify::Report r = drlab::verify::verify_mesh(g, m, o);
  ASSERT_TRUE(r.passed()) << r.to_json().dump(1);
  const auto& c = find(r, "lemma-2.5.6");
  EXPECT_TRUE(c.details.at("applicable").get<bool>());
  EXPECT_EQ(c.details.at("items"), 4);
  // Each corner: the nearest vertex is 1 away and d1 = 1, so |p - q|^2 / (2 d1^2) = 1/2.
  EXPECT_EQ(c.worst.at("ratio_exact"), "1/2");
}

// lemma_2_5_6_ratios decides most points with double enclosures and computes exactly only
// where they do not decide: it must give what the plain exact computation gives — the same
// items, the same count above the bound, the same worst ratio (exactly) at the same point and
// neighbour — here on random points around a PSLG, with points exactly on its segments (named
// as on them, as for a mesh), one ulp off a segment (not named), at its vertices, and a
// cluster of near-coincident points.
TEST(Theorems, Lemma256RatiosEqualTheExactReference) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 4; ++trial) {
    Pslg g;
    g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.4, 0.55}, {0.6, 0.5}};
    g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}, {4, 5, 0}};
    std::vector<drlab::Point2> pts = g.points;
    std::vector<drlab::Index> on(pts.size(), drlab::kNoIndex);
    for (int i = 0; i < 40 + 20 * trial; ++i) {
      pts.push_back({u(rng), u(rng)});
      on.push_back(drlab::kNoIndex);
    }
    for (int i = 0; i < 10; ++i) {
      pts.push_back({u(rng), 0.0});  // on the bottom side, named
      on.push_back(0);
      pts.push_back({1.0, u(rng)});  // on the right side, not named
      on.push_back(drlab::kNoIndex);
      pts.push_back({u(rng), std::nextafter(1.0, 2.0)});  // one ulp above the top side
      on.push_back(drlab::kNoIndex);
    }
    for (int i = 0; i < 5; ++i) {
      pts.push_back({0.25 + i * 0x1p-40, 0.75});  // near-coincident
      on.push_back(drlab::kNoIndex);
    }
    const drlab::verify::LfsIndex lfs(g);
    const auto got = drlab::verify::lemma_2_5_6_ratios(pts, lfs, on);
    // The reference: exact d1 from the exact query, nearest point by brute force (lowest index
    // on ties), exact ratio, first point first on ties.
    drlab::verify::NearestNeighbourRatio want;
    Rational d2, best;
    for (drlab::Index p = 0; p < pts.size(); ++p) {
      const drlab::verify::Feature seg{true, on[p]};
      const drlab::verify::LfsValue v = lfs.query(pts[p], on[p] == drlab::kNoIndex ? nullptr : &seg);
      if (!v.has_d1) continue;
      drlab::Index q = drlab::kNoIndex;
      for (drlab::Index k = 0; k < pts.size(); ++k) {
        if (k == p) continue;
        drlab::verify::exact::squared_distance(pts[p], pts[k], d2);
        if (q == drlab::kNoIndex || d2 < best) best = d2, q = k;
      }
      ++want.items;
      const Rational ratio = best / (2 * v.d1_2);
      if (ratio > 1) ++want.above_bound;
      if (ratio > want.worst) want.worst = ratio, want.worst_point = p, want.worst_neighbour = q;
    }
    EXPECT_EQ(got.items, want.items) << trial;
    EXPECT_EQ(got.above_bound, want.above_bound) << trial;
    EXPECT_GT(want.above_bound, 0u) << trial;  // the random points break the claim somewhere
    EXPECT_EQ(got.worst, want.worst) << trial;
    EXPECT_EQ(got.worst_point, want.worst_point) << trial;
    EXPECT_EQ(got.worst_neighbour, want.worst_neighbour) << trial;
  }
}

// The theorem checks give the same report on one thread and on two (run_theorem_checks runs
// the integral checks in one thread in table order): every check, every value.
TEST(Theorems, OneThreadAndTwoGiveTheSameReport) {
  const auto [g, m] = unit_square_mesh();
  Options o;
  o.theorems = {"output"};
  o.kappa_deg = 20;
  o.kappa_hat_deg = 20;
  o.threads = 1;
  // Without the "seconds" the integrals report (wall clock, as the report's timings_s).
  const auto without_seconds = [](drlab::verify::Json j) {
    const auto strip = [](auto& self, drlab::verify::Json& x) -> void {
      if (x.is_object()) {
        x.erase("seconds");
        for (auto& [k, v] : x.items()) self(self, v);
      } else if (x.is_array()) {
        for (auto& v : x) self(self, v);
      }
    };
    strip(strip, j);
    return j;
  };
  const auto one = without_seconds(drlab::verify::verify_mesh(g, m, o).to_json());
  o.threads = 2;
  const auto two = without_seconds(drlab::verify::verify_mesh(g, m, o).to_json());
  ASSERT_EQ(one.at("checks").size(), two.at("checks").size());
  for (std::size_t i = 0; i < one.at("checks").size(); ++i) {
    EXPECT_EQ(one.at("checks")[i].dump(), two.at("checks")[i].dump());
  }
  EXPECT_EQ(one.at("setup").at("options"), two.at("setup").at("options"));
  EXPECT_EQ(one.at("checks").size(), 5 + drlab::verify::theorem_checks().size());
  // The integral checks were applicable and read an integral (not a vacuous pass).
  bool integrated = false;
  for (const auto& c : one.at("checks")) {
    integrated |= c.at("name") == "mitchell-11" && c.at("details").at("applicable").get<bool>();
  }
  EXPECT_TRUE(integrated);
}

// A free input point 1/8 above a segment's midpoint: its d1 is 1/8 (the segment) while its
// nearest other point is an endpoint sqrt(17/64) away, so the ratio is 17/2 > 1: the
// measurement fails. The lemma does not apply (the point lies in the segment's diametral
// circle), so on a mesh the check says so and passes vacuously.
TEST(Theorems, Lemma256MeasurementFailsWhereItsClaimIsBrokenAndTheCheckSaysNotApplicable) {
  Pslg h;
  h.points = {{0, 0}, {1, 0}, {0.5, 0.125}};
  h.segments = {{0, 1, 0}};
  const drlab::verify::LfsIndex lfs_h(h);
  const auto bad = drlab::verify::lemma_2_5_6_ratios(h.points, lfs_h);
  ASSERT_EQ(bad.items, 3u);
  EXPECT_EQ(bad.above_bound, 1u);
  EXPECT_EQ(bad.worst_point, 2u);
  // |p - q|^2 = 0.25 + 1/64 = 17/64, d1^2 = 1/64: ratio 17/2.
  EXPECT_EQ(bad.worst, Rational(17, 2));

  // A mesh of the triangle 0-1-2 (its sides made segments): the point 2 lies in the bottom
  // side's diametral circle, so in conforming mode the delaunay check fails and the lemma
  // does not apply; the check passes vacuously, says why, and still reports the measurement.
  TriMesh mesh;
  mesh.points = h.points;
  mesh.triangles = {{{0, 1, 2}}};
  Pslg closed = h;
  closed.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  mesh.segments = closed.segments;
  Options o;
  o.theorems = {"lemma-2.5.6"};
  const auto r = drlab::verify::verify_mesh(closed, mesh, o);
  const auto& c = find(r, "lemma-2.5.6");
  EXPECT_FALSE(c.details.at("applicable").get<bool>()) << c.details.dump(1);
  EXPECT_TRUE(c.passed);
  EXPECT_EQ(c.details.at("points_above_bound"), 1);
  Pslg square_and_point;
  square_and_point.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.0625}};
  square_and_point.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  TriMesh sm;
  sm.points = square_and_point.points;
  sm.triangles = {{{0, 1, 4}}, {{1, 2, 4}}, {{2, 3, 4}}, {{3, 0, 4}}};
  sm.segments = square_and_point.segments;
  const auto rs = drlab::verify::verify_mesh(square_and_point, sm, o);
  const auto& cs = find(rs, "lemma-2.5.6");
  EXPECT_FALSE(cs.details.at("applicable").get<bool>()) << cs.details.dump(1);
  EXPECT_TRUE(cs.passed);  // vacuously, and it says why
  EXPECT_NE(cs.details.at("hypothesis_not_met").get<std::string>().find("diametral"), std::string::npos);
  EXPECT_GE(cs.details.at("points_above_bound").get<int>(), 1);  // the measurement still sees it
}

// Lemma 5.5.3 on a thin acute triangle meshed as itself (a conforming Delaunay mesh): its
// 11.4-degree corner lies opposite two input vertices, not two midpoints, so an adaptive run
// could not have left it. Without --kappa-hat the check does not apply; with it, it fails
// and names the corner.
TEST(Theorems, Lemma553FailsOnASmallAngleOppositeTwoInputVerticesAndNeedsKappaHat) {
  Pslg g;
  g.points = {{0, 0}, {1, 0.1}, {1, -0.1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  TriMesh m;
  m.points = g.points;
  m.triangles = {{{0, 2, 1}}};
  m.segments = g.segments;
  Options o;
  o.theorems = {"lemma-5.5.3"};
  const auto without = drlab::verify::verify_mesh(g, m, o);
  ASSERT_TRUE(find(without, "delaunay").passed) << without.to_json().dump(1);
  EXPECT_FALSE(find(without, "lemma-5.5.3").details.at("applicable").get<bool>());
  EXPECT_TRUE(find(without, "lemma-5.5.3").passed);
  o.kappa_hat_deg = 26.45;
  const auto with = drlab::verify::verify_mesh(g, m, o);
  const auto& c = find(with, "lemma-5.5.3");
  EXPECT_TRUE(c.details.at("applicable").get<bool>());
  EXPECT_FALSE(c.passed);
  EXPECT_EQ(c.details.at("angles_at_most_kappa_hat"), 1);
  EXPECT_EQ(c.witness.at("corner").at("vertex"), m.first_index);  // vertex 0, numbered as the file would
  EXPECT_FALSE(with.passed());
  // At kappa-hat = 11 degrees the corner (11.42 degrees) is case (a): nothing to check.
  o.kappa_hat_deg = 11;
  EXPECT_TRUE(find(drlab::verify::verify_mesh(g, m, o), "lemma-5.5.3").passed);
}

TEST(Theorems, AnUnknownTheoremNameIsRefusedNamingTheKnownOnes) {
  try {
    (void)drlab::verify::select_theorems({"lemma-9.9.9"});
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lemma-2.5.6"), std::string::npos) << e.what();
  }
  EXPECT_EQ(drlab::verify::select_theorems({"output", "lemma-2.5.6"}).size(),
            drlab::verify::theorem_checks().size());
}

}  // namespace
