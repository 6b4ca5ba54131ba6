// drlab verify INPUT.poly MESH_PREFIX --out REPORT.json: the exact verifier (verify/),
// which shares no geometric code with the engine. Exit 0 when every check holds, 1 when
// one fails, 2 for unreadable or invalid input.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/diagnostics.h"
#include "verify/theorems.h"
#include "verify/verify_cli.h"

namespace drlab::cli {

namespace {
struct VerifyArgs {
  std::string input, prefix, out, augmented, events, run_json, reproducer;
  verify::Options options;
  double min_angle = -1, max_angle = -1;
  double kappa_hat = 0;  // 0: not given
  double kappa = 0;      // 0: not given
  std::string disc = "open";
};
// run.json, read for the engine and its parameters; unreadable or not JSON: exit 2 (InputError).
nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  nlohmann::json j = in ? nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false) : nlohmann::json();
  if (!in || j.is_discarded() || !j.is_object()) {
    Diagnostics d;
    d.add(path, 0, "not a run.json (cannot be read as a JSON object)");
    throw InputError(std::move(d));
  }
  return j;
}
}  // namespace

void add_verify_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand(
      "verify", "Check a mesh against its input with exact rational arithmetic: complex, Delaunay, conformality, "
                "angles, holes");
  auto args = std::make_shared<VerifyArgs>();
  // INPUT, MESH and --out are required except with --reproducer (checked in the run below).
  sub->add_option("input", args->input, "Input PSLG (.poly)")->check(CLI::ExistingFile);
  sub->add_option("mesh", args->prefix, "Mesh prefix: reads PREFIX.node, PREFIX.ele (and PREFIX.poly if present)");
  auto* out_option = sub->add_option("--out", args->out, "Write the JSON report here");
  sub->add_option("--reproducer", args->reproducer,
                  "Re-check a violation reproducer that a failed per-event check wrote beside its report "
                  "(REPORT.CHECK.reproducer.json), exactly and on its own; INPUT and MESH are then not read")
      ->check(CLI::ExistingFile);
  sub->footer("Exit status: 0 every check passed; 1 a check failed; 2 bad input, mesh, option or --out (the "
              "message, on stderr, names the file and line or the option and its range).");
  sub->add_flag("--constrained", args->options.constrained,
                "Constrained mode: only edges off input segments must be locally Delaunay (no diametral test)");
  sub->add_option("--disc", args->disc,
                  "Conforming mode: the diametral disc no vertex may lie in, open (the thesis's; on the circle is "
                  "allowed) or closed; give the mesh's engine's --disc")
      ->capture_default_str()
      ->check(CLI::IsMember({"open", "closed"}));
  auto* min_angle = sub->add_option("--min-angle", args->min_angle, "Certify that no domain angle is below DEG degrees")
                        ->check(real_in(0, 180));
  auto* max_angle = sub->add_option("--max-angle", args->max_angle, "Certify that no domain angle is above DEG degrees")
                        ->check(real_in(0, 180));
  sub->add_option("--segment-tol", args->options.segment_tol,
                  "Largest allowed distance of a chain vertex from its input segment, relative to the segment's "
                  "length (0 demands exactness)")
      ->capture_default_str()
      ->check(real_in(0, 1));
  std::string theorem_names = "output (all)";
  for (const verify::TheoremCheck& t : verify::theorem_checks()) theorem_names += ", " + std::string(t.name);
  sub->add_option("--theorems", args->options.theorems,
                  "Theorem checks after the basic ones, comma-separated: " + theorem_names +
                      " (README, \"Theorem checks\")")
      ->delimiter(',');
  sub->add_option("--augmented", args->augmented,
                  "The augmented PSLG (P', S') of INPUT the mesh was made from (drlab mesh --augment writes "
                  "DIR/augmented.poly): the Chapter IV checks theorem-4.1.2 and theorem-4.2.2 apply to it")
      ->check(CLI::ExistingFile);
  sub->add_option("--augmenter", args->options.augmenter,
                  "The augmenter that made --augmented (bra, bra-all, fsa, fsa-all): its claimed gamma (5, or "
                  "(3 + sqrt 13)/2 by Claim 4.2.3) is checked too")
      ->check(CLI::IsMember({"bra", "bra-all", "fsa", "fsa-all"}));
  sub->add_option("--events", args->events,
                  "The run's event log (drlab mesh --events writes DIR/events.jsonl): replayed exactly (the check "
                  "event-replay), and the per-event checks of --theorems events|all|NAME run on it; the engine, kappa "
                  "and disc come from DIR/run.json unless given")
      ->check(CLI::ExistingFile);
  sub->add_option("--run", args->run_json,
                  "The run.json of the run that made the mesh (default: run.json beside --events, when present)")
      ->check(CLI::ExistingFile);
  sub->add_option("--engine", args->options.engine,
                  "The engine that made the mesh and the log (drlab engines), when not read from run.json");
  sub->add_option("--kappa-hat", args->kappa_hat,
                  "The adaptive run's kappa-hat in degrees: the mesh is such a run's output (Lemma 5.5.3's check)")
      ->check(real_in(0, 60));
  sub->add_option("--kappa", args->kappa,
                  "The Delaunay Refinement Algorithm run's kappa in degrees: the mesh is such a run's output "
                  "(Corollary 2.5.7's count check)")
      ->check(real_in(0, 60));
  sub->add_option("--integral-gap", args->options.integral_gap,
                  "Relative gap of the certified lfs integrals the count checks read (verify/integrals.h)")
      ->capture_default_str()
      ->check(real_in(1e-6, 10));
  sub->add_option("--integral-seconds", args->options.integral_seconds,
                  "Seconds each integrating check (the count checks, theorem-7.2.2) may spend on its integrals; at "
                  "the limit the intervals stay certified, only wider, and an undecided claim fails")
      ->capture_default_str()
      ->check(real_in(1e-3, 1e6));
  sub->add_flag("--integral-to-gap", args->options.integral_to_gap,
               "Refine the count checks' area integral to --integral-gap even when their verdict is decided sooner "
               "(the reported ratios are then the tightest the gap gives; by default they are the bound at the "
               "moment of decision)");
  sub->add_option("--threads", args->options.threads,
                  "Threads for the theorem checks (0: the hardware's); the report is the same for every value")
      ->capture_default_str()
      ->check(CLI::Range(0u, 64u));
  sub->add_option("--segment-ulps", args->options.segment_ulps,
                  "Also allow a chain vertex N units in the last place of its coordinates off its segment (a split "
                  "point rounded once is within 1; 0 with --segment-tol 0 demands exactness)")
      ->capture_default_str()
      ->check(real_in(0, 1e6));
  auto* disc_option = sub->get_option("--disc");
  run = [args, min_angle, max_angle, disc_option, out_option]() {
    // --out given (even as ''): checked like every command's output path, exit 2 naming it.
    const bool out_given = out_option->count() > 0;
    if (!args->reproducer.empty()) {
      if (out_given) check_output_file(args->out);
      return verify::run_reproducer_command(args->reproducer, args->out, std::cout, std::cerr);
    }
    if (args->input.empty() || args->prefix.empty() || !out_given) {
      Diagnostics d;
      d.add("drlab verify", 0, "INPUT, MESH and --out are required (or --reproducer FILE)");
      throw InputError(std::move(d));
    }
    check_output_file(args->out);  // an unusable --out is exit 2 before any work
    // An invalid input (crossing segments, duplicate points, ...) is a usage error, exit 2,
    // caught by the same exact validation every subcommand applies before it starts. The
    // verifier's own geometry stays independent: this check only decides whether to run it.
    (void)load_pslg(args->input);
    if (!args->augmented.empty()) (void)load_pslg(args->augmented);  // the same validation, exit 2
    // The run's own record (run.json) says which engine made the mesh, at which angle and with
    // which diametral disc: what the per-event checks' hypotheses need. Options given on the
    // command line win.
    std::string run_json = args->run_json;
    if (run_json.empty() && !args->events.empty()) {
      const auto beside = std::filesystem::path(args->events).parent_path() / "run.json";
      if (std::filesystem::exists(beside)) run_json = beside.string();
    }
    if (!run_json.empty()) {
      const nlohmann::json run = read_json_file(run_json);
      const std::string engine = run.value("engine", "");
      if (args->options.engine.empty()) args->options.engine = engine;
      const auto& par = run.contains("parameters") ? run.at("parameters") : nlohmann::json::object();
      if (par.contains("min_angle_deg") && par.at("min_angle_deg").is_number()) {
        const double angle = par.at("min_angle_deg").get<double>();
        const bool adaptive = engine.rfind("adaptive", 0) == 0 || engine == "miller";
        if (adaptive && args->kappa_hat == 0) args->kappa_hat = angle;
        if (!adaptive && args->kappa == 0 && engine.rfind("ruppert", 0) == 0) args->kappa = angle;
      }
      if (disc_option->count() == 0 && par.contains("disc") && par.at("disc").is_string()) {
        args->disc = par.at("disc").get<std::string>();
      }
    }
    args->options.disc = args->disc == "closed" ? verify::Disc::Closed : verify::Disc::Open;
    if (min_angle->count() > 0) args->options.min_angle_deg = args->min_angle;
    if (max_angle->count() > 0) args->options.max_angle_deg = args->max_angle;
    if (args->kappa_hat > 0) args->options.kappa_hat_deg = args->kappa_hat;
    if (args->kappa > 0) args->options.kappa_deg = args->kappa;
    return verify::run_verify_command(args->input, args->prefix, args->options, args->out, std::cout, std::cerr,
                                       args->augmented, args->events);
  };
}

}  // namespace drlab::cli
