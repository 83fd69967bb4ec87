// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Inline definitions of cost_model.h (the body-generic defaults of the seam).
#pragma once

#include <algorithm>
#include <utility>

#include <pliant/model/cost_model.h>

namespace pliant::model {

inline const deform::DeformationCostModel& CostModel::environment_model() const {
  for (int i = 0; i < num_bodies(); ++i)
    if (const deform::DeformationCostModel* m = DoBodyModel(i)) return *m;
  PLIANT_THROW_UNLESS(false, "CostModel: no body has points");  // constructors rule this out
  throw;  // unreachable
}

inline std::vector<LinkContact> CostModel::ComputeContacts(const ConfigurationRef& q) const {
  CheckConfiguration(q, "ComputeContacts");
  std::vector<Eigen::Isometry3d> poses;
  DoBodyPoses(q, &poses);
  return ContactsAt(poses);
}

inline std::vector<LinkContact> CostModel::ContactsAt(const std::vector<Eigen::Isometry3d>& poses) const {
  std::vector<LinkContact> contacts;
  for (int i = 0, n = static_cast<int>(poses.size()); i < n; ++i)
    if (const deform::DeformationCostModel* m = DoBodyModel(i))
      for (deform::PointContact& c : m->ComputeContacts(poses[static_cast<std::size_t>(i)]))
        contacts.push_back(LinkContact{i, std::move(c)});
  return contacts;
}

inline deform::StateCost CostModel::DoEvaluateState(const ConfigurationRef& q) const {
  std::vector<Eigen::Isometry3d> poses;
  DoBodyPoses(q, &poses);
  return SumBodyCosts(poses, [&](int i, const Eigen::Isometry3d& X) { return DoBodyModel(i)->EvaluateState(X); });
}

inline double CostModel::DoClearance(const ConfigurationRef& q) const {
  std::vector<Eigen::Isometry3d> poses;
  DoBodyPoses(q, &poses);
  double clearance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < num_bodies(); ++i)
    if (const deform::DeformationCostModel* m = DoBodyModel(i))
      clearance = std::min(clearance, m->Clearance(poses[static_cast<std::size_t>(i)]));
  return clearance;
}

inline deform::PathCost CostModel::DoEvaluatePathCost(const std::vector<Eigen::VectorXd>& path,
                                                      deform::PathCostVariant variant, bool charge_first_state) const {
  if (variant == deform::PathCostVariant::kPerState) {  // whole states: DoEvaluateState may cache
    deform::PathCost result;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const deform::StateCost c = DoEvaluateState(path[k]);
      if (!c.feasible) return deform::PathCost{false, 0.0};
      if (charge_first_state || k > 0) result.cost += c.cost;
    }
    return result;
  }
  std::vector<std::vector<deform::PlacedBody>> states(path.size());
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!path[k].allFinite()) return deform::PathCost{false, 0.0};
    DoBodyPoses(path[k], &poses);
    for (int i = 0; i < num_bodies(); ++i)
      if (const deform::DeformationCostModel* m = DoBodyModel(i))
        states[k].push_back(deform::PlacedBody{m, poses[static_cast<std::size_t>(i)]});
  }
  return deform::EvaluatePathCost(states, variant, charge_first_state);
}

}  // namespace pliant::model
