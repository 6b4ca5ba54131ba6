#include "verify/report/reproducer.h"

#include <utility>

#include "engine/core/json_input.h"
#include "verify/events/event_checks.h"
#include "verify/events/event_log.h"
#include "verify/events/event_replay.h"
#include "verify/exact.h"
#include "verify/lfs/lfs.h"

namespace drlab::verify {

namespace {

using nlohmann::json;
using Ptr = JsonDocument::Pointer;

// A point [x, y] of two finite numbers.
Point2 point_at(const JsonDocument& doc, const Ptr& p) {
  (void)doc.array(p, 2);
  return {doc.number(p / 0), doc.number(p / 1)};
}

// Lemma 3.3.6's two inequalities from the points alone: r_q <= r_p (the subsegments' lengths)
// and |p - q| >= 2 r_q sin(theta/2) (lemma_3_3_6_separation_holds), exactly. A rounding
// allowance is the check's policy about a run's rounded midpoints, not part of the lemma: the
// re-check reports the exact verdict.
Recheck recheck_lemma_3_3_6(const Reproducer& r) {
  Rational lp2, lq2;
  exact::squared_distance(r.a, r.b, lp2);
  exact::squared_distance(r.c, r.d, lq2);
  const bool order = lq2 <= lp2;
  const bool separation = lemma_3_3_6_separation_holds(r.p, r.q, lq2 / 4, r.x, r.y, r.z);
  Recheck out;
  out.violated = !order || !separation;
  out.report = json{{"check", r.check},
                    {"step", r.step},
                    {"r_p_squared", exact::str(lp2 / 4)},
                    {"r_q_squared", exact::str(lq2 / 4)},
                    {"radius_order_holds", order},
                    {"separation_holds", separation},
                    {"violated", out.violated}};
  return out;
}

// F |a - b| < G |c - d| (<= unless strict), exactly for the stated doubles F, G >= 0:
// F^2 |a - b|^2 against G^2 |c - d|^2 in rationals.
Recheck recheck_lengths(const Reproducer& r) {
  Rational l2, r2;
  exact::squared_distance(r.a, r.b, l2);
  exact::squared_distance(r.c, r.d, r2);
  l2 *= Rational(r.lhs_factor) * Rational(r.lhs_factor);
  r2 *= Rational(r.rhs_factor) * Rational(r.rhs_factor);
  Recheck out;
  out.violated = r.strict ? l2 >= r2 : l2 > r2;
  out.report = json{{"check", r.check},
                    {"step", r.step},
                    {"lhs", sqrt_approx(l2)},
                    {"rhs", sqrt_approx(r2)},
                    {"lhs_squared", exact::str(l2)},
                    {"rhs_squared", exact::str(r2)},
                    {"strict", r.strict},
                    {"violated", out.violated}};
  return out;
}

// lfs(p) > C rhs, rhs = |a - b| (halved when half), with a fresh LfsIndex of the input.
Recheck recheck_lfs(const Reproducer& r) {
  const LfsIndex lfs(r.input);
  const LfsValue value = lfs.query(r.p);
  Rational rhs2;
  exact::squared_distance(r.a, r.b, rhs2);
  if (r.half) rhs2 /= 4;
  const Rational bound2 = Rational(r.constant) * Rational(r.constant) * rhs2;
  Recheck out;
  out.violated = value.has_lfs && value.lfs2 > bound2;
  out.report = json{{"check", r.check},
                    {"step", r.step},
                    {"lfs", value.has_lfs ? json(sqrt_approx(value.lfs2)) : json(nullptr)},
                    {"lfs_squared", value.has_lfs ? json(exact::str(value.lfs2)) : json(nullptr)},
                    {"rhs", sqrt_approx(rhs2)},
                    {"rhs_squared", exact::str(rhs2)},
                    {"constant", r.constant},
                    {"ratio", value.has_lfs && rhs2 > 0 ? json(sqrt_approx(value.lfs2 / rhs2)) : json(nullptr)},
                    {"violated", out.violated}};
  return out;
}

// The log's prefix replayed on the embedded input with the stated options: the claim at `step`
// is false when the named part fails there (one of its witnesses is that step). The mesh is not
// embedded: the parts decided at the end are not this reproducer's.
Recheck recheck_replay(const Reproducer& r) {
  const EventLog log = parse_event_log(r.log_text, r.where.file + "#/violation/log");
  const EventReplay rep = replay_event_log(r.input, TriMesh{}, log, r.options);
  json witness = nullptr;
  bool found = false;
  for (const auto& p : rep.check.details.at("parts")) {
    if (p.at("part") != r.part || !p.contains("witnesses")) continue;
    for (const auto& w : p.at("witnesses")) {
      if (w.contains("step") && w.at("step").get<std::uint64_t>() == r.step) {
        witness = w;
        found = true;
        break;
      }
    }
  }
  Recheck out;
  out.violated = found;
  out.report = json{{"check", r.check},   {"step", r.step},       {"part", r.part},
                    {"events", log.events.size()}, {"witness", witness}, {"violated", out.violated}};
  return out;
}

Reproducer parse(const JsonDocument& doc) {
  Reproducer r;
  (void)doc.object(Ptr(""));
  if (doc.string(Ptr("/schema")) != kReproducerSchema) {
    doc.fail(Ptr("/schema"), std::string("not a reproducer (schema \"") + kReproducerSchema + "\" expected)");
  }
  r.check = doc.string(Ptr("/check"));
  const Ptr v("/violation");
  (void)doc.object(v);
  r.step = doc.count(v / "step");
  if (doc.has(v / "form")) r.form = doc.string(v / "form");
  // The embedded input, 0-based, with the line of every point and segment.
  const Ptr in("/input");
  (void)doc.object(in);
  r.input.first_index = 0;
  r.where.file = doc.name();
  const json& points = doc.array(in / "points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    r.input.points.push_back(point_at(doc, in / "points" / i));
    r.where.point_lines.push_back(doc.line_of(in / "points" / i));
  }
  const json& segments = doc.array(in / "segments");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Ptr s = in / "segments" / i;
    (void)doc.array(s, 2);
    Index ends[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const std::uint64_t e = doc.count(s / k);
      if (e >= r.input.points.size()) {
        doc.fail(s / k, "segment end " + std::to_string(e) + " names no input point (there are " +
                            std::to_string(r.input.points.size()) + ", numbered from 0)");
      }
      ends[k] = static_cast<Index>(e);
    }
    r.input.segments.push_back({ends[0], ends[1], 0});
    r.where.segment_lines.push_back(doc.line_of(s));
  }
  if (doc.has(in / "holes")) {
    const json& holes = doc.array(in / "holes");
    for (std::size_t i = 0; i < holes.size(); ++i) r.input.holes.push_back(point_at(doc, in / "holes" / i));
  }
  if (r.form == "replay") {
    r.part = doc.string(v / "part");
    r.log_text = doc.string(v / "log");
    // The embedded log read now, as drlab verify --events reads a log: a malformed one is this
    // file's problem, at the field (the re-check then refuses nothing).
    try {
      (void)parse_event_log(r.log_text, "log");
    } catch (const InputError& e) {
      doc.fail(v / "log", std::string("the embedded event log: ") + e.what());
    }
    const Ptr o("/options");
    (void)doc.object(o);
    const auto optional_number = [&](const char* key) -> std::optional<double> {
      if (!doc.has(o / key) || doc.root().at(o / key).is_null()) return std::nullopt;
      return doc.number(o / key);
    };
    if (doc.has(o / "engine") && !doc.root().at(o / "engine").is_null()) r.options.engine = doc.string(o / "engine");
    r.options.kappa_deg = optional_number("kappa_deg");
    r.options.kappa_hat_deg = optional_number("kappa_hat_deg");
    const std::string disc = doc.string(o / "disc");
    if (disc != "open" && disc != "closed") doc.fail(o / "disc", "the disc is \"open\" or \"closed\"");
    r.options.disc = disc == "closed" ? Disc::Closed : Disc::Open;
    r.options.max_area = optional_number("max_area").value_or(0);
    r.options.max_edge = optional_number("max_edge").value_or(0);
    r.options.chew_h = optional_number("chew_h").value_or(0);
  } else if (r.form == "lemma-3.3.6") {
    r.p = point_at(doc, v / "p");
    r.q = point_at(doc, v / "q");
    (void)doc.array(v / "p_subsegment", 2);
    (void)doc.array(v / "q_subsegment", 2);
    r.a = point_at(doc, v / "p_subsegment" / 0);
    r.b = point_at(doc, v / "p_subsegment" / 1);
    r.c = point_at(doc, v / "q_subsegment" / 0);
    r.d = point_at(doc, v / "q_subsegment" / 1);
    r.x = point_at(doc, v / "x");
    r.y = point_at(doc, v / "y");
    r.z = point_at(doc, v / "z");
  } else if (r.form == "lengths") {
    (void)doc.object(v / "lhs");
    (void)doc.object(v / "rhs");
    r.a = point_at(doc, v / "lhs" / "a");
    r.b = point_at(doc, v / "lhs" / "b");
    r.c = point_at(doc, v / "rhs" / "a");
    r.d = point_at(doc, v / "rhs" / "b");
    r.lhs_factor = doc.number(v / "lhs" / "factor");
    r.rhs_factor = doc.number(v / "rhs" / "factor");
    for (const char* side : {"lhs", "rhs"}) {
      if (doc.number(v / side / "factor") < 0) doc.fail(v / side / "factor", "a factor is a number >= 0");
    }
    r.strict = doc.boolean(v / "strict");
  } else if (r.form == "lfs") {
    r.p = point_at(doc, v / "p");
    (void)doc.object(v / "rhs");
    r.a = point_at(doc, v / "rhs" / "a");
    r.b = point_at(doc, v / "rhs" / "b");
    r.half = doc.boolean(v / "rhs" / "half");
    r.constant = doc.number(v / "constant");
  } else {
    doc.fail(v / "form", "unknown form \"" + r.form + "\" (lfs, lemma-3.3.6, lengths, replay)");
  }
  return r;
}

}  // namespace

