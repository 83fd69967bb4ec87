// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_motion_validator.h.
#include <pliant/ompl_bridge/deformation_motion_validator.h>

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

namespace {
const ob::SpaceInformation* Checked(const ob::SpaceInformationPtr& si) {
  PLIANT_THROW_UNLESS(si != nullptr, "DeformationMotionValidator: space information is null");
  return si.get();
}
}  // namespace

DeformationMotionValidator::DeformationMotionValidator(const ob::SpaceInformationPtr& si, StateCostModel cost,
                                                       double resolution)
    : SubStateMotionValidator(si, MotionSampler(Checked(si), std::move(cost), resolution)) {}

}  // namespace pliant::ompl_bridge
