// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_validity_checker.h.
#include <pliant/ompl_bridge/deformation_validity_checker.h>

#include <utility>

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>

#include "checked_space_information.h"

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

DeformationValidityChecker::DeformationValidityChecker(const ob::SpaceInformationPtr& si, StateCostModel cost)
    : StateValidityChecker(internal::CheckedSpaceInformation(si, "DeformationValidityChecker")), cost_(std::move(cost)) {
  cost_.map().CheckCompatible(*si->getStateSpace());
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
}

bool DeformationValidityChecker::isValid(const ob::State* state) const {
  return si_->satisfiesBounds(state) && cost_.Evaluate(state).feasible;
}

double DeformationValidityChecker::clearance(const ob::State* state) const {
  return cost_.model().Clearance(cost_.Configuration(state));
}

}  // namespace pliant::ompl_bridge
