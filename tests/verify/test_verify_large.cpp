// The verifier on structured grids up to a million triangles: the verdict and the exact
// area must hold at that size. The time is printed for the record, never asserted (unit
// tests carry no timing thresholds; about 2 s on this machine class).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "tests/verify/mesh_builders.h"
#include "verify/verify.h"

namespace drlab::verify {
namespace {

void time_grid(int n) {
  const testing::Case c = testing::grid_with_hole(n);
  Options o;
  o.min_angle_deg = 30;
  o.max_angle_deg = 90;
  const auto t0 = std::chrono::steady_clock::now();
  const Report r = verify_mesh(c.input, c.mesh, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ verify  ] %zu triangles, %zu vertices: %.2f s\n", c.mesh.triangles.size(), c.mesh.points.size(), s);
  EXPECT_TRUE(r.passed()) << r.to_json().dump(2);
  EXPECT_EQ(r.find("complex")->worst.at("area_difference").at("exact").get<std::string>(), std::string("0"));
}

TEST(verifyLarge, GridOf40kTriangles) { time_grid(150); }

TEST(verifyLarge, GridOfAMillionTriangles) { time_grid(750); }

}  // namespace
}  // namespace drlab::verify
