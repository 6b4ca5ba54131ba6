// drlab.suite-config/1: parsing, validation (every problem with file, line and JSON pointer)
// and the deterministic expansion into cases. docs/suite.md describes the format.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "engine/core/diagnostics.h"
#include "engine/core/io.h"
#include "engine/core/json_input.h"
#include "experiments/suite/suite.h"
#include "experiments/suite/suite_internal.h"

namespace drlab::suite {

using json = nlohmann::json;

std::string fnv1a_hex(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

// Every option a case may give `drlab mesh`, with its JSON type. The grid's values are checked
// for type here and for range by `drlab mesh` itself (a value it refuses makes that case's
// outcome `usage-error`, with mesh's message in the case's mesh.stderr).
enum class Kind { Number, Integer, String, Bool };
const std::map<std::string, Kind>& mesh_options() {
  static const std::map<std::string, Kind> m = {
      {"min_angle", Kind::Number},   {"max_area", Kind::Number},        {"max_edge", Kind::Number},
      {"h", Kind::Number},           {"box", Kind::Number},             {"time_limit", Kind::Number},
      {"order", Kind::String},       {"augment", Kind::String},         {"disc", Kind::String},
      {"domain", Kind::String},      {"miller_split", Kind::String},    {"split_one", Kind::Bool},
      {"max_steiner", Kind::Integer}, {"max_events_bytes", Kind::Integer}, {"peer_memory", Kind::Integer},
      // The explicit exact options (docs/exact-inputs.md): shells at U 2^k, augmenting pieces U 2^k.
      {"shell_unit", Kind::Number},  {"augment_unit", Kind::Number}};
  return m;
}

bool has_kind(const json& v, Kind k) {
  switch (k) {
    case Kind::Number: return v.is_number();
    case Kind::Integer: return v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
    case Kind::String: return v.is_string();
    case Kind::Bool: return v.is_boolean();
  }
  return false;
}

class Parser {
 public:
  Parser(std::string path, std::string text, const Known& known, bool quick)
      : path_(std::move(path)), text_(std::move(text)), known_(known), quick_(quick), where_(text_) {}

  Config run() {
    // Bounded (engine/core/json_input.h): nesting beyond kMaxJsonDepth and numbers outside
    // double range are refused with their line before nlohmann parses (issue 26: a
    // 100,000-deep array ended the runner by SIGSEGV, "time_limit": 1e400 by exit 3).
    const json doc = parse_json_bounded(text_, path_);
    Config c;
    c.path = path_;
    c.quick = quick_;
    if (!doc.is_object()) fail(json::json_pointer(""), "a suite configuration is a JSON object");
    if (field_or(doc, "schema", nullptr) != kConfigSchema) {
      fail(json::json_pointer(doc.contains("schema") ? "/schema" : ""),
           std::string("the schema must be \"") + kConfigSchema + "\"");
    }
    known_fields(doc, json::json_pointer(""), {"schema", "name", "description", "studies"});
    c.name = string_at(doc, "name", json::json_pointer(""));
    const json description = field_or(doc, "description", "");
    if (!description.is_string()) add(json::json_pointer("/description"), "a string");
    c.description = description.is_string() ? description.get<std::string>() : "";
    const json::json_pointer sp("/studies");
    if (!doc.contains("studies") || !doc["studies"].is_array() || doc["studies"].empty()) {
      fail(sp, "\"studies\" must be a non-empty array");
    }
    std::set<std::string> names;
    for (std::size_t s = 0; s < doc["studies"].size(); ++s) {
      study(doc["studies"][s], sp / s, c, names);
    }
    if (!diag_.empty()) throw InputError(diag_);
    c.hash = fnv1a_hex(doc.dump());
    std::set<std::string> ids;
    for (const Case& k : c.cases) {
      if (!ids.insert(k.id).second) {
        Diagnostics d;
        d.add(path_, 0, "study \"" + k.study + "\" lists the same case twice (id " + k.id + "): " + k.input.dump());
        throw InputError(d);
      }
    }
    return c;
  }

 private:
  [[noreturn]] void fail(const json::json_pointer& p, const std::string& msg) {
    add(p, msg);
    throw InputError(diag_);
  }
  void add(const json::json_pointer& p, const std::string& msg) {
    diag_.add(path_, where_.line_of(p), (p.empty() ? std::string("/") : p.to_string()) + ": " + msg);
  }
  void known_fields(const json& obj, const json::json_pointer& p, std::initializer_list<const char*> fields) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      const std::string key = it.key();
      if (std::none_of(fields.begin(), fields.end(), [&](const char* f) { return key == f; })) {
        std::string list;
        for (const char* f : fields) list += (list.empty() ? "" : ", ") + std::string(f);
        add(p / key, "unknown field (known: " + list + ")");
      }
    }
  }
  // obj[key], a non-empty string; `p` is obj's own pointer (for the message).
  std::string string_at(const json& obj, const char* key, const json::json_pointer& p) {
    if (!obj.contains(key) || !obj[key].is_string() || obj[key].get<std::string>().empty()) {
      fail(p / key, "a non-empty string is required");
    }
    return obj[key].get<std::string>();
  }
  // Saturating products of case counts (a count above kMaxCases is only ever reported).
  static std::uint64_t times(std::uint64_t a, std::uint64_t b) {
    constexpr std::uint64_t kCap = std::uint64_t{1} << 62;
    if (a == 0 || b == 0) return 0;
    return a > kCap / b ? kCap : a * b;
  }
  static std::string count_text(std::uint64_t n) {
    return n >= (std::uint64_t{1} << 62) ? "more than 2^62" : std::to_string(n);
  }
  // The number of points of grid(obj), without making them.
  static std::uint64_t grid_size(const json& obj) {
    std::uint64_t n = 1;
    if (!obj.is_object()) return n;
    for (const auto& [k, v] : obj.items()) n = times(n, v.is_array() ? v.size() : 1);
    return n;
  }
  static std::vector<json> axis(const json& v) {
    if (v.is_array()) return std::vector<json>(v.begin(), v.end());
    return {v};
  }
  // The Cartesian product of the object's axes, keys in their (sorted) order, the last
  // varying fastest.
  static std::vector<json> grid(const json& obj) {
    std::vector<json> out{json::object()};
    for (const auto& [k, v] : obj.items()) {
      std::vector<json> next;
      for (const json& partial : out) {
        for (const json& x : axis(v)) {
          json j = partial;
          j[k] = x;
          next.push_back(j);
        }
      }
      out = std::move(next);
    }
    return out;
  }

