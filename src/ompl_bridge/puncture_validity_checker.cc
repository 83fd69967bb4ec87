// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of puncture_validity_checker.h.
#include <pliant/ompl_bridge/puncture_validity_checker.h>

#include <utility>

#include <ompl/base/SpaceInformation.h>

#include "checked_space_information.h"

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

PunctureValidityChecker::PunctureValidityChecker(const ob::SpaceInformationPtr& si, ProbeModel model)
    : StateValidityChecker(internal::CheckedSpaceInformation(si, "PunctureValidityChecker")), model_(std::move(model)) {
  model_.map().CheckCompatible(*si->getStateSpace());
  model_.checked().map().CheckCompatible(*si->getStateSpace());
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
}

bool PunctureValidityChecker::isValid(const ob::State* state) const {
  return model_.Check(*si_, state) == ProbeViolation::kNone;
}

double PunctureValidityChecker::clearance(const ob::State* state) const {
  return model_.checked().model().Clearance(model_.checked().Configuration(state));
}

}  // namespace pliant::ompl_bridge
