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
#include <pliant/ompl_bridge/articulated_objectives.h>
#include <pliant/ompl_bridge/joint_space.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace og = ompl::geometric;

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
  }

  const ob::StateSpacePtr space = MakeJointStateSpace(*problem.tree);
  const JointStateMap map(*problem.tree);
  problem.cost = std::make_shared<const ArticulatedStateCost>(problem.model, map);
  problem.setup = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  si->setStateValidityChecker(std::make_shared<ArticulatedValidityChecker>(si, *problem.cost, problem.rigid));
  si->setMotionValidator(std::make_shared<ArticulatedMotionValidator>(si, *problem.model, map));

  ob::ScopedState<> start(space), goal(space);
  map.FromConfiguration(scenario.start_q, start.get());
  map.FromConfiguration(scenario.goal_q, goal.get());
  const char* names[2] = {"start.q", "goal.q"};
  const ob::State* states[2] = {start.get(), goal.get()};
  for (int i = 0; i < 2; ++i) {
    PLIANT_THROW_UNLESS(si->satisfiesBounds(states[i]), scenario.source << ": " << names[i]
                                                                        << " is outside the joint limits of '"
                                                                        << problem.tree->name() << "'");
    if (problem.rigid) {
      model::KinematicData data(*problem.tree);
      model::ForwardKinematics(*problem.tree, i == 0 ? scenario.start_q : scenario.goal_q, &data);
      if (const std::optional<collision::LinkCollision> c = problem.rigid->FindCollision(data.X_WL))
        throw std::invalid_argument(
            scenario.source + ": " + names[i] + " is in collision: " + c->link_name + " touches " + c->other_name +
            (c->other == collision::LinkCollision::kEnvironment
                 ? " (exact check of the rigid shapes)"
                 : " (exact self-collision check; if these links may touch, list them in [pliant.robot] "
                   "self_collision.ignore)"));
    }
    PLIANT_THROW_UNLESS(problem.cost->Evaluate(states[i]).feasible,
                        scenario.source << ": " << names[i] << " is deformation-infeasible (rigid contact or "
                                        << "outside the grid)");
  }
  problem.setup->setStartAndGoalStates(start, goal, scenario.threshold);

  problem.objective = ResolveObjective(options.objective, options.planner_name);
  ob::OptimizationObjectivePtr objective;
  switch (problem.objective) {
    case ObjectiveKind::kWork:
      objective = std::make_shared<ArticulatedWorkObjective>(si, *problem.cost);
      break;
    case ObjectiveKind::kIntegral:
      objective = std::make_shared<ArticulatedIntegralObjective>(si, *problem.cost);
      break;
    default:
      objective = std::make_shared<ArticulatedWeightedObjective>(si, *problem.cost, options.p);
      break;
  }
  problem.setup->setOptimizationObjective(objective);
  return problem;
}

RobotPathReport EvaluateRobotPath(const RobotProblem& problem, const og::PathGeometric& path) {
  RobotPathReport report;
  report.states = path.getStateCount();
  report.length = path.length();
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  const ArticulatedMotionSampler sampler(si.get(), *problem.model, problem.cost->map());
  model::KinematicData data(*problem.tree);
  auto visit = [&](const ob::State* s, bool charge) {
    model::ForwardKinematics(*problem.tree, problem.cost->map().ToConfiguration(s), &data);
    const deform::StateCost c = problem.model->EvaluateState(data);
    const bool touches = problem.rigid && problem.rigid->Collides(data.X_WL);
    report.feasible = report.feasible && si->satisfiesBounds(s) && !touches && c.feasible;
    if (c.feasible) {
      report.max_state_cost = std::max(report.max_state_cost, c.cost);
      if (charge) report.deformation_cost += c.cost;
    }
    report.configurations.push_back(problem.cost->map().ToConfiguration(s));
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
