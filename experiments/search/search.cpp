// drlab search: the plan's batches evaluated as suite cases (search.h).
#include "experiments/search/search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include "engine/core/atomic_file.h"
#include "engine/core/envelope.h"
#include "engine/core/interrupt.h"
#include "engine/core/json_input.h"
#include "engine/core/io.h"
#include "experiments/search/minimise.h"
#include "experiments/suite/suite_internal.h"

namespace drlab::search {

using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

// What an infeasible evaluation returns to the optimiser (which minimises): worse than any
// value a check or metric can have, and finite, so that model-based methods (BOBYQA) are not
// handed an infinity.
constexpr double kInfeasible = 1e300;

json coordinate_value(const Coordinate& k, double v) {
  if (k.integral()) return json(static_cast<std::int64_t>(std::llround(v)));
  return json(v);
}

// The study name every case of a search carries (suite::Case::study): the search's own name.
// A case's index is 0: its place is the trace's (a case met twice is one case).
suite::Case case_of(const Config& cfg, const std::vector<double>& x, const fs::path& out, json& parameters) {
  parameters = json::object();
  json params = cfg.params, options = cfg.options;
  Pslg moved;
  const bool vertices = cfg.generator.empty();
  if (vertices) moved = cfg.seed_input;
  for (std::size_t i = 0; i < cfg.coordinates.size(); ++i) {
    const Coordinate& k = cfg.coordinates[i];
    const json v = coordinate_value(k, x[i]);
    parameters[k.label()] = v;
    switch (k.kind) {
      case Coordinate::Kind::Param: params[k.name] = v; break;
      case Coordinate::Kind::Option: options[k.name] = v; break;
      case Coordinate::Kind::VertexX: moved.points[k.vertex].x = x[i]; break;
      case Coordinate::Kind::VertexY: moved.points[k.vertex].y = x[i]; break;
    }
  }
  json input;
  if (!vertices) {
    input = {{"generator", cfg.generator}, {"params", params}, {"seed", cfg.generator_seed}};
  } else {
    // The input's bytes name it: the same coordinates (or any that write the same file) are
    // one case.
    std::ostringstream os;
    write_poly(os, moved, "written by drlab search from " + fs::path(cfg.file).filename().string());
    const std::string bytes = os.str();
    const std::string h = suite::fnv1a_hex(bytes);
    const fs::path file = out / "inputs" / (h + ".poly");
    std::error_code ec;
    if (!fs::exists(file, ec)) write_file_atomically(file.string(), bytes);
    input = {{"file", "inputs/" + h + ".poly"}, {"bytes_hash", h}, {"path", fs::absolute(file).string()}};
  }
  return suite::make_case(cfg.name, input, cfg.engine, options, cfg.checks, 0);
}

std::string short_unmet(const json& check) {
  const json& d = check.value("details", json::object());
  if (d.contains("unmet") && d["unmet"].is_array() && !d["unmet"].empty()) {
    const json& u = d["unmet"][0];
    if (u.is_object()) return u.value("hypothesis", u.dump());
    if (u.is_string()) return u.get<std::string>();
  }
  if (check.contains("unmet")) {
    const json& u = check["unmet"];
    if (u.is_string()) return u.get<std::string>();
    if (u.is_object()) return u.value("hypothesis", u.value("requires", u.dump()));
    if (u.is_array() && !u.empty()) return u[0].is_string() ? u[0].get<std::string>() : u[0].dump();
  }
  return check.value("summary", "");
}

}  // namespace

