// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Configurations of a rigid body (R^3, SE(2), SE(3)) as coordinate vectors, and the map from
/// them to the body pose X_WB that the deformation cost model evaluates.
#pragma once

#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <pliant/core/error.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/model/rigid_body_space.h>

namespace pliant::model {

/// Converts configurations of a rigid body to poses and back, and moves them along tangents.
///
/// | space | q (positions)                  | tangent (velocities)             | pose X_WB                          |
/// |-------|--------------------------------|----------------------------------|------------------------------------|
/// | R^3   | x, y, z                        | vx, vy, vz                       | (x, y, z) with fixed orientation   |
/// | SE(2) | x, y, yaw                      | vx, vy, ωz                       | Translation(x, y, plane_z)·Rz(yaw) |
/// | SE(3) | x, y, z, qx, qy, qz, qw        | vx, vy, vz, ωx, ωy, ωz (world)   | Translation(x, y, z)·R(q/|q|)      |
///
/// The SE(3) quaternion order is OMPL's (x, y, z, w); a zero or non-finite quaternion gives a
/// non-finite pose, which the cost model reports as infeasible. Immutable; share it freely.
class RigidBodyPoseMap final {
 public:
  /// @param space kind of configuration space; @param plane_z height of the SE(2) plane
  /// (metres); @param fixed_orientation R_WB used for R^3 (normalised here).
  /// @throws std::invalid_argument if plane_z is not finite or the quaternion is not finite or zero.
  explicit RigidBodyPoseMap(RigidBodySpace space, double plane_z = 0.0,
                            const Eigen::Quaterniond& fixed_orientation = Eigen::Quaterniond::Identity())
      : space_(space), plane_z_(plane_z), fixed_orientation_(fixed_orientation) {
    PLIANT_THROW_UNLESS(std::isfinite(plane_z), "RigidBodyPoseMap: plane_z must be finite, got " << plane_z);
    PLIANT_THROW_UNLESS(fixed_orientation.coeffs().allFinite() && fixed_orientation.norm() > 1e-12,
                        "RigidBodyPoseMap: fixed_orientation must be a finite non-zero quaternion, got (w "
                            << fixed_orientation.w() << ", x " << fixed_orientation.x() << ", y "
                            << fixed_orientation.y() << ", z " << fixed_orientation.z() << ")");
    fixed_orientation_.normalize();
  }

  /// Number of configuration coordinates (3, 3, 7).
  int num_positions() const { return space_ == RigidBodySpace::kSE3 ? 7 : 3; }
  /// Number of tangent components (3, 3, 6).
  int num_velocities() const { return space_ == RigidBodySpace::kSE3 ? 6 : 3; }

  /// X_WB of configuration q. @pre q.size() == num_positions().
  template <typename Derived>
  Eigen::Isometry3d ToPose(const Eigen::MatrixBase<Derived>& q) const {
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    switch (space_) {
      case RigidBodySpace::kTranslation3:
        X_WB.linear() = fixed_orientation_.toRotationMatrix();
        X_WB.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
        break;
      case RigidBodySpace::kSE2:
        X_WB.linear() = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
        X_WB.translation() = Eigen::Vector3d(q[0], q[1], plane_z_);
        break;
      case RigidBodySpace::kSE3: {
        const Eigen::Quaterniond r(q[6], q[3], q[4], q[5]);
        const double norm = r.norm();
        // Eigen leaves a zero quaternion unnormalised, and its rotation matrix would be the
        // identity: make such configurations non-finite so the model reports them infeasible.
        const double scale = norm > 0.0 ? 1.0 / norm : std::numeric_limits<double>::quiet_NaN();
        X_WB.linear() = Eigen::Quaterniond(scale * r.coeffs()).toRotationMatrix();
        X_WB.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
        break;
      }
    }
    return X_WB;
  }

  /// Configuration of pose X_WB: R^3 drops the orientation, SE(2) drops z and keeps the yaw of
  /// the body x axis projected on the plane, SE(3) keeps everything.
  Eigen::VectorXd FromPose(const Eigen::Isometry3d& X_WB) const {
    const Eigen::Vector3d t = X_WB.translation();
    Eigen::VectorXd q(num_positions());
    switch (space_) {
      case RigidBodySpace::kTranslation3:
        q << t;
        break;
      case RigidBodySpace::kSE2: {
        const Eigen::Vector3d x_axis = X_WB.linear().col(0);
        q << t.x(), t.y(), std::atan2(x_axis.y(), x_axis.x());
        break;
      }
      case RigidBodySpace::kSE3: {
        const Eigen::Quaterniond r(X_WB.linear());
        q << t, r.x(), r.y(), r.z(), r.w();
        break;
      }
    }
    return q;
  }

  /// Angle (radians) of the rotation between two configurations (0 for R^3; the shortest yaw
  /// difference for SE(2); 2·acos|⟨q_a, q_b⟩| of the normalised quaternions for SE(3)).
  template <typename A, typename B>
  double RotationAngle(const Eigen::MatrixBase<A>& qa, const Eigen::MatrixBase<B>& qb) const {
    switch (space_) {
      case RigidBodySpace::kTranslation3:
        return 0.0;
      case RigidBodySpace::kSE2:
        return std::abs(std::remainder(qb[2] - qa[2], 2.0 * kPi));
      case RigidBodySpace::kSE3: {
        const Eigen::Vector4d ra = qa.template tail<4>(), rb = qb.template tail<4>();
        const double dot = ra.dot(rb) / (ra.norm() * rb.norm());
        return 2.0 * std::acos(std::min(1.0, std::abs(dot)));
      }
    }
    return 0.0;
  }

