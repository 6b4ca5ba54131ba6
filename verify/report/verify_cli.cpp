#include "verify/report/verify_cli.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <vector>
#include <ostream>
#include <stdexcept>

#include "engine/core/atomic_file.h"
#include "engine/core/diagnostics.h"
#include "engine/core/io.h"
#include "verify/events/event_log.h"
#include "verify/report/reproducer.h"

namespace drlab::verify {

void print_summary(const Report& report, std::ostream& out) {
  // The verdict first, then the full check name (aligned), then what it found: for n/a and
  // measured the hypothesis that keeps it from a verdict and where it fails.
  std::size_t width = 0;
  for (const CheckResult& c : report.checks) width = std::max(width, c.name.size());
  for (const CheckResult& c : report.checks) {
    const Verdict v = c.verdict.value_or(c.passed ? Verdict::Holds : Verdict::Fails);
    std::string word = to_string(v);
    word.resize(10, ' ');
    std::string name = c.name;
    name.resize(width, ' ');
    out << word << name << "  ";
    const auto unmet = [&] {
      out << "requires " << c.unmet.requires_;
      if (!c.unmet.where.empty() && c.unmet.requires_.find(c.unmet.where) == std::string::npos) {
        out << " -- " << c.unmet.where;
      }
    };
    if (v == Verdict::NotApplicable) {
      unmet();
    } else if (v == Verdict::Measured) {
      // What was measured, then why there is no verdict.
      const Json* m = c.details.is_object() && c.details.contains("measured_without_hypothesis")
                          ? &c.details.at("measured_without_hypothesis")
                          : nullptr;
      if (m != nullptr && m->is_object() && m->contains("empirical_constant") && !m->at("empirical_constant").is_null()) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "largest ratio %.6g over %s; ", m->at("empirical_constant").get<double>(),
                      m->contains("events") ? (m->at("events").dump() + " events").c_str() : "the items");
        out << buf;
      } else if (c.details.is_object() && c.details.contains("summary_if_applicable") &&
                 c.details.at("summary_if_applicable").is_string()) {
        // A check that computed its claim and lost the verdict to a measuring hypothesis: the
        // measurement first, with the decision it would have had.
        // (demote_to_measured has taken its leading verdict word out.)
        out << c.details.at("summary_if_applicable").get<std::string>() << " [if applicable: "
            << c.details.value("verdict_if_applicable", std::string("?")) << "]; ";
      }
      out << "no verdict: ";
      unmet();
    } else {
      out << c.summary;
    }
    out << '\n';
  }
  out << "verify: " << report.count_line() << (report.failed() ? " -- FAILED" : "") << '\n';
}

int run_verify_command(const std::string& input_poly, const std::string& mesh_prefix, const Options& options,
                       const std::string& out_json, std::ostream& log, std::ostream& errors,
                       const std::string& augmented_poly, const std::string& events_jsonl) {
  Pslg input;
  try {
    input = read_poly(input_poly);
  } catch (const InputError& e) {
    errors << e.what() << '\n';
    return 2;
  }
  return run_verify_command(input, input_poly, mesh_prefix, options, out_json, log, errors, augmented_poly,
                            events_jsonl);
}

