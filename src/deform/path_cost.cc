// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The two path-cost variants of path_cost.h.

#include <pliant/deform/path_cost.h>

#include <cstdint>
#include <optional>
#include <unordered_set>

#include <pliant/core/error.h>

namespace pliant::deform {

PathCost EvaluatePathCost(const std::vector<std::vector<PlacedBody>>& states, PathCostVariant variant,
                          bool charge_first_state) {
  for (const auto& state : states)
    for (const PlacedBody& b : state) PLIANT_THROW_UNLESS(b.model != nullptr, "EvaluatePathCost: null body model");
  PathCost result;
  if (variant == PathCostVariant::kPerState) {
    for (std::size_t k = 0; k < states.size(); ++k)
      for (const PlacedBody& b : states[k]) {
        const StateCost s = b.model->EvaluateState(b.X_WB);
        if (!s.feasible) return PathCost{false, 0.0};
        if (charge_first_state || k > 0) result.cost += s.cost;
      }
    return result;
  }
  std::unordered_set<std::int64_t> removed;
  std::vector<std::int64_t> touched;
  for (std::size_t k = 0; k < states.size(); ++k) {
    double state_cost = 0.0;
    touched.clear();
    for (const PlacedBody& b : states[k]) {
      if (!b.X_WB.matrix().allFinite()) return PathCost{false, 0.0};
      const DeformationCostModel& model = *b.model;
      const auto& env = model.environment();
      const PointBody& body = model.body();
      const DeformationVoxel outside = model.out_of_bounds_voxel();
      const bool outside_infeasible = model.params().out_of_bounds == OutOfBoundsPolicy::kInfeasible;
      bool feasible = true;
      model.VisitPointCells(b.X_WB, [&](int i, bool in, std::int64_t linear) {
        if (!in && outside_infeasible) {
          feasible = false;
          return;
        }
        const bool gone = in && removed.count(linear) > 0;
        // A removed cell costs nothing more, but a rigid one still blocks rigid points (D 0, S 0).
        const DeformationVoxel removed_voxel =
            gone && env[linear].is_rigid() ? DeformationVoxel::Rigid(0.0f) : DeformationVoxel::Empty();
        const DeformationVoxel e = !in ? outside : (gone ? removed_voxel : env[linear]);
        const std::optional<double> c = PairCost(e, body.material(i));
        if (!c) {
          feasible = false;
          return;
        }
        state_cost += *c;
        // Only body material deforms a cell; empty lattice points pass without removing it.
        if (in && !gone && e.is_material() && body.material(i).is_material()) touched.push_back(linear);
      });
      if (!feasible) return PathCost{false, 0.0};
    }
    if (charge_first_state || k > 0) result.cost += state_cost;
    removed.insert(touched.begin(), touched.end());
  }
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
