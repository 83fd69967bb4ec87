// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_motion_validator.h.
#include <pliant/ompl_bridge/deformation_motion_validator.h>

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

namespace {
const deform::DeformationCostModel& Checked(const std::shared_ptr<const deform::DeformationCostModel>& model) {
  PLIANT_THROW_UNLESS(model != nullptr, "DeformationMotionValidator: model is null");
  return *model;
}
const ob::SpaceInformation* Checked(const ob::SpaceInformationPtr& si) {
  PLIANT_THROW_UNLESS(si != nullptr, "DeformationMotionValidator: space information is null");
  return si.get();
}
}  // namespace

DeformationMotionValidator::DeformationMotionValidator(const ob::SpaceInformationPtr& si,
                                                       std::shared_ptr<const deform::DeformationCostModel> model,
                                                       const RigidBodyStateMap& map, double resolution)
    : MotionValidator(si), sampler_(Checked(si), Checked(model), map, resolution) {}

void DeformationMotionValidator::Count(bool valid) const {
  const std::lock_guard<std::mutex> lock(counter_mutex_);
  if (valid) {
    ++valid_;
  } else {
    ++invalid_;
  }
}

bool DeformationMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const bool valid = sampler_.VisitSubStates(s1, s2, [&](unsigned k, unsigned, const ob::State* s) {
    return k == 0 || si_->isValid(s);
  });
  Count(valid);
  return valid;
}

bool DeformationMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                             std::pair<ob::State*, double>& lastValid) const {
  unsigned failed = 0, segments = 1;
  const bool valid = sampler_.VisitSubStates(s1, s2, [&](unsigned k, unsigned n, const ob::State* s) {
    segments = n;
    if (k == 0 || si_->isValid(s)) return true;
    failed = k;
    return false;
  });
  if (!valid) {
    const double fraction = static_cast<double>(failed - 1) / segments;
    lastValid.second = fraction;
    if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, fraction, lastValid.first);
  }
  Count(valid);
  return valid;
}

}  // namespace pliant::ompl_bridge
