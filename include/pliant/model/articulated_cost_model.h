// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The deformation cost of an articulated robot in R^n and its configuration-space gradient
/// (Phillips-Grafflin 2017: state cost = Σ over all link points of the pair cost of Eq. 3.1,
/// §3.2.2; gradient = Eq. 3.2, Σ_i J_i(q)^T g_i over the contact points, §3.2.4).
///
/// Design: one deform::DeformationCostModel per link that has a body, all made with
/// DeformationCostModel::WithBody from one model, so they share the environment grid and its
/// signed distance field (built once). Each link is evaluated at its pose X_WL(q) exactly as a
/// rigid body would be; the arm's cost is the sum. Links do not interact (no self-contact).
/// Links whose pose does not depend on q (the root and links welded to it by fixed joints, e.g.
/// an arm's base) are evaluated once at construction, at their pose for the identity base
/// X_WR; EvaluateState reuses that result whenever the link's pose in the data is bit-for-bit
/// that pose, so the cached value is exactly what evaluating would give.
#pragma once

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <pliant/core/error.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/model/articulated_point_body.h>
#include <pliant/model/forward_kinematics.h>
#include <pliant/model/kinematic_tree.h>

namespace pliant::model {

/// A contact (deform::PointContact) of one link's body.
struct LinkContact {
  int link = 0;                  ///< Index into tree.links().
  deform::PointContact contact;  ///< Point index into that link's body, p_W, cost, SDF gradient.
};

/// Cost model of a KinematicTree with per-link point bodies over one environment. Immutable;
/// every const method is safe from many threads, each passing its own KinematicData.
class ArticulatedCostModel final {
 public:
  /// Builds the environment's SDF once. @throws std::invalid_argument for null inputs, sizes
  /// that do not match the tree, or what DeformationCostModel rejects.
  ArticulatedCostModel(std::shared_ptr<const KinematicTree> tree, const ArticulatedPointBody& body,
                       std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>> environment,
                       const deform::DeformationCostModelParams& params = {})
      : tree_(std::move(tree)) {
    PLIANT_THROW_UNLESS(tree_ != nullptr, "ArticulatedCostModel: tree is null");
    PLIANT_THROW_UNLESS(body.num_links() == tree_->num_links(), "ArticulatedCostModel: body has "
                                                                    << body.num_links() << " links, tree '"
                                                                    << tree_->name() << "' has " << tree_->num_links());
    for (int l = 0; l < body.num_links(); ++l)
      if (body.link_body(l)) {
        Init(deform::DeformationCostModel(std::move(environment), body.link_body(l), params), body);
        return;
      }
  }

  /// Shares `environment_model`'s grid, SDF and parameters (its own body is not used).
  /// @throws std::invalid_argument for a null tree or sizes that do not match it.
  ArticulatedCostModel(std::shared_ptr<const KinematicTree> tree, const ArticulatedPointBody& body,
                       const deform::DeformationCostModel& environment_model)
      : tree_(std::move(tree)) {
    PLIANT_THROW_UNLESS(tree_ != nullptr, "ArticulatedCostModel: tree is null");
    PLIANT_THROW_UNLESS(body.num_links() == tree_->num_links(), "ArticulatedCostModel: body has "
                                                                    << body.num_links() << " links, tree '"
                                                                    << tree_->name() << "' has " << tree_->num_links());
    Init(environment_model, body);
  }

  /// State cost at the configuration of `data` (call ForwardKinematics first): Σ over links of
  /// DeformationCostModel::EvaluateState(X_WL). Stops at the first infeasible link, so counts
  /// are lower bounds for an infeasible state (as for a rigid body).
  deform::StateCost EvaluateState(const KinematicData& data) const {
    CheckData(data, "EvaluateState");
    deform::StateCost total;
    for (std::size_t l = 0; l < links_.size(); ++l) {
      if (!links_[l]) continue;
      const StaticLink* fixed = static_links_[l] ? &*static_links_[l] : nullptr;
      const deform::StateCost c = fixed && fixed->X_WL.matrix() == data.X_WL[l].matrix()
                                      ? fixed->cost
                                      : links_[l]->EvaluateState(data.X_WL[l]);
      total.num_infeasible_points += c.num_infeasible_points;
      total.num_out_of_bounds_points += c.num_out_of_bounds_points;
      if (!c.feasible) {
        total.feasible = false;
        total.cost = 0.0;
        return total;
      }
      total.cost += c.cost;
    }
    return total;
  }

