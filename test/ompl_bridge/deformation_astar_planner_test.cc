// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of DeformationAStarPlanner: the triple wall through SimpleSetup matches the core,
/// registry allocation from the validity checker, parameters, snapping and termination.
#include <pliant/ompl_bridge/deformation_astar_planner.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <ompl_bridge/planning_fixture.h>
#include <support/expect_throws_message.h>

namespace pliant::ompl_bridge {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// The scene's start and goal in an R^3 SimpleSetup with the deformation validity checker.
og::SimpleSetup TripleWallSetup(const test::TestScene& scene, std::shared_ptr<const deform::DeformationCostModel> model,
                                const RigidBodyStateMap& map) {
  og::SimpleSetup ss(MakeRigidBodyStateSpace(RigidBodySpace::kTranslation3, testing::BodyInsideGridBox(scene)));
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setStateValidityChecker(std::make_shared<DeformationValidityChecker>(si, std::move(model), map));
  ob::ScopedState<> start(si), goal(si);
  map.FromPose(Eigen::Isometry3d(Eigen::Translation3d(scene.start)), start.get());
  map.FromPose(Eigen::Isometry3d(Eigen::Translation3d(scene.goal)), goal.get());
  ss.setStartAndGoalStates(start, goal, 1e-9);
  return ss;
}

TEST(DeformationAStarPlannerTest, TripleWallThroughSimpleSetupMatchesTheCore) {
  const test::TestScene scene = test::TripleWall(1);
  const auto model = std::make_shared<deform::DeformationCostModel>(scene.environment, scene.body);
  const RigidBodyStateMap map(RigidBodySpace::kTranslation3);
  og::SimpleSetup ss = TripleWallSetup(scene, model, map);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  auto planner = std::make_shared<DeformationAStarPlanner>(si, model, map);
  planner->params().setParam("pareto_weight", "0.1");
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric& path = ss.getSolutionPath();

  planning::DeformationAStarParams params;
  params.pareto_weight = 0.1;
  const planning::DeformationAStarResult core = planning::DeformationAStar(model, params).Plan(
      {grid::GridIndex(24, 6, 24), 0}, {grid::GridIndex(6, 60, 24), 0});
  ASSERT_TRUE(core.solved());
  EXPECT_EQ(core.path.size(), 70u);  // research notes §7.1, "ours", p = 0.1
  EXPECT_EQ(core.deformation_cost, 16.0);
  ASSERT_EQ(path.getStateCount(), core.path.size());
  double cost = 0.0;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    EXPECT_TRUE(map.ToPose(path.getState(i)).isApprox(core.poses[i], 1e-12)) << i;
    cost += model->EvaluateState(map.ToPose(path.getState(i))).cost;
  }
  EXPECT_EQ(cost, 16.0);
  EXPECT_NEAR(path.length(), core.length, 1e-12);
  EXPECT_NEAR(path.length() / 0.008, 88.62, 0.01);
  EXPECT_EQ(planner->last_result().deformation_cost, core.deformation_cost);
  EXPECT_EQ(planner->last_result().expansions, core.expansions);

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), 70u);
  EXPECT_EQ(data.numEdges(), 69u);
  EXPECT_EQ(data.properties.at("expansions INTEGER"), std::to_string(core.expansions));

  planner->clear();
  EXPECT_EQ(planner->last_result().expansions, 0);
}

