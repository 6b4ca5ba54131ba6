// Hand-made event logs and the helpers that verify them (test_event_checks,
// test_event_checks_bounds): the unit square's corner halvings, the 45-degree triangle of Lemmas
// 3.2.5 and 3.3.6, Claim 2.3.1's attempts, and the readers of a report's checks. Every runner here
// turns Options::rederived_parts_gate_checks off: these logs name circumcenters no run would
// attempt (see kRederived), and a test of one inequality needs the check to decide on them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/pslg.h"
#include "verify/events/event_log.h"
#include "verify/verify.h"

namespace drlab::verify::testing {

using drlab::Index;
using drlab::Point2;
using drlab::Pslg;
using drlab::TriMesh;
using drlab::verify::CheckResult;
using drlab::verify::EventLog;
using drlab::verify::Options;
using drlab::verify::Report;
using nlohmann::json;

// The unit square triangulated after one split of its bottom side at (x, 0): vertices 0-3 the
// corners, 4 the split point (the mesh the hand-made logs below end with).
inline TriMesh unit_square_split_at(double x) {
  TriMesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {x, 0}};
  m.triangles = {{{0, 4, 3}}, {{4, 1, 2}}, {{4, 2, 3}}};
  m.first_index = 0;
  return m;
}

inline Pslg unit_square() {
  Pslg g;
  g.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  g.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  g.first_index = 0;
  return g;
}

// A hand-made run on the unit square: the bottom segment's piece at the corner (0,0) is
// halved k times, each time because a circumcenter (rejected) inside its diametral disc
// yielded to it. The midpoints end at x = 2^-k, where lfs is about 1 (the corner is a right
// angle): lfs(p)/r grows like 2^k, so for large k the run breaks Lemma 5.4.3 and Lemma 2.5.4.
struct HandRun {
  Pslg input = unit_square();
  TriMesh mesh;
  std::vector<json> lines;
  [[nodiscard]] std::string text() const {
    std::string s;
    for (const json& j : lines) s += j.dump() + "\n";
    return s;
  }
};

