// drlab mesh INPUT.poly --engine NAME --out DIR: runs one engine and writes DIR/mesh.node,
// DIR/mesh.ele, DIR/mesh.poly (output segments) and DIR/run.json (engine, parameters,
// counts, timings, status; the context of engine/core/envelope.h).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

#include <unistd.h>  // isatty: progress by default on a terminal

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/atomic_file.h"
#include "engine/core/envelope.h"
#include "engine/core/io.h"
#include "engine/core/guarantees.h"
#include "engine/engines/engine.h"
#include "engine/engines/registry.h"
#include "engine/kernel/hull.h"
#include "engine/inspect/pslg_metrics.h"

namespace drlab::cli {

namespace {

// The output-angle theorem that applies to this run (engine/core/guarantees.h), with the
// input's θ* it was evaluated at: the claim `drlab verify --min-angle/--max-angle` checks on
// an `ok` run. θ* is measured on the PSLG the engine meshes (with --convex-hull, the closed
// hull's).
nlohmann::json guarantee_json(const engines::EngineRow& row, const engines::EngineOptions& o, const Pslg& input) {
  const Pslg meshed = o.convex_hull ? kernel::close_convex_hull(input).pslg : input;
  const nlohmann::json theta = inspect::pslg_info(meshed).at("min_input_angle");
  const double theta_deg = theta.is_null() ? 90.0 : theta.at("degrees").get<double>();
  const AngleBounds b = guaranteed_angles(row.guarantee, o.min_angle_deg, theta_deg);
  return {{"theorem", to_string(row.guarantee)},
          {"theta_star_deg", theta_deg},
          {"min_angle_deg", b.min_deg ? nlohmann::json(*b.min_deg) : nlohmann::json(nullptr)},
          {"max_angle_deg", b.max_deg ? nlohmann::json(*b.max_deg) : nlohmann::json(nullptr)},
          {"why", b.why},
          {"verify_mode", row.output == engines::OutputKind::ConstrainedDelaunay ? "constrained" : "conforming"}};
}

// docs/run-json.md. Version 2: the provenance block became the envelope's `context`.
constexpr const char* kRunSchema = "drlab.run/2";

struct MeshArgs {
  std::string input;
  std::string out;
  std::string engine = "cdt";   // a row name of the registry (CLI11 checks it)
  std::string augment = "none"; // a name of engines::kAugmenterNames
  std::string disc = "open";    // a name of kernel::kDiametralDiscNames
  engines::EngineOptions options;
  bool quiet = false;
  bool events = false;
  bool progress = false;
};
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
  sub->add_option("--engine", args->engine, engines_help)->capture_default_str()->check(CLI::IsMember(names));
  sub->add_option("--out", args->out, "Output directory (created if missing)")->required();
  sub->add_flag("--whole-hull", args->options.whole_hull,
                "Write every triangle of the convex hull, not only the domain");
  sub->add_flag("--convex-hull", args->options.convex_hull,
                "Mesh the convex hull: its boundary edges become segments (marker 1), as the thesis assumes "
                "(Assumption 2.2.1(d)) and Triangle's -c does");
  auto& o = args->options;
  sub->add_option("--min-angle", o.min_angle_deg, "κ in degrees (κ̂ for the adaptive engines)")->capture_default_str();
  sub->add_option("--max-area", o.max_area, "Also attack triangles with area above A (0: no bound)");
  sub->add_option("--max-edge", o.max_edge, "Also attack triangles with an edge longer than L (0: no bound)");
  sub->add_option("--h", o.h, "chew: the uniform size h (default: the shortest input segment)");
  sub->add_option("--order", o.order, "Queue of bad triangles: fifo (default, Triangle-like), lifo, worst-first")
      ->capture_default_str();
  sub->add_flag("--split-one", o.split_one_encroached,
                "When a circumcenter encroaches several segments, split only the first (default: all, as Ruppert)");
  sub->add_option("--max-steiner", o.max_steiner, "Budget: stop with budget-exhausted after N Steiner points")
      ->capture_default_str();
  sub->add_option("--time-limit", o.time_limit_s, "Budget: stop with budget-exhausted after S seconds")
      ->capture_default_str();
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
  sub->add_option("--seed", o.seed, "Recorded in run.json (the engines are deterministic)");
  sub->add_flag("--events", args->events, "Write DIR/events.jsonl: one JSON object per operation (docs/events.md)");
  sub->add_flag("--quiet", args->quiet, "Print nothing on success (and no progress unless --progress)");
  sub->add_flag("--progress", args->progress,
                "Print a progress line to stderr about every second of refinement (default: when stderr is a "
                "terminal and not --quiet)");
  run = [args]() {
    const auto& o = args->options;
    const auto t0 = std::chrono::steady_clock::now();
    const Pslg input = load_pslg(args->input);
    const double t_load = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    args->options.engine = engines::engine_id(args->engine);  // CLI11 checked the names
    args->options.augment = engines::parse_augmenter(args->augment);
    args->options.disc = *parse_name(kernel::kDiametralDiscNames, args->disc);
    const engines::EngineRow& row = engines::engine_row(o.engine);
    if (args->events && !row.event_log) {
      std::cerr << "drlab mesh: engine " << row.name << " has no event log (--events is for the refinement engines)\n";
      return kExitBadInput;
    }
    std::filesystem::create_directories(args->out);
    const std::string events_path = (std::filesystem::path(args->out) / "events.jsonl").string();
    // The writer thread of the event log (engine/refine/events.h) writes into the atomic
    // file's stream; the log appears under its name only once the run has ended and every
    // line is written, so a crashed or failed run leaves no partial events.jsonl.
    std::optional<AtomicFile> events;
    if (args->events) {
      events.emplace(events_path);
      args->options.events = &events->stream();
    }
    if (args->progress || (!args->quiet && ::isatty(STDERR_FILENO) == 1)) args->options.progress = &std::cerr;
    const auto t1 = std::chrono::steady_clock::now();
    engines::EngineRun result = engines::run_engine(input, args->options);
    const double t_engine = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (events) events->commit();
    const std::string prefix = (std::filesystem::path(args->out) / "mesh").string();
    // The header names the input only, so that `drlab replay` reproduces the files exactly.
    const std::string header = "drlab mesh of " + std::filesystem::path(args->input).filename().string();
    const auto t2 = std::chrono::steady_clock::now();
    write_mesh(prefix, result.mesh, header);
    const double t_write = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
    nlohmann::json run_json = envelope(kRunSchema);
    run_json.update({
        {"engine", row.name},
        {"input", args->input},
        {"parameters",
         {{"whole_hull", o.whole_hull},
          {"convex_hull", o.convex_hull},
          {"min_angle_deg", o.min_angle_deg},
          {"max_area", o.max_area},
          {"max_edge", o.max_edge},
          {"h", o.h},
          {"order", o.order},
          {"split_one_encroached", o.split_one_encroached},
          {"max_steiner", o.max_steiner},
          {"time_limit_s", o.time_limit_s},
          {"seed", o.seed},
          {"augment", to_string(o.augment)},
          {"disc", name_of(kernel::kDiametralDiscNames, o.disc)},
          {"events", args->events}}},
        {"status", to_string(result.status)},
        {"guarantee", guarantee_json(row, o, input)},
        {"counts",
         {{"input_points", input.points.size()},
          {"input_segments", input.segments.size()},
          {"holes", input.holes.size()},
          {"output_vertices", result.mesh.points.size()},
          {"output_triangles", result.mesh.triangles.size()},
          {"output_segments", result.mesh.segments.size()}}},
        {"timings_s", {{"load_and_validate", t_load}, {"engine", t_engine}, {"write", t_write}}},
        {"peak_rss_bytes", peak_rss_bytes()},
        {"engine_report", result.report},
        {"files",
         {{"node", "mesh.node"}, {"ele", "mesh.ele"}, {"poly", "mesh.poly"},
          {"events", args->events ? nlohmann::json("events.jsonl") : nlohmann::json(nullptr)}}},
    });
    write_json((std::filesystem::path(args->out) / "run.json").string(), run_json);
    if (!args->quiet) {
      std::cout << row.name << ": " << result.status << ", " << result.mesh.points.size() << " vertices, "
                << result.mesh.triangles.size() << " triangles -> " << args->out << '\n';
    }
    return kExitOk;
  };
}

}  // namespace drlab::cli
