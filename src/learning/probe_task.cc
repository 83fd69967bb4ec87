// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/learning/probe_task.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include <pliant/core/error.h>
#include <pliant/deform/material_shape.h>

namespace pliant::learning {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }

std::string Str(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return out.str();
}

// Uniform rotation (Shoemake 1992, "Uniform random rotations").
Eigen::Quaterniond UniformRotation(core::Rng& rng) {
  const double u1 = rng.Uniform(0.0, 1.0), u2 = rng.Uniform(0.0, 1.0), u3 = rng.Uniform(0.0, 1.0);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(b * std::cos(2.0 * kPi * u3), a * std::sin(2.0 * kPi * u2), a * std::cos(2.0 * kPi * u2),
                            b * std::sin(2.0 * kPi * u3));
}

// Uniform point in the ball of radius r about c, by rejection from its cube (exactly uniform;
// 52 % acceptance).
Eigen::Vector3d UniformInBall(core::Rng& rng, const Eigen::Vector3d& c, double r) {
  while (true) {
    const Eigen::Vector3d u(rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0));
    if (u.squaredNorm() <= 1.0) return c + r * u;
  }
}

}  // namespace

void ProbeTaskParams::Validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  PLIANT_THROW_UNLESS(positive(probe_length),
                      "ProbeTaskParams: probe_length must be finite and > 0, got " << probe_length);
  PLIANT_THROW_UNLESS(positive(probe_radius),
                      "ProbeTaskParams: probe_radius must be finite and > 0, got " << probe_radius);
  PLIANT_THROW_UNLESS(positive(point_spacing),
                      "ProbeTaskParams: point_spacing must be finite and > 0, got " << point_spacing);
  PLIANT_THROW_UNLESS(point_spacing <= probe_length, "ProbeTaskParams: point_spacing must be <= probe_length ("
                                                         << probe_length << "), got " << point_spacing);
  PLIANT_THROW_UNLESS(Finite(mount_center), "ProbeTaskParams: mount_center must be finite, got " << Str(mount_center));
  PLIANT_THROW_UNLESS(positive(mount_radius),
                      "ProbeTaskParams: mount_radius must be finite and > 0, got " << mount_radius);
  PLIANT_THROW_UNLESS(Finite(position_bounds.min()) && Finite(position_bounds.max()) &&
                          (position_bounds.max().array() > position_bounds.min().array()).all(),
                      "ProbeTaskParams: position_bounds must be finite with max > min on every axis, got min "
                          << Str(position_bounds.min()) << " max " << Str(position_bounds.max()));
  for (std::size_t i = 0; i < collision_planes.size(); ++i) {
    const CollisionPlane& plane = collision_planes[i];
    PLIANT_THROW_UNLESS(Finite(plane.point), "ProbeTaskParams: collision_planes[" << i << "].point must be finite, got "
                                                                                  << Str(plane.point));
    PLIANT_THROW_UNLESS(
        Finite(plane.normal) && plane.normal.norm() > 1e-12,
        "ProbeTaskParams: collision_planes[" << i << "].normal must be finite and non-zero, got " << Str(plane.normal));
  }
  PLIANT_THROW_UNLESS(Finite(target), "ProbeTaskParams: target must be finite, got " << Str(target));
  PLIANT_THROW_UNLESS(positive(target_tolerance),
                      "ProbeTaskParams: target_tolerance must be finite and > 0, got " << target_tolerance);
  PLIANT_THROW_UNLESS(max_goal_attempts >= 1,
                      "ProbeTaskParams: max_goal_attempts must be >= 1, got " << max_goal_attempts);
}

deform::PointBody MakeProbeBody(const ProbeTaskParams& params) {
  params.Validate();
  deform::MaterialShape probe;
  probe.name = "probe";
  probe.kind = deform::ShapeKind::kCylinder;
  probe.radius = params.probe_radius;
  probe.length = params.probe_length;
  // Rigid and sensitive (§2.1): against deformable tissue Eq. 3.1 then charges exactly S_e.
  probe.material = deform::DeformationVoxel::Rigid(1.0f, 0u);
  return deform::PointBody::FromShapes({probe}, params.point_spacing);
}

