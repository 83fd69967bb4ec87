// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL state validity from the cost-model seam (model::CostModel): a state is invalid iff it
/// is outside the state-space bounds or infeasible (a rigid–rigid pair, Eq. 3.1 of
/// Phillips-Grafflin 2017, a body point outside the grid under the kInfeasible policy, or, for
/// a collision::HybridCostModel, an exact rigid collision). Rigid bodies and arms alike.
#pragma once

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::ompl_bridge {

/// Validity checker over an immutable cost model. Thread safe: the model is shared read-only
/// and no query keeps state (OMPL calls isValid concurrently from pRRT, CForest, …).
class DeformationValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  /// @throws std::invalid_argument for a null si, or a state space the map does not fit.
  DeformationValidityChecker(const ompl::base::SpaceInformationPtr& si, StateCostModel cost);
  /// A rigid body: StateCostModel(model, map).
  DeformationValidityChecker(const ompl::base::SpaceInformationPtr& si,
                             std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map)
      : DeformationValidityChecker(si, StateCostModel(std::move(model), map)) {}

  using StateValidityChecker::clearance;
  using StateValidityChecker::isValid;

  /// si->satisfiesBounds(state) and the model finds the configuration feasible. For arms the
  /// bounds are the joint limits.
  bool isValid(const ompl::base::State* state) const override;

  /// Smallest signed distance (metres) from the robot's material points to environment
  /// material (model::CostModel::Clearance; negative = penetration). Approximate: sampled at
  /// the body points, trilinear in the SDF.
  double clearance(const ompl::base::State* state) const override;

  /// The cost model and state map.
  const StateCostModel& cost() const { return cost_; }

 private:
  StateCostModel cost_;
};

}  // namespace pliant::ompl_bridge
