// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `[pliant.sim]`: per-axis values expand to the state space's tangent axes, defaults are the
/// thesis' solver defaults and the problem's threshold, each noise model reads its keys (the
/// binned one its samples file, relative to the scenario), and every class of bad input is a
/// ConfigError naming the file, the line, the key and the value.
#include <pliant/io/scenario.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include <support/expect_throws_message.h>

namespace pliant::io {
namespace {

// A small se2 scenario with the given [pliant.sim] body.
std::string Text(const std::string& sim) {
  return R"([problem]
statespace = se2
start.x = 0.5
start.y = 0.5
start.theta = 0
goal.x = 1.5
goal.y = 1.5
goal.theta = 0
threshold = 0.2

[pliant.grid]
resolution = 0.1
dims = 20 20 1

[pliant.material.robot]
deformability = 0
sensitivity = 1
object_id = 0

[pliant.body]
resolution = 0.1

[pliant.body.box.b]
size = 0.25 0.25 0.05
material = robot

[pliant.sim]
)" + sim;
}

Scenario ParseSimulation(const std::string& sim, const std::string& name = "t.cfg") {
  return ParseScenario(Text(sim), name, {});
}

TEST(ScenarioSimulation, PerAxisValuesDefaultsAndTheThreshold) {
  const Scenario s = ParseSimulation("kp = 0.5\nvelocity_limit = 1 1 0.125\nkd = 0.1\n");
  ASSERT_TRUE(s.simulation.has_value());
  const sim::ContactSimulatorParams& p = s.simulation->params;
  EXPECT_EQ(p.controller.kp, Eigen::Vector3d::Constant(0.5));
  EXPECT_EQ(p.controller.velocity_limit, Eigen::Vector3d(1, 1, 0.125));
  EXPECT_EQ(p.controller.ki, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.controller.kd, Eigen::Vector3d::Constant(0.1));
  EXPECT_EQ(p.controller_frequency, 10.0);
  EXPECT_EQ(p.duration, 10.0);
  EXPECT_EQ(p.max_resolver_iterations, 25);
  EXPECT_EQ(p.reached_distance, std::optional<double>(0.2));
  EXPECT_TRUE(s.simulation->noise.empty());
  EXPECT_EQ(s.simulation->noise_model, "none");
  EXPECT_EQ(s.simulation->particles, 24);
}

TEST(ScenarioSimulation, NoiseModelsReadTheirKeys) {
  const Scenario a = ParseSimulation("kp = 1\nvelocity_limit = 1\nnoise = additive\nnoise.bound = 0.1 0.1 0.01\n");
  ASSERT_EQ(a.simulation->noise.size(), 3u);
  EXPECT_EQ(std::get<sim::AdditiveNoise>(a.simulation->noise[2]).bound, 0.01);
  EXPECT_EQ(std::get<sim::AdditiveNoise>(a.simulation->noise[0]).stddev, 0.5);
  const Scenario t = ParseSimulation(
      "kp = 1\nvelocity_limit = 1\nnoise = thesis\nnoise.stddev = 0.3\nnoise.k_prop = 0.2\n"
      "noise.k_min = 0.05\n");
  const auto& thesis = std::get<sim::ThesisNoise>(t.simulation->noise[1]);
  EXPECT_EQ(thesis.stddev, 0.3);
  EXPECT_EQ(thesis.k_prop, 0.2);
  EXPECT_EQ(thesis.k_min, 0.05);

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pliant_scenario_simulation_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "v.csv") << "axis,commanded,actual\n0,0.1,0.12\n0,0.5,0.45\n2,0.2,0.2\n";
  const Scenario b = ParseSimulation(
      "kp = 1\nvelocity_limit = 1\nnoise = binned\nnoise.samples = v.csv\nnoise.bins = 1\n", (dir / "t.cfg").string());
  ASSERT_EQ(b.simulation->noise.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<sim::BinnedNoise>(b.simulation->noise[0]));
  EXPECT_TRUE(std::holds_alternative<sim::NoActuationNoise>(b.simulation->noise[1])) << "no samples: exact";
  std::ofstream(dir / "w.csv") << "axis,commanded,actual\n5,0.1,0.12\n";
  PLIANT_EXPECT_THROWS_MESSAGE(
      ParseSimulation("kp = 1\nvelocity_limit = 1\nnoise = binned\nnoise.samples = w.csv\n", (dir / "t.cfg").string()),
      ConfigError, "samples of axis 5, the robot has 3 axes");
  PLIANT_EXPECT_THROWS_MESSAGE(
      ParseSimulation("kp = 1\nvelocity_limit = 1\nnoise = binned\nnoise.samples = missing.csv\n",
                      (dir / "t.cfg").string()),
      FileError, "missing.csv");
  std::filesystem::remove_all(dir);
}

