// drlab engines [--json | --markdown]: the engine registry (engine/engines/registry.h) — each
// engine's thesis section, policies, event log, what --min-angle means, output kind (and so
// the verify mode) and output-angle guarantee. The main job and docs/engines.md's engine table
// read it from here, so that no list of engines is kept anywhere else.
#include <iostream>

#include "cli/commands.h"
#include "engine/engines/registry.h"

namespace drlab::cli {

void add_engines_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("engines", "List the engines with their thesis sections, policies and guarantees");
  auto json = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  auto* j = sub->add_flag("--json", *json, "As JSON (schema drlab.engines/1)");
  sub->add_flag("--markdown", *markdown, "As the Markdown table of docs/engines.md")->excludes(j);
  sub->footer("Exit status: 0 printed; 2 an unknown option.");
  run = [json, markdown]() {
    if (*json) {
      std::cout << engines::engine_registry_json().dump(2) << '\n';
    } else if (*markdown) {
      std::cout << engines::engine_table_markdown();
    } else {
      for (const auto& e : engines::engine_registry()) {
        std::cout << e.name << "  (" << e.section << ")  " << e.description << '\n';
      }
    }
    return kExitOk;
  };
}

}  // namespace drlab::cli
