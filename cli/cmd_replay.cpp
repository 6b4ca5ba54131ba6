// drlab replay INPUT.poly events.jsonl --out DIR: rebuilds a refinement run's mesh from its
// event log (engine/engines/replay.h); the files it writes equal the engine's byte for byte.
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/io.h"
#include "engine/engines/replay.h"
#include "engine/engines/domain.h"
#include "engine/engines/labels.h"

namespace drlab::cli {

namespace {
struct ReplayArgs {
  std::string input, events, out;
  bool whole_hull = false;
  bool convex_hull = false;
  std::string domain = "regions";
  double box_margin = 0;
};
}  // namespace

void add_replay_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("replay", "Rebuild a refinement run's mesh from its events.jsonl");
  auto args = std::make_shared<ReplayArgs>();
  sub->add_option("input", args->input, "The input PSLG the run started from")->required()->check(CLI::ExistingFile);
  sub->add_option("events", args->events, "The run's events.jsonl")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", args->out, "Output directory: DIR/mesh.{node,ele,poly}")->required();
  sub->add_flag("--whole-hull", args->whole_hull, "Write the whole convex hull, as mesh --whole-hull does");
  sub->add_option("--domain", args->domain, "The run's --domain (regions or hull)")
      ->capture_default_str()
      ->check(CLI::IsMember({"regions", "hull"}));
  sub->add_flag("--convex-hull", args->convex_hull, "The same as --domain hull");
  sub->add_option("--box", args->box_margin, "The run's --box margin (0: none)")->check(real_in(0, 1000));
  sub->footer("Exit status: 0 the mesh was rebuilt and written; 2 bad input, a malformed or mismatched event log "
              "(file and line), an option out of its range or an unusable --out (nothing written); 3 internal error.");
  run = [args]() {
    // The PSLG the run meshed: its input with the run's domain choice (engine/engines/domain.h).
    engines::DomainSpec spec;
    spec.kind = args->convex_hull ? engines::DomainKind::Hull : *parse_name(engines::kDomainKindNames, args->domain);
    spec.box_margin = args->box_margin;
    const Pslg input = engines::meshed_pslg(load_pslg(args->input), spec).pslg;
    StagedOutput out(args->out);  // an unusable --out is exit 2 before the replay
    engines::ReplayResult r = engines::replay_events(input, args->events, args->whole_hull);
    const std::string header = "drlab mesh of " + std::filesystem::path(args->input).filename().string();
    engines::carry_input_labels(input, r.mesh);  // as drlab mesh does (engine/engines/labels.h)
    write_mesh(out.staged("mesh"), r.mesh, header);
    out.commit({"mesh.node", "mesh.ele", "mesh.poly"});
    std::cout << "replayed " << r.committed << " committed points (" << r.rejected << " rejected circumcenters) -> "
              << args->out << '\n';
    return kExitOk;
  };
}

}  // namespace drlab::cli
