// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Scenario files to contact simulators: a rigid-body scene names its coordinates; the Panda
/// peg-in-hole robot scene (shared data; skips when absent) builds the arm with its peg and
/// self-collision pairs, starts and ends free, and a noise-free command from its start puts the
/// peg in the hole through contact; a scene without [pliant.sim] is refused; the convex-region
/// labels: the maze's given regions by bit at its start and goal, the automatic spatial
/// segments when asked for, a region without free cells named by its section, and the Panda's
/// automatic segments.
#include <pliant/app/simulation_problem.h>

#include <bitset>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <pliant/io/scenario.h>
#include <pliant/model/articulated_cost_model.h>
#include <support/expect_throws_message.h>

#include "pliant_test/test_data.h"
#include "support/config_error_message.h"
#include "support/data_files.h"

namespace pliant::app {
namespace {

const std::string kScenarios = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/";
using test::kSharedDataDir;

TEST(SimulationProblem, RigidBodyScenesNameTheirCoordinates) {
  const SimulationProblem p = LoadSimulationProblem(kScenarios + "peg_in_hole.cfg");
  EXPECT_EQ(p.name, "peg_in_hole");
  EXPECT_EQ(p.coordinates, (std::vector<std::string>{"x", "y", "z", "qx", "qy", "qz", "qw"}));
  EXPECT_TRUE(p.quaternion);
  EXPECT_EQ(p.trace_body, 0);
  EXPECT_TRUE(p.simulator->params().self_collision_pairs.empty());
  EXPECT_EQ(p.noise_model, "additive");
}

TEST(SimulationProblem, ScenesWithoutTheSimulatorSectionAreRefused) {
  EXPECT_NE(test::ConfigErrorOf([] {
              LoadSimulationProblem(kScenarios + "triple_wall.cfg");
            }).find("has no [pliant.sim] section"),
            std::string::npos);
}

TEST(SimulationProblem, ThePandaPutsItsPegInTheHoleThroughContact) {
  const std::string urdf = kSharedDataDir + "/example-robot-data/robots/panda_description/urdf/panda.urdf";
  if (!std::ifstream(urdf).good())
    GTEST_SKIP() << "Panda URDF not found at " << urdf << " (set PLIANT_SHARED_DATA_DIR)";
  const SimulationProblem p =
      LoadSimulationProblem(kScenarios + "panda_peg_in_hole.cfg", {"pliant.robot:data_dir=" + kSharedDataDir});
  const auto& arm = dynamic_cast<const model::ArticulatedCostModel&>(*p.robot);
  EXPECT_EQ(p.coordinates.size(), 8u);
  EXPECT_EQ(p.coordinates.front(), "panda_joint1");
  EXPECT_FALSE(p.quaternion);
  EXPECT_EQ(p.trace_body, arm.tree().FindLink("panda_hand")) << "the peg's link";
  EXPECT_FALSE(p.simulator->params().self_collision_pairs.empty());
  EXPECT_TRUE(p.simulator->IsFree(p.start));
  EXPECT_TRUE(p.simulator->IsFree(p.goal));
  // The peg's tip (22 cm along the hand's axis) at the goal lies in the hole.
  const auto tip = [&](const Eigen::VectorXd& q) {
    return Eigen::Vector3d(p.robot->BodyPoses(q)[static_cast<std::size_t>(p.trace_body)] * Eigen::Vector3d(0, 0, 0.22));
  };
  const Eigen::Vector3d goal_tip = tip(p.goal);
  EXPECT_NEAR(goal_tip.x(), 0.50, 1e-3);
  EXPECT_NEAR(goal_tip.y(), 0.0, 1e-3);
  EXPECT_NEAR(goal_tip.z(), 0.05, 1e-3);
  const sim::SimulationResult r = p.simulator->Simulate(p.start, p.goal, {}, nullptr);
  EXPECT_TRUE(r.contact) << "the peg meets the rim on the way";
  EXPECT_TRUE(r.reached);
  const Eigen::Vector3d end = tip(r.q);
  EXPECT_LT(std::abs(end.x() - 0.50), 0.03);
  EXPECT_LT(std::abs(end.y()), 0.03);
  EXPECT_LT(end.z(), 0.15) << "below the plate's top";
  EXPECT_TRUE(p.simulator->IsFree(r.q));
  // Robot scenarios label free space by spatial segments.
  ASSERT_NE(p.regions, nullptr);
  EXPECT_GE(p.regions->num_regions(), 1);
  EXPECT_NE(p.regions->Mask(tip(p.start)), 0u);
}

using test::DataScenario;

TEST(SimulationProblem, TheMazeCarriesItsGivenRegions) {
  const SimulationProblem problem = MakeSimulationProblem(io::LoadScenario(DataScenario("se2_maze.cfg")));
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
      MakeSimulationProblem(io::LoadScenario(DataScenario("se2_maze.cfg"), {"pliant.sim:regions=automatic"}));
  // Three rooms, each split where the corridors cross it (the distance field peaks there).
  EXPECT_EQ(problem.regions->num_regions(), 6);
  EXPECT_EQ(problem.regions->names()[0], "segment_0");
  for (const std::uint64_t mask : problem.regions->masks().values()) ASSERT_LE(std::bitset<64>(mask).count(), 1u);
  EXPECT_NE(problem.regions->Mask(Eigen::Vector3d(7.75, 7.75, 0)),
            problem.regions->Mask(Eigen::Vector3d(0.75, 0.75, 0)));
}

TEST(SimulationProblem, ARegionWithoutFreeCellsNamesItsSection) {
  // The maze's bottom-left corner is wall: a region there holds no free cell.
  const io::Scenario scenario =
      io::LoadScenario(DataScenario("se2_maze.cfg"),
                       {"pliant.region.room_left:min=0 0 -0.5625", "pliant.region.room_left:max=0.5 0.5 0.4375"});
  PLIANT_EXPECT_THROWS_MESSAGE(MakeSimulationProblem(scenario), io::ConfigError,
                               "se2_maze.cfg:" + std::to_string(scenario.regions[0].line) +
                                   ": [pliant.region.room_left] ConvexRegionGrid::FromBoxes: region 'room_left' (min "
                                   "(0, 0, -0.5625), max (0.5, 0.5, 0.4375)) contains no free cell centre");
}

}  // namespace
}  // namespace pliant::app
