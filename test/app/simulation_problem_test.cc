// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// SimulationProblem's convex-region labels: the maze's given regions by bit at its start and
/// goal, the automatic spatial segments when asked for, and a region without free cells named
/// by its section.
#include <pliant/app/simulation_problem.h>

#include <bitset>
#include <string>

#include <gtest/gtest.h>

#include <pliant/io/scenario.h>
#include <support/expect_throws_message.h>

#include "pliant_test/test_data.h"

namespace pliant::app {
namespace {

std::string File(const std::string& name) { return std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/" + name; }

TEST(SimulationProblem, TheMazeCarriesItsGivenRegions) {
  const SimulationProblem problem = MakeSimulationProblem(io::LoadScenario(File("se2_maze.cfg")));
  ASSERT_NE(problem.regions, nullptr);
  EXPECT_EQ(problem.regions->names(),
            (std::vector<std::string>{"room_left", "room_middle", "room_right", "corridor_top", "corridor_bottom"}));
  // Start (7.75, 7.75): the right room where the top corridor crosses it; goal: the left room.
  EXPECT_EQ(problem.regions->Mask(Eigen::Vector3d(7.75, 7.75, 0)), 0b01100u);
  EXPECT_EQ(problem.regions->Mask(Eigen::Vector3d(0.75, 0.75, 0)), 0b00001u);
  EXPECT_EQ(problem.regions->Mask(Eigen::Vector3d(3.25, 5, 0)), 0u) << "a wall";
  EXPECT_TRUE(problem.regions->geometry().X_WG().isApprox(problem.robot->environment().geometry().X_WG()));
}

TEST(SimulationProblem, AutomaticRegionsAreSpatialSegments) {
  const SimulationProblem problem =
      MakeSimulationProblem(io::LoadScenario(File("se2_maze.cfg"), {"pliant.sim:regions=automatic"}));
  // Three rooms, each split where the corridors cross it (the distance field peaks there).
  EXPECT_EQ(problem.regions->num_regions(), 6);
  EXPECT_EQ(problem.regions->names()[0], "segment_0");
  for (const std::uint64_t mask : problem.regions->masks().values()) ASSERT_LE(std::bitset<64>(mask).count(), 1u);
  EXPECT_NE(problem.regions->Mask(Eigen::Vector3d(7.75, 7.75, 0)),
            problem.regions->Mask(Eigen::Vector3d(0.75, 0.75, 0)));
}

TEST(SimulationProblem, ARegionWithoutFreeCellsNamesItsSection) {
  // The maze's bottom-left corner is wall: a region there holds no free cell.
  const io::Scenario scenario = io::LoadScenario(
      File("se2_maze.cfg"), {"pliant.region.room_left:min=0 0 -0.5625", "pliant.region.room_left:max=0.5 0.5 0.4375"});
  PLIANT_EXPECT_THROWS_MESSAGE(MakeSimulationProblem(scenario), io::ConfigError,
                               "se2_maze.cfg:" + std::to_string(scenario.regions[0].line) +
                                   ": [pliant.region.room_left] ConvexRegionGrid::FromBoxes: region 'room_left' (min "
                                   "(0, 0, -0.5625), max (0.5, 0.5, 0.4375)) contains no free cell centre");
}

}  // namespace
}  // namespace pliant::app