TEST(ScenarioSimulation, BadInputsNameFileLineKeyAndValue) {
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("velocity_limit = 1\n"), ConfigError, "missing required key 'kp'");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1 2\nvelocity_limit = 1\n"), ConfigError,
                               "t.cfg:28: [pliant.sim] kp = '1 2': needs 1 value or 3 (one per tangent axis), got 2");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = -1\nvelocity_limit = 1\n"), ConfigError,
                               "kp must be >= 0 (axis 0)");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1\nvelocity_limit = 1 0 1\n"), ConfigError,
                               "velocity_limit must be > 0 (axis 1)");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = nan\nvelocity_limit = 1\n"), ConfigError, "kp = 'nan'");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1\nvelocity_limit = 1\nstiffness = 3\n"), ConfigError,
                               "unknown key 'stiffness'");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1\nvelocity_limit = 1\nnoise = gaussian\n"), ConfigError,
                               "noise = 'gaussian'");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1\nvelocity_limit = 1\nnoise = additive\n"), ConfigError,
                               "noise = additive needs 'noise.bound'");
  PLIANT_EXPECT_THROWS_MESSAGE(
      ParseSimulation("kp = 1\nvelocity_limit = 1\nnoise = thesis\nnoise.k_prop = 1\nnoise.k_min = 0\n"
                      "noise.bound = 0.1\n"),
      ConfigError, "noise.bound = '0.1': is not used by noise = thesis");
  EXPECT_TRUE(
      ParseSimulation("kp = 1\nvelocity_limit = 1\nnoise = none\nnoise.bound = 0.1\n").simulation->noise.empty())
      << "noise = none leaves another model's parameters be";
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1\nvelocity_limit = 1\nduration = 0\n"), ConfigError,
                               "duration = '0'");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1\nvelocity_limit = 1\nduration = 1e9\n"), ConfigError,
                               "more than 1e7");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1\nvelocity_limit = 1\nmicro_step_cells = 2\n"), ConfigError,
                               "micro_step_cells = '2': must be in (0, 1]");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseSimulation("kp = 1\nvelocity_limit = 1\nparticles = 0\n"), ConfigError,
                               "particles = '0'");
}

// [pliant.region.NAME] sections after a minimal [pliant.sim] (the grid spans (0,0,0)..(2,2,0.1)).
Scenario ParseRegions(const std::string& sim, const std::string& regions) {
  return ParseSimulation("kp = 1\nvelocity_limit = 1\n" + sim + regions);
}

