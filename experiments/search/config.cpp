// drlab.search-config/1: parsing and validation, every problem with the file, the line and the
// JSON pointer of the field (as experiments/suite/config.cpp reports a suite's). docs/search.md
// describes the format.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "engine/core/diagnostics.h"
#include "engine/core/io.h"
#include "engine/core/json_input.h"
#include "experiments/search/search.h"
#include "experiments/suite/suite_internal.h"

namespace drlab::search {

using json = nlohmann::json;
using ptr = json::json_pointer;

std::string Coordinate::label() const {
  switch (kind) {
    case Kind::Param: return "params." + name;
    case Kind::Option: return "options." + name;
    case Kind::VertexX: return "vertices." + std::to_string(vertex) + ".x";
    case Kind::VertexY: return "vertices." + std::to_string(vertex) + ".y";
  }
  return name;
}

double Coordinate::snap(double x) const {
  x = std::clamp(x, low, high);
  if (step <= 0) return x;
  const double k = std::floor((high - low) / step + 1e-9);  // the grid's last index (config arithmetic, not a verdict)
  const double i = std::clamp(std::round((x - low) / step), 0.0, k);
  return low + i * step;
}

const Threshold* threshold_of(const std::string& metric) {
  for (const Threshold& t : kThresholds) {
    if (metric == t.metric) return &t;
  }
  return nullptr;
}

bool Coordinate::integral() const { return step > 0 && step == std::floor(step) && low == std::floor(low); }

namespace {

// The run metrics an objective may name (search.h).
const std::vector<std::string>& metrics() {
  static const std::vector<std::string> m = {"min-angle",          "max-angle",   "steiner-points",
                                             "terminates-up-to",   "terminates-down-to", "stops-terminating-at",
                                             "fails-up-to",        "vertices-over-lower-bound"};
  return m;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

class Parser {
 public:
  Parser(std::string path, std::string text, const Known& known)
      : path_(std::move(path)), text_(std::move(text)), known_(known), where_(text_) {}

  Config run() {
    const json doc = parse_json_bounded(text_, path_);
    Config c;
    c.path = path_;
    if (!doc.is_object()) fail(ptr(""), "a search configuration is a JSON object");
    if (field_or(doc, "schema", nullptr) != kConfigSchema) {
      fail(ptr(doc.contains("schema") ? "/schema" : ""), std::string("the schema must be \"") + kConfigSchema + "\"");
    }
    known_fields(doc, ptr(""),
                 {"schema", "name", "description", "objective", "input", "engine", "options", "checks", "optimiser"});
    c.name = string_at(doc, "name", ptr(""));
    if (doc.contains("description") && !doc["description"].is_string()) add(ptr("/description"), "a string");
    const json description = field_or(doc, "description", "");
    c.description = description.is_string() ? description.get<std::string>() : "";
    objective(doc, c);
    input(doc, c);
    engine_and_options(doc, c);
    // |P'| over the certified lower bound on |P''| of any mesh conforming to the input with no angle
    // below alpha: the optimality check of the engine's theorem (Section 7.4 for Ruppert's
    // algorithm, Corollary 5.7.3 for the adaptive one after an augmenter), its empirical constant.
    if (c.objective.metric == "vertices-over-lower-bound") {
      if (c.engine == "ruppert") {
        c.objective.check = "section-7.4-optimality";
      } else if (c.engine == "adaptive") {
        c.objective.check = "corollary-5.7.3-optimality";
      } else {
        add(ptr("/objective/metric"), "vertices-over-lower-bound needs engine ruppert (Section 7.4) or adaptive with an "
                                      "augmenter (Corollary 5.7.3), not " + c.engine);
      }
      c.objective.pointer = "/worst/empirical_constant";
      c.objective.metric.clear();
    }
    checks(doc, c);
    optimiser(doc, c);
    if (c.coordinates.empty() && diag_.empty()) {
      add(ptr(""), "the search space is empty: give some parameter, option or vertex bounds {\"low\", \"high\"}");
    }
    // A threshold's coordinate must be one of the space's.
    if (!c.objective.coordinate.empty() &&
        std::none_of(c.coordinates.begin(), c.coordinates.end(),
                     [&](const Coordinate& k) { return k.label() == c.objective.coordinate; })) {
      std::vector<std::string> labels;
      for (const Coordinate& k : c.coordinates) labels.push_back(k.label());
      add(ptr("/objective/coordinate"), "\"" + c.objective.coordinate + "\" is not a coordinate of the space (its "
                                        "coordinates: " + join(labels) + ")");
    }
    if (!diag_.empty()) throw InputError(diag_);
    c.hash = suite::fnv1a_hex(doc.dump());
    return c;
  }

 private:
  [[noreturn]] void fail(const ptr& p, const std::string& msg) {
    add(p, msg);
    throw InputError(diag_);
  }
  void add(const ptr& p, const std::string& msg) {
    diag_.add(path_, where_.line_of(p), (p.empty() ? std::string("/") : p.to_string()) + ": " + msg);
  }
  void known_fields(const json& obj, const ptr& p, std::initializer_list<const char*> fields) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string key = it.key();
      if (std::none_of(fields.begin(), fields.end(), [&](const char* f) { return key == f; })) {
        std::string list;
        for (const char* f : fields) list += (list.empty() ? "" : ", ") + std::string(f);
        add(p / key, "unknown field (known: " + list + ")");
      }
    }
  }
  std::string string_at(const json& obj, const char* key, const ptr& p) {
    if (!obj.contains(key) || !obj[key].is_string() || obj[key].get<std::string>().empty()) {
      fail(p / key, "a non-empty string is required");
    }
    return obj[key].get<std::string>();
  }
  // An object {"low": L, "high": H[, "step": S]}: a coordinate's bounds.
  static bool is_range(const json& v) { return v.is_object() && (v.contains("low") || v.contains("high")); }
  bool range(const json& v, const ptr& p, Coordinate& k) {
    known_fields(v, p, {"low", "high", "step"});
    bool ok = true;
    for (const char* f : {"low", "high"}) {
      if (!v.contains(f) || !v[f].is_number()) {
        add(p / f, "a number");
        ok = false;
      }
    }
    if (!ok) return false;
    k.low = v["low"].get<double>();
    k.high = v["high"].get<double>();
    if (!(k.low < k.high)) {
      add(p / "high", "high must exceed low");
      return false;
    }
    if (v.contains("step")) {
      if (!v["step"].is_number() || !(v["step"].get<double>() > 0)) {
        add(p / "step", "a positive number (the grid low + k step)");
        return false;
      }
      k.step = v["step"].get<double>();
      if (k.step > k.high - k.low) {
        add(p / "step", "wider than the range: the grid would have one point");
        return false;
      }
    }
    return true;
  }

