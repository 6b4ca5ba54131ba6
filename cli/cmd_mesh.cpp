// drlab mesh INPUT.poly --engine NAME --out DIR: runs one engine and writes DIR/mesh.node,
// DIR/mesh.ele, DIR/mesh.poly (output segments) and DIR/run.json (engine, parameters,
// counts, timings, status; the context of engine/core/envelope.h); with --augment, also
// DIR/augmented.poly, the augmented PSLG (P', S') of Chapter IV that the engine meshed.
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <set>

#include <unistd.h>  // isatty: progress by default on a terminal

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/atomic_file.h"
#include "engine/core/envelope.h"
#include "engine/core/vtu.h"
#include "engine/core/io.h"
#include "engine/core/guarantees.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/engines/domain.h"
#include "engine/engines/labels.h"
#include "engine/core/interrupt.h"
#include "engine/kernel/constructions.h"
#include "engine/state/refine_state.h"
#include "engine/inspect/pslg_metrics.h"
#include "engine/refine/events.h"
#include "verify/verify.h"

namespace drlab::cli {

namespace {

// The output-angle theorem that applies to this run (engine/core/guarantees.h), with the
// input's θ* it was evaluated at: the claim `drlab verify --min-angle/--max-angle` checks on
// an `ok` run. θ* is measured on the PSLG the engine meshes (DIR/domain.poly: with --box or
// --domain hull, not the input's).
// For chew the theorem also needs Chew's hypotheses, which the run checked on its pre-split
// input (engine_report.chew.hypotheses_hold).
double theta_star_deg(const nlohmann::json& min_input_angle) {
  return min_input_angle.is_null() ? 90.0 : min_input_angle.at("degrees").get<double>();
}

nlohmann::json guarantee_json(const engines::EngineRow& row, const engines::EngineOptions& o, double theta_deg,
                              const nlohmann::json& report) {
  const bool chew_hypotheses = report.contains("chew") && report.at("chew").value("hypotheses_hold", false);
  const AngleBounds b = guaranteed_angles(row.guarantee, o.min_angle_deg, theta_deg, chew_hypotheses);
  return {{"theorem", to_string(row.guarantee)},
          {"theta_star_deg", theta_deg},
          {"min_angle_deg", b.min_deg ? nlohmann::json(*b.min_deg) : nlohmann::json(nullptr)},
          {"max_angle_deg", b.max_deg ? nlohmann::json(*b.max_deg) : nlohmann::json(nullptr)},
          {"why", b.why},
          {"verify_mode", row.output == engines::OutputKind::ConstrainedDelaunay ? "constrained" : "conforming"}};
}

// A setting the engine's theorem does not cover (README, "Choosing an engine"): κ used by the
// engine (not cdt's or chew's), and no output-angle theorem for this κ at the input's θ* --
// so nothing promises that the run ends before its budget, nor the angles it ends with.
// Returns the warning, empty when the theorem covers the setting.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string hopeless_warning(const engines::EngineRow& row, double kappa_deg, double theta_deg) {
  if (row.min_angle == engines::MinAngleMeaning::Unused || kappa_deg <= 0) return {};
  const AngleBounds b = guaranteed_angles(row.guarantee, kappa_deg, theta_deg);
  if (b.min_deg) return {};
  const double ruppert_max = guarantees::ruppert_kappa_max_deg(), adaptive_max = guarantees::adaptive_kappa_max_deg();
  std::string w = "warning: --min-angle " + num(kappa_deg) + " with engine " + std::string(row.name) +
                  " on an input with theta* = " + num(theta_deg) + " deg: no theorem covers it (" +
                  std::string(to_string(row.guarantee)) + " guarantee: " + b.why +
                  "), so the run may refine until a budget or the precision floor ends it. ";
  if (kappa_deg <= adaptive_max) {
    const double bound = *guaranteed_angles(AngleGuarantee::Adaptive, kappa_deg, theta_deg).min_deg;
    w += "Engine adaptive-shells has one for every theta*: it terminates for kappa-hat <= " + num(adaptive_max) +
         " deg with no angle below min(kappa-hat, arctan(sin theta*/(2 - cos theta*))) = " + num(bound) +
         " deg here (section 5.5)";
  } else {
    w += "No engine has a theorem for kappa above " + num(adaptive_max) +
         " deg: adaptive-shells terminates for kappa-hat <= " + num(adaptive_max) + " deg (any theta*), " +
         "ruppert for kappa <= " + num(ruppert_max) + " deg (theta* >= 60 deg)";
  }
  return w + "; --strict makes this an error (exit 2).";
}

// The output's smallest and largest angles and its vertices by kind, for engines whose report
// lacks them (cdt, cgal: no vertex record), so every run.json has both (docs/run-json.md):
// the angles as the refinement engines compute them, the kinds `input` (the meshed PSLG's
// points) and `steiner` (every other vertex; the operation that made it is unknown: null).
void complete_report(nlohmann::json& report, const Pslg& meshed, const TriMesh& mesh) {
  if (!report.contains("angles_deg")) {
    kernel::AngleBound lo(kernel::kPi), hi(0);
    for (const auto& t : mesh.triangles) {
      const Point2 q[3] = {mesh.points[t.v[0]], mesh.points[t.v[1]], mesh.points[t.v[2]]};
      for (int i = 0; i < 3; ++i) {
        const Point2 &a = q[i], &b = q[(i + 1) % 3], &c = q[(i + 2) % 3];
        if (kernel::compare_angle(a, b, c, lo) < 0) lo = kernel::AngleBound(kernel::angle_at(a, b, c));
        if (kernel::compare_angle(a, b, c, hi) > 0) hi = kernel::AngleBound(kernel::angle_at(a, b, c));
      }
    }
    report["angles_deg"] = mesh.triangles.empty() ? nlohmann::json(nullptr)
                                                  : nlohmann::json{{"min", kernel::degrees(lo.radians)},
                                                                   {"max", kernel::degrees(hi.radians)}};
  }
  if (!report.contains("counts_by_kind")) {
    std::set<std::pair<double, double>> input;
    for (const Point2& p : meshed.points) input.emplace(p.x, p.y);
    std::size_t at_input = 0;
    for (const Point2& p : mesh.points) at_input += input.count({p.x, p.y});
    nlohmann::json kinds = nlohmann::json::object();
    for (const auto& k : state::kVertexKindNames) kinds[std::string(k.name)] = nullptr;
    kinds["input"] = at_input;
    kinds["steiner"] = mesh.points.size() - at_input;
    report["counts_by_kind"] = kinds;
  }
}

// Every file drlab mesh may write into DIR: the directory is this run's alone (StagedOutput).
const std::vector<std::string> kMeshOutputs = {"mesh.node",   "mesh.ele",     "mesh.poly", "domain.poly",
                                               "augmented.poly", "events.jsonl", "mesh.vtu", "run.json"};

// docs/run-json.md. Version 2: the provenance block became the envelope's `context`.
constexpr const char* kRunSchema = "drlab.run/2";

struct MeshArgs {
  std::string input;
  std::string out;
  std::string engine = "cdt";   // a row name of the registry (CLI11 checks it)
  bool engine_given = false;    // --engine on the command line (else a note says cdt refines nothing)
  std::string augment = "none"; // a name of engines::kAugmenterNames
  std::string disc = "open";    // a name of kernel::kDiametralDiscNames
  std::string domain = "regions";  // a name of engines::kDomainKindNames
  bool convex_hull = false;        // the older spelling of --domain hull
  engines::EngineOptions options;
  bool quiet = false;
  bool events = false;
  bool vtu = false;
  bool progress = false;
  bool strict = false;
  std::uint64_t max_events_bytes = kDefaultMaxEventsBytes;
};
}  // namespace

