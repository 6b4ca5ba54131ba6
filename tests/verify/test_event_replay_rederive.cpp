// Issue #22 req 1: the replay re-derives every event (verify/events/event_replay.cpp). Real
// engine logs (the engines make them here; the replay is drlab_verify's alone) replay without a
// false claim up to their final state; the same logs with one claim made false -- a fake
// circumcenter, a triangle that is not in the mesh, a tampered short_edge, circumradius,
// min_angle_deg, triangle or reason, a split of an unencroached subsegment, a reordered pair of
// events, a log that stops before the run finished -- each FAIL the replay, in the part that
// re-derives that claim.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/engines/domain.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "generators/registry.h"
#include "verify/events/event_log.h"
#include "verify/exact.h"
#include "verify/events/event_replay.h"
#include "verify/verify.h"
#include "tests/verify/engine_runs.h"
#include "verify/report/reproducer.h"
#include "verify/report/verify_cli.h"
#include "engine/core/io.h"

namespace {

using drlab::Index;
using drlab::Point2;
using drlab::Pslg;
using drlab::TriMesh;
using drlab::verify::CheckResult;
using drlab::verify::EventLog;
using drlab::verify::Options;
using nlohmann::json;

// A 4 x 4 square with a slit inside and a square hole: segments inside the domain, a hole's
// boundary, corners of 90 degrees.
Pslg slit_square() {
  Pslg g;
  g.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {2.5, 2.5}, {3.2, 2.5}, {3.2, 3.2}, {2.5, 3.2}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}, {4, 5, 0}, {6, 7, 0}, {7, 8, 0}, {8, 9, 0}, {9, 6, 0}};
  g.holes = {{2.85, 2.85}};
  g.first_index = 0;
  return g;
}

// A real run and its log, as lines of JSON (to tamper with) and the mesh it ended with.
struct RealRun {
  Pslg meshed;
  TriMesh mesh;
  std::vector<json> lines;
  std::string engine, status;
  double angle = 0, h = 0, max_area = 0;
};

RealRun real_run(const Pslg& input, drlab::engines::EngineId id, const std::string& name, double angle,
                 std::uint64_t max_steiner = 100000, double max_area = 0) {
  drlab::engines::EngineOptions o;
  o.engine = id;
  o.min_angle_deg = angle;
  o.max_steiner = max_steiner;
  o.max_area = max_area;
  const drlab::verify::testing::EngineRunWithLog run = drlab::verify::testing::run_engine_with_log(input, o);
  RealRun r;
  r.meshed = run.meshed;
  r.mesh = run.mesh;
  r.status = run.status;
  r.h = run.h;
  r.engine = name;
  r.angle = angle;
  std::istringstream in(run.events);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) r.lines.push_back(json::parse(line));
  }
  return r;
}

// The options drlab verify reads from the run's run.json.
Options options_of(const RealRun& r) {
  Options o;
  o.engine = r.engine;
  if (r.engine.rfind("ruppert", 0) == 0) {
    o.kappa_deg = r.angle;
  } else if (r.engine != "chew") {
    o.kappa_hat_deg = r.angle;
  }
  o.chew_h = r.h;
  o.run_status = r.status;
  o.max_area = r.max_area;
  return o;
}

// The replay of the run's lines, with the options drlab verify reads from its run.json.
drlab::verify::EventReplay replay(const RealRun& r) {
  std::string text;
  for (const json& j : r.lines) text += j.dump() + "\n";
  static EventLog log;
  log = drlab::verify::parse_event_log(text, "engine.jsonl");
  Options o = options_of(r);
  o.events = &log;
  return drlab::verify::replay_event_log(r.meshed, r.mesh, log, o);
}

drlab::verify::Json part(const CheckResult& c, const std::string& name) {
  for (const auto& p : c.details.at("parts")) {
    if (p.at("part") == name) return p;
  }
  throw std::runtime_error("no part " + name);
}
bool part_failed(const CheckResult& c, const std::string& name) { return !part(c, name).at("passed").get<bool>(); }
std::vector<std::string> failed_parts(const CheckResult& c) {
  std::vector<std::string> out;
  for (const auto& p : c.details.at("parts")) {
    if (!p.at("passed").get<bool>()) out.push_back(p.at("part").get<std::string>());
  }
  return out;
}
std::string dump_failed(const CheckResult& c) {
  std::string s;
  for (const auto& p : c.details.at("parts")) {
    if (!p.at("passed").get<bool>()) s += p.dump() + "\n";
  }
  return s;
}

