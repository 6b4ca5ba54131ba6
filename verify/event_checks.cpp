#include "verify/event_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "verify/constants.h"
#include "verify/exact.h"
#include "verify/outward.h"
#include "verify/theorem_support.h"
#include "verify/theorems_augment.h"
#include "verify/verifier.h"

namespace drlab::verify {

namespace {

namespace K = constants;
using basic::Part;

bool assumption_holds(const nlohmann::json& a, const char* name) {
  for (const auto& x : a.at("assumptions")) {
    if (x.at("name") == name) return x.at("holds").get<bool>();
  }
  return false;
}

// The right side's geometry: rhs(p) = |a - b|, halved when `half` (a subsegment's radius).
struct RhsSpec {
  Point2 a, b;
  bool half = false;
};

// One case of an inequality lfs(p) <= C * rhs(p), observed at each event it covers.
struct Case {
  Case() = default;
  Case(std::string n, std::string c, double k) : name(std::move(n)), claim(std::move(c)), constant(k) {}
  std::string name;      // "midpoint provoked by an adjoining midpoint"
  std::string claim;     // "lfs(p) <= (beta + C1) |p - q|"
  double constant = 0;   // the thesis's C
  std::size_t items = 0, violations = 0, exact_decisions = 0;
  double empirical = -1;  // the largest lfs(p) / rhs(p) seen (a lower end of its enclosure)
  std::uint64_t worst_step = 0;
  Json worst_witness;
  Json witnesses = Json::array();

  // lfs(p) in `lfs`, rhs(p) in `rhs` (enclosures, not squared), rhs(p) = |spec.a - spec.b|
  // (halved when spec.half); the exact lfs(p)^2 and rhs(p)^2 decide when the enclosures cannot.
  // The first violation is kept as a reproducer seed (verify/reproducer.h).
  void observe(const LoggedEvent& e, outward::Interval lfs, outward::Interval rhs, const RhsSpec& spec,
               const LfsIndex& index, const std::function<Json()>& witness) {
    ++items;
    const outward::Interval ratio = rhs.lo > 0 ? outward::divide_by_positive(lfs, rhs) : outward::Interval{lfs.lo > 0 ? outward::kInf : 0, outward::kInf};
    bool violated = false;
    if (ratio.hi <= constant) {
      violated = false;
    } else if (ratio.lo > constant) {
      violated = true;
    } else {
      ++exact_decisions;
      Rational r2;
      exact::squared_distance(spec.a, spec.b, r2);
      if (spec.half) r2 /= 4;
      violated = index.query(e.p).lfs2 > Rational(constant) * Rational(constant) * r2;
    }
    if (ratio.lo > empirical) {
      empirical = ratio.lo;
      worst_step = e.step;
      worst_witness = witness();
    }
    if (violated) {
      ++violations;
      if (witnesses.size() < basic::kMaxListed) witnesses.push_back(witness());
      if (seed.is_null()) {
        seed = Json{{"form", "lfs"}, {"case", name},     {"claim", claim},       {"constant", constant}, {"step", e.step},
                    {"line", e.line},   {"kind", to_string(e.kind)}, {"p", {e.p.x, e.p.y}},
                    {"rhs", {{"a", {spec.a.x, spec.a.y}}, {"b", {spec.b.x, spec.b.y}}, {"half", spec.half}}},
                    {"lfs", lfs.lo},    {"rhs_value", rhs.lo}};
      }
    }
  }
  // A ratio left/right (its lower end `ratio_lo`) whose violation the caller decided exactly;
  // `seed` is what the reproducer of its first violation holds (verify/reproducer.h).
  void observe_ratio(const LoggedEvent& e, double ratio_lo, bool violated, const std::function<Json()>& witness,
                     const std::function<Json()>& make_seed) {
    ++items;
    if (ratio_lo > empirical) {
      empirical = ratio_lo;
      worst_step = e.step;
      worst_witness = witness();
    }
    if (violated) {
      ++violations;
      if (witnesses.size() < basic::kMaxListed) witnesses.push_back(witness());
      if (seed.is_null()) {
        seed = make_seed();
        seed["case"] = name;
        seed["claim"] = claim;
        if (!seed.contains("constant")) seed["constant"] = constant;  // an "lfs" seed states its own
        seed["step"] = e.step;
        seed["line"] = e.line;
        seed["kind"] = to_string(e.kind);
      }
    }
  }
  // The same without a verdict: what `measured_without_hypothesis` reports when a hypothesis
  // (or the constant itself) is missing -- the ratios seen, no violations, no constant.
  [[nodiscard]] Json to_measured_json() const {
    Json j = to_json();
    for (const char* f : {"violations", "violation_witnesses", "worst_ratio"}) j.erase(f);
    j["thesis_constant"] = nullptr;
    return j;
  }
  Json seed;  // the first violation: what a reproducer needs
  [[nodiscard]] Json to_json() const {
    Json j{{"case", name}, {"claim", claim}, {"events", items}, {"violations", violations},
           {"thesis_constant", constant}};
    j["empirical_constant"] = items > 0 ? Json(empirical) : Json(nullptr);
    j["worst_ratio"] = items > 0 ? Json(empirical / constant) : Json(nullptr);
    j["worst_step"] = items > 0 ? Json(worst_step) : Json(nullptr);
    if (items > 0) j["worst"] = worst_witness;
    j["exact_decisions"] = exact_decisions;
    if (!witnesses.empty()) j["violation_witnesses"] = witnesses;
    return j;
  }
};

// What every per-event check requires of the run: a replay whose claims are all true, of the
// whole log. Empty when it holds.
std::string replay_not_met(const EventCheckInput& in) {
  if (!in.replay.complete) return "the whole event log replayed (it was cut or stopped early)";
  if (!in.replay.check.passed) return "an event log whose claims are true (the event-replay check failed)";
  return {};
}

outward::Interval sqrt_of(outward::Interval d2) { return outward::sqrt(d2); }

outward::Interval lfs_of(const EventCheckInput& in, const Point2& p) {
  const auto [lo, hi] = in.lfs.enclose_lfs(p);
  return {lo, hi};
}

Json point_json(const EventReplay& r, Index v) {
  return Json{{"id", v}, {"x", r.points[v].x}, {"y", r.points[v].y}, {"kind", to_string(r.kind[v])},
              {"step", r.step[v]}};
}
Json event_witness(const LoggedEvent& e, const outward::Interval& lfs) {
  return Json{{"step", e.step}, {"line", e.line}, {"kind", to_string(e.kind)}, {"x", e.p.x}, {"y", e.p.y},
              {"lfs", lfs.lo}};
}

// The common shape of a per-event result.
CheckResult finish(const char* name, const char* what, Json details, const std::vector<Case>& cases,
                   std::vector<Part*> parts = {}) {
  CheckResult r;
  r.name = name;
  r.what = what;
  std::size_t items = 0, violations = 0;
  Json cj = Json::array();
  double worst = -1;
  const Case* worst_case = nullptr;
  for (const Case& c : cases) {
    items += c.items;
    violations += c.violations;
    cj.push_back(c.to_json());
    if (c.items > 0 && c.empirical / c.constant > worst) {
      worst = c.empirical / c.constant;
      worst_case = &c;
    }
  }
  bool parts_ok = true;
  Json pj = Json::array();
  for (Part* p : parts) {
    parts_ok = parts_ok && p->passed();
    violations += p->count;
    pj.push_back(p->to_json());
  }
  details["applicable"] = true;
  details["events_checked"] = items;
  details["cases"] = cj;
  if (!parts.empty()) details["parts"] = pj;
  r.details = std::move(details);
  r.passed = violations == 0 && parts_ok;
  if (worst_case != nullptr) {
    r.worst = Json{{"ratio", worst}, {"case", worst_case->name}, {"step", worst_case->worst_step},
                   {"empirical_constant", worst_case->empirical}, {"thesis_constant", worst_case->constant}};
    r.witness = worst_case->violations > 0 ? worst_case->witnesses[0] : worst_case->worst_witness;
  }
  for (const Case& c : cases) {
    if (c.violations > 0) {
      r.witness = c.witnesses[0];
      // What `drlab verify --reproducer` re-checks on its own (verify/reproducer.h); the caller
      // (verify_cli.cpp) adds the input and the options and writes it beside the report.
      if (!r.details.contains("violation")) r.details["violation"] = c.seed;
    }
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %zu events, %zu violation(s), worst ratio %.3g", r.passed ? "holds" : "FAILS",
                items, violations, worst);
  r.summary = buf;
  return r;
}

bool is_circumcenter_attempt(const LoggedEvent& e) {
  // (QUALITY) commits p, or attempts to and yields: a circumcenter rejected for another reason
  // (outside the domain, at the precision floor) was never an attempt of the thesis's algorithm.
  return e.kind == LoggedKind::Circumcenter || (e.kind == LoggedKind::Rejected && e.reason == "encroaches");
}

// ---- Claim 2.3.1 ---------------------------------------------------------------------------

CheckResult claim_2_3_1(const EventCheckInput& in) {
  const char* name = "claim-2.3.1";
  const char* what = "every committed circumcenter lies in the domain";
  Json details{{"theorem", "Claim 2.3.1"}};
  if (const std::string b = replay_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  for (const char* c : {"complex", "holes"}) {
    const CheckResult* r = in.basic.find(c);
    if (r == nullptr || !r->passed) {
      return not_applicable(name, what, details,
                            std::string("a mesh that covers exactly the domain (the ") + c + " check failed)");
    }
  }
  // The mesh covers exactly the domain (complex + holes): a vertex lies in the closed domain
  // when a mesh triangle uses it, and a committed point no triangle uses is outside it (the
  // engines keep every committed point as a vertex: the final_set part of the replay).
  std::vector<std::uint8_t> used(in.mesh.points.size(), 0);
  for (const TriMesh::Triangle& t : in.mesh.triangles) {
    for (Index v : t.v) {
      if (v < used.size()) used[v] = 1;
    }
  }
  Part part{"in_domain", "each committed circumcenter is a vertex of a triangle of the mesh, which covers exactly the "
                         "domain"};
  std::size_t items = 0;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    if (e.kind != LoggedKind::Circumcenter) continue;
    ++items;
    if (e.id >= used.size() || used[e.id] == 0) {
      part.add([&] { return Json{{"step", e.step}, {"line", e.line}, {"id", e.id}, {"x", e.p.x}, {"y", e.p.y}}; });
    }
  }
  CheckResult r;
  r.name = name;
  r.what = what;
  r.passed = part.passed();
  details["applicable"] = true;
  details["events_checked"] = items;
  details["parts"] = Json::array({part.to_json()});
  r.details = std::move(details);
  r.worst = Json{{"outside", part.count}};
  if (!part.witnesses.empty()) r.witness = part.witnesses[0];
  r.summary = std::string(r.passed ? "holds" : "FAILS") + ": " + std::to_string(part.count) + " of " +
              std::to_string(items) + " committed circumcenters outside the domain";
  return r;
}

// Chapter III's lemmas about subsegments (Claim 3.3.4, Lemmas 3.2.5, 3.3.6) are about midpoint
// splitting of the input's own segments: an engine that splits at midpoints (ruppert, or
// adaptive, which differs only in its quality test) and a log with no augmenter, presplit or
// off-center split. Empty when that holds.
std::string midpoint_splitting_not_met(const EventCheckInput& in, Json& details) {
  details["engine"] = in.options.engine.empty() ? Json(nullptr) : Json(in.options.engine);
  if (in.options.engine != "ruppert" && in.options.engine != "adaptive") {
    return "midpoint splitting (engine ruppert or adaptive)";
  }
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind == LoggedKind::Augment || e.kind == LoggedKind::Presplit || e.kind == LoggedKind::SegmentOffCenter) {
      return std::string("every split a midpoint split of an input segment (the log has a ") + to_string(e.kind) +
             " split: the claim is then about the augmented input's segments)";
    }
  }
  return {};
}

// ---- Claim 3.3.4 ---------------------------------------------------------------------------

