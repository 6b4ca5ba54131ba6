// Writes the fuzz targets' seed corpora from the generators (generators/registry.h): small
// instances of every family, each as the readers', the mesh and the verify target's input
// (fuzz/fuzz_support.h's format), the meshes made by the cdt and ruppert engines. Deterministic,
// so a corpus need not be committed: scripts/fuzz.sh runs it into build-fuzz/corpus/.
//
//   make_seeds OUT_DIR        writes OUT_DIR/fuzz_readers/, OUT_DIR/fuzz_mesh/, OUT_DIR/fuzz_verify/
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/io.h"
#include "engine/engines/engine.h"
#include "generators/registry.h"

namespace {

namespace fs = std::filesystem;
using namespace drlab;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void put(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

struct MeshText {
  std::string node, ele, edge, poly;
};

MeshText mesh_text(const TriMesh& m, const fs::path& scratch) {
  const fs::path prefix = scratch / "mesh";
  write_node(prefix.string() + ".node", m);
  write_ele(prefix.string() + ".ele", m);
  write_edge(prefix.string() + ".edge", m);
  write_mesh_poly(prefix.string() + ".poly", m);
  return {slurp(prefix.string() + ".node"), slurp(prefix.string() + ".ele"), slurp(prefix.string() + ".edge"),
          slurp(prefix.string() + ".poly")};
}

// Small instances: every family, a few seeds for the random ones.
std::vector<std::pair<std::string, std::map<std::string, std::string>>> instances() {
  return {
      {"ping-pong", {}},
      {"spiral", {}},
      {"recursion-1", {}},
      {"recursion-1", {{"s0_midpoint", "true"}}},
      {"recursion-2", {}},
      {"fan", {{"n", "6"}}},
      {"sliver-pair", {}},
      {"sliver-pair", {{"box", "false"}}},
      {"small-angle-fan", {{"m", "3"}}},
      {"lake", {{"vertices", "24"}, {"islands", "1"}}},
      {"spiral-mesh", {{"n", "6"}}},
      {"augment-demo", {}},
      {"random-polygon", {{"vertices", "10"}, {"holes", "1"}}},
      {"random-polygon", {{"vertices", "16"}, {"holes", "0"}}},
      {"random-segments", {{"count", "6"}}},
      {"grid", {{"k", "3"}}},
  };
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_seeds OUT_DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* t : {"fuzz_readers", "fuzz_mesh", "fuzz_verify"}) fs::create_directories(out / t);
  const fs::path scratch = out / ".scratch";
  fs::create_directories(scratch);

  std::vector<std::pair<std::string, Pslg>> inputs;
  int n = 0;
  for (const auto& [family, settings] : instances()) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      try {
        generators::Generated g = generators::generate(family, settings, seed);
        inputs.emplace_back(family + "-" + std::to_string(n++), std::move(g.pslg));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "make_seeds: %s skipped: %s\n", family.c_str(), e.what());
      }
    }
  }
  // The repository's examples, when run from the source tree.
  for (const char* ex : {"examples/square-with-hole.poly", "examples/l-shape.poly", "examples/wedge-30.poly"}) {
    if (fs::exists(ex)) inputs.emplace_back(fs::path(ex).stem().string(), read_poly(ex));
  }

  int written = 0;
  for (const auto& [name, pslg] : inputs) {
    std::ostringstream poly;
    write_poly(poly, pslg);
    put(out / "fuzz_readers" / (name + ".poly"), poly.str());
    put(out / "fuzz_mesh" / (name + ".poly"), poly.str());
    for (const engines::EngineId id : {engines::EngineId::Cdt, engines::EngineId::Ruppert}) {
      engines::EngineOptions o;
      o.engine = id;
      o.max_steiner = 200;
      o.time_limit_s = 1;
      const engines::EngineRun run = engines::run_engine(pslg, o);
      if (run.mesh.points.size() > 200) continue;  // keep seeds small (scripts/fuzz.sh: -max_len)
      const MeshText m = mesh_text(run.mesh, scratch);
      const std::string tag = name + (id == engines::EngineId::Cdt ? "-cdt" : "-ruppert");
      // Readers: the mesh's .poly (empty vertex section) over its .node and .ele.
      put(out / "fuzz_readers" / (tag + ".mesh"), m.poly + "#@node\n" + m.node + "#@ele\n" + m.ele);
      put(out / "fuzz_verify" / (tag + ".mesh"), poly.str() + "#@node\n" + m.node + "#@ele\n" + m.ele + "#@edge\n" + m.edge);
      ++written;
    }
  }
  fs::remove_all(scratch);
  std::printf("make_seeds: %zu inputs, %d meshes -> %s\n", inputs.size(), written, out.string().c_str());
  return 0;
}