// The first event line of `kind` (and, for rejected ones, `reason`) at or after `from`.
std::size_t find_event(const RealRun& r, const std::string& kind, const std::string& reason = "", std::size_t from = 0) {
  for (std::size_t i = from; i < r.lines.size(); ++i) {
    if (r.lines[i].value("kind", "") != kind) continue;
    if (!reason.empty() && r.lines[i].value("reason", "") != reason) continue;
    return i;
  }
  return r.lines.size();
}

RealRun adaptive_run() {
  static const RealRun r = real_run(slit_square(), drlab::engines::EngineId::Adaptive, "adaptive", 26.45);
  return r;
}

// ---- the untampered logs ---------------------------------------------------------------------

TEST(EventReplayRederive, EveryLoggingEngineReplaysWithoutAFalseClaimToItsFinalState) {
  using drlab::engines::EngineId;
  struct E {
    EngineId id;
    const char* name;
    double angle;
  };
  const E engines[] = {{EngineId::Ruppert, "ruppert", 20.7},         {EngineId::RuppertShells, "ruppert-shells", 20.7},
                       {EngineId::Adaptive, "adaptive", 26.45},      {EngineId::AdaptiveShells, "adaptive-shells", 26.45},
                       {EngineId::Miller, "miller", 26.45},          {EngineId::Chew, "chew", 20.7}};
  for (const E& e : engines) {
    const RealRun r = real_run(slit_square(), e.id, e.name, e.angle);
    ASSERT_EQ(r.status, "ok") << e.name;
    const drlab::verify::EventReplay rep = replay(r);
    EXPECT_TRUE(rep.check.passed) << e.name << ": " << rep.check.summary << "\n" << dump_failed(rep.check);
    EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Holds) << e.name;
    // The final state was checked, over the domain's triangles.
    const drlab::verify::Json fs = part(rep.check, "final_state");
    EXPECT_FALSE(fs.contains("not_checked")) << e.name << ": " << fs.dump();
    EXPECT_GT(fs.value("faces", 0), 0) << e.name;
    // Circumcenters were re-derived (every engine here commits some).
    EXPECT_GT(std::count_if(r.lines.begin(), r.lines.end(), [](const json& j) { return j.value("kind", "") == "circumcenter"; }),
              0)
        << e.name;
  }
}

TEST(EventReplayRederive, TheFinalStateIsNotCheckedForARunThatDidNotEndOk) {
  const RealRun r = real_run(slit_square(), drlab::engines::EngineId::Adaptive, "adaptive", 26.45, 2);
  ASSERT_EQ(r.status, "budget-exhausted");
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_TRUE(rep.check.passed) << dump_failed(rep.check);
  EXPECT_TRUE(part(rep.check, "final_state").contains("not_checked"));
}

// ---- one false claim each ----------------------------------------------------------------------

TEST(EventReplayRederive, AFakeCircumcenterFails) {
  RealRun r = adaptive_run();
  const std::size_t i = find_event(r, "rejected", "encroaches");
  ASSERT_LT(i, r.lines.size());
  // Moved by a tenth of the circumradius, toward... anywhere: no longer the triangle's circumcenter.
  r.lines[i]["x"] = r.lines[i]["x"].get<double>() + 0.1 * r.lines[i]["circumradius"].get<double>();
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  EXPECT_TRUE(part_failed(rep.check, "circumcenter")) << dump_failed(rep.check);
}

