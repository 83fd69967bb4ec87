// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of probe_goal_region.h.
#include <pliant/ompl_bridge/probe_goal_region.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/core/error.h>

#include "checked_space_information.h"

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace {

// A 64-bit seed from a fresh OMPL generator (itself seeded by ompl::RNG's seed sequence).
std::uint64_t SeedFromOmpl() {
  ompl::RNG rng;
  const auto word = [&rng] { return static_cast<std::uint64_t>(rng.uniformInt(0, (1 << 30) - 1)); };
  return (word() << 34) ^ (word() << 17) ^ word();
}

}  // namespace

ProbeGoalRegion::ProbeGoalRegion(const ob::SpaceInformationPtr& si, std::shared_ptr<const learning::ProbeTask> task,
                                 const RigidBodyStateMap& map)
    : GoalSampleableRegion(internal::CheckedSpaceInformation(si, "ProbeGoalRegion")),
      task_(std::move(task)),
      map_(map),
      rng_(SeedFromOmpl()) {
  PLIANT_THROW_UNLESS(task_ != nullptr, "ProbeGoalRegion: probe task is null");
  PLIANT_THROW_UNLESS(map_.space() == RigidBodySpace::kSE3,
                      "ProbeGoalRegion: the state space must be se3, got " << ToString(map_.space()));
  map_.CheckCompatible(*si->getStateSpace());
  setThreshold(0.0);
  fallback_ = task_->SampleGoal(rng_);  // throws naming the target when the region has no room
}

double ProbeGoalRegion::distanceGoal(const ob::State* state) const {
  const double d = (task_->Tip(map_.ToPose(state)) - task_->params().target).norm();
  if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();  // a NaN pose is never in the goal
  return std::max(0.0, d - task_->params().target_tolerance);
}

bool ProbeGoalRegion::isSatisfied(const ob::State* state) const { return isSatisfied(state, nullptr); }

bool ProbeGoalRegion::isSatisfied(const ob::State* state, double* distance) const {
  const double d = distanceGoal(state);
  if (distance != nullptr) *distance = d;
  return std::isfinite(d) && task_->InGoal(map_.ToPose(state));
}

void ProbeGoalRegion::sampleGoal(ob::State* state) const {
  Eigen::Isometry3d X_WB = fallback_;
  {
    const std::lock_guard<std::mutex> lock(rng_mutex_);
    try {
      X_WB = task_->SampleGoal(rng_);
    } catch (const std::invalid_argument& e) {
      OMPL_WARN("ProbeGoalRegion: %s; returning the first goal sample", e.what());
    }
  }
  map_.FromPose(X_WB, state);
}

}  // namespace pliant::ompl_bridge
