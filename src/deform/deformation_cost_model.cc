// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// DeformationCostModel's non-template members (construction, contacts, gradient, clearance).
/// The state-cost loops are in state_cost_kernel.cc.

#include <pliant/deform/deformation_cost_model.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pliant::deform {
namespace {

grid::SignedDistanceField ValidateAndBuildSdf(const grid::VoxelGrid<DeformationVoxel>* environment,
                                              const PointBody* body, const DeformationCostModelParams& params) {
  PLIANT_THROW_UNLESS(environment != nullptr, "DeformationCostModel: environment grid is null");
  PLIANT_THROW_UNLESS(body != nullptr, "DeformationCostModel: body is null");
  PLIANT_THROW_UNLESS(std::isfinite(params.infeasible_point_weight) && params.infeasible_point_weight >= 0.0,
                      "DeformationCostModel: infeasible_point_weight must be finite and >= 0, got "
                          << params.infeasible_point_weight);
  const grid::GridGeometry& g = environment->geometry();
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const DeformationVoxel& v = (*environment)[i];
    if (v == DeformationVoxel::Empty()) continue;
    const grid::GridIndex c = g.IndexOf(i);
    ValidateDeformationVoxel(v, "DeformationCostModel: environment cell (" + std::to_string(c.x()) + ", " +
                                    std::to_string(c.y()) + ", " + std::to_string(c.z()) + ")");
  }
  return grid::BuildSignedDistanceField(*environment, [](const DeformationVoxel& v) { return v.is_material(); },
                                        params.sdf);
}

}  // namespace

DeformationCostModel::DeformationCostModel(std::shared_ptr<const grid::VoxelGrid<DeformationVoxel>> environment,
                                           std::shared_ptr<const PointBody> body,
                                           const DeformationCostModelParams& params)
    : environment_(std::move(environment)),
      body_(std::move(body)),
      params_(params),
      sdf_(std::make_shared<const grid::SignedDistanceField>(
          ValidateAndBuildSdf(environment_.get(), body_.get(), params))),
      body_tree_(std::make_shared<const internal::BodySphereTree>(internal::BuildBodySphereTree(*body_))),
      clearance_(std::make_shared<const std::vector<std::uint8_t>>(internal::BuildClearanceField(*sdf_))) {}

DeformationCostModel DeformationCostModel::WithBody(std::shared_ptr<const PointBody> body) const {
  PLIANT_THROW_UNLESS(body != nullptr, "DeformationCostModel::WithBody: body is null");
  DeformationCostModel copy = *this;
  copy.body_ = std::move(body);
  copy.body_tree_ = std::make_shared<const internal::BodySphereTree>(internal::BuildBodySphereTree(*copy.body_));
  return copy;
}

StateCost DeformationCostModel::EvaluateState(const Eigen::Isometry3d& X_WB) const {
  return internal::EvaluateStateKernel(*this, X_WB, internal::StateKernelPath::kBest);
}

std::vector<PointContact> DeformationCostModel::ComputeContacts(const Eigen::Isometry3d& X_WB) const {
  std::vector<PointContact> contacts;
  if (!X_WB.matrix().allFinite()) return contacts;
  const grid::GridGeometry& g = environment_->geometry();
  VisitPointCells(X_WB, [&](int i, bool in, std::int64_t linear) {
    if (!in && params_.out_of_bounds == OutOfBoundsPolicy::kFree) return;
    const DeformationVoxel e = in ? (*environment_)[linear] : out_of_bounds_voxel();
    const std::optional<double> cost = PairCost(e, body_->material(i));
    if (in && cost && *cost == 0.0) return;
    PointContact contact;
    contact.point_index = i;
    contact.p_W = X_WB * body_->point(i);
    contact.out_of_bounds = !in;
    if (in) {
      contact.voxel = g.IndexOf(linear);
      contact.object_id = e.object_id;
    }
    contact.cost = cost;
    if (!in && params_.out_of_bounds == OutOfBoundsPolicy::kInfeasible) contact.cost = std::nullopt;
    double value;
    sdf_->ValueAndGradient(contact.p_W, &value, &contact.sdf_gradient_W);
    contact.penetration = std::max(0.0, -value);
    contacts.push_back(contact);
  });
  return contacts;
}

double DeformationCostModel::PenetrationEnergy(const Eigen::Isometry3d& X_WB,
                                               const Eigen::Isometry3d& X_weights) const {
  double energy = 0.0;
  for (const PointContact& c : ComputeContacts(X_weights)) {
    const double w = c.cost ? *c.cost : params_.infeasible_point_weight;
    energy -= w * sdf_->Value(X_WB * body_->point(c.point_index));
  }
  return energy;
}

SpatialGradient DeformationCostModel::ComputeCostGradient(const Eigen::Isometry3d& X_WB) const {
  SpatialGradient gradient = SpatialGradient::Zero();
  for (const PointContact& c : ComputeContacts(X_WB)) {
    const double w = c.cost ? *c.cost : params_.infeasible_point_weight;
    const Eigen::Vector3d g_i = -w * c.sdf_gradient_W;           // ∂E/∂x_i
    const Eigen::Vector3d r_i = c.p_W - X_WB.translation();      // R_WB · p_B
    gradient.head<3>() += g_i;
    gradient.tail<3>() += r_i.cross(g_i);
  }
  return gradient;
}

double DeformationCostModel::Clearance(const Eigen::Isometry3d& X_WB) const {
  double clearance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < body_->size(); ++i) {
    if (!body_->material(i).is_material()) continue;
    clearance = std::min(clearance, sdf_->Value(X_WB * body_->point(i)));
  }
  return clearance;
}

}  // namespace pliant::deform