// No tolerance: the point must be the double the construction gives. Moved by 64 ulps of its
// coordinate -- about 1e-14, far inside the 1e-9 of the circumradius the replay once allowed --
// it is outside the construction's enclosure from every corner.
TEST(EventReplayRederive, ACircumcenterMovedBy64UlpsFails) {
  RealRun r = adaptive_run();
  const std::size_t i = find_event(r, "circumcenter");
  ASSERT_LT(i, r.lines.size());
  ASSERT_TRUE(failed_parts(replay(r).check).empty()) << dump_failed(replay(r).check);
  const double x = r.lines[i]["x"].get<double>();
  const double moved = x + 64 * (std::nextafter(std::fabs(x), INFINITY) - std::fabs(x));
  ASSERT_LT(std::fabs(moved - x), 1e-9 * r.lines[i]["circumradius"].get<double>());
  r.lines[i]["x"] = moved;
  // The mesh's vertex moves with it (else the final point set is what fails).
  const std::size_t id = r.lines[i]["id"].get<std::size_t>();
  r.mesh.points[id].x = moved;
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_TRUE(part_failed(rep.check, "circumcenter")) << dump_failed(rep.check);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
}

// A false claim is FAILS with a reproducer (issue 22 req 1): drlab verify writes the log's lines
// up to it beside the report, and `drlab verify --reproducer` replays them on their own. With
// the claim made true again in the reproducer, the re-check no longer finds it.
TEST(EventReplayRederive, AFalseClaimWritesAReplayReproducerThatReChecksOnItsOwn) {
  namespace fs = std::filesystem;
  RealRun r = adaptive_run();
  const std::size_t i = find_event(r, "rejected", "encroaches");
  ASSERT_LT(i, r.lines.size());
  const json truth = r.lines[i];
  r.lines[i]["x"] = truth["x"].get<double>() + 0.1 * truth["circumradius"].get<double>();
  const fs::path dir = fs::temp_directory_path() / ("drlab-replay-repro-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  drlab::write_poly((dir / "in.poly").string(), r.meshed);
  drlab::write_mesh((dir / "mesh").string(), r.mesh);
  {
    std::ofstream log((dir / "events.jsonl").string());
    for (const json& j : r.lines) log << j.dump() << "\n";
  }
  std::ostringstream out, err;
  const std::string report = (dir / "report.json").string();
  EXPECT_EQ(drlab::verify::run_verify_command((dir / "in.poly").string(), (dir / "mesh").string(), options_of(r),
                                              report, out, err, "", (dir / "events.jsonl").string()),
            1)
      << err.str();
  const fs::path repro = dir / "report.event-replay.reproducer.json";
  ASSERT_TRUE(fs::exists(repro)) << out.str();
  json j = json::parse(std::ifstream(repro.string()));
  EXPECT_EQ(j.at("violation").at("part"), "circumcenter");
  EXPECT_EQ(j.at("violation").at("step"), truth.at("step"));
  // The embedded log stops at the false claim.
  const std::string embedded = j.at("violation").at("log").get<std::string>();
  EXPECT_EQ(static_cast<std::size_t>(std::count(embedded.begin(), embedded.end(), '\n')), i + 1);
  std::ostringstream log2, err2;
  EXPECT_EQ(drlab::verify::run_reproducer_command(drlab::verify::read_reproducer(repro.string()), "", log2, err2), 1)
      << err2.str();
  EXPECT_NE(log2.str().find("a false claim"), std::string::npos) << log2.str();
  // The claim restored: the same prefix with the true point re-checks clean.
  std::string fixed;
  for (std::size_t k = 0; k <= i; ++k) fixed += (k == i ? truth : r.lines[k]).dump() + "\n";
  j["violation"]["log"] = fixed;
  std::ofstream((dir / "fixed.json").string()) << j.dump();
  std::ostringstream log3, err3;
  EXPECT_EQ(drlab::verify::run_reproducer_command(drlab::verify::read_reproducer((dir / "fixed.json").string()), "",
                                                  log3, err3),
            0)
      << log3.str() << err3.str();
  fs::remove_all(dir);
}

TEST(EventReplayRederive, ACircumcenterOfATriangleNotInTheMeshFails) {
  RealRun r = adaptive_run();
  // A committed circumcenter whose triangle is replaced by another of committed corners that is
  // not a triangle of the mesh then: two of its corners and an input corner far from them.
  const std::size_t i = find_event(r, "circumcenter");
  ASSERT_LT(i, r.lines.size());
  json t = r.lines[i]["triangle"];
  for (Index far : {0u, 1u, 2u, 3u}) {
    if (far != t[0] && far != t[1] && far != t[2]) {
      t[2] = far;
      break;
    }
  }
  r.lines[i]["triangle"] = t;
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  EXPECT_TRUE(part_failed(rep.check, "present")) << dump_failed(rep.check);
  // (and its point is not that triangle's circumcenter either)
  EXPECT_TRUE(part_failed(rep.check, "circumcenter"));
}

TEST(EventReplayRederive, TamperedShortEdgeCircumradiusAndMinAngleFailTheMeasures) {
  const RealRun base = adaptive_run();
  const std::size_t i = find_event(base, "circumcenter");
  ASSERT_LT(i, base.lines.size());
  {
    RealRun r = base;  // short_edge: another edge of the triangle (a longer one)
    const json t = r.lines[i]["triangle"];
    const json se = r.lines[i]["short_edge"];
    for (int k = 0; k < 3; ++k) {
      const json e = json::array({t[k], t[(k + 1) % 3]});
      const bool same = (e[0] == se[0] && e[1] == se[1]) || (e[0] == se[1] && e[1] == se[0]);
      if (!same) {
        r.lines[i]["short_edge"] = e;
        break;
      }
    }
    const drlab::verify::EventReplay rep = replay(r);
    EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
    // ... and the angle it names as attacked is then not the smallest (QUALITY') attacks.
    EXPECT_EQ(failed_parts(rep.check), (std::vector<std::string>{"measures", "quality"})) << dump_failed(rep.check);
  }
  {
    RealRun r = base;
    r.lines[i]["circumradius"] = r.lines[i]["circumradius"].get<double>() * 1.001;
    const drlab::verify::EventReplay rep = replay(r);
    EXPECT_EQ(failed_parts(rep.check), std::vector<std::string>{"measures"}) << dump_failed(rep.check);
  }
  {
    RealRun r = base;
    r.lines[i]["min_angle_deg"] = r.lines[i]["min_angle_deg"].get<double>() + 0.01;
    const drlab::verify::EventReplay rep = replay(r);
    EXPECT_EQ(failed_parts(rep.check), std::vector<std::string>{"measures"}) << dump_failed(rep.check);
  }
}

TEST(EventReplayRederive, ATamperedReasonFailsThePlacement) {
  RealRun r = adaptive_run();
  const std::size_t i = find_event(r, "rejected", "encroaches");
  ASSERT_LT(i, r.lines.size());
  r.lines[i]["reason"] = "outside-domain";  // the rejection is no longer checked as an encroachment
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  EXPECT_TRUE(part_failed(rep.check, "placement")) << dump_failed(rep.check);
}

TEST(EventReplayRederive, ASplitOfAnUnencroachedSubsegmentFails) {
  RealRun r = adaptive_run();
  const std::size_t i = find_event(r, "midpoint");
  ASSERT_LT(i, r.lines.size());
  // The split claims a committed point encroached it that lies outside its diametral disc: an
  // input corner that is not an endpoint of the subsegment and not in its disc.
  json& e = r.lines[i];
  const Index a = e["subsegment"][0], b = e["subsegment"][1];
  const Point2 pa = r.mesh.points[a], pb = r.mesh.points[b];
  Index outside = drlab::kNoIndex;
  for (Index v = 0; v < 4; ++v) {
    const Point2 q = r.mesh.points[v];
    if (v != a && v != b && (pa.x - q.x) * (pb.x - q.x) + (pa.y - q.y) * (pb.y - q.y) > 0) outside = v;
  }
  ASSERT_NE(outside, drlab::kNoIndex);
  e["cause"] = "encroached";
  e["encroached_by"] = outside;
  e.erase("yield_to_step");
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  EXPECT_EQ(failed_parts(rep.check), std::vector<std::string>{"encroached_by"}) << dump_failed(rep.check);
}

// Swaps events i and i + 1 (both in the log), renumbering steps and -- when both are committed
// -- ids everywhere after them, in the mesh too, so that only the order is false.
void swap_events(RealRun& r, std::size_t i) {
  json& x = r.lines[i];
  json& y = r.lines[i + 1];
  const std::uint64_t sx = x["step"], sy = y["step"];
  const bool ids = x.contains("id") && y.contains("id");
  const Index ix = ids ? x["id"].get<Index>() : 0, iy = ids ? y["id"].get<Index>() : 0;
  std::swap(x, y);
  r.lines[i]["step"] = sx;
  r.lines[i + 1]["step"] = sy;
  const auto relabel = [&](json& v) {
    if (!ids || !v.is_number_unsigned()) return;
    const Index u = v.get<Index>();
    if (u == ix) v = iy;
    else if (u == iy) v = ix;
  };
  for (std::size_t k = i; k < r.lines.size(); ++k) {
    json& e = r.lines[k];
    for (const char* f : {"id", "nearest", "encroached_by"}) {
      if (e.contains(f)) relabel(e[f]);
    }
    for (const char* f : {"subsegment", "triangle", "short_edge", "bad_edge"}) {
      if (e.contains(f)) {
        for (json& v : e[f]) relabel(v);
      }
    }
    if (e.contains("encroached")) {
      for (json& s : e["encroached"]) {
        for (json& v : s) relabel(v);
      }
    }
    if (e.contains("yield_to_step")) {
      const std::uint64_t s = e["yield_to_step"];
      if (s == sx) e["yield_to_step"] = sy;
      else if (s == sy) e["yield_to_step"] = sx;
    }
  }
  if (ids) {
    std::swap(r.mesh.points[ix], r.mesh.points[iy]);
    for (auto& t : r.mesh.triangles) {
      for (Index& v : t.v) {
        if (v == ix) v = iy;
        else if (v == iy) v = ix;
      }
    }
  }
}

TEST(EventReplayRederive, AReorderedPairOfEventsFails) {
  RealRun r = adaptive_run();
  // A split of a subsegment a committed point encroached, followed by a circumcenter attempt
  // whose triangle does not have the split point as a corner: swapped, the circumcenter is
  // attempted while a subsegment is encroached, which (CONFORMALITY)'s precedence forbids.
  std::size_t i = r.lines.size();
  for (std::size_t k = 0; k + 1 < r.lines.size(); ++k) {
    const json& s = r.lines[k];
    const json& c = r.lines[k + 1];
    if (s.value("cause", "") != "encroached") continue;
    const std::string kind = c.value("kind", "");
    if (kind != "circumcenter" && kind != "rejected") continue;
    const json t = c["triangle"];
    if (t[0] == s["id"] || t[1] == s["id"] || t[2] == s["id"]) continue;
    i = k;
    break;
  }
  ASSERT_LT(i, r.lines.size()) << "the log has no such pair";
  swap_events(r, i);
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  EXPECT_TRUE(part_failed(rep.check, "conformality_first")) << dump_failed(rep.check);
}

TEST(EventReplayRederive, AnUnswappedRenumberingChangesNothing) {
  // The swap helper itself keeps a log true when the two events commute: swapping twice.
  RealRun r = adaptive_run();
  const std::size_t i = find_event(r, "circumcenter");
  swap_events(r, i);
  swap_events(r, i);
  EXPECT_TRUE(replay(r).check.passed);
}

TEST(EventReplayRederive, ALogThatStopsBeforeTheRunFinishedFailsTheFinalState) {
  // The run's log cut before its last circumcenter, the mesh the points committed until then,
  // and the run said ok: the triangle that circumcenter attacked is still bad.
  RealRun r = adaptive_run();
  std::size_t last = r.lines.size();
  for (std::size_t k = 0; k < r.lines.size(); ++k) {
    if (r.lines[k].value("kind", "") == "circumcenter") last = k;
  }
  ASSERT_LT(last, r.lines.size());
  r.lines.resize(last);
  std::size_t committed = 0;
  for (const json& j : r.lines) committed += j.contains("id");
  r.mesh.points.resize(committed);
  r.mesh.triangles.clear();
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  EXPECT_EQ(failed_parts(rep.check), std::vector<std::string>{"final_state"}) << dump_failed(rep.check);
}

TEST(EventReplayRederive, ACircumcenterOfAGoodTriangleFailsTheQualityTest) {
  // The same real log replayed at a smaller kappa-hat than the run's: the triangles it attacked
  // with angles between the two are good under the stated rule.
  RealRun r = adaptive_run();
  r.angle = 5;
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  EXPECT_TRUE(part_failed(rep.check, "quality")) << dump_failed(rep.check);
}

// short_edge is an exact claim (the engines compare edges exactly): naming an edge that is
// longer than the shortest by less than the rounding of squared lengths -- what the engines
// logged while they ranked edges by atan2 angles, and the replay accepted within 2^-40 -- is a
// false claim of the measures part. Ping-pong under adaptive-shells at 32 degrees has such
// near-isosceles triangles (the old logs named the other edge at steps 122 and 229).
TEST(EventReplayRederive, AShortEdgeLongerThanTheShortestByLessThanItsRoundingIsAFalseClaim) {
  RealRun r = real_run(drlab::generators::generate("ping-pong", {}).pslg, drlab::engines::EngineId::AdaptiveShells,
                       "adaptive-shells", 32);
  ASSERT_EQ(r.status, "ok");
  ASSERT_TRUE(replay(r).check.passed) << dump_failed(replay(r).check);
  const auto len2 = [&](drlab::Index a, drlab::Index b) {
    drlab::verify::Rational d;
    drlab::verify::exact::squared_distance(r.mesh.points[a], r.mesh.points[b], d);
    return d;
  };
  std::size_t i = 0;
  drlab::Index a = 0, b = 0;
  for (; i < r.lines.size(); ++i) {
    const json& e = r.lines[i];
    if (e.value("kind", "") != "circumcenter") continue;
    const auto t = e.at("triangle").get<std::vector<drlab::Index>>();
    const drlab::verify::Rational s = len2(e.at("short_edge")[0], e.at("short_edge")[1]);
    bool found = false;
    for (int k = 0; k < 3 && !found; ++k) {
      const drlab::verify::Rational l = len2(t[k], t[(k + 1) % 3]);
      // Longer, but within a relative 2^-40 of it (the old tie slack).
      if (l > s && l * drlab::verify::Rational(1.0 - 0x1p-40) <= s) {
        a = t[k];
        b = t[(k + 1) % 3];
        found = true;
      }
    }
    if (found) break;
  }
  ASSERT_LT(i, r.lines.size()) << "no near-isosceles circumcenter triangle in the log";
  r.lines[i]["short_edge"] = {a, b};
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  // Both claims about the edge are false: it is not the shortest (measures), and the angle
  // opposite it is not the smallest (quality: the log names no bad_edge).
  EXPECT_EQ(failed_parts(rep.check), (std::vector<std::string>{"measures", "quality"})) << dump_failed(rep.check);
}

// The final state against a kappa a hair above the mesh's smallest angle: that triangle is bad
// exactly, but within the engine's measuring slack of kappa, where a floating-point quality test
// may judge it good. "Nothing left to refine" is then neither true nor false: final_state is
// undecided (counted within_rounding), never a pass; well above the slack it FAILS.
TEST(EventReplayRederive, ABadTriangleWithinTheMeasuringSlackOfKappaLeavesTheFinalStateUndecided) {
  RealRun r = real_run(slit_square(), drlab::engines::EngineId::Ruppert, "ruppert", 20.7);
  ASSERT_EQ(r.status, "ok");
  double smallest = 180;
  for (const auto& t : r.mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const drlab::Point2 &p = r.mesh.points[t.v[k]], &a = r.mesh.points[t.v[(k + 1) % 3]],
                          &b = r.mesh.points[t.v[(k + 2) % 3]];
      const double ux = a.x - p.x, uy = a.y - p.y, vx = b.x - p.x, vy = b.y - p.y;
      smallest = std::min(smallest, std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 / M_PI);
    }
  }
  ASSERT_GT(smallest, 20.7);
  r.angle = smallest + 1e-12;  // above it by far less than the slack, far more than the reading's error
  const drlab::verify::EventReplay near = replay(r);
  EXPECT_EQ(near.check.verdict, drlab::verify::Verdict::Undecided) << dump_failed(near.check);
  const drlab::verify::Json fs = part(near.check, "final_state");
  EXPECT_GE(fs.value("within_rounding", 0), 1) << fs.dump();
  EXPECT_EQ(fs.at("count"), 0) << fs.dump();
  EXPECT_FALSE(fs.at("passed").get<bool>());
  r.angle = smallest + 0.01;
  EXPECT_EQ(replay(r).check.verdict, drlab::verify::Verdict::Fails);
}