TEST(ScenarioSimulation, RegionsAreGivenWithRegionSectionsElseAutomatic) {
  const Scenario automatic = ParseRegions("", "");
  EXPECT_EQ(automatic.simulation->regions, ScenarioRegionSource::kAutomatic);
  EXPECT_FALSE(automatic.simulation->regions_threshold.has_value());
  EXPECT_TRUE(automatic.regions.empty());

  const Scenario given = ParseRegions("",
                                      "[pliant.region.b]\nmin = 1 0 0\nmax = 2 2 0.1\n"
                                      "[pliant.region.a]\nmin = 0 0 0\nmax = 1.05 2 0.1\n");
  EXPECT_EQ(given.simulation->regions, ScenarioRegionSource::kGiven);
  ASSERT_EQ(given.regions.size(), 2u);
  EXPECT_EQ(given.regions[0].name, "b") << "file order is bit order";
  EXPECT_EQ(given.regions[0].line, 30);
  EXPECT_EQ(given.regions[1].name, "a");
  EXPECT_EQ(given.regions[1].min, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(given.regions[1].max, Eigen::Vector3d(1.05, 2, 0.1));

  const Scenario chosen =
      ParseRegions("regions = automatic\nregions.threshold = 0.3\n", "[pliant.region.a]\nmin = 0 0 0\nmax = 1 1 0.1\n");
  EXPECT_EQ(chosen.simulation->regions, ScenarioRegionSource::kAutomatic);
  EXPECT_EQ(chosen.simulation->regions_threshold, std::optional<double>(0.3));
  EXPECT_EQ(chosen.regions.size(), 1u) << "still read (and checked)";
}

TEST(ScenarioSimulation, BadRegionsNameFileLineKeyAndValue) {
  const std::string a = "[pliant.region.a]\n";
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("", a + "min = 0 0 0\nmax = 2.5 2 0.1\n"), ConfigError,
                               "t.cfg:32: [pliant.region.a] max = '2.5 2 0.1': lies outside the grid bounds (0, 0, 0) "
                               ".. (2, 2, 0.1)");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("", a + "min = -0.1 0 0\nmax = 1 1 0.1\n"), ConfigError,
                               "t.cfg:31: [pliant.region.a] min = '-0.1 0 0': lies outside the grid bounds");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("", a + "min = 1 0 0\nmax = 1 1 0.1\n"), ConfigError,
                               "t.cfg:32: [pliant.region.a] max = '1 1 0.1': max must exceed min (1, 0, 0)");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("", a + "min = nan 0 0\nmax = 1 1 0.1\n"), ConfigError, "min = 'nan 0 0'");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("", a + "min = 0 0 0\n"), ConfigError, "missing required key 'max'");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("", a + "min = 0 0 0\nmax = 1 1 0.1\nsize = 1 1 1\n"), ConfigError,
                               "unknown key 'size'");
  PLIANT_EXPECT_THROWS_MESSAGE(
      ParseRegions("", a + "min = 0 0 0\nmax = 1 1 0.1\n" + a + "min = 0 0 0\nmax = 1 1 0.1\n"), ConfigError,
      "duplicate section [pliant.region.a] (first at line 30)");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("", "[pliant.region.]\nmin = 0 0 0\nmax = 1 1 0.1\n"), ConfigError,
                               "needs a name after 'pliant.region.'");
  std::string many;
  for (int k = 0; k < 65; ++k) many += "[pliant.region.r" + std::to_string(k) + "]\nmin = 0 0 0\nmax = 1 1 0.1\n";
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("", many), ConfigError,
                               "[pliant.region.r64] is region 65; at most 64 fit in the 64-bit cell masks");
  PLIANT_EXPECT_THROWS_MESSAGE(
      ParseRegions("regions = given\n", ""), ConfigError,
      "t.cfg:30: [pliant.sim] regions = 'given': needs at least one [pliant.region.NAME] section");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("regions = convex\n", ""), ConfigError, "regions = 'convex'");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("regions.threshold = -1\n", ""), ConfigError,
                               "regions.threshold = '-1': must be >= 0 (metres)");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("regions.threshold = 0.2\n", a + "min = 0 0 0\nmax = 1 1 0.1\n"),
                               ConfigError, "regions.threshold = '0.2': is not used by regions = given");
  PLIANT_EXPECT_THROWS_MESSAGE(ParseRegions("regions.size = 2\n", ""), ConfigError, "unknown key 'regions.size'");
}

}  // namespace
}  // namespace pliant::io