// Claim 3.3.4 under midpoint splitting: every current segment (a, b) on input segment (x, y)
// has log2(|x - y|/|a - b|) a nonnegative integer, and |x - a|/|a - b| (and the same for y, b)
// zero or an integral power of two. Checked on the two pieces each midpoint split creates (the
// input segments themselves have ratio 1). The claim is about exact midpoints; the engine's are
// rounded to doubles, which moves each endpoint by at most about an ulp U of the coordinates,
// so a length (or position) is accepted when it is within 4U of the claimed one: the count of
// exact agreements is reported beside it. The second part as printed is not what the proof of
// Lemma 3.3.6 uses: it uses "a nonnegative integer" (k = |x - a|/(2 r_p)), and the printed
// "power of two" is false already for the second split of a segment ([4, 6] on [0, 8] has
// |x - b|/|a - b| = 3). The check decides the integer form and counts the pieces that break the
// printed one as a finding (`printed_form`), with a witness, without failing on them.
CheckResult claim_3_3_4(const EventCheckInput& in) {
  const char* name = "claim-3.3.4";
  const char* what = "under midpoint splitting every current segment (a, b) on input segment (x, y) has "
                     "|x - y|/|a - b| = 2^k, k >= 0, and |x - a|/|a - b| a nonnegative integer";
  Json details{{"theorem", "Claim 3.3.4"}};
  if (const std::string b = replay_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  if (const std::string b = midpoint_splitting_not_met(in, details); !b.empty()) {
    return not_applicable(name, what, details, b);
  }
  const EventReplay& r = in.replay;
  Part lengths{"lengths", "each new piece has |x - y|/|a - b| = 2^k for an integer k >= 1 (within 4 ulps of the "
                          "coordinates)"};
  Part positions{"positions", "each new piece's endpoints are at integer multiples of its length from x and from y "
                              "(within 4 ulps of the coordinates)"};
  std::size_t pieces = 0, exact_lengths = 0, printed_breaks = 0;
  Json printed_witness = nullptr;
  int deepest = 0;
  using LD = long double;
  const auto len = [](const Point2& a, const Point2& b) {
    return std::hypot(static_cast<LD>(a.x) - b.x, static_cast<LD>(a.y) - b.y);
  };
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint) continue;
    const Segment& sg = in.input.segments[static_cast<std::size_t>(e.input_segment)];
    const Point2& x = in.input.points[sg.a];
    const Point2& y = in.input.points[sg.b];
    const LD whole = len(x, y);
    for (const std::pair<Index, Index>& piece_ends : {std::pair{e.sub_a, e.id}, std::pair{e.id, e.sub_b}}) {
      // Not a structured binding: clang 14 (the fuzz build) cannot capture one in a lambda.
      const Index u = piece_ends.first, v = piece_ends.second;
      const Point2& a = r.points[u];
      const Point2& b = r.points[v];
      ++pieces;
      const LD piece = len(a, b);
      const double big = std::max({std::abs(x.x), std::abs(x.y), std::abs(y.x), std::abs(y.y), std::abs(a.x),
                                   std::abs(a.y), std::abs(b.x), std::abs(b.y)});
      const LD slack = 4 * static_cast<LD>(basic::ulp_of(big));
      // In long double throughout: at the precision floor a piece can be 10^-310 of its
      // segment, past double's range (the ratio would overflow to inf).
      const int k = static_cast<int>(std::lround(std::log2(whole) - std::log2(piece)));
      const LD ideal = std::ldexp(whole, -k);
      deepest = std::max(deepest, k);
      const auto witness = [&] {
        return Json{{"step", e.step}, {"line", e.line}, {"piece", {u, v}}, {"input_segment", e.input_segment},
                    {"log2_ratio", static_cast<double>(std::log2(whole) - std::log2(piece))}};
      };
      if (k < 1 || std::abs(piece - ideal) > slack) {
        lengths.add(witness);
        continue;
      }
      Rational w2, p2;
      exact::squared_distance(x, y, w2);
      exact::squared_distance(a, b, p2);
      if (w2 == p2 * Rational(Integer(1) << (2 * k))) ++exact_lengths;
      bool printed_ok = true;
      for (const Point2* end : {&x, &y}) {
        for (const Point2* q : {&a, &b}) {
          const LD t = len(*end, *q) / ideal;
          const LD j = std::round(t);
          if (std::abs(len(*end, *q) - j * ideal) > slack * (1 + j)) {
            positions.add(witness);
          } else if (j != 0 && std::exp2(std::round(std::log2(j))) != j) {
            printed_ok = false;
          }
        }
      }
      if (!printed_ok) {
        ++printed_breaks;
        if (printed_witness.is_null()) printed_witness = witness();
      }
    }
  }
  CheckResult res;
  res.name = name;
  res.what = what;
  res.passed = lengths.passed() && positions.passed();
  details["applicable"] = true;
  details["events_checked"] = pieces;
  details["exact_lengths"] = exact_lengths;
  details["deepest_k"] = deepest;
  details["printed_form"] = Json{{"claim", "|x - a|/|a - b| is zero or an integral power of two (as printed)"},
                                 {"pieces_breaking_it", printed_breaks},
                                 {"witness", printed_witness},
                                 {"note", "the proof of Lemma 3.3.6 uses 'a nonnegative integer', which is checked"}};
  details["parts"] = Json::array({lengths.to_json(), positions.to_json()});
  res.details = std::move(details);
  res.worst = Json{{"lengths", lengths.count}, {"positions", positions.count}, {"deepest_k", deepest}};
  if (!lengths.witnesses.empty()) res.witness = lengths.witnesses[0];
  else if (!positions.witnesses.empty()) res.witness = positions.witnesses[0];
  res.summary = std::string(res.passed ? "holds" : "FAILS") + ": " + std::to_string(pieces) + " pieces (" +
                std::to_string(exact_lengths) + " exactly), deepest k " + std::to_string(deepest) + "; " +
                std::to_string(printed_breaks) + " break the printed power-of-two form";
  return res;
}

// ---- Lemma 3.3.6 ---------------------------------------------------------------------------

// Lemma 3.3.6: a midpoint p whose subsegment (radius r_p) was encroached by a committed midpoint
// q (radius r_q) on an adjoining input segment, the two meeting at x with angle theta, has
// r_q <= r_p and |p - q| >= 2 r_q sin(theta/2). Both are decided exactly (the radii from the
// split subsegments' endpoints, the second by lemma_3_3_6_separation_holds). Like Claim 3.3.4
// the lemma is about exact midpoints and the engine's are rounded to doubles, and both sides
// are equal in symmetric configurations (two equal segments halved alike; p and q at the same
// distance from x), so an exact failure by at most 8 ulps of the coordinates is counted as
// `within_rounding`, reported, and not a violation.
CheckResult lemma_3_3_6(const EventCheckInput& in) {
  const char* name = "lemma-3.3.6";
  const char* what = "a midpoint p provoked by a committed midpoint q on an adjoining input segment (angle theta) "
                     "has r_q <= r_p and |p - q| >= 2 r_q sin(theta/2)";
  Json details{{"theorem", "Lemma 3.3.6"}};
  if (const std::string b = replay_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  // Chapter III proves it for the Delaunay Refinement Algorithm; §5.4 (before Lemma 5.4.2)
  // carries it to the adaptive variant, which differs only in its test for skinny angles.
  if (const std::string b = midpoint_splitting_not_met(in, details); !b.empty()) {
    return not_applicable(name, what, details, b);
  }
  const nlohmann::json& a = in.assumptions.get();
  if (!assumption_holds(a, "Assumption 3.3.3")) return not_applicable(name, what, details, "Assumption 3.3.3");
  std::vector<Case> cases(2);
  cases[0] = {"radius order", "r_q / r_p <= 1", 1};
  cases[1] = {"separation", "2 r_q sin(theta/2) / |p - q| <= 1", 1};
  std::size_t rounding[2] = {0, 0};
  const EventReplay& r = in.replay;
  using LD = long double;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    if (e.kind != LoggedKind::Midpoint || e.cause != LoggedCause::Encroached || e.encroached_by == kNoIndex) continue;
    const Index q = e.encroached_by;
    if (q >= r.kind.size() || r.kind[q] != LoggedKind::Midpoint) continue;
    const int t = r.segment[q];
    if (t < 0 || t == e.input_segment || e.input_segment < 0) continue;
    const Segment& sp = in.input.segments[static_cast<std::size_t>(e.input_segment)];
    const Segment& sq = in.input.segments[static_cast<std::size_t>(t)];
    Index xi = kNoIndex;
    if (sp.a == sq.a || sp.a == sq.b) xi = sp.a;
    else if (sp.b == sq.a || sp.b == sq.b) xi = sp.b;
    if (xi == kNoIndex) continue;  // disjoint segments: not the lemma's case
    const Point2& x = in.input.points[xi];
    const Point2& y = in.input.points[sp.a == xi ? sp.b : sp.a];
    const Point2& z = in.input.points[sq.a == xi ? sq.b : sq.a];
    const LoggedEvent& eq = in.log.events[r.event[q]];
    const Point2 &pa = r.points[e.sub_a], &pb = r.points[e.sub_b];
    const Point2 &qc = r.points[eq.sub_a], &qd = r.points[eq.sub_b];
    const Point2& qp = r.points[q];
    Rational lp2, lq2, d2;
    exact::squared_distance(pa, pb, lp2);
    exact::squared_distance(qc, qd, lq2);
    exact::squared_distance(e.p, qp, d2);
    const LD rp = std::sqrt(static_cast<LD>(exact::approx(lp2))) / 2;
    const LD rq = std::sqrt(static_cast<LD>(exact::approx(lq2))) / 2;
    const LD dist = std::sqrt(static_cast<LD>(exact::approx(d2)));
    const LD ux = static_cast<LD>(y.x) - x.x, uy = static_cast<LD>(y.y) - x.y;
    const LD vx = static_cast<LD>(z.x) - x.x, vy = static_cast<LD>(z.y) - x.y;
    const LD cos_theta = std::clamp((ux * vx + uy * vy) / (std::hypot(ux, uy) * std::hypot(vx, vy)), LD(-1), LD(1));
    const LD bound = 2 * rq * std::sqrt((1 - cos_theta) / 2);  // 2 r_q sin(theta/2)
    double big = 0;
    for (const Point2* u : {&e.p, &qp, &pa, &pb, &qc, &qd, &x}) big = std::max({big, std::abs(u->x), std::abs(u->y)});
    const LD slack = 8 * static_cast<LD>(basic::ulp_of(big));
    const auto witness = [&] {
      Json w{{"step", e.step}, {"line", e.line}, {"p", {e.p.x, e.p.y}}, {"q", point_json(r, q)},
             {"r_p", static_cast<double>(rp)}, {"r_q", static_cast<double>(rq)}, {"distance", static_cast<double>(dist)},
             {"theta_deg", static_cast<double>(std::acos(cos_theta) * 180 / std::acos(LD(-1)))}};
      return w;
    };
    const auto seed = [&] {
      return Json{{"form", "lemma-3.3.6"},
                  {"p", {e.p.x, e.p.y}}, {"p_subsegment", {{pa.x, pa.y}, {pb.x, pb.y}}},
                  {"q", {qp.x, qp.y}},   {"q_subsegment", {{qc.x, qc.y}, {qd.x, qd.y}}},
                  {"x", {x.x, x.y}},     {"y", {y.x, y.y}}, {"z", {z.x, z.y}},
                  {"r_p", static_cast<double>(rp)}, {"r_q", static_cast<double>(rq)},
                  {"distance", static_cast<double>(dist)}};
    };
    // r_q <= r_p: |c - d|^2 <= |a - b|^2.
    bool bad = lq2 > lp2;
    if (bad && 2 * (rq - rp) <= slack) {
      bad = false;
      ++rounding[0];
    }
    cases[0].observe_ratio(e, static_cast<double>(rq / rp), bad, witness, seed);
    bad = !lemma_3_3_6_separation_holds(e.p, qp, lq2 / 4, x, y, z);
    if (bad && bound - dist <= slack) {
      bad = false;
      ++rounding[1];
    }
    cases[1].observe_ratio(e, dist > 0 ? static_cast<double>(bound / dist) : INFINITY, bad, witness, seed);
  }
  details["within_rounding"] = Json{{"radius_order", rounding[0]}, {"separation", rounding[1]},
                                    {"note", "exact failures by at most 8 ulps of the coordinates (rounded midpoints), "
                                             "not counted as violations"}};
  return finish(name, what, std::move(details), cases);
}

