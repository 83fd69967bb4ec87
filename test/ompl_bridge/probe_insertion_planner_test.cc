// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of probe_insertion_planner.h: it solves data/scenarios/probe_insertion.cfg (through
/// app::MakeDeformationProblem) with an exact path that re-checks from scratch and ends in the
/// goal region; a path that fails the re-check is reported approximate; bad parameters are errors.
#include <pliant/ompl_bridge/probe_insertion_planner.h>

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app/scenario_problem.h>
#include <pliant/io/scenario.h>
#include <pliant_test/test_data.h>

#include "ompl_bridge/probe_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace og = ompl::geometric;
namespace ob = ompl::base;
using testing::ProbeScene;
using V3 = Eigen::Vector3d;

const std::string kProbeInsertionScenario = std::string(PLIANT_TEST_DATA_DIR) + "/scenarios/probe_insertion.cfg";

// The shipped probe (7.5 mm radius) is wider than the scene's 1 cm gaps, so every insertion is a
// narrow passage that RRT-Connect rarely threads within seconds (docs/decisions.md, "Learning
// loop"); the planner's mechanics are tested with a probe that fits the gaps.
const std::vector<std::string> kThinProbe = {"pliant.probe:radius=0.0025", "pliant.body.cylinder.probe:radius=0.0025"};

TEST(ProbeInsertionPlanner, SolvesTheProbeInsertionScene) {
  ompl::RNG::setSeed(5);
  const app::DeformationProblem problem =
      app::MakeDeformationProblem(io::LoadScenario(kProbeInsertionScenario, kThinProbe), {});
  ASSERT_NE(problem.probe, nullptr);
  og::SimpleSetup& setup = *problem.setup;
  const auto* region = dynamic_cast<const ProbeGoalRegion*>(setup.getGoal().get());
  ASSERT_NE(region, nullptr) << "a [pliant.probe] scenario plans to the goal region";
  const auto* validator =
      dynamic_cast<const PunctureMotionValidator*>(setup.getSpaceInformation()->getMotionValidator().get());
  ASSERT_NE(validator, nullptr);
  const ob::PlannerPtr planner = PlannerRegistry::Default().Allocate("probeinsertion", setup.getSpaceInformation(),
                                                                     {{"shortcut_iterations", "10"}});
  setup.setPlanner(planner);
  const ob::PlannerStatus status = setup.solve(8.0);
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
  const og::PathGeometric& path = setup.getSolutionPath();
  const PathCheckResult recheck = validator->CheckPath(path);
  EXPECT_TRUE(recheck.valid) << recheck.reason;
  const Eigen::Isometry3d last = problem.map.ToPose(path.getState(path.getStateCount() - 1));
  EXPECT_TRUE(problem.probe->InGoal(last));
  EXPECT_LE((problem.probe->Tip(last) - problem.probe->params().target).norm(),
            problem.probe->params().target_tolerance + 1e-12);
  EXPECT_FALSE(dynamic_cast<const ProbeInsertionPlanner&>(*planner).last_recheck_failed());
}

TEST(ProbeInsertionPlanner, ScenarioStatesAreExplainedByThePunctureChecker) {
  const app::DeformationProblem problem = app::MakeDeformationProblem(io::LoadScenario(kProbeInsertionScenario), {});
  // The probe lying on the table, its tail behind the table plane.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = V3(0.0, 0.0, 0.02);
  EXPECT_NE(problem.ExplainInvalid(problem.map.pose_map().FromPose(X)).find("behind collision plane"),
            std::string::npos);
}

// A test double: adds the straight path start → goal state as an exact solution, valid or not.
class StraightLinePlanner final : public ob::Planner {
 public:
  explicit StraightLinePlanner(const ob::SpaceInformationPtr& si) : Planner(si, "StraightLine") {}
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
    checkValidity();
    const auto* goal = dynamic_cast<const ob::GoalState*>(pdef_->getGoal().get());
    if (goal == nullptr) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    auto path = std::make_shared<og::PathGeometric>(si_, pdef_->getStartState(0), goal->getState());
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
};

