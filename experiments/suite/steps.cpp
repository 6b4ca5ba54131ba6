// The command lines of a case's steps, and the metrics read back from what they wrote.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/core/io.h"
#include "engine/core/json_input.h"
#include "experiments/suite/suite_internal.h"

namespace drlab::suite {

using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A number as drlab's options read it back exactly (shortest round-trip form).
std::string number_text(const json& v) {
  if (v.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
    // Prefer the shortest form that reads back to the same double.
    for (int prec = 1; prec <= 17; ++prec) {
      char s[32];
      std::snprintf(s, sizeof s, "%.*g", prec, v.get<double>());
      if (std::strtod(s, nullptr) == v.get<double>()) return s;
    }
    return buf;
  }
  return v.dump();
}

std::string flag_of(const std::string& key) {
  if (key == "split_one") return "--split-one";
  std::string f = "--" + key;
  for (char& ch : f) ch = ch == '_' ? '-' : ch;
  return f;
}


}  // namespace

json read_json_or_null(const fs::path& p) {
  // Bounded as every input (engine/core/json_input.h): what a step or an earlier run left may be
  // anything (issue 26: a case.json with 1e400 in it was exit 3 on resume).
  std::error_code ec;
  if (!fs::exists(p, ec)) return nullptr;
  try {
    const std::optional<json> j = try_parse_json_bounded(read_bounded_text(p.string(), "JSON file", kMaxInputBytes));
    return j ? *j : json(nullptr);
  } catch (const InputError&) {
    return nullptr;
  }
}

std::vector<std::string> generate_args(const Case& c, const std::string& out_poly) {
  std::vector<std::string> a{"generate", c.input.at("generator").get<std::string>()};
  for (const auto& [k, v] : c.input.at("params").items()) {
    a.push_back("--set");
    a.push_back(k + "=" + (v.is_string() ? v.get<std::string>() : v.is_boolean() ? v.dump() : number_text(v)));
  }
  a.push_back("--seed");
  a.push_back(std::to_string(c.input.at("seed").get<std::uint64_t>()));
  a.push_back("--out");
  a.push_back(out_poly);
  return a;
}

std::vector<std::string> mesh_args(const Case& c, const std::string& input, const std::string& out_dir) {
  std::vector<std::string> a{"mesh", input, "--engine", c.engine, "--quiet", "--out", out_dir};
  for (const auto& [k, v] : c.options.items()) {
    if (v.is_boolean()) {
      if (v.get<bool>()) a.push_back(flag_of(k));
      continue;
    }
    a.push_back(flag_of(k));
    a.push_back(v.is_string() ? v.get<std::string>() : number_text(v));
  }
  if (c.checks.at("events").get<bool>()) a.push_back("--events");
  return a;
}