json make_reproducer(const CheckResult& c, const Pslg& input, const Options& options) {
  // Only a violation under hypotheses that held: a measured check's would-be violation is no
  // claim that a theorem failed (demote_to_measured renames it violation_if_applicable).
  if (!c.details.is_object() || !c.details.contains("violation") || c.verdict != Verdict::Fails) return nullptr;
  json points = json::array(), segments = json::array();
  for (const Point2& p : input.points) points.push_back({p.x, p.y});
  for (const Segment& s : input.segments) segments.push_back({s.a, s.b});
  const json v = json::parse(c.details.at("violation").dump());
  json opts{{"engine", options.engine.empty() ? json(nullptr) : json(options.engine)},
            {"kappa_deg", options.kappa_deg ? json(*options.kappa_deg) : json(nullptr)},
            {"kappa_hat_deg", options.kappa_hat_deg ? json(*options.kappa_hat_deg) : json(nullptr)},
            {"disc", options.disc == Disc::Closed ? "closed" : "open"}};
  return json{{"schema", kReproducerSchema},
              {"what", "a per-event inequality of the thesis violated by a run whose hypotheses held: lfs(p) > C "
                       "rhs, rhs = |a - b| (halved when half); input points and segments 0-based"},
              {"check", c.name},
              {"theorem", c.details.value("theorem", "")},
              {"options", opts},
              {"violation", v},
              {"input", {{"points", points}, {"segments", segments}}},
              {"recheck", "drlab verify --reproducer THIS_FILE"}};
}

