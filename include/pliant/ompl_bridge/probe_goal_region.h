// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The goal of the probe-insertion task as an OMPL goal region (Phillips-Grafflin 2017, ch. 4;
/// research/algorithms.md §2.1): "tip within tolerance of the target", sampled as the thesis
/// samples it (learning::ProbeTask::SampleGoal).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>

#include <ompl/base/goals/GoalSampleableRegion.h>

#include <pliant/core/random.h>
#include <pliant/learning/probe_task.h>
#include <pliant/ompl_bridge/rigid_body_space.h>

namespace pliant::ompl_bridge {

/// distanceGoal(s) = max(0, |tip(s) − target| − tolerance) and isSatisfied(s) ⇔ ProbeTask::InGoal
/// (boundary included; OMPL's GoalRegion tests distanceGoal < threshold, which no threshold
/// makes equal to InGoal, so both isSatisfied are overridden and the threshold is 0). sampleGoal draws
/// ProbeTask::SampleGoal poses (tip uniform in the tolerance ball, random orientation, planes respected; bounds, mount
/// sphere and validity are left to the planner's validity checks, as OMPL expects of goal samplers).
///
/// Thread safe: OMPL calls sampleGoal from a goal-sampling thread in some planners (and pRRT,
/// CForest from several); the generator, seeded from OMPL's RNG at construction (so
/// ompl::RNG::setSeed makes runs repeatable), is guarded by a mutex.
class ProbeGoalRegion final : public ompl::base::GoalSampleableRegion {
 public:
  /// @param map must be an SE(3) map (the probe turns to reach a goal; R^3 or SE(2) cannot
  ///        represent a sampled orientation).
  /// @throws std::invalid_argument for a null si or task, a map that is not SE(3) or does not fit
  ///         si's space, or a region SampleGoal cannot sample (it is tried once here).
  ProbeGoalRegion(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const learning::ProbeTask> task,
                  const RigidBodyStateMap& map);

  /// Tip distance to the target minus the tolerance, clamped at 0 (0 inside the region; +inf for
  /// a non-finite pose).
  double distanceGoal(const ompl::base::State* state) const override;
  /// ProbeTask::InGoal of the state's pose.
  bool isSatisfied(const ompl::base::State* state) const override;
  /// As above; sets *distance (if not null) to distanceGoal(state).
  bool isSatisfied(const ompl::base::State* state, double* distance) const override;
  /// A ProbeTask::SampleGoal pose. Should SampleGoal exhaust max_goal_attempts (the region
  /// has room, since the constructor drew a sample, but the planes may leave little), the
  /// constructor's sample is returned with an OMPL warning.
  void sampleGoal(ompl::base::State* state) const override;
  /// The region is continuous and samples do not repeat: the largest unsigned int (OMPL reads
  /// it as "can sample", and planners such as PRM as "keep drawing").
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

  /// The task.
  const learning::ProbeTask& task() const { return *task_; }
  /// Shared pointer to the task.
  const std::shared_ptr<const learning::ProbeTask>& task_ptr() const { return task_; }
  /// The state map.
  const RigidBodyStateMap& map() const { return map_; }

 private:
  std::shared_ptr<const learning::ProbeTask> task_;
  RigidBodyStateMap map_;
  Eigen::Isometry3d fallback_;  // the constructor's sample
  mutable std::mutex rng_mutex_;
  mutable core::Rng rng_;
};

}  // namespace pliant::ompl_bridge