  void objective(const json& doc, Config& c) {
    const ptr p("/objective");
    if (!doc.contains("objective") || !doc["objective"].is_object()) {
      fail(p, "an object: {\"check\": NAME[, \"value\": POINTER], \"goal\": \"maximise\"} or {\"metric\": NAME, ...}");
    }
    const json& o = doc["objective"];
    known_fields(o, p, {"check", "value", "metric", "coordinate", "goal", "constant", "samples"});
    Objective& ob = c.objective;
    if (o.contains("check") == o.contains("metric")) {
      add(p, "exactly one of \"check\" (a verify check's value) and \"metric\" (a run metric)");
      return;
    }
    if (o.contains("check")) {
      ob.check = string_at(o, "check", p);
      if (std::find(known_.checks.begin(), known_.checks.end(), ob.check) == known_.checks.end()) {
        add(p / "check", "unknown check \"" + ob.check + "\" (drlab verify --list-checks: " + join(known_.checks) + ")");
      }
      if (o.contains("value")) {
        if (!o["value"].is_string()) {
          add(p / "value", "a JSON pointer into the check's entry of verify.json (\"/worst/ratio\")");
        } else {
          try {
            const ptr test(o["value"].get<std::string>());
            if (test.empty()) throw std::invalid_argument("empty");
            ob.pointer = o["value"].get<std::string>();
          } catch (const std::exception&) {
            add(p / "value", "not a JSON pointer: \"" + o["value"].get<std::string>() + "\" (\"/worst/ratio\")");
          }
        }
      }
      if (o.contains("coordinate")) add(p / "coordinate", "only a threshold metric has a coordinate");
      if (o.contains("samples")) {
        if (o["samples"] == "decided") {
          ob.measured_samples = false;
        } else if (o["samples"] == "measured too") {
          ob.measured_samples = true;
        } else {
          add(p / "samples", "\"decided\" (holds and FAILS, the default) or \"measured too\" (also measured: the "
                             "check's quantity computed without a verdict)");
        }
      }
    } else {
      if (o.contains("samples")) add(p / "samples", "only a check's objective has verdicts to choose samples by");
      ob.metric = string_at(o, "metric", p);
      if (std::find(metrics().begin(), metrics().end(), ob.metric) == metrics().end()) {
        add(p / "metric", "unknown metric \"" + ob.metric + "\" (known: " + join(metrics()) + ")");
      }
      if (o.contains("value")) add(p / "value", "a metric has no value pointer (that is a check's)");
      const bool threshold = threshold_of(ob.metric) != nullptr;
      if (threshold) {
        if (!o.contains("coordinate") || !o["coordinate"].is_string()) {
          add(p / "coordinate", "the coordinate whose threshold is sought (\"options.min_angle\", \"params.angle\")");
        } else {
          ob.coordinate = o["coordinate"].get<std::string>();
        }
      } else if (o.contains("coordinate")) {
        add(p / "coordinate", "only a threshold metric has a coordinate");
      }
    }
    // A threshold's goal is its own: the largest value that terminates, the smallest that does not.
    if (const Threshold* t = threshold_of(ob.metric)) {
      const bool want = t->maximise;
      if (o.contains("goal") && o["goal"] != (want ? "maximise" : "minimise")) {
        add(p / "goal", std::string("the goal of ") + ob.metric + " is " + (want ? "maximise" : "minimise"));
      }
      ob.maximise = want;
    } else if (!o.contains("goal") || !(o["goal"] == "maximise" || o["goal"] == "minimise")) {
      add(p / "goal", "\"maximise\" or \"minimise\"");
    } else {
      ob.maximise = o["goal"] == "maximise";
    }
    if (o.contains("constant")) {
      const json& k = o["constant"];
      if (!k.is_object() || !k.contains("value") || !k["value"].is_number() ||
          (k.contains("what") && !k["what"].is_string())) {
        add(p / "constant", "{\"value\": NUMBER, \"what\": TEXT}: the thesis's constant the value is compared with");
      } else {
        known_fields(k, p / "constant", {"value", "what"});
        ob.constant = k["value"].get<double>();
        ob.constant_what = field_or(k, "what", "").get<std::string>();  // a string or absent (above)
      }
    }
  }

