// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of motion_sampler.h.
#include <pliant/ompl_bridge/motion_sampler.h>

#include <cmath>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

MotionSampler::MotionSampler(const ob::SpaceInformation* si, StateCostModel cost, double resolution)
    : si_(si), cost_(std::move(cost)), resolution_(resolution) {
  PLIANT_THROW_UNLESS(si_ != nullptr, "MotionSampler: space information is null");
  cost_.map().CheckCompatible(*si_->getStateSpace());
  PLIANT_THROW_UNLESS(std::isfinite(resolution) && resolution >= 0.0,
                      "MotionSampler: resolution must be finite and >= 0 (0 = grid resolution), got " << resolution);
  if (resolution_ == 0.0) resolution_ = cost_.model().resolution();
}

double MotionSampler::DisplacementBound(const ob::State* a, const ob::State* b) const {
  return cost_.model().DisplacementBound(cost_.Configuration(a), cost_.Configuration(b));
}

unsigned MotionSampler::SegmentCount(const ob::State* a, const ob::State* b) const {
  const double steps = std::ceil(DisplacementBound(a, b) / resolution_);
  if (!std::isfinite(steps) || steps <= 1.0) return 1u;
  if (steps >= static_cast<double>(kMaxSegments)) return kMaxSegments;
  return static_cast<unsigned>(steps);
}

std::vector<Eigen::VectorXd> MotionSampler::Configurations(const ob::State* a, const ob::State* b) const {
  std::vector<Eigen::VectorXd> configurations;
  VisitSubStates(a, b, [&](unsigned k, unsigned n, const ob::State* s) {
    if (k == 0) configurations.reserve(n + 1);
    configurations.push_back(cost_.Configuration(s));
    return true;
  });
  return configurations;
}

}  // namespace pliant::ompl_bridge
