// The body of `drlab verify INPUT.poly MESH_PREFIX [--constrained] [--min-angle DEG]
// [--max-angle DEG] [--segment-tol T] [--augmented AUG.poly] --out REPORT.json`, kept in verify/ so that the CLI
// only parses arguments: reads the input (read_poly) and the mesh (read_mesh), runs
// verify_mesh, writes the JSON report atomically (engine/core/atomic_file.h, so a reader
// never sees half a report) and prints one line per check.
#pragma once

#include <functional>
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

// The same with the input already read by the caller (`input_poly` still names it in messages):
// drlab verify reads and validates it once, as every subcommand does, and does not read it
// again. `explain_refusal`, when given, is asked when the verifier refuses the input (an empty
// domain: verify_mesh's std::invalid_argument) and returns the caller's own message for it, with
// the input file's lines (cli/cmd_verify.cpp: engines::check_domain's), or "" to keep the
// verifier's. `mesh_reader`, when given, stands for read_mesh(mesh_prefix) (its InputError
// is exit 2 as read_mesh's): drlab verify reads the mesh on another thread while it reads and
// validates the input, and hands the result over here. `explain_refusal` is asked only then: drlab mesh's domain check builds a triangulation of the
// input, a seventh of a verify run on a coastline, which the verifier's own exact domain
// (verify/mesh/input_domain.h) makes redundant whenever the domain is not empty.
int run_verify_command(const Pslg& input, const std::string& input_poly, const std::string& mesh_prefix,
                       const Options& options, const std::string& out_json, std::ostream& log, std::ostream& errors,
                       const std::string& augmented_poly = "", const std::string& events_jsonl = "",
                       const std::function<std::string()>& explain_refusal = {},
                       const std::function<TriMesh()>& mesh_reader = {});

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
