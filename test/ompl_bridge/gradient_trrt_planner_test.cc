// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of GradientTrrtPlanner: the bundled triple-wall (R^3, SE(2)) and cube-wall (SE(3))
/// scenarios solved through the registry and re-validated with EvaluatePath, parameters
/// through the registry, clear() and re-solve, termination, planner data.
#include <pliant/ompl_bridge/gradient_trrt_planner.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl_bridge/planning_fixture.h>
#include <pliant/app.h>
#include <pliant/ompl_bridge.h>
#include <support/expect_throws_message.h>

#include "pliant_test/test_data.h"

#include "support/data_files.h"

namespace pliant::ompl_bridge {
using namespace app;  // scenario files in, OMPL problems out
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using test::DataScenario;

DeformationProblem Problem(const std::string& file, const std::vector<std::string>& overrides = {}) {
  ProblemOptions options;
  options.planner_name = "gradienttrrt";
  return MakeDeformationProblem(io::LoadScenario(DataScenario(file), overrides), options);
}

/// Solves `problem` with the registry's "gradienttrrt" and re-validates the path.
void ExpectSolvesAndValidates(const DeformationProblem& problem, const std::map<std::string, std::string>& params = {}) {
  og::SimpleSetup& ss = *problem.setup;
  EXPECT_EQ(problem.objective, ObjectiveKind::kWork);
  ASSERT_NE(dynamic_cast<const DeformationWorkObjective*>(ss.getOptimizationObjective().get()), nullptr);
  const ob::PlannerPtr planner = PlannerRegistry::Default().Allocate("gradienttrrt", ss.getSpaceInformation(), params);
  ASSERT_NE(dynamic_cast<GradientTrrtPlanner*>(planner.get()), nullptr);
  EXPECT_EQ(planner->getName(), "GradientTRRT");
  ss.setPlanner(planner);
  const ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(60.0));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
  const og::PathGeometric& path = ss.getSolutionPath();
  EXPECT_TRUE(path.check());
  EXPECT_EQ(ss.getSpaceInformation()->distance(path.getState(0), ss.getProblemDefinition()->getStartState(0)), 0.0);
  EXPECT_TRUE(ss.getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
  const PathReport report = EvaluatePath(problem, path);
  EXPECT_TRUE(report.feasible);
  EXPECT_TRUE(std::isfinite(report.deformation_cost));
  EXPECT_TRUE(ss.getOptimizationObjective()->isFinite(path.cost(ss.getOptimizationObjective())));

  const auto* ours = planner->as<GradientTrrtPlanner>();
  const planning::GradientTrrtStats stats = ours->stats();
  EXPECT_GT(stats.iterations, 0);
  ob::PlannerData data(ss.getSpaceInformation());
  planner->getPlannerData(data);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  EXPECT_EQ(data.numEdges() + 1, data.numVertices());
  EXPECT_EQ(data.properties.at("iterations INTEGER"), std::to_string(stats.iterations));
  EXPECT_EQ(data.properties.at("nodes INTEGER"), std::to_string(data.numVertices()));
  EXPECT_EQ(data.properties.at("gradient pushes INTEGER"), std::to_string(stats.gradient_pushes));
}

TEST(GradientTrrtPlannerTest, SolvesTheTripleWallInR3) {
  ompl::RNG::setSeed(31);
  ExpectSolvesAndValidates(Problem("triple_wall.cfg"));
}

/// The triple wall (soft walls, option 1) in SE(2) at the start's height, built in code (the
/// bundled file cannot put an SE(2) plane at z = start.z).
DeformationProblem TripleWallSE2() {
  const test::TestScene scene = test::TripleWall(1);
  auto model = std::make_shared<const deform::DeformationCostModel>(scene.environment, scene.body);
  const RigidBodyStateMap map(RigidBodySpace::kSE2, scene.start.z());
  auto ss = std::make_shared<og::SimpleSetup>(MakeRigidBodyStateSpace(RigidBodySpace::kSE2, testing::BodyInsideGridBox(scene)));
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<DeformationValidityChecker>(si, model, map));
  si->setMotionValidator(std::make_shared<DeformationMotionValidator>(si, model, map));
  ob::ScopedState<> start(si), goal(si);
  map.FromPose(Eigen::Isometry3d(Eigen::Translation3d(scene.start)), start.get());
  map.FromPose(Eigen::Isometry3d(Eigen::Translation3d(scene.goal)), goal.get());
  ss->setStartAndGoalStates(start, goal, 0.004);
  ss->setOptimizationObjective(std::make_shared<DeformationWorkObjective>(si, model, map));
  return DeformationProblem{model, map, ss, ObjectiveKind::kWork, /*hybrid=*/nullptr, /*probe=*/nullptr,
                            /*learned=*/nullptr};
}

TEST(GradientTrrtPlannerTest, SolvesTheTripleWallInSE2) {
  ompl::RNG::setSeed(32);
  ExpectSolvesAndValidates(TripleWallSE2());
}

TEST(GradientTrrtPlannerTest, SolvesTheSoftCubeWallInSE3AndPushes) {
  ompl::RNG::setSeed(33);
  const DeformationProblem problem = Problem("cube_wall.cfg");
  ExpectSolvesAndValidates(problem);
  const auto* planner = problem.setup->getPlanner()->as<GradientTrrtPlanner>();
  EXPECT_GT(planner->stats().gradient_pushes, 0);
  EXPECT_GT(planner->stats().descent_steps, 0);
}

