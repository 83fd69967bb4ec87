// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/ompl_bridge/scenario_problem.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <ompl/base/goals/GoalState.h>

#include <pliant/core/error.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/ompl_bridge/deformation_motion_validator.h>
#include <pliant/ompl_bridge/deformation_objectives.h>
#include <pliant/ompl_bridge/deformation_validity_checker.h>
#include <pliant/ompl_bridge/motion_sampler.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pliant::ompl_bridge {
namespace {

std::string DescribeInfeasible(const deform::DeformationCostModel& model, const Eigen::Isometry3d& X_WB) {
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

}  // namespace

ObjectiveKind ParseObjectiveKind(const std::string& name) {
  if (name == "auto") return ObjectiveKind::kAuto;
  if (name == "weighted") return ObjectiveKind::kWeighted;
  if (name == "work") return ObjectiveKind::kWork;
  if (name == "integral") return ObjectiveKind::kIntegral;
  throw ArgumentError("objective must be auto, weighted, work or integral, got '" + name + "'");
}

std::string ToString(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::kAuto: return "auto";
    case ObjectiveKind::kWeighted: return "weighted";
    case ObjectiveKind::kWork: return "work";
    case ObjectiveKind::kIntegral: return "integral";
  }
  return "?";
}

ObjectiveKind ResolveObjective(ObjectiveKind kind, const std::string& planner_name) {
  if (kind != ObjectiveKind::kAuto) return kind;
  const bool trrt_family = planner_name == "trrt" || planner_name == "bitrrt" || planner_name == "lbtrrt" ||
                           planner_name == "gradienttrrt";
  return trrt_family ? ObjectiveKind::kWork : ObjectiveKind::kWeighted;
}

ob::OptimizationObjectivePtr MakeDeformationObjective(ObjectiveKind kind, const ob::SpaceInformationPtr& si,
                                                      const StateCostModel& cost, double p,
                                                      deform::PathCostVariant variant) {
  switch (kind) {
    case ObjectiveKind::kWeighted: return std::make_shared<WeightedDeformationObjective>(si, cost, p, variant);
    case ObjectiveKind::kWork: return std::make_shared<DeformationWorkObjective>(si, cost);
    case ObjectiveKind::kIntegral: return std::make_shared<DeformationIntegralObjective>(si, cost);
    case ObjectiveKind::kAuto: break;
  }
  throw ArgumentError("MakeDeformationObjective: resolve ObjectiveKind::kAuto first (ResolveObjective)");
}

