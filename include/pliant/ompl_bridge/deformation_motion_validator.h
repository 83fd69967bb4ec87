// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL motion validation at the environment grid resolution (instead of OMPL's fraction of
/// the space extent), so a thin rigid wall between two valid states is never skipped; for
/// rigid bodies and arms alike (MotionSampler).
#pragma once

#include <memory>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/ompl_bridge/internal/sub_state_costs.h>
#include <pliant/ompl_bridge/motion_sampler.h>

namespace pliant::ompl_bridge {

/// Checks every sub-state of MotionSampler (no body point moves more than one resolution step
/// between checks) with si->isValid, i.e. with whatever validity checker the space information
/// holds (normally a DeformationValidityChecker). Follows OMPL's contract: s1 is assumed valid
/// and not checked; the interior states and s2 are.
///
/// Thread safe: the validity checker is; the counters are updated under a mutex
/// (internal::SubStateMotionValidator).
class DeformationMotionValidator final : public internal::SubStateMotionValidator<MotionSampler> {
 public:
  /// @param cost gives the displacement bound and grid resolution of the MotionSampler
  ///        (validity itself comes from si's checker); @param resolution longest point
  ///        displacement between checks (metres), 0 = grid resolution.
  /// @throws std::invalid_argument for a null si, an incompatible state space or a bad resolution.
  DeformationMotionValidator(const ompl::base::SpaceInformationPtr& si, StateCostModel cost, double resolution = 0.0);
  /// A rigid body: StateCostModel(model, map).
  DeformationMotionValidator(const ompl::base::SpaceInformationPtr& si,
                             std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map,
                             double resolution = 0.0)
      : DeformationMotionValidator(si, StateCostModel(std::move(model), map), resolution) {}
};

}  // namespace pliant::ompl_bridge
