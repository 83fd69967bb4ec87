// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Sub-states of a motion at the environment grid resolution, shared by the motion validator
/// and the objectives so that both see exactly the same states of every motion.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>

#include <pliant/ompl_bridge/internal/sub_state_costs.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::ompl_bridge {

/// Splits the motion a → b into n equal steps of the state space's interpolation so that no
/// body point moves more than `resolution` per step:
/// n = max(1, ceil(model::CostModel::DisplacementBound(q_a, q_b) / resolution)), capped at
/// kMaxSegments (non-finite motions get n = 1). For a rigid body the bound is
/// |Δt| + |Δθ|·radius (linear translation, shortest-arc rotation about the body origin); for an
/// arm Σ_k |Δq_k|·r_k with the lever arms r_k of model::ArticulatedCostModel. Both hold along
/// OMPL's interpolation of the spaces MakeRigidBodyStateSpace and MakeJointStateSpace build.
///
/// Immutable; const methods allocate their own scratch state and are safe from many threads.
class MotionSampler final {
 public:
  /// Largest number of steps of one motion.
  static constexpr unsigned kMaxSegments = 1u << 24;

  /// @param si space information whose state space interpolates (not owned; must outlive this,
  ///           as OMPL's own validators assume); @param cost the cost model and state map;
  /// @param resolution longest point displacement per step (metres), 0 = grid resolution.
  /// @throws std::invalid_argument for a null si, a space the map does not fit, or a negative
  ///         or non-finite resolution.
  MotionSampler(const ompl::base::SpaceInformation* si, StateCostModel cost, double resolution = 0.0);

  /// Upper bound on any body point's displacement along a → b (metres).
  double DisplacementBound(const ompl::base::State* a, const ompl::base::State* b) const;
  /// Number of steps n >= 1 of the motion a → b.
  unsigned SegmentCount(const ompl::base::State* a, const ompl::base::State* b) const;

  /// Calls visit(k, n, state) for k = 0 .. n with the sub-state at fraction k/n: k = 0 passes
  /// `a` and k = n passes `b` themselves, interior states are interpolated into one scratch
  /// state (valid only during the call). Stops early and returns false when visit returns
  /// false; returns true otherwise.
  template <typename Visit>
  bool VisitSubStates(const ompl::base::State* a, const ompl::base::State* b, Visit&& visit) const {
    return internal::VisitInterpolatedStates(*si_, a, b, SegmentCount(a, b), std::forward<Visit>(visit));
  }

  /// Configurations of the n + 1 sub-states of a → b (first = a's, last = b's).
  std::vector<Eigen::VectorXd> Configurations(const ompl::base::State* a, const ompl::base::State* b) const;

  /// The cost model and state map.
  const StateCostModel& cost() const { return cost_; }
  /// Longest point displacement per step, metres.
  double resolution() const { return resolution_; }
  /// The space information.
  const ompl::base::SpaceInformation* space_information() const { return si_; }

 private:
  const ompl::base::SpaceInformation* si_;
  StateCostModel cost_;
  double resolution_;
};

}  // namespace pliant::ompl_bridge
