// drlab info INPUT.poly: a short human summary of the input (counts, θ* and where, the
// largest degree, which of the thesis's input assumptions fail and where, what that means
// for the choice of engine); with --json (stdout) or --out FILE, everything as JSON in the envelope of
// engine/core/envelope.h (counts, bounding box, the minimum
// input angle θ* of Assumption 2.2.1 and where it is, the largest vertex degree, the
// smallest distance between disjoint features), and "assumptions": the thesis's input
// assumptions 2.2.1, 3.2.1, 3.3.3 and 5.4.1 classified with witnesses by the verifier
// (verify/hypotheses/assumptions.h, its own exact computation, independent of engine/inspect).
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/envelope.h"
#include "engine/core/io.h"
#include "engine/inspect/pslg_metrics.h"
#include "verify/hypotheses/assumptions.h"

namespace drlab::cli {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The summary: one line each, counts first (the JSON has every number).
void print_summary(std::ostream& os, const nlohmann::json& j) {
  const std::string name = std::filesystem::path(j.value("input", "")).filename().string();
  os << name << ": " << j.value("points", 0) << " points, " << j.value("segments", 0) << " segments, "
     << j.value("holes", 0) << " holes, " << j.value("regions", 0) << " regions";
  if (j.value("attributes_per_point", 0) > 0) os << ", " << j.value("attributes_per_point", 0) << " attribute(s) per point";
  if (j.value("point_markers", false) || j.value("segment_markers", false)) os << ", boundary markers";
  os << '\n';
  if (const auto& b = j.at("bounding_box"); b.is_object()) {
    os << "  bounding box: [" << num(b.at("xmin").get<double>()) << ", " << num(b.at("xmax").get<double>()) << "] x ["
       << num(b.at("ymin").get<double>()) << ", " << num(b.at("ymax").get<double>()) << "]\n";
  }
  const auto& t = j.at("min_input_angle");
  if (t.is_object()) {
    os << "  theta* (smallest angle between two segments) = " << num(t.at("degrees").get<double>()) << " deg at vertex "
       << t.at("vertex") << ", between segments " << t.at("segments")[0] << " and " << t.at("segments")[1] << '\n';
  } else {
    os << "  theta*: no vertex has two segments (read as 90 deg)\n";
  }
  if (const auto& d = j.at("min_domain_angle"); d.is_object()) {
    os << "  smallest corner of the domain = " << num(d.at("degrees").get<double>()) << " deg at vertex "
       << d.at("vertex") << '\n';
  }
  if (const auto& m = j.at("max_degree"); m.is_object() && !m.at("vertex").is_null()) {
    os << "  largest degree: " << m.at("degree") << " segments at vertex " << m.at("vertex") << '\n';
  }
  if (const auto& f = j.at("min_feature_distance"); f.is_object()) {
    os << "  smallest distance between disjoint features: " << num(f.at("distance").get<double>()) << " ("
       << f.value("kind", "") << ")\n";
  }
  const auto& list = j.at("assumptions").at("assumptions");
  std::string holds, fails;
  for (const auto& a : list) {
    const std::string n = a.value("name", "?");
    if (a.value("holds", false)) {
      holds += (holds.empty() ? "" : ", ") + n;
      continue;
    }
    fails += "  fails: " + n;
    for (const auto& part : a.value("parts", nlohmann::json::array())) {
      if (part.value("holds", true)) continue;
      fails += " -- " + part.value("condition", "");
      if (part.contains("witness") && part["witness"].is_object()) {
        const auto& w = part["witness"];
        if (w.contains("vertex")) fails += " (vertex " + w["vertex"].dump() + ")";
      }
      break;  // the first failing part; --json has them all
    }
    fails += '\n';
  }
  if (!holds.empty()) os << "  holds: " << holds << '\n';
  os << fails;
  const double theta = t.is_object() ? t.at("degrees").get<double>() : 90.0;
  if (theta < 60) {
    os << "  engines: theta* < 60 deg, so ruppert's and cgal's angle theorems do not apply; adaptive-shells "
          "terminates for every theta* (--min-angle up to 26.45)\n";
  }
  os << "(drlab info --json for every measurement and witness)\n";
}

}  // namespace

void add_info_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("info", "Summarize a PSLG (.poly or .node): counts, bounding box, minimum input "
                                         "angle and where, largest degree, smallest feature distance, and which of the "
                                         "thesis's input assumptions (2.2.1, 3.2.1, 3.3.3, 5.4.1) fail; --json for all "
                                         "of it as JSON with witnesses");
  auto input = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto time_limit = std::make_shared<double>(600);
  sub->add_option("input", *input, "Input .poly or .node file")->required()->check(CLI::ExistingFile);
  sub->add_flag("--json", *json, "Print the JSON (schema drlab.info/3) instead of the summary");
  CLI::Option* out_option = sub->add_option("--out", *out, "Also write the JSON to this file");
  sub->add_option("--time-limit", *time_limit,
                  "Budget: the whole command ends within S seconds; what was not computed by then is "
                  "{\"not_computed\": why} (the assumption classes on a 10,000-spoke fan take minutes)")
      ->capture_default_str()
      ->check(real_in(0, kMaxTimeLimitS));
  sub->footer("Exit status: 0 printed (and written); 2 bad input or an unusable --out (the message names it).");
  run = [input, out, out_option, json, time_limit]() {
    const bool write = out_option->count() > 0;
    if (write) check_output_file(*out);  // an unusable --out is exit 2 before any work
    // Issue 26: info had no budget (17 s on a 2,000-spoke fan, over 120 s on 10,000). Reading and
    // validating keep the deadline themselves; the measurements and the assumption classes have
    // no budget of their own, so each runs in a child process given what is left (json_within).
    const Deadline deadline(program_start(), *time_limit);
    nlohmann::json j = envelope(inspect::kInfoSchema);
    j["input"] = *input;
    const auto not_computed = [&](const std::string& phase) {
      return nlohmann::json{{"not_computed", "the time limit of " + format_double(*time_limit) + " s was reached in the " +
                                                 phase + " phase"}};
    };
    Pslg g;
    try {
      g = load_pslg(*input, deadline);
    } catch (const TimeBudgetExceeded& e) {
      j["budget_exhausted"] = not_computed(e.phase());
      j["assumptions"] = not_computed(e.phase());
      std::cout << j.dump(2) << '\n';  // nothing to summarise: the JSON says what was not computed
      if (write) write_json(*out, j);
      return kExitOk;
    }
    if (auto info = json_within(deadline.remaining_s(), [&] { return inspect::pslg_info(g); })) {
      j.update(*info);
    } else {
      j["budget_exhausted"] = not_computed("measure");
    }
    if (auto a = json_within(deadline.remaining_s(), [&] { return nlohmann::json(verify::classify_assumptions(g)); })) {
      j["assumptions"] = *a;
    } else {
      j["assumptions"] = not_computed("assumptions");
    }
    // The short summary reads every measurement; when the budget cut one, the JSON says which.
    if (*json || j.contains("budget_exhausted") || !j.at("assumptions").contains("assumptions")) {
      std::cout << j.dump(2) << '\n';
    } else {
      print_summary(std::cout, j);
    }
    if (write) write_json(*out, j);
    return kExitOk;
  };
}

}  // namespace drlab::cli
