// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Forward kinematics, point Jacobians and the configuration-space cost gradient of a
/// KinematicTree in R^n (Phillips-Grafflin 2017, §3.2.4, Eq. 3.2: ∇_q C = Σ_i J_i(q)^T g_i, with
/// J_i the translational Jacobian of contact point i and g_i its workspace cost gradient).
///
/// The Pinocchio model/data split: the tree is immutable and shared; each thread owns a
/// KinematicData that ForwardKinematics fills and the other functions read.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <pliant/core/error.h>
#include <pliant/model/kinematic_tree.h>

namespace pliant::model {

/// Per-query buffers of a KinematicTree: the link poses of the last ForwardKinematics call.
struct KinematicData {
  /// Buffers sized for `tree` (poses set to the identity).
  explicit KinematicData(const KinematicTree& tree)
      : q(Eigen::VectorXd::Zero(tree.num_positions())),
        X_WL(static_cast<std::size_t>(tree.num_links()), Eigen::Isometry3d::Identity()) {}

  Eigen::VectorXd q;                    ///< Configuration of the last ForwardKinematics call.
  std::vector<Eigen::Isometry3d> X_WL;  ///< Pose of every link in the world, indexed as tree.links().
};

/// Value of joint j at q (mimics apply their multiplier and offset; 0 for fixed joints).
inline double JointValue(const Joint& joint, const Eigen::VectorXd& q) {
  if (joint.q_index < 0) return 0.0;
  return joint.mimic_multiplier * q[joint.q_index] + joint.mimic_offset;
}

/// Fills data->X_WL with X_WL(q) = X_WR · Π (X_PJ · M(θ_j)) along each link's chain, and
/// data->q with q. Joint limits are not enforced (the state space does that); a non-finite q
/// gives non-finite poses, which the deformation cost model reports as infeasible.
/// @param X_WR pose of the root link in the world.
/// @throws std::invalid_argument if q or data do not have the tree's sizes.
inline void ForwardKinematics(const KinematicTree& tree, const Eigen::VectorXd& q, KinematicData* data,
                              const Eigen::Isometry3d& X_WR = Eigen::Isometry3d::Identity()) {
  PLIANT_THROW_UNLESS(data != nullptr, "ForwardKinematics: data is null");
  PLIANT_THROW_UNLESS(q.size() == tree.num_positions(), "ForwardKinematics: q has "
                                                            << q.size() << " entries, tree '" << tree.name() << "' has "
                                                            << tree.num_positions() << " coordinates");
  PLIANT_THROW_UNLESS(static_cast<int>(data->X_WL.size()) == tree.num_links(),
                      "ForwardKinematics: data has " << data->X_WL.size() << " links, tree '" << tree.name() << "' has "
                                                     << tree.num_links());
  data->q = q;
  data->X_WL[0] = X_WR;
  for (const Joint& joint : tree.joints()) {  // topological order: the parent pose is ready
    // X_WC = X_WP · X_PJ · M(value), composed as rotations and translations (M is a pure
    // rotation or a pure translation), which is cheaper than two general products.
    const Eigen::Isometry3d& X_WP = data->X_WL[joint.parent_link];
    Eigen::Isometry3d& X_WC = data->X_WL[joint.child_link];
    const Eigen::Matrix3d R_WJ = X_WP.linear() * joint.X_PJ.linear();
    Eigen::Vector3d p_WJ = X_WP.linear() * joint.X_PJ.translation() + X_WP.translation();
    switch (joint.type) {
      case JointType::kRevolute:
      case JointType::kContinuous:
        X_WC.linear() = R_WJ * Eigen::AngleAxisd(JointValue(joint, q), joint.axis).toRotationMatrix();
        break;
      case JointType::kPrismatic:
        p_WJ += R_WJ * (JointValue(joint, q) * joint.axis);
        X_WC.linear() = R_WJ;
        break;
      case JointType::kFixed:
        X_WC.linear() = R_WJ;
        break;
    }
    X_WC.translation() = p_WJ;
    X_WC.makeAffine();
  }
}

namespace internal {

/// @throws std::invalid_argument unless data matches tree and `link` is a link index.
inline void CheckLinkQuery(const KinematicTree& tree, const KinematicData& data, int link, const char* who) {
  PLIANT_THROW_UNLESS(static_cast<int>(data.X_WL.size()) == tree.num_links() && data.q.size() == tree.num_positions(),
                      who << ": data was not made for tree '" << tree.name() << "'");
  PLIANT_THROW_UNLESS(link >= 0 && link < tree.num_links(),
                      who << ": link index " << link << " is outside [0, " << tree.num_links() << ")");
}

/// Adds the generalised force of a world wrench (force F, moment M about the world origin)
/// acting on `link` to `gradient`: for each moving ancestor joint j with world axis a and
/// origin o, revolute: a·(M − o × F), prismatic: a·F, times the mimic multiplier.
inline void AddLinkWrench(const KinematicTree& tree, const KinematicData& data, int link, const Eigen::Vector3d& F,
                          const Eigen::Vector3d& M, Eigen::VectorXd* gradient) {
  for (int j = tree.link(link).parent_joint; j >= 0; j = tree.link(tree.joint(j).parent_link).parent_joint) {
    const Joint& joint = tree.joint(j);
    if (joint.q_index < 0) continue;
    // The child frame moves about (along) the axis, so axis and origin read off it are the joint's.
    const Eigen::Isometry3d& X_WC = data.X_WL[joint.child_link];
    const Eigen::Vector3d a_W = X_WC.linear() * joint.axis;
    const double g = joint.type == JointType::kPrismatic ? a_W.dot(F) : a_W.dot(M - X_WC.translation().cross(F));
    (*gradient)[joint.q_index] += joint.mimic_multiplier * g;
  }
}

}  // namespace internal

namespace internal {

/// PointJacobian for link poses X_WL (as ForwardKinematics fills them) and a world point p_W.
inline Eigen::Matrix3Xd PointJacobianAt(const KinematicTree& tree, const std::vector<Eigen::Isometry3d>& X_WL,
                                        int link, const Eigen::Vector3d& p_W) {
  Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, tree.num_positions());
  for (int j = tree.link(link).parent_joint; j >= 0; j = tree.link(tree.joint(j).parent_link).parent_joint) {
    const Joint& joint = tree.joint(j);
    if (joint.q_index < 0) continue;
    const Eigen::Isometry3d& X_WC = X_WL[static_cast<std::size_t>(joint.child_link)];
    const Eigen::Vector3d a_W = X_WC.linear() * joint.axis;
    const Eigen::Vector3d column =
        joint.type == JointType::kPrismatic ? a_W : Eigen::Vector3d(a_W.cross(p_W - X_WC.translation()));
    J.col(joint.q_index) += joint.mimic_multiplier * column;
  }
  return J;
}

}  // namespace internal