std::vector<std::string> verify_args(const Case& c, const std::string& mesh_dir, const json& run,
                                     const std::string& out_json) {
  const fs::path dir(mesh_dir);
  std::vector<std::string> a{"verify", (dir / "domain.poly").string(), (dir / "mesh").string(), "--out", out_json,
                             "--threads", "1"};
  // The engine that made the mesh: the hypotheses of the checks about one algorithm's output.
  if (run.contains("engine") && run["engine"].is_string()) {
    a.push_back("--engine");
    a.push_back(run["engine"].get<std::string>());
  }
  const json& g = run.at("guarantee");
  if (g.value("verify_mode", "conforming") == "constrained") {
    a.push_back("--constrained");
  } else {
    a.push_back("--disc");
    a.push_back(run.at("parameters").value("disc", "open"));
  }
  // The angle bounds the engine's theorem gives under the input's theta*, with no slack. Numbers
  // of degrees (kappa, Chew's 30 and 120) go to the angles check, which compares with them
  // exactly; the adaptive engines' bounds are closed forms (alpha = min{kappa-hat, arctan(sin
  // theta* / (2 - cos theta*))}, 180 - 2 arcsin((sqrt 3 - 1)/2)) whose double is a rounding, so
  // the theorem checks that decide those closed forms exactly run instead (corollary-5.5.4,
  // corollary-5.6.1-angles: the run's kappa-hat and engine come from run.json beside the mesh).
  const bool closed_form = g.value("theorem", "") == "adaptive";
  if (!closed_form && g.contains("min_angle_deg") && g["min_angle_deg"].is_number()) {
    a.push_back("--min-angle");
    a.push_back(number_text(g["min_angle_deg"]));
  }
  if (!closed_form && g.contains("max_angle_deg") && g["max_angle_deg"].is_number()) {
    a.push_back("--max-angle");
    a.push_back(number_text(g["max_angle_deg"]));
  }
  std::string theorems;
  for (const json& t : c.checks.at("theorems")) {
    if (!theorems.empty()) theorems += ',';
    theorems += t.get<std::string>();
  }
  if (closed_form && (g["min_angle_deg"].is_number() || g["max_angle_deg"].is_number())) {
    for (const char* name : {"corollary-5.5.4", "corollary-5.6.1-angles"}) {
      const bool listed = std::any_of(c.checks.at("theorems").begin(), c.checks.at("theorems").end(),
                                      [&](const json& t) { return t == name || t == "output" || t == "all"; });
      if (listed) continue;
      if (!theorems.empty()) theorems += ',';
      theorems += name;
    }
  }
  const fs::path events = dir / "events.jsonl";
  if (c.checks.at("events").get<bool>() && fs::exists(events)) {
    if (!theorems.empty()) theorems += ',';
    theorems += "events";
    a.push_back("--events");
    a.push_back(events.string());
  }
  if (!theorems.empty()) {
    a.push_back("--theorems");
    a.push_back(theorems);
  }
  const json& par = run.at("parameters");
  const std::string engine = run.value("engine", "");
  if (g.value("theorem", "") == "adaptive" && par.contains("min_angle_deg")) {
    a.push_back("--kappa-hat");
    a.push_back(number_text(par["min_angle_deg"]));
  }
  if (engine == "ruppert" && par.value("augment", "none") == "none" && par.contains("min_angle_deg")) {
    a.push_back("--kappa");
    a.push_back(number_text(par["min_angle_deg"]));
  }
  const json& files = run.at("files");
  if (files.contains("augmented") && files["augmented"].is_string()) {
    a.push_back("--augmented");
    a.push_back((dir / files["augmented"].get<std::string>()).string());
    a.push_back("--augmenter");
    a.push_back(par.value("augment", "none"));
  }
  for (const json& x : c.checks.at("verify_args")) a.push_back(x.get<std::string>());
  return a;
}

