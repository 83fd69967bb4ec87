// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// End-to-end tests of `pliant learn` on the bundled six-object probe scene with small settings:
/// the documented JSON keys and sizes, `--out` files, `--demos` written by one run and reused by
/// an identical second run (same estimates), `--demonstrator files` waiting (exit 3, a `.task`
/// file) and resuming with a person's recording, and exit 1 with a clear message for a scenario
/// without `[pliant.probe]`, bad option values, a corrupt `.demo` and one of another task.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "pliant_test/test_data.h"
#include "support/cli_output.h"
#include "support/cli_run.h"

namespace {

namespace fs = std::filesystem;
using pliant::test::CliRun;
using pliant::test::RunPliant;

const std::string kDemonstrationScenario = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/probe_insertion.cfg";
// Planning seconds per demonstration: sanitizer builds plan about 10x slower (as
// test/ompl_bridge/planning_fixture.h's kTimeCapScale), so they get 10x the time for the same search.
#ifdef PLIANT_SANITIZE
const std::string kDemonstrationPlanTime = "5";
#else
const std::string kDemonstrationPlanTime = "0.5";
#endif
const std::string kSmall = " --max-demos 2 --min-demos 1 --samples 4 --replicas 2 --time " + kDemonstrationPlanTime;

using pliant::test::FreshDir;
using pliant::test::ReadText;

int CountFiles(const fs::path& dir, const std::string& extension) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.path().extension() == extension;
  return n;
}

void ExpectEstimateShape(const nlohmann::json& e, std::size_t objects) {
  ASSERT_TRUE(e.is_object()) << e;
  EXPECT_EQ(e["sensitivities"].size(), objects);
  EXPECT_EQ(e["quantiles_16_84"].size(), objects);
  for (const auto& [id, q] : e["quantiles_16_84"].items()) EXPECT_EQ(q.size(), 2u) << id;
  EXPECT_EQ(e["sensitivities"][std::to_string(e["reference"].get<int>())], 1.0) << "the reference is 1";
  for (const char* key : {"max_spread", "max_ratio_error"}) EXPECT_TRUE(e.contains(key)) << key;
}

TEST(PliantLearn, WritesTheDocumentedJsonAndFilesAndARerunReusesTheDemonstrations) {
  const fs::path dir = FreshDir("pliant_learn_cli_reuse");
  const std::string command =
      "learn " + kDemonstrationScenario + kSmall + " --json --demos " + (dir / "demos").string();
  const CliRun first = RunPliant(command + " --out " + (dir / "out").string());
  ASSERT_EQ(first.exit_code, 0) << first.out;
  const nlohmann::json a = nlohmann::json::parse(first.out);
  for (const char* key : {"scenario", "scenario_file", "rule", "seed", "stop", "steps", "final", "truth", "names",
                          "failures", "served_pairs", "demonstrator", "out_dir"})
    EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_EQ(a["scenario"], "probe_insertion");
  EXPECT_EQ(a["rule"], "active");
  EXPECT_EQ(a["seed"], 1);
  EXPECT_EQ(a["truth"].size(), 6u);
  EXPECT_EQ(a["truth"]["5"], 9.0) << "H1's sensitivity in the scenario";
  EXPECT_EQ(a["names"]["5"], "H1");
  const nlohmann::json& steps = a["steps"];
  ASSERT_GE(steps.size(), 1u) << a["failures"];
  ASSERT_LE(steps.size(), 2u);
  if (a["stop"] == "max-demonstrations") {
    EXPECT_EQ(steps.size(), 2u);
  }
  for (const nlohmann::json& s : steps) {
    EXPECT_EQ(s["pair"].size(), 2u);
    EXPECT_EQ(s["target"].size(), 3u);
    EXPECT_EQ(s["edge_point"].size(), 3u);
    EXPECT_EQ(s["demo_source"], "planner");
    EXPECT_GE(s["demo_poses"].get<int>(), 2);
    EXPECT_LE(s["samples_accepted"].get<int>(), 4);
    EXPECT_GE(s["samples_drawn"].get<int>(), s["samples_accepted"].get<int>());
    EXPECT_TRUE(s["update_seconds"].is_number());
    EXPECT_TRUE(s.contains("selected_spread"));
    if (!s["estimate"].is_null()) ExpectEstimateShape(s["estimate"], 6);
  }
  if (!a["final"].is_null()) ExpectEstimateShape(a["final"], 6);
  EXPECT_EQ(CountFiles(dir / "demos", ".demo"), static_cast<int>(steps.size())) << "one .demo per planned step";
  EXPECT_EQ(nlohmann::json::parse(ReadText(dir / "out" / "learning.json")), a) << "learning.json is the same object";
  const std::string svg = ReadText(dir / "out" / "learning.svg");
  EXPECT_NE(svg.find("<polygon"), std::string::npos) << "object outlines";
  EXPECT_NE(svg.find(">H1</text>"), std::string::npos) << "labelled with the material names";
  EXPECT_NE(svg.find("<polyline"), std::string::npos) << "tip paths";
  EXPECT_NE(svg.find("<circle"), std::string::npos) << "targets";

  const CliRun second = RunPliant(command);
  ASSERT_EQ(second.exit_code, 0) << second.out;
  const nlohmann::json b = nlohmann::json::parse(second.out);
  ASSERT_EQ(b["steps"].size(), steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    EXPECT_EQ(b["steps"][k]["task_id"], steps[k]["task_id"]);
    EXPECT_EQ(b["steps"][k]["target"], steps[k]["target"]) << "the same tasks again";
    EXPECT_EQ(b["steps"][k]["demo_source"], "file");
    EXPECT_EQ(b["steps"][k]["estimate"], steps[k]["estimate"]);
  }
  EXPECT_EQ(b["final"], a["final"]) << "identical estimates from the reused demonstrations";
  EXPECT_EQ(b["failures"], a["failures"]) << "tasks the planner failed on are not planned again";
}

