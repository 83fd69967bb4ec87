// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of rigid_body_space.h.
#include <pliant/ompl_bridge/rigid_body_space.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

ob::StateSpacePtr MakeRigidBodyStateSpace(RigidBodySpace space, const Eigen::AlignedBox3d& translation_bounds) {
  const int axes = space == RigidBodySpace::kSE2 ? 2 : 3;
  ob::RealVectorBounds bounds(static_cast<unsigned>(axes));
  for (int a = 0; a < axes; ++a) {
    const double lo = translation_bounds.min()[a], hi = translation_bounds.max()[a];
    PLIANT_THROW_UNLESS(std::isfinite(lo) && std::isfinite(hi) && lo < hi,
                        "MakeRigidBodyStateSpace(" << ToString(space) << "): translation bounds on axis " << "xyz"[a]
                                                   << " must be finite with min < max, got [" << lo << ", " << hi
                                                   << "]");
    bounds.setLow(static_cast<unsigned>(a), lo);
    bounds.setHigh(static_cast<unsigned>(a), hi);
  }
  switch (space) {
    case RigidBodySpace::kTranslation3: {
      auto s = std::make_shared<ob::RealVectorStateSpace>(3);
      s->setBounds(bounds);
      return s;
    }
    case RigidBodySpace::kSE2: {
      auto s = std::make_shared<ob::SE2StateSpace>();
      s->setBounds(bounds);
      return s;
    }
    case RigidBodySpace::kSE3: {
      auto s = std::make_shared<ob::SE3StateSpace>();
      s->setBounds(bounds);
      return s;
    }
  }
  PLIANT_THROW_UNLESS(false, "MakeRigidBodyStateSpace: invalid RigidBodySpace " << static_cast<int>(space));
  return nullptr;
}

RigidBodyStateMap::RigidBodyStateMap(RigidBodySpace space, double plane_z, const Eigen::Quaterniond& fixed_orientation)
    : space_(space), plane_z_(plane_z), fixed_orientation_(fixed_orientation) {
  PLIANT_THROW_UNLESS(std::isfinite(plane_z), "RigidBodyStateMap: plane_z must be finite, got " << plane_z);
  const double norm = fixed_orientation.norm();
  PLIANT_THROW_UNLESS(fixed_orientation.coeffs().allFinite() && norm > 1e-12,
                      "RigidBodyStateMap: fixed_orientation must be a finite non-zero quaternion, got (w "
                          << fixed_orientation.w() << ", x " << fixed_orientation.x() << ", y "
                          << fixed_orientation.y() << ", z " << fixed_orientation.z() << ")");
  fixed_orientation_.normalize();
}

Eigen::Isometry3d RigidBodyStateMap::ToPose(const ob::State* state) const {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  switch (space_) {
    case RigidBodySpace::kTranslation3: {
      const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      X_WB.linear() = fixed_orientation_.toRotationMatrix();
      X_WB.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      break;
    }
    case RigidBodySpace::kSE2: {
      const auto* s = state->as<ob::SE2StateSpace::StateType>();
      X_WB.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      X_WB.translation() = Eigen::Vector3d(s->getX(), s->getY(), plane_z_);
      break;
    }
    case RigidBodySpace::kSE3: {
      const auto* s = state->as<ob::SE3StateSpace::StateType>();
      const auto& r = s->rotation();
      const Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
      const double norm = q.norm();
      // Eigen leaves a zero quaternion unnormalised, and its rotation matrix would be the
      // identity: make such states non-finite so the model reports them infeasible.
      const double scale = norm > 0.0 ? 1.0 / norm : std::numeric_limits<double>::quiet_NaN();
      X_WB.linear() = Eigen::Quaterniond(scale * q.coeffs()).toRotationMatrix();
      X_WB.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
      break;
    }
  }
  return X_WB;
}

void RigidBodyStateMap::FromPose(const Eigen::Isometry3d& X_WB, ob::State* state) const {
  const Eigen::Vector3d t = X_WB.translation();
  switch (space_) {
    case RigidBodySpace::kTranslation3: {
      double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      v[0] = t.x();
      v[1] = t.y();
      v[2] = t.z();
      break;
    }
    case RigidBodySpace::kSE2: {
      auto* s = state->as<ob::SE2StateSpace::StateType>();
      const Eigen::Vector3d x_axis = X_WB.linear().col(0);
      s->setXY(t.x(), t.y());
      s->setYaw(std::atan2(x_axis.y(), x_axis.x()));
      break;
    }
    case RigidBodySpace::kSE3: {
      auto* s = state->as<ob::SE3StateSpace::StateType>();
      const Eigen::Quaterniond q(X_WB.linear());
      s->setXYZ(t.x(), t.y(), t.z());
      auto& r = s->rotation();
      r.w = q.w();
      r.x = q.x();
      r.y = q.y();
      r.z = q.z();
      break;
    }
  }
}

double RigidBodyStateMap::RotationAngle(const ob::State* a, const ob::State* b) const {
  switch (space_) {
    case RigidBodySpace::kTranslation3:
      return 0.0;
    case RigidBodySpace::kSE2: {
      const double d = std::remainder(b->as<ob::SE2StateSpace::StateType>()->getYaw() -
                                          a->as<ob::SE2StateSpace::StateType>()->getYaw(),
                                      2.0 * kPi);
      return std::abs(d);
    }
    case RigidBodySpace::kSE3: {
      const auto& qa = a->as<ob::SE3StateSpace::StateType>()->rotation();
      const auto& qb = b->as<ob::SE3StateSpace::StateType>()->rotation();
      const double na = std::sqrt(qa.w * qa.w + qa.x * qa.x + qa.y * qa.y + qa.z * qa.z);
      const double nb = std::sqrt(qb.w * qb.w + qb.x * qb.x + qb.y * qb.y + qb.z * qb.z);
      const double dot = (qa.w * qb.w + qa.x * qb.x + qa.y * qb.y + qa.z * qb.z) / (na * nb);
      return 2.0 * std::acos(std::min(1.0, std::abs(dot)));
    }
  }
  return 0.0;
}

void RigidBodyStateMap::CheckCompatible(const ob::StateSpace& space) const {
  bool ok = false;
  switch (space_) {
    case RigidBodySpace::kTranslation3: {
      const auto* r = dynamic_cast<const ob::RealVectorStateSpace*>(&space);
      ok = r != nullptr && r->getDimension() == 3;
      break;
    }
    case RigidBodySpace::kSE2:
      ok = dynamic_cast<const ob::SE2StateSpace*>(&space) != nullptr;
      break;
    case RigidBodySpace::kSE3:
      ok = dynamic_cast<const ob::SE3StateSpace*>(&space) != nullptr;
      break;
  }
  PLIANT_THROW_UNLESS(ok, "RigidBodyStateMap(" << ToString(space_) << "): state space '" << space.getName()
                                               << "' (dimension " << space.getDimension()
                                               << ") is not the space MakeRigidBodyStateSpace builds for "
                                               << ToString(space_));
}

}  // namespace pliant::ompl_bridge