// --max-area: a triangle attacked for its size is bad without a small angle. The run's log
// replays with the run's bound; told no bound, the replay finds circumcenters of triangles that
// pass the angle test (and, after the last event, nothing wrong: the bound only adds bad ones).
TEST(EventReplayRederive, TheSizeBoundIsPartOfTheQualityTest) {
  RealRun r = real_run(slit_square(), drlab::engines::EngineId::Adaptive, "adaptive", 26.45, 100000, 0.05);
  ASSERT_EQ(r.status, "ok");
  r.max_area = 0.05;
  EXPECT_TRUE(replay(r).check.passed) << dump_failed(replay(r).check);
  r.max_area = 0;
  const drlab::verify::EventReplay rep = replay(r);
  EXPECT_EQ(rep.check.verdict, drlab::verify::Verdict::Fails);
  EXPECT_EQ(failed_parts(rep.check), std::vector<std::string>{"quality"}) << dump_failed(rep.check);
}

// Cocircular points: the unit square's corners lie on one circle, so its Delaunay triangulation
// is not unique and either diagonal's triangles are "in the mesh" (§2.1: a triangle is Delaunay
// when its circumcircle holds no point strictly inside). The replay's triangulation has one
// diagonal; the other's triangles are a tie (every face meeting them has their circumcircle, no
// subsegment crosses them) and are present too: both attempts pass `present`, one of them as a
// tie. A triangle through a point strictly inside its circumcircle would not (see
// ACircumcenterOfATriangleNotInTheMeshFails).
TEST(EventReplayRederive, EitherDiagonalOfCocircularPointsIsPresent) {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  g.first_index = 0;
  RealRun r;
  r.meshed = g;
  r.engine = "adaptive";
  r.angle = 26.45;
  r.status = "ok";
  for (Index i = 0; i < 4; ++i) {
    r.lines.push_back({{"step", i}, {"kind", "input"}, {"id", i}, {"x", g.points[i].x}, {"y", g.points[i].y}});
  }
  const double radius = std::sqrt(0.5);
  std::uint64_t step = 4;
  for (const json& t : {json::array({0, 1, 2}), json::array({0, 1, 3})}) {
    r.lines.push_back({{"step", step++}, {"kind", "rejected"}, {"x", 0.5}, {"y", 0.5}, {"triangle", t},
                       {"circumradius", radius}, {"short_edge", {0, 1}}, {"min_angle_deg", 45.0},
                       {"encroached", json::array()}, {"reason", "outside-domain"}});
  }
  r.mesh.points = g.points;
  r.mesh.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
  r.mesh.first_index = 0;
  const drlab::verify::EventReplay rep = replay(r);
  const drlab::verify::Json present = part(rep.check, "present");
  EXPECT_TRUE(present.at("passed").get<bool>()) << present.dump();
  EXPECT_EQ(present.value("cocircular_ties", 0), 1) << present.dump();
  EXPECT_TRUE(part(rep.check, "circumcenter").at("passed").get<bool>());
  EXPECT_TRUE(part(rep.check, "measures").at("passed").get<bool>()) << dump_failed(rep.check);
  // These triangles are good (45 degrees) and (0.5, 0.5) is inside the square: the log's other
  // claims about them are false, and the replay says so.
  EXPECT_TRUE(part_failed(rep.check, "quality"));
  EXPECT_TRUE(part_failed(rep.check, "placement"));
}

}  // namespace
