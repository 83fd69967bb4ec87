// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_objectives.h.
#include <pliant/ompl_bridge/deformation_objectives.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <utility>

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>
#include <pliant/model/smallest_point_cost.h>
#include <pliant/ompl_bridge/internal/motion_cost_cache.h>
#include <pliant/ompl_bridge/internal/sub_state_costs.h>

#include "checked_space_information.h"

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

// ----------------------------------------------------------------------------------------------
DeformationIntegralObjective::DeformationIntegralObjective(const ob::SpaceInformationPtr& si, StateCostModel cost,
                                                           double resolution)
    : StateCostIntegralObjective(si, /*enableMotionCostInterpolation=*/true),
      sampler_(internal::CheckedSpaceInformation(si, "DeformationIntegralObjective").get(), std::move(cost),
               resolution),
      cache_(std::make_shared<internal::MotionCostCache>(si->getStateSpace())) {
  description_ = "Deformation Integral";
}

ob::Cost DeformationIntegralObjective::stateCost(const ob::State* s) const {
  return ob::Cost(sampler_.cost().CostOrInfinity(s));
}

ob::Cost DeformationIntegralObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(cache_->Get(s1, s2, [&] {
    const std::optional<double> total = internal::TrapezoidIntegral(
        sampler_, s1, s2, si_->distance(s1, s2), [&](const ob::State* s) { return sampler_.cost().CostOrInfinity(s); });
    return total ? *total : infiniteCost().value();
  }));
}

// ----------------------------------------------------------------------------------------------
DeformationWorkObjective::DeformationWorkObjective(const ob::SpaceInformationPtr& si, StateCostModel cost,
                                                   double path_length_weight, double resolution, WorkScale scale)
    : MechanicalWorkOptimizationObjective(si, path_length_weight),
      sampler_(internal::CheckedSpaceInformation(si, "DeformationWorkObjective").get(), std::move(cost), resolution),
      cache_(std::make_shared<internal::MotionCostCache>(si->getStateSpace())),
      scale_(scale),
      cost_unit_(1.0) {
  PLIANT_THROW_UNLESS(std::isfinite(path_length_weight) && path_length_weight >= 0.0,
                      "DeformationWorkObjective: path_length_weight must be finite and >= 0, got "
                          << path_length_weight);
  PLIANT_THROW_UNLESS(scale == WorkScale::kLinear || scale == WorkScale::kRelative,
                      "DeformationWorkObjective: invalid work scale " << static_cast<int>(scale));
  if (scale_ == WorkScale::kRelative) {
    const double unit = model::SmallestPointCost(sampler_.cost().model());
    if (unit > 0.0) cost_unit_ = unit;
  }
  description_ = scale_ == WorkScale::kLinear ? "Deformation Work" : "Relative Deformation Work";
}

double DeformationWorkObjective::Scaled(double c) const {
  return scale_ == WorkScale::kLinear ? c : std::log1p(c / cost_unit_);  // log1p(+inf) = +inf
}

ob::Cost DeformationWorkObjective::stateCost(const ob::State* s) const {
  return ob::Cost(Scaled(sampler_.cost().CostOrInfinity(s)));
}

ob::Cost DeformationWorkObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(cache_->Get(s1, s2, [&] {
    const std::optional<double> work = internal::PositiveIncrements(
        sampler_, s1, s2, [&](const ob::State* s) { return Scaled(sampler_.cost().CostOrInfinity(s)); });
    return work ? *work + pathLengthWeight_ * si_->distance(s1, s2) : infiniteCost().value();
  }));
}

// ----------------------------------------------------------------------------------------------
WeightedDeformationObjective::WeightedDeformationObjective(const ob::SpaceInformationPtr& si, StateCostModel cost,
                                                           double p, deform::PathCostVariant variant,
                                                           double resolution)
    : OptimizationObjective(si),
      sampler_(internal::CheckedSpaceInformation(si, "WeightedDeformationObjective").get(), std::move(cost),
               resolution),
      cache_(std::make_shared<internal::MotionCostCache>(si->getStateSpace())),
      p_(p),
      variant_(variant) {
  PLIANT_THROW_UNLESS(p >= 0.0 && p <= 1.0, "WeightedDeformationObjective: p must be in [0, 1], got " << p);
  PLIANT_THROW_UNLESS(variant == deform::PathCostVariant::kPerState || variant == deform::PathCostVariant::kSweptOnce,
                      "WeightedDeformationObjective: invalid path-cost variant " << static_cast<int>(variant));
  std::ostringstream description;
  description << "Weighted Deformation (p " << p << ", "
              << (variant == deform::PathCostVariant::kPerState ? "per state" : "swept once") << ")";
  description_ = description.str();
}

ob::Cost WeightedDeformationObjective::stateCost(const ob::State* s) const {
  const double c = sampler_.cost().CostOrInfinity(s);
  return std::isinf(c) ? infiniteCost() : ob::Cost(p_ * c);
}

ob::Cost WeightedDeformationObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(cache_->Get(s1, s2, [&] {
    const deform::PathCost d = sampler_.cost().model().EvaluatePathCost(sampler_.Configurations(s1, s2), variant_,
                                                                        /*charge_first_state=*/false);
    return d.feasible ? (1.0 - p_) * si_->distance(s1, s2) + p_ * d.cost : infiniteCost().value();
  }));
}

ob::Cost WeightedDeformationObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost((1.0 - p_) * si_->distance(s1, s2));
}

bool WeightedDeformationObjective::isSymmetric() const {
  return p_ == 0.0 && OptimizationObjective::isSymmetric();
}

}  // namespace pliant::ompl_bridge
