// SPDX-License-Identifier: BSD-3-Clause
// End-to-end tests of `pliant bench`: a tiny benchmark is run, its .log is loaded into SQLite by
// Debian's ompl_benchmark_statistics and queried (bestPlannerConfigs, runs); shards 1/2 and 2/2
// together hold exactly the full run's seeds; failed runs stay in the log with a status.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/io/benchmark_config.h>

#include "pliant_test/test_data.h"
#include "support/cli_run.h"

namespace fs = std::filesystem;

namespace {

using Outcome = pliant::test::CliRun;

Outcome Shell(const std::string& command) { return pliant::test::RunShell(command); }

std::string StatisticsScript() {
  const Outcome which = Shell("command -v ompl_benchmark_statistics 2>/dev/null");
  std::string path = which.out.substr(0, which.out.find('\n'));
  return which.exit_code == 0 ? path : "";
}

// Rows of an SQL query, one line each, fields separated by '|' (the script's python3 has sqlite3).
std::vector<std::string> Query(const fs::path& db, const std::string& sql) {
  const std::string program =
      "import sqlite3,sys\nc=sqlite3.connect(sys.argv[1])\n"
      "for r in c.execute(sys.argv[2]): print('|'.join(str(v) for v in r))\n";
  const Outcome run = Shell("/usr/bin/python3 -c \"" + program + "\" '" + db.string() + "' \"" + sql + "\" 2>&1");
  EXPECT_EQ(run.exit_code, 0) << run.out;
  std::vector<std::string> rows;
  std::istringstream in(run.out);
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  return rows;
}

class PliantBench : public ::testing::Test {
 protected:
  void SetUp() override {
    script_ = StatisticsScript();
    if (script_.empty()) GTEST_SKIP() << "ompl_benchmark_statistics is not installed (Debian package ompl-demos)";
    dir_ = fs::temp_directory_path() /
           ("pliant_bench_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_ = dir_ / "tiny.cfg";
    std::ofstream(config_) << "[benchmark]\n"
                           << "pliant.scenario = " << PLIANT_TEST_DATA_DIR << "/scenarios/triple_wall.cfg\n"
                           << "time_limit = 5\nmem_limit = 4096\nrun_count = 3\npliant.seed = 11\n"
                           << "[planner]\nrrtconnect =\ntrrt =\ntrrt =\ntrrt.name = TRRT_short\ntrrt.range = 0.02\n";
  }

  Outcome Bench(const std::string& args) {
    return Shell(std::string(PLIANT_CLI_PATH) + " bench " + config_.string() + " " + args + " 2>&1");
  }

  Outcome Statistics(const std::string& logs, const fs::path& db) {
    return Shell(script_ + " " + logs + " -d " + db.string() + " 2>&1");
  }

  std::string script_;
  fs::path dir_;
  fs::path config_;
};

TEST_F(PliantBench, LogLoadsIntoPlannerArenaSchema) {
  const fs::path log = dir_ / "full.log";
  const Outcome bench = Bench("--out " + log.string());
  ASSERT_EQ(bench.exit_code, 0) << bench.out;
  EXPECT_NE(bench.out.find("9 runs of 3 planner configs"), std::string::npos) << bench.out;
  const fs::path db = dir_ / "full.db";
  const Outcome stats = Statistics(log.string(), db);
  ASSERT_EQ(stats.exit_code, 0) << stats.out;

  const std::vector<std::string> best =
      Query(db,
            "SELECT plannerConfigs.name, avg_solved FROM bestPlannerConfigs JOIN plannerConfigs "
            "ON plannerConfigs.id = bestPlannerConfigs.plannerid ORDER BY plannerConfigs.name");
  EXPECT_EQ(best,
            (std::vector<std::string>{"geometric_RRTConnect|1.0", "geometric_TRRT|1.0", "geometric_TRRT_short|1.0"}));

  // Every run is a row with the seed io::RunSeed gives, and measured columns.
  const std::vector<std::string> runs =
      Query(db,
            "SELECT plannerConfigs.name, run_index, seed, status, correct_solution, deformation_cost >= 0, "
            "solution_length > 0.4, memory > 0 FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid "
            "ORDER BY runs.id");
  ASSERT_EQ(runs.size(), 9u);
  const char* names[] = {"geometric_RRTConnect", "geometric_TRRT", "geometric_TRRT_short"};
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t r = 0; r < 3; ++r) {
      std::ostringstream expected;
      expected << names[k] << '|' << r << '|' << pliant::io::RunSeed(11, k, r) << "|6|1|1|1|1";
      EXPECT_EQ(runs[3 * k + r], expected.str());
    }
  // The experiment, the planner settings and the status enum.
  EXPECT_EQ(Query(db, "SELECT name, timelimit, memorylimit, runcount, seed, baseseed, objective FROM experiments"),
            (std::vector<std::string>{"triple_wall|5.0|4096.0|3|11|11|auto"}));
  const std::vector<std::string> settings =
      Query(db,
            "SELECT settings LIKE '%range = 0.02%', settings LIKE '%objective = relative_work%' FROM plannerConfigs "
            "WHERE name = 'geometric_TRRT_short'");
  EXPECT_EQ(settings, (std::vector<std::string>{"1|1"}));
  EXPECT_EQ(Query(db, "SELECT description FROM enums WHERE name = 'status' AND value = 6"),
            (std::vector<std::string>{"Exact solution"}));
}

TEST_F(PliantBench, ShardsTogetherHoldTheFullRunsSeeds) {
  const std::string query =
      "SELECT plannerConfigs.name, run_index, seed FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid";
  const auto rows = [&](const std::vector<std::string>& lines) {
    return std::set<std::string>(lines.begin(), lines.end());
  };
  ASSERT_EQ(Bench("--runs 2 --out " + (dir_ / "full.log").string()).exit_code, 0);
  ASSERT_EQ(Statistics((dir_ / "full.log").string(), dir_ / "full.db").exit_code, 0);
  const std::set<std::string> full = rows(Query(dir_ / "full.db", query));
  EXPECT_EQ(full.size(), 6u);

  std::set<std::string> merged;
  std::size_t total = 0;
  for (const char* shard : {"1/2", "2/2"}) {
    const fs::path log = dir_ / (std::string("shard") + shard[0] + ".log");
    const Outcome run = Bench(std::string("--runs 2 --shard ") + shard + " --out " + log.string());
    ASSERT_EQ(run.exit_code, 0) << run.out;
    ASSERT_EQ(Statistics(log.string(), dir_ / "one.db").exit_code, 0);
    const std::vector<std::string> part = Query(dir_ / "one.db", query);
    EXPECT_EQ(part.size(), 3u) << shard;  // global run index mod 2
    total += part.size();
    merged.insert(part.begin(), part.end());
  }
  EXPECT_EQ(total, full.size());  // disjoint
  EXPECT_EQ(merged, full);
  // Both shard logs merge into one database with one config per planner.
  ASSERT_EQ(
      Statistics((dir_ / "shard1.log").string() + " " + (dir_ / "shard2.log").string(), dir_ / "merged.db").exit_code,
      0);
  EXPECT_EQ(rows(Query(dir_ / "merged.db", query)), full);
  EXPECT_EQ(Query(dir_ / "merged.db", "SELECT COUNT(*) FROM plannerConfigs"), (std::vector<std::string>{"3"}));
}

TEST_F(PliantBench, AKilledRunIsRecordedNotLost) {
  // RRT* always plans for the whole time limit; with no grace its process is killed.
  const fs::path log = dir_ / "killed.log";
  std::ofstream(config_, std::ios::app) << "rrtstar =\n";
  const Outcome bench =
      Bench("--runs 1 --time 0.3 --planner rrtstar -D benchmark:pliant.grace=0 --out " + log.string());
  ASSERT_EQ(bench.exit_code, 0) << bench.out;
  EXPECT_NE(bench.out.find("geometric_RRTstar run 0: killed after"), std::string::npos) << bench.out;
  ASSERT_EQ(Statistics(log.string(), dir_ / "killed.db").exit_code, 0);
  EXPECT_EQ(Query(dir_ / "killed.db", "SELECT status, solved, seed FROM runs"),
            (std::vector<std::string>{"8|0|" + std::to_string(pliant::io::RunSeed(11, 3, 0))}));
}

TEST_F(PliantBench, BadConfigExitsOneNamingFileLineAndValue) {
  std::ofstream(config_, std::ios::app) << "trrt.no_such_param = 3\n";
  const Outcome bench = Bench("--out " + (dir_ / "bad.log").string());
  EXPECT_EQ(bench.exit_code, 1) << bench.out;
  EXPECT_NE(bench.out.find("tiny.cfg:13: [planner] trrt.no_such_param = '3'"), std::string::npos) << bench.out;
  EXPECT_FALSE(fs::exists(dir_ / "bad.log"));
  const Outcome shard = Bench("--shard 3/2");
  EXPECT_EQ(shard.exit_code, 1) << shard.out;
  EXPECT_NE(shard.out.find("--shard expects I/N with 1 <= I <= N, got '3/2'"), std::string::npos) << shard.out;
  const Outcome empty = Bench("--shard ''");  // not "unsharded"
  EXPECT_EQ(empty.exit_code, 1) << empty.out;
  EXPECT_NE(empty.out.find("--shard: expects I/N with 1 <= I <= N, got ''"), std::string::npos) << empty.out;
}

TEST_F(PliantBench, PerPlannerParetoWeightIsUsedAndRecorded) {
  // Lines 13-16: an RRT* config with its own p, and one with [benchmark] pliant.p (0.5).
  std::ofstream(config_, std::ios::app)
      << "rrtstar =\nrrtstar.name = RRTstar_p0.1\nrrtstar.pliant.p = 0.1\nrrtstar =\n";
  const fs::path log = dir_ / "p.log";
  const Outcome bench = Bench("--runs 1 --time 0.2 --planner rrtstar --out " + log.string());
  ASSERT_EQ(bench.exit_code, 0) << bench.out;
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t own = text.find("\ngeometric_RRTstar_p0.1\n"), shared = text.find("\ngeometric_RRTstar\n");
  ASSERT_NE(own, std::string::npos) << text;
  ASSERT_NE(shared, std::string::npos) << text;
  // Each config's settings lines follow its name: objective.p is the config's own weight.
  EXPECT_EQ(text.find("objective.p = ", own), text.find("objective.p = 0.1\n", own));
  EXPECT_EQ(text.find("objective.p = ", shared), text.find("objective.p = 0.5\n", shared));
  // T-RRT's auto objective is the relative work objective, which has no p: an error, not a silent no-op.
  std::ofstream(config_, std::ios::app) << "trrt.pliant.p = 0.3\n";  // line 17: TRRT_short
  const Outcome bad = Bench("--out " + (dir_ / "bad.log").string());
  EXPECT_EQ(bad.exit_code, 1) << bad.out;
  EXPECT_NE(bad.out.find("tiny.cfg:17: [planner] trrt.pliant.p = '0.3': p weighs the weighted objective, but this "
                         "config uses the relative_work objective"),
            std::string::npos)
      << bad.out;
}

TEST_F(PliantBench, OneRunRepeatsAloneWithItsSeed) {
  // bench-run without --seed derives the same seed as the benchmark.
  const Outcome run = Shell(std::string(PLIANT_CLI_PATH) + " bench-run " + config_.string() + " --index 2 --run 1");
  ASSERT_EQ(run.exit_code, 0) << run.out;
  EXPECT_NE(run.out.find("\"seed\":" + std::to_string(pliant::io::RunSeed(11, 2, 1))), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("\"status\":6"), std::string::npos) << run.out;
}

// A robot scenario (a URDF arm, [pliant.robot]) runs under `pliant bench` like a rigid-body one:
// every run is logged with the arm's path measured, and a planner config's problem.* context
// reaches the arm's SpaceInformation.
TEST_F(PliantBench, RobotScenarioRunsWithItsPlannerContext) {
  std::ofstream(config_) << "[benchmark]\n"
                         << "pliant.scenario = " << PLIANT_TEST_FIXTURE_DIR << "/scenarios/folding_arm.cfg\n"
                         << "time_limit = 10\nmem_limit = 4096\nrun_count = 2\npliant.seed = 3\n"
                         << "[planner]\nrrtconnect =\nproblem.longest_valid_segment_fraction = 0.002\n"
                         << "rrtconnect =\nrrtconnect.name = RRTConnect_default\n";
  const fs::path log = dir_ / "arm.log";
  const Outcome bench = Bench("--time 1 --out " + log.string());
  ASSERT_EQ(bench.exit_code, 0) << bench.out;
  const fs::path db = dir_ / "arm.db";
  const Outcome stats = Statistics(log.string(), db);
  ASSERT_EQ(stats.exit_code, 0) << stats.out;
  EXPECT_EQ(Query(db, "SELECT name FROM experiments"), (std::vector<std::string>{"folding_arm"}));
  const std::vector<std::string> runs =
      Query(db,
            "SELECT plannerConfigs.name, solved, correct_solution, deformation_cost >= 0, solution_length > 0 "
            "FROM runs JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid ORDER BY runs.id");
  EXPECT_EQ(runs, (std::vector<std::string>{"geometric_RRTConnect|1|1|1|1", "geometric_RRTConnect|1|1|1|1",
                                            "geometric_RRTConnect_default|1|1|1|1",
                                            "geometric_RRTConnect_default|1|1|1|1"}));
  const std::vector<std::string> settings =
      Query(db,
            "SELECT settings LIKE '%longest_valid_segment_fraction = 0.002%', "
            "settings LIKE '%objective.variant = per_state%' FROM plannerConfigs ORDER BY id");
  EXPECT_EQ(settings, (std::vector<std::string>{"1|1", "0|1"}));  // the context key reached its own config only
}

}  // namespace
