// run_verify_command: reads Triangle files, writes the report atomically, maps outcomes to
// exit statuses (0 pass, 1 a check failed, 2 unreadable input).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/io.h"
#include "tests/verify/mesh_builders.h"
#include "verify/report/verify_cli.h"

namespace drlab::verify {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("drlab_verify_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(verifyCli, CleanMeshPassesAndWritesTheReport) {
  const fs::path dir = fresh_dir("clean");
  const testing::Case c = testing::ring_with_bar();
  write_poly((dir / "in.poly").string(), c.input);
  write_mesh((dir / "out").string(), c.mesh);
  std::ostringstream log;
  Options o;
  o.min_angle_deg = 45;
  const int status = run_verify_command((dir / "in.poly").string(), (dir / "out").string(), o,
                                        (dir / "report.json").string(), log, log);
  EXPECT_EQ(status, 0) << log.str();
  for (const auto& e : fs::directory_iterator(dir)) {  // no temporary of the atomic writer is left
    EXPECT_EQ(e.path().filename().string().find(".drlab-tmp-"), std::string::npos) << e.path();
  }
  const auto j = read_json(dir / "report.json");
  EXPECT_EQ(j.at("schema"), "drlab.verify/2");
  EXPECT_TRUE(j.at("passed"));
  EXPECT_NE(log.str().find("holds     complex"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("holds     angles"), std::string::npos);
}

TEST(verifyCli, FailedCheckExitsOne) {
  const fs::path dir = fresh_dir("flipped");
  testing::Case c = testing::ring_with_bar();
  testing::flip_edge(c.mesh, testing::vertex_at(c.mesh, 2, 0), testing::vertex_at(c.mesh, 2, 1));
  write_poly((dir / "in.poly").string(), c.input);
  write_mesh((dir / "out").string(), c.mesh);
  std::ostringstream log;
  const int status = run_verify_command((dir / "in.poly").string(), (dir / "out").string(), Options{},
                                        (dir / "report.json").string(), log, log);
  EXPECT_EQ(status, 1);
  EXPECT_NE(log.str().find("FAILS     delaunay"), std::string::npos) << log.str();
  EXPECT_FALSE(read_json(dir / "report.json").at("passed"));
}

// Problems go to the error stream, the per-check summary to the log: `drlab verify`
// passes stderr and stdout.
TEST(verifyCli, MessagesGoToTheErrorStream) {
  const fs::path dir = fresh_dir("streams");
  std::ofstream(dir / "in.poly") << "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 nonsense\n0 0\n0\n";
  std::ostringstream log, errors;
  EXPECT_EQ(run_verify_command((dir / "in.poly").string(), (dir / "nothing").string(), Options{},
                               (dir / "report.json").string(), log, errors),
            2);
  EXPECT_TRUE(log.str().empty()) << log.str();
  EXPECT_NE(errors.str().find("in.poly:5:"), std::string::npos) << errors.str();
}

TEST(verifyCli, UnreadableInputExitsTwo) {
  const fs::path dir = fresh_dir("missing");
  std::ofstream(dir / "in.poly") << "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 nonsense\n0 0\n0\n";
  std::ostringstream log;
  EXPECT_EQ(run_verify_command((dir / "in.poly").string(), (dir / "nothing").string(), Options{},
                               (dir / "report.json").string(), log, log),
            2);
  EXPECT_FALSE(log.str().empty());
  EXPECT_FALSE(fs::exists(dir / "report.json"));

  // A good input but no mesh files: also 2, with the missing file named.
  write_poly((dir / "good.poly").string(), testing::ring_with_bar().input);
  std::ostringstream log2;
  EXPECT_EQ(run_verify_command((dir / "good.poly").string(), (dir / "nothing").string(), Options{},
                               (dir / "report.json").string(), log2, log2),
            2);
  EXPECT_NE(log2.str().find((dir / "nothing").string() + ".node: cannot open file"), std::string::npos) << log2.str();

  // Options out of range: 2 as well (the CLI's usage error).
  const testing::Case c = testing::ring_with_bar();
  write_mesh((dir / "out").string(), c.mesh);
  Options bad;
  bad.min_angle_deg = 181;
  std::ostringstream log3;
  EXPECT_EQ(run_verify_command((dir / "good.poly").string(), (dir / "out").string(), bad,
                               (dir / "report.json").string(), log3, log3),
            2);
}


TEST(verifyCli, UnwritableReportExitsTwoAndLeavesNothing) {
  const fs::path dir = fresh_dir("unwritable");
  const testing::Case c = testing::ring_with_bar();
  write_poly((dir / "in.poly").string(), c.input);
  write_mesh((dir / "out").string(), c.mesh);
  std::ostringstream log;
  const fs::path report = dir / "no-such-dir" / "report.json";
  EXPECT_EQ(run_verify_command((dir / "in.poly").string(), (dir / "out").string(), Options{}, report.string(), log, log),
            2);
  EXPECT_NE(log.str().find(report.string()), std::string::npos) << log.str();
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  EXPECT_EQ(n, 4u);  // in.poly, out.node, out.ele, out.poly: no report, no temporary
}

}  // namespace
}  // namespace drlab::verify
