// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL seams for an articulated robot over the deformation cost model (Phillips-Grafflin
/// 2017, §3.2.2: the arm's state cost is Σ over all link points of Eq. 3.1): the state cost
/// c(q), the validity checker (joint limits + exact rigid collisions + deformation
/// feasibility) and the motion
/// validator that checks a joint-space motion at the grid resolution.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <pliant/collision/articulated_collision_checker.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/model/articulated_cost_model.h>
#include <pliant/ompl_bridge/internal/sub_state_costs.h>
#include <pliant/ompl_bridge/joint_space.h>

namespace pliant::ompl_bridge {

/// c(q) of an OMPL joint-space state: forward kinematics, then
/// model::ArticulatedCostModel::EvaluateState. Immutable; thread safe (buffers per call).
class ArticulatedStateCost final {
 public:
  /// @throws std::invalid_argument for a null model or a map whose size differs from the tree's.
  ArticulatedStateCost(std::shared_ptr<const model::ArticulatedCostModel> model, const JointStateMap& map);

  /// Cost, feasibility and counts of the state.
  deform::StateCost Evaluate(const ompl::base::State* state) const;
  /// c(q), or +inf if infeasible.
  double operator()(const ompl::base::State* state) const;

  /// The cost model.
  const model::ArticulatedCostModel& model() const { return *model_; }
  /// Shared pointer to the cost model.
  const std::shared_ptr<const model::ArticulatedCostModel>& model_ptr() const { return model_; }
  /// The state → q map.
  const JointStateMap& map() const { return map_; }

 private:
  std::shared_ptr<const model::ArticulatedCostModel> model_;
  JointStateMap map_;
};

/// Upper bound r_k (metres per unit of q_k) on how fast any body point of `model` moves when
/// coordinate k moves, over all configurations: for a revolute joint j driven by q_k,
/// |m_j|·max over points p below j of an upper bound on |p − o_j| (the chain of joint offsets
/// |t(X_PJ)| and prismatic travels from j down to p's link, plus |p_L|); for a prismatic joint,
/// |m_j|; summed over the joints coordinate k drives (m_j: mimic multiplier, 1 otherwise).
/// Since a point's velocity is Σ_j q̇_j (ω_j × (p − o_j)) or q̇_j·axis_j, |Δp| <= Σ_k |Δq_k|·r_k
/// along any joint-space segment.
std::vector<double> JointLeverArms(const model::ArticulatedCostModel& model);

/// Splits the motion a → b into n equal steps of the joint space's interpolation (linear per
/// coordinate, shortest arc for continuous joints) so that no body point moves more than
/// `resolution` per step: n = max(1, ceil(Σ_k |Δq_k|·r_k / resolution)) with r_k from
/// JointLeverArms (capped at kMaxSegments; non-finite motions get n = 1). With
/// R = max_k r_k, this is at most ceil(R·‖Δq‖₁ / resolution): a joint-space step of
/// resolution / R radians moves no point more than one cell.
/// Immutable; thread safe.
class ArticulatedMotionSampler final {
 public:
  /// Largest number of steps of one motion.
  static constexpr unsigned kMaxSegments = 1u << 24;

  /// @param si space information of MakeJointStateSpace(tree) (not owned; must outlive this);
  /// @param resolution longest point displacement per step (metres), 0 = grid resolution.
  /// @throws std::invalid_argument for a null si, an incompatible space, or a negative or
  ///         non-finite resolution.
  ArticulatedMotionSampler(const ompl::base::SpaceInformation* si, const model::ArticulatedCostModel& model,
                           const JointStateMap& map, double resolution = 0.0);

  /// Σ_k |Δq_k|·r_k for the motion a → b (metres).
  double DisplacementBound(const ompl::base::State* a, const ompl::base::State* b) const;
  /// Number of steps n >= 1 of the motion a → b.
  unsigned SegmentCount(const ompl::base::State* a, const ompl::base::State* b) const;

  /// Calls visit(k, n, state) for k = 0 .. n (see MotionSampler::VisitSubStates).
  template <typename Visit>
  bool VisitSubStates(const ompl::base::State* a, const ompl::base::State* b, Visit&& visit) const;

  /// Lever arm r_k of every coordinate (JointLeverArms).
  const std::vector<double>& lever_arms() const { return lever_arms_; }
  /// R = max_k r_k, metres per radian.
  double max_lever_arm() const;
  /// Longest point displacement per step, metres.
  double resolution() const { return resolution_; }
  /// The state → q map.
  const JointStateMap& map() const { return map_; }

 private:
  const ompl::base::SpaceInformation* si_;
  JointStateMap map_;
  std::vector<double> lever_arms_;
  double resolution_;
};

template <typename Visit>
bool ArticulatedMotionSampler::VisitSubStates(const ompl::base::State* a, const ompl::base::State* b,
                                              Visit&& visit) const {
  return internal::VisitInterpolatedStates(*si_, a, b, SegmentCount(a, b), std::forward<Visit>(visit));
}

/// Valid iff the state is within the joint limits (si->satisfiesBounds: the space's bounds are
/// the limits), no exact rigid collision occurs (collision::ArticulatedCollisionChecker:
/// checked link pairs and links against the rigid environment mesh, if a checker is given),
/// and the arm is deformation-feasible on the grid (no rigid–rigid point pair, no point
/// outside the grid under kInfeasible). Forward kinematics runs once per state. Thread safe.
class ArticulatedValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  /// Joint limits and deformation feasibility only. @throws std::invalid_argument for a null
  /// si or model, or an incompatible space.
  ArticulatedValidityChecker(const ompl::base::SpaceInformationPtr& si, ArticulatedStateCost cost);
  /// Also the exact rigid check of `rigid` (null: none). @throws std::invalid_argument as
  /// above, or if `rigid` was built for a tree with another number of links.
  ArticulatedValidityChecker(const ompl::base::SpaceInformationPtr& si, ArticulatedStateCost cost,
                             std::shared_ptr<const collision::ArticulatedCollisionChecker> rigid);

  using StateValidityChecker::isValid;
  /// Joint limits, the exact rigid check, then deformation feasibility.
  bool isValid(const ompl::base::State* state) const override;

  /// The state cost.
  const ArticulatedStateCost& cost() const { return cost_; }
  /// The exact rigid checker, or nullptr.
  const collision::ArticulatedCollisionChecker* rigid() const { return rigid_.get(); }

 private:
  ArticulatedStateCost cost_;
  std::shared_ptr<const collision::ArticulatedCollisionChecker> rigid_;
};

/// Checks every sub-state of ArticulatedMotionSampler with si->isValid (OMPL's contract: s1
/// not checked). Thread safe; the valid/invalid counters are updated under a mutex.
class ArticulatedMotionValidator final : public internal::SubStateMotionValidator<ArticulatedMotionSampler> {
 public:
  /// @param resolution longest point displacement between checks, metres (0 = grid resolution).
  /// @throws std::invalid_argument for a null si, an incompatible space or a bad resolution.
  ArticulatedMotionValidator(const ompl::base::SpaceInformationPtr& si, const model::ArticulatedCostModel& model,
                             const JointStateMap& map, double resolution = 0.0);
};

}  // namespace pliant::ompl_bridge
