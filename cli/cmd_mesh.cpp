// drlab mesh INPUT.poly --engine NAME --out DIR: runs one engine and writes DIR/mesh.node,
// DIR/mesh.ele, DIR/mesh.poly (output segments) and DIR/run.json (engine, parameters,
// counts, timings, status, version and git revision).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "cli/common.h"
#include "engine/core/io.h"
#include "engine/engines/engine.h"

namespace drlab::cli {

namespace {
struct MeshArgs {
  std::string input;
  std::string out;
  engines::EngineOptions options;
  bool quiet = false;
};
}  // namespace

void add_mesh_command(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("mesh", "Mesh a PSLG with one engine; writes DIR/mesh.{node,ele,poly} and DIR/run.json");
  auto args = std::make_shared<MeshArgs>();
  std::string engines_help = "Engine:";
  for (const auto& e : engines::engine_list()) engines_help += "\n  " + e.name + ": " + e.description;
  sub->add_option("input", args->input, "Input .poly or .node file")->required()->check(CLI::ExistingFile);
  sub->add_option("--engine", args->options.engine, engines_help)->capture_default_str();
  sub->add_option("--out", args->out, "Output directory (created if missing)")->required();
  sub->add_flag("--whole-hull", args->options.whole_hull,
                "Write every triangle of the convex hull, not only the domain (Triangle's -c)");
  sub->add_flag("--quiet", args->quiet, "Print nothing on success");
  run = [args]() {
    const auto t0 = std::chrono::steady_clock::now();
    const Pslg input = load_pslg(args->input);
    const double t_load = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto t1 = std::chrono::steady_clock::now();
    engines::EngineRun result = engines::run_engine(input, args->options);
    const double t_engine = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    std::filesystem::create_directories(args->out);
    const std::string prefix = (std::filesystem::path(args->out) / "mesh").string();
    const std::string header = "drlab " + args->options.engine + " mesh of " + std::filesystem::path(args->input).filename().string();
    const auto t2 = std::chrono::steady_clock::now();
    write_mesh(prefix, result.mesh, header);
    const double t_write = std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
    nlohmann::json run_json = {
        {"schema", "drlab.run/1"},
        {"engine", args->options.engine},
        {"input", args->input},
        {"parameters", {{"whole_hull", args->options.whole_hull}}},
        {"status", result.status},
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
        {"files", {{"node", "mesh.node"}, {"ele", "mesh.ele"}, {"poly", "mesh.poly"}}},
        {"provenance", provenance()},
    };
    write_json((std::filesystem::path(args->out) / "run.json").string(), run_json);
    if (!args->quiet) {
      std::cout << args->options.engine << ": " << result.status << ", " << result.mesh.points.size() << " vertices, "
                << result.mesh.triangles.size() << " triangles -> " << args->out << '\n';
    }
    return kExitOk;
  };
}

}  // namespace drlab::cli