json case_metrics(const std::string& mesh_dir, const std::string& verify_json) {
  json m = json::object();
  const json run = read_json_or_null(fs::path(mesh_dir) / "run.json");
  if (run.is_object()) {
    const json& er = run.value("engine_report", json::object());
    m["counts"] = run.value("counts", json(nullptr));
    m["counts_by_kind"] = er.value("counts_by_kind", json(nullptr));
    m["angles_deg"] = er.value("angles_deg", json(nullptr));
    m["timings_s"] = run.value("timings_s", json(nullptr));
    m["peak_rss_bytes"] = run.value("peak_rss_bytes", json(nullptr));
    m["guarantee"] = run.value("guarantee", json(nullptr));
    m["steiner_points"] = er.value("steiner_points", json(nullptr));
    m["augment"] = er.value("augment", json(nullptr));
    // The shrinking-subsegment record (Figures 5-8: the shortest subsegment against step and
    // the cycle's shrink ratio), a few kilobytes at most.
    m["diagnostics"] = er.value("diagnostics", json(nullptr));
  }
  // Triangle minimum angles in one-degree bins [k, k + 1), k = 0..59, from the mesh files
  // (doubles: a description of the output, not a certificate; verify.json certifies) -- of a
  // finished mesh only. A run that stopped (budget-exhausted, precision-floor) wrote the state
  // at the stop, whose angles describe no output; reading its mesh files (megabytes at a
  // 20,000-point budget, about 15 ms) would be most of the runner's cost on such a case, and
  // run.json's angles_deg already gives that state's extremes.
  const fs::path node = fs::path(mesh_dir) / "mesh.node";
  const std::string status = run.is_object() ? run.value("status", "") : "";
  if (!status.empty() && status != "ok") {
    m["min_angle_histogram"] = {{"not_computed", "the run ended " + status + ", not ok: its mesh is the state at the stop"}};
  } else if (fs::exists(node) && fs::exists(fs::path(mesh_dir) / "mesh.ele")) {
    std::vector<std::uint64_t> bins(60, 0);
    double lo = 180, hi = 0;
    try {
      const TriMesh mesh = read_mesh((fs::path(mesh_dir) / "mesh").string());
      for (const TriMesh::Triangle& t : mesh.triangles) {
        const Point2& a = mesh.points[t.v[0]];
        const Point2& b = mesh.points[t.v[1]];
        const Point2& c = mesh.points[t.v[2]];
        const double la = std::hypot(b.x - c.x, b.y - c.y), lb = std::hypot(a.x - c.x, a.y - c.y),
                     lc = std::hypot(a.x - b.x, a.y - b.y);
        // The smallest angle is opposite the shortest side; atan2 of cross and dot is stable.
        const auto angle_at = [](const Point2& o, const Point2& p, const Point2& q) {
          const double ux = p.x - o.x, uy = p.y - o.y, vx = q.x - o.x, vy = q.y - o.y;
          return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180 / M_PI;
        };
        double mn = la <= lb && la <= lc ? angle_at(a, b, c) : lb <= lc ? angle_at(b, a, c) : angle_at(c, a, b);
        const double mx = std::max({angle_at(a, b, c), angle_at(b, a, c), angle_at(c, a, b)});
        const int k = std::clamp(static_cast<int>(std::floor(mn)), 0, 59);
        ++bins[static_cast<std::size_t>(k)];
        lo = std::min(lo, mn);
        hi = std::max(hi, mx);
      }
      m["min_angle_histogram"] = {{"bin_width_deg", 1}, {"first_bin_deg", 0}, {"counts", bins}};
      // The extremes over the written triangles, for every engine (the refinement engines'
      // run.json has them as angles_deg too; cdt and cgal's do not).
      m["mesh_angles_deg"] = mesh.triangles.empty() ? json(nullptr) : json{{"min", lo}, {"max", hi}};
    } catch (const std::exception& e) {
      m["min_angle_histogram"] = {{"error", e.what()}};
    }
  }
  const json v = verify_json.empty() ? json(nullptr) : read_json_or_null(verify_json);
  if (v.is_object()) {
    m["verify_passed"] = v.value("passed", false);
    json th = json::object();
    for (const json& c : v.value("checks", json::array())) {
      const json& d = c.value("details", json::object());
      json row{{"passed", c.value("passed", false)}, {"applicable", d.value("applicable", json(nullptr))},
               {"verdict", c.value("verdict", json(nullptr))}};
      // The worst case's scalar fields (ratio, empirical_constant, thesis_constant, case, step,
      // and a check's own: count_over_bound, ...) and the details' top-level scalars (theta*,
      // alpha, mu, the verdict): what a table or a figure plots. Nested objects stay in verify.json.
      const auto scalars = [](const json& o, json& to) {
        for (const auto& [k, x] : o.items()) {
          if (x.is_primitive()) to[k] = x;
        }
      };
      if (c.contains("worst") && c["worst"].is_object()) {
        for (const char* f : {"ratio", "empirical_constant", "thesis_constant", "case", "step"}) row[f] = nullptr;
        scalars(c["worst"], row);
      }
      json ds = json::object();
      scalars(d, ds);
      ds.erase("applicable");
      if (!ds.empty()) row["details"] = ds;
      // A check measured where only its hypothesis fails (Lemma 5.4.3 on Figure 22's fan):
      // the largest ratio seen, no verdict.
      if (d.contains("measured_without_hypothesis") && d["measured_without_hypothesis"].is_object()) {
        const json& mw = d["measured_without_hypothesis"];
        row["measured"] = {{"empirical_constant", nullptr}, {"events", nullptr}, {"case", nullptr}};
        for (const auto& [k, x] : mw.items()) {
          if (x.is_primitive()) row["measured"][k] = x;
        }
      }
      if (d.contains("hypothesis_not_met")) row["hypothesis_not_met"] = d["hypothesis_not_met"];
      th[c.value("name", "?")] = row;
    }
    m["checks"] = th;
  }
  return m;
}

}  // namespace drlab::suite
