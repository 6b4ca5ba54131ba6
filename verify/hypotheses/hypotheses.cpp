#include "verify/hypotheses/hypotheses.h"

#include "verify/mesh/angle_bound.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "verify/events/event_log.h"
#include "verify/events/event_replay.h"
#include "verify/hypotheses/constants.h"

namespace drlab::verify {

namespace {

// Where an input assumption fails, from the classification's first failing part: the
// condition, and the witness in words when it has the usual shape (a vertex and two segments).
std::pair<std::string, Json> assumption_where(const nlohmann::json& classification, const std::string& name) {
  for (const auto& a : classification.at("assumptions")) {
    if (a.at("name") != name) continue;
    for (const auto& part : a.at("parts")) {
      if (part.at("holds").get<bool>()) continue;
      const std::string condition = part.value("condition", "");
      // The assumptions that include Assumption 2.2.1 fail with it: say where it fails.
      if (condition.rfind("Assumption ", 0) == 0 && condition != name) {
        auto [inner, witness] = assumption_where(classification, condition);
        return {"it includes " + condition + ", which fails: " + inner, witness};
      }
      const nlohmann::json& w = part.contains("witness") ? part.at("witness") : nlohmann::json();
      std::string where = condition + " fails";
      if (w.is_object() && w.contains("vertex") && w.contains("segments") && w.at("segments").size() == 2) {
        where += " at vertex " + w.at("vertex").dump() + ", segments " + w.at("segments")[0].dump() + " and " +
                 w.at("segments")[1].dump();
        if (w.contains("length_ratio")) {
          char buf[96];
          std::snprintf(buf, sizeof buf, " (|S1|/|S2| = %.17g, not a power of two)", w.at("length_ratio").get<double>());
          where += buf;
        } else if (w.contains("degrees")) {
          char buf[64];
          std::snprintf(buf, sizeof buf, " (angle %.6g degrees)", w.at("degrees").get<double>());
          where += buf;
        }
      } else if (w.is_object() && w.contains("vertex")) {
        where += " at vertex " + w.at("vertex").dump();
      } else if (!w.is_null()) {
        where += ": " + w.dump();
      }
      const auto count = part.find("violations");
      if (count != part.end() && count->is_number() && count->get<long>() > 1) {
        where += " (" + std::to_string(count->get<long>()) + " violations; drlab info lists them)";
      }
      return {where, Json(w)};
    }
    return {name + " fails", nullptr};
  }
  return {name + " is not classified", nullptr};
}

bool assumption_holds(const nlohmann::json& classification, const std::string& name) {
  for (const auto& a : classification.at("assumptions")) {
    if (a.at("name") == name) return a.at("holds").get<bool>();
  }
  return false;
}

Decision fails(std::string where, Json witness = nullptr) {
  Decision d;
  d.holds = false;
  d.where = std::move(where);
  d.witness = std::move(witness);
  return d;
}

Json engine_json(const Options& o) { return o.engine.empty() ? Json(nullptr) : Json(o.engine); }

}  // namespace

// ---- the one n/a helper ---------------------------------------------------------------------

void set_not_applicable(CheckResult& r, Json details, const Unmet& unmet, const std::string& summary_why) {
  details["applicable"] = false;
  details["hypothesis_not_met"] = unmet.requires_;
  r.details = std::move(details);
  r.passed = true;
  r.verdict = Verdict::NotApplicable;
  r.unmet = unmet;
  r.summary = "not applicable: " + (summary_why.empty() ? unmet.requires_ : summary_why);
}

void set_not_applicable(CheckResult& r, Json details, const std::string& requires_, const std::string& summary_why) {
  set_not_applicable(r, std::move(details), unmet_requirement(requires_), summary_why);
}

CheckResult not_applicable(std::string name, std::string what, Json details, const Unmet& unmet) {
  CheckResult r;
  r.name = std::move(name);
  r.what = std::move(what);
  set_not_applicable(r, std::move(details), unmet);
  return r;
}

CheckResult not_applicable(std::string name, std::string what, Json details, const std::string& requires_,
                           const std::string& hypothesis) {
  return not_applicable(std::move(name), std::move(what), std::move(details),
                        unmet_requirement(requires_, nullptr, hypothesis));
}

CheckResult measured(std::string name, std::string what, Json details, const std::string& requires_) {
  CheckResult r = not_applicable(std::move(name), std::move(what), std::move(details), requires_);
  r.verdict = Verdict::Measured;
  return r;
}

CheckResult Check::result() const {
  CheckResult r;
  r.name = name;
  r.what = what;
  return r;
}

CheckResult not_applicable(const Check& check, const Unmet& unmet) {
  return not_applicable(check.name, check.what, check.details, unmet);
}

CheckResult not_applicable(const Check& check, const std::string& requires_, const std::string& hypothesis) {
  return not_applicable(check.name, check.what, check.details, requires_, hypothesis);
}

CheckResult measured(const Check& check, const std::string& requires_) {
  return measured(check.name, check.what, check.details, requires_);
}

CheckResult measured(const Check& check) {
  if (!check.measured_only) throw std::logic_error(check.name + ": measured without a failed hypothesis");
  CheckResult r = not_applicable(check, *check.measured_only);
  r.verdict = Verdict::Measured;
  return r;
}

CheckResult undecided_hypothesis(const Check& check, const std::string& hypothesis) {
  CheckResult r = check.result();
  r.details = check.details;
  r.details["hypothesis_undecided"] = hypothesis;
  r.passed = false;
  r.verdict = Verdict::Undecided;
  r.summary = "UNDECIDED: whether " + hypothesis + " holds is within the rounding of the constants' enclosures";
  return r;
}

void set_measured(CheckResult& r, const Unmet& unmet) {
  r.details["applicable"] = false;
  r.details["hypothesis_not_met"] = unmet.requires_;
  r.passed = true;
  r.verdict = Verdict::Measured;
  r.unmet = unmet;
}

namespace {
// A summary without its leading verdict word: inside a measured check's summary it would read
// as that check's verdict ("measured, no verdict (...); holds; ..."); the decision is kept in
// details.verdict_if_applicable instead.
std::string without_verdict_word(std::string text) {
  for (const char* lead : {"holds vacuously: ", "holds; ", "holds: ", "FAILS; ", "FAILS: ", "undecided: ",
                           "undecided; ", "UNDECIDED "}) {
    if (text.rfind(lead, 0) == 0) return text.substr(std::char_traits<char>::length(lead));
  }
  return text;
}
}  // namespace

void demote_to_measured(CheckResult& r, const Unmet& unmet) {
  const Verdict v = r.verdict.value_or(r.passed ? Verdict::Holds : Verdict::Fails);
  if (v == Verdict::NotApplicable || v == Verdict::Measured) return;
  if (!r.details.is_object()) r.details = Json::object();
  r.details["verdict_if_applicable"] = v == Verdict::Fails ? "fails" : v == Verdict::Undecided ? "undecided" : "holds";
  const std::string measurement = without_verdict_word(r.summary);
  r.details["summary_if_applicable"] = measurement;  // the measurement in words (drlab verify prints it)
  r.details.erase("verdict");
  // A per-event violation's reproducer seed is a claim that the theorem failed: renamed.
  if (r.details.contains("violation")) {
    r.details["violation_if_applicable"] = r.details.at("violation");
    r.details.erase("violation");
  }
  set_measured(r, unmet);
  r.summary = "measured, no verdict (requires " + unmet.requires_ + " -- " + unmet.where + "); " + measurement;
}

Unmet unmet_of(const Hypothesis& h, const Decision& d) {
  return Unmet{h.name, d.requires_.empty() ? h.requires_ : d.requires_, d.where, d.witness};
}

Unmet unmet_requirement(const std::string& requires_, const nlohmann::json* assumptions,
                        const std::string& hypothesis) {
  Unmet u{hypothesis.empty() ? requires_ : hypothesis, requires_, "", nullptr};
  if (assumptions != nullptr && requires_.rfind("Assumption ", 0) == 0) {
    const std::string name = requires_.substr(0, requires_.find(' ', 11));
    auto [where, witness] = assumption_where(*assumptions, name);
    u.hypothesis = name;
    u.where = std::move(where);
    u.witness = std::move(witness);
  }
  return u;
}

// ---- the hypotheses -------------------------------------------------------------------------

namespace hypotheses {

Hypothesis mesh_conforming(std::initializer_list<const char*> checks) {
  std::vector<std::string> names(checks.begin(), checks.end());
  return {"mesh: conforming Delaunay", "a conforming Delaunay triangulation of the domain",
          [names](const CheckContext& c) {
            for (const std::string& n : names) {
              const CheckResult* b = c.basic.find(n);
              if (b == nullptr || !b->passed) {
                Decision d = fails("the " + n + " check failed" + (b ? ": " + b->summary : std::string()),
                                   b ? b->witness : Json(nullptr));
                d.requires_ = "a conforming Delaunay triangulation of the domain (the " + n + " check failed)";
                return d;
              }
            }
            return Decision{};
          }};
}

Hypothesis mesh_covers_domain() {
  return {"mesh: covers the domain", "a mesh that covers exactly the domain", [](const CheckContext& c) {
            for (const char* n : {"complex", "holes"}) {
              const CheckResult* b = c.basic.find(n);
              if (b == nullptr || !b->passed) {
                Decision d = fails(std::string("the ") + n + " check failed" + (b ? ": " + b->summary : std::string()),
                                   b ? b->witness : Json(nullptr));
                d.requires_ = std::string("a mesh that covers exactly the domain (the ") + n + " check failed)";
                return d;
              }
            }
            return Decision{};
          }};
}

Hypothesis mesh_chains_exact() {
  return {"mesh: chains exact", "every input segment exactly a union of output subsegments (no chain vertex off its segment)",
          [](const CheckContext& c) {
            const CheckResult* b = c.basic.find("conformality");
            if (b == nullptr || !b->details.contains("chain_vertices_off_segment")) {
              return fails("the conformality check did not run");
            }
            // The count covers the chains found; a segment without one is no exact chain either.
            if (!b->passed || b->details.value("segments_without_chain", 0) != 0) {
              return fails("the conformality check failed: " + b->summary, b->witness);
            }
            const auto off = b->details.at("chain_vertices_off_segment").get<std::size_t>();
            if (off == 0) return Decision{};
            char far[48] = "";
            if (b->worst.is_object() && b->worst.contains("relative_distance")) {
              std::snprintf(far, sizeof far, ", the farthest at relative distance %.3g",
                            b->worst.at("relative_distance").get<double>());
            }
            Decision d = fails(std::to_string(off) +
                                   " chain vertex(es) off their input segment (split points rounded to doubles)" + far,
                               b->witness);
            d.details["chain_vertices_off_segment"] = off;
            return d;
          }};
}

Hypothesis replay_true() {
  return {"event log", "an event log whose claims are true, replayed whole", [](const CheckContext& c) {
            if (c.replay == nullptr) return fails("no event log (--events)");
            if (!c.replay->complete) {
              Decision d = fails("the log was cut or stopped early: " + c.replay->check.summary);
              d.requires_ = "the whole event log replayed (it was cut or stopped early)";
              return d;
            }
            // Every part must hold, the re-derived ones included (issue #22 req 1: circumcenter,
            // measures, present, quality, conformality_first, placement, final_state): a lemma
            // decided on an event whose circumcenter is not its triangle's, or whose triangle was
            // not there, would fail or hold for the wrong reason. Whole-log, not per event: an
            // event after a false claim is replayed from a state the run may never have had.
            // Options::rederived_parts_gate_checks = false (unit tests of a check's inequality on
            // hand-made logs, never the CLI) asks only for the consistency parts, and the
            // decision says so in its details.
            static const char* const kRederived[] = {"circumcenter", "measures",  "present",    "quality",
                                                     "conformality_first", "placement", "final_state"};
            const bool all_parts = c.options.rederived_parts_gate_checks;
            Decision ok;
            if (!all_parts) ok.details["replay_gate"] = "consistency parts only (Options::rederived_parts_gate_checks off)";
            const auto& parts = c.replay->check.details.at("parts");
            for (const auto& p : parts) {
              const std::string name = p.at("part").get<std::string>();
              const bool rederived =
                  std::find(std::begin(kRederived), std::end(kRederived), name) != std::end(kRederived);
              if (rederived && !all_parts) continue;
              if (p.at("passed").get<bool>()) continue;
              const bool undecided = p.value("count", 0) == 0;  // failed without a defect: not decided
              Decision d = fails("event-replay's part " + name + (undecided ? " was not decided" : " failed") + ": " +
                                     c.replay->check.summary,
                                 p.contains("witnesses") ? p.at("witnesses")[0] : c.replay->check.witness);
              d.requires_ = "an event log whose claims are true, each re-derived by the replay (event-replay's part " +
                            name + (undecided ? " was not decided)" : " failed)");
              return d;
            }
            return ok;
          }};
}

Hypothesis engine_in(std::vector<std::string> engines, std::string requires_, bool report) {
  return {"engine", std::move(requires_), [engines, report](const CheckContext& c) {
            Decision d;
            if (report) d.details["engine"] = engine_json(c.options);
            if (std::find(engines.begin(), engines.end(), c.options.engine) == engines.end()) {
              d.holds = false;
              d.where = c.options.engine.empty() ? "the engine is not known (no run.json, no --engine)"
                                                 : "the mesh was made by engine " + c.options.engine;
            }
            return d;
          }};
}

Hypothesis kappa_known(std::string requires_) {
  return {"kappa", std::move(requires_), [](const CheckContext& c) {
            if (c.options.kappa_deg) return Decision{};
            return fails("no kappa: not in run.json, and --kappa not given");
          }};
}

Hypothesis kappa_hat_known(std::string requires_) {
  return {"kappa-hat", std::move(requires_), [](const CheckContext& c) {
            if (!c.options.kappa_hat_deg) return fails("no kappa-hat: not in run.json, and --kappa-hat not given");
            Decision d;
            d.details["kappa_hat_deg"] = *c.options.kappa_hat_deg;
            return d;
          }};
}

Hypothesis kappa_hat_at_most_limit(std::string requires_) {
  return {"kappa-hat", std::move(requires_), [](const CheckContext& c) {
            if (!c.options.kappa_hat_deg) return fails("no kappa-hat");
            // Exactly (issue 22): the run's kappa-hat is a number of degrees, the limit a closed
            // form; their cosines are bracketed with directed rounding until they separate.
            const AngleBound limit = kappa_hat_limit_bound();
            const AngleBound::Order o = compare_bounds(AngleBound(*c.options.kappa_hat_deg), limit);
            Decision d;
            if (o != AngleBound::Order::Below && o != AngleBound::Order::Equal) {
              char buf[128];
              std::snprintf(buf, sizeof buf, "kappa-hat = %.17g degrees%s", *c.options.kappa_hat_deg,
                            o == AngleBound::Order::Undecided ? " (undecided against the limit at 16384 bits)" : "");
              d = fails(buf, Json{{"kappa_hat_deg", *c.options.kappa_hat_deg}});
            }
            d.details = Json{{"kappa_hat_deg", *c.options.kappa_hat_deg}, {"kappa_hat_max_deg", limit.degrees()}};
            return d;
          }};
}

std::optional<double> quality_angle_deg(const Options& o) {
  return o.engine.rfind("ruppert", 0) == 0 ? o.kappa_deg : o.kappa_hat_deg;
}

Hypothesis quality_angle_known(std::string requires_) {
  return {"kappa-hat", std::move(requires_), [](const CheckContext& c) {
            if (quality_angle_deg(c.options)) return Decision{};
            return fails(c.options.engine.rfind("ruppert", 0) == 0
                             ? "no kappa: not in run.json, and --kappa not given"
                             : "no kappa-hat: not in run.json, and --kappa-hat not given");
          }};
}

Hypothesis quality_angle_below_30(std::string requires_) {
  return {"kappa-hat", std::move(requires_), [](const CheckContext& c) {
            const std::optional<double> a = quality_angle_deg(c.options);
            if (!a) return fails("no kappa or kappa-hat");
            Decision d;
            d.details["kappa_hat_deg"] = *a;
            if (*a < 30) return d;
            char buf[96];
            std::snprintf(buf, sizeof buf, "the run's quality angle is %.6g degrees", *a);
            Decision f = fails(buf, Json{{"kappa_hat_deg", *a}});
            f.details = d.details;
            return f;
          }};
}

Hypothesis log_without(const char* kind, std::string requires_) {
  const std::string k = kind;
  return {"event log", std::move(requires_), [k](const CheckContext& c) {
            if (c.log == nullptr) return Decision{};
            for (const LoggedEvent& e : c.log->events) {
              if (to_string(e.kind) == k) {
                return fails("the log has a " + k + " operation at step " + std::to_string(e.step) + " (line " +
                                 std::to_string(e.line) + ")",
                             Json{{"step", e.step}, {"line", e.line}, {"kind", k}});
              }
            }
            return Decision{};
          }};
}

Hypothesis log_with(const char* kind, std::string requires_) {
  const std::string k = kind;
  return {"event log", std::move(requires_), [k](const CheckContext& c) {
            if (c.log != nullptr) {
              for (const LoggedEvent& e : c.log->events) {
                if (to_string(e.kind) == k) return Decision{};
              }
            }
            return fails("the log has no " + k + " operation");
          }};
}

Hypothesis augmented_given(std::string requires_) {
  return {"augmented", std::move(requires_), [](const CheckContext& c) {
            if (c.options.augmented != nullptr) return Decision{};
            return fails("no augmented PSLG: run.json names none, and --augmented not given");
          }};
}

Hypothesis augmented_absent(std::string requires_) {
  return {"augmented", std::move(requires_), [](const CheckContext& c) {
            if (c.options.augmented == nullptr) return Decision{};
            return fails("the mesh was made from an augmented PSLG (--augmented, or run.json's augmented.poly)");
          }};
}

Hypothesis input_assumption(std::string assumption, bool measure_when_unmet) {
  Hypothesis h{assumption, assumption, nullptr, measure_when_unmet};
  h.decide = [assumption](const CheckContext& c) {
    const nlohmann::json& a = c.assumptions.get();
    if (assumption_holds(a, assumption)) return Decision{};
    auto [where, witness] = assumption_where(a, assumption);
    return fails(where, witness);
  };
  return h;
}

Hypothesis theta_star_defined(std::string requires_) {
  return {"theta*", std::move(requires_), [](const CheckContext& c) {
            const Json& theta = c.assumptions.get().at("theta_star_deg");
            if (theta.is_null()) return fails("no two input segments share an endpoint");
            Decision d;
            d.details["theta_star_deg"] = theta;
            return d;
          }};
}

Hypothesis non_acute_input() {
  return {"theta*", "non-acute input (theta* >= 90 degrees)", [](const CheckContext& c) {
            const auto& a = c.assumptions.get();
            // Exactly (assumptions.cpp: the smallest angle's dot product <= 0), not the reading.
            if (a.at("theta_star_non_acute").get<bool>()) return Decision{};
            const auto& w = a.at("theta_star");
            return fails("theta* = " + a.at("theta_star_deg").dump() + " degrees at vertex " +
                             (w.is_object() && w.contains("vertex") ? w.at("vertex").dump() : std::string("?")),
                         Json(w));
          }};
}

}  // namespace hypotheses

}  // namespace drlab::verify
