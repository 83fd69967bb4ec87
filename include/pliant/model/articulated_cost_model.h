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
///
/// It implements the cost-model seam (cost_model.h) with q the tree's coordinates: tangent =
/// q, Integrate = q + v, and DisplacementBound from per-coordinate lever arms (lever_arms()).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <pliant/core/error.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/model/articulated_point_body.h>
#include <pliant/model/cost_model.h>
#include <pliant/model/forward_kinematics.h>
#include <pliant/model/kinematic_tree.h>

namespace pliant::model {

/// Cost model of a KinematicTree with per-link point bodies over one environment. Immutable;
/// every const method is safe from many threads, each passing its own KinematicData.
class ArticulatedCostModel final : public CostModel {
 public:
  using CostModel::ComputeContacts;
  using CostModel::ComputeCostGradient;
  using CostModel::EvaluateState;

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
    return SumBodyCosts(data.X_WL, [&](int l, const Eigen::Isometry3d& X_WL) {
      const auto& fixed = static_links_[static_cast<std::size_t>(l)];
      if (fixed && fixed->X_WL.matrix() == X_WL.matrix()) return fixed->cost;
      return links_[static_cast<std::size_t>(l)]->EvaluateState(X_WL);
    });
  }

  /// Contacts of every link at the configuration of `data` (see DeformationCostModel::ComputeContacts).
  std::vector<LinkContact> ComputeContacts(const KinematicData& data) const {
    CheckData(data, "ComputeContacts");
    return ContactsAt(data.X_WL);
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

  /// Upper bound r_k (metres per unit of q_k) on how fast any body point moves when coordinate
  /// k moves, over all configurations: for a revolute joint j driven by q_k, |m_j|·max over
  /// points p below j of an upper bound on |p − o_j| (the chain of joint offsets |t(X_PJ)| and
  /// prismatic travels from j down to p's link, plus |p_L|); for a prismatic joint, |m_j|;
  /// summed over the joints coordinate k drives (m_j: mimic multiplier, 1 otherwise). Since a
  /// point's velocity is Σ_j q̇_j (ω_j × (p − o_j)) or q̇_j·axis_j, |Δp| <= Σ_k |Δq_k|·r_k along
  /// any joint-space segment: that sum is DisplacementBound (shortest arc for continuous joints).
  const std::vector<double>& lever_arms() const { return lever_arms_; }

 private:
  int DoNumPositions() const override { return tree_->num_positions(); }
  int DoNumVelocities() const override { return tree_->num_positions(); }
  int DoNumBodies() const override { return tree_->num_links(); }
  const deform::DeformationCostModel* DoBodyModel(int i) const override { return link_model(i); }
  void DoBodyPoses(const ConfigurationRef& q, std::vector<Eigen::Isometry3d>* poses) const override {
    KinematicData data(*tree_);
    ForwardKinematics(*tree_, q, &data);
    *poses = std::move(data.X_WL);
  }
  deform::StateCost DoEvaluateState(const ConfigurationRef& q) const override {
    KinematicData data(*tree_);
    ForwardKinematics(*tree_, q, &data);
    return EvaluateState(data);
  }
  Eigen::VectorXd DoComputeCostGradient(const ConfigurationRef& q) const override {
    KinematicData data(*tree_);
    ForwardKinematics(*tree_, q, &data);
    return ComputeCostGradient(data);
  }
  Eigen::VectorXd DoIntegrate(const ConfigurationRef& q, const ConfigurationRef& v) const override { return q + v; }
  Eigen::VectorXd DoDifference(const ConfigurationRef& qa, const ConfigurationRef& qb) const override {
    Eigen::VectorXd v = qb - qa;
    for (int k = 0; k < v.size(); ++k)
      if (continuous_[static_cast<std::size_t>(k)]) v[k] = std::remainder(v[k], 2.0 * M_PI);  // the shorter arc
    return v;
  }
  double DoDistance(const ConfigurationRef& qa, const ConfigurationRef& qb) const override {
    return DoDifference(qa, qb).norm();
  }
  Eigen::Matrix3Xd DoPointJacobian(const ConfigurationRef&, const std::vector<Eigen::Isometry3d>& poses, int body,
                                   const Eigen::Vector3d& p_W) const override {
    return internal::PointJacobianAt(*tree_, poses, body, p_W);
  }
  double DoDisplacementBound(const ConfigurationRef& qa, const ConfigurationRef& qb) const override {
    double bound = 0.0;
    for (int k = 0; k < qa.size(); ++k) {
      double d = std::abs(qb[k] - qa[k]);
      if (continuous_[static_cast<std::size_t>(k)]) d = std::min(d, 2.0 * M_PI - d);  // SO(2): the shorter arc
      bound += d * lever_arms_[static_cast<std::size_t>(k)];
    }
    return bound;
  }

  // Lever arms (see lever_arms()).
  void ComputeLeverArms() {
    const KinematicTree& tree = *tree_;
    auto radius = [&](int l) {
      const deform::DeformationCostModel* m = link_model(l);
      return m ? m->body().radius() : 0.0;
    };
    // reach[l]: upper bound on |o_l − o_a| for every ancestor joint frame o_a (accumulated from
    // the root; differences give the bound below a joint), configuration independent.
    std::vector<double> reach(static_cast<std::size_t>(tree.num_links()), 0.0);
    for (const Joint& j : tree.joints()) {  // topological: parent before child
      double travel = 0.0;
      if (j.type == JointType::kPrismatic)
        travel = std::abs(j.mimic_multiplier) * std::max(std::abs(j.limits.lower), std::abs(j.limits.upper)) +
                 std::abs(j.mimic_offset);
      reach[static_cast<std::size_t>(j.child_link)] =
          reach[static_cast<std::size_t>(j.parent_link)] + j.X_PJ.translation().norm() + travel;
    }
    lever_arms_.assign(static_cast<std::size_t>(tree.num_positions()), 0.0);
    continuous_.assign(static_cast<std::size_t>(tree.num_positions()), false);
    for (const Joint& j : tree.joints()) {
      if (j.q_index < 0) continue;
      if (j.mimic_source < 0) continuous_[static_cast<std::size_t>(j.q_index)] = j.type == JointType::kContinuous;
      double r = 1.0;  // prismatic: every point below moves by |Δθ|
      if (j.type != JointType::kPrismatic) {
        // Max over links below j of (reach below j's child frame) + link radius.
        r = 0.0;
        std::vector<int> stack{j.child_link};
        const double base = reach[static_cast<std::size_t>(j.child_link)];
        while (!stack.empty()) {
          const int l = stack.back();
          stack.pop_back();
          r = std::max(r, reach[static_cast<std::size_t>(l)] - base + radius(l));
          for (int c : tree.link(l).child_joints) stack.push_back(tree.joint(c).child_link);
        }
      }
      lever_arms_[static_cast<std::size_t>(j.q_index)] += std::abs(j.mimic_multiplier) * r;
    }
  }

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
    ComputeLeverArms();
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
  std::vector<double> lever_arms_;
  std::vector<bool> continuous_;  // coordinate k is a continuous joint (wraps at ±π)
};

}  // namespace pliant::model