TEST(GradientTrrtPlannerTest, ParametersGoThroughTheRegistryAndAreChecked) {
  const DeformationProblem problem = Problem("cube_wall.cfg");
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  const PlannerRegistry registry = PlannerRegistry::Default();
  const std::map<std::string, std::string> params = {
      {"range", "0.15"},           {"goal_bias", "0.2"},          {"temp_change_factor", "0.3"},
      {"init_temperature", "50"},  {"frontier_threshold", "0.02"}, {"frontier_node_ratio", "0.4"},
      {"cost_threshold", "1000"},  {"gradient_steps", "12"},       {"gradient_step", "0.004"},
      {"reconnect_after_push", "0"},  {"push_goal_extensions", "1"}};
  const ob::PlannerPtr planner = registry.Allocate("GradientTRRT", si, params);
  for (const auto& [key, value] : params) {
    std::string read;
    ASSERT_TRUE(planner->params().getParam(key, read)) << key;
    EXPECT_EQ(std::stod(read), std::stod(value)) << key;
  }
  const auto* ours = planner->as<GradientTrrtPlanner>();
  EXPECT_EQ(ours->getGradientSteps(), 12);
  EXPECT_EQ(ours->getGradientStep(), 0.004);
  EXPECT_FALSE(ours->getReconnectAfterPush());
  EXPECT_TRUE(ours->getPushGoalExtensions());
  EXPECT_EQ(ours->core_params().transition.cost_threshold, 1000.0);
  // OMPL's printed "inf" (read by the registry as 1e308) stays infinite.
  EXPECT_EQ(registry.Allocate("gradienttrrt", si, {{"cost_threshold", "inf"}})->as<GradientTrrtPlanner>()->getCostThreshold(),
            std::numeric_limits<double>::infinity());
  for (const auto& [key, value] : std::map<std::string, std::string>{{"gradient_step", "-1"},
                                                                     {"gradient_steps", "-1"},
                                                                     {"goal_bias", "1.5"},
                                                                     {"range", "-2"},
                                                                     {"init_temperature", "0"}}) {
    PLIANT_EXPECT_INVALID_ARGUMENT(registry.Allocate("gradienttrrt", si, {{key, value}}), "'" + value + "'");
  }
  PLIANT_EXPECT_INVALID_ARGUMENT(planner->as<GradientTrrtPlanner>()->setGradientStep(-0.5),
                                 "gradient_step must be finite and >= 0 (0 = auto), got -0.5");
  EXPECT_EQ(ResolveObjective(ObjectiveKind::kAuto, "gradienttrrt"), ObjectiveKind::kWork);
}

TEST(GradientTrrtPlannerTest, AutoRangeAndFrontierFollowTheSpaceExtent) {
  const DeformationProblem problem = Problem("cube_wall.cfg");
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  const ob::PlannerPtr planner = PlannerRegistry::Default().Allocate("gradienttrrt", si);
  EXPECT_EQ(planner->as<GradientTrrtPlanner>()->getRange(), 0.0);
  planner->setProblemDefinition(problem.setup->getProblemDefinition());
  planner->setup();
  const double extent = si->getMaximumExtent();
  EXPECT_DOUBLE_EQ(planner->as<GradientTrrtPlanner>()->getRange(), GradientTrrtPlanner::kAutoRangeFraction * extent);
  EXPECT_DOUBLE_EQ(planner->as<GradientTrrtPlanner>()->getFrontierThreshold(),
                   GradientTrrtPlanner::kAutoFrontierFraction * extent);
  EXPECT_DOUBLE_EQ(planner->as<GradientTrrtPlanner>()->getGradientStep(),
                   GradientTrrtPlanner::kAutoGradientStepCells * 0.01);  // cube_wall: 1 cm cells
  // og::TRRT's rule: 0.2 · extent · 0.175.
  EXPECT_DOUBLE_EQ(GradientTrrtPlanner::kAutoRangeFraction, 0.2 * 0.175);
}

TEST(GradientTrrtPlannerTest, StopsWhenToldClearsAndSolvesAgain) {
  ompl::RNG::setSeed(34);
  const DeformationProblem problem = Problem("triple_wall.cfg");
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  const ob::PlannerPtr planner = PlannerRegistry::Default().Allocate("gradienttrrt", si);
  const ob::ProblemDefinitionPtr& pdef = problem.setup->getProblemDefinition();
  planner->setProblemDefinition(pdef);
  planner->setup();
  EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(pdef->hasSolution());
  EXPECT_EQ(planner->as<GradientTrrtPlanner>()->stats().iterations, 0);
  // A short run may end approximate; a long one exact, continuing the same tree.
  ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(60.0));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
  const long long first = planner->as<GradientTrrtPlanner>()->stats().iterations;
  EXPECT_GT(first, 0);
  planner->clear();
  pdef->clearSolutionPaths();
  EXPECT_EQ(planner->as<GradientTrrtPlanner>()->stats().iterations, 0);
  ob::PlannerData empty(si);
  planner->getPlannerData(empty);
  EXPECT_EQ(empty.numVertices(), 0u);
  status = planner->solve(ob::timedPlannerTerminationCondition(60.0));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
  EXPECT_TRUE(pdef->getSolutionPath()->as<og::PathGeometric>()->check());
}

TEST(GradientTrrtPlannerTest, RegistryNeedsADeformationChecker) {
  auto si = std::make_shared<ob::SpaceInformation>(
      MakeRigidBodyStateSpace(RigidBodySpace::kTranslation3, Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())));
  si->setStateValidityChecker([](const ob::State*) { return true; });
  PLIANT_EXPECT_INVALID_ARGUMENT(GradientTrrtPlanner::Allocate(si), "not a pliant::ompl_bridge::DeformationValidityChecker");
}

}  // namespace
}  // namespace pliant::ompl_bridge
