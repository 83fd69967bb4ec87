// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The two path-cost variants of Phillips-Grafflin 2017: the ICRA 2014 A*'s and the ISRR 2015
/// OMPL planner's.
///
/// - kPerState (ICRA 2014 A*): the sum of the state costs of every state on the path; a voxel is
///   charged again at every state the body overlaps it.
/// - kSweptOnce (ISRR 2015 OMPL planner): each environment cell is charged at most once along
///   the path: after a state is charged, the cells it touched count as removed (empty) for the
///   rest of the path (a removed rigid cell still makes rigid–rigid contact infeasible, and
///   body points that are not material remove nothing). Within one state every point pays, so
///   two points sharing a cell both pay.
///   For a motion whose start state was already paid by its parent, pass
///   charge_first_state = false: the first state's cells are removed without being charged.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/error.h>
#include <pliant/deform/deformation_cost_model.h>

namespace pliant::deform {

/// Path-cost variant; see the file comment.
enum class PathCostVariant {
  kPerState,   ///< Σ of state costs.
  kSweptOnce,  ///< Each environment cell charged once.
};

/// Cost of a sequence of poses.
struct PathCost {
  bool feasible = true;  ///< False if any state is infeasible.
  double cost = 0.0;     ///< Total cost (0 when infeasible).
};

/// One body placed in one state of a multi-body path (an arm's link at its pose).
struct PlacedBody {
  const DeformationCostModel* model = nullptr;  ///< Body and environment; not null.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  ///< Pose of the body.
};

/// Cost of a path whose states each place several bodies in one environment (every model
/// shares the first one's grid): kPerState sums the bodies' state costs; kSweptOnce charges
/// each environment cell once over the path, whichever body touched it (within one state every
/// point of every body pays). States are not a continuous motion: sample it densely first.
/// @throws std::invalid_argument for a null model.
inline PathCost EvaluatePathCost(const std::vector<std::vector<PlacedBody>>& states, PathCostVariant variant,
                                 bool charge_first_state = true) {
  for (const auto& state : states)
    for (const PlacedBody& b : state) PLIANT_THROW_UNLESS(b.model != nullptr, "EvaluatePathCost: null body model");
  PathCost result;
  if (variant == PathCostVariant::kPerState) {
    for (std::size_t k = 0; k < states.size(); ++k)
      for (const PlacedBody& b : states[k]) {
        const bool charge = charge_first_state || k > 0;
        const StateCost s = b.model->EvaluateState(b.X_WB);
        if (!s.feasible) return PathCost{false, 0.0};
        if (charge) result.cost += s.cost;
      }
    return result;
  }
  std::unordered_set<std::int64_t> removed;
  std::vector<std::int64_t> touched;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const bool charge = charge_first_state || k > 0;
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
    if (charge) result.cost += state_cost;
    removed.insert(touched.begin(), touched.end());
  }
  return result;
}

/// Cost of the path through `poses` of one body (EvaluatePathCost above with one body per state).
inline PathCost EvaluatePathCost(const DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& poses,
                                 PathCostVariant variant, bool charge_first_state = true) {
  std::vector<std::vector<PlacedBody>> states;
  states.reserve(poses.size());
  for (const Eigen::Isometry3d& X : poses) states.push_back({PlacedBody{&model, X}});
  return EvaluatePathCost(states, variant, charge_first_state);
}

}  // namespace pliant::deform
