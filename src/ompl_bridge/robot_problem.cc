// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of robot_problem.h.
#include <pliant/ompl_bridge/robot_problem.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/deformation_motion_validator.h>
#include <pliant/ompl_bridge/deformation_validity_checker.h>
#include <pliant/ompl_bridge/motion_sampler.h>
#include <pliant/ompl_bridge/joint_space.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace og = ompl::geometric;

StateCostModel RobotProblem::checked() const {
  return hybrid ? StateCostModel(hybrid, map) : StateCostModel(model, map);
}

RobotProblem MakeRobotProblem(const io::RobotScenario& scenario, const ProblemOptions& options) {
  PLIANT_THROW_UNLESS(options.p >= 0.0 && options.p <= 1.0, "Pareto weight p must be in [0, 1], got " << options.p);
  RobotProblem problem;
  problem.tree = std::make_shared<const model::KinematicTree>(io::LoadScenarioRobot(scenario));
  const model::ArticulatedPointBody bodies = io::BuildRobotBodies(scenario, *problem.tree);
  deform::DeformationCostModelParams params;
  params.out_of_bounds = scenario.environment.grid->out_of_bounds;
  problem.model = std::make_shared<const model::ArticulatedCostModel>(
      problem.tree, bodies, io::BuildRobotEnvironment(scenario), params);
  const model::TriangleMesh rigid_environment_W = io::BuildRigidEnvironmentMesh(scenario);
  if (scenario.robot.self_collision || rigid_environment_W.num_triangles() > 0) {
    collision::ArticulatedCollisionOptions rigid_options;
    rigid_options.self_collision = scenario.robot.self_collision;
    rigid_options.ignored_pairs = scenario.robot.self_collision_ignore;
    problem.rigid = std::make_shared<const collision::ArticulatedCollisionChecker>(
        *problem.tree, io::LoadLinkCollisionMeshes(scenario, *problem.tree), rigid_environment_W, rigid_options);
    problem.hybrid = std::make_shared<const collision::HybridCostModel>(problem.model, problem.rigid);
  }

  const ob::StateSpacePtr space = MakeJointStateSpace(*problem.tree);
  problem.map = std::make_shared<const JointStateMap>(*problem.tree);
  problem.setup = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  const StateCostModel checked = problem.checked();
  si->setStateValidityChecker(std::make_shared<DeformationValidityChecker>(si, checked));
  si->setMotionValidator(std::make_shared<DeformationMotionValidator>(si, checked));

  ob::ScopedState<> start(space), goal(space);
  problem.map->FromConfiguration(scenario.start_q, start.get());
  problem.map->FromConfiguration(scenario.goal_q, goal.get());
  const char* names[2] = {"start.q", "goal.q"};
  const ob::State* states[2] = {start.get(), goal.get()};
  for (int i = 0; i < 2; ++i) {
    const Eigen::VectorXd& q = i == 0 ? scenario.start_q : scenario.goal_q;
    PLIANT_THROW_UNLESS(si->satisfiesBounds(states[i]), scenario.source << ": " << names[i]
                                                                        << " is outside the joint limits of '"
                                                                        << problem.tree->name() << "'");
    if (problem.rigid) {
      model::KinematicData data(*problem.tree);
      model::ForwardKinematics(*problem.tree, q, &data);
      if (const std::optional<collision::LinkCollision> c = problem.rigid->FindCollision(data.X_WL))
        throw ArgumentError(
            scenario.source + ": " + names[i] + " is in collision: " + c->link_name + " touches " + c->other_name +
            (c->other == collision::LinkCollision::kEnvironment
                 ? " (exact check of the rigid shapes)"
                 : " (exact self-collision check; if these links may touch, list them in [pliant.robot] "
                   "self_collision.ignore)"));
    }
    PLIANT_THROW_UNLESS(problem.model->IsFeasible(problem.map->ToConfiguration(states[i])),
                        scenario.source << ": " << names[i] << " is deformation-infeasible (rigid contact or "
                                        << "outside the grid)");
  }
  problem.setup->setStartAndGoalStates(start, goal, scenario.threshold);

  problem.objective = ResolveObjective(options.objective, options.planner_name);
  // Per-state deformation for arms, as before the seam: swept-once walks every point's cell
  // (no broad phase), which for thousands of link points costs more than the motion check.
  problem.setup->setOptimizationObjective(MakeDeformationObjective(problem.objective, si,
                                                                   StateCostModel(problem.model, problem.map),
                                                                   options.p, deform::PathCostVariant::kPerState));
  return problem;
}

RobotPathReport EvaluateRobotPath(const RobotProblem& problem, const og::PathGeometric& path) {
  RobotPathReport report;
  report.states = path.getStateCount();
  report.length = path.length();
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  const StateCostModel checked = problem.checked();
  const MotionSampler sampler(si.get(), checked);
  auto visit = [&](const ob::State* s, bool charge) {
    const Eigen::VectorXd q = problem.map->ToConfiguration(s);
    const deform::StateCost c = problem.model->EvaluateState(q);
    const bool touches = problem.hybrid && problem.hybrid->Collides(q);
    report.feasible = report.feasible && si->satisfiesBounds(s) && !touches && c.feasible;
    if (c.feasible) {
      report.max_state_cost = std::max(report.max_state_cost, c.cost);
      if (charge) report.deformation_cost += c.cost;
    }
    report.configurations.push_back(q);
  };
  if (report.states > 0) visit(path.getState(0), false);
  for (std::size_t i = 1; i < report.states; ++i)
    sampler.VisitSubStates(path.getState(i - 1), path.getState(i), [&](unsigned k, unsigned, const ob::State* s) {
      if (k > 0) visit(s, true);
      return true;
    });
  return report;
}

}  // namespace pliant::ompl_bridge