  void input(const json& doc, Config& c) {
    const ptr p("/input");
    if (!doc.contains("input") || !doc["input"].is_object()) {
      fail(p, "an object: {\"generator\": FAMILY, \"params\": {...}, \"seed\": N} or {\"file\": PATH, \"vertices\": {...}}");
    }
    const json& in = doc["input"];
    if (in.contains("generator") == in.contains("file")) {
      add(p, "exactly one of \"generator\" and \"file\"");
      return;
    }
    if (in.contains("generator")) {
      known_fields(in, p, {"generator", "params", "seed"});
      c.generator = string_at(in, "generator", p);
      if (std::find(known_.families.begin(), known_.families.end(), c.generator) == known_.families.end()) {
        add(p / "generator", "unknown generator family \"" + c.generator + "\" (known: " + join(known_.families) + ")");
      }
      if (in.contains("seed")) {
        if (!in["seed"].is_number_unsigned()) add(p / "seed", "a non-negative integer");
        else c.generator_seed = in["seed"].get<std::uint64_t>();
      }
      const json params = field_or(in, "params", json::object());
      if (!params.is_object()) fail(p / "params", "an object of generator parameters (drlab generate --list)");
      for (const auto& [k, v] : params.items()) {
        if (is_range(v)) {
          Coordinate co;
          co.kind = Coordinate::Kind::Param;
          co.name = k;
          if (range(v, p / "params" / k, co)) c.coordinates.push_back(co);
        } else if (v.is_number() || v.is_string() || v.is_boolean()) {
          c.params[k] = v;
        } else {
          add(p / "params" / k, "a fixed value (number, string, boolean) or bounds {\"low\", \"high\"[, \"step\"]}");
        }
      }
      return;
    }
    known_fields(in, p, {"file", "vertices"});
    if (!in["file"].is_string() || in["file"].get<std::string>().empty()) fail(p / "file", "a path (string)");
    c.file = in["file"].get<std::string>();
    const std::filesystem::path rel = c.file;
    c.file_path = (rel.is_absolute() ? rel : std::filesystem::path(path_).parent_path() / rel).string();
    try {
      c.seed_input = read_poly(c.file_path);
    } catch (const InputError& e) {
      fail(p / "file", "cannot read " + c.file_path + ": " + e.diagnostics().items().front().message);
    }
    if (!in.contains("vertices") || !in["vertices"].is_object() || in["vertices"].empty()) {
      add(p / "vertices", "an object {\"I\": {\"x\": {\"low\", \"high\"}, \"y\": ...}}: the free vertices (0-based) "
                          "of the seed input and their boxes");
      return;
    }
    // Coordinates in the vertices' numeric order, x before y.
    std::vector<std::pair<std::size_t, std::string>> order;
    for (const auto& [k, v] : in["vertices"].items()) {
      const ptr vp = p / "vertices" / k;
      const bool digits = !k.empty() && k.size() < 10 && std::all_of(k.begin(), k.end(), [](char ch) {
        return ch >= '0' && ch <= '9';
      });
      if (!digits || std::stoul(k) >= c.seed_input.points.size()) {
        add(vp, "a vertex index 0.." + std::to_string(c.seed_input.points.size() - 1) + " of " + c.file);
        continue;
      }
      if (!v.is_object() || v.empty()) {
        add(vp, "an object with \"x\" and/or \"y\" bounds {\"low\", \"high\"[, \"step\"]}");
        continue;
      }
      known_fields(v, vp, {"x", "y"});
      order.emplace_back(std::stoul(k), k);
    }
    std::sort(order.begin(), order.end());
    for (const auto& [i, key] : order) {
      const json& v = in["vertices"][key];
      for (const char* axis : {"x", "y"}) {
        if (!v.contains(axis)) continue;
        Coordinate co;
        co.kind = std::string(axis) == "x" ? Coordinate::Kind::VertexX : Coordinate::Kind::VertexY;
        co.vertex = i;
        if (!v[axis].is_object()) {
          add(p / "vertices" / key / axis, "bounds {\"low\", \"high\"[, \"step\"]}");
          continue;
        }
        if (range(v[axis], p / "vertices" / key / axis, co)) c.coordinates.push_back(co);
      }
    }
  }

