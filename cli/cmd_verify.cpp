// drlab verify INPUT.poly MESH_PREFIX --out REPORT.json: the exact verifier (verify/),
// which shares no geometric code with the engine. Exit 0 when every check holds, 1 when
// one fails, 2 for unreadable or invalid input.
#include <filesystem>
#include <future>
#include <iostream>
#include <thread>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/diagnostics.h"
#include "engine/core/io.h"
#include "engine/core/json_input.h"
#include "engine/engines/domain.h"
#include "verify/registry.h"
#include "verify/theorems/theorems.h"
#include "verify/report/verify_cli.h"

namespace drlab::cli {

namespace {
struct VerifyArgs {
  std::string input, prefix, out, augmented, events, run_json, reproducer;
  bool list_checks = false, list_markdown = false, list_json = false;
  verify::Options options;
  double min_angle = -1, max_angle = -1;
  double kappa_hat = 0;  // 0: not given
  double kappa = 0;      // 0: not given
  std::string disc = "open";
};
// run.json, read for the engine and its parameters, through the bounded reader every input
// takes (engine/core/json_input.h: a FIFO refused, the input limits; issue 26: an ifstream
// blocked on a FIFO given as --run). Not JSON, or not an object: exit 2 (InputError).
nlohmann::json read_run_json(const std::string& path) {
  nlohmann::json j = read_json_file(path, "run.json");
  if (!j.is_object()) {
    Diagnostics d;
    d.add(path, 1, "not a run.json (a JSON object is required)");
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
  auto* out_option = sub->add_option("--out", args->out, "Also write the JSON report here (the text report is on stdout)");
  sub->add_flag("--list-checks", args->list_checks,
                "Print the table of checks (verify/registry.cpp): name, thesis reference, claim, hypotheses in the "
                "order decided, quantity, constant, file; INPUT and MESH are then not read");
  sub->add_flag("--markdown", args->list_markdown, "With --list-checks: as the README's Markdown table");
  sub->add_flag("--json", args->list_json, "With --list-checks: as JSON (drlab.checks/1)");
  sub->add_option("--reproducer", args->reproducer,
                  "Re-check a reproducer that a failed per-event check, or event-replay on a false claim of the log, "
                  "wrote beside its report (REPORT.CHECK.reproducer.json), exactly and on its own; INPUT and MESH are "
                  "then not read")
      ->check(CLI::ExistingFile);
  sub->footer("When MESH lies in a drlab mesh output directory, its run.json gives the engine, kappa or kappa-hat, "
              "the disc, the verify mode, the augmented PSLG and augmenter, and the event log; flags given here win, "
              "and the report's setup.sources says where each came from.\n"
              "Each check ends in one verdict: holds, FAILS, n/a (a hypothesis fails: which, where, the witness), "
              "measured (no verdict, and why) or undecided (an exact decision exceeded its budget).\n"
              "Exit status: 0 no check FAILS; 1 a check FAILS; 2 bad input, mesh, run.json, option or --out (the "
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
  for (const verify::TheoremCheck* t : verify::theorem_checks()) theorem_names += ", " + t->name;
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
                  "(5 + sqrt 13)/2, Claim 4.2.3 corrected; its stated (3 + sqrt 13)/2 is false) is checked too")
      ->check(CLI::IsMember({"bra", "bra-all", "fsa", "fsa-all"}));
  sub->add_option("--events", args->events,
                  "The run's event log (drlab mesh --events writes DIR/events.jsonl): replayed exactly (the check "
                  "event-replay), and the per-event checks of --theorems events|all|NAME run on it; the engine, kappa "
                  "and disc come from DIR/run.json unless given")
      ->check(CLI::ExistingFile);
  sub->add_option("--run", args->run_json,
                  "The run.json of the run that made the mesh (default: run.json beside MESH when MESH is a drlab "
                  "mesh output, else beside --events)")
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
                  "Relative gap of the certified lfs integrals the count checks read (verify/lfs/integrals.h)")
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
                  "Threads for the basic and theorem checks (0: the hardware's); the report is the same for every value")
      ->capture_default_str()
      ->check(real_in(0, 64));  // the ranges of every --help are written [lo, hi]
  sub->add_option("--segment-ulps", args->options.segment_ulps,
                  "Also allow a chain vertex N units in the last place of its coordinates off its segment (a split "
                  "point rounded once is within 1; 0 with --segment-tol 0 demands exactness)")
      ->capture_default_str()
      ->check(real_in(0, 1e6));
  auto* disc_option = sub->get_option("--disc");
  auto* constrained_option = sub->get_option("--constrained");
  auto* engine_option = sub->get_option("--engine");
  auto* augmenter_option = sub->get_option("--augmenter");
  run = [args, min_angle, max_angle, disc_option, out_option, constrained_option, engine_option,
         augmenter_option]() {
    if (args->list_checks) {
      if (args->list_json) std::cout << verify::checks_json().dump(2) << "\n";
      else if (args->list_markdown) std::cout << verify::checks_markdown();
      else std::cout << verify::checks_text();
      return 0;
    }
    // --out given (even as ''): checked like every command's output path, exit 2 naming it.
    const bool out_given = out_option->count() > 0;
    if (!args->reproducer.empty()) {
      if (out_given) check_output_file(args->out);
      // Read through the bounded typed reader (a malformed field: FILE:LINE, exit 2), and its
      // embedded input validated as drlab mesh validates an input file, at the reproducer's
      // lines: the exact re-check (a fresh LfsIndex) is defined only on a valid PSLG.
      const verify::Reproducer r = verify::read_reproducer(args->reproducer);
      if (Diagnostics problems = engines::input_problems(r.input, r.where); !problems.empty()) {
        throw InputError(std::move(problems));
      }
      return verify::run_reproducer_command(r, args->out, std::cout, std::cerr);
    }
    if (args->input.empty() || args->prefix.empty()) {
      Diagnostics d;
      d.add("drlab verify", 0, "INPUT and MESH are required (or --reproducer FILE, or --list-checks)");
      throw InputError(std::move(d));
    }
    if (out_given) check_output_file(args->out);  // an unusable --out is exit 2 before any work
    // An invalid input (crossing segments, duplicate points, ...) is a usage error, exit 2,
    // caught by the same exact validation every subcommand applies before it starts. The
    // verifier's own geometry stays independent: this check only decides whether to run it.
    // The mesh is read on another thread while the input is read and validated (with --threads
    // other than 1): the two largest serial parts of a verify run on a coastline, independent.
    // Its errors surface where they did, after the input's and run.json's (mesh_reader below);
    // when the input is refused first, the future's destructor waits for the read and drops it.
    const unsigned threads =
        args->options.threads == 0 ? std::thread::hardware_concurrency() : args->options.threads;
    std::future<TriMesh> mesh_read;
    if (threads >= 2) {
      mesh_read = std::async(std::launch::async, [prefix = args->prefix] { return read_mesh(prefix); });
    }
    SourceMap where;
    const Pslg input = load_pslg(args->input, Deadline{}, &where);
    if (!args->augmented.empty()) (void)load_pslg(args->augmented);  // the same validation, exit 2
    // The run's own record (run.json) says which engine made the mesh, at which angle, with which
    // diametral disc, verify mode and augmented PSLG, and where its event log is: what the
    // theorem checks' hypotheses need. Options given on the command line win; setup.sources
    // says where each value came from.
    nlohmann::json sources = nlohmann::json::object();
    const auto source = [&](const char* what, const std::string& from) { sources[what] = from; };
    std::filesystem::path run_dir;
    std::string run_json = args->run_json;
    if (run_json.empty()) {
      // MESH_PREFIX inside a drlab mesh output directory: its run.json names this mesh's files.
      const std::filesystem::path prefix(args->prefix);
      const auto beside = prefix.parent_path() / "run.json";
      // A run.json there that is not a regular file (a FIFO) is refused, not skipped: read_run_json.
      if (std::filesystem::exists(beside)) {
        const nlohmann::json run = read_run_json(beside.string());
        const auto files = run.find("files");
        if (files != run.end() && files->is_object() && files->value("node", nlohmann::json()).is_string() &&
            files->at("node").get<std::string>() == prefix.filename().string() + ".node") {
          run_json = beside.string();
        }
      }
    }
    if (run_json.empty() && !args->events.empty()) {
      const auto beside = std::filesystem::path(args->events).parent_path() / "run.json";
      if (std::filesystem::exists(beside)) run_json = beside.string();
    }
    if (!run_json.empty()) {
      run_dir = std::filesystem::path(run_json).parent_path();
      const nlohmann::json run = read_run_json(run_json);
      const auto str = [](const nlohmann::json& j, const char* k) {
        const auto it = j.find(k);
        return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
      };
      const std::string engine = str(run, "engine");
      if (engine_option->count() == 0 && !engine.empty()) {
        args->options.engine = engine;
        source("engine", run_json);
      } else if (engine_option->count() > 0) {
        source("engine", "--engine");
      }
      const std::string used = args->options.engine;
      const auto& par = run.contains("parameters") && run.at("parameters").is_object() ? run.at("parameters")
                                                                                       : nlohmann::json::object();
      if (par.contains("min_angle_deg") && par.at("min_angle_deg").is_number()) {
        const double angle = par.at("min_angle_deg").get<double>();
        const bool adaptive = used.rfind("adaptive", 0) == 0 || used == "miller";
        if (adaptive && args->kappa_hat == 0) {
          args->kappa_hat = angle;
          source("kappa_hat_deg", run_json);
        }
        if (!adaptive && args->kappa == 0 && used.rfind("ruppert", 0) == 0) {
          args->kappa = angle;
          source("kappa_deg", run_json);
        }
      }
      // The replay re-derives each circumcenter's quality test (size bounds, Chew's h) and, for a
      // run that ended ok, its final state (issue #22 req 1): the run's own values.
      for (const auto& [key, field] : {std::pair<const char*, double verify::Options::*>{"max_area", &verify::Options::max_area},
                                       {"max_edge", &verify::Options::max_edge},
                                       {"h", &verify::Options::chew_h}}) {
        if (par.contains(key) && par.at(key).is_number() && par.at(key).get<double>() > 0) {
          args->options.*field = par.at(key).get<double>();
          source(key == std::string("h") ? "chew_h" : key, run_json);
        }
      }
      // Chew's h when the run chose it (--h not given: the engine's default rule): its report's.
      if (const auto er = run.find("engine_report");
          args->options.chew_h == 0 && er != run.end() && er->is_object() && er->contains("h") && er->at("h").is_number()) {
        args->options.chew_h = er->at("h").get<double>();
        source("chew_h", run_json);
      }
      if (const std::string status = str(run, "status"); !status.empty()) {
        args->options.run_status = status;
        source("run_status", run_json);
      }
      if (disc_option->count() == 0 && par.contains("disc") && par.at("disc").is_string()) {
        args->disc = par.at("disc").get<std::string>();
        source("disc", run_json);
      }
      // The verify mode of the engine's registry row (constrained for cdt, miller, chew, cgal).
      const auto g = run.find("guarantee");
      if (constrained_option->count() == 0 && g != run.end() && g->is_object() && str(*g, "verify_mode") == "constrained") {
        args->options.constrained = true;
        source("constrained", run_json);
      }
      const auto files = run.find("files");
      if (files != run.end() && files->is_object()) {
        const std::string aug = str(*files, "augmented");
        if (args->augmented.empty() && !aug.empty() && std::filesystem::exists(run_dir / aug)) {
          args->augmented = (run_dir / aug).string();
          source("augmented", run_json);
          const std::string name = str(par, "augment");
          if (augmenter_option->count() == 0 && !name.empty() && name != "none") {
            args->options.augmenter = name;
            source("augmenter", run_json);
          }
        }
        const std::string ev = str(*files, "events");
        if (args->events.empty() && !ev.empty() && std::filesystem::exists(run_dir / ev)) {
          args->events = (run_dir / ev).string();
          source("events", run_json);
        }
      }
      // A run that meshed another PSLG than its input (--domain hull, --box): the mesh is of
      // DIR/domain.poly, and verifying it against the input would report the difference as
      // defects. Say so instead (exit 2).
      const std::string domain_file = files != run.end() && files->is_object() ? str(*files, "domain") : "";
      const auto dom = run.find("domain");
      const bool changed = dom != run.end() && dom->is_object() &&
                           (str(*dom, "kind") == "hull" || dom->value("box_points_added", 0) > 0 ||
                            dom->value("hull_segments_added", 0) > 0);
      if (changed && !domain_file.empty()) {
        const auto meshed = run_dir / domain_file;
        std::error_code ec;
        if (!std::filesystem::equivalent(meshed, args->input, ec) &&
            read_bounded_text(meshed.string(), "meshed PSLG", kMaxInputBytes) !=
                read_bounded_text(args->input, "input", kMaxInputBytes)) {
          Diagnostics d;
          d.add(args->input, 0,
                "this mesh was made from " + meshed.string() + " (run.json: domain " + str(*dom, "kind") +
                    (dom->value("box_points_added", 0) > 0 ? " with a bounding box" : "") +
                    "), not from this input: verify against it: drlab verify " + meshed.string() + " " + args->prefix);
          throw InputError(std::move(d));
        }
      }
    }
    for (const auto& [flag, key] : {std::pair<const char*, const char*>{"--kappa", "kappa_deg"},
                                   {"--kappa-hat", "kappa_hat_deg"}}) {
      (void)flag;
      if (!sources.contains(key) && ((std::string(key) == "kappa_deg" && args->kappa > 0) ||
                                     (std::string(key) == "kappa_hat_deg" && args->kappa_hat > 0))) {
        sources[key] = flag;
      }
    }
    if (!args->augmented.empty() && !sources.contains("augmented")) sources["augmented"] = "--augmented";
    if (!args->events.empty() && !sources.contains("events")) sources["events"] = "--events";
    if (disc_option->count() > 0) sources["disc"] = "--disc";
    if (constrained_option->count() > 0) sources["constrained"] = "--constrained";
    args->options.sources = sources;
    args->options.disc = args->disc == "closed" ? verify::Disc::Closed : verify::Disc::Open;
    if (min_angle->count() > 0) args->options.min_angle_deg = args->min_angle;
    if (max_angle->count() > 0) args->options.max_angle_deg = args->max_angle;
    if (args->kappa_hat > 0) args->options.kappa_hat_deg = args->kappa_hat;
    if (args->kappa > 0) args->options.kappa_deg = args->kappa;
    // An empty domain (hole seeds that remove every region, no region bounded by segments) is
    // refused as drlab mesh refuses it, by the same check at the input's lines (issue 26: the
    // verifier's own "the input's domain is empty" named no line). The verifier decides
    // emptiness itself, exactly; the engines' check, which triangulates the input (a seventh of
    // verifying a coastline), runs only to name the lines once the verifier has refused it.
    const auto explain_refusal = [&]() -> std::string {
      Diagnostics empty = engines::check_domain(input, where).problems;
      return empty.empty() ? std::string() : empty.str();
    };
    return verify::run_verify_command(input, args->input, args->prefix, args->options, args->out, std::cout,
                                       std::cerr, args->augmented, args->events, explain_refusal,
                                       mesh_read.valid() ? std::function<TriMesh()>([&mesh_read] { return mesh_read.get(); })
                                                         : std::function<TriMesh()>());
  };
}

}  // namespace drlab::cli