inline double dist(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// `prefix`: first put points on the bottom side at 0.25 and 0.75, so the halvings start from
// the piece [0, 0.25]: a Chapter IV augmentation (as Algorithm 1 puts them: the largest power
// of two in [0.2, 0.4], from each end), or two off-center splits of §6.1's imaginary input
// (each because a rejected circumcenter in the subsegment's disc yielded to it).
enum class Prefix { None, Augment, OffCenter };
// `round_triangles`: each rejected attempt names the triangle (1,0), (1,1), (0,1) (its angles
// 45, 45, 90 degrees) instead of a skinny one at the corner, so that Definition 5.3.1 has no
// sequence through it (a triangle with no angle below kappa-hat is attacked for its size: Lemma
// 5.3.3 and Corollary 5.3.4 leave it out) and the run tests the midpoints' inequalities alone.
inline HandRun corner_run(int k, Prefix prefix = Prefix::None, bool round_triangles = false) {
  const auto tri = [&](Index a, Index b) { return round_triangles ? json{1, 2, 3} : json{a, b, 3}; };
  const bool augmented = prefix != Prefix::None;
  HandRun r;
  std::vector<Point2> pts = r.input.points;
  std::uint64_t step = 0;
  for (Index i = 0; i < 4; ++i) {
    r.lines.push_back({{"step", step++}, {"kind", "input"}, {"id", i}, {"x", pts[i].x}, {"y", pts[i].y}});
  }
  Index far = 1;  // the current piece is [0, far]
  const Index first_midpoint = augmented ? 6 : 4;
  if (prefix == Prefix::Augment) {
    r.lines.push_back({{"step", step++}, {"kind", "augment"}, {"id", 4}, {"x", 0.25}, {"y", 0.0}, {"input_segment", 0},
                       {"subsegment", {0, 1}}, {"radius", 0.5}, {"cause", "augment"}});
    r.lines.push_back({{"step", step++}, {"kind", "augment"}, {"id", 5}, {"x", 0.75}, {"y", 0.0}, {"input_segment", 0},
                       {"subsegment", {4, 1}}, {"radius", 0.375}, {"cause", "augment"}});
  } else if (prefix == Prefix::OffCenter) {
    const std::pair<Point2, std::pair<Index, Index>> splits[] = {{{0.25, 0.0}, {0, 1}}, {{0.75, 0.0}, {4, 1}}};
    Index id = 4;
    for (const auto& [p, sub] : splits) {
      const Point2 c{p.x + 0.05, 0.1};  // in the subsegment's diametral disc
      const std::uint64_t rejected_step = step;
      r.lines.push_back({{"step", step++}, {"kind", "rejected"}, {"x", c.x}, {"y", c.y}, {"triangle", tri(sub.first, sub.second)},
                         {"circumradius", 1.0}, {"short_edge", {sub.first, sub.second}}, {"min_angle_deg", 10.0},
                         {"encroached", json::array({json::array({sub.first, sub.second})})}, {"reason", "encroaches"}});
      r.lines.push_back({{"step", step++}, {"kind", "segment-offcenter"}, {"id", id}, {"x", p.x}, {"y", p.y},
                         {"input_segment", 0}, {"subsegment", {sub.first, sub.second}}, {"radius", 0.25},
                         {"imaginary", true}, {"cause", "yield"}, {"yield_to_step", rejected_step},
                         {"nearest", p.x < 0.5 ? 0 : 1}, {"nearest_distance", 0.25}});
      ++id;
    }
  }
  if (augmented) {
    pts.push_back({0.25, 0});
    pts.push_back({0.75, 0});
    far = 4;
  }
  for (int i = 0; i < k; ++i) {
    const double len = pts[far].x;
    const Point2 c{len / 2, len / 4};  // inside the diametral disc of [0, far]
    const std::uint64_t rejected_step = step;
    r.lines.push_back({{"step", step++}, {"kind", "rejected"}, {"x", c.x}, {"y", c.y}, {"triangle", tri(0, far)},
                       {"circumradius", 1.0}, {"short_edge", {0, far}}, {"min_angle_deg", 10.0},
                       {"encroached", json::array({json::array({0, far})})}, {"reason", "encroaches"}});
    const Point2 m{len / 2, 0};
    const Index id = static_cast<Index>(pts.size());
    // The nearest committed point: (0,0) and the previous piece's end are equally near; the
    // smaller id wins.
    r.lines.push_back({{"step", step++}, {"kind", "midpoint"}, {"id", id}, {"x", m.x}, {"y", m.y},
                       {"input_segment", 0}, {"subsegment", {0, far}}, {"radius", len / 2}, {"cause", "yield"},
                       {"yield_to_step", rejected_step}, {"nearest", 0}, {"nearest_distance", dist(m, pts[0])}});
    pts.push_back(m);
    far = id;
  }
  r.mesh.points = pts;
  r.mesh.first_index = 0;
  // A fan from (0,1) over the bottom side's pieces, and the triangle at (1,1).
  std::vector<Index> bottom{0};
  for (Index v = static_cast<Index>(pts.size()) - 1; v >= first_midpoint; --v) bottom.push_back(v);
  if (augmented) {
    bottom.push_back(4);
    bottom.push_back(5);
  }
  bottom.push_back(1);
  for (std::size_t i = 0; i + 1 < bottom.size(); ++i) r.mesh.triangles.push_back({{bottom[i], bottom[i + 1], 3}});
  r.mesh.triangles.push_back({{1, 2, 3}});
  return r;
}

inline Report verify(const HandRun& run, const std::string& engine, std::vector<std::string> theorems = {"events"}) {
  static EventLog log;  // Options::events must outlive the call
  log = drlab::verify::parse_event_log(run.text(), "hand.jsonl");
  Options o;
  o.events = &log;
  o.engine = engine;
  o.theorems = std::move(theorems);
  o.kappa_deg = 20.7;
  o.kappa_hat_deg = 20;
  o.rederived_parts_gate_checks = false;  // a hand-made log: see kRederived below
  return drlab::verify::verify_mesh(run.input, run.mesh, o);
}

inline CheckResult check(const Report& r, const std::string& name) {  // a copy: callers pass temporaries
  const CheckResult* c = r.find(name);
  if (c == nullptr) throw std::runtime_error("no check " + name);
  return *c;
}
inline bool part_passed(const CheckResult& c, const std::string& part) {
  for (const auto& p : c.details.at("parts")) {
    if (p.at("part") == part) return p.at("passed").get<bool>();
  }
  throw std::runtime_error("no part " + part);
}
inline std::vector<std::string> failed_parts(const CheckResult& c) {
  std::vector<std::string> out;
  for (const auto& p : c.details.at("parts")) {
    if (!p.at("passed").get<bool>()) out.push_back(p.at("part").get<std::string>());
  }
  return out;
}
// The parts of event-replay that re-derive the algorithm's choices at each circumcenter (issue
// #22 req 1). The hand-made logs below name circumcenters no run would attempt (points inside
// a subsegment's disc, circumradius 1), so these parts fail on them, and only on them; the
// consistency parts are what each test below breaks one of. By default a failed re-derived part
// makes every per-event check n/a (a true theorem cannot fail on a true log); these tests of
// one inequality each turn that gate off (Options::rederived_parts_gate_checks), and
// AFalseLogGivesTheGradingChecksNoVerdict shows the default.
inline const std::vector<std::string> kRederived = {"circumcenter", "measures",  "present",    "quality",
                                             "conformality_first", "placement", "final_state"};
inline std::vector<std::string> consistency_failures(const CheckResult& c) {
  std::vector<std::string> out = failed_parts(c);
  std::erase_if(out, [](const std::string& p) { return std::find(kRederived.begin(), kRederived.end(), p) != kRederived.end(); });
  return out;
}
inline bool applicable(const CheckResult& c) { return c.details.at("applicable").get<bool>(); }
inline int case_violations(const CheckResult& c, std::size_t k) { return c.details.at("cases")[k].at("violations").get<int>(); }
inline double case_value(const CheckResult& c, std::size_t k, const char* field) {
  return c.details.at("cases")[k].at(field).get<double>();
}


// Lemma 3.3.6 on a triangle whose 45-degree corner x = (0,0) meets Assumption 3.3.3 (|x - y| = 4,
// |x - z| = 2 sqrt 2: ess = sqrt 2, within [2 cos 45, 1/cos 45]). The midpoint q = (1,1) of
// the side zx (radius sqrt 2) encroaches xy, whose midpoint p = (2,0) has r_p = 2 >= r_q and
// |p - q| = sqrt 2 >= 2 r_q sin 22.5 = 1.08: the lemma holds. A log that then splits [x, p]
// at (1,0) "because q encroached it" (q is on its closed diametral circle) claims a midpoint of
// radius 1 < r_q at distance 1 < 1.08 from q: both inequalities fail, and nothing else does.
struct TriangleRun {
  Pslg input;
  TriMesh mesh;
  std::vector<json> lines;
};
inline TriangleRun lemma_336_run(bool with_bad_split) {
  TriangleRun r;
  r.input.points = {{0, 0}, {4, 0}, {2, 2}};
  r.input.segments = {{0, 1, 0}, {1, 2, 0}, {2, 0, 0}};
  r.input.first_index = 0;
  std::uint64_t step = 0;
  for (Index i = 0; i < 3; ++i) {
    r.lines.push_back({{"step", step++}, {"kind", "input"}, {"id", i}, {"x", r.input.points[i].x},
                       {"y", r.input.points[i].y}});
  }
  // q: a circumcenter (1.2, 0.9) inside the discs of zx and xy (it lists both) yields to zx's
  // midpoint.
  r.lines.push_back({{"step", step++}, {"kind", "rejected"}, {"x", 1.2}, {"y", 0.9}, {"triangle", {0, 1, 2}},
                     {"circumradius", 2.0}, {"short_edge", {2, 0}}, {"min_angle_deg", 45.0},
                     {"encroached", json::array({json::array({2, 0}), json::array({0, 1})})}, {"reason", "encroaches"}});
  r.lines.push_back({{"step", step++}, {"kind", "midpoint"}, {"id", 3}, {"x", 1.0}, {"y", 1.0},
                     {"input_segment", 2}, {"subsegment", {2, 0}}, {"radius", std::sqrt(2.0)}, {"cause", "yield"},
                     {"yield_to_step", 3}, {"nearest", 0}, {"nearest_distance", std::sqrt(2.0)}});
  r.lines.push_back({{"step", step++}, {"kind", "midpoint"}, {"id", 4}, {"x", 2.0}, {"y", 0.0},
                     {"input_segment", 0}, {"subsegment", {0, 1}}, {"radius", 2.0}, {"cause", "encroached"},
                     {"encroached_by", 3}, {"nearest", 3}, {"nearest_distance", std::sqrt(2.0)}});
  r.mesh.points = {{0, 0}, {4, 0}, {2, 2}, {1, 1}, {2, 0}};
  r.mesh.triangles = {{{0, 4, 3}}, {{4, 1, 2}}, {{4, 2, 3}}};
  if (with_bad_split) {
    r.lines.push_back({{"step", step++}, {"kind", "midpoint"}, {"id", 5}, {"x", 1.0}, {"y", 0.0},
                       {"input_segment", 0}, {"subsegment", {0, 4}}, {"radius", 1.0}, {"cause", "encroached"},
                       {"encroached_by", 3}, {"nearest", 0}, {"nearest_distance", 1.0}});
    r.mesh.points.push_back({1, 0});
    r.mesh.triangles = {{{0, 5, 3}}, {{5, 4, 3}}, {{4, 1, 2}}, {{4, 2, 3}}};
  }
  r.mesh.first_index = 0;
  return r;
}

// Lemma 3.3.6's runs use the closed disc (q = (1,1) encroaches [x, p] from its circle).
inline Report verify_triangle(const TriangleRun& run, const std::string& engine, const std::string& theorem = "lemma-3.3.6",
                       drlab::verify::Disc disc = drlab::verify::Disc::Closed) {
  static EventLog log;
  std::string text;
  for (const json& j : run.lines) text += j.dump() + "\n";
  log = drlab::verify::parse_event_log(text, "triangle.jsonl");
  Options o;
  o.events = &log;
  o.engine = engine;
  o.theorems = {theorem};
  o.disc = disc;
  o.rederived_parts_gate_checks = false;  // a hand-made log: see kRederived
  return drlab::verify::verify_mesh(run.input, run.mesh, o);
}


// Circumcenter sequences (Definition 5.3.1) on hand-made logs. A generic runner: an input, a
// mesh, the log's lines.
inline Report verify_log(const Pslg& input, const TriMesh& mesh, const std::vector<json>& lines, const std::string& engine,
                  std::vector<std::string> theorems, double kappa_hat_deg = 20) {
  static EventLog log;
  std::string text;
  for (const json& j : lines) text += j.dump() + "\n";
  log = drlab::verify::parse_event_log(text, "sequence.jsonl");
  Options o;
  o.events = &log;
  o.engine = engine;
  o.theorems = std::move(theorems);
  o.kappa_hat_deg = kappa_hat_deg;
  o.rederived_parts_gate_checks = false;  // a hand-made log: see kRederived
  return drlab::verify::verify_mesh(input, mesh, o);
}
inline std::vector<json> input_lines(const Pslg& g) {
  std::vector<json> lines;
  for (Index i = 0; i < g.points.size(); ++i) {
    lines.push_back({{"step", i}, {"kind", "input"}, {"id", i}, {"x", g.points[i].x}, {"y", g.points[i].y}});
  }
  return lines;
}

// Lemma 3.2.5 on the same triangle: its 45-degree corner x = (0,0) meets Assumption 3.2.1
// (theta* = 45 degrees, degree 2). The good run's sequence q = (1,1) on zx, p = (2,0) on xy
// (r_1 = 2 = |x - p|) has (b) |x - q| / (2 cos 45) = 1 <= |p - q| = sqrt2 < 2, (c) lfs(p) = 2
// against (1/sin 45 + (1 + lfs(q)/r_q) 2 cos 45) sqrt2 = 6, (d) sqrt2 against (1 + 4 cos 45)
// sqrt2. The bad run adds a ping-pong that a closed disc allows at exactly 45 degrees: the
// split of [x, q] at (0.5, 0.5) "because (1, 0) encroached it" ((1, 0) is on its diametral
// circle) brings the sequence back to zx, breaking item (a) (l <= k, distinct segments) and
// nothing else; Lemma 3.2.4's proof needs the open disc (1/2 < cos^2 theta is strict).
inline TriangleRun lemma_325_ping_pong_run() {
  TriangleRun r = lemma_336_run(true);
  r.lines.push_back({{"step", 7}, {"kind", "midpoint"}, {"id", 6}, {"x", 0.5}, {"y", 0.5}, {"input_segment", 2},
                     {"subsegment", {3, 0}}, {"radius", std::sqrt(0.5)}, {"cause", "encroached"},
                     {"encroached_by", 5}, {"nearest", 0}, {"nearest_distance", std::sqrt(0.5)}});
  r.mesh.points.push_back({0.5, 0.5});
  r.mesh.triangles = {{{0, 5, 6}}, {{6, 5, 3}}, {{5, 4, 3}}, {{4, 1, 2}}, {{4, 2, 3}}};
  return r;
}

inline Report verify_lemma_325(const TriangleRun& run, const std::string& engine, drlab::verify::Disc disc) {
  return verify_triangle(run, engine, "lemma-3.2.5", disc);
}

// Claim 2.3.1 on the unit square: a committed circumcenter at (0.9, 0.5) lies in the diametral
// disc of the right side (its circle has centre (1, 0.5) and radius 0.5), so while that side is
// whole a subsegment is encroached and the claim says nothing about the next attempt; after the
// side is split at (1, 0.5) (neither half's disc holds (0.9, 0.5)) nothing is encroached. The
// attempt is the circumcenter of (0,0), (0,1), (0.9,0.5), whose circumcircle (centre (0.311, 0.5),
// radius 0.589) holds no committed point and whose centroid is in the square, logged at
// (-0.5, 0.5) and rejected as outside the domain: with nothing encroached that is what the
// claim forbids. (The check used to look at committed circumcenters only.)
inline std::vector<json> claim_231_lines(bool split_first) {
  std::vector<json> lines = input_lines(unit_square());
  lines.push_back({{"step", 4}, {"kind", "circumcenter"}, {"id", 4}, {"x", 0.9}, {"y", 0.5}, {"triangle", {1, 2, 3}},
                   {"circumradius", 0.5}, {"short_edge", {1, 2}}, {"min_angle_deg", 10.0},
                   {"encroached", json::array({json::array({1, 2})})}, {"nearest", 1},
                   {"nearest_distance", dist({0.9, 0.5}, {1, 0})}});
  if (split_first) {
    lines.push_back({{"step", 5}, {"kind", "midpoint"}, {"id", 5}, {"x", 1.0}, {"y", 0.5}, {"input_segment", 1},
                     {"subsegment", {1, 2}}, {"radius", 0.5}, {"cause", "encroached"}, {"encroached_by", 4},
                     {"nearest", 4}, {"nearest_distance", dist({1, 0.5}, {0.9, 0.5})}});
  }
  lines.push_back({{"step", lines.size()}, {"kind", "rejected"}, {"x", -0.5}, {"y", 0.5}, {"triangle", {0, 3, 4}},
                   {"circumradius", 0.589}, {"short_edge", {0, 3}}, {"min_angle_deg", 10.0},
                   {"encroached", json::array()}, {"reason", "outside-domain"}});
  return lines;
}

}  // namespace drlab::verify::testing
