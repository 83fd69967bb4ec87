// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of probe_insertion_planner.h.
#include <pliant/ompl_bridge/probe_insertion_planner.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <utility>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Console.h>

#include <pliant/core/error.h>
#include <pliant/core/random.h>
#include <pliant/ompl_bridge/probe_goal_region.h>
#include <pliant/ompl_bridge/puncture_motion_validator.h>

#include "checked_space_information.h"

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// The inner problem's goal state is reached by copying it (RRT's goal bias, PRM's goal
// milestones), so its threshold only absorbs rounding.
constexpr double kInnerGoalThreshold = 1e-9;

// `name` trimmed and lowercased, as the registry stores names.
std::string RegistryKey(const std::string& name) {
  std::string key;
  for (const char c : name)
    if (!std::isspace(static_cast<unsigned char>(c)))
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return key;
}

}  // namespace

void ProbeInsertionPlannerParams::Validate() const {
  PLIANT_THROW_UNLESS(presample >= 0, "ProbeInsertionPlanner: presample must be >= 0, got " << presample);
  PLIANT_THROW_UNLESS(shortcut_iterations >= 0,
                      "ProbeInsertionPlanner: shortcut_iterations must be >= 0, got " << shortcut_iterations);
  PLIANT_THROW_UNLESS(shortcut_failures >= 1,
                      "ProbeInsertionPlanner: shortcut_failures must be >= 1, got " << shortcut_failures);
  PLIANT_THROW_UNLESS(std::isfinite(shortcut_fraction) && shortcut_fraction > 0.0 && shortcut_fraction <= 1.0,
                      "ProbeInsertionPlanner: shortcut_fraction must be in (0, 1], got " << shortcut_fraction);
}

ProbeInsertionPlanner::ProbeInsertionPlanner(const ob::SpaceInformationPtr& si, PlannerRegistry registry)
    : Planner(internal::CheckedSpaceInformation(si, "ProbeInsertionPlanner"), "ProbeInsertion"),
      registry_(std::move(registry)) {
  params_.Validate();
  setInnerPlanner(params_.planner);
  declareParam<std::string>("planner", this, &ProbeInsertionPlanner::setInnerPlanner,
                            &ProbeInsertionPlanner::getInnerPlanner);
  declareParam<int>("presample", this, &ProbeInsertionPlanner::setPresample, &ProbeInsertionPlanner::getPresample,
                    "0:1:1000");
  declareParam<int>("shortcut_iterations", this, &ProbeInsertionPlanner::setShortcutIterations,
                    &ProbeInsertionPlanner::getShortcutIterations, "0:1:1000");
  declareParam<int>("shortcut_failures", this, &ProbeInsertionPlanner::setShortcutFailures,
                    &ProbeInsertionPlanner::getShortcutFailures, "1:1:1000");
  declareParam<double>("shortcut_fraction", this, &ProbeInsertionPlanner::setShortcutFraction,
                       &ProbeInsertionPlanner::getShortcutFraction, "0.01:0.01:1.");
  addPlannerProgressProperty("shortcuts INTEGER", [this] { return std::to_string(shortcuts_.load()); });
}

ob::PlannerPtr ProbeInsertionPlanner::Allocate(const ob::SpaceInformationPtr& si) {
  return std::make_shared<ProbeInsertionPlanner>(si);
}

void ProbeInsertionPlanner::setInnerPlanner(const std::string& name) {
  const std::string key = RegistryKey(name);
  PLIANT_THROW_UNLESS(key != "probeinsertion",
                      "ProbeInsertionPlanner: planner = '" << name << "': it cannot wrap itself");
  PLIANT_THROW_UNLESS(registry_.Contains(key),
                      "ProbeInsertionPlanner: planner = '" << name << "': not a registered planner");
  ob::PlannerPtr inner = registry_.Allocate(key, si_);
  // The old inner planner's parameters are bound to it: replace them by the new one's.
  std::vector<std::string> names;
  params().getParamNames(names);
  for (const std::string& n : names)
    if (n.rfind("planner.", 0) == 0) params().remove(n);
  params().include(inner->params(), "planner");
  inner_ = std::move(inner);
  inner_pdef_.reset();
  params_.planner = key;
  const ob::PlannerSpecs& specs = inner_->getSpecs();
  specs_.recognizedGoal = specs.recognizedGoal;
  specs_.approximateSolutions = specs.approximateSolutions;
  specs_.optimizingPaths = specs.optimizingPaths;
  specs_.directed = specs.directed;
  specs_.multithreaded = specs.multithreaded;
  specs_.provingSolutionNonExistence = specs.provingSolutionNonExistence;
  specs_.canReportIntermediateSolutions = false;  // solutions are re-checked before they are reported
}

