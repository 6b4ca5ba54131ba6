// drlab search CONFIG --out DIR: hunt for the worst case of a theorem (experiments/search/search.h;
// docs/search.md).
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/interrupt.h"
#include "engine/engines/registry.h"
#include "experiments/search/search.h"
#include "generators/registry.h"
#include "verify/registry.h"

namespace drlab::cli {

namespace {
struct SearchArgs {
  std::string config;
  search::RunOptions run;
  std::string shard = "0/1";
};
}  // namespace

void add_search_command(CLI::App& app, Runner& run) {
  auto args = std::make_shared<SearchArgs>();
  auto* sub = app.add_subcommand(
      "search",
      "Search for the worst case of a theorem: maximise or minimise a check's ratio (or another value of its "
      "report) or a run metric over generator parameters, mesh options or a seed input's vertices (schema "
      "drlab.search-config/1, docs/search.md) with NLopt's global and local methods; every evaluation a suite case "
      "(generate or write, mesh, verify: bounded, isolated, --jobs at once), resumable; DIR/trace.jsonl, "
      "DIR/summary.json, DIR/best.poly");
  sub->add_option("config", args->config, "The search configuration (JSON)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", args->run.out, "The search directory (trace.jsonl, summary.json, best.poly, cases/)")
      ->required();
  sub->add_option("--jobs,-j", args->run.jobs,
                  "Evaluations at once (default: every core); the trace is the same for every value")
      ->transform(count_in(1024));
  sub->add_option("--grace", args->run.grace_s,
                  "Seconds a mesh step may run past its time_limit (writing its outputs) before it is killed")
      ->capture_default_str()
      ->check(real_in(0, kMaxTimeLimitS));
  sub->add_option("--shard", args->shard,
                  "Run as shard I of N (0 <= I < N): the N shards, started at the same time on one shared --out "
                  "(mpirun -n N drlab-suite-mpi --search, or a Slurm array), replay the same plan and each runs the "
                  "N-th part of every batch; shard 0 writes trace.jsonl, summary.json and best.poly")
      ->capture_default_str();
  sub->add_option("--shard-wait", args->run.shard_wait_s,
                  "Seconds a shard waits for another shard's case before it gives up (exit 2; rerun every shard to "
                  "resume)")
      ->capture_default_str()
      ->check(real_in(0, 1e7));
  sub->add_option("--drlab", args->run.drlab, "The drlab executable the steps run (default: this one)");
  sub->add_flag("--quiet", args->run.quiet, "Print nothing but errors");
  sub->footer(
      "Exit status: 0 the search finished and no check FAILS at any evaluation (summary.json has the best value "
      "and where, or none when no evaluation was feasible); 1 some evaluation's check FAILS under hypotheses that "
      "hold (a violation: see trace.jsonl); 2 a bad configuration (file, line, JSON pointer and problem), a bad "
      "option or an --out that cannot be written; 3 internal error; 130 interrupted by SIGINT or SIGTERM (the "
      "finished evaluations are kept in trace.jsonl and cases/: rerun the same command to resume).");
  run = [args]() {
    search::Known known;
    for (const auto& e : engines::engine_registry()) known.engines.emplace_back(e.name);
    for (const auto& f : generators::families()) known.families.push_back(f.name);
    for (const auto& c : verify::check_registry()) {
      known.checks.push_back(c.name);
      if (c.kind == verify::CheckKind::Event || c.kind == verify::CheckKind::Replay) known.event_checks.push_back(c.name);
      if (c.kind == verify::CheckKind::Mesh) known.mesh_checks.push_back(c.name);
    }
    try {
      args->run.shard = suite::parse_shard(args->shard);
    } catch (const std::invalid_argument& e) {
      std::cerr << "drlab search: " << e.what() << '\n';
      return kExitBadInput;
    }
    const search::Config config = search::load_config(args->config, known);  // InputError: exit 2
    install_interrupt_handlers();
    search::Outcome o;
    try {
      o = search::run_search(config, args->run, std::cerr);
      if (interrupt_requested()) throw suite::Interrupted("interrupted; rerun the same command to resume");
    } catch (const suite::Interrupted& e) {
      std::cerr << "drlab search: " << e.what() << '\n';
      return kExitInterrupted;
    }
    if (!args->run.quiet && args->run.shard.index == 0) {
      std::cout << "search " << config.name << ": " << o.evaluations << " evaluations (" << o.infeasible
                << " infeasible, " << o.ran << " cases run), best "
                << (o.found ? o.summary["best"]["value"].dump() : std::string("none: no feasible evaluation"))
                << (o.violations > 0 ? ", " + std::to_string(o.violations) + " violation(s)" : std::string())
                << " -> " << args->run.out << "/summary.json\n";
    }
    return o.violations > 0 ? kExitCheckFailed : kExitOk;
  };
}

}  // namespace drlab::cli
