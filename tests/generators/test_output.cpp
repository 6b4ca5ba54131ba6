// Output: byte-identical files for the same family, parameters and seed (also against the
// committed golden files, which is what "on every machine" means in a test); the '#' header
// and the JSON sidecar; files that read back as written; the corpus.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "drlab/version.h"
#include "engine/core/envelope.h"
#include "engine/core/io.h"
#include "engine/kernel/validate.h"
#include "generators/corpus.h"
#include "generators/output.h"
#include "generators/registry.h"

namespace drlab::generators {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(fs::temp_directory_path() / ("drlab-test-generators-" + std::to_string(::getpid()) + "-" + tag)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Every file of `a` has an identical twin in `b`, and vice versa: byte for byte, except the
// "context" of a JSON (engine/core/envelope.h: it holds the date), which is left out of the
// comparison of .json files and of nothing else.
void expect_same_tree(const fs::path& a, const fs::path& b) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    ++n;
    const fs::path twin = b / e.path().filename();
    ASSERT_TRUE(fs::exists(twin)) << twin;
    if (e.path().extension() == ".json") {
      const auto ja = nlohmann::json::parse(slurp(e.path())), jb = nlohmann::json::parse(slurp(twin));
      ASSERT_TRUE(ja.contains("context")) << e.path().filename();
      EXPECT_EQ(without_context(ja).dump(), without_context(jb).dump()) << e.path().filename();
    } else {
      EXPECT_EQ(slurp(e.path()), slurp(twin)) << e.path().filename();
    }
  }
  std::size_t m = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(b)) ++m;
  EXPECT_EQ(n, m);
  EXPECT_GT(n, 0u);
}

TEST(generatorsOutput, SameInputsGiveByteIdenticalFiles) {
  TempDir a("det-a"), b("det-b");
  for (const FamilyInfo& f : families()) {
    SCOPED_TRACE(f.name);
    for (std::uint64_t seed : {0ull, 12345ull}) {
      const std::string stem = f.name + "-" + std::to_string(seed);
      write_generated(generators::generate(f.name, {}, seed), (a.path() / stem).string());
      write_generated(generators::generate(f.name, {}, seed), (b.path() / stem).string());
    }
  }
  expect_same_tree(a.path(), b.path());
}

TEST(generatorsOutput, NoHiddenStateBetweenCalls) {
  const auto text = [](const Generated& g) {
    std::ostringstream s;
    write_poly(s, g.pslg, header_comment(g));
    return s.str();
  };
  const std::string first = text(generators::generate("lake", {{"vertices", "200"}}, 9));
  (void)generators::generate("random-polygon", {}, 4);
  (void)generators::generate("random-segments", {}, 4);
  EXPECT_EQ(text(generators::generate("lake", {{"vertices", "200"}}, 9)), first);
  // The seed matters for the random families, and only for them.
  EXPECT_NE(text(generators::generate("lake", {{"vertices", "200"}}, 10)), first);
  for (const FamilyInfo& f : families()) {
    if (f.uses_seed) continue;
    SCOPED_TRACE(f.name);
    EXPECT_EQ(generators::generate(f.name, {}, 1).pslg.points, generators::generate(f.name, {}, 2).pslg.points);
  }
}