// ---- Lemma 5.3.3 and Corollary 5.3.4: circumcenter sequences --------------------------------

// Definition 5.3.1 reconstructed from the log: b_i is the circumcenter of a triangle whose edge
// opposite its attacked angle (< kappa-hat; the log's `bad_edge` when it is not the smallest
// angle, else `short_edge`) has b_{i-1} as its more recently committed endpoint (the larger id:
// ids are in commit order, input points in file order -- the thesis's "total order on input
// points") and a_{i-1} as the other. The sequence ends backwards at the first b_0 that is not
// a circumcenter (an input point, a midpoint, an off-center point).
struct SequenceLink {
  Index b, a;  // b_i, a_i (a_{l-1} is kNoIndex: the last element has no short edge of its own)
};

// The maximal circumcenter sequence ending with the circumcenter attempt of event `i`, b_{l-1}
// first (so index k of the result is b_{l-1-k}); b_{l-1} itself is represented by kNoIndex
// (a rejected circumcenter has no id) and its point is the event's.
std::vector<SequenceLink> circumcenter_sequence(const EventCheckInput& in, std::size_t i) {
  const EventReplay& r = in.replay;
  std::vector<SequenceLink> out;
  out.push_back({kNoIndex, kNoIndex});
  std::size_t at = i;
  for (std::size_t guard = 0; guard <= r.points.size(); ++guard) {
    const LoggedEvent& e = in.log.events[at];
    const bool bad = e.bad_a != kNoIndex && e.bad_b != kNoIndex;
    const Index u = bad ? e.bad_a : e.short_a, v = bad ? e.bad_b : e.short_b;
    if (u == kNoIndex || v == kNoIndex || u >= r.points.size() || v >= r.points.size()) break;
    const Index b = std::max(u, v), a = std::min(u, v);
    out.push_back({b, a});
    if (r.kind[b] != LoggedKind::Circumcenter) break;
    at = r.event[b];
  }
  return out;
}

// One comparison lhs < rhs (or <=) of lengths enclosed by outward-rounded intervals: holds when
// the enclosures decide it, violated when they decide the opposite by more than 8 ulps of the
// coordinates (an engine's circumcenters and midpoints are rounded to doubles: b_i is then not
// exactly equidistant from its triangle's corners), else `within_rounding` (no verdict).
struct LengthComparison {
  std::size_t within_rounding = 0;
  bool violated(outward::Interval lhs, outward::Interval rhs, double big) {
    if (lhs.hi < rhs.lo) return false;
    if (lhs.lo - rhs.hi > 8 * basic::ulp_of(big)) return true;
    ++within_rounding;
    return false;
  }
};

// A reproducer seed of a comparison F |a - b| < G |c - d| (<= unless strict): what
// `drlab verify --reproducer` re-checks exactly (F, G as the doubles the check used).
Json lengths_seed(const Point2& a, const Point2& b, double f, const Point2& c, const Point2& d, double g, bool strict) {
  return Json{{"form", "lengths"},
              {"lhs", {{"a", {a.x, a.y}}, {"b", {b.x, b.y}}, {"factor", f}}},
              {"rhs", {{"a", {c.x, c.y}}, {"b", {d.x, d.y}}, {"factor", g}}},
              {"strict", strict}};
}

outward::Interval length_of(const Point2& a, const Point2& b) { return outward::length(a.x, a.y, b.x, b.y); }
double mid(outward::Interval x) { return 0.5 * (x.lo + x.hi); }
double ratio_of(outward::Interval lhs, outward::Interval rhs) {
  return mid(rhs) > 0 ? mid(lhs) / mid(rhs) : (mid(lhs) > 0 ? INFINITY : 0);
}

// ---- Lemma 3.2.5: encroachment sequences ----------------------------------------------------

// cos of the angle yxz, enclosed (the exact points' dot product over the product of lengths).
outward::Interval cos_at(const Point2& x, const Point2& y, const Point2& z) {
  using outward::point;
  const outward::Interval ux = point(y.x) - point(x.x), uy = point(y.y) - point(x.y);
  const outward::Interval vx = point(z.x) - point(x.x), vy = point(z.y) - point(x.y);
  const outward::Interval n = outward::sqrt(outward::squared_distance(x.x, x.y, y.x, y.y) *
                                            outward::squared_distance(x.x, x.y, z.x, z.y));
  outward::Interval c = outward::divide_by_positive(ux * vx + uy * vy, n);
  c.lo = std::max(c.lo, -1.0);
  c.hi = std::min(c.hi, 1.0);
  return c;
}

// Lemma 3.2.5 (Assumption 3.2.1) on the encroachment sequences (Definition 2.5.2) the log
// records. For each committed midpoint p_{l-1} whose subsegment was encroached by a committed
// midpoint p_{l-2} on an adjoining input segment (meeting it at x), the sequence is followed
// backwards through each midpoint's logged `encroached_by` while that is a midpoint on an
// input segment with endpoint x: the maximal encroachment sequence radial about x that the log
// names (the log names one encroaching point per split; the lemma holds for every sequence, so
// checking the named one is sound). Every suffix p_s, ..., p_{l-1} is itself such a sequence
// with p_s as its p_0, so each event checks the lemma's items at j = l - 1 for every start s
// (the earlier j are checked at their own events):
//   (a) the sequence's segments are distinct (so l <= k, the degree of x), each step goes to
//       the next segment around x (no segment of x strictly inside the angle), at an acute
//       angle;  x is an endpoint of p_{l-1}'s subsegment (Lemma 3.1.3, so r = |x - p|);
//   (b) |x - p_s| prod_{i=s}^{l-2} 1/(2 cos theta_i) <= |p_{l-1} - p_{l-2}| < r_{l-1};
//   (c) lfs(p_{l-1}) <= (1/sin theta_{l-2} + (1 + lfs(p_s)/r_s) prod 2 cos theta_i) |p_{l-1} - p_{l-2}|;
//   (d) |p_{l-1} - p_s| <= (1 + 2 cos theta_{l-2} + prod 2 cos theta_i) |p_{l-1} - p_{l-2}|.
// The constants depend on the sequence, so each case reports left / right (its constant 1).
// Lengths are enclosed outward; like Lemma 5.3.3 a failure by at most 8 ulps of the
// coordinates (rounded midpoints) is `within_rounding`, not a violation. The strict "<" of (b)
// is Lemma 3.1.4's open disc (l. 226: "inside the diametral circumball"); a run with
// `--disc closed` may encroach from the circle itself, counted as `on_circle` and allowed.
CheckResult lemma_3_2_5(const EventCheckInput& in) {
  const char* name = "lemma-3.2.5";
  const char* what = "along every encroachment sequence radial about an input point x: distinct consecutive "
                     "segments (l <= k), |x - p_0| prod 1/(2 cos theta_i) <= |p_j - p_{j-1}| < r_j = |x - p_j|, and "
                     "the bounds (c) on lfs(p_j) and (d) on |p_{l-1} - p_0|";
  Json details{{"theorem", "Lemma 3.2.5"}};
  if (const std::string b = replay_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  // Its proof uses only Lemmas 3.1.3, 3.1.4 and 3.2.4: geometry of midpoint-split subsegments,
  // which the adaptive variant shares (it differs only in its quality test).
  if (const std::string b = midpoint_splitting_not_met(in, details); !b.empty()) {
    return not_applicable(name, what, details, b);
  }
  if (!assumption_holds(in.assumptions.get(), "Assumption 3.2.1")) {
    return not_applicable(name, what, details, "Assumption 3.2.1");
  }
  const bool closed = in.options.disc == Disc::Closed;
  details["disc"] = closed ? "closed" : "open";
  const EventReplay& r = in.replay;
  std::vector<std::vector<int>> incident(in.input.points.size());
  for (std::size_t s = 0; s < in.input.segments.size(); ++s) {
    incident[in.input.segments[s].a].push_back(static_cast<int>(s));
    incident[in.input.segments[s].b].push_back(static_cast<int>(s));
  }
  const auto other_end = [&](int s, Index x) -> const Point2& {
    const Segment& sg = in.input.segments[static_cast<std::size_t>(s)];
    return in.input.points[sg.a == x ? sg.b : sg.a];
  };
  const auto has_end = [&](int s, Index x) {
    const Segment& sg = in.input.segments[static_cast<std::size_t>(s)];
    return sg.a == x || sg.b == x;
  };
  const auto event_of = [&](Index v) -> const LoggedEvent& { return in.log.events[r.event[v]]; };
  const auto radius_of = [&](Index v) {
    const LoggedEvent& ev = event_of(v);
    return length_of(r.points[ev.sub_a], r.points[ev.sub_b]) * outward::point(0.5);
  };
  Part consecutive{"consecutive", "the sequence's input segments are distinct (l <= k) and each step goes to the "
                                  "next segment around x at an acute angle (item (a))"};
  Part x_endpoint{"x_endpoint", "x is an endpoint of the encroached subsegment, so r_j = |x - p_j| (Lemma 3.1.3)"};
  std::vector<Case> cases(4);
  cases[0] = {"(b) lower", "|x - p_0| prod 1/(2 cos theta_i) / |p_j - p_{j-1}| <= 1", 1};
  cases[1] = {"(b) upper", closed ? "|p_j - p_{j-1}| / r_j <= 1 (closed disc)" : "|p_j - p_{j-1}| / r_j < 1", 1};
  cases[2] = {"(c)", "lfs(p_j) / ((1/sin theta_{j-1} + (1 + lfs(p_0)/r_0) prod 2 cos theta_i) |p_j - p_{j-1}|) <= 1",
              1};
  cases[3] = {"(d)", "|p_{l-1} - p_0| / ((1 + 2 cos theta_{l-2} + prod 2 cos theta_i) |p_{l-1} - p_{l-2}|) <= 1", 1};
  LengthComparison cmp;
  std::size_t sequences = 0, longest = 0, on_circle = 0;
  std::map<std::size_t, std::size_t> lengths;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint || e.cause != LoggedCause::Encroached || e.encroached_by == kNoIndex) continue;
    const Index q = e.encroached_by;
    if (q >= r.kind.size() || r.kind[q] != LoggedKind::Midpoint || e.input_segment < 0) continue;
    const int sp = e.input_segment, sq = r.segment[q];
    if (sq < 0 || sq == sp) continue;
    const Segment& a = in.input.segments[static_cast<std::size_t>(sp)];
    const Index xi = has_end(sq, a.a) ? a.a : has_end(sq, a.b) ? a.b : kNoIndex;
    if (xi == kNoIndex) continue;  // disjoint segments: no sequence radial about a point
    const Point2& x = in.input.points[xi];
    const std::size_t k = incident[xi].size();
    // Backwards from p_{l-1}; a sequence longer than 2k + 1 has already broken (a).
    std::vector<Index> seq{e.id, q};
    for (Index cur = q; seq.size() <= 2 * k + 1;) {
      const LoggedEvent& ce = event_of(cur);
      if (ce.cause != LoggedCause::Encroached || ce.encroached_by == kNoIndex) break;
      const Index c = ce.encroached_by;
      if (c >= r.kind.size() || r.kind[c] != LoggedKind::Midpoint || r.segment[c] < 0 || !has_end(r.segment[c], xi)) {
        break;
      }
      seq.push_back(c);
      cur = c;
    }
    std::reverse(seq.begin(), seq.end());
    const std::size_t l = seq.size();
    ++sequences;
    longest = std::max(longest, l);
    ++lengths[l];
    const auto P = [&](std::size_t j) -> const Point2& { return r.points[seq[j]]; };
    const auto S = [&](std::size_t j) { return r.segment[seq[j]]; };
    double big = std::max(std::abs(x.x), std::abs(x.y));
    for (std::size_t j = 0; j < l; ++j) big = std::max({big, std::abs(P(j).x), std::abs(P(j).y)});
    const auto witness = [&](std::size_t start, const char* which) {
      Json ids = Json::array(), segs = Json::array();
      for (std::size_t j = 0; j < l; ++j) {
        ids.push_back(seq[j]);
        segs.push_back(S(j));
      }
      return Json{{"step", e.step}, {"line", e.line}, {"x", {x.x, x.y}}, {"x_id", xi}, {"degree_k", k},
                  {"sequence_ids", ids}, {"sequence_segments", segs}, {"start", start}, {"which", which}};
    };
    // (a): distinct segments, each step to the next one around x, at an acute angle.
    bool acute = true, ok_a = true;
    std::vector<outward::Interval> cosines(l - 1);
    for (std::size_t i = 0; i + 1 < l; ++i) {
      const Point2& u = other_end(S(i), xi);
      const Point2& v = other_end(S(i + 1), xi);
      Rational dot;
      exact::dot(x, u, v, dot);
      if (dot.sign() <= 0) acute = false;
      const int o = exact::orient(x, u, v);
      bool next = o != 0;
      for (int w : incident[xi]) {
        if (!next || w == S(i) || w == S(i + 1)) continue;
        const Point2& t = other_end(w, xi);
        if (exact::orient(x, u, t) == o && exact::orient(x, t, v) == o) next = false;
      }
      for (std::size_t j = 0; j < i + 1; ++j) next = next && S(j) != S(i + 1);
      ok_a = ok_a && next && dot.sign() > 0;
      cosines[i] = cos_at(x, u, v);
    }
    if (!ok_a) consecutive.add([&] { return witness(0, "(a)"); });
    const LoggedEvent& last = e;
    const Point2 &sa = r.points[last.sub_a], &sb = r.points[last.sub_b];
    if (!(sa.x == x.x && sa.y == x.y) && !(sb.x == x.x && sb.y == x.y)) {
      x_endpoint.add([&] { return witness(0, "x_endpoint"); });
    }
    // (b) upper, decided exactly: the encroachment itself (strict for the open disc).
    const outward::Interval step_len = length_of(P(l - 1), P(l - 2));
    {
      const int sign = exact::diametral_sign(sa, sb, P(l - 2));
      const bool bad = sign > 0 || (sign == 0 && !closed);
      if (sign == 0 && closed) ++on_circle;
      const outward::Interval rr = radius_of(seq[l - 1]);
      cases[1].observe_ratio(e, ratio_of(step_len, rr), bad, [&] { return witness(l - 2, "(b) upper"); },
                             [&] { return lengths_seed(P(l - 1), P(l - 2), 1, sa, sb, 0.5, !closed); });
    }
    if (!acute) continue;  // the factors 1/(2 cos theta) are meaningless: (a) has failed
    // prod_{i=s}^{l-2} 2 cos theta_i for each start s.
    std::vector<outward::Interval> prod(l - 1);
    outward::Interval acc = outward::point(1);
    for (std::size_t s = l - 1; s-- > 0;) {
      acc = acc * (outward::point(2) * cosines[s]);
      prod[s] = acc;
    }
    const outward::Interval c_last = cosines[l - 2];
    const outward::Interval sin_last =
        outward::sqrt(outward::Interval{std::max(0.0, (outward::point(1) - outward::square(c_last)).lo),
                                        (outward::point(1) - outward::square(c_last)).hi});
    const outward::Interval lfs_last = lfs_of(in, P(l - 1));
    for (std::size_t s = 0; s + 1 < l; ++s) {
      const outward::Interval lower = outward::divide_by_positive(length_of(x, P(s)), prod[s]);
      cases[0].observe_ratio(e, ratio_of(lower, step_len), cmp.violated(lower, step_len, big),
                             [&] { return witness(s, "(b) lower"); },
                             [&] { return lengths_seed(x, P(s), 1 / mid(prod[s]), P(l - 1), P(l - 2), 1, false); });
      const outward::Interval c0 = outward::divide_by_positive(lfs_of(in, P(s)), radius_of(seq[s]));
      const outward::Interval constant =
          outward::divide_by_positive(outward::point(1), sin_last) + (outward::point(1) + c0) * prod[s];
      const outward::Interval bound = constant * step_len;
      cases[2].observe_ratio(e, ratio_of(lfs_last, bound),
                             cmp.violated(lfs_last, bound, big),
                             [&] {
                               Json w = witness(s, "(c)");
                               w["lfs"] = mid(lfs_last);
                               w["constant"] = mid(constant);
                               return w;
                             },
                             [&] {
                               return Json{{"form", "lfs"},
                                           {"p", {P(l - 1).x, P(l - 1).y}},
                                           {"constant", mid(constant)},
                                           {"rhs", {{"a", {P(l - 1).x, P(l - 1).y}},
                                                    {"b", {P(l - 2).x, P(l - 2).y}},
                                                    {"half", false}}},
                                           {"lfs", lfs_last.lo},
                                           {"rhs_value", step_len.lo}};
                             });
      const outward::Interval spread = length_of(P(l - 1), P(s));
      const outward::Interval dbound = (outward::point(1) + outward::point(2) * c_last + prod[s]) * step_len;
      cases[3].observe_ratio(e, ratio_of(spread, dbound), cmp.violated(spread, dbound, big),
                             [&] { return witness(s, "(d)"); }, [&] {
                               return lengths_seed(P(l - 1), P(s), 1, P(l - 1), P(l - 2),
                                                   mid(outward::point(1) + outward::point(2) * c_last + prod[s]),
                                                   false);
                             });
    }
  }
  details["sequences"] = sequences;
  details["longest_sequence"] = longest;
  Json hist = Json::object();
  for (const auto& [len, n] : lengths) hist[std::to_string(len)] = n;
  details["sequence_lengths"] = hist;
  details["on_circle"] = on_circle;
  details["within_rounding"] = cmp.within_rounding;
  return finish(name, what, std::move(details), cases, {&consecutive, &x_endpoint});
}

