// The engine registry is the one list of engines: names are unique and resolve, the CLI and
// the README's table are generated from it, each row's flags agree with what its engine
// does, and a new engine is one row (the example of docs/adding-an-engine.md, checked here
// against the golden files).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "engine/core/io.h"
#include "engine/engines/refine_with.h"
#include "engine/engines/registry.h"
#include "engine/policies/encroachment.h"
#include "engine/policies/quality_ruppert.h"
#include "engine/policies/split_midpoint.h"
#include "engine/policies/steiner_circumcenter.h"
#include "generators/registry.h"

namespace {

namespace fs = std::filesystem;
using namespace drlab::engines;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Registry, NamesAreUniqueAndResolve) {
  std::set<std::string> names;
  std::set<EngineId> ids;
  for (const EngineRow& row : engine_registry()) {
    EXPECT_TRUE(names.insert(std::string(row.name)).second) << row.name;
    EXPECT_TRUE(ids.insert(row.id).second) << row.name;
    EXPECT_EQ(find_engine(row.name), &row);
    EXPECT_EQ(&engine_row(row.id), &row);
    EXPECT_FALSE(row.section.empty()) << row.name;
    EXPECT_NE(row.run, nullptr) << row.name;
    // An engine with an event log is an engine of the refinement loop (it names its four
    // policies); one of the loop may have none when the verifier cannot replay its points yet
    // (ruppert-offcenter, registry.cpp), and then it says so in its row.
    if (row.event_log) EXPECT_FALSE(row.policies.split.empty()) << row.name;
    if (!row.event_log && !row.policies.split.empty()) EXPECT_EQ(row.id, drlab::engines::EngineId::RuppertOffCenter);
  }
  EXPECT_EQ(find_engine("no-such-engine"), nullptr);
  EXPECT_THROW(engine_id("no-such-engine"), std::invalid_argument);
}

// Each row's flags describe its engine: an engine said to log events writes a log (and one
// said not to writes none); the policies it names are the ones its report says ran; its
// output verifies in the mode the row names (checked by the corpus and main-job tests).
TEST(Registry, RowsDescribeWhatTheirEnginesDo) {
  const drlab::Pslg in = drlab::generators::generate("recursion-2", {}).pslg;
  for (const EngineRow& row : engine_registry()) {
    SCOPED_TRACE(std::string(row.name));
    EngineOptions o;
    o.engine = drlab::engines::engine_id(std::string(row.name));
    o.min_angle_deg = row.natural_min_angle_deg;
    std::ostringstream events;
    o.events = &events;
    const EngineRun run = run_engine(in, o);
    EXPECT_EQ(!events.str().empty(), row.event_log);
    if (row.event_log) {
      const auto& p = run.report.at("policies");
      EXPECT_EQ(p.at("split").get<std::string>(), row.policies.split);
      EXPECT_EQ(p.at("quality").get<std::string>(), row.policies.quality);
      EXPECT_EQ(p.at("encroachment").get<std::string>(), row.policies.encroachment);
    }
  }
}

TEST(Registry, DocsEngineTableIsTheGeneratedOne) {
  const std::string readme = slurp(fs::path(DRLAB_SOURCE_DIR) / "docs" / "engines.md");
  const std::string table = engine_table_markdown();
  EXPECT_NE(readme.find(table), std::string::npos)
      << "docs/engines.md's engine table is not `drlab engines --markdown`; paste this:\n"
      << table;
}

TEST(Registry, JsonListsEveryRow) {
  const nlohmann::json j = engine_registry_json();
  EXPECT_EQ(j.at("schema"), "drlab.engines/1");
  EXPECT_TRUE(j.at("context").contains("git_revision"));
  ASSERT_EQ(j.at("engines").size(), engine_registry().size());
  for (std::size_t i = 0; i < engine_registry().size(); ++i) {
    const EngineRow& row = engine_registry()[i];
    const auto& e = j.at("engines")[i];
    EXPECT_EQ(e.at("name").get<std::string>(), row.name);
    EXPECT_EQ(e.at("verify_mode").get<std::string>(),
              row.output == OutputKind::ConstrainedDelaunay ? "constrained" : "conforming");
  }
}

