// drlab info INPUT.poly: what the input is, as JSON in the envelope of
// engine/core/envelope.h (counts, bounding box, the minimum
// input angle θ* of Assumption 2.2.1 and where it is, the largest vertex degree, the
// smallest distance between disjoint features).
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/envelope.h"
#include "engine/inspect/pslg_metrics.h"

namespace drlab::cli {

void add_info_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("info", "Print a JSON summary of a PSLG (.poly or .node): counts, bounding box, "
                                         "minimum input angle, largest degree, smallest feature distance");
  auto input = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  sub->add_option("input", *input, "Input .poly or .node file")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", *out, "Also write the JSON to this file");
  run = [input, out]() {
    const Pslg g = load_pslg(*input);
    nlohmann::json j = envelope(inspect::kInfoSchema);
    j["input"] = *input;
    j.update(inspect::pslg_info(g));
    std::cout << j.dump(2) << '\n';
    if (!out->empty()) write_json(*out, j);
    return kExitOk;
  };
}

}  // namespace drlab::cli