// The angle below which the run's quality test splits (kappa for ruppert, kappa-hat for
// adaptive) and the Delaunay engines whose circumcircles are empty (the sequences' radii
// rely on it). Empty when the hypotheses hold.
std::string sequences_not_met(const EventCheckInput& in, Json& details, double& kappa_hat) {
  if (const std::string b = replay_not_met(in); !b.empty()) return b;
  const std::string& eng = in.options.engine;
  details["engine"] = eng.empty() ? Json(nullptr) : Json(eng);
  if (eng != "ruppert" && eng != "ruppert-shells" && eng != "adaptive" && eng != "adaptive-shells") {
    return "a Delaunay refinement engine with empty circumcircles (ruppert, ruppert-shells, adaptive, adaptive-shells)";
  }
  const std::optional<double> angle = eng.rfind("ruppert", 0) == 0 ? in.options.kappa_deg : in.options.kappa_hat_deg;
  if (!angle) return "the run's kappa or kappa-hat (run.json, --kappa or --kappa-hat)";
  details["kappa_hat_deg"] = *angle;
  kappa_hat = K::rad(*angle);
  if (!(*angle < 30)) return "kappa-hat < 30 degrees (2 sin kappa-hat < 1)";
  return {};
}

// sin(kappa-hat), enclosed: glibc's sin is within an ulp.
outward::Interval sin_enclosure(double kappa_hat) {
  const double s = std::sin(kappa_hat);
  return {outward::down(outward::down(s)), outward::up(outward::up(s))};
}

CheckResult lemma_5_3_3(const EventCheckInput& in) {
  const char* name = "lemma-5.3.3";
  const char* what = "along every circumcenter sequence: r_{i-1} < 2 r_i sin kappa-hat, and |b_{l-1} - b_i|, "
                     "|b_{l-1} - a_i| < r_{l-1} / (1 - 2 sin kappa-hat)";
  Json details{{"theorem", "Lemma 5.3.3"}};
  double kappa_hat = 0;
  if (const std::string b = sequences_not_met(in, details, kappa_hat); !b.empty()) {
    return not_applicable(name, what, details, b);
  }
  const EventReplay& r = in.replay;
  const outward::Interval s = sin_enclosure(kappa_hat);
  const outward::Interval one_minus = outward::point(1) - outward::point(2) * s;
  std::vector<Case> cases(2);
  cases[0] = {"each link b_{i-1} -> b_i", "r_{i-1} / (2 r_i sin kappa-hat) < 1", 1};
  cases[1] = {"each b_i, a_i (i >= 1) from the sequence's last b_{l-1}",
              "|b_{l-1} - b_i| (1 - 2 sin kappa-hat) / r_{l-1} < 1 (and for a_i)", 1};
  LengthComparison cmp;
  std::size_t sequences = 0, longest = 0;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    if (!is_circumcenter_attempt(e)) continue;
    const std::vector<SequenceLink> seq = circumcenter_sequence(in, i);
    if (seq.size() < 2) continue;
    ++sequences;
    longest = std::max(longest, seq.size());
    const auto at = [&](std::size_t k) -> const Point2& { return k == 0 ? e.p : r.points[seq[k].b]; };
    // r_i = |b_i - b_{i-1}| for i >= 1 (the proof's series), r_0 = |b_0 - a_0|.
    const auto far_end = [&](std::size_t k) -> const Point2& {
      return k + 1 < seq.size() ? at(k + 1) : r.points[seq[k].a];
    };
    const auto radius = [&](std::size_t k) { return length_of(at(k), far_end(k)); };
    double big = std::max(std::abs(e.p.x), std::abs(e.p.y));
    for (const SequenceLink& l : seq) {
      if (l.b != kNoIndex) big = std::max({big, std::abs(r.points[l.b].x), std::abs(r.points[l.b].y)});
      if (l.a != kNoIndex) big = std::max({big, std::abs(r.points[l.a].x), std::abs(r.points[l.a].y)});
    }
    const auto witness = [&](std::size_t k, const char* which) {
      Json w = event_witness(e, outward::Interval{0, 0});
      w.erase("lfs");
      w["sequence_length"] = seq.size();
      w["element"] = seq.size() - 1 - k;  // i of b_i
      w["which"] = which;
      Json chain = Json::array();
      for (std::size_t j = 1; j < seq.size(); ++j) chain.push_back(seq[j].b);
      w["b_ids_backwards"] = chain;
      return w;
    };
    // The link at b_{l-1} (the other links are the last links of their own sequences).
    {
      const outward::Interval lhs = radius(1), rhs = outward::point(2) * radius(0) * s;
      const bool bad = cmp.violated(lhs, rhs, big);
      cases[0].observe_ratio(e, ratio_of(lhs, rhs), bad, [&] { return witness(1, "link"); },
                             [&] { return lengths_seed(at(1), far_end(1), 1, at(0), far_end(0), 2 * mid(s), true); });
    }
    const outward::Interval bound_num = radius(0);
    for (std::size_t k = 1; k + 1 < seq.size(); ++k) {  // b_i for i = l-2 .. 1 (i >= 1)
      for (const Point2* q : {&at(k), &r.points[seq[k].a]}) {
        const outward::Interval lhs = length_of(e.p, *q) * one_minus;
        const bool bad = cmp.violated(lhs, bound_num, big);
        cases[1].observe_ratio(e, ratio_of(lhs, bound_num), bad,
                               [&] { return witness(k, q == &at(k) ? "b_i" : "a_i"); },
                               [&] { return lengths_seed(e.p, *q, mid(one_minus), at(0), far_end(0), 1, true); });
      }
    }
  }
  details["sequences"] = sequences;
  details["longest_sequence"] = longest;
  details["within_rounding"] = cmp.within_rounding;
  return finish(name, what, std::move(details), cases);
}