  void study(const json& given, const json::json_pointer& p, Config& c, std::set<std::string>& names) {
    // "requires": the --define names the study's inputs need (data outside the repository);
    // without them the study is skipped, and the summary says so, rather than the suite failing.
    if (given.is_object() && given.contains("requires")) {
      const json& r = given["requires"];
      if (!r.is_array() || !std::all_of(r.begin(), r.end(), [](const json& x) { return x.is_string(); })) {
        add(p / "requires", "an array of --define names");
        return;
      }
      std::vector<std::string> missing;
      for (const json& x : r) {
        if (known_.defines.count(x.get<std::string>()) == 0) missing.push_back(x.get<std::string>());
      }
      if (!missing.empty()) {
        const json name = field_or(given, "name", "");
        c.skipped.push_back({{"study", name.is_string() ? name : json("")},
                             {"missing_defines", missing},
                             {"why", "drlab suite --define " + missing.front() + "=VALUE was not given"}});
        return;
      }
    }
    // A study's "quick" sizes are checked on every load, not only under --quick: a broken
    // quick block is found before the day someone needs the short run.
    study(given, p, c, names, quick_);
    if (!quick_ && given.is_object() && given.contains("quick") && given["quick"].is_object()) {
      // The study once more with its quick fields, into a scratch configuration; of its
      // problems only those inside "quick" are new (the others were just reported).
      Diagnostics kept;
      std::swap(kept, diag_);
      Config scratch;
      std::set<std::string> scratch_names;
      try {
        study(given, p, scratch, scratch_names, true);
      } catch (const InputError&) {
      }
      std::swap(kept, diag_);
      const std::string quick_at = (p / "quick").to_string() + "/";
      for (const Diagnostic& d : kept.items()) {
        if (d.message.find(quick_at) != std::string::npos) diag_.add(d.file, d.line, d.message);
      }
    }
  }

