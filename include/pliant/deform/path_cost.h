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

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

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
/// @throws std::invalid_argument for a null model or models on different grids.
PathCost EvaluatePathCost(const std::vector<std::vector<PlacedBody>>& states, PathCostVariant variant,
                          bool charge_first_state = true);

/// Cost of the path through `poses` of one body (EvaluatePathCost above with one body per state).
PathCost EvaluatePathCost(const DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& poses,
                          PathCostVariant variant, bool charge_first_state = true);

/// What the swept-once cost of a path charges each environment object: the cells of
/// EvaluatePathCost(…, kSweptOnce, charge_first_state) as charges of body points, by object.
///
/// A charge is one body point paying for one cell (the pairs whose cost the kSweptOnce sum
/// adds: two points of one state in one cell are two charges, a cell removed earlier on the path
/// is none). For a body whose material points are all rigid (D 0) each charge in a cell of
/// sensitivity S costs exactly S (Eq. 3.1: D_e/(D_e+0)·S + 0), so the swept-once cost is
/// Σ over charges of S, linear in the sensitivities: C = Σ_k S_k·n_k when object k's voxels
/// share one S_k (research notes §2.2). Not to be confused with learning::TrajectoryFeatures,
/// which counts each swept voxel once, whatever the number of points in it.
struct SweptObjectCounts {
  bool feasible = true;                   ///< As PathCost::feasible; the rest is empty/0 when false.
  double cost = 0.0;                      ///< The kSweptOnce cost (PathCost::cost).
  std::vector<std::uint32_t> object_ids;  ///< Objects charged at least once, ascending.
  std::vector<std::int64_t> counts;       ///< Charges per object of object_ids.
};

/// SweptObjectCounts of the path `states` (the same kernels, cells and rules as
/// EvaluatePathCost with kSweptOnce, whose cost it also returns).
/// @throws std::invalid_argument as EvaluatePathCost.
SweptObjectCounts CountSweptObjects(const std::vector<std::vector<PlacedBody>>& states, bool charge_first_state = true);

/// The same for the path through `poses` of one body.
SweptObjectCounts CountSweptObjects(const DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& poses,
                                    bool charge_first_state = true);

}  // namespace pliant::deform