CheckResult corollary_5_3_4(const EventCheckInput& in) {
  const char* name = "corollary-5.3.4";
  const char* what = "a midpoint p (radius r_p) of a segment split because a circumcenter b_{l-1} yielded: along "
                     "b_{l-1}'s maximal circumcenter sequence r_i < (2 sin kappa-hat)^(l-1-i) sqrt2 r_p, |p - b_i|, "
                     "|p - a_i| <= eta r_p";
  Json details{{"theorem", "Corollary 5.3.4"}};
  double kappa_hat = 0;
  if (const std::string b = sequences_not_met(in, details, kappa_hat); !b.empty()) {
    return not_applicable(name, what, details, b);
  }
  const EventReplay& r = in.replay;
  const outward::Interval s = sin_enclosure(kappa_hat);
  const outward::Interval two_s = outward::point(2) * s;
  const outward::Interval sqrt2 = outward::sqrt(outward::point(2));
  const outward::Interval eta = outward::point(1) + outward::divide_by_positive(sqrt2, outward::point(1) - two_s);
  details["eta"] = mid(eta);
  std::vector<Case> cases(3);
  cases[0] = {"the yielding circumcenter's radius", "r_{l-1} / (sqrt2 r_p) <= 1", 1};
  cases[1] = {"each radius along the sequence", "r_i / ((2 sin kappa-hat)^(l-1-i) sqrt2 r_p) < 1", 1};
  cases[2] = {"each b_i and a_i", "|p - b_i| / r_p, |p - a_i| / r_p <= eta", mid(eta)};
  std::unordered_map<std::uint64_t, std::size_t> by_step;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) by_step.emplace(in.log.events[i].step, i);
  LengthComparison cmp;
  std::size_t midpoints = 0;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint || e.cause != LoggedCause::Yield || !e.has_yield_step) continue;
    const auto it = by_step.find(e.yield_to_step);
    if (it == by_step.end() || !is_circumcenter_attempt(in.log.events[it->second])) continue;
    const LoggedEvent& y = in.log.events[it->second];
    const std::vector<SequenceLink> seq = circumcenter_sequence(in, it->second);
    if (seq.size() < 2) continue;
    ++midpoints;
    const auto at = [&](std::size_t k) -> const Point2& { return k == 0 ? y.p : r.points[seq[k].b]; };
    const auto far_end = [&](std::size_t k) -> const Point2& {
      return k + 1 < seq.size() ? at(k + 1) : r.points[seq[k].a];
    };
    const auto radius = [&](std::size_t k) { return length_of(at(k), far_end(k)); };
    const Point2 &sa = r.points[e.sub_a], &sb = r.points[e.sub_b];
    const outward::Interval rp = length_of(r.points[e.sub_a], r.points[e.sub_b]) * outward::point(0.5);
    double big = std::max({std::abs(e.p.x), std::abs(e.p.y), std::abs(y.p.x), std::abs(y.p.y)});
    for (const SequenceLink& l : seq) {
      if (l.b != kNoIndex) big = std::max({big, std::abs(r.points[l.b].x), std::abs(r.points[l.b].y)});
      if (l.a != kNoIndex) big = std::max({big, std::abs(r.points[l.a].x), std::abs(r.points[l.a].y)});
    }
    const auto witness = [&](std::size_t k, const char* which) {
      Json w = event_witness(e, outward::Interval{0, 0});
      w.erase("lfs");
      w["r_p"] = mid(rp);
      w["yield_to_step"] = e.yield_to_step;
      w["sequence_length"] = seq.size();
      w["element"] = seq.size() - 1 - k;
      w["which"] = which;
      return w;
    };
    {
      const outward::Interval rhs = sqrt2 * rp;
      const outward::Interval lhs = radius(0);
      const bool bad = cmp.violated(lhs, rhs, big) && !(lhs.hi <= rhs.lo);
      cases[0].observe_ratio(e, ratio_of(lhs, rhs), bad, [&] { return witness(0, "r_{l-1}"); },
                             [&] { return lengths_seed(at(0), far_end(0), 1, sa, sb, mid(sqrt2) / 2, false); });
    }
    outward::Interval factor = outward::point(1);  // (2 sin kappa-hat)^(l-1-i)
    for (std::size_t k = 0; k < seq.size(); ++k) {
      if (k > 0) {
        factor = factor * two_s;
        const outward::Interval lhs = radius(k), rhs = factor * sqrt2 * rp;
        const bool bad = cmp.violated(lhs, rhs, big);
        cases[1].observe_ratio(e, ratio_of(lhs, rhs), bad, [&] { return witness(k, "r_i"); }, [&] {
          return lengths_seed(at(k), far_end(k), 1, sa, sb, mid(factor) * mid(sqrt2) / 2, true);
        });
      }
      for (const Point2* q : {&at(k), seq[k].a == kNoIndex ? nullptr : &r.points[seq[k].a]}) {
        if (q == nullptr) continue;
        const outward::Interval lhs = length_of(e.p, *q), rhs = eta * rp;
        const bool bad = cmp.violated(lhs, rhs, big) && !(lhs.hi <= rhs.lo);
        cases[2].observe_ratio(e, ratio_of(lhs, rp), bad, [&] { return witness(k, q == &at(k) ? "b_i" : "a_i"); },
                               [&] { return lengths_seed(e.p, *q, 1, sa, sb, mid(eta) / 2, false); });
      }
    }
  }
  details["yielded_midpoints"] = midpoints;
  details["within_rounding"] = cmp.within_rounding;
  return finish(name, what, std::move(details), cases);
}

// ---- Lemma 2.5.4 ---------------------------------------------------------------------------

CheckResult lemma_2_5_4(const EventCheckInput& in) {
  const char* name = "lemma-2.5.4";
  const char* what = "lfs(p) <= (beta + C1)|p - q|, (1 + sqrt2 C2)|p - q| or C2 |p - q| for each committed or "
                     "attempted point p and its nearest predecessor q, by case";
  Json details{{"theorem", "Lemma 2.5.4"}};
  if (const std::string b = replay_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  details["engine"] = in.options.engine.empty() ? Json(nullptr) : Json(in.options.engine);
  if (in.options.engine != "ruppert") {
    return not_applicable(name, what, details,
                          "a run of the Delaunay Refinement Algorithm with midpoint splitting (engine ruppert: "
                          "Chapter III proves the Encroachment Sequence Bound Hypothesis for it)");
  }
  if (!in.options.kappa_deg) return not_applicable(name, what, details, "the run's kappa (run.json or --kappa)");
  const nlohmann::json& a = in.assumptions.get();
  if (a.at("theta_star_deg").is_null()) return not_applicable(name, what, details, "an input angle (theta*)");
  const double theta = K::rad(a.at("theta_star_deg").get<double>());
  const int degree = a.at("max_degree").at("degree").get<int>();
  const double kappa = K::rad(*in.options.kappa_deg);
  details["kappa_deg"] = *in.options.kappa_deg;
  details["theta_star_deg"] = K::deg(theta);
  // ρ, β from each route whose hypothesis holds at this κ; both claims must hold, so the
  // check uses the smaller constant of each case.
  std::optional<double> c_provoked, c_other, c_circ;
  Json routes = Json::array();
  const auto route = [&](const char* theorem, const char* assumption, double rho, double beta) {
    const bool holds = assumption_holds(a, assumption);
    const std::optional<double> c1 = K::c1_generic(beta, rho, kappa), c2 = K::c2_generic(beta, rho, kappa);
    Json j{{"theorem", theorem}, {"assumption", assumption}, {"assumption_holds", holds}, {"rho", rho}, {"beta", beta}};
    j["kappa_max_deg"] = std::isfinite(K::kappa_max_generic(rho)) ? Json(K::deg(K::kappa_max_generic(rho))) : Json(nullptr);
    j["C1"] = c1 ? Json(*c1) : Json(nullptr);
    j["C2"] = c2 ? Json(*c2) : Json(nullptr);
    routes.push_back(j);
    if (!holds || !c1 || !c2) return;
    const auto take = [](std::optional<double>& c, double v) { c = c ? std::min(*c, v) : v; };
    take(c_provoked, beta + *c1);
    take(c_other, 1 + std::sqrt(2.0) * *c2);
    take(c_circ, *c2);
  };
  const double rho_c = K::rho_cosines(theta, std::max(1, degree));
  route("Theorem 3.2.7", "Assumption 3.2.1", rho_c, 3 + 2 * rho_c);
  route("Theorem 3.3.8", "Assumption 3.3.3", K::rho_lengths(theta), K::beta_lengths(theta));
  details["routes"] = routes;
  if (!c_provoked) {
    return not_applicable(name, what, details,
                          "Assumption 3.2.1 or 3.3.3 with kappa < arcsin(1/(2 rho sqrt 2)) (the Encroachment Sequence "
                          "Bound Hypothesis through Theorem 3.2.7 or 3.3.8)");
  }
  std::vector<Case> cases(3);
  cases[0] = {"midpoint, q a midpoint on an adjoining input segment that encroached its subsegment",
              "lfs(p) <= (beta + C1) |p - q|", *c_provoked};
  cases[1] = {"midpoint, q not such a midpoint", "lfs(p) <= (1 + sqrt2 C2) |p - q|", *c_other};
  cases[2] = {"circumcenter (committed, or rejected because it encroaches)", "lfs(p) <= C2 |p - q|", *c_circ};
  Part radius{"nearest_within_radius", "for a midpoint of a subsegment of radius r, |p - q| <= r (the lemma's second "
                                       "inequality)"};
  const EventReplay& r = in.replay;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    const ReplayedEvent& x = r.events[i];
    const bool midpoint = e.kind == LoggedKind::Midpoint;
    if ((!midpoint && !is_circumcenter_attempt(e)) || x.nearest == kNoIndex) continue;
    Case& c = !midpoint ? cases[2]
              : provokes_as_adjoining_midpoint(in.input, r, x.nearest, e.input_segment, e.sub_a, e.sub_b) ? cases[0]
                                                                                                         : cases[1];
    const outward::Interval lfs = lfs_of(in, e.p);
    const Index q = x.nearest;
    c.observe(
        e, lfs, sqrt_of(x.nearest_d2), RhsSpec{e.p, r.points[q]}, in.lfs,
        [&] {
          Json w = event_witness(e, lfs);
          w["q"] = point_json(r, q);
          w["distance"] = sqrt_of(x.nearest_d2).lo;
          return w;
        });
    if (midpoint) {
      Rational d2, l2;
      exact::squared_distance(e.p, r.points[q], d2);
      exact::squared_distance(r.points[e.sub_a], r.points[e.sub_b], l2);
      if (4 * d2 > l2) radius.add([&] { return event_witness(e, lfs); });
    }
  }
  return finish(name, what, std::move(details), cases, {&radius});
}

// ---- Chapter V: Lemma 5.4.3 and Theorem 5.4.4 ------------------------------------------------

// The hypotheses of Lemma 5.4.3 / Theorem 5.4.4: an adaptive run (midpoint splitting, §5.1's
// (QUALITY')) at κ̂ <= arcsin 2^(-7/6) on an input under Assumption 5.4.1. Sets mu; empty when
// they hold.
// `augmented`: the check is about a run after a Chapter IV augmenter (Lemmas 5.7.1, 5.7.2);
// otherwise a log with augment operations is not the lemma's run (the algorithm's input is
// then the augmented PSLG, and lfs the original's is what Lemmas 5.7.1 / 5.7.2 bound).
// `miller`: the check is Theorem 6.2.3's, about §6.2's runtime-analyzable algorithm with
// (CONFORMALITY') splitting at midpoints, whose hypotheses are otherwise these.
std::string chapter5_not_met(const EventCheckInput& in, Json& details, double& theta, double& kappa_hat, double& mu,
                             bool augmented = false, bool miller = false) {
  if (const std::string b = replay_not_met(in); !b.empty()) return b;
  details["engine"] = in.options.engine.empty() ? Json(nullptr) : Json(in.options.engine);
  if (miller) {
    if (in.options.engine != "miller") {
      return "a run of the runtime-analyzable algorithm (engine miller: (CONFORMALITY') and (QUALITY') of Section "
             "6.2)";
    }
    // Read from the log itself: every split a midpoint. miller's default shells make off-center
    // points (they integrate the augmenting); Theorem 6.2.3 assumes the input conforms to
    // Assumption 5.4.1 instead, with the operations as stated.
    for (const LoggedEvent& e : in.log.events) {
      if (e.kind == LoggedKind::SegmentOffCenter) {
        return "midpoint splitting (the log has off-center points: drlab mesh --engine miller --miller-split "
               "midpoint, on an input under Assumption 5.4.1)";
      }
    }
  } else if (in.options.engine != "adaptive") {
    return "a run of the Adaptive Delaunay Refinement Algorithm (engine adaptive: midpoint splitting, (QUALITY') of "
           "Section 5.1)";
  }
  if (!augmented) {
    for (const LoggedEvent& e : in.log.events) {
      if (e.kind == LoggedKind::Augment) {
        return "no augmenter (the log has augment operations: Lemmas 5.7.1 and 5.7.2 are about such runs)";
      }
    }
  }
  if (!in.options.kappa_hat_deg) return "the run's kappa-hat (run.json or --kappa-hat)";
  const nlohmann::json& a = in.assumptions.get();
  if (a.at("theta_star_deg").is_null()) return "an input angle (theta*)";
  theta = K::rad(a.at("theta_star_deg").get<double>());
  kappa_hat = K::rad(*in.options.kappa_hat_deg);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  details["theta_star_deg"] = K::deg(theta);
  const double limit = std::asin(std::pow(2.0, -7.0 / 6.0));
  details["kappa_hat_max_deg"] = K::deg(limit);
  if (kappa_hat > limit) return "kappa-hat <= arcsin 2^(-7/6)";
  const std::optional<double> m = K::mu_5_4_3(theta, kappa_hat);
  if (!m) return "kappa-hat < 30 degrees (eta finite)";
  mu = *m;
  details["mu"] = mu;
  // Last, so that mu is known when only the input's assumption fails (Lemma 5.4.3 then
  // still measures, without a verdict: Figure 22's fan breaks (a) by rounding alone).
  if (!assumption_holds(a, "Assumption 5.4.1")) return "Assumption 5.4.1";
  return {};
}