  void study(const json& given, const json::json_pointer& p, Config& c, std::set<std::string>& names, bool quick) {
    if (!given.is_object()) fail(p, "a study is an object");
    known_fields(given, p,
                 {"name", "description", "requires", "inputs", "engines", "options", "checks", "bisect", "quick"});
    json st = given;
    if (given.contains("quick")) {
      if (!given["quick"].is_object()) {
        fail(p / "quick", "an object replacing some of inputs, engines, options, checks, bisect");
      }
      known_fields(given["quick"], p / "quick", {"inputs", "engines", "options", "checks", "bisect"});
      if (quick) {
        for (const auto& [k, v] : given["quick"].items()) st[k] = v;
      }
    }
    // Where a field's problems are reported: in "quick" when it replaced the field.
    const auto at = [&](const char* field) {
      return quick && given.contains("quick") && given["quick"].contains(field) ? p / "quick" / field : p / field;
    };
    const std::string name = string_at(st, "name", p);
    if (!names.insert(name).second) add(p / "name", "two studies are named \"" + name + "\"");
    // Inputs.
    std::vector<json> inputs;
    if (!st.contains("inputs") || !st["inputs"].is_array() || st["inputs"].empty()) {
      fail(at("inputs"), "\"inputs\" must be a non-empty array");
    }
    for (std::size_t i = 0; i < st["inputs"].size(); ++i) input(st["inputs"][i], at("inputs") / i, inputs);
    // Engines.
    std::vector<std::string> engines;
    if (!st.contains("engines") || !st["engines"].is_array() || st["engines"].empty()) {
      fail(at("engines"), "\"engines\" must be a non-empty array of engine names");
    }
    for (std::size_t e = 0; e < st["engines"].size(); ++e) {
      const json& v = st["engines"][e];
      if (!v.is_string() || std::find(known_.engines.begin(), known_.engines.end(), v.get<std::string>()) ==
                                known_.engines.end()) {
        add(at("engines") / e, "unknown engine " + v.dump() + " (known: " + join(known_.engines) + ")");
        continue;
      }
      engines.push_back(v.get<std::string>());
    }
    // Options.
    json options = field_or(st, "options", json::object());
    if (!options.is_object()) fail(at("options"), "\"options\" is an object of mesh options");
    for (const auto& [k, v] : options.items()) {
      const auto it = mesh_options().find(k);
      if (it == mesh_options().end()) {
        std::string list;
        for (const auto& [name, kind] : mesh_options()) list += (list.empty() ? "" : ", ") + name;
        add(at("options") / k, "unknown mesh option (known: " + list + ")");
        continue;
      }
      const std::vector<json> values = axis(v);
      if (values.empty()) add(at("options") / k, "an empty list of values");
      for (std::size_t x = 0; x < values.size(); ++x) {
        if (!has_kind(values[x], it->second)) {
          add(v.is_array() ? at("options") / k / x : at("options") / k,
              "wrong type " + values[x].dump() + " (a " +
                  (it->second == Kind::Number ? "number" : it->second == Kind::Integer ? "non-negative integer"
                                                      : it->second == Kind::String ? "string" : "boolean") + ")");
        }
      }
    }
    // Checks.
    json checks = field_or(st, "checks", json::object());
    if (!checks.is_object()) fail(at("checks"), "\"checks\" is an object");
    known_fields(checks, at("checks"), {"verify", "theorems", "events", "time_limit_s", "verify_args"});
    // Each field as written (field_or), its type checked below with its line.
    json ck{{"verify", field_or(checks, "verify", true)},
            {"theorems", field_or(checks, "theorems", json::array({"output"}))},
            {"events", field_or(checks, "events", false)},
            {"time_limit_s", field_or(checks, "time_limit_s", 600.0)},
            {"verify_args", field_or(checks, "verify_args", json::array())}};
    if (!ck["verify"].is_boolean()) add(at("checks") / "verify", "a boolean");
    if (!ck["events"].is_boolean()) add(at("checks") / "events", "a boolean");
    if (!ck["time_limit_s"].is_number() || !(ck["time_limit_s"].get<double>() > 0)) {
      add(at("checks") / "time_limit_s", "a positive number of seconds");
    }
    if (!ck["theorems"].is_array() || !std::all_of(ck["theorems"].begin(), ck["theorems"].end(),
                                                   [](const json& t) { return t.is_string(); })) {
      add(at("checks") / "theorems", "an array of theorem-check names (drlab verify --theorems)");
    }
    if (!ck["verify_args"].is_array() || !std::all_of(ck["verify_args"].begin(), ck["verify_args"].end(),
                                                      [](const json& t) { return t.is_string(); })) {
      add(at("checks") / "verify_args", "an array of strings (extra drlab verify arguments)");
    }
    // Bisection (docs/suite.md): instead of one case per grid point, a search on one numeric
    // option per grid point.
    Bisection bis;
    const bool bisect = st.contains("bisect");
    if (bisect) {
      const json& b = st["bisect"];
      const json::json_pointer bp = at("bisect");
      if (!b.is_object()) fail(bp, "\"bisect\" is an object {option, low, high, tolerance[, max_probes]}");
      known_fields(b, bp, {"option", "low", "high", "tolerance", "max_probes"});
      const json option = field_or(b, "option", "");
      bis.option = option.is_string() ? option.get<std::string>() : "";
      const auto it = mesh_options().find(bis.option);
      if (it == mesh_options().end() || it->second != Kind::Number) {
        add(bp / "option", "a numeric mesh option (min_angle, max_area, max_edge, h, box, time_limit)");
      }
      if (options.contains(bis.option)) add(at("options") / bis.option, "the option \"bisect\" searches is not also a grid axis");
      bool numbers = true;
      for (const char* f : {"low", "high", "tolerance"}) {
        if (!b.contains(f) || !b[f].is_number()) {
          add(bp / f, "a number");
          numbers = false;
        }
      }
      if (!numbers) return;
      bis.low = b["low"].get<double>();
      bis.high = b["high"].get<double>();
      bis.tolerance = b["tolerance"].get<double>();
      if (!(bis.low < bis.high)) add(bp / "high", "high must exceed low");
      if (!(bis.tolerance > 0)) add(bp / "tolerance", "a positive width");
      const json probes = field_or(b, "max_probes", bis.max_probes);
      if (!probes.is_number_integer() || probes < 2 || probes > kMaxProbes) {
        add(bp / "max_probes", "an integer between 2 and " + std::to_string(kMaxProbes));
      } else {
        bis.max_probes = probes.get<std::size_t>();
      }
    }
    if (!diag_.empty()) return;
    // The study's cases counted before any is made (a 4.7e10-point grid grew memory until
    // bad_alloc): inputs x engines x option grid, on top of the studies before it.
    const std::uint64_t here = times(times(inputs.size(), engines.size()), grid_size(options));
    const std::uint64_t before = c.cases.size() + c.bisections.size();
    if (here > kMaxCases - before) {
      fail(p, "the study expands to " + count_text(here) + " cases (inputs x engines x option grid)" +
                  (before > 0 ? " after " + std::to_string(before) + " of the studies before it" : std::string()) +
                  ", more than the limit of " + std::to_string(kMaxCases) + " cases of a suite");
    }
    for (const json& in : inputs) {
      for (const std::string& e : engines) {
        for (const json& opt : grid(options)) {
          if (bisect) {
            Bisection b = bis;
            b.index = c.bisections.size();
            b.study = name;
            b.input = in;
            b.engine = e;
            b.options = opt;
            b.checks = ck;
            c.bisections.push_back(std::move(b));
          } else {
            c.cases.push_back(make_case(name, in, e, opt, ck, c.cases.size()));
          }
        }
      }
    }
  }