TEST(ProbeInsertionPlanner, AnInnerPathThatFailsTheRecheckIsApproximate) {
  ompl::RNG::setSeed(6);
  const ProbeScene scene;
  PlannerRegistry registry = PlannerRegistry::Default();
  registry.Register("straight",
                    [](const ob::SpaceInformationPtr& si) { return std::make_shared<StraightLinePlanner>(si); });
  auto pdef = std::make_shared<ob::ProblemDefinition>(scene.si);
  // Straight down through the slab: a puncture.
  pdef->setStartAndGoalStates(scene.At(V3(0.105, 0.105, 0.1755)), scene.At(V3(0.105, 0.105, 0.1005)), 1e-6);
  ProbeInsertionPlanner planner(scene.si, registry);
  planner.setInnerPlanner("straight");
  planner.setProblemDefinition(pdef);
  planner.setup();
  const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(0.5));
  EXPECT_EQ(status, ob::PlannerStatus::APPROXIMATE_SOLUTION) << status.asString();
  EXPECT_TRUE(planner.last_recheck_failed());
  ASSERT_TRUE(pdef->hasSolution());
  EXPECT_FALSE(pdef->hasExactSolution());
  // What is reported is the part that re-checks (here the start alone).
  const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  ASSERT_NE(path, nullptr);
  EXPECT_TRUE(scene.validator().CheckPath(*path).valid);

  // The same planner on a motion that only pushes into the block is exact.
  auto around = std::make_shared<ob::ProblemDefinition>(scene.si);
  around->setStartAndGoalStates(scene.At(V3(0.105, 0.105, 0.1005)), scene.At(V3(0.105, 0.105, 0.0705)), 1e-6);
  planner.clear();
  planner.setProblemDefinition(around);
  EXPECT_EQ(planner.solve(ob::timedPlannerTerminationCondition(0.5)), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(planner.last_recheck_failed());
}

TEST(ProbeInsertionPlanner, PresamplesTheGoalRegion) {
  ompl::RNG::setSeed(7);
  const ProbeScene scene;
  auto pdef = std::make_shared<ob::ProblemDefinition>(scene.si);
  pdef->addStartState(scene.At(V3(0.025, 0.025, 0.1005)));
  pdef->setGoal(std::make_shared<ProbeGoalRegion>(scene.si, scene.task, scene.map));
  const ob::PlannerPtr planner = PlannerRegistry::Default().Allocate(
      "probeinsertion", scene.si, {{"planner", "rrt"}, {"planner.range", "0.02"}, {"presample", "5"}});
  EXPECT_EQ(planner->params().getParam("planner.range")->getValue(), "0.02");
  planner->setProblemDefinition(pdef);
  planner->setup();
  ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  ASSERT_NE(path, nullptr);
  EXPECT_TRUE(scene.validator().CheckPath(*path).valid);
  EXPECT_TRUE(pdef->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1)));
  // The inner problem's goal is one presampled state of the region.
  const auto& inner = dynamic_cast<const ProbeInsertionPlanner&>(*planner).inner();
  const auto* goal_state = dynamic_cast<const ob::GoalState*>(inner->getProblemDefinition()->getGoal().get());
  ASSERT_NE(goal_state, nullptr);
  EXPECT_TRUE(pdef->getGoal()->isSatisfied(goal_state->getState()));
}

TEST(ProbeInsertionPlanner, RejectsBadParameters) {
  const ProbeScene scene;
  const PlannerRegistry registry = PlannerRegistry::Default();
  EXPECT_THROW(registry.Allocate("probeinsertion", scene.si, {{"planner", "nosuchplanner"}}), std::invalid_argument);
  EXPECT_THROW(registry.Allocate("probeinsertion", scene.si, {{"planner", "probeinsertion"}}), std::invalid_argument);
  EXPECT_THROW(registry.Allocate("probeinsertion", scene.si, {{"presample", "-1"}}), std::invalid_argument);
  EXPECT_THROW(registry.Allocate("probeinsertion", scene.si, {{"shortcut_failures", "0"}}), std::invalid_argument);
  EXPECT_THROW(registry.Allocate("probeinsertion", scene.si, {{"shortcut_fraction", "1.5"}}), std::invalid_argument);
  EXPECT_THROW(registry.Allocate("probeinsertion", scene.si, {{"planner.nosuchparam", "1"}}), std::invalid_argument);
  ProbeInsertionPlanner planner(scene.si);
  EXPECT_THROW(planner.setPresample(-1), std::invalid_argument);
  EXPECT_THROW(planner.setShortcutIterations(-1), std::invalid_argument);
  EXPECT_EQ(planner.getPresample(), ProbeInsertionPlannerParams().presample);  // unchanged by the failed set
  // Replacing the inner planner replaces its parameters.
  EXPECT_TRUE(planner.params().hasParam("planner.range"));
  planner.setInnerPlanner("prm");
  EXPECT_FALSE(planner.params().hasParam("planner.range"));
  EXPECT_TRUE(planner.params().hasParam("planner.max_nearest_neighbors"));
  EXPECT_EQ(planner.getInnerPlanner(), "prm");
  EXPECT_THROW(ProbeInsertionPlanner(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