/// The 3 × n translational Jacobian ∂p_W/∂q of a point p_L fixed in `link`, at the
/// configuration of the last ForwardKinematics call: column k collects, for each moving
/// ancestor joint with coordinate k, a × (p_W − o) (revolute, continuous) or a (prismatic),
/// times its mimic multiplier (a, o: world axis and origin of the joint).
/// @throws std::invalid_argument for a bad link index or mismatched data.
inline Eigen::Matrix3Xd PointJacobian(const KinematicTree& tree, const KinematicData& data, int link,
                                      const Eigen::Vector3d& p_L) {
  internal::CheckLinkQuery(tree, data, link, "PointJacobian");
  return internal::PointJacobianAt(tree, data.X_WL, link, data.X_WL[static_cast<std::size_t>(link)] * p_L);
}

/// A workspace cost gradient at a point fixed in a link: one term of Eq. 3.2.
struct LinkPointGradient {
  int link = 0;                                          ///< Index into tree.links().
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();         ///< Point in the link frame.
  Eigen::Vector3d gradient_W = Eigen::Vector3d::Zero();  ///< ∂C/∂p_W, world frame.
};

/// Eq. 3.2 for R^n: Σ_i J_i^T g_i over the points, at the configuration of the last
/// ForwardKinematics call. Per link the points reduce to one world wrench, so the cost is
/// O(points + links · depth), not O(points · n).
/// @throws std::invalid_argument for a bad link index or mismatched data.
inline Eigen::VectorXd ConfigurationGradient(const KinematicTree& tree, const KinematicData& data,
                                             const std::vector<LinkPointGradient>& points) {
  std::vector<Eigen::Vector3d> F(static_cast<std::size_t>(tree.num_links()), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> M = F;
  for (const LinkPointGradient& p : points) {
    internal::CheckLinkQuery(tree, data, p.link, "ConfigurationGradient");
    F[p.link] += p.gradient_W;
    M[p.link] += (data.X_WL[p.link] * p.p_L).cross(p.gradient_W);
  }
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(tree.num_positions());
  for (int l = 0; l < tree.num_links(); ++l)
    if (!F[l].isZero(0.0) || !M[l].isZero(0.0)) internal::AddLinkWrench(tree, data, l, F[l], M[l], &gradient);
  return gradient;
}

}  // namespace pliant::model
