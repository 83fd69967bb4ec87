// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The two path-cost variants of path_cost.h.

#include <pliant/deform/path_cost.h>

#include <cmath>
#include <cstdint>

#include <pliant/core/error.h>

namespace pliant::deform {

PathCost EvaluatePathCost(const std::vector<std::vector<PlacedBody>>& states, PathCostVariant variant,
                          bool charge_first_state) {
  const grid::VoxelGrid<DeformationVoxel>* environment = nullptr;
  for (const auto& state : states)
    for (const PlacedBody& b : state) {
      PLIANT_THROW_UNLESS(b.model != nullptr, "EvaluatePathCost: null body model");
      if (environment == nullptr) environment = &b.model->environment();
      PLIANT_THROW_UNLESS(&b.model->environment() == environment,
                          "EvaluatePathCost: every body model must share one environment grid");
    }
  PathCost result;
  if (variant == PathCostVariant::kPerState) {
    for (std::size_t k = 0; k < states.size(); ++k)
      for (const PlacedBody& b : states[k]) {
        const StateCost s = b.model->EvaluateState(b.X_WB);
        if (!s.feasible) return PathCost{false, 0.0};
        if (charge_first_state || k > 0) result.cost += s.cost;
      }
    if (!std::isfinite(result.cost)) return PathCost{false, 0.0};  // a sum too large is infeasible
    return result;
  }
  internal::RemovedCells removed(environment == nullptr ? 0 : environment->geometry().num_cells());
  std::vector<std::int64_t> touched;
  for (std::size_t k = 0; k < states.size(); ++k) {
    double state_cost = 0.0;
    touched.clear();
    for (const PlacedBody& b : states[k])
      if (!internal::SweptStateKernel(*b.model, b.X_WB, removed, &state_cost, &touched)) return PathCost{false, 0.0};
    if (charge_first_state || k > 0) result.cost += state_cost;
    for (const std::int64_t cell : touched) removed.insert(cell);
  }
  if (!std::isfinite(result.cost)) return PathCost{false, 0.0};  // a sum too large is infeasible
  return result;
}

PathCost EvaluatePathCost(const DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& poses,
                          PathCostVariant variant, bool charge_first_state) {
  std::vector<std::vector<PlacedBody>> states;
  states.reserve(poses.size());
  for (const Eigen::Isometry3d& X : poses) states.push_back({PlacedBody{&model, X}});
  return EvaluatePathCost(states, variant, charge_first_state);
}

}  // namespace pliant::deform
