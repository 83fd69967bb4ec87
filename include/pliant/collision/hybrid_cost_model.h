// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The hybrid cost model: exact FCL collision checks for the rigid parts (robot or links
/// against a rigid environment mesh, and an arm's self-collision), the deformation cost model
/// (Eq. 3.1 of Phillips-Grafflin 2017, summed over body points) for the deformable ones, behind
/// the one cost-model seam (model::CostModel), so every OMPL seam takes it as it takes the
/// plain model.
#pragma once

#include <memory>
#include <vector>

#include <pliant/collision/articulated_collision_checker.h>
#include <pliant/collision/mesh_collision_checker.h>
#include <pliant/model/cost_model.h>

namespace pliant::collision {

/// A configuration is feasible iff the exact rigid check finds no collision and the soft model
/// finds it feasible; its cost, contacts and gradient are the soft model's (rigid parts never
/// cost, they only forbid). Immutable and thread safe.
class HybridCostModel final : public model::CostModel {
 public:
  /// A rigid body: `rigid` checks the body's mesh (at BodyPoses(q)[0]) against the rigid
  /// environment parts (null: no rigid parts); `soft` is a one-body model whose grid holds
  /// only the deformable parts (rigid ones would be judged twice, and by voxels).
  /// @throws std::invalid_argument if soft is null or has more than one body.
  HybridCostModel(std::shared_ptr<const model::CostModel> soft, std::shared_ptr<const MeshCollisionChecker> rigid);
  /// An arm: `rigid` checks the links (at BodyPoses(q)) against each other and the rigid
  /// environment (null: no rigid check). @throws std::invalid_argument if soft is null or
  /// the checker was built for another number of links.
  HybridCostModel(std::shared_ptr<const model::CostModel> soft,
                  std::shared_ptr<const ArticulatedCollisionChecker> rigid);

  /// The exact rigid check alone: true if q is in rigid collision. @throws std::invalid_argument
  /// for a q of the wrong size.
  bool Collides(const model::ConfigurationRef& q) const;
  /// The first rigid collision at q, described ("link5 touches environment"), or empty.
  std::string DescribeCollision(const model::ConfigurationRef& q) const;

  /// The soft model.
  const model::CostModel& soft() const { return *soft_; }
  /// The rigid body's checker, or nullptr.
  const MeshCollisionChecker* mesh_checker() const { return mesh_.get(); }
  /// The arm's checker, or nullptr.
  const ArticulatedCollisionChecker* articulated_checker() const { return articulated_.get(); }

 private:
  bool CollidesAt(const std::vector<Eigen::Isometry3d>& poses) const;

  int DoNumPositions() const override { return soft_->num_positions(); }
  int DoNumVelocities() const override { return soft_->num_velocities(); }
  int DoNumBodies() const override { return soft_->num_bodies(); }
  const deform::DeformationCostModel* DoBodyModel(int i) const override { return soft_->body_model(i); }
  void DoBodyPoses(const model::ConfigurationRef& q, std::vector<Eigen::Isometry3d>* poses) const override {
    *poses = soft_->BodyPoses(q);
  }
  deform::StateCost DoEvaluateState(const model::ConfigurationRef& q) const override;
  double DoClearance(const model::ConfigurationRef& q) const override;
  Eigen::VectorXd DoComputeCostGradient(const model::ConfigurationRef& q) const override {
    return soft_->ComputeCostGradient(q);
  }
  Eigen::VectorXd DoIntegrate(const model::ConfigurationRef& q, const model::ConfigurationRef& v) const override {
    return soft_->Integrate(q, v);
  }
  double DoDisplacementBound(const model::ConfigurationRef& qa, const model::ConfigurationRef& qb) const override {
    return soft_->DisplacementBound(qa, qb);
  }
  deform::PathCost DoEvaluatePathCost(const std::vector<Eigen::VectorXd>& path, deform::PathCostVariant variant,
                                      bool charge_first_state) const override;
  Eigen::VectorXd DoDifference(const model::ConfigurationRef& qa, const model::ConfigurationRef& qb) const override {
    return soft_->Difference(qa, qb);
  }
  double DoDistance(const model::ConfigurationRef& qa, const model::ConfigurationRef& qb) const override {
    return soft_->Distance(qa, qb);
  }
  Eigen::Matrix3Xd DoPointJacobian(const model::ConfigurationRef& q, const std::vector<Eigen::Isometry3d>& poses,
                                   int body, const Eigen::Vector3d& p_W) const override {
    return soft_->PointJacobian(q, poses, body, p_W);
  }

  std::shared_ptr<const model::CostModel> soft_;
  std::shared_ptr<const MeshCollisionChecker> mesh_;
  std::shared_ptr<const ArticulatedCollisionChecker> articulated_;
};

}  // namespace pliant::collision
