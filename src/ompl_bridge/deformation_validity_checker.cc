// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_validity_checker.h.
#include <pliant/ompl_bridge/deformation_validity_checker.h>

#include <utility>

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

DeformationValidityChecker::DeformationValidityChecker(const ob::SpaceInformationPtr& si,
                                                       std::shared_ptr<const deform::DeformationCostModel> model,
                                                       const RigidBodyStateMap& map)
    : StateValidityChecker(si), model_(std::move(model)), map_(map) {
  PLIANT_THROW_UNLESS(si != nullptr, "DeformationValidityChecker: space information is null");
  PLIANT_THROW_UNLESS(model_ != nullptr, "DeformationValidityChecker: model is null");
  map_.CheckCompatible(*si->getStateSpace());
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
}

bool DeformationValidityChecker::isValid(const ob::State* state) const {
  return si_->satisfiesBounds(state) && model_->IsFeasible(map_.ToPose(state));
}

double DeformationValidityChecker::clearance(const ob::State* state) const {
  return model_->Clearance(map_.ToPose(state));
}

}  // namespace pliant::ompl_bridge
