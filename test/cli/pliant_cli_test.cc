// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of the `pliant` executable: it is run as a user would run it.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pliant_test/test_data.h"
#include "support/cli_run.h"
#include "support/data_files.h"

namespace {

using pliant::test::CliRun;
using pliant::test::RunPliant;

using pliant::test::DataScenario;

TEST(PliantCli, PlanWithoutArgumentsPlansTheDefaultScenario) {
  const CliRun run = RunPliant("plan");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("triple_wall"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("solved"), std::string::npos) << run.out;
}

TEST(PliantCli, JsonOutputIsExactlyOneObjectWithTheDocumentedKeys) {
  const CliRun run =
      RunPliant("plan " + DataScenario("cube_wall.cfg") + " --planner rrtconnect --seed 3 --time 10 --json");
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

// --p reaches the lattice A*, and path_state_cost reads off the thesis' triple-wall column at
// p = 0 (55 states, cost 1062.0, 61.46 cells of 8 mm; research notes §7.1).
TEST(PliantCli, PReachesTheLatticeAStarAndPathStateCostIsTheThesisColumn) {
  const CliRun zero = RunPliant("plan --planner deformationastar --p 0 --json");
  ASSERT_EQ(zero.exit_code, 0) << zero.out;
  const nlohmann::json a = nlohmann::json::parse(zero.out);
  EXPECT_EQ(a["p"], 0.0);
  EXPECT_EQ(a["states"], 55);
  EXPECT_EQ(a["path_state_cost"], 1062.0);
  EXPECT_NEAR(a["length"].get<double>() / 0.008, 61.46, 0.01);
  const CliRun half = RunPliant("plan --planner deformationastar --p 0.5 --json");
  ASSERT_EQ(half.exit_code, 0) << half.out;
  const nlohmann::json b = nlohmann::json::parse(half.out);
  EXPECT_EQ(b["p"], 0.5);
  EXPECT_NE(b["states"], 55);
  EXPECT_LT(b["path_state_cost"].get<double>(), 1062.0);
}

// docs/file_formats.md "pliant plan --json": every bundled scenario, an OMPL.app mesh problem
// and a robot scenario print the documented keys with the documented types.
TEST(PliantCli, PlanJsonFollowsTheDocumentedContractOnEveryBundledScenario) {
  const std::string shared = PLIANT_SHARED_DATA_DIR;
  std::vector<std::string> plans;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(PLIANT_TEST_DATA_DIR) + "/scenarios")) {
    const std::string file = entry.path().string();
    if (entry.path().stem() == "panda_soft_reach") {
      if (!std::filesystem::exists(shared + "/example-robot-data")) continue;  // needs the shared Panda
      plans.push_back(file + " -D pliant.robot:data_dir=" + shared);
    } else if (entry.path().stem() == "panda_peg_in_hole") {
      if (!std::filesystem::exists(shared + "/example-robot-data")) continue;
      // Into the hole (1 cm of clearance in joint space) is the simulator's task; above it:
      plans.push_back(file + " -D pliant.robot:data_dir=" + shared +
                      " -D 'problem:goal.q=0 -0.1703 0 -2.1615 0 1.9912 0.7854 0.02'");
    } else if (entry.path().stem() == "se3_path_metric_test") {
      plans.push_back(file + " -D problem:goal.z=3.0625");  // the shaft, like the hole, has no clearance
    } else if (entry.path().stem() == "probe_insertion") {
      // The shipped probe is wider than the 1 cm gaps (so that demonstrations deform): entering a
      // gap is a narrow passage RRT-Connect does not thread in 20 s (docs/decisions.md, "Learning
      // loop"). The JSON contract is checked with a probe that fits the gaps.
      plans.push_back(file + " -D pliant.probe:radius=0.0025 -D pliant.body.cylinder.probe:radius=0.0025");
    } else if (entry.path().stem() == "peg_in_hole") {
      // No lateral clearance in the hole: a sampling planner does not find it in 20 s (the
      // simulator plans into it through contact, ContactStatePropagator's SST test). Above it:
      plans.push_back(file + " -D problem:goal.z=5");
    } else {
      plans.push_back(file);
    }
  }
  ASSERT_GE(plans.size(), 4u);
  if (std::filesystem::exists(shared + "/omplapp/3D/Easy.cfg")) plans.push_back(shared + "/omplapp/3D/Easy.cfg");
  plans.push_back(std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg");
  const char* strings[] = {"scenario", "scenario_file", "planner", "objective", "status"};
  const char* numbers[] = {"p", "seed", "time_limit_s", "time_s"};
  const char* path_numbers[] = {"length", "deformation_cost", "deformation_cost_per_state", "path_state_cost",
                                "max_state_cost", "integral_cost"};
  for (const std::string& plan : plans) {
    const CliRun run = RunPliant("plan " + plan + " --planner rrtconnect --seed 1 --time 20 --json");
    ASSERT_EQ(run.exit_code, 0) << plan << "\n" << run.out;
    const nlohmann::json j = nlohmann::json::parse(run.out);
    for (const char* key : strings) EXPECT_TRUE(j.contains(key) && j[key].is_string()) << plan << ": " << key;
    for (const char* key : numbers) EXPECT_TRUE(j.contains(key) && j[key].is_number()) << plan << ": " << key;
    for (const char* key : {"solved", "exact", "path_feasible"})
      EXPECT_TRUE(j.contains(key) && j[key].is_boolean()) << plan << ": " << key;
    EXPECT_TRUE(j.contains("states") && j["states"].is_number_integer()) << plan;
    for (const char* key : path_numbers) {
      ASSERT_TRUE(j.contains(key) && j[key].is_number()) << plan << ": " << key;
      EXPECT_GE(j[key].get<double>(), 0.0) << plan << ": " << key;
    }
    EXPECT_TRUE(j["path_feasible"].get<bool>()) << plan;
    EXPECT_LE(j["deformation_cost"].get<double>(), j["deformation_cost_per_state"].get<double>() + 1e-9) << plan;
    EXPECT_LE(j["max_state_cost"].get<double>(), j["deformation_cost_per_state"].get<double>() + 1e-9) << plan;
    EXPECT_EQ(j.contains("robot"), plan.find("panda") != std::string::npos ||
                                       plan.find("folding_arm") != std::string::npos)
        << plan;
  }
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
  const CliRun run = RunPliant("info " + DataScenario("triple_wall.cfg") + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["grid"]["cells"], 30 * 66 * 30);
  EXPECT_EQ(j["body"]["points"], 243);
  std::int64_t total = 0;
  for (const auto& m : j["voxels"]) total += m["count"].get<std::int64_t>();
  EXPECT_EQ(total, 30 * 66 * 30);
  EXPECT_GT(j["memory_bytes"]["total"].get<std::int64_t>(), 0);
}

// A robot scenario ([pliant.robot]) is described as an arm in joint space; an invalid start is
// reported with what makes it invalid, not thrown.
TEST(PliantCli, InfoDescribesRobotScenarios) {
  const std::string arm = std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg";
  const CliRun run = RunPliant("info " + arm + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j["state_space"], "joints");
  EXPECT_EQ(j["robot"]["name"], "folding_arm");
  EXPECT_EQ(j["robot"]["positions"], 4);
  EXPECT_GT(j["robot"]["points"].get<int>(), 0);
  EXPECT_EQ(j["grid"]["cells"], 100 * 100 * 10);
  EXPECT_TRUE(j["start"]["valid"].get<bool>());
  EXPECT_TRUE(j["goal"]["valid"].get<bool>());
  const CliRun folded = RunPliant("info " + arm + " -D 'problem:start.q=0 2.8 2.8 0' --json");
  ASSERT_EQ(folded.exit_code, 0) << folded.out;
  const nlohmann::json f = nlohmann::json::parse(folded.out);
  EXPECT_FALSE(f["start"]["valid"].get<bool>());
  EXPECT_TRUE(f["start"]["feasible"].get<bool>());  // Eq. 3.1 is fine; the exact self-collision check is not
  EXPECT_NE(f["start"]["why"].get<std::string>().find("l1 touches l3"), std::string::npos) << folded.out;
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
      {"info " + DataScenario("triple_wall.cfg") + " -D pliant.material.wall:deformability=nan", "deformability"},
  };
  for (const Case& c : cases) {
    const CliRun run = RunPliant(c.args, /*fold_stderr=*/true);
    EXPECT_EQ(run.exit_code, 1) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.expected), std::string::npos) << c.args << "\n" << run.out;
  }
}

