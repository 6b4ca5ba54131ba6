// The one table of drlab's checks (issue #21): a row per check -- its name on the command line,
// where the thesis states it, the claim in one line, its hypotheses as named predicates
// (verify/hypotheses/hypotheses.h), the quantity it compares and the constant, and the file
// that implements it -- as engine/engines/registry.cpp is the one table of engines.
// `drlab verify --list-checks` prints it; README's check table is generated from it
// (`drlab verify --list-checks --markdown`, kept so by tests/cli/test_cli.cpp).
//
// Rows in the order the report lists the checks: the mesh checks of Assumption 2.2.2 (run by
// verify/mesh/'s Verifier), the output theorems (`--theorems output`), the replay of the event
// log, then the per-event checks (`--theorems events`).
//
// Each check first decides its row's hypotheses in order (gate() below): the first that fails
// makes the check `n/a` with that hypothesis, where and witness, and the check goes no further.
// A hypothesis without a predicate (`decide` empty) is decided by the check itself, because
// deciding it is the check's own computation (Assumption 5.4.1 of the augmented input the log
// implies, the routes of Theorems 3.2.7 / 3.3.8 at the run's κ); it is listed so that the
// table is complete, and the check reports it through the same helper.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "verify/hypotheses/hypotheses.h"
#include "verify/verify.h"

namespace drlab::verify {

struct TheoremInput;     // verify/theorems/theorems.h
struct EventCheckInput;  // verify/events/event_checks.h

enum class CheckKind { Mesh, Output, Replay, Event };
const char* to_string(CheckKind k);  // "mesh", "output", "replay", "event"

struct CheckRow {
  std::string name;       // as on the command line: "lemma-5.4.3"
  std::string reference;  // where the thesis states it: "Lemma 5.4.3" (the report's details.theorem)
  std::string what;       // the claim in one line (the report's `what`)
  CheckKind kind = CheckKind::Output;
  std::vector<Hypothesis> hypotheses;  // in the order they are decided
  std::string quantity;   // what is compared: "lfs(p) / r at every committed midpoint"
  std::string constant;   // the thesis's constant it is compared with, or "" (a count, a structure)
  std::string file;       // where it lives: "verify/events/lemma_5_4_3.cpp"
  // The check once gate() has found its hypotheses hold (run_check below calls it).
  CheckResult (*run_output)(const TheoremInput&, Check&) = nullptr;
  CheckResult (*run_event)(const EventCheckInput&, Check&) = nullptr;
  // Reads TheoremInput::integrals (refined on demand, in the order the checks ask): such checks
  // run one after another in table order, whatever the threads (run_theorem_checks).
  bool reads_integrals = false;
};

// Every check, in report order.
const std::vector<CheckRow>& check_registry();
// The row named `name`, or nullptr.
const CheckRow* find_check(std::string_view name);
// The output theorems / the per-event checks, in registry order.
const std::vector<const CheckRow*>& output_checks();
const std::vector<const CheckRow*>& per_event_checks();

// The row's hypotheses with a predicate, decided in the row's order on what the check reads:
// nullopt when all hold (their decided values, such as the engine, added to check.details;
// the first failed measure-when-unmet one in check.measured_only), else the check's `n/a`
// result (the failed hypothesis, where, with its witness): the one n/a preamble, which
// run_check() applies before every check.
std::optional<CheckResult> gate(const CheckRow& row, const CheckContext& ctx, Check& check);

// The Check a row hands its implementation: name, claim, details.theorem = the reference.
Check check_of(const CheckRow& row);

// A check run as its row says: gate() first (the row's hypotheses; the first that fails makes
// it n/a), then the row's implementation with check_of(row) and the values gate() decided. The
// only way the report runs a check, so no check restates its head.
CheckResult run_check(const CheckRow& row, const TheoremInput& in);
CheckResult run_check(const CheckRow& row, const EventCheckInput& in);

// `drlab verify --list-checks`: the table as text (one block per check), Markdown (README) or
// JSON (drlab.checks/1).
std::string checks_text();
std::string checks_markdown();
Json checks_json();

}  // namespace drlab::verify
