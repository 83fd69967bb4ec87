// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// End-to-end tests of `pliant simulate`: the documented JSON keys, the same particles for 1
/// and 2 threads, noise-free particles all alike, the output files, a robot scenario (joint
/// coordinates; shared data, skips when absent), and clear errors for a scenario without
/// [pliant.sim], a configuration of the wrong size and an unknown noise model.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pliant_test/test_data.h"
#include "support/cli_run.h"
#include "support/read_text.h"

namespace {

using pliant::test::CliRun;
using pliant::test::RunPliant;

const std::string kScenarios = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/";

TEST(PliantSimulate, RunsARobotScenario) {
  const std::string shared = PLIANT_SHARED_DATA_DIR;
  if (!std::filesystem::exists(shared + "/example-robot-data")) GTEST_SKIP() << "no shared Panda under " << shared;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pliant_simulate_cli_robot";
  std::filesystem::remove_all(dir);
  const CliRun run = RunPliant("simulate " + kScenarios + "panda_peg_in_hole.cfg -D pliant.robot:data_dir=" + shared +
                               " --particles 2 --json --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["scenario"], "panda_peg_in_hole");
  EXPECT_EQ(j["from"].size(), 8u);
  EXPECT_EQ(j["contact_fraction"], 1.0) << "the peg meets the plate";
  const std::string csv = pliant::test::ReadText(dir / "particles.csv");
  EXPECT_NE(csv.find(",panda_joint1,panda_joint2,"), std::string::npos) << "joint names as columns";
  EXPECT_NE(pliant::test::ReadText(dir / "trajectories.svg").find("<polyline"), std::string::npos);
  const CliRun bad = RunPliant("simulate " + kScenarios + "panda_peg_in_hole.cfg -D pliant.robot:data_dir=" + shared +
                               " --from 0,0 --json");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find("has 8 coordinates (panda_joint1,"), std::string::npos) << bad.out;
}

TEST(PliantSimulate, ReportsTheOutcomeDistributionTheSameForAnyThreadCount) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pliant_simulate_cli_test";
  std::filesystem::remove_all(dir);
  // Into the wall between the right and the middle room: contacts, some stuck.
  const std::string command = "simulate " + kScenarios + "se2_maze.cfg --to 5.0,8.0,0.3 --particles 12 --seed 3 --json";
  const CliRun one = RunPliant(command + " --threads 1 --out " + (dir / "one").string());
  const CliRun two = RunPliant(command + " --threads 2 --out " + (dir / "two").string());
  ASSERT_EQ(one.exit_code, 0) << one.out;
  ASSERT_EQ(two.exit_code, 0) << two.out;
  const nlohmann::json a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  for (const char* key : {"reached_fraction", "stuck_fraction", "contact_fraction", "final_spread",
                          "median_distance_to_target", "seconds", "simulations_per_second"})
    EXPECT_TRUE(a.contains(key) && a[key].is_number()) << key;
  EXPECT_EQ(a["particles"], 12);
  EXPECT_EQ(a["noise"], "additive");
  EXPECT_EQ(a["scenario"], "se2_maze");
  EXPECT_GT(a["contact_fraction"].get<double>(), 0.0);
  EXPECT_GT(a["final_spread"].get<double>(), 0.0) << "noisy particles spread";
  for (const char* key : {"reached_fraction", "stuck_fraction", "contact_fraction", "final_spread"})
    EXPECT_EQ(a[key], b[key]) << key;
  const std::string csv = pliant::test::ReadText(dir / "one" / "particles.csv");
  EXPECT_EQ(csv, pliant::test::ReadText(dir / "two" / "particles.csv")) << "1 and 2 threads give the same particles";
  EXPECT_EQ(
      csv.rfind("particle,reached,stuck,contact,stop,control_steps,resolver_iterations,distance_to_target,x,y,theta\n",
                0),
      0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  const std::string svg = pliant::test::ReadText(dir / "one" / "trajectories.svg");
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(PliantSimulate, NoiseFreeParticlesAreAllAlike) {
  const CliRun run = RunPliant("simulate " + kScenarios + "se2_maze.cfg --noise none --particles 4 --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["noise"], "none");
  EXPECT_EQ(j["final_spread"].get<double>(), 0.0);
}

TEST(PliantSimulate, BadInputsAreClearErrors) {
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{kScenarios + "triple_wall.cfg", "has no [pliant.sim] section"},
                        Case{kScenarios + "se2_maze.cfg --from 1,2", "a configuration of se2_maze has 3 coordinates"},
                        Case{kScenarios + "se2_maze.cfg --to 1,abc,0", "--to '1,abc,0'"},
                        Case{kScenarios + "se2_maze.cfg --noise gaussian", "noise = 'gaussian'"},
                        Case{kScenarios + "se2_maze.cfg --from 0.1,0.1,0", "the start configuration is in contact"},
                        Case{kScenarios + "se2_maze.cfg --particles 0", "--particles"}}) {
    const CliRun run = RunPliant("simulate " + c.args + " --json");
    EXPECT_EQ(run.exit_code, 1) << c.args;
    ASSERT_NE(run.out.find("\"error\""), std::string::npos) << c.args << ": the --json error object";
    EXPECT_NE(nlohmann::json::parse(run.out)["error"].get<std::string>().find(c.message), std::string::npos)
        << c.args << ": " << run.out;
  }
}

}  // namespace