DeformationProblem MakeDeformationProblem(const io::Scenario& scenario, const ProblemOptions& options) {
  PLIANT_THROW_UNLESS(options.p >= 0.0 && options.p <= 1.0, "Pareto weight p must be in [0, 1], got " << options.p);
  const io::ScenarioProblem& problem = scenario.problem;
  deform::DeformationCostModelParams params;
  params.out_of_bounds = io::ScenarioOutOfBounds(scenario);
  std::shared_ptr<const deform::DeformationCostModel> model;
  std::shared_ptr<const collision::HybridCostModel> hybrid;
  const RigidBodySpace space = problem.state_space;
  const RigidBodyStateMap map(space, space == RigidBodySpace::kSE2 ? problem.start.position.z() : 0.0);
  if (!problem.robot.empty() && !problem.world.empty() && options.rigid_check == RigidCheck::kExact) {
    const io::ScenarioMeshData meshes = io::LoadScenarioMeshes(scenario);
    model = std::make_shared<const deform::DeformationCostModel>(io::BuildMeshEnvironment(scenario, meshes, false),
                                                                 io::BuildBody(scenario), params);
    hybrid = std::make_shared<const collision::HybridCostModel>(
        std::make_shared<const model::RigidBodyCostModel>(model, map.pose_map()),
        std::make_shared<const collision::MeshCollisionChecker>(meshes.robot_B, meshes.rigid_world_W));
  } else {
    model = std::make_shared<const deform::DeformationCostModel>(io::BuildEnvironment(scenario),
                                                                 io::BuildBody(scenario), params);
  }
  const StateCostModel checked = hybrid ? StateCostModel(hybrid, map) : StateCostModel(model, map);
  auto feasible = [&](const Eigen::Isometry3d& X_WB) {
    return checked.model().IsFeasible(map.pose_map().FromPose(X_WB));
  };
  const Eigen::AlignedBox3d volume = io::PlanningVolume(scenario);

  auto setup = std::make_shared<og::SimpleSetup>(MakeRigidBodyStateSpace(space, volume));
  const ob::SpaceInformationPtr& si = setup->getSpaceInformation();
  for (const auto& [key, value] : problem.ompl_context) {
    if (!si->params().hasParam(key))
      throw ArgumentError(scenario.source + ": [problem] " + key + " = " + value +
                                  ": not a parameter of OMPL's SpaceInformation");
    if (!si->params().setParam(key, value))
      throw ArgumentError(scenario.source + ": [problem] " + key + " = " + value + ": OMPL rejected the value");
  }
  setup->setStateValidityChecker(std::make_shared<DeformationValidityChecker>(si, checked));
  si->setMotionValidator(std::make_shared<DeformationMotionValidator>(si, checked));

  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  map.FromPose(problem.start.ToIsometry(), start.get());
  map.FromPose(problem.goal.ToIsometry(), goal.get());
  if (!si->satisfiesBounds(start.get()) || !si->satisfiesBounds(goal.get()))
    throw ArgumentError(scenario.source + ": start or goal lies outside the planning volume");
  if (!feasible(problem.start.ToIsometry()))
    throw ArgumentError(scenario.source + ": start is infeasible: " +
                                DescribeInfeasible(*model, problem.start.ToIsometry()));
  if (!feasible(problem.goal.ToIsometry()))
    throw ArgumentError(scenario.source + ": goal is infeasible: " +
                                DescribeInfeasible(*model, problem.goal.ToIsometry()));
  setup->setStartAndGoalStates(start, goal, problem.threshold);

  DeformationProblem result{model, map, setup, ResolveObjective(options.objective, options.planner_name), hybrid};
  setup->setOptimizationObjective(
      MakeDeformationObjective(result.objective, si, StateCostModel(model, map), options.p, options.variant));
  return result;
}

StateCostModel DeformationProblem::checked() const {
  return hybrid ? StateCostModel(hybrid, map) : StateCostModel(model, map);
}

PathReport EvaluatePath(const DeformationProblem& problem, const og::PathGeometric& path) {
  PathReport report;
  report.states = path.getStateCount();
  report.length = path.length();
  const ob::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
  const MotionSampler sampler(si.get(), StateCostModel(problem.model, problem.map));
  std::vector<Eigen::VectorXd> configurations;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    std::vector<Eigen::VectorXd> motion = sampler.Configurations(path.getState(i), path.getState(i + 1));
    configurations.insert(configurations.end(), motion.begin() + (i == 0 ? 0 : 1), motion.end());
  }
  if (path.getStateCount() == 1) configurations.push_back(problem.map.ToConfiguration(path.getState(0)));
  for (const Eigen::VectorXd& q : configurations) report.poses.push_back(problem.map.pose_map().ToPose(q));
  const deform::PathCost swept =
      deform::EvaluatePathCost(*problem.model, report.poses, deform::PathCostVariant::kSweptOnce);
  const deform::PathCost per_state =
      deform::EvaluatePathCost(*problem.model, report.poses, deform::PathCostVariant::kPerState);
  report.feasible = swept.feasible && per_state.feasible;
  for (std::size_t i = 0; i < path.getStateCount() && report.feasible; ++i)
    report.feasible = si->satisfiesBounds(path.getState(i));
  if (problem.hybrid)
    for (std::size_t i = 0; i < configurations.size() && report.feasible; ++i)
      report.feasible = !problem.hybrid->Collides(configurations[i]);
  report.deformation_cost = swept.cost;
  report.deformation_cost_per_state = per_state.cost;
  return report;
}

}  // namespace pliant::ompl_bridge
