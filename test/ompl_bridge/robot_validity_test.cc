// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// DeformationValidityChecker over an arm's collision::HybridCostModel (the exact rigid check),
/// through the folding-arm robot scenario
/// (test/data/scenarios/folding_arm.cfg): self-collision and rigid-shape collision make states
/// and motions invalid, stock RRTConnect never returns a path with a colliding sample, and a
/// start or goal in collision is rejected naming the pair.
#include <pliant/ompl_bridge/deformation_validity_checker.h>

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app/robot_problem.h>

#include "pliant_test/test_data.h"
#include "support/expect_throws_message.h"

namespace pliant::ompl_bridge {
using namespace app;  // scenario files in, OMPL problems out
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const std::string kFoldingArmScenario = std::string(PLIANT_TEST_FIXTURE_DIR) + "/scenarios/folding_arm.cfg";

RobotProblem Make(const std::vector<std::string>& overrides = {}) {
  ProblemOptions options;
  options.planner_name = "rrtconnect";
  return MakeRobotProblem(io::LoadRobotScenario(kFoldingArmScenario, overrides), options);
}

bool Valid(const RobotProblem& p, const Eigen::VectorXd& q) {
  ob::ScopedState<> s(p.setup->getStateSpace());
  p.map->FromConfiguration(q, s.get());
  return p.setup->getSpaceInformation()->isValid(s.get());
}

bool RigidCollides(const RobotProblem& p, const Eigen::VectorXd& q) {
  model::KinematicData data(*p.tree);
  model::ForwardKinematics(*p.tree, q, &data);
  return p.rigid->Collides(data.X_WL);
}

TEST(RobotValidity, RejectsSelfAndRigidShapeCollisions) {
  const RobotProblem p = Make();
  ASSERT_NE(p.rigid, nullptr);
  EXPECT_EQ(p.rigid->self_pairs().size(), 5u);
  EXPECT_EQ(p.rigid->num_environment_triangles(), 12u);  // the post; the soft pad stays in the grid
  const auto* checker =
      dynamic_cast<const DeformationValidityChecker*>(p.setup->getSpaceInformation()->getStateValidityChecker().get());
  ASSERT_NE(checker, nullptr);
  ASSERT_NE(p.hybrid, nullptr);
  EXPECT_EQ(&checker->cost().model(), p.hybrid.get());
  EXPECT_EQ(p.hybrid->articulated_checker(), p.rigid.get());
  EXPECT_TRUE(Valid(p, Eigen::Vector4d(0, 0, 0, 0)));
  EXPECT_FALSE(Valid(p, Eigen::Vector4d(0, 2.84, 2.84, 0)));          // l1 - l3
  EXPECT_FALSE(Valid(p, Eigen::Vector4d(-3 * M_PI / 4, 0, 0, 0)));    // l3 - post
  EXPECT_TRUE(Valid(p, Eigen::Vector4d(-3 * M_PI / 4 + 0.3, 0, 0, 0)));
  // Self-collision off: the fold is valid, the post still is not.
  const RobotProblem off = Make({"pliant.robot:self_collision=false"});
  EXPECT_TRUE(Valid(off, Eigen::Vector4d(0, 2.84, 2.84, 0)));
  EXPECT_FALSE(Valid(off, Eigen::Vector4d(-3 * M_PI / 4, 0, 0, 0)));
  // Voxel mode and no self-collision: no exact checker at all; the post is judged in the grid.
  const RobotProblem voxel = Make({"pliant.robot:self_collision=false", "pliant.robot:rigid_environment=voxel"});
  EXPECT_EQ(voxel.rigid, nullptr);
  EXPECT_TRUE(Valid(voxel, Eigen::Vector4d(0, 2.84, 2.84, 0)));
  EXPECT_FALSE(Valid(voxel, Eigen::Vector4d(-3 * M_PI / 4, 0, 0, 0)));
}

TEST(RobotValidity, TheDirectMotionFoldsThroughItself) {
  const RobotProblem p = Make();
  const ob::SpaceInformationPtr& si = p.setup->getSpaceInformation();
  const ob::State* start = p.setup->getProblemDefinition()->getStartState(0);
  ob::ScopedState<> goal(si);
  p.map->FromConfiguration(Eigen::Vector4d(0, 1.2, 2.5, 0), goal.get());  // the scenario's goal
  EXPECT_TRUE(si->isValid(start));
  EXPECT_TRUE(si->isValid(goal.get()));
  EXPECT_FALSE(si->checkMotion(start, goal.get()));
  const RobotProblem off = Make({"pliant.robot:self_collision=false"});
  EXPECT_TRUE(off.setup->getSpaceInformation()->checkMotion(start, goal.get()));
}

TEST(RobotValidity, RrtConnectNeverReturnsASelfCollidingPath) {
  ompl::RNG::setSeed(11);
  const RobotProblem p = Make();
  og::SimpleSetup& setup = *p.setup;
  setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
  for (int run = 0; run < 5; ++run) {
    SCOPED_TRACE("run " + std::to_string(run));
    setup.clear();
    ASSERT_TRUE(setup.solve(20.0));
    ASSERT_TRUE(setup.haveExactSolutionPath());
    for (bool simplified : {false, true}) {
      if (simplified) setup.simplifySolution();
      const PathReport report = EvaluatePath(p, setup.getSolutionPath());
      EXPECT_TRUE(report.feasible);
      ASSERT_GT(report.configurations.size(), 2u);
      int colliding = 0;
      for (const Eigen::VectorXd& q : report.configurations) colliding += RigidCollides(p, q);
      EXPECT_EQ(colliding, 0) << (simplified ? "simplified" : "raw") << " path, " << report.configurations.size()
                              << " samples";
    }
  }
}

TEST(RobotValidity, StartOrGoalInCollisionIsRejectedNamingThePair) {
  PLIANT_EXPECT_INVALID_ARGUMENT(Make({"problem:start.q=0 2.84 2.84 0"}),
                                 kFoldingArmScenario +
                                     ": start.q is in collision: l1 touches l3 (exact self-collision check; if "
                                     "these links may touch, list them in [pliant.robot] self_collision.ignore)");
  EXPECT_NO_THROW(Make({"problem:start.q=0 2.84 2.84 0", "pliant.robot:self_collision.ignore=l3 l1"}));
  PLIANT_EXPECT_INVALID_ARGUMENT(Make({"problem:goal.q=-2.356 0 0 0"}),
                                 kFoldingArmScenario +
                                     ": goal.q is in collision: l3 touches environment (exact check of the "
                                     "rigid shapes)");
}

TEST(RobotValidity, RejectsACheckerForAnotherTree) {
  const RobotProblem p = Make();
  model::KinematicTreeBuilder b("one_link");
  b.AddLink("only");
  const model::KinematicTree other = b.Build();
  auto rigid = std::make_shared<const collision::ArticulatedCollisionChecker>(
      other, std::vector<model::TriangleMesh>(1), model::TriangleMesh{});
  PLIANT_EXPECT_INVALID_ARGUMENT(collision::HybridCostModel(p.model, rigid),
                                 "the rigid checker has 1 links, the soft model 7 bodies");
}

}  // namespace
}  // namespace pliant::ompl_bridge