ProbeTask::ProbeTask(ProbeTaskParams params) : params_(std::move(params)) {
  params_.Validate();
  for (CollisionPlane& plane : params_.collision_planes) plane.normal.normalize();
}

Eigen::Vector3d ProbeTask::Tip(const Eigen::Isometry3d& X_WB) const {
  return X_WB * Eigen::Vector3d(0.0, 0.0, 0.5 * params_.probe_length);
}

Eigen::Vector3d ProbeTask::Tail(const Eigen::Isometry3d& X_WB) const {
  return X_WB * Eigen::Vector3d(0.0, 0.0, -0.5 * params_.probe_length);
}

std::optional<int> ProbeTask::ViolatedPlane(const Eigen::Vector3d& p_W) const {
  for (std::size_t i = 0; i < params_.collision_planes.size(); ++i) {
    const CollisionPlane& plane = params_.collision_planes[i];
    if ((p_W - plane.point).dot(plane.normal) < 0.0) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<std::string> ProbeTask::ConstraintViolation(const Eigen::Isometry3d& X_WB) const {
  const Eigen::Vector3d p = X_WB.translation();
  std::ostringstream why;
  if (!Finite(p) || !params_.position_bounds.contains(p)) {
    why << "probe centre " << Str(p) << " is outside the position bounds";
    return why.str();
  }
  const double d = (p - params_.mount_center).norm();
  if (d > params_.mount_radius) {
    why << "probe centre " << Str(p) << " is " << d << " from the mount centre, beyond the mount radius "
        << params_.mount_radius;
    return why.str();
  }
  const Eigen::Vector3d tip = Tip(X_WB), tail = Tail(X_WB);
  for (const auto& [name, q] : {std::pair<const char*, Eigen::Vector3d>{"tip", tip}, {"tail", tail}}) {
    if (const std::optional<int> plane = ViolatedPlane(q)) {
      why << "probe " << name << " " << Str(q) << " is behind collision plane " << *plane;
      return why.str();
    }
  }
  return std::nullopt;
}

bool ProbeTask::InGoal(const Eigen::Isometry3d& X_WB) const {
  return (Tip(X_WB) - params_.target).norm() <= params_.target_tolerance;
}

Eigen::Isometry3d ProbeTask::SampleGoal(core::Rng& rng) const {
  const Eigen::Vector3d half_axis_B(0.0, 0.0, 0.5 * params_.probe_length);
  for (int attempt = 0; attempt < params_.max_goal_attempts; ++attempt) {
    const Eigen::Vector3d tip = UniformInBall(rng, params_.target, params_.target_tolerance);
    const Eigen::Quaterniond R_WB = UniformRotation(rng);
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = R_WB.toRotationMatrix();
    X_WB.translation() = tip - R_WB * half_axis_B;  // back off half a probe length
    if (!ViolatedPlane(Tip(X_WB)) && !ViolatedPlane(Tail(X_WB))) return X_WB;
  }
  std::ostringstream why;
  why << "ProbeTask::SampleGoal: no goal sample with tip within " << params_.target_tolerance << " of target "
      << Str(params_.target) << " kept its tip and tail in front of every collision plane in "
      << params_.max_goal_attempts << " attempts";
  // The params leave (almost) no room for a goal: a caller's error, so an ArgumentError.
  throw ArgumentError(why.str());
}

ProbeGoal ProbeTask::PresampleGoal(core::Rng& rng, int n,
                                   const std::function<double(const Eigen::Isometry3d&)>& cost_fn) const {
  PLIANT_THROW_UNLESS(n >= 1, "ProbeTask::PresampleGoal: n must be >= 1, got " << n);
  PLIANT_THROW_UNLESS(static_cast<bool>(cost_fn), "ProbeTask::PresampleGoal: cost_fn is empty");
  ProbeGoal best;
  bool have = false;
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d X_WB = SampleGoal(rng);
    const double cost = cost_fn(X_WB);
    // NaN never wins; the first sample is kept if nothing beats it.
    if (!have || (!std::isnan(cost) && (std::isnan(best.cost) || cost < best.cost))) {
      best = {X_WB, cost};
      have = true;
    }
  }
  return best;
}

}  // namespace pliant::learning
