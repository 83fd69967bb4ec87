// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of scenario_problem.h.
#include <pliant/app/scenario_problem.h>

#include <sstream>

#include <ompl/base/ScopedState.h>

#include <pliant/app/probe_problem.h>
#include <pliant/collision/mesh_collision_checker.h>
#include <pliant/core/error.h>
#include <pliant/io/scenario_assets.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/ompl_bridge/planning_query.h>
#include <pliant/ompl_bridge/puncture_validity_checker.h>

namespace og = ompl::geometric;

namespace pliant::app {
namespace {

// Why the body at X_WB is infeasible: its rigid-rigid and out-of-grid points.
std::string DescribeInfeasibleBody(const deform::DeformationCostModel& model, const Eigen::Isometry3d& X_WB) {
  int rigid = 0, outside = 0;
  for (const deform::PointContact& c : model.ComputeContacts(X_WB)) {
    outside += c.out_of_bounds ? 1 : 0;
    rigid += (!c.out_of_bounds && !c.cost) ? 1 : 0;
  }
  std::ostringstream os;
  os << "body at (" << X_WB.translation().transpose() << "): " << rigid << " rigid-rigid points, " << outside
     << " points outside the grid (policy " << deform::ToString(model.params().out_of_bounds) << ")";
  return os.str();
}

// The options with OMPL.app's `[problem] objective` applied: it fills kAuto, and contradicting an
// explicit objective is an error.
ProblemOptions WithScenarioObjective(const io::Scenario& scenario, ProblemOptions options) {
  const std::string& named = scenario.problem.objective;
  if (named.empty()) return options;
  ompl_bridge::ObjectiveKind kind;
  try {
    kind = ompl_bridge::ParseObjectiveKind(named);
  } catch (const ArgumentError& e) {
    throw io::ConfigError(scenario.source + ": [problem] objective = '" + named + "': " + e.what(), scenario.source, 0);
  }
  if (options.objective != ompl_bridge::ObjectiveKind::kAuto && options.objective != kind)
    throw ArgumentError(scenario.source + ": the objective " + ompl_bridge::ToString(options.objective) +
                        " contradicts [problem] objective = " + named);
  options.objective = kind;
  return options;
}

}  // namespace

ompl_bridge::StateCostModel DeformationProblem::checked() const {
  return hybrid ? ompl_bridge::StateCostModel(hybrid, map) : cost();
}

ompl_bridge::StateCostModel DeformationProblem::cost() const { return ompl_bridge::StateCostModel(model, map); }

std::vector<Eigen::Isometry3d> DeformationProblem::Poses(const std::vector<Eigen::VectorXd>& configurations) const {
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(configurations.size());
  for (const Eigen::VectorXd& q : configurations) poses.push_back(map.pose_map().ToPose(q));
  return poses;
}

DeformationProblem MakeDeformationProblem(const io::Scenario& scenario, const ProblemOptions& requested) {
  const ProblemOptions options = WithScenarioObjective(scenario, requested);
  const io::ScenarioProblem& problem = scenario.problem;
  const bool exact = !problem.robot.empty() && !problem.world.empty() && options.rigid_check == RigidCheck::kExact;
  const io::ScenarioAssets assets = io::LoadScenarioAssets(scenario, !exact);
  deform::DeformationCostModelParams params;
  params.out_of_bounds = io::ScenarioOutOfBounds(scenario);

  DeformationProblem result{
      std::make_shared<const deform::DeformationCostModel>(assets.environment, assets.body, params),
      ompl_bridge::RigidBodyStateMap(
          problem.state_space, problem.state_space == model::RigidBodySpace::kSE2 ? problem.start.position.z() : 0.0),
      nullptr,
      ompl_bridge::ResolveObjective(options.objective, options.planner_name),
      nullptr,
      nullptr,
      nullptr};
  if (exact)
    result.hybrid = std::make_shared<const collision::HybridCostModel>(
        std::make_shared<const model::RigidBodyCostModel>(result.model, result.map.pose_map()),
        std::make_shared<const collision::MeshCollisionChecker>(assets.meshes->robot_B, assets.meshes->rigid_world_W));

  ompl_bridge::PlanningQuery query(
      scenario.source,
      ompl_bridge::MakeRigidBodyStateSpace(problem.state_space, assets.volume,
                                           io::ScenarioRotationWeight(scenario, assets.body->radius())),
      result.checked(), result.cost());
  query.start = result.map.pose_map().FromPose(problem.start.ToIsometry());
  query.goal = result.map.pose_map().FromPose(problem.goal.ToIsometry());
  query.threshold = problem.threshold;
  for (const auto& [key, value] : problem.ompl_context) query.AddContext(key, value);
  for (const auto& [key, value] : options.ompl_context) query.AddContext(key, value);
  query.bounds_name = "the planning volume";
  query.check_start_and_goal = options.check_start_and_goal;
  query.explain_invalid = [&result](const Eigen::VectorXd& q) { return result.ExplainInvalid(q); };
  result.setup = ompl_bridge::MakeSimpleSetup(query, options);
  if (problem.objective_threshold)  // OMPL.app's objective.threshold: planners may stop once it is met
    result.setup->getOptimizationObjective()->setCostThreshold(ompl::base::Cost(*problem.objective_threshold));
  if (scenario.probe) InstallProbeTask(*scenario.probe, scenario.source, options.check_start_and_goal, &result);
  return result;
}

std::string DeformationProblem::ExplainInvalid(const Eigen::VectorXd& q) const {
  const auto* checker = setup ? dynamic_cast<const ompl_bridge::PunctureValidityChecker*>(
                                    setup->getSpaceInformation()->getStateValidityChecker().get())
                              : nullptr;  // null while MakeSimpleSetup checks the start
  if (checker != nullptr) {
    ompl::base::ScopedState<> state(setup->getSpaceInformation());
    map.FromConfiguration(q, state.get());
    if (std::optional<std::string> why = checker->InvalidReason(state.get())) return *why;
  }
  if (hybrid && hybrid->Collides(q)) return "is in collision: " + hybrid->DescribeCollision(q);
  return "is infeasible: " + DescribeInfeasibleBody(*model, map.pose_map().ToPose(q));
}

ompl_bridge::PathReport EvaluatePath(const DeformationProblem& problem, const og::PathGeometric& path) {
  return ompl_bridge::EvaluatePath(problem.setup->getSpaceInformation(), problem.checked(), problem.cost(), path);
}

}  // namespace pliant::app
