// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL state spaces for a rigid body (R^3, SE(2), SE(3)) and the map from their states to the
/// body pose X_WB that the deformation cost model evaluates.
#pragma once

#include <string>

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <Eigen/Geometry>

#include <pliant/model/rigid_body_pose_map.h>
#include <pliant/model/rigid_body_space.h>
#include <pliant/ompl_bridge/state_map.h>

namespace pliant::ompl_bridge {

// The space kinds are the model layer's; the OMPL adapter uses them as they are.
using model::ParseRigidBodySpace;
using model::RigidBodySpace;
using model::ToString;

/// An OMPL state space of the given kind with translation bounds. SE(2) uses the x and y rows
/// of the box only (its z is the plane height of the RigidBodyStateMap). `rotation_weight`
/// (se2, se3) weighs the rotation subspace in the distance, metres per radian: OMPL's 1 makes
/// a radian as long as a metre, so in a scene a few body lengths across most of a planner's
/// step is rotation; the body's radius makes a unit of distance move no point much more than a
/// unit of length (docs/decisions.md).
/// @throws std::invalid_argument if a used bound is not finite or min >= max (naming the axis),
///         or for a weight that is not finite and > 0.
ompl::base::StateSpacePtr MakeRigidBodyStateSpace(RigidBodySpace space, const Eigen::AlignedBox3d& translation_bounds,
                                                  double rotation_weight = 1.0);

/// Converts states of a MakeRigidBodyStateSpace space to configurations (the coordinates of
/// model::RigidBodyPoseMap: R^3 (x, y, z), SE(2) (x, y, yaw), SE(3) (x, y, z, qx, qy, qz, qw))
/// and body poses, and back.
///
/// - R^3: X_WB = (x, y, z) with the fixed orientation R_WB.
/// - SE(2): X_WB = Translation(x, y, plane_z) · Rz(yaw).
/// - SE(3): X_WB = Translation(x, y, z) · R(q), q normalised (a zero or non-finite quaternion
///   gives a non-finite pose, which the cost model reports as infeasible).
///
/// Immutable; safe to share between threads.
class RigidBodyStateMap final : public StateMap {
 public:
  /// @param space kind of the state space; @param plane_z height of the SE(2) plane (metres);
  /// @param fixed_orientation R_WB used for R^3 (normalised here).
  /// @throws std::invalid_argument if plane_z is not finite or the quaternion is not finite or zero.
  explicit RigidBodyStateMap(RigidBodySpace space, double plane_z = 0.0,
                             const Eigen::Quaterniond& fixed_orientation = Eigen::Quaterniond::Identity());

  using StateMap::ToConfiguration;
  int num_positions() const override { return pose_map_.num_positions(); }
  void ToConfiguration(const ompl::base::State* state, Eigen::VectorXd* q) const override;
  void FromConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q, ompl::base::State* state) const override;
  /// @throws std::invalid_argument unless `space` is what MakeRigidBodyStateSpace builds for
  ///         space() (RealVectorStateSpace of dimension 3, SE2StateSpace, SE3StateSpace).
  void CheckCompatible(const ompl::base::StateSpace& space) const override;

  /// X_WB of `state` (a state of a space of kind space()).
  Eigen::Isometry3d ToPose(const ompl::base::State* state) const;
  /// Writes X_WB into `state`: R^3 drops the orientation, SE(2) drops z and keeps the yaw of
  /// the body x axis projected on the plane, SE(3) keeps everything.
  void FromPose(const Eigen::Isometry3d& X_WB, ompl::base::State* state) const;

  /// Kind of state space.
  RigidBodySpace space() const { return pose_map_.space(); }
  /// Height of the SE(2) plane.
  double plane_z() const { return pose_map_.plane_z(); }
  /// Orientation used for R^3.
  const Eigen::Quaterniond& fixed_orientation() const { return pose_map_.fixed_orientation(); }
  /// The configuration ↔ pose map.
  const model::RigidBodyPoseMap& pose_map() const { return pose_map_; }

 private:
  model::RigidBodyPoseMap pose_map_;
};

}  // namespace pliant::ompl_bridge
