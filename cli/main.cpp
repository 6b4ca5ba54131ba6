// drlab: one executable, one subcommand per stage of the pipeline.
#include <csignal>
#include <iostream>
#include <map>

#include "cli/commands.h"
#include "cli/common.h"
#include "drlab/version.h"
#include "engine/core/atomic_file.h"
#include "engine/core/diagnostics.h"

int main(int argc, char** argv) {
  drlab::cli::set_program_start();  // --time-limit counts from here (cli/common.h)
  // A write beyond RLIMIT_FSIZE then fails with EFBIG, which the atomic writer reports as
  // an unusable output (exit 2), instead of killing drlab with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"drlab: a research harness for 2D Delaunay refinement (S. Pav, Delaunay Refinement Algorithms)"};
  app.set_version_flag("--version", std::string(drlab::kVersion) + " (" + drlab::kGitRevision + ")");
  app.require_subcommand(1);
  std::map<std::string, drlab::cli::Runner> runners;
  drlab::cli::add_info_command(app, runners["info"]);
  drlab::cli::add_mesh_command(app, runners["mesh"]);
  drlab::cli::add_verify_command(app, runners["verify"]);
  drlab::cli::add_generate_command(app, runners["generate"]);
  drlab::cli::add_replay_command(app, runners["replay"]);
  drlab::cli::add_engines_command(app, runners["engines"]);
  drlab::cli::add_lfs_command(app, runners["lfs"]);
  drlab::cli::add_constants_command(app, runners["constants"]);
  drlab::cli::add_suite_command(app, runners["suite"]);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : drlab::cli::kExitBadInput;
  }
  for (auto* sub : app.get_subcommands()) {
    auto it = runners.find(sub->get_name());
    if (it == runners.end() || !it->second) continue;
    try {
      return it->second();
    } catch (const drlab::InputError& e) {
      std::cerr << e.what() << '\n';
      return drlab::cli::kExitBadInput;
    } catch (const drlab::OutputError& e) {
      // An output that could not be written (a missing or read-only directory, a file where
      // a directory is wanted, a device, a full disk): a usage problem, exit 2; the message
      // names the path and the reason; nothing half-written is left behind.
      std::cerr << "drlab " << sub->get_name() << ": " << e.what() << '\n';
      return drlab::cli::kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "drlab " << sub->get_name() << ": internal error: " << e.what() << '\n';
      return drlab::cli::kExitInternal;
    }
  }
  return drlab::cli::kExitInternal;
}