  void input(const json& in, const json::json_pointer& p, std::vector<json>& out) {
    if (!in.is_object()) fail(p, "an input is an object with \"generator\" or \"file\"");
    if (in.contains("file")) {
      known_fields(in, p, {"file"});
      const std::vector<json> files = axis(in["file"]);
      for (std::size_t f = 0; f < files.size(); ++f) {
        const json::json_pointer fp = in["file"].is_array() ? p / "file" / f : p / "file";
        if (!files[f].is_string()) {
          add(fp, "a path (string)");
          continue;
        }
        // ${NAME} is replaced by drlab suite --define NAME=VALUE: data that lives outside the
        // repository (../shared/data) is named on the command line, not written into the file.
        const std::string given = files[f].get<std::string>();
        std::string expanded;
        bool defined = true;
        for (std::size_t k = 0; k < given.size();) {
          const std::size_t open = given.find("${", k);
          if (open == std::string::npos) {
            expanded += given.substr(k);
            break;
          }
          const std::size_t close = given.find('}', open);
          if (close == std::string::npos) {
            add(fp, "an unterminated ${ in " + given);
            defined = false;
            break;
          }
          const std::string var = given.substr(open + 2, close - open - 2);
          const auto it = known_.defines.find(var);
          if (it == known_.defines.end()) {
            add(fp, "${" + var + "} is not defined (drlab suite --define " + var + "=VALUE)");
            defined = false;
            break;
          }
          expanded += given.substr(k, open - k) + it->second;
          k = close + 1;
        }
        if (!defined) continue;
        const std::filesystem::path rel = expanded;
        const std::filesystem::path full =
            rel.is_absolute() ? rel : std::filesystem::path(path_).parent_path() / rel;
        // Read as every input is (issue 26: {"file": "/dev/zero"} was hashed without end): a
        // FIFO refused, at most 1 GiB, no line over 1 MiB.
        std::string bytes;
        try {
          bytes = read_bounded_text(full.string(), "input file", kMaxInputBytes);
        } catch (const InputError& e) {
          add(fp, "cannot read " + full.string() + ": " + e.diagnostics().items().front().message);
          continue;
        }
        // The file's bytes decide the case's id, not where --define put it ("path", which the id
        // leaves out): the same data elsewhere resumes the same cases.
        json rec{{"file", given}, {"bytes_hash", fnv1a_hex(bytes)}};
        if (expanded != given) rec["path"] = rel.string();
        out.push_back(std::move(rec));
      }
      return;
    }
    known_fields(in, p, {"generator", "params", "seeds"});
    const std::string family = string_at(in, "generator", p);
    if (std::find(known_.families.begin(), known_.families.end(), family) == known_.families.end()) {
      add(p / "generator", "unknown generator family \"" + family + "\" (known: " + join(known_.families) + ")");
      return;
    }
    const json params = field_or(in, "params", json::object());
    if (!params.is_object()) fail(p / "params", "an object of generator parameters (drlab generate --list)");
    for (const auto& [k, v] : params.items()) {
      for (const json& x : axis(v)) {
        if (!(x.is_number() || x.is_string() || x.is_boolean())) {
          add(p / "params" / k, "a number, string or boolean, or a list of them (a list-valued parameter is one "
                                "comma-separated string: \"1,0.7\")");
        }
      }
    }
    std::vector<std::uint64_t> seeds{0};
    if (in.contains("seeds")) {
      const json& s = in["seeds"];
      seeds.clear();
      if (s.is_object() && s.contains("from") && s.contains("count") && s["from"].is_number_unsigned() &&
          s["count"].is_number_unsigned()) {
        // Counted before anything is expanded (issue 26: 10^12 seeds grew memory until bad_alloc).
        const std::uint64_t n = times(s["count"].get<std::uint64_t>(), grid_size(params));
        if (n > kMaxCases) {
          add(p / "seeds", "this input expands to " + count_text(n) + " inputs (seeds x parameter grid), more than "
                           "the limit of " + std::to_string(kMaxCases) + " cases of a suite");
          return;
        }
        for (std::uint64_t k = 0; k < s["count"].get<std::uint64_t>(); ++k) seeds.push_back(s["from"].get<std::uint64_t>() + k);
      } else if (s.is_array() && std::all_of(s.begin(), s.end(), [](const json& x) { return x.is_number_unsigned(); })) {
        for (const json& x : s) seeds.push_back(x.get<std::uint64_t>());
      } else {
        add(p / "seeds", "a list of non-negative integers or {\"from\": N, \"count\": M}");
      }
    }
    if (const std::uint64_t n = times(seeds.size(), grid_size(params)); n > kMaxCases) {
      add(p / "params", "this input expands to " + count_text(n) + " inputs (seeds x parameter grid), more than "
                        "the limit of " + std::to_string(kMaxCases) + " cases of a suite");
      return;
    }
    for (const json& point : grid(params)) {
      for (const std::uint64_t seed : seeds) out.push_back({{"generator", family}, {"params", point}, {"seed", seed}});
    }
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  std::string path_;
  std::string text_;
  const Known& known_;
  bool quick_ = false;
  JsonLineLocator where_;
  Diagnostics diag_;
};

}  // namespace

