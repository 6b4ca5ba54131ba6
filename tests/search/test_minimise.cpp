// A violation made small (experiments/search/minimise.h): the fewest vertices and digits that
// still violate, on a predicate whose answer is known, and end to end on a search whose check
// FAILS at every evaluation (the angles check against a bound no triangle meets).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../cli/cli_support.h"
#include "engine/core/io.h"
#include "experiments/search/minimise.h"

namespace drlab::search {
namespace {

namespace fs = std::filesystem;

TEST(Minimise, DigitsAreTheFewestThatReadBack) {
  EXPECT_EQ(significant_digits(0.5), 1);
  EXPECT_EQ(significant_digits(1.25), 3);
  EXPECT_EQ(significant_digits(0.1), 1);
  EXPECT_EQ(significant_digits(1.0 / 3), 16);
  EXPECT_EQ(round_to_digits(0.987654321, 2), 0.99);
  EXPECT_EQ(round_to_digits(-12345.678, 3), -12300);
}

// A hexagon that "violates" while it keeps a vertex right of x = 0.9 and a vertex above
// y = 0.55: the minimum is a triangle (the fewest a polygon has) with those two vertices, each
// coordinate at the fewest digits that keep them so.
TEST(Minimise, AHexagonShrinksToTheTriangleAndDigitsThePredicateNeeds) {
  Pslg g;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 6; ++i) {
    g.points.push_back({0.5 + 0.45 * std::cos(pi * i / 3 + 0.1), 0.5 + 0.45 * std::sin(pi * i / 3 + 0.1)});
  }
  for (Index i = 0; i < 6; ++i) g.segments.push_back({i, static_cast<Index>((i + 1) % 6), 0});
  const auto keeps = [](const Pslg& h) {
    bool right = false, up = false;
    for (const Point2& p : h.points) {
      right = right || p.x > 0.9;
      up = up || p.y > 0.55;
    }
    return right && up && h.points.size() >= 3 && h.segments.size() == h.points.size();
  };
  ASSERT_TRUE(keeps(g));
  std::size_t calls = 0;
  const ViolationTest test = [&](const std::vector<Pslg>& gs) {
    ++calls;
    std::vector<bool> v;
    for (const Pslg& h : gs) v.push_back(keeps(h));
    return v;
  };
  const Minimised m = minimise_violation(g, test, 1000);
  EXPECT_FALSE(m.budget_exhausted);
  EXPECT_EQ(m.vertices_before, 6u);
  EXPECT_EQ(m.vertices_after, 3u);
  EXPECT_EQ(m.input.segments.size(), 3u);
  EXPECT_TRUE(keeps(m.input));
  EXPECT_GE(m.digits_before, 16);
  // x > 0.9 is kept by 0.9x at two digits at most (0.94..., rounded to 0.9 at one digit, fails).
  EXPECT_LE(m.digits_after, 2);
  for (const Point2& p : m.input.points) {
    EXPECT_LE(significant_digits(p.x), 2);
    EXPECT_LE(significant_digits(p.y), 2);
  }
  EXPECT_GT(calls, 0u);
  // A budget too small for one pass stops with the input as it was.
  const Minimised tiny = minimise_violation(g, test, 2);
  EXPECT_TRUE(tiny.budget_exhausted);
  EXPECT_EQ(tiny.vertices_after, 6u);
}

// End to end: every pentagon's triangulation (cdt adds no point) has an angle below 50 degrees,
// so the angles check FAILS at every evaluation; drlab search exits 1, and the violation it
// writes is a triangle with coordinates of few digits that still FAILS when meshed and verified.
TEST(Minimise, ASearchThatFindsAViolationWritesItMinimised) {
  const fs::path d = fs::path(testing::TempDir()) / "search-minimise";
  fs::remove_all(d);
  fs::create_directories(d);
  std::ofstream(d / "pentagon.poly")
      << "5 2 0 0\n1 1 0\n2 0.30901699437494745 0.95105651629515353\n3 -0.80901699437494734 0.58778525229247325\n"
         "4 -0.80901699437494756 -0.58778525229247303\n5 0.30901699437494723 -0.95105651629515364\n"
         "5 0\n1 1 2\n2 2 3\n3 3 4\n4 4 5\n5 5 1\n0\n";
  std::ofstream(d / "s.json") << R"({"schema": "drlab.search-config/1", "name": "angles",
    "objective": {"check": "angles", "value": "/worst/min_angle_deg", "goal": "minimise"},
    "input": {"file": "pentagon.poly", "vertices": {"0": {"x": {"low": 0.8, "high": 1.2}, "y": {"low": -0.2, "high": 0.2}}}},
    "engine": "cdt", "checks": {"verify_args": ["--min-angle", "50"]},
    "optimiser": {"seed": 3, "global": {"method": "crs2", "runs": 1, "max_evaluations": 4}}})";
  const cli_tests::Result r = cli_tests::sh(std::string(DRLAB_BINARY) + " search " + cli_tests::q(d / "s.json") +
                                            " --quiet --jobs 2 --out " + cli_tests::q(d / "out"));
  EXPECT_EQ(r.status, 1) << r.out;
  const nlohmann::json s = cli_tests::read_json(d / "out" / "summary.json");
  EXPECT_EQ(s["violations"], 4);
  const nlohmann::json& v = s["violation"];
  EXPECT_EQ(v["check"], "angles");
  EXPECT_EQ(v["vertices_before"], 5);
  EXPECT_EQ(v["vertices_after"], 3);
  EXPECT_LE(v["digits_after"].get<int>(), 2);
  EXPECT_TRUE(v["reproducer"].is_null());  // the angles check writes no reproducer form
  const Pslg small = read_poly((d / "out" / "violation.poly").string());
  EXPECT_EQ(small.points.size(), 3u);
  // Meshed and verified on its own, it still fails the bound.
  const cli_tests::Result mesh = cli_tests::sh(std::string(DRLAB_BINARY) + " mesh " + cli_tests::q(d / "out" / "violation.poly") +
                                               " --engine cdt --quiet --out " + cli_tests::q(d / "again"));
  ASSERT_EQ(mesh.status, 0) << mesh.out;
  const cli_tests::Result verify = cli_tests::sh(std::string(DRLAB_BINARY) + " verify " + cli_tests::q(d / "again" / "domain.poly") +
                                                 " " + cli_tests::q(d / "again" / "mesh") + " --min-angle 50 --out " +
                                                 cli_tests::q(d / "again.json"));
  EXPECT_EQ(verify.status, 1) << verify.out;
}

}  // namespace
}  // namespace drlab::search
