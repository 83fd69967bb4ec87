// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The two path-cost variants of path_cost.h.

#include <pliant/deform/path_cost.h>

#include <cstdint>
#include <optional>
#include <unordered_set>

namespace pliant::deform {

PathCost EvaluatePathCost(const DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& poses,
                          PathCostVariant variant, bool charge_first_state) {
  PathCost result;
  if (variant == PathCostVariant::kPerState) {
    for (std::size_t k = charge_first_state ? 0 : 1; k < poses.size(); ++k) {
      const StateCost s = model.EvaluateState(poses[k]);
      if (!s.feasible) return PathCost{false, 0.0};
      result.cost += s.cost;
    }
    if (!charge_first_state && !poses.empty() && !model.IsFeasible(poses.front())) return PathCost{false, 0.0};
    return result;
  }
  const auto& env = model.environment();
  const PointBody& body = model.body();
  const DeformationVoxel outside = model.out_of_bounds_voxel();
  const bool outside_infeasible = model.params().out_of_bounds == OutOfBoundsPolicy::kInfeasible;
  std::unordered_set<std::int64_t> removed;
  std::vector<std::int64_t> touched;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!poses[k].matrix().allFinite()) return PathCost{false, 0.0};
    const bool charge = charge_first_state || k > 0;
    bool feasible = true;
    double state_cost = 0.0;
    touched.clear();
    model.VisitPointCells(poses[k], [&](int i, bool in, std::int64_t linear) {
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
    if (charge) result.cost += state_cost;
    removed.insert(touched.begin(), touched.end());
  }
  return result;
}

}  // namespace pliant::deform