TEST(PliantLearn, WaitsForAPersonsRecordingAndResumesWithIt) {
  const fs::path dir = FreshDir("pliant_learn_cli_files");
  const std::string command =
      "learn " + kDemonstrationScenario + kSmall + " --random --demonstrator files --json --demos " + dir.string();
  const CliRun waiting = RunPliant(command);
  ASSERT_EQ(waiting.exit_code, 3) << waiting.out;
  const nlohmann::json w = nlohmann::json::parse(waiting.out);
  EXPECT_EQ(w["stop"], "awaiting-demonstration");
  EXPECT_EQ(w["rule"], "random");
  EXPECT_EQ(w["steps"].size(), 0u);
  EXPECT_EQ(fs::path(w["awaiting"]["demo_file"].get<std::string>()).filename(), "task-01.demo");
  const std::string task = ReadText(dir / "task-01.task");
  ASSERT_EQ(task.rfind("pliant-task 1\n", 0), 0u) << task;
  for (const char* line : {"\ntask_id = task-01\n", "\nstatus = awaiting\n", "\npair = ", "\ntolerance = 0.005\n",
                           "\nedge_point = ", "\ndemo_file = task-01.demo\n"})
    EXPECT_NE(task.find(line), std::string::npos) << line;

  // A person's recording of the task: the probe upright, lowered 3 cm onto the target.
  const std::size_t at = task.find("\ntarget = ");
  ASSERT_NE(at, std::string::npos);
  std::istringstream target_text(task.substr(at + 10, task.find('\n', at + 1) - at - 10));
  double x = 0, y = 0, z = 0;
  target_text >> x >> y >> z;
  std::ostringstream demo;
  demo.precision(17);
  demo << "pliant-demonstration 1\ntask_id = task-01\ntarget = " << x << " " << y << " " << z
       << "\ntolerance = 0.005\nsource = person\n";
  for (int i = 0; i <= 12; ++i) demo << x << " " << y << " " << z + 0.05 + 0.03 * (1.0 - i / 12.0) << " 1 0 0 0\n";
  std::ofstream(dir / "task-01.demo") << demo.str();

  const CliRun resumed = RunPliant(command);
  ASSERT_EQ(resumed.exit_code, 3) << resumed.out;
  const nlohmann::json r = nlohmann::json::parse(resumed.out);
  ASSERT_EQ(r["steps"].size(), 1u) << "the recording was used";
  EXPECT_EQ(r["steps"][0]["demo_source"], "file");
  EXPECT_EQ(r["steps"][0]["demo_poses"], 13);
  EXPECT_TRUE(fs::exists(dir / "task-02.task")) << "and the next task asked for";
  EXPECT_EQ(r["awaiting"]["task_file"], (dir / "task-02.task").string());
}

TEST(PliantLearn, RefusesBadInputWithAClearMessage) {
  const fs::path dir = FreshDir("pliant_learn_cli_errors");
  const std::string triple = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/triple_wall.cfg";
  struct Case {
    std::string args, message;
  };
  fs::create_directories(dir / "corrupt");
  std::ofstream(dir / "corrupt" / "task-01.demo") << "pliant-demonstration 1\ntask_id = task-01\ntarget = 0 0 oops\n";
  fs::create_directories(dir / "other");
  std::ofstream(dir / "other" / "task-01.demo")
      << "pliant-demonstration 1\ntask_id = task-07\ntarget = 0 0 0\ntolerance = 0.005\nsource = person\n"
      << "0 0 0.1 1 0 0 0\n0 0 0.09 1 0 0 0\n";
  fs::create_directories(dir / "moved");
  std::ofstream(dir / "moved" / "task-01.demo")
      << "pliant-demonstration 1\ntask_id = task-01\ntarget = 0 0 0\ntolerance = 0.005\nsource = person\n"
      << "0 0 0.1 1 0 0 0\n0 0 0.09 1 0 0 0\n";
  const Case cases[] = {
      {"learn " + triple, "triple_wall.cfg: pliant learn needs a probe scenario"},
      {"learn " + kDemonstrationScenario + " --demonstrator robot", "--demonstrator"},
      {"learn " + kDemonstrationScenario + " --max-demos -1", "--max-demos"},
      {"learn " + kDemonstrationScenario + " --replicas 1", "--replicas"},
      {"learn " + kDemonstrationScenario + " --samples 1000000000", "--samples"},
      {"learn " + kDemonstrationScenario + " --active --random", "--random"},
      {"learn " + kDemonstrationScenario + " --demonstrator files", "--demonstrator files needs --demos DIR"},
      {"learn " + kDemonstrationScenario + kSmall + " --demos " + (dir / "corrupt").string(), "task-01.demo:3:"},
      {"learn " + kDemonstrationScenario + kSmall + " --demos " + (dir / "other").string(),
       "task-01.demo: task_id 'task-07' is not the task asked for, 'task-01'"},
      {"learn " + kDemonstrationScenario + kSmall + " --demos " + (dir / "moved").string(),
       " m from the target of task-01"},
  };
  for (const Case& c : cases) {
    const CliRun run = RunPliant(c.args + " --json");
    EXPECT_EQ(run.exit_code, 1) << c.args << "\n" << run.out;
    ASSERT_FALSE(run.out.empty()) << c.args;
    EXPECT_NE(nlohmann::json::parse(run.out)["error"].get<std::string>().find(c.message), std::string::npos)
        << c.args << "\n"
        << run.out;
  }
}

}  // namespace