namespace {

nlohmann::json parameters_json(const MeshArgs& args, double time_limit_s) {
  const auto& o = args.options;
  return {{"whole_hull", o.whole_hull},
          {"domain", name_of(engines::kDomainKindNames, o.domain.kind)},
          {"box_margin", o.domain.box_margin},
          {"min_angle_deg", o.min_angle_deg},
          {"max_area", o.max_area},
          {"max_edge", o.max_edge},
          {"h", o.h},
          {"order", o.order},
          {"split_one_encroached", o.split_one_encroached},
          {"miller_split", o.miller_split},
          {"shell_unit", o.shell_unit},
          {"augment_unit", o.augment_unit},
          {"max_steiner", o.max_steiner},
          {"time_limit_s", time_limit_s},
          {"max_events_bytes", args.max_events_bytes},
          {"seed", o.seed},
          {"augment", to_string(o.augment)},
          {"disc", name_of(kernel::kDiametralDiscNames, o.disc)},
          {"events", args.events}};
}

// The time budget ran out before the engine could start (reading or validating a large
// input): run.json says budget-exhausted and which phase, and there is no mesh (README,
// "The contract"; docs/run-json.md).
int write_unstarted_run(const MeshArgs& args, const engines::EngineRow& row, const TimeBudgetExceeded& e,
                        double time_limit_s) {
  StagedOutput out(args.out, kMeshOutputs);
  nlohmann::json run_json = envelope(kRunSchema);
  run_json.update({
      {"engine", row.name},
      {"input", args.input},
      {"parameters", parameters_json(args, time_limit_s)},
      {"status", to_string(RunStatus::BudgetExhausted)},
      {"guarantee", nullptr},
      {"counts", nullptr},
      {"timings_s", {{"load_and_validate", e.elapsed_s()}}},
      {"peak_rss_bytes", peak_rss_bytes()},
      {"engine_report",
       {{"status_detail", "time limit of " + format_double(time_limit_s) + " s reached in the " + e.phase() +
                              " phase, before the engine started; no mesh was made"},
        {"phase", e.phase()}}},
      {"files", {{"node", nullptr}, {"ele", nullptr}, {"poly", nullptr}, {"events", nullptr}}},
  });
  write_json(out.staged("run.json"), run_json);
  out.commit({"run.json"});
  if (!args.quiet) std::cout << row.name << ": budget-exhausted in the " << e.phase() << " phase -> " << args.out << '\n';
  return kExitOk;
}

// SIGINT or SIGTERM came before the engine started (while the input was read): run.json says
// interrupted, there is no mesh, exit 130.
int write_interrupted_before_engine(const MeshArgs& args, const engines::EngineRow& row, double time_limit_s) {
  StagedOutput out(args.out, kMeshOutputs);
  nlohmann::json run_json = envelope(kRunSchema);
  run_json.update({
      {"engine", row.name},
      {"input", args.input},
      {"parameters", parameters_json(args, time_limit_s)},
      {"status", to_string(RunStatus::Interrupted)},
      {"guarantee", nullptr},
      {"counts", nullptr},
      {"timings_s", {{"load_and_validate", std::chrono::duration<double>(std::chrono::steady_clock::now() - program_start()).count()}}},
      {"peak_rss_bytes", peak_rss_bytes()},
      {"engine_report",
       {{"status_detail", "interrupted by signal " + std::to_string(interrupt_signal()) +
                              " before the engine started; no mesh was made"}}},
      {"files", {{"node", nullptr}, {"ele", nullptr}, {"poly", nullptr}, {"events", nullptr}}},
  });
  write_json(out.staged("run.json"), run_json);
  out.commit({"run.json"});
  std::cerr << "drlab mesh: interrupted before the engine started; run.json written -> " << args.out << '\n';
  return kExitInterrupted;
}

// A reference peer's output is compared against, so run.json says whether the exact
// verifier accepts it, in the row's verify mode (the status stays what the peer reported).
nlohmann::json verify_peer_output(const engines::EngineRow& row, const Pslg& meshed, const TriMesh& mesh) {
  verify::Options vo;
  vo.constrained = row.output == engines::OutputKind::ConstrainedDelaunay;
  const verify::Report report = verify::verify_mesh(meshed, mesh, vo);
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& c : report.checks) {
    if (!c.passed) failed.push_back(c.name);
  }
  return {{"verifies", report.passed()}, {"failed_checks", failed}};
}

