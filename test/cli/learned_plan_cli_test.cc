// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// End-to-end tests of planning with learned sensitivities: `pliant learn --out` writes
/// `sensitivities.ens` that `pliant plan --sensitivities` reads (probe scene, probeinsertion);
/// on a wall whose sensitivity is uncertain (0 in nine replicas, 1 in one) RRT* crosses it under
/// the mean and goes around under the worst case, and the JSON reports the risk, B and the
/// path's cost under every replica; `pliant bench` takes the ensemble from its config; bad files
/// and options exit 1 naming the file, line or id.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pliant_test/test_data.h"
#include "support/cli_run.h"
#include "support/read_text.h"
#include "support/scratch_dir_test.h"

namespace {

namespace fs = std::filesystem;
using pliant::test::CliRun;
using pliant::test::RunPliant;

const std::string kPlanningScenario = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/probe_insertion.cfg";
// The probe that fits the 1 cm gaps (as pliant_cli_test's contract check): the shipped one makes
// entering a gap a narrow passage.
const std::string kNarrowProbe = " -D pliant.probe:radius=0.0025 -D pliant.body.cylinder.probe:radius=0.0025";
// RRT* under the worst case goes around from 0.4 s on (seeds 1, 4-7): 2 s leaves a margin of 5 for
// a loaded machine; sanitizer builds plan about 10x slower, so 8 s there (4 s failed once on a
// machine at load 5-11).
#ifdef PLIANT_SANITIZE
const std::string kLearnedPlanTime = "8";
#else
const std::string kLearnedPlanTime = "2";
#endif

// A 2 × 2 m plane of 5 cm cells, one cell thick; a point body. Object A (id 1, S 1) is a wall
// 4 cells thick across the straight line from start to goal, open 10 cm at both ends; object
// B (id 2, S 1) sits in a corner, away from every good path. Through A: 4 charges, length
// 1.4 m; around it: about 2.3 m.
constexpr const char* kWallScenario = R"([problem]
name = uncertain_wall
statespace = r3
start.x = 0.3
start.y = 1.0
start.z = 0.025
goal.x = 1.7
goal.y = 1.0
goal.z = 0.025
threshold = 0.025
volume.min.x = 0.025
volume.min.y = 0.025
volume.min.z = 0.024
volume.max.x = 1.975
volume.max.y = 1.975
volume.max.z = 0.026

[pliant.grid]
resolution = 0.05
dims = 40 40 1
out_of_bounds = infeasible

[pliant.material.A]
deformability = 0.5
sensitivity = 1
object_id = 1

[pliant.material.B]
deformability = 0.5
sensitivity = 1
object_id = 2

[pliant.material.point]
deformability = 0
sensitivity = 1
object_id = 0

[pliant.box.wall]
min = 0.9 0.1 0
max = 1.1 1.9 0.05
material = A

[pliant.box.corner]
min = 1.7 1.7 0
max = 1.9 1.9 0.05
material = B

[pliant.body]
resolution = 0.05

[pliant.body.box.point]
center = 0 0 0
size = 0.01 0.01 0.01
material = point
)";

// Relative to B: A is 0 in nine replicas and 1 in one. At p 0.5, crossing costs 0.7 + 0.5·4·S_A:
// 0.9 under the mean (S_A 0.1), 2.7 under the worst case, against about 1.15 around.
constexpr const char* kWallEnsemble = R"(pliant-sensitivities 1
scenario = uncertain_wall
source = by hand
reference = 2
objects = 1 2
name.1 = A
name.2 = B
replicas = 10
0 1
0 1
0 1
1 1
0 1
0 1
0 1
0 1
0 1
0 1
)";

class LearnedPlanCli : public pliant::test::ScratchDirTest {
 protected:
  LearnedPlanCli() : ScratchDirTest("pliant_learned_plan_cli") {}
  void SetUp() override {
    ScratchDirTest::SetUp();
    Write("wall.cfg", kWallScenario);
    Write("wall.ens", kWallEnsemble);
  }
  // The wall ensemble with `from` replaced by `to` (first occurrence), as `name`.
  std::string Edited(const std::string& name, const std::string& from, const std::string& to) const {
    std::string text = kWallEnsemble;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    Write(name, text);
    return Path(name);
  }
};

