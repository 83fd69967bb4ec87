// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of hybrid_cost_model.h.
#include <pliant/collision/hybrid_cost_model.h>

#include <algorithm>
#include <optional>
#include <utility>

#include <pliant/core/error.h>

namespace pliant::collision {

HybridCostModel::HybridCostModel(std::shared_ptr<const model::CostModel> soft,
                                 std::shared_ptr<const MeshCollisionChecker> rigid)
    : soft_(std::move(soft)), mesh_(std::move(rigid)) {
  PLIANT_THROW_UNLESS(soft_ != nullptr, "HybridCostModel: the soft cost model is null");
  PLIANT_THROW_UNLESS(soft_->num_bodies() == 1, "HybridCostModel: a mesh checker needs a one-body soft model, got "
                                                    << soft_->num_bodies() << " bodies");
}

HybridCostModel::HybridCostModel(std::shared_ptr<const model::CostModel> soft,
                                 std::shared_ptr<const ArticulatedCollisionChecker> rigid)
    : soft_(std::move(soft)), articulated_(std::move(rigid)) {
  PLIANT_THROW_UNLESS(soft_ != nullptr, "HybridCostModel: the soft cost model is null");
  PLIANT_THROW_UNLESS(!articulated_ || articulated_->num_links() == soft_->num_bodies(),
                      "HybridCostModel: the rigid checker has " << articulated_->num_links()
                                                                << " links, the soft model "
                                                                << soft_->num_bodies() << " bodies");
}

bool HybridCostModel::CollidesAt(const std::vector<Eigen::Isometry3d>& poses) const {
  if (mesh_) return mesh_->Collides(poses.front());
  if (articulated_) return articulated_->Collides(poses);
  return false;
}

bool HybridCostModel::Collides(const model::ConfigurationRef& q) const {
  if (!mesh_ && !articulated_) {
    CheckConfiguration(q, "Collides");
    return false;
  }
  return CollidesAt(soft_->BodyPoses(q));
}

std::string HybridCostModel::DescribeCollision(const model::ConfigurationRef& q) const {
  const std::vector<Eigen::Isometry3d> poses = soft_->BodyPoses(q);
  if (mesh_) return mesh_->Collides(poses.front()) ? "the robot mesh touches a rigid environment mesh" : "";
  if (articulated_)
    if (const std::optional<LinkCollision> c = articulated_->FindCollision(poses))
      return c->link_name + " touches " + c->other_name;
  return "";
}

deform::StateCost HybridCostModel::DoEvaluateState(const model::ConfigurationRef& q) const {
  if ((mesh_ || articulated_) && CollidesAt(soft_->BodyPoses(q))) {  // the cheap rejection first
    deform::StateCost infeasible;
    infeasible.feasible = false;
    infeasible.num_infeasible_points = 1;
    return infeasible;
  }
  return soft_->EvaluateState(q);
}

double HybridCostModel::DoClearance(const model::ConfigurationRef& q) const {
  const double soft = soft_->Clearance(q);
  // The exact distance to the rigid parts (0 in contact); an arm's checker has no distance query.
  return mesh_ ? std::min(soft, mesh_->Distance(soft_->BodyPoses(q).front())) : soft;
}

deform::PathCost HybridCostModel::DoEvaluatePathCost(const std::vector<Eigen::VectorXd>& path,
                                                     deform::PathCostVariant variant, bool charge_first_state) const {
  if (mesh_ || articulated_)
    for (const Eigen::VectorXd& q : path)
      if (CollidesAt(soft_->BodyPoses(q))) return deform::PathCost{false, 0.0};
  return soft_->EvaluatePathCost(path, variant, charge_first_state);
}

}  // namespace pliant::collision
