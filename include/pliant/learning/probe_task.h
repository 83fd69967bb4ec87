// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The probe-insertion task of Phillips-Grafflin 2017, ch. 4 (ISRR 2015; our notes
/// research/algorithms.md §2.1): a rigid cylindrical probe posed in SE(3), kept inside a mount
/// sphere and on the positive side of half-space "collision planes", whose goal is its tip within
/// a tolerance of a target. OMPL-free; the planner seams build on it.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/random.h>
#include <pliant/deform/point_body.h>

namespace pliant::learning {

/// A half-space {p : (p − point) · normal ≥ 0} that the probe's tip and tail must stay in.
struct CollisionPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< A point on the plane, world frame, m.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< Towards the allowed side; need not be unit.
};

/// Parameters of the probe-insertion task. Lengths in metres (the thesis' numbers are centimetres:
/// its probe length 10 is 0.10 here). Defaults are the thesis' values where it gives them.
struct ProbeTaskParams {
  /// Probe length along its axis (thesis 10 cm); tip at +length/2, tail at −length/2 on body z.
  double probe_length = 0.10;
  /// Probe radius (the thesis gives it per query; ours: 2.5 mm).
  double probe_radius = 0.0025;
  /// Spacing of the probe's points (its body lattice), > 0.
  double point_spacing = 0.00125;
  /// Centre of the mount sphere, world frame.
  Eigen::Vector3d mount_center = Eigen::Vector3d::Zero();
  /// The probe centre stays within this distance of `mount_center` (thesis 12 cm).
  double mount_radius = 0.12;
  /// Bounds of the probe centre's position (thesis ±12 cm on each axis).
  Eigen::AlignedBox3d position_bounds{Eigen::Vector3d::Constant(-0.12), Eigen::Vector3d::Constant(0.12)};
  /// Half-spaces the tip and tail must both lie in (may be empty).
  std::vector<CollisionPlane> collision_planes;
  /// Target point of the tip, world frame.
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  /// Goal region: tip within this distance of `target`, > 0.
  double target_tolerance = 0.005;
  /// Goal samples drawn before SampleGoal gives up, ≥ 1.
  int max_goal_attempts = 10000;

  /// @throws std::invalid_argument naming the field and its value for a non-finite or
  ///         non-positive length, radius, spacing, mount radius or tolerance, a spacing larger
  ///         than the probe, empty or non-finite bounds, a non-finite or zero plane normal, a
  ///         non-finite plane point, centre or target, or max_goal_attempts < 1.
  void Validate() const;
};

/// The probe as points: a rigid cylinder (D 0, S 1, object 0) of the params' radius and length,
/// axis along body +z, centred on the body origin, sampled at `point_spacing`.
/// @throws std::invalid_argument for invalid params.
deform::PointBody MakeProbeBody(const ProbeTaskParams& params);

/// A goal pose with the cost PresampleGoal ranked it by.
struct ProbeGoal {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< Probe pose (body in world).
  double cost = 0.0;                                       ///< cost_fn(X_WB).
};

/// The task's geometry: constraints, goal region and goal sampling. Immutable; share freely
/// (sampling takes the caller's Rng).
class ProbeTask final {
 public:
  /// @throws std::invalid_argument for invalid params (see ProbeTaskParams::Validate).
  explicit ProbeTask(ProbeTaskParams params);

  /// The params, with unit plane normals.
  const ProbeTaskParams& params() const { return params_; }

  /// Tip (+length/2 on body z) in the world.
  Eigen::Vector3d Tip(const Eigen::Isometry3d& X_WB) const;
  /// Tail (−length/2 on body z) in the world.
  Eigen::Vector3d Tail(const Eigen::Isometry3d& X_WB) const;

  /// Why X_WB violates the task constraints (centre outside the position bounds or the mount
  /// sphere, tip or tail on the negative side of a plane), or nullopt if it satisfies them all.
  std::optional<std::string> ConstraintViolation(const Eigen::Isometry3d& X_WB) const;
  /// True iff ConstraintViolation(X_WB) is nullopt.
  bool SatisfiesConstraints(const Eigen::Isometry3d& X_WB) const { return !ConstraintViolation(X_WB); }
  /// Index of the first plane the point p_W lies behind, or nullopt (on the plane is allowed).
  std::optional<int> ViolatedPlane(const Eigen::Vector3d& p_W) const;

  /// Tip within `target_tolerance` of the target (boundary included).
  bool InGoal(const Eigen::Isometry3d& X_WB) const;

  /// A goal pose as the thesis samples them (§2.1): tip uniform in the tolerance ball, orientation
  /// uniformly random (Shoemake), centre backed off half a probe length along the axis; samples
  /// whose tip or tail violate a plane are rejected. Position bounds and the mount sphere are not
  /// tested here (the validity checker's job, as in the thesis); a cost_fn for PresampleGoal can
  /// refuse them. @throws ArgumentError (a std::invalid_argument) naming the target after
  /// `max_goal_attempts` rejections: the target and planes leave (almost) no room for a goal.
  Eigen::Isometry3d SampleGoal(core::Rng& rng) const;

  /// The thesis' "presample" option: draws n goals with SampleGoal and keeps the one of lowest
  /// cost_fn (NaN ranks last; ties keep the earliest). If every cost is +inf or NaN, the first
  /// sample is returned with that cost. @throws std::invalid_argument for n < 1 or no cost_fn;
  /// ArgumentError as SampleGoal.
  ProbeGoal PresampleGoal(core::Rng& rng, int n, const std::function<double(const Eigen::Isometry3d&)>& cost_fn) const;

 private:
  ProbeTaskParams params_;
};

}  // namespace pliant::learning