Evaluation evaluate_case(const Config& cfg, const json& k, const std::string& case_dir, const json& parameters) {
  Evaluation e;
  if (!k.is_object()) {
    e.why = "the case did not finish";
    return e;
  }
  e.outcome = k.value("outcome", "");
  const Objective& ob = cfg.objective;
  if (!ob.check.empty()) {
    if (e.outcome != "ok" && e.outcome != "verify-failed") {
      e.why = "the run ended " + e.outcome;
      return e;
    }
    const json v = suite::read_json_or_null(fs::path(case_dir) / "verify.json");
    const json* check = nullptr;
    if (v.is_object() && v.contains("checks") && v["checks"].is_array()) {
      for (const json& c : v["checks"]) {
        if (c.is_object() && c.value("name", "") == ob.check) check = &c;
      }
    }
    if (!check) {
      e.why = "verify.json has no check " + ob.check;
      return e;
    }
    e.verdict = check->value("verdict", "");
    // The hypotheses were decided exactly by the verifier: only holds and FAILS are samples
    // (and measured, when the objective asks for it: search.h, Objective::measured_samples).
    if (e.verdict != "holds" && e.verdict != "FAILS" && !(ob.measured_samples && e.verdict == "measured")) {
      e.why = ob.check + " is " + e.verdict + ": " + short_unmet(*check);
      return e;
    }
    const json::json_pointer p(ob.pointer);
    if (!check->contains(p) || !(*check)[p].is_number()) {
      e.why = ob.check + " has no number at " + ob.pointer;
      return e;
    }
    e.value = (*check)[p].get<double>();
    e.feasible = std::isfinite(e.value);
    if (!e.feasible) e.why = "not a finite value";
    return e;
  }
  const json& m = k.value("metrics", json::object());
  if (const Threshold* t = threshold_of(ob.metric)) {
    const bool terminates = e.outcome == "ok";
    const bool does_not = e.outcome == "budget-exhausted" || e.outcome == "precision-floor";
    if (!terminates && !does_not) {
      e.why = "the run ended " + e.outcome + ", which says nothing about termination";
      return e;
    }
    e.feasible = t->terminates ? terminates : does_not;
    if (!e.feasible) e.why = "the run ended " + e.outcome;
    e.value = parameters.at(ob.coordinate).get<double>();
    return e;
  }
  if (e.outcome != "ok") {
    e.why = "the run ended " + e.outcome;
    return e;
  }
  const auto number_at = [&](std::initializer_list<const char*> path) -> std::optional<double> {
    const json* j = &m;
    for (const char* f : path) {
      if (!j->is_object() || !j->contains(f)) return std::nullopt;
      j = &(*j)[f];
    }
    if (!j->is_number()) return std::nullopt;
    return j->get<double>();
  };
  std::optional<double> v;
  if (ob.metric == "min-angle") v = number_at({"angles_deg", "min"}) ? number_at({"angles_deg", "min"}) : number_at({"mesh_angles_deg", "min"});
  if (ob.metric == "max-angle") v = number_at({"angles_deg", "max"}) ? number_at({"angles_deg", "max"}) : number_at({"mesh_angles_deg", "max"});
  if (ob.metric == "steiner-points") v = number_at({"steiner_points"});
  if (!v) {
    e.why = "the case has no " + ob.metric;
    return e;
  }
  e.value = *v;
  e.feasible = true;
  return e;
}

namespace {

struct TraceCache {
  std::map<std::string, json> by_case;  // case id -> an earlier trace line of this configuration
};

// The trace lines an earlier, interrupted run of the same configuration wrote (a torn last line
// is dropped): their evaluations need not run again.
TraceCache read_trace(const fs::path& p, const std::string& config_hash) {
  TraceCache c;
  std::ifstream is(p);
  for (std::string line; std::getline(is, line);) {
    const std::optional<json> j = try_parse_json_bounded(line);
    if (!j || !j->is_object() || field_or(*j, "config", nullptr) != config_hash || !j->contains("case") ||
        !(*j)["case"].is_string() || !j->contains("feasible") || !(*j)["feasible"].is_boolean()) {
      continue;
    }
    c.by_case[(*j)["case"].get<std::string>()] = *j;
  }
  return c;
}

json plan_json(const Plan& p) {
  const auto phase = [](const Phase& ph) {
    if (ph.method.empty()) return json(nullptr);
    return json{{"method", ph.method}, {"runs", ph.runs}, {"max_evaluations", ph.budget.max_evaluations},
                {"x_tolerance", ph.budget.x_tolerance}, {"f_tolerance", ph.budget.f_tolerance}};
  };
  return {{"seed", p.seed}, {"global", phase(p.global)}, {"local", phase(p.local)}};
}

}  // namespace