  void engine_and_options(const json& doc, Config& c) {
    c.engine = string_at(doc, "engine", ptr(""));
    if (std::find(known_.engines.begin(), known_.engines.end(), c.engine) == known_.engines.end()) {
      add(ptr("/engine"), "unknown engine \"" + c.engine + "\" (known: " + join(known_.engines) + ")");
    }
    const json options = field_or(doc, "options", json::object());
    if (!options.is_object()) fail(ptr("/options"), "an object of mesh options (the suite's names: min_angle, ...)");
    for (const auto& [k, v] : options.items()) {
      const ptr op = ptr("/options") / k;
      if (is_range(v)) {
        Coordinate co;
        co.kind = Coordinate::Kind::Option;
        co.name = k;
        if (range(v, op, co)) c.coordinates.push_back(co);
      } else if (v.is_number() || v.is_string() || v.is_boolean()) {
        c.options[k] = v;
      } else {
        add(op, "a fixed value or bounds {\"low\", \"high\"[, \"step\"]}");
      }
    }
  }

  void checks(const json& doc, Config& c) {
    const ptr p("/checks");
    const json ck = field_or(doc, "checks", json::object());
    if (!ck.is_object()) fail(p, "an object: {\"events\", \"time_limit_s\", \"verify_args\"}");
    known_fields(ck, p, {"events", "time_limit_s", "verify_args", "theorems"});
    // The objective's check is always verified; a per-event check needs the run's log.
    json theorems = field_or(ck, "theorems", json::array());
    if (!theorems.is_array() || !std::all_of(theorems.begin(), theorems.end(), [](const json& t) { return t.is_string(); })) {
      add(p / "theorems", "an array of further check names (drlab verify --theorems)");
      theorems = json::array();
    }
    const bool event_check = std::find(known_.event_checks.begin(), known_.event_checks.end(), c.objective.check) !=
                             known_.event_checks.end();
    const bool mesh_check = std::find(known_.mesh_checks.begin(), known_.mesh_checks.end(), c.objective.check) !=
                            known_.mesh_checks.end();
    if (!c.objective.check.empty() && !event_check && !mesh_check &&
        std::find(theorems.begin(), theorems.end(), json(c.objective.check)) == theorems.end()) {
      theorems.insert(theorems.begin(), c.objective.check);
    }
    c.checks = {{"verify", !c.objective.check.empty() || ck.contains("theorems")},
                {"theorems", theorems},
                {"events", field_or(ck, "events", event_check)},  // as written: its type is checked below
                {"time_limit_s", field_or(ck, "time_limit_s", 600.0)},
                {"verify_args", field_or(ck, "verify_args", json::array())}};
    if (!c.checks["events"].is_boolean()) add(p / "events", "a boolean");
    if (event_check && c.checks["events"] == false) {
      add(p / "events", "the objective's check " + c.objective.check + " is a per-event check: it needs the run's log");
    }
    if (!c.checks["time_limit_s"].is_number() || !(c.checks["time_limit_s"].get<double>() > 0)) {
      add(p / "time_limit_s", "a positive number of seconds");
    }
    if (!c.checks["verify_args"].is_array() ||
        !std::all_of(c.checks["verify_args"].begin(), c.checks["verify_args"].end(), [](const json& t) { return t.is_string(); })) {
      add(p / "verify_args", "an array of strings (extra drlab verify arguments)");
    }
  }

