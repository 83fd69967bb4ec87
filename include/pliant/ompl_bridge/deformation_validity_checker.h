// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL state validity from the deformation cost model: a state is invalid iff it is outside
/// the state-space bounds or deformation-infeasible (a rigid–rigid pair, Eq. 3.1 of
/// Phillips-Grafflin 2017, or a body point outside the grid under the kInfeasible policy).
#pragma once

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/ompl_bridge/rigid_body_space.h>

namespace pliant::ompl_bridge {

/// Validity checker over an immutable DeformationCostModel. Thread safe: the model is shared
/// read-only and no query keeps state (OMPL calls isValid concurrently from pRRT, CForest, …).
class DeformationValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  /// @throws std::invalid_argument for a null si or model, or a state space `map` does not fit.
  DeformationValidityChecker(const ompl::base::SpaceInformationPtr& si,
                             std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map);

  using StateValidityChecker::clearance;
  using StateValidityChecker::isValid;

  /// si->satisfiesBounds(state) and the model finds the pose feasible.
  bool isValid(const ompl::base::State* state) const override;

  /// Smallest signed distance (metres) from the body's material points to environment
  /// material (DeformationCostModel::Clearance; negative = penetration). Approximate: sampled
  /// at the body points, trilinear in the SDF.
  double clearance(const ompl::base::State* state) const override;

  /// The cost model.
  const deform::DeformationCostModel& model() const { return *model_; }
  /// The state → pose map.
  const RigidBodyStateMap& map() const { return map_; }

 private:
  std::shared_ptr<const deform::DeformationCostModel> model_;
  RigidBodyStateMap map_;
};

}  // namespace pliant::ompl_bridge