  /// Contacts of every link at the configuration of `data` (see DeformationCostModel::ComputeContacts).
  std::vector<LinkContact> ComputeContacts(const KinematicData& data) const {
    CheckData(data, "ComputeContacts");
    std::vector<LinkContact> contacts;
    for (std::size_t l = 0; l < links_.size(); ++l) {
      if (!links_[l]) continue;
      for (deform::PointContact& c : links_[l]->ComputeContacts(data.X_WL[l]))
        contacts.push_back(LinkContact{static_cast<int>(l), std::move(c)});
    }
    return contacts;
  }

  /// The surrogate whose gradient is Eq. 3.2: Σ over links of
  /// DeformationCostModel::PenetrationEnergy(X_WL(at), X_WL(weights)) — contacts and weights
  /// frozen at the configuration of `weights`, SDF read at that of `at`.
  double PenetrationEnergy(const KinematicData& at, const KinematicData& weights) const {
    CheckData(at, "PenetrationEnergy");
    CheckData(weights, "PenetrationEnergy");
    double energy = 0.0;
    for (std::size_t l = 0; l < links_.size(); ++l)
      if (links_[l]) energy += links_[l]->PenetrationEnergy(at.X_WL[l], weights.X_WL[l]);
    return energy;
  }

  /// ∂E/∂q at the configuration of `data` (Eq. 3.2): Σ_i J_i^T g_i with g_i = −w_i ∇SDF(x_i),
  /// w_i the pair cost or params.infeasible_point_weight. Descend along −gradient to push the
  /// arm out of material. Zero without contacts.
  Eigen::VectorXd ComputeCostGradient(const KinematicData& data) const {
    std::vector<LinkPointGradient> points;
    for (const LinkContact& c : ComputeContacts(data)) {
      const deform::DeformationCostModel& m = *links_[static_cast<std::size_t>(c.link)];
      const double w = c.contact.cost ? *c.contact.cost : m.params().infeasible_point_weight;
      points.push_back(LinkPointGradient{c.link, m.body().point(c.contact.point_index), -w * c.contact.sdf_gradient_W});
    }
    return ConfigurationGradient(*tree_, data, points);
  }

  /// The tree.
  const KinematicTree& tree() const { return *tree_; }
  /// Cost model of link i (its body at X_WL), or nullptr if the link has no body.
  const deform::DeformationCostModel* link_model(int i) const {
    const auto& m = links_[static_cast<std::size_t>(i)];
    return m ? &*m : nullptr;
  }

 private:
  void Init(const deform::DeformationCostModel& environment_model, const ArticulatedPointBody& body) {
    links_.resize(static_cast<std::size_t>(body.num_links()));
    for (int l = 0; l < body.num_links(); ++l)
      if (body.link_body(l)) links_[static_cast<std::size_t>(l)].emplace(environment_model.WithBody(body.link_body(l)));
    // Static links: every joint between the link and the root is fixed. Any q gives their pose.
    static_links_.resize(links_.size());
    KinematicData data(*tree_);
    ForwardKinematics(*tree_, data.q, &data);
    for (int l = 0; l < tree_->num_links(); ++l) {
      bool fixed = true;
      for (int j = tree_->link(l).parent_joint; j >= 0 && fixed; j = tree_->link(tree_->joint(j).parent_link).parent_joint)
        fixed = tree_->joint(j).type == JointType::kFixed;
      const auto& m = links_[static_cast<std::size_t>(l)];
      if (fixed && m) static_links_[static_cast<std::size_t>(l)] = StaticLink{data.X_WL[l], m->EvaluateState(data.X_WL[l])};
    }
  }
  void CheckData(const KinematicData& data, const char* who) const {
    PLIANT_THROW_UNLESS(static_cast<int>(data.X_WL.size()) == tree_->num_links(),
                        "ArticulatedCostModel::" << who << ": data has " << data.X_WL.size() << " links, tree '"
                                                 << tree_->name() << "' has " << tree_->num_links());
  }

  /// A link that never moves relative to the base, with its state cost at the identity base.
  struct StaticLink {
    Eigen::Isometry3d X_WL;
    deform::StateCost cost;
  };

  std::shared_ptr<const KinematicTree> tree_;
  std::vector<std::optional<deform::DeformationCostModel>> links_;
  std::vector<std::optional<StaticLink>> static_links_;
};

}  // namespace pliant::model