// verify_peer_output within `seconds` (issue 26: the check ran 18 s past --time-limit 5), in a
// child process killed at the deadline, as the peer itself is (cgal_engine.cpp): the verifier
// has no budget of its own and cannot return a partial verdict, so an unfinished check is
// reported as not made ("verifies": null), never guessed.
nlohmann::json bounded_peer_check(const engines::EngineRow& row, const Pslg& meshed, const TriMesh& mesh, double seconds) {
  if (auto j = json_within(seconds, [&] { return verify_peer_output(row, meshed, mesh); })) return *j;
  return {{"verifies", nullptr},
          {"failed_checks", nullptr},
          {"not_checked", "the exact check of the peer's output did not finish within the command's time limit"}};
}

int run_mesh(MeshArgs& args) {
  auto& o = args.options;
  const double time_limit_s = o.time_limit_s;
  const Deadline deadline(program_start(), time_limit_s);
  o.engine = engines::engine_id(args.engine);  // CLI11 checked the names
  o.augment = engines::parse_augmenter(args.augment);
  o.disc = *parse_name(kernel::kDiametralDiscNames, args.disc);
  o.domain.kind = args.convex_hull ? engines::DomainKind::Hull : *parse_name(engines::kDomainKindNames, args.domain);
  const engines::EngineRow& row = engines::engine_row(o.engine);
  // Usage problems first: nothing is read or written for a command that cannot run.
  if (args.events && !row.event_log) {
    std::cerr << "drlab mesh: engine " << row.name << " has no event log (--events is for the refinement engines)\n";
    return kExitBadInput;
  }
  if (o.engine != engines::EngineId::Miller && o.miller_split != "shells") {
    std::cerr << "drlab mesh: --miller-split is for engine miller (the other engines' split policies are fixed by "
                 "their rows: drlab engines); nothing written\n";
    return kExitBadInput;
  }
  // --shell-unit is for the engines that split on shells (split_shells.h), never silent: elsewhere
  // it would change nothing, so it is refused.
  const bool shells = o.engine == engines::EngineId::RuppertShells || o.engine == engines::EngineId::AdaptiveShells ||
                      (o.engine == engines::EngineId::Miller && o.miller_split == "shells");
  if (o.shell_unit != 1 && !shells) {
    std::cerr << "drlab mesh: --shell-unit is for the engines that split on shells (ruppert-shells, adaptive-shells, "
                 "miller with --miller-split shells); nothing written\n";
    return kExitBadInput;
  }
  if (o.augment_unit != 1 && o.augment != engines::Augmenter::Bra && o.augment != engines::Augmenter::BraAll) {
    std::cerr << "drlab mesh: --augment-unit is for --augment bra or bra-all (fsa's distance 2l/(1 + sqrt 13) has no "
                 "unit); nothing written\n";
    return kExitBadInput;
  }
  if (o.engine == engines::EngineId::Cgal && o.max_area > 0) {
    std::cerr << "drlab mesh: --max-area is not supported by engine cgal (CGAL's size bound is on edge length: "
                 "use --max-edge); nothing written\n";
    return kExitBadInput;
  }
  // SIGINT/SIGTERM from here on end the run at its next step (engine/core/interrupt.h).
  install_interrupt_handlers();
  const auto t0 = std::chrono::steady_clock::now();
  Pslg input;
  std::array<std::size_t, 3> input_counts{};  // points, segments, holes of the input as read
  // The PSLG the engine meshes (the domain choice applied, engine/engines/domain.h), checked
  // for an empty domain before anything is written: that is an input error, exit 2.
  engines::MeshedPslg meshed;
  engines::DomainCheck domain_check;
  try {
    SourceMap where;
    input = load_pslg(args.input, deadline, &where);
    input_counts = {input.points.size(), input.segments.size(), input.holes.size()};
    meshed = engines::meshed_pslg(std::move(input), o.domain);  // one copy of the input, not two
    domain_check = engines::check_domain(meshed.pslg, where);
    if (!domain_check.problems.empty()) throw InputError(domain_check.problems);
    if (deadline.expired()) throw TimeBudgetExceeded("validate", deadline.elapsed_s());
  } catch (const TimeBudgetExceeded& e) {
    return write_unstarted_run(args, row, e, time_limit_s);
  }
  meshed.report["segments_outside_domain"] = domain_check.segments_outside_domain;
  const double theta_deg = theta_star_deg(inspect::pslg_min_input_angle(meshed.pslg));
  nlohmann::json warnings = nlohmann::json::array();
  if (const std::string w = hopeless_warning(row, o.min_angle_deg, theta_deg); !w.empty()) {
    if (args.strict) {
      std::cerr << "drlab mesh: " << w.substr(std::string("warning: ").size()) << " (--strict: nothing written)\n";
      return kExitBadInput;
    }
    if (!args.quiet) std::cerr << "drlab mesh: " << w << '\n';
    warnings.push_back(w);
  }
  if (interrupt_requested()) return write_interrupted_before_engine(args, row, time_limit_s);
  const double t_load = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Every file goes to a staging directory inside --out and is renamed into place only when
  // all of them are complete: an unusable --out fails here (exit 2) before the engine runs,
  // and a full disk later leaves --out as it was.
  StagedOutput out(args.out, kMeshOutputs);
  // The writer thread of the event log (engine/refine/events.h) writes into the atomic
  // file's stream through the log's size budget.
  std::optional<AtomicFile> events;
  std::optional<refine::EventLogBudget> events_budget;
  std::optional<std::ostream> events_stream;
  if (args.events) {
    events.emplace(out.staged("events.jsonl"));
    events_budget.emplace(events->stream(), args.max_events_bytes);
    events_stream.emplace(&*events_budget);
    o.events = &*events_stream;
  }
  if (args.progress || (!args.quiet && ::isatty(STDERR_FILENO) == 1)) o.progress = &std::cerr;
  // The engine gets the time that is left of the command's budget.
  o.time_limit_s = deadline.remaining_s();
  const auto t1 = std::chrono::steady_clock::now();
  // meshed.pslg has the domain choice applied already: the engine meshes it as it is.
  engines::EngineOptions engine_options = o;
  engine_options.domain = engines::DomainSpec{};
  // check_domain's triangulation, not built twice; except where the engine meshes another PSLG
  // (cdt after an augmenter meshes the augmented one) or builds its own (the cgal peer).
  if ((o.augment == engines::Augmenter::None || row.event_log) && row.id != engines::EngineId::Cgal) {
    engine_options.prebuilt_cdt = std::move(domain_check.cdt);
  }
  engines::EngineRun result = engines::run_engine(meshed.pslg, engine_options);
  const double t_engine = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  o.time_limit_s = time_limit_s;
  // A signal during the run: the refinement engines stopped at their next step (status
  // interrupted); an engine that does not poll (cdt, an augmenter, or cgal's peer, which was
  // asked to stop too) is recorded as interrupted as well, its mesh whatever it returned.
  const bool interrupted = interrupt_requested();
  if (interrupted && result.status != RunStatus::Interrupted) {
    result.report["status_detail_before_interrupt"] = result.report.value("status_detail", "");
    result.report["status_detail"] = "interrupted by signal " + std::to_string(interrupt_signal()) + " (the engine had "
                                     "ended " + std::string(to_string(result.status)) + ")";
    result.status = RunStatus::Interrupted;
  }
  complete_report(result.report, meshed.pslg, result.mesh);
  // Triangle's conventions: the input's attributes and markers on the output's vertices.
  engines::carry_input_labels(meshed.pslg, result.mesh);
  nlohmann::json events_json = nullptr;
  if (events) {
    events_stream->flush();
    events_budget->finish();
    events->commit();
    events_json = {{"bytes", events_budget->bytes()},
                   {"events", events_budget->lines()},
                   {"truncated", events_budget->exhausted()},
                   {"max_events_bytes", args.max_events_bytes}};
  }
  nlohmann::json peer_check = nullptr;
  double t_verify = 0;
  if (row.id == engines::EngineId::Cgal && result.status != RunStatus::PeerFailed) {
    const auto tv = std::chrono::steady_clock::now();
    peer_check = bounded_peer_check(row, meshed.pslg, result.mesh, deadline.remaining_s());
    t_verify = std::chrono::duration<double>(std::chrono::steady_clock::now() - tv).count();
  }
  // The header names the input only, so that `drlab replay` reproduces the files exactly.
  const std::string header = "drlab mesh of " + std::filesystem::path(args.input).filename().string();
  const auto t2 = std::chrono::steady_clock::now();
  write_mesh(out.staged("mesh"), result.mesh, header);
  write_poly(out.staged("domain.poly"), meshed.pslg, "drlab mesh: the PSLG meshed (" +
                                                         std::string(name_of(engines::kDomainKindNames, o.domain.kind)) +
                                                         " domain) of " + std::filesystem::path(args.input).filename().string());
  // With an augmenter, the augmented PSLG (P', S') the engine meshed (engine/engines/augment.h:
  // the same plan the engine computes from the same domain PSLG, so the same points), for the
  // Chapter IV checks (`drlab verify --augmented`, `drlab lfs --augmented`).
  const bool augmented = o.augment != engines::Augmenter::None;
  if (augmented) {
    write_poly(out.staged("augmented.poly"),
               engines::augmented_pslg(meshed.pslg, engines::plan_augmentation(meshed.pslg, o.augment, o.augment_unit)),
               "drlab mesh: the augmented PSLG (" + std::string(engines::to_string(o.augment)) + ", Chapter IV) of " +
                   std::filesystem::path(args.input).filename().string());
  }
  if (args.vtu) {
    // For ParaView / meshio: per-triangle minimum angle, per-vertex kind (engine/core/vtu.h);
    // engines without a vertex record: the input's points, then Steiner points.
    std::vector<std::string> kinds(result.vertex_kinds.begin(), result.vertex_kinds.end());
    if (kinds.empty()) {
      for (std::size_t i = 0; i < result.mesh.points.size(); ++i) {
        kinds.emplace_back(i < meshed.pslg.points.size() ? "input" : "steiner");
      }
    }
    write_file_atomically(out.staged("mesh.vtu"), [&](std::ostream& os) { write_vtu(os, result.mesh, kinds); });
  }
  const double t_write = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
  nlohmann::json timings = {{"load_and_validate", t_load}, {"engine", t_engine}, {"write", t_write}};
  if (!peer_check.is_null()) timings["verify_peer_output"] = t_verify;
  nlohmann::json run_json = envelope(kRunSchema);
  run_json.update({
      {"engine", row.name},
      {"input", args.input},
      {"parameters", parameters_json(args, time_limit_s)},
      {"status", to_string(result.status)},
      {"domain", meshed.report},
      {"guarantee", guarantee_json(row, o, theta_deg, result.report)},
      {"warnings", warnings},
      {"counts",
       {{"input_points", input_counts[0]},
        {"input_segments", input_counts[1]},
        {"holes", input_counts[2]},
        {"output_vertices", result.mesh.points.size()},
        {"output_triangles", result.mesh.triangles.size()},
        {"output_segments", result.mesh.segments.size()}}},
      {"timings_s", timings},
      {"peak_rss_bytes", peak_rss_bytes()},
      {"engine_report", result.report},
      {"files",
       {{"node", "mesh.node"}, {"ele", "mesh.ele"}, {"poly", "mesh.poly"}, {"domain", "domain.poly"},
        {"augmented", augmented ? nlohmann::json("augmented.poly") : nlohmann::json(nullptr)},
        {"events", args.events ? nlohmann::json("events.jsonl") : nlohmann::json(nullptr)},
        {"vtu", args.vtu ? nlohmann::json("mesh.vtu") : nlohmann::json(nullptr)}}},
  });
  if (!events_json.is_null()) run_json["events_log"] = events_json;
  if (!peer_check.is_null()) {
    run_json["peer_output_verifies"] = peer_check.at("verifies");
    run_json["peer_output_failed_checks"] = peer_check.at("failed_checks");
    if (peer_check.contains("not_checked")) run_json["peer_output_not_checked"] = peer_check.at("not_checked");
  }
  write_json(out.staged("run.json"), run_json);
  std::vector<std::string> files = {"mesh.node", "mesh.ele", "mesh.poly", "domain.poly"};
  if (augmented) files.push_back("augmented.poly");
  if (args.events) files.push_back("events.jsonl");
  if (args.vtu) files.push_back("mesh.vtu");
  files.push_back("run.json");
  out.commit(files);
  if (!args.quiet) {
    std::cout << row.name << ": " << result.status << ", " << result.mesh.points.size() << " vertices, "
              << result.mesh.triangles.size() << " triangles -> " << args.out << '\n';
    if (!args.engine_given) {
      std::cerr << "drlab mesh: note: the default engine, cdt, adds no point (the constrained Delaunay triangulation "
                   "of the input); to refine: --engine adaptive-shells --min-angle 25 (README, Choosing an engine)\n";
    }
  }
  // A signal that came while the files were written is honoured now that they are complete.
  if (interrupted || interrupt_requested()) {
    std::cerr << "drlab mesh: interrupted; the mesh so far and run.json are in " << args.out << '\n';
    return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace

void add_mesh_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("mesh", "Mesh a PSLG with one engine; writes DIR/mesh.{node,ele,poly} and DIR/run.json");
  auto args = std::make_shared<MeshArgs>();
  std::string engines_help = "Engine (drlab engines lists them with their policies and guarantees):";
  std::vector<std::string> names;
  for (const auto& e : engines::engine_registry()) {
    engines_help += "\n  " + std::string(e.name) + " (" + std::string(e.section) + "): " + std::string(e.description);
    names.emplace_back(e.name);
  }
  sub->add_option("input", args->input, "Input .poly or .node file")->required()->check(CLI::ExistingFile);
  sub->add_option("--engine", args->engine, engines_help)
      ->capture_default_str()
      ->check(CLI::IsMember(names))
      ->each([args](const std::string&) { args->engine_given = true; });
  sub->add_option("--out", args->out, "Output directory (created if missing)")->required();
  sub->add_flag("--whole-hull", args->options.whole_hull,
                "Write every triangle of the convex hull, not only the domain");
  sub->add_option("--domain", args->domain,
                  "What is meshed: regions (Triangle's: what segments enclose, minus hole seeds' regions) or hull "
                  "(the thesis's Ω: the convex hull, its boundary made segments, hole seeds ignored); "
                  "DIR/domain.poly is the PSLG meshed")
      ->capture_default_str()
      ->check(CLI::IsMember({"regions", "hull"}));
  sub->add_flag("--convex-hull", args->convex_hull, "The same as --domain hull");
  sub->add_option("--box", args->options.domain.box_margin,
                  "Surround the input by a rectangle first, MARGIN times the larger side of its bounding box away "
                  "(as the generators' box; Figure 30's Lake Superior); 0: none")
      ->check(real_in(0, 1000));
  auto& o = args->options;
  sub->add_option("--min-angle", o.min_angle_deg, "κ in degrees (κ̂ for the adaptive engines)")
      ->capture_default_str()
      ->check(real_in(0, kMaxMinAngleDeg));
  sub->add_option("--max-area", o.max_area, "Also attack triangles with area above A (0: no bound)")
      ->check(real_in(0, std::numeric_limits<double>::max()));
  sub->add_option("--max-edge", o.max_edge, "Also attack triangles with an edge longer than L (0: no bound)")
      ->check(real_in(0, std::numeric_limits<double>::max()));
  sub->add_option("--h", o.h, "chew: the uniform size h (default: the shortest input segment)")
      ->check(real_in(0, std::numeric_limits<double>::max()));
  sub->add_option("--order", o.order, "Queue of bad triangles (the thesis leaves the order free): fifo (default: the order they became "
                 "bad), shortest-edge (Triangle 1.6's: the shortest shortest edge first, by half-powers of two, first "
                 "in first out within), lifo, worst-first (smallest angle first)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fifo", "lifo", "worst-first", "shortest-edge"}));
  sub->add_flag("--split-one", o.split_one_encroached,
                "When a circumcenter encroaches several segments, split only the first (default: all, as Ruppert)");
  sub->add_option("--miller-split", o.miller_split,
                  "miller: where (CONFORMALITY') splits a segment: shells (section 6.1's off-center shells, which "
                  "integrate the augmenting Assumption 5.4.1 asks for) or midpoint (as section 6.2 states it, for "
                  "inputs that conform to Assumption 5.4.1 already: Theorem 6.2.3's runs)")
      ->capture_default_str()
      ->check(CLI::IsMember({"shells", "midpoint"}));
  sub->add_option("--shell-unit", o.shell_unit,
                  "Shell engines: split on shells at distances U 2^k from the input endpoint instead of section 4.1's "
                  "absolute 2^k (default 1). An exactness option: with U the common length unit of an input whose "
                  "segments have lengths U 2^j (pythagorean-fans: its sidecar's properties.shell_unit) every shell "
                  "point is exact and Assumption 6.1.1 holds (docs/exact-inputs.md)")
      ->capture_default_str()
      ->check(real_in(std::numeric_limits<double>::min(), std::numeric_limits<double>::max()));
  sub->add_option("--augment-unit", o.augment_unit,
                  "With --augment bra or bra-all: augmenting pieces of length U 2^k (the largest <= 0.4 |x - y|) "
                  "instead of absolute 2^k (default 1; still Algorithms 1-2, gamma 5). An exactness option: with U the "
                  "common length unit of the input (pythagorean-fans: its sidecar's properties.shell_unit) the points "
                  "are exact and the augmented PSLG keeps Assumption 5.4.1 (docs/exact-inputs.md)")
      ->capture_default_str()
      ->check(real_in(std::numeric_limits<double>::min(), std::numeric_limits<double>::max()));
  sub->add_option("--max-steiner", o.max_steiner, "Budget: stop with budget-exhausted after N Steiner points")
      ->capture_default_str()
      ->transform(count_in(kMaxSteinerLimit));
  sub->add_option("--time-limit", o.time_limit_s,
                  "Budget: the whole command (reading, validating, meshing) ends within S seconds, the run with "
                  "budget-exhausted (peer-failed for a peer that overruns)")
      ->capture_default_str()
      ->check(real_in(0, kMaxTimeLimitS));
  sub->add_option("--max-events-bytes", args->max_events_bytes,
                  "Budget of the event log: past N bytes it is cut after the last whole event and ends with a "
                  "{\"truncated\":true,...} line (docs/events.md)")
      ->capture_default_str()
      ->transform(count_in(kMaxEventsBytesLimit));
  sub->add_option("--peer-memory", o.peer_memory_bytes,
                  "cgal: the peer's child process may grow its address space by at most N bytes (RLIMIT_AS); "
                  "beyond it the run ends peer-failed")
      ->capture_default_str()
      ->transform(count_in(kMaxEventsBytesLimit));
  std::vector<std::string> augmenters;
  for (const auto& a : engines::kAugmenterNames) augmenters.emplace_back(a.name);
  sub->add_option("--augment", args->augment,
                  "Chapter IV preprocessing augmenter: none, bra (Alg. 1), bra-all (Alg. 2), fsa (Alg. 3), fsa-all (Alg. 4)")
      ->capture_default_str()
      ->check(CLI::IsMember(augmenters));
  sub->add_option("--disc", args->disc,
                  "What encroaches a segment: a point in its open diametral disc (the thesis's, section 2.3) or in "
                  "its closed one (Triangle's and CGAL's); refinement engines only")
      ->capture_default_str()
      ->check(CLI::IsMember({"open", "closed"}));
  sub->add_option("--seed", o.seed, "Recorded in run.json (the engines are deterministic)")->check(uint64_digits());
  sub->add_flag("--events", args->events, "Write DIR/events.jsonl: one JSON object per operation (docs/events.md)");
  sub->add_flag("--vtu", args->vtu,
                "Also write DIR/mesh.vtu (VTK XML, for ParaView and meshio): per-triangle min_angle_deg, per-vertex "
                "vertex_kind (codes in the file's comment and docs/run-json.md)");
  sub->add_flag("--strict", args->strict,
                "Refuse (exit 2, nothing written) a --min-angle that no theorem of the engine covers at the input's "
                "theta* (without it: one warning on stderr, also in run.json's warnings)");
  sub->add_flag("--quiet", args->quiet, "Print nothing on success, warnings included (they stay in run.json), and no "
                                        "progress unless --progress");
  sub->add_flag("--progress", args->progress,
                "Print a progress line to stderr about every second of refinement (default: when stderr is a "
                "terminal and not --quiet)");
  sub->footer("Exit status: 0 a run.json was written (its status says how the run ended: ok, budget-exhausted, "
              "precision-floor, peer-failed); 2 bad input, option or --out, a --out holding files that are not this "
              "command's, or with --strict a setting no theorem covers (nothing written); 3 internal error; 130 "
              "interrupted by SIGINT or SIGTERM (run.json says interrupted, the mesh so far is written).");
  run = [args]() { return run_mesh(*args); };
}

}  // namespace drlab::cli
