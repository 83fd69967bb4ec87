// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of the `pliant` executable: it is run as a user would run it.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pliant_test/test_data.h"
#include "support/cli_run.h"

namespace {

using pliant::test::CliRun;
using pliant::test::RunPliant;

std::string Scenario(const std::string& name) { return std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/" + name; }

TEST(PliantCli, PlanWithoutArgumentsPlansTheDefaultScenario) {
  const CliRun run = RunPliant("plan");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("triple_wall"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("solved"), std::string::npos) << run.out;
}

TEST(PliantCli, JsonOutputIsExactlyOneObjectWithTheDocumentedKeys) {
  const CliRun run = RunPliant("plan " + Scenario("cube_wall.cfg") + " --planner rrtconnect --seed 3 --time 10 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);  // throws (fails) on anything but one JSON value
  ASSERT_TRUE(j.is_object());
  for (const char* key : {"scenario", "planner", "seed", "solved", "exact", "time_s", "length", "deformation_cost",
                          "states"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["scenario"], "cube_wall");
  EXPECT_EQ(j["seed"], 3);
  EXPECT_TRUE(j["solved"].get<bool>());
  EXPECT_TRUE(j["exact"].get<bool>());
  EXPECT_TRUE(j["path_feasible"].get<bool>());
  EXPECT_GT(j["length"].get<double>(), 0.25);  // start and goal are 0.28 m apart
  EXPECT_GE(j["deformation_cost"].get<double>(), 0.0);
  EXPECT_GE(j["states"].get<int>(), 2);
}

TEST(PliantCli, RobotPlanJsonHasTheSameReportKeysAsRigidPlans) {
  const CliRun run =
      RunPliant("plan " + std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg" + " --planner rrtconnect --seed 2 --time 10 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  for (const char* key : {"scenario", "robot", "planner", "objective", "p", "seed", "time_limit_s", "status", "solved",
                          "exact", "time_s", "states", "length", "deformation_cost", "deformation_cost_per_state",
                          "max_state_cost", "path_feasible"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_TRUE(j["exact"].get<bool>());
  EXPECT_EQ(j["robot"], "folding_arm");
  EXPECT_TRUE(j["path_feasible"].get<bool>());
  // Swept once charges each cell a link point enters once; per state charges it at every sample.
  EXPECT_LE(j["deformation_cost"].get<double>(), j["deformation_cost_per_state"].get<double>() + 1e-9);
  EXPECT_GE(j["deformation_cost"].get<double>(), 0.0);
  EXPECT_LE(j["max_state_cost"].get<double>(), j["deformation_cost_per_state"].get<double>() + 1e-9);
}

TEST(PliantCli, OutWritesCsvSvgAndPly) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pliant_cli_test_out";
  std::filesystem::remove_all(dir);
  const CliRun run = RunPliant("plan --seed 2 --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  std::ifstream csv(dir / "path.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("index,x,y,z", 0), 0u) << header;
  std::ifstream svg(dir / "scene.svg");
  const std::string svg_text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg_text.find("<svg"), std::string::npos);
  EXPECT_NE(svg_text.find("<polyline"), std::string::npos);  // the path
  EXPECT_NE(svg_text.find("</svg>"), std::string::npos);
  std::ifstream ply(dir / "scene.ply");
  std::string magic;
  std::getline(ply, magic);
  EXPECT_EQ(magic, "ply");
  EXPECT_FALSE(std::filesystem::exists(dir / "scene.svg.tmp"));
}

TEST(PliantCli, InfoReportsGridMaterialsAndMemory) {
  const CliRun run = RunPliant("info " + Scenario("triple_wall.cfg") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["grid"]["cells"], 30 * 66 * 30);
  EXPECT_EQ(j["body"]["points"], 243);
  std::int64_t total = 0;
  for (const auto& m : j["voxels"]) total += m["count"].get<std::int64_t>();
  EXPECT_EQ(total, 30 * 66 * 30);
  EXPECT_GT(j["memory_bytes"]["total"].get<std::int64_t>(), 0);
}

// An unmodified OMPL.app problem (mesh world, [benchmark] section, no [pliant.grid]) reads as
// `plan` reads it: the grid comes from the meshes, no padding, every material rigid.
TEST(PliantCli, InfoReadsUnmodifiedOmplAppProblems) {
  const std::filesystem::path easy = std::filesystem::path(PLIANT_SHARED_DATA_DIR) / "omplapp" / "3D" / "Easy.cfg";
  if (!std::filesystem::exists(easy)) GTEST_SKIP() << "OMPL.app data not found at " << easy;
  const CliRun run = RunPliant("info " + easy.string() + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["grid"]["padding"], 0.0);
  EXPECT_EQ(j["grid"]["out_of_bounds"], "free");  // the problem volume bounds the states
  EXPECT_GT(j["grid"]["cells"].get<std::int64_t>(), 0);
  EXPECT_GT(j["body"]["points"].get<int>(), 0);
  EXPECT_TRUE(j["start"]["feasible"].get<bool>());
  EXPECT_TRUE(j["goal"]["feasible"].get<bool>());
}

TEST(PliantCli, BadInputsFailWithAClearMessageAndExitCode1) {
  struct Case {
    std::string args, expected;
  };
  const Case cases[] = {
      {"plan --planner nosuchplanner", "nosuchplanner"},
      {"plan --param nosuchparam=1", "nosuchparam"},
      {"plan --param range=abc", "abc"},
      {"plan --param range", "KEY=VALUE"},
      {"plan /no/such/file.cfg", "/no/such/file.cfg"},
      {"plan --objective best", "best"},
      {"plan -D pliant.grid:resolution=-1", "resolution"},
      {"plan -D pliant.grid:nosuchkey=1", "nosuchkey"},
      {"info " + Scenario("triple_wall.cfg") + " -D pliant.material.wall:deformability=nan", "deformability"},
  };
  for (const Case& c : cases) {
    const CliRun run = RunPliant(c.args, /*fold_stderr=*/true);
    EXPECT_EQ(run.exit_code, 1) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.expected), std::string::npos) << c.args << "\n" << run.out;
  }
  const CliRun help = RunPliant("plan --p 2", true);  // CLI11 range check
  EXPECT_NE(help.exit_code, 0);
}

}  // namespace
