// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/app/probe_learning.h>

#include <cmath>
#include <utility>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <pliant/core/error.h>
#include <pliant/deform/object_sensitivities.h>
#include <pliant/learning/task_generator.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <pliant/ompl_bridge/puncture_motion_validator.h>

namespace pliant::app {

namespace ob = ompl::base;
namespace og = ompl::geometric;

void PlannedDemonstratorParams::Validate() const {
  PLIANT_THROW_UNLESS(!planner.empty(), "PlannedDemonstratorParams: planner must not be empty");
  PLIANT_THROW_UNLESS(std::isfinite(time) && time > 0.0,
                      "PlannedDemonstratorParams: time must be finite and > 0, got " << time);
  PLIANT_THROW_UNLESS(std::isfinite(p) && p >= 0.0 && p <= 1.0,
                      "PlannedDemonstratorParams: p must be in [0, 1], got " << p);
}

PlannedDemonstrator::PlannedDemonstrator(io::Scenario scenario, PlannedDemonstratorParams params)
    : scenario_(std::move(scenario)), params_(std::move(params)) {
  params_.Validate();
  PLIANT_THROW_UNLESS(scenario_.probe.has_value(),
                      scenario_.source << ": a demonstrator needs a probe scenario ([pliant.probe])");
  PLIANT_THROW_UNLESS(ompl_bridge::PlannerRegistry::Default().Contains(params_.planner),
                      "PlannedDemonstrator: unknown planner '" << params_.planner << "'");
  // The truth is read off the problem's own environment, as the planner will see it.
  ProblemOptions options;
  options.objective = ompl_bridge::ObjectiveKind::kWeighted;
  options.p = params_.p;
  truth_ = deform::ObjectSensitivities(MakeDeformationProblem(scenario_, options).model->environment());
}

std::optional<learning::Demonstration> PlannedDemonstrator::operator()(
    const learning::DemonstrationRequest& request) const {
  io::Scenario task = scenario_;
  task.probe = learning::WithTarget(*scenario_.probe, request.task.target);
  ProblemOptions options;
  options.objective = ompl_bridge::ObjectiveKind::kWeighted;
  options.p = params_.p;
  options.variant = deform::PathCostVariant::kSweptOnce;
  options.planner_name = params_.planner;
  const DeformationProblem problem = MakeDeformationProblem(task, options);
  og::SimpleSetup& setup = *problem.setup;
  setup.setPlanner(ompl_bridge::PlannerRegistry::Default().Allocate(params_.planner, setup.getSpaceInformation(),
                                                                    params_.planner_params));
  const ob::PlannerStatus status = setup.solve(params_.time);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !setup.haveExactSolutionPath()) return std::nullopt;

  learning::Demonstration d;
  d.task_id = request.task_id;
  d.task_name = "insert between objects " + std::to_string(request.task.pair.first()) + " and " +
                std::to_string(request.task.pair.second());
  d.target = request.task.target;
  d.tolerance = task.probe->target_tolerance;
  d.source = learning::DemonstrationSource::kPlanner;
  d.planner = params_.planner;
  d.true_sensitivities = truth_;
  const og::PathGeometric& path = setup.getSolutionPath();
  for (std::size_t i = 0; i < path.getStateCount(); ++i) d.poses.push_back(problem.map.ToPose(path.getState(i)));
  return d;
}

learning::SampleAcceptance MakeProbeSampleAcceptance(std::shared_ptr<const DeformationProblem> problem) {
  PLIANT_THROW_UNLESS(problem != nullptr && problem->setup != nullptr,
                      "MakeProbeSampleAcceptance: the problem must not be null");
  const ob::SpaceInformationPtr si = problem->setup->getSpaceInformation();
  const auto validator =
      std::dynamic_pointer_cast<const ompl_bridge::PunctureMotionValidator>(si->getMotionValidator());
  PLIANT_THROW_UNLESS(problem->probe != nullptr && validator != nullptr,
                      "MakeProbeSampleAcceptance: the problem is not a probe problem (no PunctureMotionValidator)");
  return [problem = std::move(problem), si, validator](const std::vector<Eigen::Isometry3d>& poses) {
    og::PathGeometric path(si);
    ob::ScopedState<> state(si);
    for (const Eigen::Isometry3d& X : poses) {
      problem->map.FromPose(X, state.get());
      if (!si->satisfiesBounds(state.get())) return false;
      path.append(state.get());
    }
    return validator->CheckPath(path).valid;
  };
}

}  // namespace pliant::app
