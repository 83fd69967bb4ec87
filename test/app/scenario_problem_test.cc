// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/app/scenario_problem.h>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/ompl_bridge/deformation_objectives.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <support/expect_throws_message.h>

#include "pliant_test/test_data.h"

#include "support/data_files.h"

namespace pliant::app {
using namespace ompl_bridge;
namespace {

namespace og = ompl::geometric;

using test::DataScenario;

TEST(ScenarioProblem, ObjectiveNamesRoundTripAndAutoFollowsThePlanner) {
  for (const char* name : {"auto", "weighted", "work", "relative_work", "integral"})
    EXPECT_EQ(ToString(ParseObjectiveKind(name)), name);
  PLIANT_EXPECT_INVALID_ARGUMENT(ParseObjectiveKind("best"), "best");
  EXPECT_EQ(ResolveObjective(ObjectiveKind::kAuto, "trrt"), ObjectiveKind::kRelativeWork);
  EXPECT_EQ(ResolveObjective(ObjectiveKind::kAuto, "bitrrt"), ObjectiveKind::kWork);
  EXPECT_EQ(ResolveObjective(ObjectiveKind::kWork, "trrt"), ObjectiveKind::kWork);
  EXPECT_EQ(ResolveObjective(ObjectiveKind::kAuto, "rrtstar"), ObjectiveKind::kWeighted);
  EXPECT_EQ(ResolveObjective(ObjectiveKind::kIntegral, "trrt"), ObjectiveKind::kIntegral);
}

TEST(ScenarioProblem, EveryBundledScenarioBecomesASolvableProblem) {
  ompl::RNG::setSeed(5);
  for (const char* file : {"triple_wall.cfg", "multi_cost.cfg", "cube_wall.cfg"}) {
    SCOPED_TRACE(file);
    ProblemOptions options;
    options.objective = ObjectiveKind::kWeighted;
    options.p = 0.0;
    const DeformationProblem problem = MakeDeformationProblem(io::LoadScenario(DataScenario(file)), options);
    ASSERT_NE(problem.setup, nullptr);
    EXPECT_NE(dynamic_cast<const WeightedDeformationObjective*>(problem.setup->getOptimizationObjective().get()),
              nullptr);
    problem.setup->setPlanner(std::make_shared<og::RRTConnect>(problem.setup->getSpaceInformation()));
    ASSERT_TRUE(problem.setup->solve(10.0));
    ASSERT_TRUE(problem.setup->haveExactSolutionPath());
    const PathReport report = EvaluatePath(problem, problem.setup->getSolutionPath());
    EXPECT_TRUE(report.feasible);
    EXPECT_EQ(report.states, problem.setup->getSolutionPath().getStateCount());
    EXPECT_NEAR(report.length, problem.setup->getSolutionPath().length(), 1e-12);
    EXPECT_LE(report.deformation_cost, report.deformation_cost_per_state + 1e-9);
    // Samples are dense: consecutive poses move no point more than one cell.
    const double r = problem.model->environment().geometry().resolution();
    const std::vector<Eigen::Isometry3d> poses = problem.Poses(report.configurations);
    for (std::size_t k = 1; k < poses.size(); ++k)
      EXPECT_LE((poses[k].translation() - poses[k - 1].translation()).norm(), r + 1e-9);
  }
}

// `[pliant.body] rotation_weight = auto` weighs rotation by the body's radius: on halfsoft
// (a 4 cm cube in a 34 cm volume) OMPL's metric makes a radian as long as the whole scene, and
// stock T-RRT with OMPL's default parameters then crosses the soft half in 1 of 10 runs of
// 30 s; with the body's radius it crosses every seed in about a second (docs/benchmarks.md).
TEST(ScenarioProblem, TheBodyRadiusMetricLetsStockTrrtCrossHalfsoft) {
  const io::Scenario scenario = io::LoadScenario(DataScenario("halfsoft.cfg"), {"pliant.body:rotation_weight=auto"});
  ProblemOptions options;
  options.planner_name = "trrt";
  for (const unsigned seed : {1u, 2u, 3u}) {
    ompl::RNG::setSeed(seed);
    const DeformationProblem problem = MakeDeformationProblem(scenario, options);
    const auto* se3 = problem.setup->getStateSpace()->as<ompl::base::CompoundStateSpace>();
    EXPECT_NEAR(se3->getSubspaceWeight(1), problem.model->body().radius(), 1e-12);
    problem.setup->setPlanner(PlannerRegistry::Default().Allocate("trrt", problem.setup->getSpaceInformation()));
    ASSERT_TRUE(problem.setup->solve(60.0)) << seed;
    EXPECT_TRUE(problem.setup->haveExactSolutionPath()) << seed;
    EXPECT_TRUE(EvaluatePath(problem, problem.setup->getSolutionPath()).feasible) << seed;
  }
  // Without the key the weight is OMPL's.
  const DeformationProblem plain = MakeDeformationProblem(io::LoadScenario(DataScenario("halfsoft.cfg")), options);
  EXPECT_EQ(plain.setup->getStateSpace()->as<ompl::base::CompoundStateSpace>()->getSubspaceWeight(1), 1.0);
}

TEST(ScenarioProblem, EvaluatePathOfAStraightMotionThroughSoftWallsChargesEachCellOnce) {
  // Straight from start to goal through the soft walls of the triple wall (option 1): the
  // per-state variant charges the puck every sample it sits in a wall; swept-once charges the
  // 6-cell-thick walls' cells once each, so it is strictly smaller.
  const DeformationProblem problem =
      MakeDeformationProblem(io::LoadScenario(DataScenario("triple_wall.cfg")), ProblemOptions{});
  og::PathGeometric path(problem.setup->getSpaceInformation(), problem.setup->getProblemDefinition()->getStartState(0),
                         problem.setup->getGoal()->as<ompl::base::GoalState>()->getState());
  const PathReport report = EvaluatePath(problem, path);
  EXPECT_TRUE(report.feasible);
  EXPECT_GT(report.deformation_cost, 0.0);
  EXPECT_LT(report.deformation_cost, report.deformation_cost_per_state);
}

TEST(ScenarioProblem, EvaluatePathIntegralCostIsTheIntegralObjectivesPathCost) {
  // The report's integral cost is what DeformationIntegralObjective charges the same path, motion
  // by motion, on a path whose middle state sits in a soft wall (three states, two motions).
  ProblemOptions options;
  options.objective = ObjectiveKind::kIntegral;
  const DeformationProblem problem = MakeDeformationProblem(io::LoadScenario(DataScenario("triple_wall.cfg")), options);
  const auto si = problem.setup->getSpaceInformation();
  const ompl::base::State* start = problem.setup->getProblemDefinition()->getStartState(0);
  const ompl::base::State* goal = problem.setup->getGoal()->as<ompl::base::GoalState>()->getState();
  ompl::base::State* middle = si->allocState();
  si->getStateSpace()->interpolate(start, goal, 0.37, middle);
  og::PathGeometric path(si, start, middle);
  path.append(goal);
  si->freeState(middle);
  const PathReport report = EvaluatePath(problem, path);
  const auto& objective = *problem.setup->getOptimizationObjective();
  ASSERT_NE(dynamic_cast<const DeformationIntegralObjective*>(&objective), nullptr);
  const double expected = path.cost(problem.setup->getOptimizationObjective()).value();
  EXPECT_GT(report.integral_cost, 0.0);
  EXPECT_NEAR(report.integral_cost, expected, 1e-9 * expected);
}

TEST(ScenarioProblem, InfeasibleStartsAndBadOptionsAreErrors) {
  // The triple wall's start, moved into a rigid wall (option 0).
  const io::Scenario rigid = io::LoadScenario(
      DataScenario("triple_wall.cfg"),
      {"pliant.material.wall:deformability=0", "pliant.material.wall:sensitivity=1", "problem:start.y=0.12"});
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeDeformationProblem(rigid, ProblemOptions{}), "start is infeasible");
  ProblemOptions bad_p;
  bad_p.p = 1.5;
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeDeformationProblem(io::LoadScenario(DataScenario("cube_wall.cfg")), bad_p), "1.5");
  // OMPL.app's sampler key installs that OMPL valid-state sampler (as OMPL.app's CFGBenchmark).
  const io::Scenario sampler = io::LoadScenario(DataScenario("cube_wall.cfg"), {"problem:sampler=bridge_test"});
  const auto si = MakeDeformationProblem(sampler, ProblemOptions{}).setup->getSpaceInformation();
  EXPECT_NE(dynamic_cast<ompl::base::BridgeTestValidStateSampler*>(si->allocValidStateSampler().get()), nullptr);
  // OMPL.app's objective and objective.threshold keys: the objective fills --objective auto, a
  // contradicting explicit one is an error.
  const io::Scenario length =
      io::LoadScenario(DataScenario("cube_wall.cfg"), {"problem:objective=length", "problem:objective.threshold=0.5"});
  const DeformationProblem by_length = MakeDeformationProblem(length, ProblemOptions{});
  EXPECT_EQ(by_length.objective, ompl_bridge::ObjectiveKind::kLength);
  const auto objective = by_length.setup->getOptimizationObjective();
  EXPECT_NE(dynamic_cast<const ompl::base::PathLengthOptimizationObjective*>(objective.get()), nullptr);
  EXPECT_EQ(objective->getCostThreshold().value(), 0.5);
  ProblemOptions work;
  work.objective = ompl_bridge::ObjectiveKind::kWork;
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeDeformationProblem(length, work), "contradicts [problem] objective = length");
  const io::Scenario clearance =
      io::LoadScenario(DataScenario("cube_wall.cfg"), {"problem:objective=max min clearance"});
  EXPECT_EQ(MakeDeformationProblem(clearance, ProblemOptions{}).objective,
            ompl_bridge::ObjectiveKind::kMaxMinClearance);
  const io::Scenario unknown = io::LoadScenario(DataScenario("cube_wall.cfg"), {"problem:objective=smoothness"});
  EXPECT_THROW(MakeDeformationProblem(unknown, ProblemOptions{}), io::ConfigError);
  // Context keys OMPL knows are applied.
  const io::Scenario fraction =
      io::LoadScenario(DataScenario("cube_wall.cfg"), {"problem:longest_valid_segment_fraction=0.002"});
  EXPECT_NEAR(MakeDeformationProblem(fraction, ProblemOptions{})
                  .setup->getSpaceInformation()
                  ->getStateSpace()
                  ->getLongestValidSegmentFraction(),
              0.002, 1e-12);
}

}  // namespace
}  // namespace pliant::app