TEST(generatorsOutput, HeaderAndSidecarRecordFamilyParametersAndSeed) {
  TempDir d("sidecar");
  const Generated g = generators::generate("spiral", {{"k", "9"}}, 77);
  const auto files = write_generated(g, (d.path() / "s").string());
  EXPECT_EQ(files, (std::vector<std::string>{(d.path() / "s.poly").string(), (d.path() / "s.json").string()}));
  const std::string poly = slurp(d.path() / "s.poly");
  EXPECT_EQ(poly.rfind("# drlab generate spiral (drlab " + std::string(kVersion) + ")\n", 0), 0u);
  EXPECT_NE(poly.find("# figure: Figure 6 (section 2.4)\n"), std::string::npos);
  EXPECT_NE(poly.find("# params: k=9 ratio=0.794"), std::string::npos);
  EXPECT_NE(poly.find("# seed: 77 (not used by this family)\n"), std::string::npos);
  EXPECT_NE(poly.find("# reproduce: drlab generate spiral --set k=9 --set ratio=auto --set box=true "
                      "--set box_margin=1 --seed 77\n"),
            std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(d.path() / "s.json"));
  EXPECT_EQ(j["schema"], "drlab.generate/2");
  EXPECT_EQ(j["family"], "spiral");
  EXPECT_EQ(j["figure"], "Figure 6 (section 2.4)");
  EXPECT_EQ(j["seed"], 77);
  EXPECT_EQ(j["params"]["k"], 9);
  EXPECT_TRUE(j["params"]["ratio"].is_number());  // auto replaced by the chosen value
  EXPECT_EQ(j["auto_params"], nlohmann::json::parse(R"(["ratio"])"));
  EXPECT_EQ(j["counts"]["points"], 1 + 9 + 4);
  EXPECT_EQ(j["counts"]["segments"], 9 + 4);
  EXPECT_NEAR(j["theta_star_deg"].get<double>(), 40.0, 1e-9);
  EXPECT_TRUE(j["properties"]["last_endpoint_encroaches_s0"].get<bool>());
  EXPECT_EQ(j["context"]["drlab_version"], kVersion);
  EXPECT_EQ(j["context"]["git_revision"], kGitRevision);
  // The file reads back as exactly the generated PSLG and validates.
  const Pslg back = read_poly((d.path() / "s.poly").string());
  EXPECT_EQ(back.points, g.pslg.points);
  EXPECT_EQ(back.segments, g.pslg.segments);
  EXPECT_TRUE(kernel::validate_pslg(back).empty());
  // Re-running the recorded command reproduces the file byte for byte.
  const Generated again = generators::generate(
      "spiral", parse_settings("spiral", {"k=9", "ratio=auto", "box=true", "box_margin=1"}), 77);
  write_generated(again, (d.path() / "t").string());
  EXPECT_EQ(slurp(d.path() / "t.poly"), poly);
}

TEST(generatorsOutput, HolesRoundTrip) {
  TempDir d("holes");
  const Generated g = generators::generate("lake", {}, 3);
  write_generated(g, (d.path() / "lake").string());
  const Pslg back = read_poly((d.path() / "lake.poly").string());
  EXPECT_EQ(back.points, g.pslg.points);
  EXPECT_EQ(back.segments, g.pslg.segments);
  EXPECT_EQ(back.holes, g.pslg.holes);
  const nlohmann::json j = nlohmann::json::parse(slurp(d.path() / "lake.json"));
  EXPECT_EQ(j["counts"]["holes"], 6);
  EXPECT_NEAR(j["theta_star_deg"].get<double>(), 15.02, 1e-9);
}

TEST(generatorsOutput, SpiralMeshWritesNodeEleAndPoly) {
  TempDir d("mesh");
  const Generated g = generators::generate("spiral-mesh", {{"n", "8"}});
  const auto files = write_generated(g, (d.path() / "sm").string());
  EXPECT_EQ(files.size(), 4u);
  const TriMesh m = read_mesh((d.path() / "sm").string());
  EXPECT_EQ(m.points, g.mesh->points);
  EXPECT_EQ(m.triangles, g.mesh->triangles);
  EXPECT_EQ(m.segments, g.mesh->segments);
  // The .poly has an empty vertex section; reading it takes the vertices from the .node.
  const Pslg edges = read_poly((d.path() / "sm.poly").string());
  EXPECT_EQ(edges.points, g.pslg.points);
  EXPECT_EQ(edges.segments.size(), 2u * 8 + 1);
  EXPECT_TRUE(kernel::validate_pslg(edges).empty());
  const nlohmann::json j = nlohmann::json::parse(slurp(d.path() / "sm.json"));
  EXPECT_EQ(j["counts"]["triangles"], 8);
  EXPECT_NEAR(j["properties"]["min_angle_deg"].get<double>(), 22.5, 1e-9);
}

// Golden files: the body of the .poly (no header, so a version bump does not touch them) for a
// few parameter sets covering the constructions (exact directions, cos/sin, the random number
// stream, the lake's bisection). A mismatch on another machine means the output is not
// machine-independent there (see generators/geometry.h on libm). Regenerate deliberately with
// DRLAB_UPDATE_GOLDEN=1.
struct GoldenCase {
  std::string file, family;
  std::map<std::string, std::string> settings;
  std::uint64_t seed;
};

