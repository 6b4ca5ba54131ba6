// drlab replay INPUT.poly events.jsonl --out DIR: rebuilds a refinement run's mesh from its
// event log (engine/engines/replay.h); the files it writes equal the engine's byte for byte.
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/io.h"
#include "engine/engines/replay.h"
#include "engine/kernel/hull.h"

namespace drlab::cli {

namespace {
struct ReplayArgs {
  std::string input, events, out;
  bool whole_hull = false;
  bool convex_hull = false;
};
}  // namespace

void add_replay_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("replay", "Rebuild a refinement run's mesh from its events.jsonl");
  auto args = std::make_shared<ReplayArgs>();
  sub->add_option("input", args->input, "The input PSLG the run started from")->required()->check(CLI::ExistingFile);
  sub->add_option("events", args->events, "The run's events.jsonl")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", args->out, "Output directory: DIR/mesh.{node,ele,poly}")->required();
  sub->add_flag("--whole-hull", args->whole_hull, "Write the whole convex hull, as mesh --whole-hull does");
  sub->add_flag("--convex-hull", args->convex_hull, "The run closed the convex hull, as mesh --convex-hull does");
  run = [args]() {
    Pslg input = load_pslg(args->input);
    if (args->convex_hull) {
      input = kernel::close_convex_hull(input).pslg;
    }
    StagedOutput out(args->out);  // an unusable --out is exit 2 before the replay
    const engines::ReplayResult r = engines::replay_events(input, args->events, args->whole_hull);
    const std::string header = "drlab mesh of " + std::filesystem::path(args->input).filename().string();
    write_mesh(out.staged("mesh"), r.mesh, header);
    out.commit({"mesh.node", "mesh.ele", "mesh.poly"});
    std::cout << "replayed " << r.committed << " committed points (" << r.rejected << " rejected circumcenters) -> "
              << args->out << '\n';
    return kExitOk;
  };
}

}  // namespace drlab::cli