// docs/adding-an-engine.md's example, built exactly as the doc says: a named engine that is
// Ruppert's loop with midpoint splits and the worst-first queue is one run function and one
// row. It must reproduce the golden files of `ruppert --order worst-first` byte for byte —
// which also shows that adding it changes no golden file.
EngineRun run_ruppert_worst_first(const drlab::Pslg& input, const EngineOptions& options) {
  EngineOptions o = options;
  o.order = "worst-first";
  return run_refined<drlab::policies::MidpointSplit, drlab::policies::RuppertQuality,
                     drlab::policies::CircumcenterPoint, drlab::policies::DelaunayEncroachment>(input, o);
}

TEST(Registry, ANewEngineIsOneRowAndReproducesTheGoldenFiles) {
  const EngineRow demo{EngineId::Ruppert,
                       "ruppert-worst-first",
                       "§2.3",
                       "Ruppert's algorithm attacking the worst triangle first",
                       &run_ruppert_worst_first,
                       {"midpoint", "ruppert", "circumcenter", "delaunay"},
                       true,
                       MinAngleMeaning::Kappa,
                       20.7,
                       OutputKind::ConformingDelaunay,
                       drlab::AngleGuarantee::Ruppert};
  const fs::path golden = fs::path(DRLAB_SOURCE_DIR) / "tests" / "engines" / "golden";
  const fs::path scratch = fs::temp_directory_path() / ("drlab_registry_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  for (const char* input : {"square-with-hole", "wedge-30"}) {
    SCOPED_TRACE(input);
    const drlab::Pslg in =
        drlab::read_poly((fs::path(DRLAB_SOURCE_DIR) / "examples" / (std::string(input) + ".poly")).string());
    EngineOptions o;
    o.min_angle_deg = 20.7;
    o.max_steiner = 400;
    o.time_limit_s = 1e6;
    std::ostringstream events;
    o.events = &events;
    const EngineRun run = demo.run(in, o);
    const std::string stem = std::string(input) + "__ruppert__k20.7__worst-first__none__s400";
    ASSERT_TRUE(fs::exists(golden / (stem + ".events.jsonl")));
    EXPECT_EQ(events.str(), slurp(golden / (stem + ".events.jsonl")));
    drlab::write_mesh((scratch / "m").string(), run.mesh, "drlab golden " + stem);
    for (const char* ext : {".node", ".ele", ".poly"}) {
      EXPECT_EQ(slurp(scratch / (std::string("m") + ext)), slurp(golden / (stem + ext))) << ext;
    }
  }
  fs::remove_all(scratch);
}

}  // namespace

namespace {

// Predicate counters are a build option: a counting build reports how many predicates a run
// evaluated (and they are not all zero); the default build reports nothing rather than zeros.
TEST(PredicateCounters, ReportedExactlyWhenTheBuildCountsThem) {
  const drlab::Pslg in =
      drlab::read_poly((fs::path(DRLAB_SOURCE_DIR) / "examples" / "l-shape.poly").string());
  EngineOptions o;
  o.engine = EngineId::Ruppert;
  const EngineRun run = run_engine(in, o);
#ifdef DRLAB_COUNT_PREDICATES
  ASSERT_TRUE(run.report.contains("predicates"));
  EXPECT_GT(run.report.at("predicates").at("orient").get<std::uint64_t>(), 0u);
  EXPECT_GT(run.report.at("predicates").at("incircle").get<std::uint64_t>(), 0u);
  EXPECT_GT(run.report.at("predicates").at("diametral").get<std::uint64_t>(), 0u);
#else
  EXPECT_FALSE(run.report.contains("predicates"));
#endif
}

}  // namespace