CheckResult lemma_5_4_3(const EventCheckInput& in) {
  const char* name = "lemma-5.4.3";
  const char* what = "lfs(p) <= mu r for every committed midpoint p of a subsegment of radius r";
  Json details{{"theorem", "Lemma 5.4.3"}};
  double theta = 0, kappa_hat = 0, mu = 0;
  const std::string why = chapter5_not_met(in, details, theta, kappa_hat, mu);
  // When only the input's assumption fails, the ratios are still measured and reported under
  // `measured_without_hypothesis` (no verdict): how lfs(m)/r behaves where the lemma says
  // nothing (§5.4.1's fan, Figure 22: it grows like 1/theta*).
  const bool measure_only = why == "Assumption 5.4.1";
  if (!why.empty() && !measure_only) return not_applicable(name, what, details, why);
  std::vector<Case> cases(1);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r, mu = 4 eta (1 + 1/sin theta*)", mu};
  const EventReplay& r = in.replay;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint) continue;
    const Point2& a = r.points[e.sub_a];
    const Point2& b = r.points[e.sub_b];
    const outward::Interval lfs = lfs_of(in, e.p);
    const outward::Interval radius = length_of(a, b) * outward::point(0.5);
    cases[0].observe(
        e, lfs, radius, RhsSpec{a, b, true}, in.lfs,
        [&] {
          Json w = event_witness(e, lfs);
          w["radius"] = radius.lo;
          return w;
        });
  }
  if (measure_only) {
    details["measured_without_hypothesis"] = cases[0].to_json();
    return not_applicable(name, what, details, why);
  }
  return finish(name, what, std::move(details), cases);
}

// ---- Lemmas 5.7.1 and 5.7.2: midpoints after a Chapter IV augmenter --------------------------

// The augmented PSLG (P', S') the engine refined, rebuilt from the log alone: the input's
// points, then each `augment` operation's point; each input segment replaced by the chain of
// its augmenting points in order along it. (It is what `drlab mesh --augment` wrote as
// augmented.poly, but the check needs neither that file nor the engine's code.)
// The input with the points of the log's splits that `take` selects put on their input
// segments: each input segment replaced by the chain of those points in order along it.
template <class Take>
Pslg input_with_split_points(const EventCheckInput& in, Take take, std::size_t& added) {
  Pslg g = in.input;
  g.point_markers.clear();
  g.point_attributes.clear();
  g.attributes_per_point = 0;
  g.segments.clear();
  g.first_index = 0;
  std::vector<std::vector<std::pair<Rational, Index>>> on(in.input.segments.size());
  added = 0;
  for (const LoggedEvent& e : in.log.events) {
    if (!take(e) || e.input_segment < 0) continue;
    const auto s = static_cast<std::size_t>(e.input_segment);
    Rational d2;
    exact::squared_distance(in.input.points[in.input.segments[s].a], e.p, d2);
    on[s].emplace_back(d2, static_cast<Index>(g.points.size()));
    g.points.push_back(e.p);
    ++added;
  }
  for (std::size_t s = 0; s < in.input.segments.size(); ++s) {
    std::sort(on[s].begin(), on[s].end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    Index from = in.input.segments[s].a;
    for (const auto& [d2, v] : on[s]) {
      g.segments.push_back({from, v, in.input.segments[s].marker});
      from = v;
    }
    g.segments.push_back({from, in.input.segments[s].b, in.input.segments[s].marker});
  }
  return g;
}

Pslg augmentation_from_log(const EventCheckInput& in, std::size_t& augmenting_points) {
  return input_with_split_points(in, [](const LoggedEvent& e) { return e.kind == LoggedKind::Augment; },
                                 augmenting_points);
}

// Lemma 5.7.1 (a gamma-Bounded Reduction Augmenter) and Lemma 5.7.2 (a gamma-Feature Size
// Augmenter, gamma >= 3): if the augmented input conforms to Assumption 5.4.1 and the
// adaptive algorithm refines it, every committed midpoint p of radius r has lfs(p) <= mu r,
// lfs the ORIGINAL input's, mu = (2 gamma + 1)(eta + 3 eta/sin theta*). Every augmentation is
// a gamma-BRA for gamma = max |S|/|S'| and a gamma-FSA for gamma = max lfs(x)/|S'| (Definitions
// 4.1.1 (d), 4.2.1 (d); verify/theorems_augment.h), so the check measures gamma on the
// augmentation the log records -- exactly for 5.7.1, by its upper enclosure for 5.7.2 -- and
// uses max{2, gamma} (5.7.1's proof uses gamma >= 2) or max{3, gamma} (5.7.2's hypothesis):
// the smallest gamma for which the lemma's hypothesis holds, hence its sharpest mu. The
// augmenter's own claim (5, or (3 + sqrt 13)/2) is reported beside it, not assumed: Claim
// 4.2.3 does not hold on every input (verify/theorems_augment.h). When only Assumption 5.4.1
// on the augmented input fails, lfs(p)/r is measured without a verdict, as for Lemma 5.4.3.
CheckResult augmented_midpoint_lemma(const EventCheckInput& in, bool bounded_reduction) {
  const char* name = bounded_reduction ? "lemma-5.7.1" : "lemma-5.7.2";
  const char* what = bounded_reduction
                         ? "lfs(p) <= mu r for every committed midpoint after a gamma-Bounded Reduction Augmenter, "
                           "mu = (2 gamma + 1)(eta + 3 eta/sin theta*)"
                         : "lfs(p) <= mu r for every committed midpoint after a gamma-Feature Size Augmenter (gamma >= "
                           "3), mu = (2 gamma + 1)(eta + 3 eta/sin theta*)";
  Json details{{"theorem", bounded_reduction ? "Lemma 5.7.1" : "Lemma 5.7.2"}};
  double theta = 0, kappa_hat = 0, mu_unaugmented = 0;
  // The hypotheses Lemma 5.4.3 puts on the run (engine, kappa-hat), not on the input: that is
  // the augmented input here, whose Assumption 5.4.1 is decided below.
  const std::string why = chapter5_not_met(in, details, theta, kappa_hat, mu_unaugmented, true);
  details.erase("mu");
  if (!why.empty() && why != "Assumption 5.4.1") return not_applicable(name, what, details, why);
  std::size_t points = 0;
  const Pslg aug = augmentation_from_log(in, points);
  details["augmenting_points"] = points;
  if (points == 0) return not_applicable(name, what, details, "an augmented input (the log has no augment operation)");
  const AugmentationMatch m = match_augmentation(in.input, aug, in.options.segment_tol, in.options.segment_ulps);
  if (!m.ok) {
    return not_applicable(name, what, details,
                          "an augmentation of the input (the log's augment points: " + m.problem + ")");
  }
  // Assumption 5.4.1 of (P', S') first: without it there is no verdict and gamma (for 5.7.2,
  // exact lfs at nine points of every augmented segment) is not computed.
  const InputAssumptions aug_assumptions(aug);
  const bool measure_only = !assumption_holds(aug_assumptions.get(), "Assumption 5.4.1");
  double gamma = 0;
  Json gj;
  if (measure_only) {
    // lfs(p)/r measured without a verdict, as for Lemma 5.4.3 (no mu: no constant).
  } else if (bounded_reduction) {
    const Rational g2 = bounded_reduction_gamma_squared(in.input, aug, m);
    const double measured = outward::sqrt(outward::point(outward::up(exact::approx(g2)))).hi;
    gamma = std::max(2.0, measured);
    gj = Json{{"definition", "Definition 4.1.1 (d): max over S' on S of |S| / |S'|"}, {"measured", measured},
              {"used", gamma}, {"hypothesis", "gamma >= 2 (the proof's 'using gamma >= 2')"}};
  } else {
    const double measured = outward::up(exact::approx(feature_size_gamma_upper(in.lfs, aug, kFsaSubdivisions)));
    gamma = std::max(3.0, measured);
    gj = Json{{"definition", "Definition 4.2.1 (d): max over S' and x on S' of lfs(x) / |S'| (upper end of its "
                             "enclosure)"},
              {"measured", measured},
              {"used", gamma},
              {"hypothesis", "gamma >= 3"}};
  }
  const std::string& alg = in.options.augmenter;
  if (!alg.empty()) {
    gj["augmenter"] = alg;
    const bool alg_bra = alg == "bra" || alg == "bra-all";
    gj["claimed"] = alg_bra ? 5.0 : (3 + std::sqrt(13.0)) / 2;
  }
  if (!measure_only) details["gamma"] = gj;
  std::optional<double> mu = 1.0;  // measure_only: a placeholder, never reported
  if (!measure_only) {
    mu = K::mu_augmented(theta, kappa_hat, gamma);
    if (!mu) return not_applicable(name, what, details, "kappa-hat < 30 degrees (eta finite)");
    details["mu"] = *mu;
  }
  std::vector<Case> cases(1);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r, mu = (2 gamma + 1)(eta + 3 eta/sin theta*)", *mu};
  const EventReplay& r = in.replay;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint) continue;
    const Point2& a = r.points[e.sub_a];
    const Point2& b = r.points[e.sub_b];
    const outward::Interval lfs = lfs_of(in, e.p);
    const outward::Interval radius = length_of(a, b) * outward::point(0.5);
    cases[0].observe(e, lfs, radius, RhsSpec{a, b, true}, in.lfs, [&] {
      Json w = event_witness(e, lfs);
      w["radius"] = radius.lo;
      return w;
    });
  }
  if (measure_only) {
    details["measured_without_hypothesis"] = cases[0].to_measured_json();
    return not_applicable(name, what, details, "Assumption 5.4.1 of the augmented input");
  }
  return finish(name, what, std::move(details), cases);
}

CheckResult lemma_5_7_1(const EventCheckInput& in) { return augmented_midpoint_lemma(in, true); }
CheckResult lemma_5_7_2(const EventCheckInput& in) { return augmented_midpoint_lemma(in, false); }

