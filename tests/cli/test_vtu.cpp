// drlab mesh --vtu (issue #13, requirement 6): the VTU file meshio reads back has the mesh's
// points and triangles, per-triangle minimum angles whose extremes are run.json's, and per-vertex
// kinds whose tally is run.json's counts_by_kind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string sh(const std::string& cmd, int& status) {
  std::string out;
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int raw = pclose(pipe);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

TEST(Vtu, MeshioReadsTheMeshWithItsAnglesAndVertexKinds) {
  const fs::path dir = fs::temp_directory_path() / ("drlab_vtu_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string input = (fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly").string();
  int status = -1;
  std::string out = sh(std::string(DRLAB_BINARY) + " mesh '" + input + "' --engine ruppert --min-angle 33 --vtu --quiet --out '" +
                           dir.string() + "'",
                       status);
  ASSERT_EQ(status, 0) << out;
  std::ifstream rj(dir / "run.json");
  const json run = json::parse(rj);
  EXPECT_EQ(run.at("files").at("vtu"), "mesh.vtu");
  // Debian's interpreter, which python3-meshio serves (scripts/install-deps.sh).
  const std::string script =
      "import json, sys, meshio, numpy as np\n"
      "m = meshio.read(sys.argv[1])\n"
      "a = m.cell_data['min_angle_deg'][0]\n"
      "k = m.point_data['vertex_kind']\n"
      "print(json.dumps({'points': len(m.points), 'triangles': len(m.cells_dict['triangle']),\n"
      "  'min': float(a.min()), 'max_of_min': float(a.max()), 'z': float(np.abs(m.points[:, 2]).max()),\n"
      "  'kinds': {str(c): int(n) for c, n in zip(*np.unique(k, return_counts=True))}}))\n";
  std::ofstream(dir / "read.py") << script;
  out = sh("/usr/bin/python3 '" + (dir / "read.py").string() + "' '" + (dir / "mesh.vtu").string() + "'", status);
  ASSERT_EQ(status, 0) << out;
  const json got = json::parse(out);
  EXPECT_EQ(got.at("points"), run.at("counts").at("output_vertices"));
  EXPECT_EQ(got.at("triangles"), run.at("counts").at("output_triangles"));
  EXPECT_EQ(got.at("z").get<double>(), 0.0);
  EXPECT_NEAR(got.at("min").get<double>(), run.at("engine_report").at("angles_deg").at("min").get<double>(), 1e-9);
  EXPECT_GE(got.at("min").get<double>(), 33 - 1e-9);  // ruppert at 33 degrees terminated here
  EXPECT_LE(got.at("max_of_min").get<double>(), 60 + 1e-9);
  // Codes as engine/core/vtu.h's kVtuKindCodes: 0 input, 3 midpoint, 5 circumcenter.
  const json& by_kind = run.at("engine_report").at("counts_by_kind");
  const std::pair<const char*, const char*> codes[] = {{"0", "input"}, {"3", "midpoint"}, {"5", "circumcenter"}};
  for (const auto& [code, kind] : codes) {
    EXPECT_EQ(got.at("kinds").value(code, 0), by_kind.at(kind).get<int>()) << kind;
  }
  EXPECT_GT(by_kind.at("circumcenter").get<int>(), 0);
  fs::remove_all(dir);
}

}  // namespace
