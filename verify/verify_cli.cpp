#include "verify/verify_cli.h"

#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "engine/core/atomic_file.h"
#include "engine/core/diagnostics.h"
#include "engine/core/io.h"
#include "verify/event_log.h"

namespace drlab::verify {

void print_summary(const Report& report, std::ostream& out) {
  for (const CheckResult& c : report.checks) {
    char name[16];
    std::snprintf(name, sizeof name, "%-13s", c.name.c_str());
    out << (c.passed ? "PASS  " : "FAIL  ") << name << ' ' << c.summary << '\n';
  }
  out << (report.passed() ? "verify: all checks passed" : "verify: FAILED") << '\n';
}

int run_verify_command(const std::string& input_poly, const std::string& mesh_prefix, const Options& options,
                       const std::string& out_json, std::ostream& log, std::ostream& errors,
                       const std::string& augmented_poly, const std::string& events_jsonl) {
  Pslg input, augmented;
  EventLog events;
  TriMesh mesh;
  Options opts = options;
  try {
    input = read_poly(input_poly);
    mesh = read_mesh(mesh_prefix);
    if (!augmented_poly.empty()) {
      augmented = read_poly(augmented_poly);
      opts.augmented = &augmented;
    }
    if (!events_jsonl.empty()) {
      events = read_event_log(events_jsonl);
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
    errors << "verify: " << e.what() << '\n';
    return 2;
  }
  if (!out_json.empty()) {
    try {
      write_file_atomically(out_json, report.to_json().dump(2) + "\n");
    } catch (const OutputError& e) {
      errors << "verify: " << e.what() << '\n';
      return 2;
    }
  }
  print_summary(report, log);
  return report.passed() ? 0 : 1;
}

}  // namespace drlab::verify