void ProbeInsertionPlanner::setPresample(int n) {
  ProbeInsertionPlannerParams p = params_;
  p.presample = n;
  p.Validate();
  params_ = p;
  inner_pdef_.reset();
}

void ProbeInsertionPlanner::setShortcutIterations(int n) {
  ProbeInsertionPlannerParams p = params_;
  p.shortcut_iterations = n;
  p.Validate();
  params_ = p;
}

void ProbeInsertionPlanner::setShortcutFailures(int n) {
  ProbeInsertionPlannerParams p = params_;
  p.shortcut_failures = n;
  p.Validate();
  params_ = p;
}

void ProbeInsertionPlanner::setShortcutFraction(double fraction) {
  ProbeInsertionPlannerParams p = params_;
  p.shortcut_fraction = fraction;
  p.Validate();
  params_ = p;
}

void ProbeInsertionPlanner::setup() { Planner::setup(); }

void ProbeInsertionPlanner::clear() {
  Planner::clear();
  inner_->clear();
  inner_pdef_.reset();
  if (const auto* puncture = dynamic_cast<const PunctureMotionValidator*>(si_->getMotionValidator().get()))
    puncture->ClearStore();
  last_recheck_failed_ = false;
  shortcuts_ = 0;
}

void ProbeInsertionPlanner::getPlannerData(ob::PlannerData& data) const {
  Planner::getPlannerData(data);
  inner_->getPlannerData(data);
}

ob::PlannerStatus ProbeInsertionPlanner::PrepareInnerProblem(const ob::PlannerTerminationCondition& ptc) {
  auto inner_pdef = std::make_shared<ob::ProblemDefinition>(si_);
  for (unsigned i = 0; i < pdef_->getStartStateCount(); ++i) inner_pdef->addStartState(pdef_->getStartState(i));
  const ob::OptimizationObjectivePtr objective =
      pdef_->hasOptimizationObjective() ? pdef_->getOptimizationObjective() : nullptr;
  if (objective) inner_pdef->setOptimizationObjective(objective);
  const auto region = std::dynamic_pointer_cast<const ProbeGoalRegion>(pdef_->getGoal());
  if (region && params_.presample > 0) {
    ob::ScopedState<> scratch(si_);
    const auto cost = [&](const Eigen::Isometry3d& X_WB) {
      if (ptc) return std::numeric_limits<double>::infinity();  // out of time: the rest rank last
      region->map().FromPose(X_WB, scratch.get());
      if (!si_->isValid(scratch.get())) return std::numeric_limits<double>::infinity();
      return objective ? objective->stateCost(scratch.get()).value() : 0.0;
    };
    core::Rng rng(static_cast<std::uint64_t>(rng_.uniformInt(0, std::numeric_limits<int>::max())));
    learning::ProbeGoal best;
    try {
      best = region->task().PresampleGoal(rng, params_.presample, cost);
    } catch (const std::invalid_argument& e) {
      OMPL_ERROR("%s: goal presampling failed: %s", getName().c_str(), e.what());
      return ob::PlannerStatus::INVALID_GOAL;
    }
    if (!std::isfinite(best.cost)) {
      OMPL_ERROR("%s: none of the %d presampled goals is valid", getName().c_str(), params_.presample);
      return ob::PlannerStatus::INVALID_GOAL;
    }
    region->map().FromPose(best.X_WB, scratch.get());
    auto goal = std::make_shared<ob::GoalState>(si_);
    goal->setState(scratch);
    goal->setThreshold(kInnerGoalThreshold);
    inner_pdef->setGoal(goal);
  } else {
    inner_pdef->setGoal(pdef_->getGoal());
  }
  inner_->clear();
  inner_->setProblemDefinition(inner_pdef);
  if (!inner_->isSetup()) inner_->setup();  // clear() keeps a planner's set-up (its range, its structures)
  inner_pdef_ = std::move(inner_pdef);
  return ob::PlannerStatus::UNKNOWN;
}