  void phase(const json& o, const char* key, bool global, Phase& ph) {
    const ptr p = ptr("/optimiser") / key;
    if (!o.contains(key)) return;
    const json& v = o[key];
    const char* count = global ? "runs" : "restarts";
    if (!v.is_object()) {
      add(p, std::string("{\"method\", \"") + count + "\", \"max_evaluations\"[, \"x_tolerance\"]}");
      return;
    }
    known_fields(v, p, {"method", count, "max_evaluations", "x_tolerance", "f_tolerance"});
    const json method = field_or(v, "method", "");
    ph.method = method.is_string() ? method.get<std::string>() : "";
    const auto row = std::find_if(optimizers().begin(), optimizers().end(),
                                  [&](const OptimizerRow& r) { return r.name == ph.method; });
    if (row == optimizers().end() || row->global != global) {
      std::vector<std::string> names;
      for (const OptimizerRow& r : optimizers()) {
        if (r.global == global) names.emplace_back(r.name);
      }
      add(p / "method", std::string("a ") + (global ? "global" : "local") + " method (" + join(names) + ")");
    }
    const auto positive_int = [&](const char* f, std::size_t max, std::size_t& to) {
      if (!v.contains(f)) return;
      if (!v[f].is_number_unsigned() || v[f].get<std::uint64_t>() == 0 || v[f].get<std::uint64_t>() > max) {
        add(p / f, "an integer from 1 to " + std::to_string(max));
        return;
      }
      to = v[f].get<std::size_t>();
    };
    positive_int(count, 64, ph.runs);
    ph.budget.max_evaluations = 0;
    positive_int("max_evaluations", 100000, ph.budget.max_evaluations);
    if (ph.budget.max_evaluations == 0 && !v.contains("max_evaluations")) add(p / "max_evaluations", "required: a run's budget");
    for (const char* f : {"x_tolerance", "f_tolerance"}) {
      if (!v.contains(f)) continue;
      if (!v[f].is_number() || v[f].get<double>() < 0) {
        add(p / f, "a non-negative number");
        continue;
      }
      (std::string(f) == "x_tolerance" ? ph.budget.x_tolerance : ph.budget.f_tolerance) = v[f].get<double>();
    }
  }

  void optimiser(const json& doc, Config& c) {
    const ptr p("/optimiser");
    if (!doc.contains("optimiser") || !doc["optimiser"].is_object()) {
      fail(p, "an object: {\"seed\": N, \"global\": {...}, \"local\": {...}}");
    }
    const json& o = doc["optimiser"];
    known_fields(o, p, {"seed", "global", "local"});
    if (o.contains("seed")) {
      if (!o["seed"].is_number_unsigned()) add(p / "seed", "a non-negative integer");
      else c.plan.seed = o["seed"].get<std::uint64_t>();
    }
    if (!o.contains("global") && !o.contains("local")) add(p, "a \"global\" phase, a \"local\" one, or both");
    phase(o, "global", true, c.plan.global);
    phase(o, "local", false, c.plan.local);
  }

  std::string path_;
  std::string text_;
  const Known& known_;
  JsonLineLocator where_;
  Diagnostics diag_;
};

}  // namespace

Config load_config(const std::string& path, const Known& known) {
  return parse_config(read_bounded_text(path, "search configuration", kMaxInputBytes), path, known);
}

Config parse_config(const std::string& text, const std::string& path, const Known& known) {
  return Parser(path, text, known).run();
}

}  // namespace drlab::search