// Usage errors exit 1 with the tool's prefix and a short message, as every other error (CLI11's
// own codes are 100 and up, and its range checks print the whole double range); --help exits 0.
// With --json every error is also one JSON object on stdout (docs/file_formats.md, "Errors"):
// a script reading stdout never gets an empty document.
TEST(PliantCli, JsonErrorsAreOneObjectOnStdout) {
  const std::string triple = DataScenario("triple_wall.cfg");
  const struct {
    std::string args;
    std::string kind;
    std::string field;  // a member besides "error" and "kind" that must be present, or ""
  } cases[] = {
      {"plan /no/such.cfg --json", "file", "file"},
      {"info " + triple + " -D pliant.grid:resolution=-1 --json", "config", "key"},
      {"voxelize /no/such.stl -r 0.1 --out /tmp/pliant_json_error.pgrid --json", "file", "file"},
      {"pareto " + triple + " --p 0:0:1 --json", "argument", ""},
      {"calibrate /no/such.csv --json", "file", "file"},
      {"validate " + triple + " /no/such.path --json", "file", "file"},
      {"plan --time abc --json", "usage", ""},
      {"frobnicate --json", "usage", ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.args);
    const CliRun run = RunPliant(c.args);
    EXPECT_EQ(run.exit_code, 1) << run.out;
    const nlohmann::json j = nlohmann::json::parse(run.out);  // exactly one object: parse() rejects trailing text
    ASSERT_TRUE(j.contains("error") && j["error"].is_string()) << run.out;
    EXPECT_EQ(j["kind"], c.kind) << run.out;
    EXPECT_FALSE(j["error"].get<std::string>().empty());
    if (!c.field.empty()) {
      EXPECT_TRUE(j.contains(c.field)) << run.out;
    }
  }
  // Without --json, stdout stays empty.
  EXPECT_EQ(RunPliant("plan /no/such.cfg").out, "");
}