int run_verify_command(const Pslg& input, const std::string& input_poly, const std::string& mesh_prefix,
                       const Options& options, const std::string& out_json, std::ostream& log, std::ostream& errors,
                       const std::string& augmented_poly, const std::string& events_jsonl,
                       const std::function<std::string()>& explain_refusal,
                       const std::function<TriMesh()>& mesh_reader) {
  Pslg augmented;
  EventLog events;
  TriMesh mesh;
  Options opts = options;
  try {
    mesh = mesh_reader ? mesh_reader() : read_mesh(mesh_prefix);
    if (!augmented_poly.empty()) {
      augmented = read_poly(augmented_poly);
      opts.augmented = &augmented;
    }
    if (!events_jsonl.empty()) {
      events = read_event_log(events_jsonl);
      // A log of another run's input is not this mesh's record: exit 2 naming the line where
      // it stops matching the input (issue 26), not a replay whose every claim is off.
      if (const auto m = input_section_mismatch(events, input)) {
        Diagnostics d;
        d.add(events_jsonl, m->line, m->message + " (" + input_poly + ")");
        throw InputError(std::move(d));
      }
      opts.events = &events;
    }
  } catch (const InputError& e) {
    errors << e.what() << '\n';
    return 2;
  }
  Report report;
  try {
    report = verify_mesh(input, mesh, opts);
  } catch (const std::invalid_argument& e) {
    const std::string explained = explain_refusal ? explain_refusal() : std::string();
    if (!explained.empty()) {
      errors << explained << '\n';
    } else {
      errors << "verify: " << e.what() << '\n';
    }
    return 2;
  }
  std::vector<std::string> reproducers;
  if (!out_json.empty()) {
    try {
      write_file_atomically(out_json, report.to_json().dump(2) + "\n");
      // Each violated per-event inequality: its reproducer beside the report (REPORT stem +
      // ".CHECK.reproducer.json"), which `drlab verify --reproducer` re-checks on its own.
      const std::string stem = out_json.size() > 5 && out_json.ends_with(".json") ? out_json.substr(0, out_json.size() - 5) : out_json;
      for (const CheckResult& c : report.checks) {
        const nlohmann::json r = make_reproducer(c, input, opts);
        if (r.is_null()) continue;
        reproducers.push_back(stem + "." + c.name + ".reproducer.json");
        write_file_atomically(reproducers.back(), r.dump(2) + "\n");
      }
      // A false claim of the log: event-replay's reproducer, the log's lines up to it.
      if (const CheckResult* c = report.find("event-replay"); c != nullptr && !events_jsonl.empty()) {
        const ReplayWitness w = earliest_replay_witness(*c);
        if (w.line > 0) {
          std::string prefix;
          {
            std::ifstream in(events_jsonl);
            std::string line;
            for (std::uint64_t n = 0; n < w.line && std::getline(in, line); ++n) prefix += line + "\n";
          }
          reproducers.push_back(stem + ".event-replay.reproducer.json");
          write_file_atomically(reproducers.back(),
                                make_replay_reproducer(*c, input, opts, w.part, w.step, prefix).dump(2) + "\n");
        }
      }
    } catch (const OutputError& e) {
      errors << "verify: " << e.what() << '\n';
      return 2;
    }
  }
  print_summary(report, log);
  for (const std::string& r : reproducers) log << "reproducer: " << r << " (drlab verify --reproducer " << r << ")\n";
  // Exit 1 only for FAILS: an n/a, a measurement or an undecided check refutes nothing.
  return report.failed() ? 1 : 0;
}

int run_reproducer_command(const Reproducer& reproducer, const std::string& out_json, std::ostream& log,
                           std::ostream& errors) {
  const Recheck r = recheck_reproducer(reproducer);
  if (!out_json.empty()) {
    try {
      write_file_atomically(out_json, r.report.dump(2) + "\n");
    } catch (const OutputError& e) {
      errors << "verify: " << e.what() << '\n';
      return 2;
    }
  }
  log << (r.violated ? "FAIL  " : "PASS  ") << r.report.value("check", "") << " at step " << r.report.value("step", 0)
      << ": ";
  if (r.report.contains("part")) {
    log << "event-replay's part " << r.report.at("part").get<std::string>()
        << (r.violated ? " fails there" : " does not fail there") << " (" << r.report.at("events").get<std::size_t>()
        << " events replayed)";
  } else if (r.report.contains("lfs")) {
    log << "lfs(p) = " << r.report.at("lfs").dump() << ", C rhs = " << r.report.at("constant").get<double>() << " x "
        << r.report.at("rhs").get<double>();
  } else if (r.report.contains("lhs")) {
    log << r.report.at("lhs").get<double>() << (r.report.at("strict").get<bool>() ? " < " : " <= ")
        << r.report.at("rhs").get<double>() << "?";
  } else {
    log << "r_q <= r_p " << (r.report.at("radius_order_holds").get<bool>() ? "holds" : "fails")
        << ", |p - q| >= 2 r_q sin(theta/2) " << (r.report.at("separation_holds").get<bool>() ? "holds" : "fails");
  }
  log << (r.violated ? (r.report.contains("part") ? " (a false claim)" : " (violated, exactly)") : " (holds)") << '\n';
  return r.violated ? 1 : 0;
}

}  // namespace drlab::verify