ReplayWitness earliest_replay_witness(const CheckResult& replay) {
  ReplayWitness best;
  if (replay.name != "event-replay" || replay.verdict != Verdict::Fails || !replay.details.contains("parts")) return best;
  for (const auto& p : replay.details.at("parts")) {
    if (p.at("passed").get<bool>() || !p.contains("witnesses")) continue;
    for (const auto& w : p.at("witnesses")) {
      if (!w.contains("step") || !w.contains("line")) continue;
      const std::uint64_t line = w.at("line").get<std::uint64_t>();
      if (best.line == 0 || line < best.line) best = {p.at("part").get<std::string>(), w.at("step").get<std::uint64_t>(), line};
    }
  }
  return best;
}

json make_replay_reproducer(const CheckResult& replay, const Pslg& input, const Options& options, const std::string& part,
                            std::uint64_t step, const std::string& log_prefix) {
  json points = json::array(), segments = json::array(), holes = json::array();
  for (const Point2& p : input.points) points.push_back({p.x, p.y});
  for (const Segment& s : input.segments) segments.push_back({s.a, s.b});
  for (const Point2& h : input.holes) holes.push_back({h.x, h.y});
  const auto opt = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
  json opts{{"engine", options.engine.empty() ? json(nullptr) : json(options.engine)},
            {"kappa_deg", opt(options.kappa_deg)},
            {"kappa_hat_deg", opt(options.kappa_hat_deg)},
            {"disc", options.disc == Disc::Closed ? "closed" : "open"},
            {"max_area", options.max_area},
            {"max_edge", options.max_edge},
            {"chew_h", options.chew_h}};
  return json{{"schema", kReproducerSchema},
              {"what", "a false claim of an event log: replaying the embedded log (its lines up to the claim) on the "
                       "embedded input with these options, event-replay's part `part` fails at `step`; input points, "
                       "segments and holes 0-based"},
              {"check", replay.name},
              {"options", opts},
              {"violation", {{"form", "replay"}, {"part", part}, {"step", step}, {"log", log_prefix}}},
              {"input", {{"points", points}, {"segments", segments}, {"holes", holes}}},
              {"recheck", "drlab verify --reproducer THIS_FILE"}};
}

Reproducer read_reproducer(const std::string& path) { return parse(JsonDocument::read(path, "reproducer")); }

Reproducer parse_reproducer(std::string text, const std::string& name) {
  return parse(JsonDocument(std::move(text), name));
}

Recheck recheck_reproducer(const Reproducer& r) {
  if (r.form == "replay") return recheck_replay(r);
  if (r.form == "lemma-3.3.6") return recheck_lemma_3_3_6(r);
  if (r.form == "lengths") return recheck_lengths(r);
  return recheck_lfs(r);
}

Recheck recheck_reproducer(const json& j) { return recheck_reproducer(parse_reproducer(j.dump(2), "<reproducer>")); }

}  // namespace drlab::verify