TEST(PliantCli, UsageErrorsExitOneWithAShortMessage) {
  const struct {
    std::string args, expected;
  } cases[] = {
      {"frobnicate", "pliant: error: unknown command 'frobnicate' (commands: plan, info"},
      {"plan --time abc", "pliant: error: --time: expected a number, got 'abc'"},
      {"plan --time -1", "pliant: error: --time: must be > 0, got -1"},
      {"plan --p 2", "pliant: error: --p: must be in [0, 1], got 2"},
      {"plan --seed -1", "pliant: error: --seed: expected an integer, got '-1'"},
      {"plan --nope", "pliant: error: The following argument was not expected: --nope"},
      {"bench --runs 0 x.cfg", "pliant: error: --runs: must be > 0, got 0"},
      {"calibrate x.csv --noise-floor -2", "pliant: error: --noise-floor: must be >= 0, got -2"},
      {"bench", "pliant: error: config is required"},
  };
  for (const auto& c : cases) {
    const CliRun run = RunPliant(c.args, /*fold_stderr=*/true);
    EXPECT_EQ(run.exit_code, 1) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.expected), std::string::npos) << c.args << "\n" << run.out;
    EXPECT_LT(run.out.size(), 300u) << c.args << "\n" << run.out;
  }
  const CliRun help = RunPliant("plan --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--planner"), std::string::npos);
}

}  // namespace