// Claim 6.1.2 (first part): a committed off-center point p of radius r (the shorter piece) has
// lfs(p) <= gamma r, gamma being that of the gamma-Feature Size Augmenter which §6.1 assumes the
// off-center splits to be. For concentric-shell splitting the thesis states no gamma (§4.1
// argues it is "something like" a 6-Bounded Reduction Augmenter, a different kind), so there
// is no constant to check against: the check measures lfs(p)/r at every committed off-center
// point -- the smallest gamma the run is consistent with -- and reports it under
// `measured_without_hypothesis`, with no verdict. (The claim's second part, about the first
// midpoint that "finishes" an imaginary segment, needs the imaginary input's segments, which
// the log does not carry.)
CheckResult claim_6_1_2(const EventCheckInput& in) {
  const char* name = "claim-6.1.2";
  const char* what = "lfs(p) <= gamma r for every committed off-center point p of radius r (the shorter piece)";
  Json details{{"theorem", "Claim 6.1.2"}};
  if (const std::string b = replay_not_met(in); !b.empty()) return not_applicable(name, what, details, b);
  details["engine"] = in.options.engine.empty() ? Json(nullptr) : Json(in.options.engine);
  if (in.options.engine != "adaptive-shells" && in.options.engine != "ruppert-shells") {
    return not_applicable(name, what, details,
                          "off-center splits (engine adaptive-shells, Section 6.1, or ruppert-shells)");
  }
  std::vector<Case> cases(1);
  cases[0] = {"committed off-center point", "lfs(p) / r: the gamma it implies", 1};
  const EventReplay& r = in.replay;
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::SegmentOffCenter) continue;
    const Point2& a = r.points[e.sub_a];
    const Point2& b = r.points[e.sub_b];
    Rational pa, pb;
    exact::squared_distance(e.p, a, pa);
    exact::squared_distance(e.p, b, pb);
    const Point2& near = pa <= pb ? a : b;
    const outward::Interval lfs = lfs_of(in, e.p);
    const outward::Interval radius = length_of(e.p, near);
    cases[0].observe(e, lfs, radius, RhsSpec{e.p, near}, in.lfs, [&] {
      Json w = event_witness(e, lfs);
      w["radius"] = radius.lo;
      return w;
    });
  }
  Json m = cases[0].to_measured_json();
  m["implied_gamma"] = m["empirical_constant"];
  details["measured_without_hypothesis"] = m;
  return not_applicable(name, what, details,
                        "a stated gamma (Section 6.1 assumes the off-center splits form a gamma-Feature Size "
                        "Augmenter; the thesis gives no gamma for concentric shells): measured, no verdict");
}

// ---- Lemma 6.1.4 and Theorem 6.1.5: adaptive-shells (Section 6.1) ---------------------------

// Section 6.1's hypotheses on a run of the adaptive algorithm with off-center splits, decided
// from the log. The imaginary input at the end of the run is the input with every off-center
// point of an imaginary split (the log's `imaginary`) on its segment; it only grows, and each
// of its segments is a subset of one earlier, so its feature-size gamma (Definition 4.2.1 (d),
// the upper end of its enclosure) bounds that of the imaginary input at every earlier time:
// "some gamma such that at any time the imaginary input could be the output of a
// gamma-Feature Size Augmenter" holds for it, used as max{3, gamma} (Lemma 6.1.3's proof needs
// gamma >= 3). Assumption 6.1.1 (finished adjoining imaginary segments have lengths equal
// modulo a power of two) is decided by a sufficient condition: Assumption 5.4.1 of the final
// imaginary input, i.e. for every adjoining pair, finished or not (a finished segment is never
// split again, so every pair that is ever finished is a pair of the final imaginary input).
// When only that fails the checks measure without a verdict. Sets mu, C; empty when all hold.
std::string section_6_1_not_met(const EventCheckInput& in, Json& details, double& mu, double& c, bool& measure_only) {
  measure_only = false;
  if (const std::string b = replay_not_met(in); !b.empty()) return b;
  details["engine"] = in.options.engine.empty() ? Json(nullptr) : Json(in.options.engine);
  if (in.options.engine != "adaptive-shells") {
    return "a run of the adaptive algorithm with off-center splits (engine adaptive-shells, Section 6.1)";
  }
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind == LoggedKind::Augment) return "no preprocessing augmenter (Section 6.1 augments as it goes)";
  }
  if (!in.options.kappa_hat_deg) return "the run's kappa-hat (run.json or --kappa-hat)";
  const nlohmann::json& a = in.assumptions.get();
  if (a.at("theta_star_deg").is_null()) return "an input angle (theta*)";
  const double theta = K::rad(a.at("theta_star_deg").get<double>());
  const double kappa_hat = K::rad(*in.options.kappa_hat_deg);
  details["kappa_hat_deg"] = *in.options.kappa_hat_deg;
  details["theta_star_deg"] = K::deg(theta);
  const double limit = std::asin(std::pow(2.0, -7.0 / 6.0));
  details["kappa_hat_max_deg"] = K::deg(limit);
  if (kappa_hat > limit) return "kappa-hat <= arcsin 2^(-7/6)";
  std::size_t points = 0;
  const Pslg imaginary = input_with_split_points(
      in, [](const LoggedEvent& e) { return e.kind == LoggedKind::SegmentOffCenter && e.imaginary; }, points);
  details["imaginary_input"] = Json{{"off_center_points", points}, {"segments", imaginary.segments.size()}};
  // Assumption 6.1.1 first: when it is not decided there is no verdict, and gamma (exact lfs
  // at nine points of every imaginary segment: most of the checks' time on a coastline) is not
  // needed; mu stays 0 and the measurement carries no thesis constant.
  const InputAssumptions imag_assumptions(imaginary);
  if (!assumption_holds(imag_assumptions.get(), "Assumption 5.4.1")) {
    measure_only = true;
    return "Assumption 6.1.1 (decided by Assumption 5.4.1 of the final imaginary input, which fails)";
  }
  const double measured = outward::up(exact::approx(feature_size_gamma_upper(in.lfs, imaginary, kFsaSubdivisions)));
  const double gamma = std::max(3.0, measured);
  details["gamma"] = Json{{"definition", "Definition 4.2.1 (d) on the final imaginary input: max over its segments S' "
                                         "and x on S' of lfs(x) / |S'| (upper end of its enclosure)"},
                          {"measured", measured},
                          {"used", gamma},
                          {"hypothesis", "gamma >= 3 (Lemma 6.1.3)"}};
  const std::optional<double> m = K::mu_augmented(theta, kappa_hat, gamma);
  if (!m) return "kappa-hat < 30 degrees (eta finite)";
  mu = *m;
  c = K::c_5_4_4(kappa_hat, mu);
  details["mu"] = mu;
  details["C"] = c;
  return {};
}

// The radius of a committed split: half the subsegment for a midpoint, the shorter piece for
// an off-center point (Section 6.1: "the radius of a segment split by an off-center point").
std::pair<outward::Interval, RhsSpec> split_radius(const EventReplay& r, const LoggedEvent& e) {
  const Point2& a = r.points[e.sub_a];
  const Point2& b = r.points[e.sub_b];
  if (e.kind == LoggedKind::Midpoint) return {length_of(a, b) * outward::point(0.5), RhsSpec{a, b, true}};
  Rational pa, pb;
  exact::squared_distance(e.p, a, pa);
  exact::squared_distance(e.p, b, pb);
  const Point2& near = pa <= pb ? a : b;
  return {length_of(e.p, near), RhsSpec{e.p, near}};
}

CheckResult lemma_6_1_4(const EventCheckInput& in) {
  const char* name = "lemma-6.1.4";
  const char* what = "lfs(p) <= mu r for every committed midpoint or off-center point p of radius r (adaptive-shells), "
                     "mu = (2 gamma + 1)(eta + 3 eta/sin theta*)";
  Json details{{"theorem", "Lemma 6.1.4"}};
  double mu = 0, c = 0;
  bool measure_only = false;
  const std::string why = section_6_1_not_met(in, details, mu, c, measure_only);
  if (!why.empty() && !measure_only) return not_applicable(name, what, details, why);
  std::vector<Case> cases(2);
  cases[0] = {"committed midpoint", "lfs(p) <= mu r", mu};
  cases[1] = {"committed off-center point", "lfs(p) <= mu r (r the shorter piece)", mu};
  for (const LoggedEvent& e : in.log.events) {
    if (e.kind != LoggedKind::Midpoint && e.kind != LoggedKind::SegmentOffCenter) continue;
    const std::pair<outward::Interval, RhsSpec> split = split_radius(in.replay, e);
    const outward::Interval radius = split.first;  // captured below: not a structured binding (clang 14)
    const RhsSpec& spec = split.second;
    const outward::Interval lfs = lfs_of(in, e.p);
    cases[e.kind == LoggedKind::Midpoint ? 0 : 1].observe(e, lfs, radius, spec, in.lfs, [&] {
      Json w = event_witness(e, lfs);
      w["radius"] = radius.lo;
      return w;
    });
  }
  if (measure_only) {
    // One object, as every check's `measured_without_hypothesis` (experiments/events_table.py):
    // the case with the larger ratio, the events of both, and both cases beside.
    // No mu without gamma (not computed: section_6_1_not_met), so no constant and no verdict.
    const std::size_t w = cases[1].items > 0 && (cases[0].items == 0 || cases[1].empirical > cases[0].empirical);
    Json m = cases[w].to_measured_json();
    m["events"] = cases[0].items + cases[1].items;
    m["cases"] = Json::array({cases[0].to_measured_json(), cases[1].to_measured_json()});
    details["measured_without_hypothesis"] = m;
    return not_applicable(name, what, details, why);
  }
  return finish(name, what, std::move(details), cases);
}

CheckResult theorem_6_1_5(const EventCheckInput& in) {
  const char* name = "theorem-6.1.5";
  const char* what = "lfs(p) <= mu |p - q| (off-center p; midpoint p and q not an adjoining provoking point), "
                     "(1 + mu/(2 sin(theta*/2)))|p - q| (midpoint p provoked by an adjoining midpoint or off-center q), "
                     "C r (circumcenters) for every previously committed q (adaptive-shells)";
  Json details{{"theorem", "Theorem 6.1.5"}};
  double mu = 0, c = 0;
  bool measure_only = false;
  const std::string why = section_6_1_not_met(in, details, mu, c, measure_only);
  if (!why.empty()) return not_applicable(name, what, details, why);
  const double theta = K::rad(in.assumptions.get().at("theta_star_deg").get<double>());
  std::vector<Case> cases(4);
  cases[0] = {"off-center point, q its nearest predecessor", "lfs(p) <= mu |p - q|", mu};
  cases[1] = {"midpoint, q an adjoining midpoint or off-center point that encroached its subsegment (the nearest)",
              "lfs(p) <= (1 + mu/(2 sin(theta*/2))) |p - q|", 1 + mu / (2 * std::sin(theta / 2))};
  cases[2] = {"midpoint, any other q (the nearest such q)", "lfs(p) <= mu |p - q|", mu};
  cases[3] = {"circumcenter of circumradius r (committed, or rejected because it encroaches)", "lfs(p) <= C r", c};
  const EventReplay& r = in.replay;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    const ReplayedEvent& x = r.events[i];
    const auto observe = [&](Case& k, Index q, outward::Interval d2) {
      const outward::Interval lfs = lfs_of(in, e.p);
      k.observe(e, lfs, outward::sqrt(d2), RhsSpec{e.p, r.points[q]}, in.lfs, [&] {
        Json w = event_witness(e, lfs);
        w["q"] = point_json(r, q);
        return w;
      });
    };
    if (e.kind == LoggedKind::SegmentOffCenter) {
      if (x.nearest != kNoIndex) observe(cases[0], x.nearest, x.nearest_d2);
    } else if (e.kind == LoggedKind::Midpoint) {
      if (x.nearest != kNoIndex && x.nearest != x.nearest_unprovoking_split) observe(cases[1], x.nearest, x.nearest_d2);
      if (x.nearest_unprovoking_split != kNoIndex) {
        observe(cases[2], x.nearest_unprovoking_split, x.unprovoking_split_d2);
      }
    } else if (is_circumcenter_attempt(e)) {
      const Point2& corner = r.points[e.tri[0]];
      const outward::Interval lfs = lfs_of(in, e.p);
      const outward::Interval radius = length_of(e.p, corner);
      cases[3].observe(e, lfs, radius, RhsSpec{e.p, corner}, in.lfs, [&] {
        Json w = event_witness(e, lfs);
        w["circumradius"] = radius.lo;
        return w;
      });
    }
  }
  return finish(name, what, std::move(details), cases);
}


