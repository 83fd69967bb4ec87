// SPDX-License-Identifier: BSD-3-Clause
// One cost-model seam for rigid bodies and arms: a two-link planar arm built in code, its links
// sampled into point bodies, a soft block (D 0.5, S 1) in its sweep, and the arm's cost model
// behind the same OMPL validity checker, motion validator, T-RRT work objective and GradienT-RRT
// planner that rigid bodies use. The arm swings from q = (0, 0) to q = (1.6, 0) and has to decide
// whether to push through the block or fold around it.
// Run: build/examples/plan_arm_through_the_seam
#include <iostream>

#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/deform/material_shape.h>
#include <pliant/model.h>
#include <pliant/ompl_bridge.h>
#include <pliant/ompl_bridge/gradient_trrt_planner.h>

int main() {
  using namespace pliant;
  namespace ob = ompl::base;
  ompl::RNG::setSeed(3);  // before any OMPL random generator exists (OMPL 1.5.2)

  // The arm: base → j1 (revolute z) → l1 → j2 (revolute z, 0.3 m out) → l2; each link a 0.3 m box.
  model::KinematicTreeBuilder builder("two_link");
  model::CollisionGeometry box;
  box.size = Eigen::Vector3d(0.3, 0.04, 0.04);
  box.X_LG.translation() = Eigen::Vector3d(0.15, 0.0, 0.0);
  builder.AddLink("base");
  builder.AddLink("l1", {box});
  builder.AddLink("l2", {box});
  for (const char* j : {"j1", "j2"}) {
    model::JointDescription joint;
    joint.name = j;
    joint.type = model::JointType::kRevolute;
    joint.parent_link = j[1] == '1' ? "base" : "l1";
    joint.child_link = j[1] == '1' ? "l1" : "l2";
    if (j[1] == '2') joint.X_PJ.translation() = Eigen::Vector3d(0.3, 0.0, 0.0);
    joint.axis = Eigen::Vector3d::UnitZ();
    joint.limits.lower = -2.8;
    joint.limits.upper = 2.8;
    builder.AddJoint(joint);
  }
  auto tree = std::make_shared<const model::KinematicTree>(builder.Build());
  const model::ArticulatedPointBody bodies = model::MakePrimitivePointBodies(*tree, {0.02});

  // The environment: 2 cm cells around the arm, a soft block in the sweep at ~45°.
  auto environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d(Eigen::Translation3d(-0.7, -0.7, -0.1)), 0.02, {70, 70, 10}),
      deform::DeformationVoxel::Empty());
  deform::MaterialShape block;
  block.name = "block";
  block.size = Eigen::Vector3d(0.1, 0.1, 0.2);
  block.pose.translation() = Eigen::Vector3d(0.35, 0.35, 0.0);
  block.material = deform::DeformationVoxel{0.5f, 1.0f, 1};
  deform::RasterizeShapes({block}, 0.0, environment.get());
  auto arm = std::make_shared<const model::ArticulatedCostModel>(tree, bodies, environment);

  // The seam: the same OMPL classes as for a rigid body.
  const ompl_bridge::StateCostModel cost(arm, ompl_bridge::JointStateMap(*tree));
  auto si = std::make_shared<ob::SpaceInformation>(ompl_bridge::MakeJointStateSpace(*tree));
  si->setStateValidityChecker(std::make_shared<ompl_bridge::DeformationValidityChecker>(si, cost));
  si->setMotionValidator(std::make_shared<ompl_bridge::DeformationMotionValidator>(si, cost));
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  cost.map().FromConfiguration(Eigen::Vector2d(0.0, 0.0), start.get());
  cost.map().FromConfiguration(Eigen::Vector2d(1.6, 0.0), goal.get());
  pdef->setStartAndGoalStates(start, goal, 0.01);
  auto objective = std::make_shared<ompl_bridge::DeformationWorkObjective>(si, cost);
  pdef->setOptimizationObjective(objective);

  auto planner = std::make_shared<ompl_bridge::GradientTrrtPlanner>(si, cost);
  planner->setProblemDefinition(pdef);
  planner->setup();
  if (planner->solve(ob::timedPlannerTerminationCondition(10.0)) != ob::PlannerStatus::EXACT_SOLUTION) {
    std::cout << "no exact solution in 10 s\n";
    return 1;
  }
  const auto path = pdef->getSolutionPath();
  std::cout << "GradienT-RRT on the arm: " << planner->stats().iterations << " iterations, "
            << planner->stats().gradient_pushes << " gradient pushes; path of "
            << path->as<ompl::geometric::PathGeometric>()->getStateCount() << " states, work cost "
            << path->cost(objective).value() << ", straight-line work cost "
            << objective->motionCost(start.get(), goal.get()).value() << "\n";
  return 0;
}