namespace {

// The violating evaluation's input made small (minimise.h), every candidate a file case with the
// evaluation's engine, options and checks; written to DIR/violation.poly, DIR/violation.json and,
// when the check writes one (the per-event checks, event-replay), the verifier's reproducer of
// the minimised case as DIR/violation.reproducer.json (drlab verify --reproducer re-checks it).
json minimise(const Config& cfg, const json& line, const suite::Config& sc, const suite::RunOptions& so,
              const fs::path& out, const RunOptions& options, std::ostream& log) {
  const std::string id = line["case"].get<std::string>();
  const json k = suite::read_json_or_null(out / "cases" / id / "case.json");
  if (!k.is_object()) return {{"case", id}, {"minimised", false}, {"why", "the violating case's case.json is gone"}};
  const fs::path poly = k["input"].contains("path") ? fs::path(k["input"]["path"].get<std::string>())
                                                    : out / "cases" / id / "input.poly";
  const Pslg original = read_poly(poly.string());
  const json engine = k["engine"], options_json = k["options"], checks = k["checks"];
  std::map<std::string, std::string> case_of_input;  // the candidates' cases, by input bytes
  const auto file_case = [&](const Pslg& g) {
    std::ostringstream os;
    write_poly(os, g, "a violation minimised by drlab search");
    const std::string bytes = os.str();
    const std::string h = suite::fnv1a_hex(bytes);
    const fs::path file = out / "inputs" / (h + ".poly");
    std::error_code ec;
    if (!fs::exists(file, ec)) write_file_atomically(file.string(), bytes);
    const json input{{"file", "inputs/" + h + ".poly"}, {"bytes_hash", h}, {"path", fs::absolute(file).string()}};
    return suite::make_case(cfg.name, input, engine.get<std::string>(), options_json, checks, 0);
  };
  const ViolationTest violates = [&](const std::vector<Pslg>& gs) {
    std::vector<suite::Case> cases, distinct;
    for (const Pslg& g : gs) {
      cases.push_back(file_case(g));
      if (std::none_of(distinct.begin(), distinct.end(), [&](const suite::Case& c) { return c.id == cases.back().id; })) {
        distinct.push_back(cases.back());
      }
    }
    const std::vector<json> done = suite::run_cases(sc, distinct, so, log);
    std::map<std::string, bool> fails;
    for (std::size_t i = 0; i < distinct.size(); ++i) {
      const Evaluation e = evaluate_case(cfg, done[i], (out / "cases" / distinct[i].id).string(), json::object());
      fails[distinct[i].id] = e.feasible && e.verdict == "FAILS";
    }
    std::vector<bool> v;
    for (const suite::Case& c : cases) v.push_back(fails[c.id]);
    return v;
  };
  if (!options.quiet) log << "[search " << cfg.name << "] minimising the violation of " << cfg.objective.check << '\n';
  const Minimised m = minimise_violation(original, violates, 400);
  const suite::Case last = file_case(m.input);
  const fs::path cdir = out / "cases" / last.id;
  // The minimised input's own case (run already, or now when nothing was removed or rounded).
  if (suite::finished_case(options.out, last).is_null()) suite::run_cases(sc, {last}, so, log);
  std::ostringstream os;
  write_poly(os, m.input, "a violation of " + cfg.objective.check + " found and minimised by drlab search");
  write_file_atomically((out / "violation.poly").string(), os.str());
  json v{{"check", cfg.objective.check},
         {"evaluation", line["evaluation"]},
         {"parameters", line["parameters"]},
         {"case", id},
         {"minimised_case", last.id},
         {"minimised", true},
         {"vertices_before", m.vertices_before},
         {"vertices_after", m.vertices_after},
         {"digits_before", m.digits_before},
         {"digits_after", m.digits_after},
         {"candidates", m.evaluations},
         {"budget_exhausted", m.budget_exhausted},
         {"poly", "violation.poly"},
         {"reproducer", nullptr}};
  const fs::path rep = cdir / ("verify." + cfg.objective.check + ".reproducer.json");
  std::error_code ec;
  if (fs::exists(rep, ec)) {
    std::ifstream is(rep, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    write_file_atomically((out / "violation.reproducer.json").string(), bytes);
    v["reproducer"] = "violation.reproducer.json";
  } else {
    v["reproducer_note"] = "drlab verify writes no reproducer for " + cfg.objective.check +
                           " (only the per-event checks and event-replay have one): violation.poly and its case "
                           "cases/" + last.id + " reproduce it";
  }
  json vj = envelope("drlab.search-violation/1");
  vj["search"] = cfg.name;
  vj["violation"] = v;
  write_file_atomically((out / "violation.json").string(), vj.dump(1) + "\n");
  return v;
}

}  // namespace

Outcome run_search(const Config& cfg, const RunOptions& options, std::ostream& log) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const fs::path out(options.out);
  std::error_code ec;
  fs::create_directories(out / "inputs", ec);
  if (ec) throw OutputError("cannot write --out " + out.string() + ": " + ec.message());
  suite::SuiteLock lock(out, options.shard, "search");
  const bool sharded = options.shard.count > 1;
  const bool writer = options.shard.index == 0;  // shard 0 writes the trace and the results
  const fs::path trace_path = out / "trace.jsonl";
  const TraceCache cache = sharded ? TraceCache{} : read_trace(trace_path, cfg.hash);
  // The trace is written again from the start: the replayed plan reproduces its lines, and a
  // line of another configuration does not stay. A shard other than 0 writes none.
  std::ostringstream discard;
  std::ofstream trace_file;
  if (writer) {
    trace_file.open(trace_path, std::ios::trunc);
    if (!trace_file) throw OutputError("cannot write " + trace_path.string());
  }
  std::ostream& trace = writer ? static_cast<std::ostream&>(trace_file) : discard;

