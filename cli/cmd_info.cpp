// drlab info INPUT.poly: what the input is, as JSON in the envelope of
// engine/core/envelope.h (counts, bounding box, the minimum
// input angle θ* of Assumption 2.2.1 and where it is, the largest vertex degree, the
// smallest distance between disjoint features), and "assumptions": the thesis's input
// assumptions 2.2.1, 3.2.1, 3.3.3 and 5.4.1 classified with witnesses by the verifier
// (verify/hypotheses/assumptions.h, its own exact computation, independent of engine/inspect).
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/envelope.h"
#include "engine/inspect/pslg_metrics.h"
#include "verify/hypotheses/assumptions.h"

namespace drlab::cli {

void add_info_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("info", "Print a JSON summary of a PSLG (.poly or .node): counts, bounding box, "
                                         "minimum input angle, largest degree, smallest feature distance, and the thesis's "
                                         "input assumptions (2.2.1, 3.2.1, 3.3.3, 5.4.1) with witnesses");
  auto input = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  sub->add_option("input", *input, "Input .poly or .node file")->required()->check(CLI::ExistingFile);
  CLI::Option* out_option = sub->add_option("--out", *out, "Also write the JSON to this file");
  sub->footer("Exit status: 0 printed (and written); 2 bad input or an unusable --out (the message names it).");
  run = [input, out, out_option]() {
    const bool write = out_option->count() > 0;
    if (write) check_output_file(*out);  // an unusable --out is exit 2 before any work
    const Pslg g = load_pslg(*input);
    nlohmann::json j = envelope(inspect::kInfoSchema);
    j["input"] = *input;
    j.update(inspect::pslg_info(g));
    j["assumptions"] = verify::classify_assumptions(g);
    std::cout << j.dump(2) << '\n';
    if (write) write_json(*out, j);
    return kExitOk;
  };
}

}  // namespace drlab::cli