  /// q ⊕ v: translate by the linear part; rotate by exp(ω) in the world frame about the body
  /// origin (SE(2): yaw + ωz, wrapped into [−π, π]).
  Eigen::VectorXd Integrate(const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v) const {
    switch (space_) {
      case RigidBodySpace::kTranslation3:
        return q + v;
      case RigidBodySpace::kSE2: {
        Eigen::VectorXd out = q + v;
        out[2] = std::remainder(out[2], 2.0 * kPi);
        return out;
      }
      case RigidBodySpace::kSE3: {
        Eigen::Isometry3d X = ToPose(q);
        X.translation() += v.head<3>();
        const Eigen::Vector3d omega = v.tail<3>();
        const double angle = omega.norm();
        if (angle > 0.0) X.linear() = Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix() * X.linear();
        return FromPose(X);
      }
    }
    return q;
  }

  /// qb ⊖ qa, the inverse of Integrate: translation difference; SE(2) yaw difference wrapped
  /// into [−π, π]; SE(3) the world-frame rotation vector of R_b·R_aᵀ (angle in [0, π]).
  Eigen::VectorXd Difference(const Eigen::Ref<const Eigen::VectorXd>& qa,
                             const Eigen::Ref<const Eigen::VectorXd>& qb) const {
    switch (space_) {
      case RigidBodySpace::kTranslation3:
        return qb - qa;
      case RigidBodySpace::kSE2: {
        Eigen::VectorXd v = qb - qa;
        v[2] = std::remainder(v[2], 2.0 * kPi);
        return v;
      }
      case RigidBodySpace::kSE3: {
        const Eigen::Isometry3d Xa = ToPose(qa), Xb = ToPose(qb);
        Eigen::VectorXd v(6);
        v.head<3>() = Xb.translation() - Xa.translation();
        const Eigen::AngleAxisd r(Eigen::Matrix3d(Xb.linear() * Xa.linear().transpose()));  // angle in [0, π]
        v.tail<3>() = r.angle() * r.axis();
        return v;
      }
    }
    return qb - qa;
  }

  /// |Δt| + RotationAngle (R^3: |Δt|; SE(2): |Δxy| + |Δθ|).
  double Distance(const Eigen::Ref<const Eigen::VectorXd>& qa, const Eigen::Ref<const Eigen::VectorXd>& qb) const {
    const int n = space_ == RigidBodySpace::kSE2 ? 2 : 3;
    return (qb.head(n) - qa.head(n)).norm() + RotationAngle(qa, qb);
  }

  /// ∂p_W/∂v of a body point at p_W when the body origin is at o_W (see CostModel::PointJacobian).
  Eigen::Matrix3Xd PointJacobian(const Eigen::Vector3d& o_W, const Eigen::Vector3d& p_W) const {
    Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, num_velocities());
    const Eigen::Vector3d r = p_W - o_W;
    switch (space_) {
      case RigidBodySpace::kTranslation3:
        J.leftCols<3>().setIdentity();
        break;
      case RigidBodySpace::kSE2:
        J(0, 0) = 1.0;
        J(1, 1) = 1.0;
        J.col(2) = Eigen::Vector3d(-r.y(), r.x(), 0.0);  // ẑ × r
        break;
      case RigidBodySpace::kSE3:
        J.leftCols<3>().setIdentity();
        J.col(3) = Eigen::Vector3d(0.0, -r.z(), r.y());  // x̂ × r
        J.col(4) = Eigen::Vector3d(r.z(), 0.0, -r.x());  // ŷ × r
        J.col(5) = Eigen::Vector3d(-r.y(), r.x(), 0.0);  // ẑ × r
        break;
    }
    return J;
  }

  /// The components of a world-frame spatial gradient (∂/∂t, ∂/∂ω about the body origin) that
  /// this space moves along: R^3 the translation, SE(2) (∂x, ∂y, ∂ωz), SE(3) all six.
  Eigen::VectorXd ToTangent(const deform::SpatialGradient& g) const {
    switch (space_) {
      case RigidBodySpace::kTranslation3:
        return g.head<3>();
      case RigidBodySpace::kSE2:
        return deform::ToSE2Gradient(g);
      case RigidBodySpace::kSE3:
        return g;
    }
    return g;
  }

  /// Kind of configuration space.
  RigidBodySpace space() const { return space_; }
  /// Height of the SE(2) plane.
  double plane_z() const { return plane_z_; }
  /// Orientation used for R^3.
  const Eigen::Quaterniond& fixed_orientation() const { return fixed_orientation_; }

 private:
  static constexpr double kPi = 3.14159265358979323846;

  RigidBodySpace space_;
  double plane_z_;
  Eigen::Quaterniond fixed_orientation_;
};

}  // namespace pliant::model
