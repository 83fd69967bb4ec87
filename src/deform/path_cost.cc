// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The two path-cost variants of path_cost.h.

#include <pliant/deform/path_cost.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include <pliant/core/error.h>

namespace pliant::deform {
namespace {

// The one environment every body model of `states` shares (null for a path without bodies).
const grid::VoxelGrid<DeformationVoxel>* SharedEnvironment(const std::vector<std::vector<PlacedBody>>& states,
                                                           const char* who) {
  const grid::VoxelGrid<DeformationVoxel>* environment = nullptr;
  for (const auto& state : states)
    for (const PlacedBody& b : state) {
      PLIANT_THROW_UNLESS(b.model != nullptr, who << ": null body model");
      if (environment == nullptr) environment = &b.model->environment();
      PLIANT_THROW_UNLESS(&b.model->environment() == environment,
                          who << ": every body model must share one environment grid");
    }
  return environment;
}

// The swept-once sum over `states`: calls charged(touched) with the cells each charged state
// deforms (one entry per charging point). Returns the path cost.
template <typename Charged>
PathCost SweepPath(const std::vector<std::vector<PlacedBody>>& states,
                   const grid::VoxelGrid<DeformationVoxel>* environment, bool charge_first_state, Charged&& charged) {
  PathCost result;
  internal::RemovedCells removed(environment == nullptr ? 0 : environment->geometry().num_cells());
  std::vector<std::int64_t> touched;
  for (std::size_t k = 0; k < states.size(); ++k) {
    double state_cost = 0.0;
    touched.clear();
    for (const PlacedBody& b : states[k])
      if (!internal::SweptStateKernel(*b.model, b.X_WB, removed, &state_cost, &touched)) return PathCost{false, 0.0};
    if (charge_first_state || k > 0) {
      result.cost += state_cost;
      charged(touched);
    }
    for (const std::int64_t cell : touched) removed.insert(cell);
  }
  if (!std::isfinite(result.cost)) return PathCost{false, 0.0};  // a sum too large is infeasible
  return result;
}

std::vector<std::vector<PlacedBody>> OneBodyStates(const DeformationCostModel& model,
                                                   const std::vector<Eigen::Isometry3d>& poses) {
  std::vector<std::vector<PlacedBody>> states;
  states.reserve(poses.size());
  for (const Eigen::Isometry3d& X : poses) states.push_back({PlacedBody{&model, X}});
  return states;
}

}  // namespace

PathCost EvaluatePathCost(const std::vector<std::vector<PlacedBody>>& states, PathCostVariant variant,
                          bool charge_first_state) {
  const grid::VoxelGrid<DeformationVoxel>* environment = SharedEnvironment(states, "EvaluatePathCost");
  if (variant == PathCostVariant::kPerState) {
    PathCost result;
    for (std::size_t k = 0; k < states.size(); ++k)
      for (const PlacedBody& b : states[k]) {
        const StateCost s = b.model->EvaluateState(b.X_WB);
        if (!s.feasible) return PathCost{false, 0.0};
        if (charge_first_state || k > 0) result.cost += s.cost;
      }
    if (!std::isfinite(result.cost)) return PathCost{false, 0.0};  // a sum too large is infeasible
    return result;
  }
  return SweepPath(states, environment, charge_first_state, [](const std::vector<std::int64_t>&) {});
}

PathCost EvaluatePathCost(const DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& poses,
                          PathCostVariant variant, bool charge_first_state) {
  return EvaluatePathCost(OneBodyStates(model, poses), variant, charge_first_state);
}

SweptObjectCounts CountSweptObjects(const std::vector<std::vector<PlacedBody>>& states, bool charge_first_state) {
  const grid::VoxelGrid<DeformationVoxel>* environment = SharedEnvironment(states, "CountSweptObjects");
  std::vector<std::uint32_t> ids;  // one per charge, sorted and run-length counted at the end
  const PathCost cost = SweepPath(states, environment, charge_first_state, [&](const std::vector<std::int64_t>& cells) {
    for (const std::int64_t c : cells) ids.push_back((*environment)[c].object_id);
  });
  SweptObjectCounts result;
  if (!cost.feasible) {
    result.feasible = false;
    return result;
  }
  result.cost = cost.cost;
  std::sort(ids.begin(), ids.end());
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j < ids.size() && ids[j] == ids[i]) ++j;
    result.object_ids.push_back(ids[i]);
    result.counts.push_back(static_cast<std::int64_t>(j - i));
    i = j;
  }
  return result;
}

SweptObjectCounts CountSweptObjects(const DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& poses,
                                    bool charge_first_state) {
  return CountSweptObjects(OneBodyStates(model, poses), charge_first_state);
}

}  // namespace pliant::deform
