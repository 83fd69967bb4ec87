// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the benchmark config reader: [benchmark] keys, OMPL.app's [planner] rules (new
/// configs, parameters on the last config, aliases, per-planner problem keys), the scenario by
/// reference or inline, overrides, the run seed, and one test per class of bad input.
#include <pliant/io/benchmark_config.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/io/scenario.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "support/config_error_message.h"
#include "support/minimal_scenario.h"

#include <pliant_test/test_data.h>

namespace pliant::io {
namespace {

using test::ConfigErrorOf;

// An inline scenario (lines 1-23) ...
const char* const kScenario = test::kMinimalScenario;

// ... followed by [benchmark] (lines 24-27) and [planner] (28-).
const char* const kBench =
    "[benchmark]\n"       // 24
    "time_limit = 2.5\n"  // 25
    "mem_limit = 1024\n"  // 26
    "run_count = 7\n"     // 27
    "[planner]\n"         // 28
    "trrt =\n";           // 29

const std::vector<std::string> kKnown = {"bitrrt", "rrtstar", "trrt"};

std::string Config(const std::string& planner_lines = "", const std::string& benchmark_lines = "") {
  std::string bench = kBench;
  bench.insert(bench.find("[planner]"), benchmark_lines);
  return std::string(kScenario) + bench + planner_lines;
}

BenchmarkConfig ParseBench(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return ParseBenchmarkConfig(text, "bench.cfg", overrides, kKnown);
}

TEST(BenchmarkConfig, ReadsOmplAppKeysAndDefaults) {
  const BenchmarkConfig c = ParseBench(Config());
  EXPECT_EQ(c.source, "bench.cfg");
  EXPECT_EQ(c.benchmark.time_limit, 2.5);
  EXPECT_EQ(c.benchmark.mem_limit, 1024.0);
  EXPECT_EQ(c.benchmark.run_count, 7);
  EXPECT_EQ(c.benchmark.output, "");  // the config's folder
  EXPECT_EQ(c.benchmark.save_paths, SavePaths::kNone);
  EXPECT_EQ(c.benchmark.objective, "auto");
  EXPECT_EQ(c.benchmark.p, 0.5);
  EXPECT_EQ(c.benchmark.variant, "swept");
  EXPECT_EQ(c.benchmark.seed, 1u);
  EXPECT_EQ(c.benchmark.grace, 10.0);
  EXPECT_EQ(c.scenario.problem.name, "bench");
  ASSERT_EQ(c.planners.size(), 1u);
  EXPECT_EQ(c.planners[0].planner, "trrt");
  EXPECT_EQ(c.planners[0].alias, "");
  EXPECT_EQ(c.planners[0].line, 29);
}

TEST(BenchmarkConfig, ReadsPliantKeys) {
  const BenchmarkConfig c =
      ParseBench(Config("",
                        "pliant.objective = weighted\npliant.p = 0.25\npliant.variant = per_state\n"
                        "pliant.seed = 42\npliant.grace = 3\nsave_paths = best\nsimplify = 0\n"
                        "output = logs\n"));
  EXPECT_EQ(c.benchmark.objective, "weighted");
  EXPECT_EQ(c.benchmark.p, 0.25);
  EXPECT_EQ(c.benchmark.variant, "per_state");
  EXPECT_EQ(c.benchmark.seed, 42u);
  EXPECT_EQ(c.benchmark.grace, 3.0);
  EXPECT_EQ(c.benchmark.save_paths, SavePaths::kShortest);
  EXPECT_EQ(c.benchmark.output, "logs");
}

TEST(BenchmarkConfig, ReadsTheLearnedObjectiveKeys) {
  const BenchmarkConfig c = ParseBench(Config("",
                                              "pliant.sensitivities = learned/s.ens\npliant.risk = cvar\n"
                                              "pliant.cvar_alpha = 0.25\n"));
  EXPECT_EQ(c.benchmark.sensitivities, "learned/s.ens") << "relative to the config's folder";
  EXPECT_EQ(c.benchmark.risk, "cvar");
  EXPECT_EQ(c.benchmark.cvar_alpha, 0.25);
  const BenchmarkConfig d = ParseBench(Config());
  EXPECT_TRUE(d.benchmark.sensitivities.empty());
  EXPECT_EQ(d.benchmark.risk, "mean");
  EXPECT_EQ(d.benchmark.cvar_alpha, 0.1);
}

TEST(BenchmarkConfigErrors, LearnedObjectiveKeysNeedEachOtherAndTheWeightedObjective) {
  const std::pair<std::string, std::string> cases[] = {
      {"pliant.risk = worst\n", "[benchmark] pliant.risk = 'worst': pliant.risk needs pliant.sensitivities"},
      {"pliant.sensitivities = s.ens\npliant.risk = best\n", "[benchmark] pliant.risk = 'best'"},
      {"pliant.sensitivities = s.ens\npliant.cvar_alpha = 0.5\n",
       "pliant.cvar_alpha needs pliant.sensitivities and pliant.risk = cvar"},
      {"pliant.sensitivities = s.ens\npliant.risk = cvar\npliant.cvar_alpha = 0\n",
       "the CVaR tail fraction must be in (0, 1]"},
      {"pliant.variant = per_state\npliant.sensitivities = s.ens\n", "set pliant.variant = swept"},
      {"pliant.objective = work\npliant.sensitivities = s.ens\n",
       "[benchmark] pliant.sensitivities = 's.ens': the learned objective is weighted; the config asks for the work "
       "objective"},
  };
  for (const auto& [lines, message] : cases) {
    const std::string& config_lines = lines;  // C++17 lambdas cannot capture a structured binding
    const std::string m = ConfigErrorOf([&] { ParseBench(Config("", config_lines)); });
    EXPECT_NE(m.find(message), std::string::npos) << lines << "\n" << m;
  }
}

TEST(BenchmarkConfig, PlannerLinesFollowOmplAppRules) {
  const BenchmarkConfig c =
      ParseBench(Config("trrt.range = 0.1\n"                               // 30: the last trrt (line 29)
                        "rrtstar.range = 0.2\n"                            // 31: creates an rrtstar
                        "rrtstar.name = RRTstar_a\n"                       // 32
                        "rrtstar =\n"                                      // 33: a second rrtstar
                        "rrtstar.name = RRTstar_b\n"                       // 34
                        "rrtstar.range = 0.3\n"                            // 35
                        "problem.longest_valid_segment_fraction = 0.02\n"  // 36: for the most recent config
                        "trrt.init_temperature = 50\n"));                  // 37: still the first trrt
  ASSERT_EQ(c.planners.size(), 3u);
  const BenchmarkPlanner& trrt = c.planners[0];
  EXPECT_EQ(trrt.planner, "trrt");
  ASSERT_EQ(trrt.params.size(), 2u);
  EXPECT_EQ(trrt.params[0].key, "range");
  EXPECT_EQ(trrt.params[0].value, "0.1");
  EXPECT_EQ(trrt.params[0].line, 30);
  EXPECT_EQ(trrt.params[1].key, "init_temperature");
  const BenchmarkPlanner& a = c.planners[1];
  EXPECT_EQ(a.planner, "rrtstar");
  EXPECT_EQ(a.alias, "RRTstar_a");
  EXPECT_EQ(a.line, 31);
  ASSERT_EQ(a.params.size(), 1u);
  EXPECT_EQ(a.params[0].value, "0.2");
  const BenchmarkPlanner& b = c.planners[2];
  EXPECT_EQ(b.alias, "RRTstar_b");
  ASSERT_EQ(b.params.size(), 1u);
  EXPECT_EQ(b.params[0].value, "0.3");
  ASSERT_EQ(b.context.size(), 1u);
  EXPECT_EQ(b.context[0].key, "longest_valid_segment_fraction");
  EXPECT_EQ(b.context[0].value, "0.02");
  EXPECT_TRUE(a.context.empty());
}

TEST(BenchmarkConfig, PerPlannerParetoWeightAppliesToItsConfigOnly) {
  const BenchmarkConfig c = ParseBench(Config("trrt.pliant.p = 0\n"            // 30: the trrt of line 29
                                              "rrtstar =\n"                    // 31
                                              "rrtstar.name = RRTstar_p0.1\n"  // 32
                                              "rrtstar.pliant.p = 0.1\n"       // 33
                                              "rrtstar =\n"),                  // 34: no pliant.p
                                       {"planner:trrt.pliant.p=1"});           // an override replaces line 30
  ASSERT_EQ(c.planners.size(), 3u);
  EXPECT_EQ(c.planners[0].p, 1.0);
  EXPECT_EQ(c.planners[1].p, 0.1);
  EXPECT_EQ(c.planners[1].p_line, 33);
  EXPECT_TRUE(c.planners[1].params.empty());  // not an OMPL parameter
  EXPECT_FALSE(c.planners[2].p.has_value());  // [benchmark] pliant.p (0.5) applies
  EXPECT_EQ(c.benchmark.p, 0.5);
}

TEST(BenchmarkConfig, ProblemKeyBeforeAnyPlannerGoesToTheNextOne) {
  std::string text = Config();
  text.replace(text.find("trrt =\n"), 7, "problem.objective.threshold = 3\ntrrt =\n");
  const BenchmarkConfig c = ParseBench(text);
  ASSERT_EQ(c.planners.size(), 1u);
  ASSERT_EQ(c.planners[0].context.size(), 1u);
  EXPECT_EQ(c.planners[0].context[0].key, "objective.threshold");
}

TEST(BenchmarkConfig, ScenarioByReferenceIsResolvedAgainstTheConfigFolder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pliant_benchmark_config_test";
  std::filesystem::create_directories(dir / "bench");
  std::ofstream(dir / "scene.cfg") << kScenario;
  std::ofstream(dir / "bench" / "b.cfg") << "[benchmark]\npliant.scenario = ../scene.cfg\ntime_limit = 1\n"
                                            "mem_limit = 100\nrun_count = 2\n[planner]\nbitrrt =\n";
  const BenchmarkConfig c = LoadBenchmarkConfig(
      (dir / "bench" / "b.cfg").string(), {"pliant.material.wall:sensitivity=3", "benchmark:run_count=5"}, kKnown);
  EXPECT_EQ(c.benchmark.scenario_file, (dir / "scene.cfg").lexically_normal().string());
  EXPECT_EQ(c.scenario.problem.name, "scene");
  ASSERT_EQ(c.scenario.materials.size(), 1u);
  EXPECT_EQ(c.scenario.materials[0].voxel.sensitivity, 3.0f);  // override went to the scenario
  EXPECT_EQ(c.benchmark.run_count, 5);                         // and this one to the config
  EXPECT_EQ(c.benchmark.output, (dir / "bench").lexically_normal().string());
}

TEST(BenchmarkConfig, BundledConfigsParse) {
  for (const char* name : {"triple_wall.cfg", "multi_cost.cfg", "cube_wall.cfg"}) {
    const std::string path = std::string(PLIANT_TEST_DATA_DIR) + "/benchmarks/" + name;
    const BenchmarkConfig c = LoadBenchmarkConfig(path);  // no planner list: names unchecked here
    EXPECT_FALSE(c.planners.empty()) << name;
    EXPECT_EQ(c.scenario.problem.name + ".cfg", name);
  }
  const BenchmarkConfig cube = LoadBenchmarkConfig(std::string(PLIANT_TEST_DATA_DIR) + "/benchmarks/cube_wall.cfg");
  EXPECT_EQ(cube.benchmark.run_count, 30);
  EXPECT_EQ(cube.benchmark.time_limit, 60.0);
  std::set<std::string> names;
  for (const BenchmarkPlanner& p : cube.planners) names.insert(p.planner);
  EXPECT_EQ(names, (std::set<std::string>{"gradienttrrt", "trrt"}));
}

// The stock-planner table (docs/benchmarks.md, issue 14): one config per bundled scenario, each
// running OMPL's five stock planners with OMPL's defaults, 10 runs of 30 s, the `auto` objectives.
TEST(BenchmarkConfig, EveryBundledScenarioHasAStockPlannerConfig) {
  namespace fs = std::filesystem;
  const fs::path data(PLIANT_TEST_DATA_DIR);
  std::set<std::string> scenarios, stock;
  for (const auto& e : fs::directory_iterator(data / "scenarios")) {
    if (e.path().extension() == ".cfg") scenarios.insert(e.path().stem().string());
  }
  for (const auto& e : fs::directory_iterator(data / "benchmarks" / "stock")) {
    if (e.path().extension() == ".cfg") stock.insert(e.path().stem().string());
  }
  EXPECT_EQ(stock, scenarios);
  for (const std::string& name : stock) {
    const BenchmarkConfig c = LoadBenchmarkConfig((data / "benchmarks" / "stock" / (name + ".cfg")).string());
    EXPECT_EQ(c.scenario.problem.name, name);
    EXPECT_EQ(fs::path(c.benchmark.scenario_file).filename().string(), name + ".cfg");
    EXPECT_EQ(c.benchmark.run_count, 10) << name;
    EXPECT_EQ(c.benchmark.time_limit, 30.0) << name;
    EXPECT_EQ(c.benchmark.objective, "auto") << name;
    std::set<std::string> planners;
    for (const BenchmarkPlanner& p : c.planners) {
      planners.insert(p.planner);
      EXPECT_TRUE(p.params.empty()) << name << " " << p.planner << ": OMPL's defaults";
    }
    EXPECT_EQ(planners, (std::set<std::string>{"bitrrt", "prmstar", "rrtconnect", "rrtstar", "trrt"})) << name;
  }
}

// The cube-wall study (issue 10): its configs parse, and every placement of placements.txt,
// applied as the -D overrides scripts/cube_wall_study.py passes, gives a start and a goal that
// are feasible on the published scene (so no run of the study is wasted on a bad placement).
TEST(BenchmarkConfig, CubeWallStudyPlacementsAreFeasible) {
  const std::string dir = std::string(PLIANT_TEST_DATA_DIR) + "/benchmarks/cube_wall_study/";
  const BenchmarkConfig tuning = LoadBenchmarkConfig(dir + "tuning.cfg");
  EXPECT_EQ(tuning.planners.size(), 7u);
  std::ifstream placements(dir + "placements.txt");
  ASSERT_TRUE(placements.good());
  std::string line;
  int rows = 0;
  while (std::getline(placements, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    std::string name;
    double v[8];
    in >> name;
    for (double& x : v) in >> x;
    ASSERT_FALSE(in.fail()) << line;
    SCOPED_TRACE(name);
    std::vector<std::string> overrides;
    const char* keys[] = {"x", "y", "z", "theta"};
    for (int k = 0; k < 8; ++k)
      overrides.push_back(std::string("problem:") + (k < 4 ? "start." : "goal.") + keys[k % 4] + "=" + std::to_string(v[k]));
    const BenchmarkConfig c = LoadBenchmarkConfig(dir + "study.cfg", overrides);
    ASSERT_EQ(c.planners.size(), 7u);
    EXPECT_EQ(c.benchmark.run_count, 30);
    deform::DeformationCostModelParams params;
    params.out_of_bounds = ScenarioOutOfBounds(c.scenario);
    const deform::DeformationCostModel model(BuildEnvironment(c.scenario), BuildBody(c.scenario), params);
    EXPECT_TRUE(model.EvaluateState(c.scenario.problem.start.ToIsometry()).feasible);
    EXPECT_TRUE(model.EvaluateState(c.scenario.problem.goal.ToIsometry()).feasible);
    EXPECT_NEAR(c.scenario.problem.goal.position.x(), v[4], 1e-6);
    ++rows;
  }
  EXPECT_GE(rows, 5);
}

TEST(BenchmarkConfig, RunSeedIsDeterministicDistinctAndPositive) {
  EXPECT_EQ(RunSeed(1, 0, 0), RunSeed(1, 0, 0));
  std::set<std::uint32_t> seeds;
  for (std::size_t k = 0; k < 10; ++k)
    for (std::size_t r = 0; r < 100; ++r) {
      const std::uint32_t s = RunSeed(7, k, r);
      EXPECT_GT(s, 0u);
      EXPECT_LT(s, 1u << 31);
      seeds.insert(s);
    }
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(RunSeed(1, 0, 0), RunSeed(2, 0, 0));
  EXPECT_NE(RunSeed(1, 0, 1), RunSeed(1, 1, 0));
}

// ------------------------------------------------------------------------------ bad input

TEST(BenchmarkConfigErrors, UnknownBenchmarkKeyNamesFileLineKeyAndValue) {
  const std::string m = ConfigErrorOf([] { ParseBench(Config("", "max_time = 3\n")); });
  EXPECT_NE(m.find("bench.cfg:28: [benchmark] max_time = '3': unknown key"), std::string::npos) << m;
}

TEST(BenchmarkConfigErrors, MissingRequiredKey) {
  std::string text = Config();
  text.erase(text.find("run_count = 7\n"), 14);
  const std::string m = ConfigErrorOf([&] { ParseBench(text); });
  EXPECT_NE(m.find("[benchmark] is missing required key 'run_count'"), std::string::npos) << m;
}

TEST(BenchmarkConfigErrors, BadValues) {
  const std::pair<std::string, std::string> cases[] = {
      {"time_limit = 2.5", "bench.cfg:25: [benchmark] time_limit = '0': time_limit must be > 0"},
      {"mem_limit = 1024", "bench.cfg:26: [benchmark] mem_limit = 'abc': expected a number"},
      {"run_count = 7", "bench.cfg:27: [benchmark] run_count = '0': run_count must be >= 1"},
      {"run_count = 7", "bench.cfg:27: [benchmark] run_count = '1000000000': run_count must be <= 1000000"},
  };
  const std::string replacement[] = {"time_limit = 0", "mem_limit = abc", "run_count = 0", "run_count = 1000000000"};
  for (std::size_t i = 0; i < std::size(cases); ++i) {
    std::string text = Config();
    text.replace(text.find(cases[i].first), cases[i].first.size(), replacement[i]);
    const std::string m = ConfigErrorOf([&] { ParseBench(text); });
    EXPECT_NE(m.find(cases[i].second), std::string::npos) << m;
  }
  EXPECT_NE(ConfigErrorOf([] { ParseBench(Config("", "pliant.p = 1.5\n")); }).find("[benchmark] pliant.p = '1.5'"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf([] {
              ParseBench(Config("", "pliant.objective = length\n"));
            }).find("[benchmark] pliant.objective = 'length'"),
            std::string::npos);
  EXPECT_NE(
      ConfigErrorOf([] { ParseBench(Config("", "save_paths = some\n")); }).find("[benchmark] save_paths = 'some'"),
      std::string::npos);
  EXPECT_NE(ConfigErrorOf([] { ParseBench(Config("", "simplify = 1\n")); }).find("unmodified path"), std::string::npos);
}

TEST(BenchmarkConfigErrors, UnknownPlannerNamesLineAndValue) {
  const std::string m = ConfigErrorOf([] { ParseBench(Config("fancyrrt =\n")); });
  EXPECT_NE(m.find("bench.cfg:30: [planner] fancyrrt = '': unknown planner 'fancyrrt' (known: bitrrt, rrtstar, trrt)"),
            std::string::npos)
      << m;
  const std::string m2 = ConfigErrorOf([] { ParseBench(Config("fancyrrt.range = 2\n")); });
  EXPECT_NE(m2.find("bench.cfg:30: [planner] fancyrrt.range = '2': unknown planner"), std::string::npos) << m2;
}

TEST(BenchmarkConfigErrors, MalformedPlannerLines) {
  EXPECT_NE(ConfigErrorOf([] {
              ParseBench(Config("trrt = 1\n"));
            }).find("bench.cfg:30: [planner] trrt = '1': a planner line"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf([] {
              ParseBench(Config("trrt.range = 1\ntrrt.range = 2\n"));
            }).find("bench.cfg:31: [planner] trrt.range = '2': parameter set twice"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf([] { ParseBench(Config("trrt.name = a b\n")); }).find("[planner] trrt.name = 'a b'"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf([] {
              ParseBench(Config("problem.start.x = 1\n"));
            }).find("bench.cfg:30: [planner] problem.start.x = '1': unknown per-planner problem key 'start.x'"),
            std::string::npos);
  EXPECT_NE(ConfigErrorOf([] {
              ParseBench(Config("problem.longest_valid_segment_fraction = 2\n"));
            }).find("[planner] problem.longest_valid_segment_fraction = '2': must be in (0, 1]"),
            std::string::npos);
}

TEST(BenchmarkConfigErrors, BadPerPlannerParetoWeight) {
  const std::pair<std::string, std::string> cases[] = {
      {"trrt.pliant.p = 1.5\n", "bench.cfg:30: [planner] trrt.pliant.p = '1.5': the Pareto weight p must be in [0, 1]"},
      {"trrt.pliant.p = -0.1\n",
       "bench.cfg:30: [planner] trrt.pliant.p = '-0.1': the Pareto weight p must be in [0, 1]"},
      {"trrt.pliant.p = nan\n", "bench.cfg:30: [planner] trrt.pliant.p = 'nan': NaN is not allowed"},
      {"trrt.pliant.p = high\n", "bench.cfg:30: [planner] trrt.pliant.p = 'high': expected a number"},
      {"trrt.pliant.p =\n", "bench.cfg:30: [planner] trrt.pliant.p = ''"},
      {"trrt.pliant.p = 0.2\ntrrt.pliant.p = 0.3\n",
       "bench.cfg:31: [planner] trrt.pliant.p = '0.3': pliant.p set twice for this planner config (first at line 30)"},
      {"trrt.pliant.variant = swept\n",
       "bench.cfg:30: [planner] trrt.pliant.variant = 'swept': unknown per-planner pliant key 'pliant.variant' "
       "(known: pliant.p)"},
      {"fancyrrt.pliant.p = 0.2\n", "bench.cfg:30: [planner] fancyrrt.pliant.p = '0.2': unknown planner 'fancyrrt'"},
  };
  for (const auto& c : cases) {  // not a structured binding: C++17 lambdas cannot capture those
    const std::string& lines = c.first;
    const std::string m = ConfigErrorOf([&] { ParseBench(Config(lines)); });
    EXPECT_NE(m.find(c.second), std::string::npos) << lines << " -> " << m;
  }
}

TEST(BenchmarkConfigErrors, TooManyPlannerConfigs) {
  std::string planners;
  for (int k = 0; k <= kMaxPlannerConfigs; ++k) planners += "trrt =\n";
  std::string text = Config();
  text += planners;
  const std::string m = ConfigErrorOf([&] { ParseBench(text); });
  EXPECT_NE(m.find("more than 1000 planner configs"), std::string::npos) << m;
}

TEST(BenchmarkConfigErrors, MissingOrEmptyPlannerSection) {
  std::string text = Config();
  text.erase(text.find("[planner]"));
  EXPECT_NE(ConfigErrorOf([&] { ParseBench(text); }).find("bench.cfg: missing section [planner]"), std::string::npos);
  std::string empty = Config();
  empty.erase(empty.find("trrt =\n"));
  EXPECT_NE(ConfigErrorOf([&] { ParseBench(empty); }).find("bench.cfg:28: [planner] lists no planners"),
            std::string::npos);
  std::string dangling = Config();
  dangling.replace(dangling.find("trrt =\n"), 7, "problem.sampler = gaussian\n");
  EXPECT_NE(ConfigErrorOf([&] {
              ParseBench(dangling);
            }).find("bench.cfg:29: [planner] problem.sampler = 'gaussian': no planner follows it"),
            std::string::npos);
}

TEST(BenchmarkConfigErrors, UnknownSectionOrScenarioKey) {
  EXPECT_NE(ConfigErrorOf([] {
              ParseBench(Config() + "[results]\nx = 1\n");
            }).find("bench.cfg:30: unknown section [results]"),
            std::string::npos);
  std::string text = Config();
  text.insert(text.find("[pliant.grid]"), "speed = 3\n");
  EXPECT_NE(ConfigErrorOf([&] { ParseBench(text); }).find("unknown key 'speed' in [problem]"), std::string::npos);
}

TEST(BenchmarkConfigErrors, MissingConfigFileIsAFileError) {
  EXPECT_EQ(test::FileErrorOf([] { LoadBenchmarkConfig("/nonexistent/b.cfg"); }),
            "/nonexistent/b.cfg: cannot open file: no such file");
}

TEST(BenchmarkConfigErrors, InlineScenarioAndReferenceTogether) {
  const std::string m = ConfigErrorOf([] { ParseBench(Config("", "pliant.scenario = other.cfg\n")); });
  EXPECT_NE(m.find("bench.cfg:28: [benchmark] pliant.scenario = 'other.cfg': the config has its own [problem]"),
            std::string::npos)
      << m;
  // A missing referenced scenario is a FileError about that file, naming the line that refers to it.
  const std::string missing = test::FileErrorOf([] {
    ParseBenchmarkConfig(
        "[benchmark]\npliant.scenario = nowhere.cfg\ntime_limit = 1\nmem_limit = 1\nrun_count = 1\n"
        "[planner]\ntrrt =\n",
        "dir/b.cfg");
  });
  EXPECT_EQ(missing,
            "dir/nowhere.cfg: no such scenario file (named at dir/b.cfg:2: [benchmark] pliant.scenario = 'nowhere.cfg')");
}

// OMPL.app's objective names are taken (OMPL.app's AppBase and CFGBenchmark spellings); others
// are refused naming the choices.
TEST(BenchmarkConfigErrors, ProblemObjectiveIsOursOrOmplApps) {
  for (const char* name : {"length", "max min clearance", "mechanical_work"}) {
    std::string text = Config();
    text.insert(text.find("[pliant.grid]"), std::string("objective = ") + name + "\n");
    EXPECT_EQ(ParseBench(text).benchmark.objective, name);
  }
  std::string text = Config();
  text.insert(text.find("[pliant.grid]"), "objective = smoothness\n");
  EXPECT_NE(ConfigErrorOf([&] { ParseBench(text); }).find("[problem] objective = 'smoothness': pliant bench supports"),
            std::string::npos);
  std::string work = Config("", "pliant.objective = integral\n");
  work.insert(work.find("[pliant.grid]"), "objective = work\n");
  EXPECT_NE(ConfigErrorOf([&] { ParseBench(work); }).find("contradicts [problem] objective = work"), std::string::npos);
}

TEST(BenchmarkConfigErrors, BadOverride) {
  EXPECT_NE(ConfigErrorOf([] {
              ParseBench(Config(), {"benchmark:speed=3"});
            }).find("bench.cfg: override 'benchmark:speed=3': [benchmark] speed = '3': unknown key"),
            std::string::npos);
}

}  // namespace
}  // namespace pliant::io
