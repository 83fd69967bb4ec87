// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of motion_sampler.h.
#include <pliant/ompl_bridge/motion_sampler.h>

#include <cmath>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

MotionSampler::MotionSampler(const ob::SpaceInformation* si, const deform::DeformationCostModel& model,
                             const RigidBodyStateMap& map, double resolution)
    : si_(si), map_(map), body_radius_(model.body().radius()), resolution_(resolution) {
  PLIANT_THROW_UNLESS(si_ != nullptr, "MotionSampler: space information is null");
  map_.CheckCompatible(*si_->getStateSpace());
  PLIANT_THROW_UNLESS(std::isfinite(resolution) && resolution >= 0.0,
                      "MotionSampler: resolution must be finite and >= 0 (0 = grid resolution), got " << resolution);
  if (resolution_ == 0.0) resolution_ = model.environment().geometry().resolution();
}

double MotionSampler::DisplacementBound(const ob::State* a, const ob::State* b) const {
  const double dt = (map_.ToPose(b).translation() - map_.ToPose(a).translation()).norm();
  return dt + map_.RotationAngle(a, b) * body_radius_;
}

unsigned MotionSampler::SegmentCount(const ob::State* a, const ob::State* b) const {
  const double steps = std::ceil(DisplacementBound(a, b) / resolution_);
  if (!std::isfinite(steps) || steps <= 1.0) return 1u;
  if (steps >= static_cast<double>(kMaxSegments)) return kMaxSegments;
  return static_cast<unsigned>(steps);
}

std::vector<Eigen::Isometry3d> MotionSampler::Poses(const ob::State* a, const ob::State* b) const {
  std::vector<Eigen::Isometry3d> poses;
  VisitSubStates(a, b, [&](unsigned k, unsigned n, const ob::State* s) {
    if (k == 0) poses.reserve(n + 1);
    poses.push_back(map_.ToPose(s));
    return true;
  });
  return poses;
}

}  // namespace pliant::ompl_bridge
