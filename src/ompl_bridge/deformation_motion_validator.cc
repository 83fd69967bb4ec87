// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_motion_validator.h.
#include <pliant/ompl_bridge/deformation_motion_validator.h>

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>

#include "checked_space_information.h"

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

DeformationMotionValidator::DeformationMotionValidator(const ob::SpaceInformationPtr& si, StateCostModel cost,
                                                       double resolution)
    : SubStateMotionValidator(
          si, MotionSampler(internal::CheckedSpaceInformation(si, "DeformationMotionValidator").get(), std::move(cost),
                            resolution)) {}

}  // namespace pliant::ompl_bridge