TEST(generatorsOutput, MatchesGoldenFiles) {
  const std::vector<GoldenCase> cases = {
      {"ping-pong.poly", "ping-pong", {}, 0},
      {"spiral.poly", "spiral", {}, 0},
      {"recursion-1.poly", "recursion-1", {}, 0},
      {"recursion-2.poly", "recursion-2", {}, 0},
      {"fan-12.poly", "fan", {{"n", "12"}}, 0},
      {"spiral-mesh-6.poly", "spiral-mesh", {}, 0},
      {"small-angle-fan-s2.poly", "small-angle-fan", {}, 2},
      {"lake-120-s5.poly", "lake", {{"vertices", "120"}, {"islands", "2"}, {"corners", "2"}}, 5},
      {"random-polygon-s3.poly", "random-polygon", {{"vertices", "40"}}, 3},
      {"random-segments-s4.poly", "random-segments", {{"count", "12"}}, 4},
      {"pythagorean-fans-2x2-s7.poly", "pythagorean-fans", {{"cols", "2"}, {"rows", "2"}}, 7},
  };
  const fs::path dir = fs::path(DRLAB_SOURCE_DIR) / "tests" / "generators" / "golden";
  const bool update = std::getenv("DRLAB_UPDATE_GOLDEN") != nullptr;
  for (const GoldenCase& c : cases) {
    SCOPED_TRACE(c.file);
    const Generated g = generators::generate(c.family, c.settings, c.seed);
    std::ostringstream body;
    write_poly(body, g.pslg);  // for spiral-mesh: its edges with the vertices inline
    if (update) {
      fs::create_directories(dir);
      std::ofstream(dir / c.file, std::ios::binary) << body.str();
    }
    ASSERT_TRUE(fs::exists(dir / c.file)) << "missing golden file; run with DRLAB_UPDATE_GOLDEN=1";
    EXPECT_EQ(body.str(), slurp(dir / c.file));
  }
}

TEST(generatorsOutput, CorpusIsMixedValidAndDeterministic) {
  TempDir a("corpus-a"), b("corpus-b");
  const nlohmann::json manifest = write_corpus(a.path().string(), 24, 2024);
  write_corpus(b.path().string(), 24, 2024);
  expect_same_tree(a.path(), b.path());
  EXPECT_EQ(manifest["schema"], "drlab.corpus/2");
  EXPECT_EQ(manifest["context"]["drlab_version"], kVersion);
  ASSERT_EQ(manifest["items"].size(), 24u);
  std::map<std::string, int> per_family;
  for (const auto& item : manifest["items"]) {
    const std::string file = item["file"];
    SCOPED_TRACE(file);
    ++per_family[item["family"]];
    const Pslg g = read_poly((a.path() / file).string());
    EXPECT_TRUE(kernel::validate_pslg(g).empty());
    EXPECT_EQ(g.points.size(), item["counts"]["points"].get<std::size_t>());
    EXPECT_TRUE(fs::exists(a.path() / (file.substr(0, file.size() - 5) + ".json")));
  }
  EXPECT_EQ(per_family.size(), corpus_families().size());
  for (const auto& [family, n] : per_family) EXPECT_EQ(n, 6) << family;
  // A different corpus seed gives a different corpus.
  TempDir c("corpus-c");
  write_corpus(c.path().string(), 4, 2025);
  EXPECT_NE(slurp(a.path() / "0000-random-polygon.poly"), slurp(c.path() / "0000-random-polygon.poly"));
}

TEST(generatorsOutput, ListNamesEveryFamilyWithItsParameters) {
  const std::string text = family_list_text();
  for (const FamilyInfo& f : families()) {
    EXPECT_NE(text.find(f.name), std::string::npos) << f.name;
    if (!f.figure.empty()) {
      EXPECT_NE(text.find(f.figure), std::string::npos) << f.name;
    }
    for (const ParamSpec& s : f.params) EXPECT_NE(text.find(s.name), std::string::npos) << f.name << " " << s.name;
  }
  const nlohmann::json j = family_list_json();
  EXPECT_EQ(j["schema"], "drlab.generate-list/2");
  EXPECT_TRUE(j["context"].contains("git_revision"));
  EXPECT_EQ(j["families"].size(), families().size());
  EXPECT_EQ(j["families"][0]["params"][0]["name"], "angle");
  EXPECT_EQ(j["families"][0]["params"][0]["default"], "27");
}

TEST(generatorsOutput, OutputStem) {
  EXPECT_EQ(output_stem("a/b.poly"), "a/b");
  EXPECT_EQ(output_stem("b"), "b");
  EXPECT_EQ(output_stem(".poly"), ".poly");
}

}  // namespace
}  // namespace drlab::generators
