// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The body-generic defaults of the cost-model seam (cost_model.h).
#include <pliant/model/cost_model.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace pliant::model {

const deform::DeformationCostModel& CostModel::environment_model() const {
  for (int i = 0; i < num_bodies(); ++i)
    if (const deform::DeformationCostModel* m = DoBodyModel(i)) return *m;
  throw std::logic_error("CostModel: no body has points");  // constructors rule this out
}

std::vector<LinkContact> CostModel::ComputeContacts(const ConfigurationRef& q) const {
  CheckConfiguration(q, "ComputeContacts");
  std::vector<Eigen::Isometry3d> poses;
  DoBodyPoses(q, &poses);
  return ContactsAt(poses);
}

std::vector<LinkContact> CostModel::ContactsAt(const std::vector<Eigen::Isometry3d>& poses) const {
  std::vector<LinkContact> contacts;
  for (int i = 0, n = static_cast<int>(poses.size()); i < n; ++i)
    if (const deform::DeformationCostModel* m = DoBodyModel(i))
      for (deform::PointContact& c : m->ComputeContacts(poses[static_cast<std::size_t>(i)]))
        contacts.push_back(LinkContact{i, std::move(c)});
  return contacts;
}

deform::StateCost CostModel::DoEvaluateState(const ConfigurationRef& q) const {
  std::vector<Eigen::Isometry3d> poses;
  DoBodyPoses(q, &poses);
  return SumBodyCosts(poses, [&](int i, const Eigen::Isometry3d& X) { return DoBodyModel(i)->EvaluateState(X); });
}

double CostModel::DoClearance(const ConfigurationRef& q) const {
  std::vector<Eigen::Isometry3d> poses;
  DoBodyPoses(q, &poses);
  double clearance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < num_bodies(); ++i)
    if (const deform::DeformationCostModel* m = DoBodyModel(i))
      clearance = std::min(clearance, m->Clearance(poses[static_cast<std::size_t>(i)]));
  return clearance;
}

deform::PathCost CostModel::DoEvaluatePathCost(const std::vector<Eigen::VectorXd>& path,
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