// Theorem 5.4.4's three cases at every event -- Theorem 6.2.3's when `visible`, q then among the
// previously committed points visible to p (the replay's nearest_visible*). For a midpoint, the
// nearest q that provoked it as an adjoining midpoint (case 0) and the nearest other q (case 1):
// the nearest q of a kind gives its largest lfs(p)/|p - q|, so checking it checks every q. For a
// committed or attempted circumcenter, lfs(p) <= C r (case 2). Returns how many midpoints have
// their nearest committed point hidden behind an input segment (0 unless `visible`).
std::size_t observe_good_grading(const EventCheckInput& in, std::vector<Case>& cases, bool visible) {
  const EventReplay& r = in.replay;
  std::size_t hidden = 0;
  for (std::size_t i = 0; i < in.log.events.size(); ++i) {
    const LoggedEvent& e = in.log.events[i];
    const ReplayedEvent& x = r.events[i];
    if (e.kind == LoggedKind::Midpoint) {
      const Index any = visible ? x.nearest_visible : x.nearest;
      const outward::Interval any_d2 = visible ? x.visible_d2 : x.nearest_d2;
      const Index other = visible ? x.nearest_visible_unprovoking : x.nearest_unprovoking;
      const outward::Interval other_d2 = visible ? x.visible_unprovoking_d2 : x.unprovoking_d2;
      if (visible) hidden += x.nearest != x.nearest_visible;
      const outward::Interval lfs = lfs_of(in, e.p);
      const auto observe = [&](Case& k, Index q, outward::Interval d2) {
        k.observe(e, lfs, outward::sqrt(d2), RhsSpec{e.p, r.points[q]}, in.lfs, [&] {
          Json w = event_witness(e, lfs);
          w["q"] = point_json(r, q);
          return w;
        });
      };
      if (any != kNoIndex && any != other) observe(cases[0], any, any_d2);
      if (other != kNoIndex) observe(cases[1], other, other_d2);
    } else if (is_circumcenter_attempt(e)) {
      const Point2& corner = r.points[e.tri[0]];
      const outward::Interval lfs = lfs_of(in, e.p);
      const outward::Interval radius = length_of(e.p, corner);
      cases[2].observe(e, lfs, radius, RhsSpec{e.p, corner}, in.lfs, [&] {
        Json w = event_witness(e, lfs);
        w["circumradius"] = radius.lo;
        return w;
      });
    }
  }
  return hidden;
}

CheckResult theorem_5_4_4(const EventCheckInput& in) {
  const char* name = "theorem-5.4.4";
  const char* what = "lfs(p) <= (1 + mu/(2 sin(theta*/2)))|p - q|, mu |p - q| or C r for each committed or attempted "
                     "point p and every previously committed q, by case";
  Json details{{"theorem", "Theorem 5.4.4"}};
  double theta = 0, kappa_hat = 0, mu = 0;
  if (const std::string b = chapter5_not_met(in, details, theta, kappa_hat, mu); !b.empty()) {
    return not_applicable(name, what, details, b);
  }
  const double c = K::c_5_4_4(kappa_hat, mu);
  details["C"] = c;
  std::vector<Case> cases(3);
  cases[0] = {"midpoint, q an adjoining midpoint that encroached its subsegment (the nearest such q)",
              "lfs(p) <= (1 + mu/(2 sin(theta*/2))) |p - q|", 1 + mu / (2 * std::sin(theta / 2))};
  cases[1] = {"midpoint, any other q (the nearest such q)", "lfs(p) <= mu |p - q|", mu};
  cases[2] = {"circumcenter of circumradius r (committed, or rejected because it encroaches)", "lfs(p) <= C r", c};
  observe_good_grading(in, cases, false);
  return finish(name, what, std::move(details), cases);
}

// ---- Theorem 6.2.3: the runtime-analyzable algorithm's good grading ---------------------------

// Theorem 5.4.4's three cases with q restricted to the previously committed points visible to p
// (§6.2's visibility; the replay's nearest_visible*), for miller runs that split at midpoints on
// an input under Assumption 5.4.1 at kappa-hat <= arcsin 2^(-7/6). C = 1 + 2 sin kappa-hat (1 + mu),
// as the theorem states it ("suffices"); the proof's two boxed constraints on C are evaluated
// and reported beside it.
CheckResult theorem_6_2_3(const EventCheckInput& in) {
  const char* name = "theorem-6.2.3";
  const char* what = "lfs(p) <= (1 + mu/(2 sin(theta*/2)))|p - q|, mu |p - q| or C r for each committed or attempted "
                     "point p and every previously committed q visible to p, by case (miller, midpoint splitting)";
  Json details{{"theorem", "Theorem 6.2.3"}};
  double theta = 0, kappa_hat = 0, mu = 0;
  const std::string why = chapter5_not_met(in, details, theta, kappa_hat, mu, false, true);
  // When only the input's assumption fails (an augmented PSLG's rounded points break its
  // exact length ratios, as Figure 22's fan's do), the ratios are measured without a verdict.
  const bool measure_only = why == "Assumption 5.4.1";
  if (!why.empty() && !measure_only) return not_applicable(name, what, details, why);
  const double c = 1 + 2 * std::sin(kappa_hat) * (1 + mu);
  details["C"] = c;
  // The proof's sufficient conditions: 1 + C <= mu (a midpoint provoked by a circumcenter that
  // did not yield) and 1 + 2 sin kappa-hat max{1 + mu, C} <= C (a circumcenter).
  details["proof_constraints"] = {
      {"1 + C <= mu", 1 + c <= mu},
      {"1 + 2 sin(kappa_hat) max(1 + mu, C) <= C", 1 + 2 * std::sin(kappa_hat) * std::max(1 + mu, c) <= c}};
  std::vector<Case> cases(3);
  cases[0] = {"midpoint, q a visible adjoining midpoint that encroached its subsegment (the nearest such q)",
              "lfs(p) <= (1 + mu/(2 sin(theta*/2))) |p - q|", 1 + mu / (2 * std::sin(theta / 2))};
  cases[1] = {"midpoint, any other visible q (the nearest such q)", "lfs(p) <= mu |p - q|", mu};
  cases[2] = {"circumcenter of circumradius r (committed, or rejected because it encroaches)", "lfs(p) <= C r", c};
  // `hidden_nearest`: the midpoints whose nearest committed point is hidden behind an input
  // segment (where visibility changes what is checked).
  const std::size_t hidden = observe_good_grading(in, cases, true);
  details["hidden_nearest"] = hidden;
  if (measure_only) {
    // One object, as every check's `measured_without_hypothesis` (experiments/events_table.py):
    // the case nearest its constant (the constants are known: mu does not depend on the
    // assumption), the events of all three, and the three cases beside; no verdict.
    std::size_t w = 0;
    for (std::size_t k = 1; k < cases.size(); ++k) {
      if (cases[k].items > 0 &&
          (cases[w].items == 0 || cases[k].empirical / cases[k].constant > cases[w].empirical / cases[w].constant)) {
        w = k;
      }
    }
    const auto measured = [](const Case& k) {
      Json j = k.to_json();
      j.erase("violations");
      j.erase("violation_witnesses");
      return j;
    };
    Json m = measured(cases[w]);
    m["events"] = cases[0].items + cases[1].items + cases[2].items;
    m["cases"] = Json::array({measured(cases[0]), measured(cases[1]), measured(cases[2])});
    details["measured_without_hypothesis"] = m;
    return not_applicable(name, what, details, why);
  }
  return finish(name, what, std::move(details), cases);
}

}  // namespace

bool lemma_3_3_6_separation_holds(const Point2& p, const Point2& q, const Rational& rq2, const Point2& x,
                                  const Point2& y, const Point2& z) {
  // |p - q|^2 >= 4 r_q^2 sin^2(theta/2) = 2 r_q^2 (1 - cos theta), cos theta = dot / sqrt(N),
  // dot = (y - x).(z - x), N = |y - x|^2 |z - x|^2 > 0. Multiplied by sqrt(N):
  // A sqrt(N) + C >= 0 with A = |p - q|^2 - 2 r_q^2, C = 2 r_q^2 dot; decided by signs and,
  // when they differ, by comparing A^2 N with C^2.
  Rational d2, dot, ly, lz;
  exact::squared_distance(p, q, d2);
  exact::dot(x, y, z, dot);
  exact::squared_distance(x, y, ly);
  exact::squared_distance(x, z, lz);
  const Rational A = d2 - 2 * rq2;
  const Rational C = 2 * rq2 * dot;
  const int sa = A.sign(), sc = C.sign();
  if (sa >= 0 && sc >= 0) return true;
  if (sa <= 0 && sc <= 0) return false;  // at least one negative, neither positive
  const Rational a2n = A * A * ly * lz, c2 = C * C;
  return sa > 0 ? a2n >= c2 : c2 >= a2n;
}

const std::vector<EventCheck>& event_checks() {
  static const std::vector<EventCheck> table = {
      {"claim-2.3.1", "Claim 2.3.1", "every committed circumcenter lies in the domain", &claim_2_3_1},
      {"claim-3.3.4", "Claim 3.3.4", "every current segment is |x - y|/2^k long at integer multiples of it (midpoint "
       "splitting)", &claim_3_3_4},
      {"lemma-3.2.5", "Lemma 3.2.5", "encroachment sequences radial about an input point visit distinct consecutive "
       "segments and keep the bounds (b)-(d) (midpoint splitting, Assumption 3.2.1)", &lemma_3_2_5},
      {"lemma-3.3.6", "Lemma 3.3.6", "r_q <= r_p and |p - q| >= 2 r_q sin(theta/2) for a midpoint provoked by an "
       "adjoining midpoint (midpoint splitting)", &lemma_3_3_6},
      {"lemma-5.3.3", "Lemma 5.3.3", "radii shrink by 2 sin kappa-hat down every circumcenter sequence, which stays within "
       "r_{l-1}/(1 - 2 sin kappa-hat) of its last point", &lemma_5_3_3},
      {"corollary-5.3.4", "Corollary 5.3.4", "the circumcenter sequence behind a yielded midpoint stays within eta r_p "
       "of it", &corollary_5_3_4},
      {"lemma-2.5.4", "Lemma 2.5.4", "lfs(p) / |p - q| bounded by case for each committed or attempted point (ruppert)",
       &lemma_2_5_4},
      {"lemma-5.7.1", "Lemma 5.7.1", "lfs(p) <= mu r for every committed midpoint after a Chapter IV augmenter, gamma "
       "the augmentation's bounded-reduction ratio (adaptive)", &lemma_5_7_1},
      {"lemma-5.7.2", "Lemma 5.7.2", "lfs(p) <= mu r for every committed midpoint after a Chapter IV augmenter, gamma "
       "the augmentation's feature-size ratio (adaptive)", &lemma_5_7_2},
      {"claim-6.1.2", "Claim 6.1.2", "lfs(p) / r at every committed off-center point: the gamma a run implies "
       "(measured; the thesis states no gamma for shells)", &claim_6_1_2},
      {"lemma-6.1.4", "Lemma 6.1.4", "lfs(p) <= mu r for every committed midpoint and off-center point, gamma the final "
       "imaginary input's (adaptive-shells)", &lemma_6_1_4},
      {"theorem-6.1.5", "Theorem 6.1.5", "lfs(p) / |p - q| and lfs(p) / r bounded by case (adaptive-shells)",
       &theorem_6_1_5},
      {"lemma-5.4.3", "Lemma 5.4.3", "lfs(p) <= mu r for every committed midpoint (adaptive)", &lemma_5_4_3},
      {"theorem-5.4.4", "Theorem 5.4.4", "lfs(p) / |p - q| and lfs(p) / r bounded by case (adaptive)", &theorem_5_4_4},
      {"theorem-6.2.3", "Theorem 6.2.3", "lfs(p) / |p - q| for visible q and lfs(p) / r bounded by case (miller, "
       "midpoint splitting)", &theorem_6_2_3},
  };
  return table;
}

bool is_event_check_name(const std::string& name) {
  if (name == "events") return true;
  return std::any_of(event_checks().begin(), event_checks().end(), [&](const EventCheck& c) { return c.name == name; });
}

std::vector<const EventCheck*> select_event_checks(const std::vector<std::string>& names) {
  std::vector<const EventCheck*> out;
  const auto add = [&](const EventCheck* c) {
    if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  };
  for (const std::string& n : names) {
    if (n == "events" || n == "all") {
      for (const EventCheck& c : event_checks()) add(&c);
      continue;
    }
    for (const EventCheck& c : event_checks()) {
      if (c.name == n) add(&c);
    }
  }
  return out;
}

}  // namespace drlab::verify
