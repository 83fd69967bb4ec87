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

ob::StateSpacePtr MakeRigidBodyStateSpace(RigidBodySpace space, const Eigen::AlignedBox3d& translation_bounds,
                                          double rotation_weight) {
  PLIANT_THROW_UNLESS(std::isfinite(rotation_weight) && rotation_weight > 0.0,
                      "MakeRigidBodyStateSpace: rotation_weight must be finite and > 0, got " << rotation_weight);
  const int axes = space == RigidBodySpace::kSE2 ? 2 : 3;
  ob::RealVectorBounds bounds(static_cast<unsigned>(axes));
  for (int a = 0; a < axes; ++a) {
    const double lo = translation_bounds.min()[a], hi = translation_bounds.max()[a];
    PLIANT_THROW_UNLESS(std::isfinite(lo) && std::isfinite(hi) && lo < hi,
                        "MakeRigidBodyStateSpace(" << ToString(space) << "): translation bounds on axis "
                                                   << "xyz"[a] << " must be finite with min < max, got [" << lo << ", "
                                                   << hi << "]");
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
      s->setSubspaceWeight(1, rotation_weight);
      return s;
    }
    case RigidBodySpace::kSE3: {
      auto s = std::make_shared<ob::SE3StateSpace>();
      s->setBounds(bounds);
      s->setSubspaceWeight(1, rotation_weight);
      return s;
    }
  }
  PLIANT_THROW_UNLESS(false, "MakeRigidBodyStateSpace: invalid RigidBodySpace " << static_cast<int>(space));
  return nullptr;
}

RigidBodyStateMap::RigidBodyStateMap(RigidBodySpace space, double plane_z, const Eigen::Quaterniond& fixed_orientation)
    : pose_map_(space, plane_z, fixed_orientation) {}

namespace {
// Reads the configuration coordinates of a state (Positions: at least 7 doubles).
template <typename Positions>
void ReadConfiguration(RigidBodySpace space, const ob::State* state, Positions* q) {
  switch (space) {
    case RigidBodySpace::kTranslation3: {
      const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      (*q)[0] = v[0], (*q)[1] = v[1], (*q)[2] = v[2];
      break;
    }
    case RigidBodySpace::kSE2: {
      const auto* s = state->as<ob::SE2StateSpace::StateType>();
      (*q)[0] = s->getX(), (*q)[1] = s->getY(), (*q)[2] = s->getYaw();
      break;
    }
    case RigidBodySpace::kSE3: {
      const auto* s = state->as<ob::SE3StateSpace::StateType>();
      const auto& r = s->rotation();
      (*q)[0] = s->getX(), (*q)[1] = s->getY(), (*q)[2] = s->getZ();
      (*q)[3] = r.x, (*q)[4] = r.y, (*q)[5] = r.z, (*q)[6] = r.w;
      break;
    }
  }
}
}  // namespace

void RigidBodyStateMap::ToConfiguration(const ob::State* state, Eigen::VectorXd* q) const {
  q->resize(num_positions());
  ReadConfiguration(space(), state, q);
}

void RigidBodyStateMap::FromConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q, ob::State* state) const {
  PLIANT_THROW_UNLESS(q.size() == num_positions(), "RigidBodyStateMap("
                                                       << ToString(space()) << ")::FromConfiguration: q has "
                                                       << q.size() << " coordinates, expected " << num_positions());
  switch (space()) {
    case RigidBodySpace::kTranslation3: {
      double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      v[0] = q[0], v[1] = q[1], v[2] = q[2];
      break;
    }
    case RigidBodySpace::kSE2: {
      auto* s = state->as<ob::SE2StateSpace::StateType>();
      s->setXY(q[0], q[1]);
      s->setYaw(q[2]);
      break;
    }
    case RigidBodySpace::kSE3: {
      auto* s = state->as<ob::SE3StateSpace::StateType>();
      s->setXYZ(q[0], q[1], q[2]);
      auto& r = s->rotation();
      r.x = q[3], r.y = q[4], r.z = q[5], r.w = q[6];
      break;
    }
  }
}

Eigen::Isometry3d RigidBodyStateMap::ToPose(const ob::State* state) const {
  Eigen::Matrix<double, 7, 1> q = Eigen::Matrix<double, 7, 1>::Zero();  // no allocation on this hot path
  ReadConfiguration(space(), state, &q);
  return pose_map_.ToPose(q.head(num_positions()));
}

void RigidBodyStateMap::FromPose(const Eigen::Isometry3d& X_WB, ob::State* state) const {
  FromConfiguration(pose_map_.FromPose(X_WB), state);
}

void RigidBodyStateMap::CheckCompatible(const ob::StateSpace& space) const {
  bool ok = false;
  switch (pose_map_.space()) {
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
  PLIANT_THROW_UNLESS(ok, "RigidBodyStateMap(" << ToString(pose_map_.space()) << "): state space '" << space.getName()
                                               << "' (dimension " << space.getDimension()
                                               << ") is not the space MakeRigidBodyStateSpace builds for "
                                               << ToString(pose_map_.space()));
}

}  // namespace pliant::ompl_bridge
