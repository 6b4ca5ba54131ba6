// The body of `drlab verify INPUT.poly MESH_PREFIX [--constrained] [--min-angle DEG]
// [--max-angle DEG] [--segment-tol T] [--augmented AUG.poly] --out REPORT.json`, kept in verify/ so that the CLI
// only parses arguments: reads the input (read_poly) and the mesh (read_mesh), runs
// verify_mesh, writes the JSON report atomically (engine/core/atomic_file.h, so a reader
// never sees half a report) and prints one line per check.
#pragma once

#include <iosfwd>
#include <string>

#include "verify/report/reproducer.h"
#include "verify/verify.h"

namespace drlab::verify {

// Exit statuses, as in cli/commands.h: 0 every check passed, 1 a check failed, 2 the
// input, the mesh or the options could not be used, or the report could not be written
// (the message, naming the file, goes to `errors`). The per-check summary goes to `log`.
// `augmented_poly`, when not empty, is read as the augmented PSLG of Options::augmented;
// `events_jsonl` as the event log of Options::events (verify/events/event_log.h: a malformed line is
// exit 2 naming the file and line).
int run_verify_command(const std::string& input_poly, const std::string& mesh_prefix, const Options& options,
                       const std::string& out_json, std::ostream& log, std::ostream& errors,
                       const std::string& augmented_poly = "", const std::string& events_jsonl = "");

// `drlab verify --reproducer FILE [--out R.json]` (verify/report/reproducer.h): re-checks a
// reproducer read by read_reproducer (a malformed one is the reader's InputError, exit 2) whose
// embedded input the caller has validated (cli/cmd_verify.cpp: as drlab mesh validates an
// input); 1 when the violation is confirmed, 0 when the inequality holds, 2 when --out cannot
// be written.
int run_reproducer_command(const Reproducer& reproducer, const std::string& out_json, std::ostream& log,
                           std::ostream& errors);

// The human summary: one line per check, "PASS|FAIL  name  summary".
void print_summary(const Report& report, std::ostream& out);

}  // namespace drlab::verify
