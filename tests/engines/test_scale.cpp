// Scale. Ruppert's concentric shells sit at absolute powers of two (§4.1: "at a distance 2^k
// from their input endpoint"), so an input scaled by 1.7 or 3 is meshed differently. Scaling
// by a power of two is exact in binary floating point, and every engine of the registry must
// then give the same mesh scaled: the same vertices in the same order, each coordinate
// multiplied exactly, the same triangles and segments, the same status.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/io.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "generators/registry.h"
#include "tests/shared_data.h"

namespace {

using drlab::Pslg;

Pslg scaled(Pslg p, double f) {
  for (auto& q : p.points) q = {q.x * f, q.y * f};
  for (auto& h : p.holes) h = {h.x * f, h.y * f};
  return p;
}

std::vector<std::pair<std::string, Pslg>> inputs() {
  std::vector<std::pair<std::string, Pslg>> out;
  out.emplace_back("square-with-hole", drlab::read_poly(DRLAB_SOURCE_DIR "/examples/square-with-hole.poly"));
  out.emplace_back("wedge-30", drlab::read_poly(DRLAB_SOURCE_DIR "/examples/wedge-30.poly"));
  out.emplace_back("random-polygon#3", drlab::generators::generate("random-polygon", {{"vertices", "40"}, {"holes", "1"}}, 3).pslg);
  out.emplace_back("ping-pong", drlab::generators::generate("ping-pong", {}).pslg);
  return out;
}

TEST(Scale, EveryEngineCommutesWithScalingByAPowerOfTwo) {
  int subnormal_floors = 0;
  for (const auto& [label, base] : inputs()) {
    for (const auto& row : drlab::engines::engine_registry()) {
      drlab::engines::EngineOptions o;
      o.engine = row.id;
      o.min_angle_deg = row.natural_min_angle_deg;
      o.max_steiner = 3000;  // deterministic, unlike a time budget
      o.time_limit_s = 60;
      const auto ref = drlab::engines::run_engine(base, o);
      for (const double f : {std::ldexp(1.0, -3), std::ldexp(1.0, 5)}) {
        const std::string what = std::string(row.name) + " on " + label + " scaled by " + std::to_string(f);
        const auto run = drlab::engines::run_engine(scaled(base, f), o);
        // Finding: scaling is exact only among normal doubles, and near the origin the
        // precision floor is absolute (8 times the least normal double: below it coordinates
        // are subnormal, engine/refine/refiner.h). Ruppert and adaptive ping-pong on ping-pong
        // towards its shared vertex at the origin until that floor, at subsegments of about
        // 1e-307, which the scaled runs reach a few points earlier or later. Counted and
        // asserted, not skipped silently.
        if (ref.status == drlab::RunStatus::PrecisionFloor &&
            ref.report.at("precision_floor").at("length").get<double>() <
                std::numeric_limits<double>::min() / std::numeric_limits<double>::epsilon()) {
          ++subnormal_floors;
          continue;
        }
        EXPECT_EQ(run.status, ref.status) << what;
        ASSERT_EQ(run.mesh.points.size(), ref.mesh.points.size()) << what;
        std::size_t moved = 0;
        for (std::size_t i = 0; i < ref.mesh.points.size(); ++i) {
          moved += run.mesh.points[i].x != ref.mesh.points[i].x * f || run.mesh.points[i].y != ref.mesh.points[i].y * f;
        }
        EXPECT_EQ(moved, 0u) << what;
        ASSERT_EQ(run.mesh.triangles.size(), ref.mesh.triangles.size()) << what;
        bool same = true;
        for (std::size_t k = 0; k < ref.mesh.triangles.size(); ++k) {
          for (int j = 0; j < 3; ++j) same = same && run.mesh.triangles[k].v[j] == ref.mesh.triangles[k].v[j];
        }
        EXPECT_TRUE(same) << what;
        ASSERT_EQ(run.mesh.segments.size(), ref.mesh.segments.size()) << what;
        for (std::size_t k = 0; k < ref.mesh.segments.size(); ++k) {
          EXPECT_TRUE(run.mesh.segments[k].a == ref.mesh.segments[k].a && run.mesh.segments[k].b == ref.mesh.segments[k].b)
              << what;
        }
      }
    }
  }
  // ruppert, ruppert-offcenter and adaptive on ping-pong, each scaled by both factors
  // (measured; the off-center engine ping-pongs as ruppert does, its quality points aside). chew, which
  // ping-ponged too while it ran Ruppert's loop, never splits a segment after its pre-split
  // (Chew's first algorithm) and now commutes with scaling there as well.
  EXPECT_EQ(subnormal_floors, 6);
}

// The converse, measured rather than assumed: scaling by 3 (not a power of two) moves the
// shells, so ruppert-shells' mesh of the same input differs (§4.1's shells are absolute).
TEST(Scale, ShellsAreAbsoluteSoScalingByThreeChangesTheShellMesh) {
  const Pslg base = drlab::generators::generate("lake", {{"vertices", "60"}}, 5).pslg;
  for (const auto id : {drlab::engines::EngineId::AdaptiveShells, drlab::engines::EngineId::Miller}) {
    drlab::engines::EngineOptions o;
    o.engine = id;
    o.min_angle_deg = 26.45;
    o.max_steiner = 3000;
    const auto ref = drlab::engines::run_engine(base, o);
    const auto run = drlab::engines::run_engine(scaled(base, 3), o);
    ASSERT_EQ(ref.status, drlab::RunStatus::Ok);
    ASSERT_EQ(run.status, drlab::RunStatus::Ok);
    bool same = run.mesh.points.size() == ref.mesh.points.size();
    for (std::size_t i = 0; same && i < ref.mesh.points.size(); ++i) {
      same = std::fabs(run.mesh.points[i].x - 3 * ref.mesh.points[i].x) <= 1e-9 * (1 + std::fabs(run.mesh.points[i].x)) &&
             std::fabs(run.mesh.points[i].y - 3 * ref.mesh.points[i].y) <= 1e-9 * (1 + std::fabs(run.mesh.points[i].y));
    }
    EXPECT_FALSE(same) << static_cast<int>(id) << ": " << ref.mesh.points.size() << " vs " << run.mesh.points.size();
  }
}

}  // namespace
