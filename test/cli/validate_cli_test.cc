// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// End-to-end tests of `pliant validate`: OMPL.app's shipped solution paths pass pliant's exact
/// checker (which places the robot as OMPL.app does, on its vertex mean), invalid states are
/// explained, and bad path files are refused with the file and line.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pliant_test/test_data.h"
#include "support/cli_run.h"

namespace {

using pliant::test::CliRun;
using pliant::test::RunPliant;

const std::string kHalfsoft = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/halfsoft.cfg";

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

// Every state of every solution path OMPL.app ships is valid here. The robot meshes of escape
// and alpha-1.5 are far from centred, so this holds only with OMPL.app's placement (the vertex
// mean, not the bounding-box centre: with that, cubicles and Barriers have colliding states).
// Twistycooler is the exception: 17 of its 105 states penetrate the environment by up to 19
// units (of a 92-unit robot), 16 of them only the four <instance_node> copies of its world's
// library node, which the 2013 path may have been planned without (docs/decisions.md, "OMPL.app
// places a robot on its vertex mean"). The test pins that count.
TEST(PliantValidate, OmplAppShippedPathsAreValid) {
  const std::filesystem::path root = std::filesystem::path(PLIANT_SHARED_DATA_DIR) / "omplapp";
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "OMPL.app data not found at " << root;
  const std::map<std::string, int> known_invalid = {{"Twistycooler", 17}};
  int checked = 0;
  for (const char* dir : {"2D", "3D"})
    for (const auto& entry : std::filesystem::directory_iterator(root / dir)) {
      if (entry.path().extension() != ".path") continue;
      const std::filesystem::path cfg = std::filesystem::path(entry.path()).replace_extension(".cfg");
      const CliRun run = RunPliant("validate " + cfg.string() + " " + entry.path().string() + " --json");
      const std::string stem = entry.path().stem().string();
      const int expected = known_invalid.count(stem) ? known_invalid.at(stem) : 0;
      ASSERT_EQ(run.exit_code, expected == 0 ? 0 : 2) << stem << "\n" << run.out;
      const nlohmann::json j = nlohmann::json::parse(run.out);
      EXPECT_EQ(j["invalid_states"], expected) << stem;
      EXPECT_GT(j["states"].get<int>(), 10) << stem;
      ++checked;
    }
  EXPECT_GE(checked, 9);
}

TEST(PliantValidate, ExplainsInvalidStatesAndPrintsCosts) {
  // halfsoft: the cube in free space, in the soft half (valid, costs), in the rigid half, and
  // outside the planning volume.
  const std::string path = WriteFile("pliant_validate_halfsoft.path",
                                     "0.055 0.105 0.205 0 0 0 1\n"
                                     "0.2 0.3 0.2 0 0 0 1\n"
                                     "0.2 0.1 0.2 0 0 0 1\n"
                                     "0.5 0.1 0.2 0 0 0 1\n");
  const CliRun run = RunPliant("validate " + kHalfsoft + " " + path + " --json");
  ASSERT_EQ(run.exit_code, 2) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["invalid_states"], 2);
  const nlohmann::json& s = j["per_state"];
  EXPECT_TRUE(s[0]["valid"].get<bool>());
  EXPECT_EQ(s[0]["cost"], 0.0);
  EXPECT_TRUE(s[1]["valid"].get<bool>());
  EXPECT_EQ(s[1]["cost"], 250.0);  // 125 rigid points in D 0.5, S 2 material
  EXPECT_FALSE(s[2]["valid"].get<bool>());
  EXPECT_NE(s[2]["reason"].get<std::string>().find("rigid-rigid points"), std::string::npos) << s[2];
  EXPECT_NE(s[3]["reason"].get<std::string>().find("x = 0.5 outside"), std::string::npos) << s[3];
  const CliRun text = RunPliant("validate " + kHalfsoft + " " + path + " --costs");
  EXPECT_NE(text.out.find("invalid    state 2 (line 3) is infeasible"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("valid      state 1 (line 2), cost 250"), std::string::npos) << text.out;
}

TEST(PliantValidate, ReadsPlanOutputForRigidBodiesAndRobots) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pliant_validate_plan";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunPliant("plan " + kHalfsoft + " --planner rrtconnect --seed 2 --out " + dir.string()).exit_code, 0);
  const CliRun rigid = RunPliant("validate " + kHalfsoft + " " + (dir / "path.csv").string() + " --json");
  ASSERT_EQ(rigid.exit_code, 0) << rigid.out;
  EXPECT_GE(nlohmann::json::parse(rigid.out)["states"].get<int>(), 2);

  const std::string arm = std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg";
  std::filesystem::remove_all(dir);
  ASSERT_EQ(RunPliant("plan " + arm + " --planner rrtconnect --seed 2 --out " + dir.string()).exit_code, 0);
  const CliRun robot = RunPliant("validate " + arm + " " + (dir / "path.csv").string() + " --json");
  ASSERT_EQ(robot.exit_code, 0) << robot.out;
  // A folded arm in self-collision is named; joint positions beyond the limits are listed.
  const std::string folded = WriteFile("pliant_validate_arm.csv", "index,q0,q1,q2,q3\n0,0,2.8,1.2,0\n1,0,2.84,2.84,0\n2,0,3.1,3.1,3.1\n");
  const CliRun bad = RunPliant("validate " + arm + " " + folded + " --json");
  ASSERT_EQ(bad.exit_code, 2) << bad.out;
  const nlohmann::json states = nlohmann::json::parse(bad.out)["per_state"];
  EXPECT_NE(states[1]["reason"].get<std::string>().find("l1 touches l3"), std::string::npos) << bad.out;
  EXPECT_NE(states[2]["reason"].get<std::string>().find("q3 = 3.1 outside [-1.5, 1.5]"), std::string::npos) << bad.out;
}

TEST(PliantValidate, RefusesBadPathFilesWithFileAndLine) {
  const struct {
    const char* name;
    const char* text;
    const char* message;
  } cases[] = {
      {"nan.path", "0.055 0.105 0.205 0 0 0 1\n0.1 x 0.2 0 0 0 1\n", "line 2: 'x' is not a number"},
      {"short.path", "0.055 0.105 0.205 0 0 0\n", "line 1: an SE(3) state is x y z qx qy qz qw, got 6 values"},
      {"quaternion.path", "0.055 0.105 0.205 0 0 0 2\n", "line 1: the quaternion's norm is not 1"},
      {"empty.path", "\n\n", "the path file holds no states"},
      {"locale.path", "0,055 0.105 0.205 0 0 0 1\n", "line 1: '0,055' is not a number"},
  };
  for (const auto& c : cases) {
    const std::string path = WriteFile(std::string("pliant_validate_") + c.name, c.text);
    const CliRun run = RunPliant("validate " + kHalfsoft + " " + path, /*fold_stderr=*/true);
    EXPECT_EQ(run.exit_code, 1) << c.name << "\n" << run.out;
    EXPECT_NE(run.out.find(path), std::string::npos) << c.name << "\n" << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << c.name << "\n" << run.out;
  }
  const CliRun missing = RunPliant("validate " + kHalfsoft + " /nonexistent/p.path", true);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.out.find("cannot open the path file"), std::string::npos) << missing.out;
  const std::string arm = std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg";
  const CliRun robot = RunPliant("validate " + arm + " " + WriteFile("pliant_validate_arm.path", "0 1 2 3\n"), true);
  EXPECT_EQ(robot.exit_code, 1);
  EXPECT_NE(robot.out.find("a robot path must be a path.csv"), std::string::npos) << robot.out;
}

}  // namespace
