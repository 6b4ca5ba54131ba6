// drlab suite CONFIG --out DIR: experiment suites (experiments/suite/suite.h; docs/suite.md).
#include <unistd.h>

#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/interrupt.h"
#include "engine/engines/registry.h"
#include "experiments/suite/suite.h"
#include "generators/registry.h"

namespace drlab::cli {

namespace {
struct SuiteArgs {
  std::string config;
  suite::RunOptions run;
  std::string shard = "0/1";
  bool quiet = false;
  std::vector<std::string> defines;
  bool progress = false;
  bool quick = false;
  std::vector<std::string> studies;
};
}  // namespace

void add_suite_command(CLI::App& app, Runner& run) {
  auto args = std::make_shared<SuiteArgs>();
  auto* sub = app.add_subcommand(
      "suite",
      "Run an experiment suite: every case of CONFIG (studies of inputs x engines x option grids x checks, schema "
      "drlab.suite-config/1, docs/suite.md) as drlab generate / mesh / verify child processes, in parallel, each "
      "bounded and isolated, resumable; one case.json per case and a summary.json under --out");
  sub->add_option("config", args->config, "The suite configuration (JSON)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", args->run.out, "The suite directory (DIR/cases/ID/case.json, DIR/summary.json)")->required();
  sub->add_option("--jobs,-j", args->run.jobs, "Cases at once (default: every core)")->transform(count_in(1024));
  sub->add_option("--shard", args->shard,
                  "Run only shard I of N (0 <= I < N): the cases whose expansion index is I mod N; the shard's "
                  "summary goes to DIR/shards/I-of-N.json (a Slurm job array or drlab-suite-mpi runs the shards; "
                  "--merge combines them)")
      ->capture_default_str();
  sub->add_flag("--merge", args->run.merge_only,
                "Run nothing: write DIR/summary.json from the finished cases of CONFIG (every shard's), or name the "
                "missing ones and exit 1");
  sub->add_option("--grace", args->run.grace_s,
                  "Seconds a mesh step may run past its time_limit (writing its outputs) before it is killed")
      ->capture_default_str()
      ->check(real_in(0, kMaxTimeLimitS));
  sub->add_flag("--quick", args->quick,
                "Apply each study's \"quick\" overrides (smaller inputs and grids: the same studies in minutes)");
  sub->add_option("--study", args->studies,
                  "Run only the studies of CONFIG named NAME, a name or a shell pattern (one thesis figure: --study "
                  "'figure-30-*'); their cases keep their ids, so a full run into the same DIR reuses them; "
                  "repeatable");
  sub->add_option("--drlab", args->run.drlab, "The drlab executable the steps run (default: this one)");
  sub->add_option("--define", args->defines,
                  "NAME=VALUE: ${NAME} in the configuration's file inputs becomes VALUE (data outside the "
                  "repository, e.g. --define SUPERIOR=../shared/data/superior.poly); repeatable");
  sub->add_flag("--quiet", args->quiet, "Print nothing but errors");
  sub->add_flag("--progress", args->progress,
                "A progress line on stderr (done/total, failures, ETA); default: when stderr is a terminal");
  sub->footer(
      "Exit status: 0 every case finished without a failure (its outcome one of the run statuses ok, "
      "budget-exhausted, precision-floor, peer-failed); 1 some case failed (verify-failed, usage-error, "
      "generate-failed, crashed, killed, internal-error, interrupted: see its case.json), or --merge found cases "
      "unfinished; "
      "2 a bad configuration (file, line, JSON pointer and problem), an unknown --study or a bad option; 3 internal "
      "error; 130 interrupted by SIGINT or SIGTERM (the finished cases are kept: rerun the same command to resume).");
  run = [args]() {
    suite::Known known;
    for (const auto& e : engines::engine_registry()) known.engines.emplace_back(e.name);
    for (const auto& f : generators::families()) known.families.push_back(f.name);
    suite::Shard shard;
    try {
      shard = suite::parse_shard(args->shard);
    } catch (const std::invalid_argument& e) {
      std::cerr << "drlab suite: " << e.what() << '\n';
      return kExitBadInput;
    }
    for (const std::string& d : args->defines) {
      const auto eq = d.find('=');
      if (eq == std::string::npos || eq == 0) {
        std::cerr << "drlab suite: --define " << d << ": expected NAME=VALUE\n";
        return kExitBadInput;
      }
      known.defines[d.substr(0, eq)] = d.substr(eq + 1);
    }
    suite::Config config = suite::load_config(args->config, known, args->quick);  // InputError: exit 2
    try {
      suite::select_studies(config, args->studies);
    } catch (const std::invalid_argument& e) {
      std::cerr << "drlab suite: " << e.what() << '\n';
      return kExitBadInput;
    }
    args->run.shard = shard;
    args->run.quiet = args->quiet;
    args->run.progress = args->progress || (!args->quiet && isatty(STDERR_FILENO) == 1);
    suite::RunTally t;
    install_interrupt_handlers();  // outside the scheduler's own wait (which takes them itself)
    try {
      t = suite::run_suite(config, args->run, std::cerr);
      if (interrupt_requested()) throw suite::Interrupted("interrupted; rerun the same command to resume");
    } catch (const suite::Interrupted& e) {
      std::cerr << "drlab suite: " << e.what() << '\n';
      return kExitInterrupted;
    }
    if (t.missing > 0) return kExitCheckFailed;
    if (!args->quiet) {
      std::cout << "suite " << config.name << ": " << t.total << " cases (" << t.ran << " run, " << t.resumed
                << " resumed), " << t.failed << " failed -> " << t.summary_path << '\n';
    }
    return t.failed > 0 ? kExitCheckFailed : kExitOk;
  };
}

}  // namespace drlab::cli
