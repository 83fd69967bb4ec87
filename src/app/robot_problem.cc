// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of robot_problem.h.
#include <pliant/app/robot_problem.h>

#include <optional>
#include <utility>

#include <pliant/io/scenario_assets.h>
#include <pliant/ompl_bridge/planning_query.h>

namespace og = ompl::geometric;

namespace pliant::app {

ompl_bridge::StateCostModel RobotProblem::checked() const {
  return hybrid ? ompl_bridge::StateCostModel(hybrid, map) : cost();
}

ompl_bridge::StateCostModel RobotProblem::cost() const { return ompl_bridge::StateCostModel(model, map); }

RobotProblem MakeRobotProblem(const io::RobotScenario& scenario, const ProblemOptions& options) {
  io::RobotAssets assets = io::LoadRobotAssets(scenario);
  RobotProblem problem;
  problem.tree = assets.tree;
  deform::DeformationCostModelParams params;
  params.out_of_bounds = scenario.environment.grid->out_of_bounds;
  problem.model = std::make_shared<const model::ArticulatedCostModel>(problem.tree, *assets.bodies,
                                                                      assets.environment, params);
  if (scenario.robot.self_collision || assets.rigid_environment_W.num_triangles() > 0) {
    collision::ArticulatedCollisionOptions rigid_options;
    rigid_options.self_collision = scenario.robot.self_collision;
    rigid_options.ignored_pairs = scenario.robot.self_collision_ignore;
    problem.rigid = std::make_shared<const collision::ArticulatedCollisionChecker>(
        *problem.tree, assets.link_meshes_L, assets.rigid_environment_W, rigid_options);
    problem.hybrid = std::make_shared<const collision::HybridCostModel>(problem.model, problem.rigid);
  }
  problem.map = std::make_shared<const ompl_bridge::JointStateMap>(*problem.tree);
  problem.objective = ompl_bridge::ResolveObjective(options.objective, options.planner_name);

  ompl::base::StateSpacePtr space =
      scenario.robot.joint_weight == io::JointWeight::kReach
          ? ompl_bridge::MakeJointStateSpace(*problem.tree, ompl_bridge::ReachJointWeights(problem.model->lever_arms()))
          : ompl_bridge::MakeJointStateSpace(*problem.tree);
  ompl_bridge::PlanningQuery query(scenario.source, std::move(space), problem.checked(), problem.cost());
  query.start = scenario.start_q;
  query.goal = scenario.goal_q;
  query.threshold = scenario.threshold;
  query.start_name = "start.q";
  query.goal_name = "goal.q";
  query.bounds_name = "the joint limits of '" + problem.tree->name() + "'";
  query.check_start_and_goal = options.check_start_and_goal;
  for (const auto& [key, value] : options.ompl_context) query.AddContext(key, value);
  query.explain_invalid = [&problem](const Eigen::VectorXd& q) { return problem.ExplainInvalid(q); };
  ompl_bridge::ObjectiveOptions objective = options;
  objective.variant = deform::PathCostVariant::kPerState;
  problem.setup = ompl_bridge::MakeSimpleSetup(query, objective);
  return problem;
}

std::string RobotProblem::ExplainInvalid(const Eigen::VectorXd& q) const {
  if (rigid) {
    model::KinematicData data(*tree);
    model::ForwardKinematics(*tree, q, &data);
    if (const std::optional<collision::LinkCollision> c = rigid->FindCollision(data.X_WL))
      return "is in collision: " + c->link_name + " touches " + c->other_name +
             (c->other == collision::LinkCollision::kEnvironment
                  ? " (exact check of the rigid shapes)"
                  : " (exact self-collision check; if these links may touch, list them in [pliant.robot] "
                    "self_collision.ignore)");
  }
  return "is deformation-infeasible (rigid contact or outside the grid)";
}

ompl_bridge::PathReport EvaluatePath(const RobotProblem& problem, const og::PathGeometric& path) {
  return ompl_bridge::EvaluatePath(problem.setup->getSpaceInformation(), problem.checked(), problem.cost(), path);
}

}  // namespace pliant::app