bool ProbeInsertionPlanner::Recheck(const og::PathGeometric& path, std::size_t* bad_segment) const {
  if (path.getStateCount() == 0) return true;
  if (const auto* puncture = dynamic_cast<const PunctureMotionValidator*>(si_->getMotionValidator().get())) {
    const PathCheckResult result = puncture->CheckPath(path);
    if (!result.valid && bad_segment != nullptr) *bad_segment = result.segment;
    if (!result.valid) OMPL_DEBUG("%s: re-check: %s", getName().c_str(), result.reason.c_str());
    return result.valid;
  }
  if (!si_->isValid(path.getState(0))) {
    if (bad_segment != nullptr) *bad_segment = 0;
    return false;
  }
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    if (si_->checkMotion(path.getState(i), path.getState(i + 1))) continue;
    if (bad_segment != nullptr) *bad_segment = i;
    return false;
  }
  return true;
}

void ProbeInsertionPlanner::Shortcut(og::PathGeometric* path, const ob::PlannerTerminationCondition& ptc) {
  // With an objective, a shortcut must not raise the path's cost: straight is not cheaper when
  // the straight segment cuts through stiffer material than the detour did.
  const ob::OptimizationObjectivePtr objective =
      pdef_->hasOptimizationObjective() ? pdef_->getOptimizationObjective() : nullptr;
  ob::Cost cost = objective ? path->cost(objective) : ob::Cost(0.0);
  int failures = 0;
  for (int attempt = 0; attempt < params_.shortcut_iterations && failures < params_.shortcut_failures && !ptc;
       ++attempt) {
    const int n = static_cast<int>(path->getStateCount());
    if (n < 3) return;
    const int longest = std::max(2, static_cast<int>(params_.shortcut_fraction * n));
    const int i = rng_.uniformInt(0, n - 3);
    const int k = std::min(i + rng_.uniformInt(2, longest), n - 1);
    og::PathGeometric candidate(si_);
    for (int s = 0; s <= i; ++s) candidate.append(path->getState(s));
    for (int s = k; s < n; ++s) candidate.append(path->getState(s));
    const ob::Cost candidate_cost = objective ? candidate.cost(objective) : ob::Cost(0.0);
    if ((!objective || !objective->isCostBetterThan(cost, candidate_cost)) && Recheck(candidate)) {
      *path = candidate;
      cost = candidate_cost;
      ++shortcuts_;
      failures = 0;
    } else {
      ++failures;
    }
  }
}

ob::PlannerStatus ProbeInsertionPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  last_recheck_failed_ = false;
  shortcuts_ = 0;
  if (!inner_pdef_) {
    const ob::PlannerStatus prepared = PrepareInnerProblem(ptc);
    if (prepared != ob::PlannerStatus::UNKNOWN) return prepared;
  }
  std::shared_ptr<og::PathGeometric> path;
  bool warned = false;
  for (;;) {
    const ob::PlannerStatus inner_status = inner_->solve(ptc);
    if (!inner_pdef_->hasSolution()) {
      if (!path) return inner_status;
      break;  // out of time after a failed re-check: report that path's valid prefix
    }
    const auto found = std::dynamic_pointer_cast<og::PathGeometric>(inner_pdef_->getSolutionPath());
    if (!found) {
      OMPL_ERROR("%s: the inner planner %s returned a path that is not geometric", getName().c_str(),
                 params_.planner.c_str());
      return ob::PlannerStatus::CRASH;
    }
    path = std::make_shared<og::PathGeometric>(*found);
    std::size_t bad = 0;
    last_recheck_failed_ = !Recheck(*path, &bad);
    if (!last_recheck_failed_) {
      Shortcut(path.get(), ptc);
      break;
    }
    // Path-dependent validity broke (rewiring, the other tree, an evicted store entry): keep the
    // part that re-checks, and search again from scratch while there is time.
    if (!warned) {
      OMPL_WARN("%s: the path of %s fails the re-check from scratch at segment %zu; searching again", getName().c_str(),
                params_.planner.c_str(), bad);
      warned = true;
    }
    og::PathGeometric prefix(si_);
    for (std::size_t s = 0; s <= bad && s < path->getStateCount(); ++s) prefix.append(path->getState(s));
    *path = prefix;
    if (ptc) break;
    inner_->clear();
    inner_pdef_->clearSolutionPaths();
    if (const auto* puncture = dynamic_cast<const PunctureMotionValidator*>(si_->getMotionValidator().get()))
      puncture->ClearStore();
  }
  double distance = 0.0;
  const bool satisfied =
      !last_recheck_failed_ && pdef_->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1), &distance);
  if (last_recheck_failed_) pdef_->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1), &distance);
  pdef_->addSolutionPath(path, !satisfied, satisfied ? 0.0 : distance, getName());
  return satisfied ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

}  // namespace pliant::ompl_bridge