// The weighted objective's p reaches the search unless pareto_weight was set on the planner:
// on the triple wall, p = 0.1 gives the research notes' 70-state path (as the core above).
TEST(DeformationAStarPlannerTest, TakesTheWeightedObjectivesPUnlessItsOwnIsSet) {
  const test::TestScene scene = test::TripleWall(1);
  const auto model = std::make_shared<deform::DeformationCostModel>(scene.environment, scene.body);
  const RigidBodyStateMap map(RigidBodySpace::kTranslation3);
  const auto plan = [&](double objective_p, const char* planner_p) {
    og::SimpleSetup ss = TripleWallSetup(scene, model, map);
    const ob::SpaceInformationPtr si = ss.getSpaceInformation();
    ss.setOptimizationObjective(std::make_shared<WeightedDeformationObjective>(si, model, map, objective_p));
    auto planner = std::make_shared<DeformationAStarPlanner>(si, model, map);
    if (planner_p != nullptr) planner->params().setParam("pareto_weight", planner_p);
    ss.setPlanner(planner);
    EXPECT_EQ(ss.solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    return std::make_pair(planner->getParetoWeight(), ss.getSolutionPath().getStateCount());
  };
  EXPECT_EQ(plan(0.1, nullptr), std::make_pair(0.1, std::size_t{70}));
  const auto p_half = plan(0.5, nullptr);
  EXPECT_EQ(p_half.first, 0.5);
  EXPECT_NE(p_half.second, 70u);                                  // p moves the path
  EXPECT_EQ(plan(0.5, "0.1"), std::make_pair(0.1, std::size_t{70}));  // the planner's own p wins
}

TEST(DeformationAStarPlannerTest, RegistryAllocatesFromTheValidityChecker) {
  const auto p = testing::MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  const ob::PlannerPtr planner =
      PlannerRegistry::Default().Allocate("DeformationAStar", p->si, {{"pareto_weight", "0.25"}, {"neighbourhood", "6"}});
  ASSERT_NE(dynamic_cast<DeformationAStarPlanner*>(planner.get()), nullptr);
  EXPECT_EQ(planner->getName(), "DeformationAStar");
  auto* astar = planner->as<DeformationAStarPlanner>();
  EXPECT_EQ(astar->getParetoWeight(), 0.25);
  EXPECT_EQ(astar->getNeighbourhood(), 6);
  // ThinWallScene: a rigid wall across y cell 10 blocks every path.
  const testing::Outcome out = testing::Solve(*p, planner, nullptr, ob::plannerNonTerminatingCondition());
  EXPECT_EQ(out.status, ob::PlannerStatus::ABORT);

  auto bare = std::make_shared<ob::SpaceInformation>(p->si->getStateSpace());
  bare->setup();
  PLIANT_EXPECT_INVALID_ARGUMENT(DeformationAStarPlanner::Allocate(bare), "DeformationValidityChecker");
  EXPECT_THROW(PlannerRegistry::Default().Allocate("deformationastar", p->si, {{"pareto_weight", "1.5"}}),
               std::invalid_argument);
  EXPECT_THROW(PlannerRegistry::Default().Allocate("deformationastar", p->si, {{"neighbourhood", "8"}}),
               std::invalid_argument);
}

TEST(DeformationAStarPlannerTest, OffLatticeAndStoppedSearches) {
  const auto p = testing::MakeProblem(test::TripleWall(1), RigidBodySpace::kTranslation3);
  const auto planner = std::make_shared<DeformationAStarPlanner>(p->si, p->model, *p->map);
  // Off-centre ends are snapped to their cells and joined to the path.
  ob::ScopedState<> start(p->si);
  p->si->copyState(start.get(), p->start);
  start[0] += 0.3 * 0.008;
  const auto snapped = planner->Snap(start.get());
  ASSERT_TRUE(snapped.has_value());
  EXPECT_EQ(snapped->cell, grid::GridIndex(24, 6, 24));
  p->si->copyState(p->start, start.get());
  planner->setParetoWeight(0.9);
  testing::Outcome out = testing::Solve(*p, planner, nullptr, ob::plannerNonTerminatingCondition());
  ASSERT_EQ(out.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(out.path->getStateCount(), 81u);  // 80 lattice states (§7.1, p = 0.9) + the exact start
  EXPECT_TRUE(out.path->check());
  // A stopped search reports TIMEOUT.
  planner->clear();
  out = testing::Solve(*p, planner, nullptr, ob::plannerAlwaysTerminatingCondition());
  EXPECT_EQ(out.status, ob::PlannerStatus::TIMEOUT);
  EXPECT_GT(planner->last_result().expansions, 0);
  // SE(3) is not a lattice the planner knows.
  const auto se3 = testing::MakeProblem(test::TripleWall(1), RigidBodySpace::kSE3);
  PLIANT_EXPECT_INVALID_ARGUMENT(DeformationAStarPlanner(se3->si, se3->model, *se3->map), "se3");
}

TEST(DeformationAStarPlannerTest, SE2PlannerSolvesWithYawSteps) {
  // A two-point bar on an empty 20×20×3 grid of 1 cm, turning by π/4 on the way.
  const double r = 0.01;
  test::TestScene scene;
  scene.environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), r, {20, 20, 3}), deform::DeformationVoxel::Empty());
  scene.body = std::make_shared<deform::PointBody>(std::vector<Eigen::Vector3d>{{0, 0, 0}, {2 * r, 0, 0}},
                                                   std::vector<deform::DeformationVoxel>(2, test::Rigid(0)));
  scene.start = Eigen::Vector3d(3.5, 3.5, 1.5) * r;
  scene.goal = Eigen::Vector3d(15.5, 15.5, 1.5) * r;
  const auto p = testing::MakeProblem(scene, RigidBodySpace::kSE2);
  const auto planner = std::make_shared<DeformationAStarPlanner>(p->si, p->model, *p->map);
  EXPECT_THROW(planner->setNeighbourhood(26), std::invalid_argument);
  planner->setParetoWeight(0.5);
  p->goal->as<ob::SE2StateSpace::StateType>()->setYaw(3.14159265358979323846 / 4.0);
  const testing::Outcome out = testing::Solve(*p, planner, nullptr, ob::plannerNonTerminatingCondition());
  ASSERT_EQ(out.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(out.path->check());
  const planning::DeformationAStarResult& r1 = planner->last_result();
  EXPECT_EQ(r1.path.front().yaw_index, 0);
  EXPECT_EQ(r1.path.back().yaw_index, 2);
  // 12 diagonal steps, two of them also turn by one yaw step (1 cell each): 12·√2 + 2.
  EXPECT_NEAR(r1.length_cells, 12.0 * std::sqrt(2.0) + 2.0, 1e-9);
  EXPECT_EQ(r1.path.size(), 13u);
  // A yaw beyond the ±π/2 limit is not on the lattice.
  p->goal->as<ob::SE2StateSpace::StateType>()->setYaw(3.0);
  EXPECT_EQ(testing::Solve(*p, planner, nullptr, ob::plannerNonTerminatingCondition()).status,
            ob::PlannerStatus::INVALID_GOAL);
  // The yaw step is a declared parameter.
  ASSERT_TRUE(planner->params().setParam("yaw_step", "0.785398"));
  EXPECT_EQ(planner->getYawStep(), 0.785398);
}

}  // namespace
}  // namespace pliant::ompl_bridge
