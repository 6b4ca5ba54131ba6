// drlab info INPUT.poly: what the input is, as JSON in the envelope of
// engine/core/envelope.h (counts, bounding box, the minimum
// input angle θ* of Assumption 2.2.1 and where it is, the largest vertex degree, the
// smallest distance between disjoint features), and "assumptions": the thesis's input
// assumptions 2.2.1, 3.2.1, 3.3.3 and 5.4.1 classified with witnesses by the verifier
// (verify/assumptions.h, its own exact computation, independent of engine/inspect).
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/envelope.h"
#include "engine/core/io.h"
#include "engine/inspect/pslg_metrics.h"
#include "verify/assumptions.h"

namespace drlab::cli {

void add_info_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("info", "Print a JSON summary of a PSLG (.poly or .node): counts, bounding box, "
                                         "minimum input angle, largest degree, smallest feature distance, and the thesis's "
                                         "input assumptions (2.2.1, 3.2.1, 3.3.3, 5.4.1) with witnesses");
  auto input = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto time_limit = std::make_shared<double>(600);
  sub->add_option("input", *input, "Input .poly or .node file")->required()->check(CLI::ExistingFile);
  CLI::Option* out_option = sub->add_option("--out", *out, "Also write the JSON to this file");
  sub->add_option("--time-limit", *time_limit,
                  "Budget: the whole command ends within S seconds; what was not computed by then is "
                  "{\"not_computed\": why} (the assumption classes on a 10,000-spoke fan take minutes)")
      ->capture_default_str()
      ->check(real_in(0, kMaxTimeLimitS));
  sub->footer("Exit status: 0 printed (and written); 2 bad input or an unusable --out (the message names it).");
  run = [input, out, out_option, time_limit]() {
    const bool write = out_option->count() > 0;
    if (write) check_output_file(*out);  // an unusable --out is exit 2 before any work
    // Issue 26: info had no budget (17 s on a 2,000-spoke fan, over 120 s on 10,000). Reading and
    // validating keep the deadline themselves; the measurements and the assumption classes have
    // no budget of their own, so each runs in a child process given what is left (json_within).
    const Deadline deadline(program_start(), *time_limit);
    nlohmann::json j = envelope(inspect::kInfoSchema);
    j["input"] = *input;
    const auto not_computed = [&](const std::string& phase) {
      return nlohmann::json{{"not_computed", "the time limit of " + format_double(*time_limit) + " s was reached in the " +
                                                 phase + " phase"}};
    };
    Pslg g;
    try {
      g = load_pslg(*input, deadline);
    } catch (const TimeBudgetExceeded& e) {
      j["budget_exhausted"] = not_computed(e.phase());
      j["assumptions"] = not_computed(e.phase());
      std::cout << j.dump(2) << '\n';
      if (write) write_json(*out, j);
      return kExitOk;
    }
    if (auto info = json_within(deadline.remaining_s(), [&] { return inspect::pslg_info(g); })) {
      j.update(*info);
    } else {
      j["budget_exhausted"] = not_computed("measure");
    }
    if (auto a = json_within(deadline.remaining_s(), [&] { return nlohmann::json(verify::classify_assumptions(g)); })) {
      j["assumptions"] = *a;
    } else {
      j["assumptions"] = not_computed("assumptions");
    }
    std::cout << j.dump(2) << '\n';
    if (write) write_json(*out, j);
    return kExitOk;
  };
}

}  // namespace drlab::cli