  suite::Config sc;
  sc.path = cfg.path;
  sc.name = cfg.name;
  suite::RunOptions so;
  so.drlab = options.drlab;
  so.out = options.out;
  so.jobs = options.jobs;
  so.quiet = true;
  so.grace_s = options.grace_s;

  Box box;
  for (const Coordinate& k : cfg.coordinates) {
    box.lower.push_back(k.low);
    box.upper.push_back(k.high);
  }
  Outcome res;
  std::size_t evaluation = 0;
  std::optional<json> best;  // the best feasible trace line
  std::optional<json> violation;  // the best trace line whose check FAILS
  std::map<std::string, suite::Case> evaluated;  // every case of the search, by id
  std::vector<json> feasible_lines, infeasible_lines;
  const std::size_t global_runs = cfg.plan.global.method.empty() ? 0 : cfg.plan.global.runs;
  const BatchObjective objective = [&](const std::vector<Request>& batch) {
    std::vector<suite::Case> cases;
    std::vector<json> parameters(batch.size());
    std::vector<std::size_t> which(batch.size());  // batch entry -> its case
    for (std::size_t i = 0; i < batch.size(); ++i) {
      std::vector<double> x(batch[i].x.size());
      for (std::size_t d = 0; d < x.size(); ++d) x[d] = cfg.coordinates[d].snap(batch[i].x[d]);
      suite::Case c = case_of(cfg, x, out, parameters[i]);
      const auto same = std::find_if(cases.begin(), cases.end(), [&](const suite::Case& o) { return o.id == c.id; });
      which[i] = static_cast<std::size_t>(same - cases.begin());
      if (same == cases.end()) {
        evaluated.emplace(c.id, c);
        cases.push_back(std::move(c));
      }
    }
    // What an earlier run's trace already decided is not run again; of the rest a shard runs
    // its own part (the k-th distinct case of the batch is shard k mod N's).
    std::vector<suite::Case> to_run, others;
    for (std::size_t k = 0; k < cases.size(); ++k) {
      if (cache.by_case.count(cases[k].id)) continue;
      (k % options.shard.count == options.shard.index ? to_run : others).push_back(cases[k]);
    }
    const std::vector<json> done = to_run.empty() ? std::vector<json>() : suite::run_cases(sc, to_run, so, log);
    res.ran += to_run.size();
    res.cached += cases.size() - to_run.size() - others.size();
    std::map<std::string, json> finished;
    for (std::size_t i = 0; i < to_run.size(); ++i) finished[to_run[i].id] = done[i];
    // The other shards' cases, as they finish (the shards run the same plan at the same time).
    const auto waited_from = std::chrono::steady_clock::now();
    for (const suite::Case& c : others) {
      for (;;) {
        json k = suite::finished_case(options.out, c);
        if (!k.is_null()) {
          finished[c.id] = std::move(k);
          break;
        }
        if (interrupt_requested()) throw suite::Interrupted("interrupted while waiting for the other shards' cases");
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - waited_from).count() > options.shard_wait_s) {
          throw OutputError("shard " + std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count) +
                            " waited " + std::to_string(options.shard_wait_s) + " s for case " + c.id + " of another "
                            "shard (" + (out / "cases" / c.id).string() + "): the shards of a search must run at the "
                            "same time; rerun them all to resume");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    std::vector<double> values;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const suite::Case& c = cases[which[i]];
      json line;
      const auto hit = cache.by_case.find(c.id);
      Evaluation e;
      if (hit != cache.by_case.end()) {
        // The line as an earlier run wrote it (null where a field does not apply).
        const json& h = hit->second;
        const auto text = [&](const char* f) { return h.contains(f) && h[f].is_string() ? h[f].get<std::string>() : ""; };
        e.feasible = h["feasible"].get<bool>() && h.contains("value") && h["value"].is_number();
        e.value = e.feasible ? h["value"].get<double>() : 0;
        e.why = text("why");
        e.outcome = text("outcome");
        e.verdict = text("verdict");
      } else {
        e = evaluate_case(cfg, finished[c.id], (out / "cases" / c.id).string(), parameters[i]);
      }
      const Request& r = batch[i];
      line = {{"evaluation", evaluation++},
              {"batch", r.batch},
              {"run", r.run},
              {"phase", r.run < global_runs ? "global" : "local"},
              {"ordinal", r.ordinal},
              {"parameters", parameters[i]},
              {"case", c.id},
              {"config", cfg.hash},
              {"outcome", e.outcome},
              {"verdict", e.verdict.empty() ? json(nullptr) : json(e.verdict)},
              {"feasible", e.feasible},
              {"value", e.feasible ? json(e.value) : json(nullptr)},
              {"why", e.feasible ? json(nullptr) : json(e.why)}};
      trace << line.dump() << '\n';
      ++res.evaluations;
      if (!e.feasible) {
        ++res.infeasible;
        values.push_back(kInfeasible);
        continue;
      }
      if (e.verdict == "FAILS") {
        ++res.violations;
        const bool better_violation = !violation || (cfg.objective.maximise ? e.value > (*violation)["value"].get<double>()
                                                                            : e.value < (*violation)["value"].get<double>());
        if (better_violation) violation = line;
      }
      const bool better = !best || (cfg.objective.maximise ? e.value > (*best)["value"].get<double>()
                                                           : e.value < (*best)["value"].get<double>());
      if (better) best = line;
      feasible_lines.push_back(line);
      values.push_back(cfg.objective.maximise ? -e.value : e.value);
    }
    trace.flush();
    if (!trace) throw OutputError("cannot write " + trace_path.string());
    if (!options.quiet && writer) {
      log << "\r[search " << cfg.name << "] " << res.evaluations << " evaluations, " << res.infeasible
          << " infeasible, best " << (best ? (*best)["value"].dump() : std::string("none")) << "   " << std::flush;
    }
    return values;
  };
  const PlanResult plan = run_plan(cfg.plan, box, objective);
  if (writer) trace_file.close();
  if (!options.quiet && writer) log << '\n';

  if (!writer) {
    // A shard other than 0: its cases are in DIR/cases; shard 0 writes the results.
    res.found = best.has_value();
    if (best) res.best = (*best)["value"].get<double>();
    return res;
  }
  json summary = envelope(kSummarySchema);
  summary["search"] = {{"name", cfg.name}, {"description", cfg.description}, {"config", cfg.path},
                       {"config_hash", cfg.hash}};
  const Objective& ob = cfg.objective;
  summary["objective"] = {{"check", ob.check.empty() ? json(nullptr) : json(ob.check)},
                          {"value", ob.check.empty() ? json(nullptr) : json(ob.pointer)},
                          {"metric", ob.metric.empty() ? json(nullptr) : json(ob.metric)},
                          {"coordinate", ob.coordinate.empty() ? json(nullptr) : json(ob.coordinate)},
                          {"goal", ob.maximise ? "maximise" : "minimise"},
                          {"samples", ob.check.empty() ? json(nullptr)
                                      : json(ob.measured_samples ? "measured too" : "decided")}};
  json space = json::array();
  for (const Coordinate& k : cfg.coordinates) {
    space.push_back({{"coordinate", k.label()}, {"low", k.low}, {"high", k.high},
                     {"step", k.step > 0 ? json(k.step) : json(nullptr)}});
  }
  summary["space"] = space;
  summary["input"] = cfg.generator.empty() ? json{{"file", cfg.file}} : json{{"generator", cfg.generator}, {"params", cfg.params}, {"seed", cfg.generator_seed}};
  summary["engine"] = cfg.engine;
  summary["options"] = cfg.options;
  summary["optimiser"] = plan_json(cfg.plan);
  summary["evaluations"] = res.evaluations;
  summary["infeasible"] = res.infeasible;
  summary["violations"] = res.violations;
  summary["batches"] = plan.batches;
  json runs = json::array();
  for (const RunRecord& r : plan.runs) {
    const bool any = r.result.evaluations > 0 && r.result.value < kInfeasible;
    runs.push_back({{"run", r.run}, {"phase", r.phase}, {"method", r.method}, {"seed", r.seed}, {"start", r.start},
                    {"evaluations", r.result.evaluations}, {"stop", r.result.stop},
                    {"best", any ? json(ob.maximise ? -r.result.value : r.result.value) : json(nullptr)}});
  }
  summary["runs"] = runs;
  summary["best"] = best ? json{{"value", (*best)["value"]}, {"evaluation", (*best)["evaluation"]},
                                {"parameters", (*best)["parameters"]}, {"case", (*best)["case"]},
                                {"verdict", (*best)["verdict"]}, {"poly", "best.poly"}}
                         : json(nullptr);
  if (ob.constant) {
    summary["constant"] = {{"value", *ob.constant}, {"what", ob.constant_what},
                           {"best_over_constant", best ? json((*best)["value"].get<double>() / *ob.constant) : json(nullptr)}};
  }
  // A threshold's bracket: the best feasible value and the nearest evaluated value beyond it of
  // the other termination status (the switch lies between them when termination is monotone).
  if (!ob.coordinate.empty() && best) {
    const double b = (*best)["value"].get<double>();
    std::optional<double> other;
    std::ifstream is(trace_path);
    for (std::string s; std::getline(is, s);) {
      const json j = json::parse(s);
      if (j["feasible"].get<bool>()) continue;
      const std::string o = j.value("outcome", "");
      const bool opposite = threshold_of(ob.metric)->terminates ? (o == "budget-exhausted" || o == "precision-floor") : o == "ok";
      if (!opposite) continue;
      const double v = j["parameters"][ob.coordinate].get<double>();
      if (ob.maximise ? v > b && (!other || v < *other) : v < b && (!other || v > *other)) other = v;
    }
    const bool terminating_side = threshold_of(ob.metric)->terminates;
    summary["bracket"] = {{terminating_side ? "terminating" : "failing", b},
                          {terminating_side ? "failing" : "terminating", other ? json(*other) : json(nullptr)},
                          {"width", other ? json(std::abs(*other - b)) : json(nullptr)}};
  }
  summary["shards"] = options.shard.count;
  summary["cases_run"] = res.ran;
  summary["cases_cached"] = res.cached;
  summary["jobs"] = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  summary["wall_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  if (best) {
    res.found = true;
    res.best = (*best)["value"].get<double>();
    const std::string id = (*best)["case"].get<std::string>();
    const fs::path cdir = out / "cases" / id;
    json k = suite::read_json_or_null(cdir / "case.json");
    // A best evaluation read from the trace of an earlier run whose case directory is gone: its
    // case is run again for its input and record.
    if (!k.is_object()) k = suite::run_cases(sc, {evaluated.at(id)}, so, log).front();
    fs::path poly = cdir / "input.poly";
    if (k.is_object() && k.contains("input") && k["input"].contains("path")) poly = k["input"]["path"].get<std::string>();
    std::ifstream is(poly, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    if (!is.good() && bytes.empty()) throw OutputError("cannot read the best case's input " + poly.string());
    write_file_atomically((out / "best.poly").string(), bytes);
    json bj = envelope("drlab.search-best/1");
    bj["search"] = cfg.name;
    bj["evaluation"] = *best;
    bj["case_dir"] = "cases/" + id;
    bj["case"] = k.is_object() ? json{{"input", k["input"]}, {"engine", k["engine"]}, {"options", k["options"]},
                                      {"checks", k["checks"]}, {"outcome", k["outcome"]}}
                               : json(nullptr);
    write_file_atomically((out / "best.json").string(), bj.dump(1) + "\n");
  }
  if (violation) summary["violation"] = minimise(cfg, *violation, sc, so, out, options, log);
  write_file_atomically((out / "summary.json").string(), summary.dump(1) + "\n");
  res.summary = std::move(summary);
  return res;
}

}  // namespace drlab::search