TEST_F(LearnedPlanCli, WorstCaseGoesAroundTheUncertainWallThatTheMeanCrosses) {
  nlohmann::json plans[2];
  const char* risks[2] = {"mean", "worst"};
  for (int i = 0; i < 2; ++i) {
    const CliRun run = RunPliant("plan " + Path("wall.cfg") + " --planner rrtstar --seed 1 --time " + kLearnedPlanTime +
                                 " --sensitivities " + Path("wall.ens") + " --risk " + risks[i] + " --json");
    ASSERT_EQ(run.exit_code, 0) << run.out;
    plans[i] = nlohmann::json::parse(run.out);
    const nlohmann::json& s = plans[i]["sensitivities"];
    EXPECT_EQ(plans[i]["objective"], "learned");
    EXPECT_EQ(s["risk"], risks[i]);
    EXPECT_EQ(s["replicas"], 10);
    EXPECT_EQ(s["objects"], nlohmann::json({1, 2}));
    EXPECT_EQ(s["reference"], 2);
    EXPECT_EQ(s["scale"], 1.0) << "B's sensitivity in the scenario";
    EXPECT_EQ(s["file"], Path("wall.ens"));
    EXPECT_EQ(s["file_scenario"], "uncertain_wall");
    EXPECT_TRUE(s["unlearned_objects"].empty());
    const nlohmann::json& path = s["path"];
    ASSERT_EQ(path["replica_costs"].size(), 10u);
    double sum = 0.0, worst = 0.0;
    for (const nlohmann::json& c : path["replica_costs"]) {
      sum += c.get<double>();
      worst = std::max(worst, c.get<double>());
    }
    EXPECT_NEAR(path["mean"].get<double>(), sum / 10.0, 1e-9);
    EXPECT_EQ(path["worst"].get<double>(), worst);
    EXPECT_EQ(path["risk"], i == 0 ? path["mean"] : path["worst"]) << "the path's risk is its own measure";
  }
  // The scenario's own S of A is 1, so deformation_cost counts A's charged cells.
  EXPECT_GT(plans[0]["deformation_cost"].get<double>(), 0.0) << "the mean path should cross A: " << plans[0];
  EXPECT_EQ(plans[1]["deformation_cost"].get<double>(), 0.0) << "the worst-case path should avoid A: " << plans[1];
  EXPECT_GT(plans[1]["length"].get<double>(), plans[0]["length"].get<double>()) << "the detour is longer";
  EXPECT_LT(plans[1]["sensitivities"]["path"]["worst"].get<double>(),
            plans[0]["sensitivities"]["path"]["worst"].get<double>())
      << "the worst-case plan has the smaller worst case";

  // CVaR: the option reaches the report; text output names the file and the risk (RRT-Connect:
  // the first path, quickly).
  const CliRun cvar = RunPliant("plan " + Path("wall.cfg") + " --planner rrtconnect --time " + kLearnedPlanTime +
                                " --sensitivities " + Path("wall.ens") + " --risk cvar --cvar-alpha 0.3 --json");
  ASSERT_EQ(cvar.exit_code, 0) << cvar.out;
  const nlohmann::json c = nlohmann::json::parse(cvar.out)["sensitivities"];
  EXPECT_EQ(c["cvar_alpha"], 0.3);
  std::vector<double> costs = c["path"]["replica_costs"].get<std::vector<double>>();
  std::sort(costs.rbegin(), costs.rend());
  EXPECT_NEAR(c["path"]["risk"].get<double>(), (costs[0] + costs[1] + costs[2]) / 3.0, 1e-9)
      << "the path's CVaR: the mean of its ⌈0.3·10⌉ = 3 worst replica costs";
  const CliRun text = RunPliant("plan " + Path("wall.cfg") + " --planner rrtconnect --time " + kLearnedPlanTime +
                                " --sensitivities " + Path("wall.ens"));
  ASSERT_EQ(text.exit_code, 0) << text.out;
  EXPECT_NE(text.out.find("objective learned"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("10 replicas of 2 objects, risk mean"), std::string::npos) << text.out;
}

TEST_F(LearnedPlanCli, LearnWritesAnEnsembleThatPlanReadsOnTheProbeScene) {
  const CliRun learn = RunPliant("learn " + kPlanningScenario +
                                 " --max-demos 2 --min-demos 1 --samples 4 --replicas 4 --json --out " + Path("out"));
  ASSERT_EQ(learn.exit_code, 0) << learn.out;
  const nlohmann::json l = nlohmann::json::parse(learn.out);
  const std::string ens = Path("out/sensitivities.ens");
  ASSERT_TRUE(l["sensitivity_file"].is_object()) << l["final"];
  EXPECT_EQ(l["sensitivity_file"]["path"], ens);
  EXPECT_EQ(l["sensitivity_file"]["reference"], l["final"]["reference"]) << "the ratios learning.json reports";
  EXPECT_EQ(l["sensitivity_file"]["replicas"].get<int>() + l["sensitivity_file"]["dropped_replicas"].get<int>(),
            l["sensitivity_file"]["point_estimate"].get<bool>() ? 5 : 4);
  ASSERT_TRUE(fs::exists(ens));
  const std::string text = pliant::test::ReadText(ens);
  EXPECT_EQ(text.rfind("pliant-sensitivities 1\n", 0), 0u);
  EXPECT_NE(text.find("name.5 = H1"), std::string::npos) << "the scenario's material names";
  EXPECT_NE(text.find("scenario = probe_insertion"), std::string::npos);

  const CliRun plan =
      RunPliant("plan " + kPlanningScenario + kNarrowProbe + " --planner probeinsertion --seed 2 --time " +
                kLearnedPlanTime + " --sensitivities " + ens + " --risk worst --json");
  ASSERT_TRUE(plan.exit_code == 0 || plan.exit_code == 2) << plan.out;
  const nlohmann::json p = nlohmann::json::parse(plan.out);
  EXPECT_EQ(p["objective"], "learned");
  const nlohmann::json& s = p["sensitivities"];
  EXPECT_EQ(s["risk"], "worst");
  EXPECT_EQ(s["replicas"], l["sensitivity_file"]["replicas"]);
  EXPECT_EQ(s["objects"].size(), 6u);
  EXPECT_EQ(s["scale"], l["truth"][std::to_string(s["reference"].get<int>())])
      << "relative values are scaled by the scenario's S of the reference";
  if (p["solved"].get<bool>()) {
    EXPECT_EQ(s["path"]["replica_costs"].size(), s["replicas"].get<std::size_t>());
    EXPECT_EQ(s["path"]["risk"], s["path"]["worst"]);
  } else {
    EXPECT_TRUE(s["path"].is_null());
  }
}

TEST_F(LearnedPlanCli, BenchPlansWithTheEnsembleOfItsConfig) {
  Write("bench.cfg", "[benchmark]\ntime_limit = " + kLearnedPlanTime +
                         "\nmem_limit = 4096\nrun_count = 1\npliant.scenario = wall.cfg\n"
                         "pliant.sensitivities = wall.ens\npliant.risk = worst\n\n[planner]\nrrtstar =\n");
  const CliRun run = RunPliant("bench-run " + Path("bench.cfg") + " --index 0 --seed 1");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  const nlohmann::json j = nlohmann::json::parse(run.out);
  ASSERT_TRUE(j.contains("solution")) << j;
  EXPECT_EQ(j["solution"]["deformation_cost"].get<double>(), 0.0) << "the worst case goes around A: " << j;
  EXPECT_LT(j["solution"]["best_cost"].get<double>(), 2.0) << "the learned cost of a detour, not a crossing";

  const CliRun bench = RunPliant("bench " + Path("bench.cfg") + " --out " + Path("bench.log"));
  ASSERT_EQ(bench.exit_code, 0) << bench.out;
  const std::string log = pliant::test::ReadText(Path("bench.log"));
  for (const std::string& line :
       std::vector<std::string>{"objective TEXT = learned", "objective = learned", "objective.risk = worst",
                                "objective.sensitivities = " + Path("wall.ens")})
    EXPECT_NE(log.find(line + "\n"), std::string::npos) << line << "\n" << log;
}

TEST_F(LearnedPlanCli, BadFilesAndOptionsExitOneWithAClearMessage) {
  const std::string plan = "plan " + Path("wall.cfg") + " --time 0.1 ";
  const struct {
    std::string args, message;
  } cases[] = {
      {"--sensitivities " + Path("missing.ens"), Path("missing.ens") + ": cannot open the sensitivity-ensemble file"},
      {"--sensitivities " + Edited("ragged.ens", "1 1\n", "1\n"),
       Path("ragged.ens") + ":12: replica 4 has 1 value, expected 2"},
      {"--sensitivities " + Edited("negative.ens", "1 1\n", "-1 1\n"),
       Path("negative.ens") + ":12: replica 4, object 1: value '-1': a sensitivity must be >= 0"},
      {"--sensitivities " + Edited("version.ens", "pliant-sensitivities 1", "pliant-sensitivities 9"),
       Path("version.ens") + ":1: unsupported sensitivity-ensemble format version 9"},
      {"--sensitivities " + Edited("unknown.ens", "objects = 1 2\nname.1 = A\nname.2 = B", "objects = 1 7\nname.1 = A"),
       Path("unknown.ens") + ":4: key 'reference': object 2 is not one of the objects (1 7)"},
      {"--sensitivities " + Edited("ghost.ens", "reference = 2\nobjects = 1 2\nname.1 = A\nname.2 = B",
                                   "reference = none\nobjects = 1 7\nname.1 = A"),
       Path("ghost.ens") + ": object 7 is not a material object of " + Path("wall.cfg") + " (its objects: 1 2)"},
      {"--sensitivities " + Edited("renamed.ens", "name.1 = A", "name.1 = wall"),
       Path("renamed.ens") + ": object 1 is named 'wall' in the file but 'A'"},
      {"--risk worst", "--risk needs --sensitivities FILE"},
      {"--sensitivities " + Path("wall.ens") + " --risk best", "--risk must be mean, worst or cvar, got 'best'"},
      {"--sensitivities " + Path("wall.ens") + " --risk cvar --cvar-alpha 1.5", "--cvar-alpha must be in (0, 1]"},
      {"--sensitivities " + Path("wall.ens") + " --cvar-alpha 0.5", "--cvar-alpha needs --risk cvar"},
      {"--sensitivities " + Path("wall.ens") + " --objective integral", "--objective integral asks for another"},
      {"--sensitivities " + Path("wall.ens") + " --variant per_state", "--variant per_state is not available"},
  };
  for (const auto& c : cases) {
    const CliRun run = RunPliant(plan + c.args, /*fold_stderr=*/true);
    EXPECT_EQ(run.exit_code, 1) << c.args << "\n" << run.out;
    EXPECT_NE(run.out.find(c.message), std::string::npos) << c.args << "\n" << run.out;
  }
  const CliRun robot = RunPliant(
      "plan " + std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg --sensitivities " + Path("wall.ens"),
      true);
  EXPECT_EQ(robot.exit_code, 1) << robot.out;
  EXPECT_NE(robot.out.find("not robot scenarios"), std::string::npos) << robot.out;
  // --json: the error is one object naming the file and line.
  const CliRun json = RunPliant(plan + "--json --sensitivities " + Path("ragged.ens"));
  EXPECT_EQ(json.exit_code, 1);
  const nlohmann::json e = nlohmann::json::parse(json.out);
  EXPECT_EQ(e["file"], Path("ragged.ens"));
  EXPECT_EQ(e["line"], 12);
}

}  // namespace
