// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The cost-model seam (cost_model.h) for one rigid body in R^3, SE(2) or SE(3): a
/// deform::DeformationCostModel evaluated at the pose of the configuration (Phillips-Grafflin
/// 2017: state cost Σ of Eq. 3.1 over the body's points, §3.2.2; gradient Eq. 3.2 through the
/// rigid-body Jacobian, §3.2.4).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <pliant/core/error.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/model/cost_model.h>
#include <pliant/model/rigid_body_pose_map.h>

namespace pliant::model {

/// A rigid body's DeformationCostModel behind the CostModel seam. Immutable; thread safe.
class RigidBodyCostModel final : public CostModel {
 public:
  /// @throws std::invalid_argument if `model` is null.
  RigidBodyCostModel(std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyPoseMap& map)
      : model_(std::move(model)), map_(map) {
    PLIANT_THROW_UNLESS(model_ != nullptr, "RigidBodyCostModel: model is null");
  }

  /// X_WB of q.
  Eigen::Isometry3d ToPose(const ConfigurationRef& q) const {
    CheckConfiguration(q, "ToPose");
    return map_.ToPose(q);
  }
  /// The body's deformation cost model.
  const deform::DeformationCostModel& model() const { return *model_; }
  /// Shared pointer to it.
  const std::shared_ptr<const deform::DeformationCostModel>& model_ptr() const { return model_; }
  /// The configuration ↔ pose map.
  const RigidBodyPoseMap& pose_map() const { return map_; }

 private:
  int DoNumPositions() const override { return map_.num_positions(); }
  int DoNumVelocities() const override { return map_.num_velocities(); }
  int DoNumBodies() const override { return 1; }
  const deform::DeformationCostModel* DoBodyModel(int) const override { return model_.get(); }
  void DoBodyPoses(const ConfigurationRef& q, std::vector<Eigen::Isometry3d>* poses) const override {
    poses->assign(1, map_.ToPose(q));
  }
  deform::StateCost DoEvaluateState(const ConfigurationRef& q) const override {
    return model_->EvaluateState(map_.ToPose(q));
  }
  double DoClearance(const ConfigurationRef& q) const override { return model_->Clearance(map_.ToPose(q)); }
  Eigen::VectorXd DoComputeCostGradient(const ConfigurationRef& q) const override {
    return map_.ToTangent(model_->ComputeCostGradient(map_.ToPose(q)));
  }
  Eigen::VectorXd DoIntegrate(const ConfigurationRef& q, const ConfigurationRef& v) const override {
    return map_.Integrate(q, v);
  }
  Eigen::VectorXd DoDifference(const ConfigurationRef& qa, const ConfigurationRef& qb) const override {
    return map_.Difference(qa, qb);
  }
  double DoDistance(const ConfigurationRef& qa, const ConfigurationRef& qb) const override {
    return map_.Distance(qa, qb);
  }
  Eigen::Matrix3Xd DoPointJacobian(const ConfigurationRef&, const std::vector<Eigen::Isometry3d>& poses, int,
                                   const Eigen::Vector3d& p_W) const override {
    return map_.PointJacobian(poses[0].translation(), p_W);
  }
  /// |Δt| + |Δθ|·radius: along linear translation and shortest-arc rotation about the body
  /// origin a point at distance r from the origin moves at most |Δt| + |Δθ|·r.
  double DoDisplacementBound(const ConfigurationRef& qa, const ConfigurationRef& qb) const override {
    const Eigen::Vector3d ta = map_.ToPose(qa).translation(), tb = map_.ToPose(qb).translation();
    return (tb - ta).norm() + map_.RotationAngle(qa, qb) * model_->body().radius();
  }
  deform::PathCost DoEvaluatePathCost(const std::vector<Eigen::VectorXd>& path, deform::PathCostVariant variant,
                                      bool charge_first_state) const override {
    std::vector<Eigen::Isometry3d> poses;
    poses.reserve(path.size());
    for (const Eigen::VectorXd& q : path) poses.push_back(map_.ToPose(q));
    return deform::EvaluatePathCost(*model_, poses, variant, charge_first_state);
  }

  std::shared_ptr<const deform::DeformationCostModel> model_;
  RigidBodyPoseMap map_;
};

}  // namespace pliant::model