Case make_case(const std::string& study, const json& input, const std::string& engine, const json& options,
               const json& checks, std::size_t index) {
  Case k;
  k.index = index;
  k.study = study;
  k.input = input;
  k.engine = engine;
  k.options = options;
  k.checks = checks;
  json where = k.input;
  where.erase("path");  // a --define'd location (the bytes_hash names the data)
  k.id = fnv1a_hex(
      json{{"study", k.study}, {"input", where}, {"engine", k.engine}, {"options", k.options}, {"checks", k.checks}}
          .dump());
  return k;
}

Config load_config(const std::string& path, const Known& known, bool quick) {
  return parse_config(read_bounded_text(path, "suite configuration", kMaxInputBytes), path, known, quick);
}

Config parse_config(const std::string& text, const std::string& path, const Known& known, bool quick) {
  return Parser(path, text, known, quick).run();
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  };
  if (slash == std::string::npos || !digits(text.substr(0, slash)) || !digits(text.substr(slash + 1))) {
    throw std::invalid_argument("--shard: '" + text + "' is not I/N");
  }
  Shard s{std::stoul(text.substr(0, slash)), std::stoul(text.substr(slash + 1))};
  if (s.count == 0 || s.index >= s.count) throw std::invalid_argument("--shard: need 0 <= I < N, got " + text);
  return s;
}

}  // namespace drlab::suite
