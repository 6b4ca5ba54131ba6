// The refinement engines end to end: every run ends with a status, `ok` outputs pass the
// independent exact verifier, the event log replays to the same mesh, reruns are
// byte-identical, and the failure inputs of §2.4 behave as measured (see the notes of the
// engines issue for the claims of the thesis this does or does not reproduce).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/core/io.h"
#include "tests/shared_data.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/engines/replay.h"
#include "generators/registry.h"
#include "verify/exact.h"
#include "verify/verify.h"

namespace {

using drlab::Pslg;
using drlab::engines::EngineOptions;
using drlab::engines::run_engine;
namespace fs = std::filesystem;

Pslg family(const std::string& name) { return drlab::generators::generate(name, {}).pslg; }

std::string mesh_text(const drlab::TriMesh& m) {
  const fs::path dir = fs::temp_directory_path() / ("drlab_mt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  drlab::write_mesh((dir / "m").string(), m, "t");
  std::string all;
  for (const char* ext : {".node", ".ele", ".poly"}) {
    std::string name = "m";
    name += ext;  // appended, not "m" + ...: GCC 12's -Wrestrict misfires on that operator+
    std::ifstream in(dir / name, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    all += ss.str();
  }
  fs::remove_all(dir);
  return all;
}

bool verified(const Pslg& in, const drlab::TriMesh& m, bool constrained, std::optional<double> min_angle = {},
              std::optional<double> max_angle = {}) {
  drlab::verify::Options vo;
  vo.constrained = constrained;
  vo.min_angle_deg = min_angle;
  vo.max_angle_deg = max_angle;
  const auto report = drlab::verify::verify_mesh(in, m, vo);
  if (!report.passed()) ADD_FAILURE() << report.to_json().dump(1).substr(0, 3000);
  return report.passed();
}

// The registry's refinement engines whose output is a conforming Delaunay triangulation, and chew.
std::vector<std::string> delaunay_refinement_engines() {
  std::vector<std::string> out;
  for (const auto& row : drlab::engines::engine_registry()) {
    // chew keeps a constrained Delaunay triangulation (Chew's first algorithm, §1.2) but is
    // otherwise one of the loop's engines as these tests use them.
    if (row.event_log &&
        (row.output == drlab::engines::OutputKind::ConformingDelaunay || row.id == drlab::engines::EngineId::Chew)) {
      out.emplace_back(row.name);
    }
  }
  return out;
}

// ruppert at κ with a 2 s budget, enough for every failure input of §2.4 to reach its end.
drlab::engines::EngineRun ruppert(const Pslg& in, double kappa, bool convex_hull = false,
                                  drlab::kernel::DiametralDisc disc = drlab::kernel::DiametralDisc::Open) {
  EngineOptions o;
  o.engine = drlab::engines::EngineId::Ruppert;
  o.min_angle_deg = kappa;
  o.time_limit_s = 2;
  if (convex_hull) o.domain.kind = drlab::engines::DomainKind::Hull;
  o.disc = disc;
  return run_engine(in, o);
}

// A run that did not terminate, ended by a budget or the floor, with the shrinking cycle
// in its diagnostics: each cycle scales the figure by one half (§2.4).
void expect_halving_cycle(const drlab::engines::EngineRun& run, const std::string& what) {
  EXPECT_TRUE(run.status == drlab::RunStatus::BudgetExhausted || run.status == drlab::RunStatus::PrecisionFloor) << what << " " << run.status;
  const auto& cycle = run.report.at("diagnostics").at("cycle");
  ASSERT_FALSE(cycle.is_null()) << what;
  EXPECT_NEAR(cycle.at("shrink_ratio_per_cycle").get<double>(), 0.5, 0.01) << what;
}

TEST(Refinement, EveryEngineMeshesTheSquareWithAHoleAndPassesTheVerifier) {
  const Pslg in = drlab::read_poly(std::string(DRLAB_SOURCE_DIR) + "/examples/square-with-hole.poly");
  const auto engines = delaunay_refinement_engines();
  ASSERT_GE(engines.size(), 5u);
  for (const std::string& e : engines) {
    EngineOptions o;
    o.engine = drlab::engines::engine_id(e);
    o.max_area = 0.01;  // force real refinement
    const auto run = run_engine(in, o);
    EXPECT_EQ(run.status, drlab::RunStatus::Ok) << e;
    EXPECT_GT(run.mesh.points.size(), in.points.size()) << e;
    // κ = 20.7° (the default) is below every angle engine's bound; chew attacks size only.
    const bool has_angle_test = drlab::engines::find_engine(e)->min_angle != drlab::engines::MinAngleMeaning::Unused;
    const bool constrained =
        drlab::engines::find_engine(e)->output == drlab::engines::OutputKind::ConstrainedDelaunay;
    EXPECT_TRUE(verified(in, run.mesh, constrained, has_angle_test ? std::optional<double>{20.7} : std::nullopt)) << e;
  }
}

TEST(Refinement, ReplayOfTheEventLogEqualsTheEngineOutputAndRerunsAreIdentical) {
  const fs::path dir = fs::temp_directory_path() / ("drlab_replay_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Pslg in = family("recursion-2");
  for (const std::string& e : delaunay_refinement_engines()) {
    EngineOptions o;
    o.engine = drlab::engines::engine_id(e);
    o.min_angle_deg = 25;
    const std::string log = (dir / (std::string(e) + ".jsonl")).string();
    std::string first_log;
    drlab::engines::EngineRun run;
    for (int rep = 0; rep < 2; ++rep) {
      std::ofstream events(log, std::ios::binary | std::ios::trunc);
      o.events = &events;
      run = run_engine(in, o);
      events.close();
      std::ifstream back(log, std::ios::binary);
      std::stringstream ss;
      ss << back.rdbuf();
      if (rep == 0) {
        first_log = ss.str();
      } else {
        EXPECT_EQ(first_log, ss.str()) << e << ": event logs of two runs differ";
      }
    }
    const auto replayed = drlab::engines::replay_events(in, log, false);
    EXPECT_EQ(mesh_text(run.mesh), mesh_text(replayed.mesh)) << e;
    EXPECT_EQ(replayed.committed + in.points.size(), run.mesh.points.size()) << e;
    // The log costs nothing in the result: the same mesh without it.
    EngineOptions quiet = o;
    quiet.events = nullptr;
    EXPECT_EQ(mesh_text(run_engine(in, quiet).mesh), mesh_text(run.mesh)) << e;
  }
  fs::remove_all(dir);
}

// The bad-triangle queues drop stale entries when they would grow (Refiner::live): the runs
// must be step for step those of queues that keep every entry until it is popped. Compaction
// at every chance (0) against never (SIZE_MAX), for every order and engine: a compaction that
// dropped a live entry, or reordered the kept ones, changes the mesh or the step count.
TEST(Refinement, CompactingTheBadTriangleQueueChangesNoStep) {
  const Pslg in = drlab::read_poly(std::string(DRLAB_SOURCE_DIR) + "/examples/square-with-hole.poly");
  for (const std::string& e : delaunay_refinement_engines()) {
    for (const char* order : {"fifo", "lifo", "worst-first", "shortest-edge"}) {
      EngineOptions o;
      o.engine = drlab::engines::engine_id(e);
      o.order = order;
      o.min_angle_deg = 25;
      o.max_area = 0.002;
      o.queue_compaction_from = 0;
      const auto compacted = run_engine(in, o);
      o.queue_compaction_from = std::numeric_limits<std::size_t>::max();
      const auto kept = run_engine(in, o);
      EXPECT_EQ(compacted.status, kept.status) << e << " " << order;
      EXPECT_GT(kept.mesh.triangles.size(), 500u) << e << " " << order;
      EXPECT_EQ(mesh_text(compacted.mesh), mesh_text(kept.mesh)) << e << " " << order;
      EXPECT_EQ(compacted.report.at("steps"), kept.report.at("steps")) << e << " " << order;
      EXPECT_EQ(compacted.report.at("rejected_circumcenters"), kept.report.at("rejected_circumcenters")) << e << " " << order;
    }
  }
}

TEST(Refinement, PingPongAndSpiralEndCleanlyWithTheShrinkingCycleInTheDiagnostics) {
  for (const char* name : {"ping-pong", "spiral"}) {
    for (double kappa : {5.0, 20.7, 30.0}) {  // "at any κ"
      expect_halving_cycle(ruppert(family(name), kappa), std::string(name) + " κ=" + std::to_string(kappa));
    }
  }
}

TEST(Refinement, ShellsAndMillerTerminateOnTheFailureInputs) {
  for (const char* name : {"ping-pong", "spiral", "recursion-1", "recursion-2"}) {
    const Pslg in = family(name);
    for (const char* e : {"ruppert-shells", "adaptive-shells", "miller"}) {
      EngineOptions o;
      o.engine = drlab::engines::engine_id(e);
      o.time_limit_s = 10;
      const auto run = run_engine(in, o);
      EXPECT_EQ(run.status, drlab::RunStatus::Ok) << name << " " << e;
      if (run.status == drlab::RunStatus::Ok) {
        // miller keeps a constrained Delaunay triangulation (§6.2): constrained mode.
        EXPECT_TRUE(verified(in, run.mesh, std::string(e) == "miller")) << name << " " << e;
      }
    }
  }
}

TEST(Refinement, RecursionTwoCyclesAboveThirtyDegreesAndTerminatesAtTwenty) {
  const Pslg in = family("recursion-2");
  expect_halving_cycle(ruppert(in, 31), "recursion-2 at 31°");
  const auto good = ruppert(in, 20);
  EXPECT_EQ(good.status, drlab::RunStatus::Ok);
  EXPECT_TRUE(verified(in, good.mesh, false, 20.0));
}

// Figure 7, refinement recursion (I). The thesis's cycle starts "If the midpoint of S0 is
// added to the mesh". These tests pin down what starts it and what does not (README,
// "The engines against the thesis's claims", has the analysis):
//  - the figure in its default box: ruppert at 7° ends ok and never splits S0 … S6;
//  - the figure closed by its hull edges (Assumption 2.2.1(d), --convex-hull): ok without a
//    Steiner point under the thesis's open disc; under the closed disc the origin, exactly
//    on the closing edge's diametral circle, starts a ping-pong at any κ, 2.5° included;
//  - with S0's midpoint given (the thesis's premise): the cycle at 7°, not at 6.9° or 2.5°.
std::size_t splits_on_figure_segments(const drlab::engines::EngineRun& run, const Pslg& in) {
  // Mesh vertices beyond the input's that lie on the origin's spokes (S0 … S6).
  std::size_t n = 0;
  for (std::size_t v = in.points.size(); v < run.mesh.points.size(); ++v) {
    const drlab::Point2 p = run.mesh.points[v];
    for (std::size_t s = 0; s < 7; ++s) {
      const drlab::Point2 a = in.points[in.segments[s].a], b = in.points[in.segments[s].b];
      const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      if (std::fabs(cross) <= 1e-12 && (p.x - a.x) * (b.x - a.x) + (p.y - a.y) * (b.y - a.y) > 0) ++n;
    }
  }
  return n;
}

TEST(Refinement, RecursionOneInItsBoxEndsOkAtSevenDegreesWithoutSplittingAFigureSegment) {
  const Pslg in = family("recursion-1");
  const auto run = ruppert(in, 7);
  EXPECT_EQ(run.status, drlab::RunStatus::Ok);
  EXPECT_EQ(splits_on_figure_segments(run, in), 0u);
  EXPECT_TRUE(verified(in, run.mesh, false, 7.0));
}

// Closing the bare figure's hull adds the segment from S6's end (0, −|S6|) to S0's end
// (1, 0); S6 ⟂ S0, so the origin lies exactly on that segment's diametral circle (Thales).
// Under the thesis's open disc nothing is encroached and the hull's triangulation, whose
// smallest angle is arctan(|S6|/|S0|) = 7.18°, is the output at κ = 2.5° and 7°; under the
// closed disc the origin encroaches the closing segment, and its split starts a ping-pong
// with S0 at any κ.
TEST(Refinement, RecursionOneClosedByItsHullTerminatesUnderTheOpenDiscAndPingPongsUnderTheClosed) {
  const Pslg in = drlab::generators::generate("recursion-1", {{"box", "false"}}).pslg;
  for (double kappa : {2.5, 7.0}) {
    const auto open = ruppert(in, kappa, true);
    EXPECT_EQ(open.status, drlab::RunStatus::Ok) << kappa;
    EXPECT_EQ(open.mesh.points.size(), in.points.size()) << kappa;  // no Steiner point
    EXPECT_EQ(open.report.at("domain").at("hull_segments_added").get<std::size_t>(), 7u);
    const auto closed = ruppert(in, kappa, true, drlab::kernel::DiametralDisc::Closed);
    const auto& run = closed;
    // Under the closed disc the ping-pong runs down to a true precision floor (a subsegment of 1.4e-14, 1e-14 of
    // the diagonal). Finding: since a hull split point beside a flat triangle is used as it
    // is (no longer moved by an ulp), the sequence of input segments holding each new
    // shortest subsegment has no exact period over the diagnostics' window, so `cycle` is
    // null here; the shortest subsegment still shrinks sample by sample (on S0, input
    // segment 0, by powers of two: 0.125, 0.0625, ..., 7.1e-15).
    EXPECT_EQ(run.status, drlab::RunStatus::PrecisionFloor) << kappa;
    const auto& f = run.report.at("precision_floor");
    EXPECT_LT(f.at("length").get<double>(), 1e-13 * f.at("bbox_diagonal").get<double>()) << kappa;
    const auto& samples = run.report.at("diagnostics").at("shortest_subsegment_samples");
    ASSERT_GE(samples.size(), 8u);
    for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
      EXPECT_LT(samples[i + 1].at("length").get<double>(), samples[i].at("length").get<double>()) << kappa << " " << i;
      if (samples[i].at("input_segment").get<int>() == 0) {
        int e = 0;
        EXPECT_EQ(std::frexp(samples[i].at("length").get<double>(), &e), 0.5) << kappa << " " << i;
      }
    }
    EXPECT_EQ(run.report.at("domain").at("hull_segments_added").get<std::size_t>(), 7u);
  }
}

TEST(Refinement, RecursionOneCyclesAtSevenDegreesOnceS0sMidpointIsCommitted) {
  const Pslg in = drlab::generators::generate("recursion-1", {{"s0_midpoint", "true"}}).pslg;
  const auto bad = ruppert(in, 7);
  expect_halving_cycle(bad, "recursion-1 with S0's midpoint at 7°");
  EXPECT_GT(bad.report.at("rejected_circumcenters").get<std::size_t>(), 100u);  // one per cycle
  for (double kappa : {2.5, 6.9}) {
    const auto good = ruppert(in, kappa);
    EXPECT_EQ(good.status, drlab::RunStatus::Ok) << kappa;
    EXPECT_TRUE(verified(in, good.mesh, false, kappa)) << kappa;
  }
}

// More events than the sink's batches hold: the writer thread's file is complete, in
// order, and replays to the engine's mesh.
TEST(Refinement, EventLogOfManyBatchesIsCompleteAndReplays) {
  const fs::path dir = fs::temp_directory_path() / ("drlab_batches_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const Pslg in = drlab::read_poly(std::string(DRLAB_SOURCE_DIR) + "/examples/square-with-hole.poly");
  EngineOptions o;
  o.engine = drlab::engines::EngineId::Ruppert;
  o.max_area = 2e-5;
  const std::string log = (dir / "events.jsonl").string();
  std::ofstream events(log, std::ios::binary | std::ios::trunc);
  o.events = &events;
  const auto run = run_engine(in, o);
  events.close();
  ASSERT_EQ(run.status, drlab::RunStatus::Ok);
  std::ifstream back(log);
  std::string line;
  std::uint64_t expected_step = 0;
  while (std::getline(back, line)) {
    const auto e = nlohmann::json::parse(line);
    ASSERT_EQ(e.at("step").get<std::uint64_t>(), expected_step);
    ++expected_step;
  }
  EXPECT_EQ(expected_step, run.report.at("steps").get<std::uint64_t>() + 1);
  EXPECT_GT(expected_step, 3u * 4096u);
  EXPECT_EQ(mesh_text(drlab::engines::replay_events(in, log, false).mesh), mesh_text(run.mesh));
  fs::remove_all(dir);
}

// Circumcenter events name the triangle's smallest angle and the edge opposite it, exactly the
// shortest (squared lengths compared in rationals here, not by the engine's predicates); under
// (QUALITY') the angle that made the triangle bad may be a larger one (the smallest skipped
// as opposite a midpoint pair), and then it is named too: below κ̂, its edge exactly longer.
// On this lake (and on every engine golden) no event names one: each bad_edge the engines used
// to log was a rounding tie, an isosceles-looking triangle whose shortest edge the atan2 angles
// misordered; the smallest angle (QUALITY') skips is not, in practice, beside a larger one below
// kappa-hat. The branch is kept and checked where it occurs.
TEST(Refinement, CircumcenterEventsNameTheSmallestAngleAndTheOneThatMadeTheTriangleBad) {
  const Pslg in = drlab::generators::generate("lake", {{"vertices", "2000"}}, 4).pslg;
  EngineOptions o;
  o.engine = drlab::engines::EngineId::AdaptiveShells;
  o.min_angle_deg = 26.45;
  std::ostringstream log;
  o.events = &log;
  const auto run = run_engine(in, o);
  ASSERT_EQ(run.status, drlab::RunStatus::Ok);
  std::istringstream lines(log.str());
  std::string line;
  std::size_t circumcenters = 0, with_bad = 0;
  while (std::getline(lines, line)) {
    const auto e = nlohmann::json::parse(line);
    const std::string kind = e.at("kind");
    if (kind != "circumcenter" && kind != "rejected") continue;
    ++circumcenters;
    const auto tri = e.at("triangle").get<std::vector<drlab::Index>>();
    const auto in_tri = [&](drlab::Index v) { return std::find(tri.begin(), tri.end(), v) != tri.end(); };
    EXPECT_TRUE(in_tri(e.at("short_edge")[0]) && in_tri(e.at("short_edge")[1])) << line;
    // Exactly a shortest edge: no edge of the triangle is strictly shorter.
    const auto len2 = [&](drlab::Index a, drlab::Index b) {
      drlab::verify::Rational d;
      drlab::verify::exact::squared_distance(run.mesh.points[a], run.mesh.points[b], d);
      return d;
    };
    const auto short_len2 = len2(e.at("short_edge")[0], e.at("short_edge")[1]);
    for (int k = 0; k < 3; ++k) EXPECT_GE(len2(tri[k], tri[(k + 1) % 3]), short_len2) << line;
    const double smallest = e.at("min_angle_deg");
    if (e.contains("bad_edge")) {
      ++with_bad;
      const double bad = e.at("bad_angle_deg");
      EXPECT_GE(bad, smallest) << line;
      EXPECT_LT(bad, 26.45) << line;
      EXPECT_TRUE(in_tri(e.at("bad_edge")[0]) && in_tri(e.at("bad_edge")[1])) << line;
      EXPECT_GT(len2(e.at("bad_edge")[0], e.at("bad_edge")[1]), short_len2) << line;
    } else {
      EXPECT_LT(smallest, 26.45) << line;
    }
  }
  EXPECT_GT(circumcenters, 100u);
  // The atan2 ordering named one here (a rounding tie, step 4792); the exact one names none.
  EXPECT_EQ(with_bad, 0u);
}

// Progress lines on a long run (here every check, so that a short run reports too); the
// mesh is the same with them as without.
TEST(Refinement, ProgressReportsDoNotChangeTheRun) {
  const Pslg in = drlab::read_poly(std::string(DRLAB_SOURCE_DIR) + "/examples/square-with-hole.poly");
  for (const char* e : {"ruppert", "cgal"}) {
    EngineOptions o;
    o.engine = drlab::engines::engine_id(e);
    o.max_edge = 0.01;
    const auto quiet = run_engine(in, o);
    std::ostringstream lines;
    o.progress = &lines;
    o.progress_interval_s = 0;
    const auto loud = run_engine(in, o);
    EXPECT_NE(lines.str().find(std::string(e) + ": "), std::string::npos) << e;
    EXPECT_NE(lines.str().find(" vertices"), std::string::npos) << e;
    EXPECT_EQ(mesh_text(quiet.mesh), mesh_text(loud.mesh)) << e;
  }
}

TEST(Refinement, LakeSuperiorAdaptiveShellsAtTheThesisAngle) {
  DRLAB_REQUIRE_SHARED_DATA();
  const std::string path = std::string(DRLAB_SHARED_DATA) + "/superior.poly";
  const Pslg in = drlab::read_poly(path);
  EngineOptions o;
  o.engine = drlab::engines::EngineId::AdaptiveShells;
  o.min_angle_deg = 26.45;
  const auto run = run_engine(in, o);
  ASSERT_EQ(run.status, drlab::RunStatus::Ok);
  // §5.5: no angle below arctan(sin θ*/(2 − cos θ*)) = 14.07° for θ* = 15.02°, none above
  // 137.06° (Corollary after Lemma 5.5.3), certified by the exact verifier.
  EXPECT_TRUE(verified(in, run.mesh, false, 14.07, 137.06));
}

}  // namespace

namespace {

// A simple 8-vertex polygon (θ* = 20.8°) on which a rounded hull split point used to land
// beyond a flat triangle outside the domain and stop adaptive-shells at a false precision
// floor (a subsegment of length 1.96), although Corollary 6.1.6 promises termination.
Pslg octagon() {
  Pslg p;
  p.points = {{0.89675971325917658, 0.083803740856419812}, {0.79562382518888242, 0.630000667848716},
              {0.10739115069196764, 0.95217960659089307},  {-3.4917983814534308, 2.5069891372148971},
              {-0.92355749105225482, 0.010750680215196892}, {-0.6846767959566068, -0.67149895882094546},
              {-0.086086540853212337, -0.92397090667787263}, {0.8000553328655764, -0.65041229166703862}};
  for (drlab::Index i = 0; i < 8; ++i) p.segments.push_back({i, static_cast<drlab::Index>((i + 1) % 8), 0});
  return p;
}

double bbox_diagonal(const Pslg& p) {
  double lx = HUGE_VAL, ly = HUGE_VAL, hx = -HUGE_VAL, hy = -HUGE_VAL;
  for (const auto& q : p.points) lx = std::min(lx, q.x), hx = std::max(hx, q.x), ly = std::min(ly, q.y), hy = std::max(hy, q.y);
  return std::hypot(hx - lx, hy - ly);
}

// A precision floor is true only when the subsegment (or the triangle's shortest edge) it
// names is within the coordinates' resolution: far below the input's size.
void expect_true_floor(const drlab::engines::EngineRun& run, const Pslg& in, const std::string& what) {
  if (run.status != drlab::RunStatus::PrecisionFloor) return;
  ASSERT_TRUE(run.report.contains("precision_floor")) << what;
  const auto& f = run.report.at("precision_floor");
  EXPECT_DOUBLE_EQ(f.at("bbox_diagonal").get<double>(), bbox_diagonal(in)) << what;
  EXPECT_LT(f.at("length").get<double>(), 1e-6 * bbox_diagonal(in)) << what << " " << run.report.at("status_detail");
}

TEST(Refinement, FaceAndTheOctagonEndOkWhereTerminationIsPromisedAndNoFloorIsFalse) {
  DRLAB_REQUIRE_SHARED_DATA();
  const Pslg face = drlab::read_poly(DRLAB_SHARED_DATA "/face.poly");
  const Pslg oct = octagon();
  for (const auto& row : drlab::engines::engine_registry()) {
    const std::string name(row.name);
    for (const auto& [label, in] : {std::pair<std::string, const Pslg&>{"face", face}, {"octagon", oct}}) {
      EngineOptions o;
      o.engine = row.id;
      o.min_angle_deg = row.natural_min_angle_deg;
      o.time_limit_s = 30;
      const auto run = run_engine(in, o);
      const std::string what = name + " on " + label + ": " + std::string(to_string(run.status)) + " " +
                               run.report.value("status_detail", std::string());
      expect_true_floor(run, in, what);
      // face.poly (θ* = 26.6°): every engine terminates. The octagon (θ* = 20.8°):
      // Corollary 6.1.6 (adaptive-shells) and §6.2 (miller) promise termination on any input;
      // ruppert-shells, cgal and cdt terminate too (measured, asserted so that a change shows).
      const bool expect_ok = label == "face" || name == "adaptive-shells" || name == "miller" ||
                             name == "ruppert-shells" || name == "cgal" || name == "cdt";
      if (!expect_ok) continue;
      EXPECT_EQ(run.status, drlab::RunStatus::Ok) << what;
      if (run.status == drlab::RunStatus::Ok) {
        EXPECT_TRUE(verified(in, run.mesh, row.output == drlab::engines::OutputKind::ConstrainedDelaunay)) << what;
      }
    }
  }
}

}  // namespace

namespace {

// Split points as exact as doubles allow: on a lake of 10^5 vertices every split point is
// the correctly rounded image of a point of its input segment (kernel::point_on_segment
// from the input endpoints and the exact parameter), so the verifier accepts the chains
// with no relative allowance at all, within 1 ulp of each vertex's largest coordinate.
// Measured (Release, 2 cores): adaptive-shells 2.8 s + 8 s verify; miller also passes; the
// previous construction (midpoint of the rounded subsegment ends) left 16 segments beyond
// 1 ulp, cgal's own midpoints 51 (it passes only the default 1e-12 relative allowance).
TEST(Refinement, LakeOfAHundredThousandVerticesHasSplitPointsWithinAnUlpOfTheirSegments) {
  const Pslg in = drlab::generators::generate("lake", {{"vertices", "100000"}}).pslg;
  EngineOptions o;
  o.engine = drlab::engines::EngineId::AdaptiveShells;
  o.min_angle_deg = 26.45;
  const auto run = run_engine(in, o);
  ASSERT_EQ(run.status, drlab::RunStatus::Ok);
  drlab::verify::Options vo;
  vo.segment_tol = 0;
  vo.segment_ulps = 1;
  const auto report = drlab::verify::verify_mesh(in, run.mesh, vo);
  EXPECT_TRUE(report.passed()) << report.to_json().dump(1).substr(0, 3000);
}

}  // namespace
