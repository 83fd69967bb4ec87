// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of probe_problem.h.
#include <pliant/app/probe_problem.h>

#include <memory>
#include <utility>

#include <ompl/base/ScopedState.h>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/probe_goal_region.h>
#include <pliant/ompl_bridge/puncture_motion_validator.h>
#include <pliant/ompl_bridge/puncture_validity_checker.h>

namespace pliant::app {
namespace ob = ompl::base;

void InstallProbeTask(const learning::ProbeTaskParams& params, const std::string& source, bool check_start,
                      DeformationProblem* problem) {
  PLIANT_THROW_UNLESS(problem != nullptr && problem->setup != nullptr, source << ": InstallProbeTask: no problem");
  PLIANT_THROW_UNLESS(problem->map.space() == model::RigidBodySpace::kSE3,
                      source << ": [pliant.probe] needs statespace = se3, got " << ToString(problem->map.space()));
  auto task = std::make_shared<const learning::ProbeTask>(params);
  const ompl_bridge::ProbeModel model(problem->checked(), problem->model, problem->map, task);
  ompl::geometric::SimpleSetup& setup = *problem->setup;
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  setup.setStateValidityChecker(std::make_shared<ompl_bridge::PunctureValidityChecker>(si, model));
  si->setMotionValidator(std::make_shared<ompl_bridge::PunctureMotionValidator>(si, model));
  std::shared_ptr<ompl_bridge::ProbeGoalRegion> goal;
  try {
    goal = std::make_shared<ompl_bridge::ProbeGoalRegion>(si, task, problem->map);
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(source + ": [pliant.probe]: the goal region cannot be sampled: " + e.what());
  }
  const ob::ScopedState<> start(si->getStateSpace(), setup.getProblemDefinition()->getStartState(0));
  setup.setGoal(goal);  // keeps the start states
  problem->probe = task;
  if (!check_start) return;
  if (const std::optional<std::string> why = model.Explain(*si, start.get()))
    throw ArgumentError(source + ": start " + *why);
}

}  // namespace pliant::app
