// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Per-time-step features of a rigid body's trajectory through a deformable environment: the
/// path-length increment and, per environment object, the voxels newly swept (Phillips-Grafflin
/// 2017, §4.2 "features"; research notes §2.2), and the uniform resampling PIIRL needs (§4.3).
///
/// **Cost identity.** With a rigid body (every point D 0) and deformable objects (D_e > 0),
/// Eq. 3.1 as pliant implements it (deform/pair_cost.h) charges a body point in a voxel of
/// object k exactly S_k: D_e/(D_e+0)·S_k + 0 = S_k (the division is exact). So the swept-once
/// deformation cost of a path (deform/path_cost.h, PathCostVariant::kSweptOnce) is
///   C(path) = Σ_k S_k · n_k(path),
/// n_k = totals[1 + k] below — **linear in the unknown sensitivities**, which is what makes
/// learning them from demonstrations a convex problem. Exactly so when the path given to
/// EvaluatePathCost is DensifyForSweep(poses, …) and no two body points share a cell in one
/// state: the library charges every point of one state (two points in one cell both pay),
/// whereas n_k counts a voxel once. A body whose points are at least √3 cells apart (or an
/// axis-aligned lattice at the grid's resolution moved without rotation) never shares a cell.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/deform/deformation_voxel.h>
#include <pliant/deform/point_body.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::learning {

/// Distance between poses used for path length and resampling:
/// d(X_a, X_b) = ‖t_b − t_a‖ + rotation_weight · θ, θ ∈ [0, π] the angle of R_aᵀR_b.
/// Additive along the interpolation of InterpolatePose (both terms grow linearly in s).
struct PoseMetric {
  /// Metres per radian (>= 0). 0 measures translation only; a body's radius makes θ count
  /// as far as its farthest point moves.
  double rotation_weight = 1.0;
};

/// d(X_a, X_b) of PoseMetric.
double PoseDistance(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b, const PoseMetric& metric = {});

/// Pose at fraction s ∈ [0, 1] from X_a to X_b: translation linear, rotation slerp (shortest way).
Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b, double s);

/// Resamples a path at uniform arc length `spacing` (metric above): poses at s = 0, spacing,
/// 2·spacing, … along the piecewise interpolated path, plus the last pose (so the last step may
/// be shorter; a step shorter than 1e-9·spacing is dropped in favour of the end). A path of zero
/// length gives its first and last pose.
/// @throws std::invalid_argument for fewer than 2 poses, non-finite poses, spacing not finite
///         and > 0, or a negative rotation weight.
std::vector<Eigen::Isometry3d> ResampleUniform(const std::vector<Eigen::Isometry3d>& poses, double spacing,
                                               const PoseMetric& metric = {});

/// The poses whose cells are visited for the swept volume: poses[0], then for each step the
/// interpolated sub-poses up to and including poses[t], as many as make every point at most
/// `max_point_step` from where it was (n = ⌈(‖Δt‖ + radius·θ)/max_point_step⌉ sub-steps).
/// @throws std::invalid_argument for an empty path, non-finite poses or a step not > 0.
std::vector<Eigen::Isometry3d> DensifyForSweep(const std::vector<Eigen::Isometry3d>& poses, double body_radius,
                                               double max_point_step);

/// Options of ComputeTrajectoryFeatures.
struct TrajectoryFeatureParams {
  /// How far any body point may move between evaluated sub-poses, metres; 0 = the environment's
  /// resolution (no point skips a cell along a face direction).
  double max_point_step = 0.0;
  /// Metric of the path-length column.
  PoseMetric metric;
};

/// Per-time-step features of one trajectory.
///
/// Row t of `increments` belongs to state t: row 0 holds what the start pose already sweeps
/// (length 0), row t >= 1 the step from state t−1 to t. Column 0 is the path-length increment,
/// column 1 + k the number of voxels of object `object_ids[k]` first swept in that step
/// (swept-once: a voxel counts the first time any material body point is in it along the whole
/// trajectory; body points outside the grid or not material count nothing). The counts are
/// geometric: a rigid voxel swept by a rigid point (infeasible) is counted too.
struct TrajectoryFeatures {
  std::vector<std::uint32_t> object_ids;  ///< Columns 1..K: the environment's material objects, ascending.
  Eigen::MatrixXd increments;             ///< poses × (1 + K).
  Eigen::VectorXd totals;                 ///< Column sums: path length, n_1 … n_K.
  std::int64_t num_evaluated_poses = 0;   ///< Sub-poses visited (DensifyForSweep's size).
};

/// The object ids of the environment's material cells (DeformationVoxel::is_material), ascending.
std::vector<std::uint32_t> MaterialObjectIds(const grid::VoxelGrid<deform::DeformationVoxel>& environment);

/// Features of the trajectory `poses` (X_WB) of `body` through `environment` (see
/// TrajectoryFeatures), with the cell arithmetic of the cost kernels. Resample the path first
/// (ResampleUniform) when the rows are to be time steps of equal length.
/// @throws std::invalid_argument for fewer than 2 poses, non-finite poses or a negative step.
TrajectoryFeatures ComputeTrajectoryFeatures(const grid::VoxelGrid<deform::DeformationVoxel>& environment,
                                             const deform::PointBody& body, const std::vector<Eigen::Isometry3d>& poses,
                                             const TrajectoryFeatureParams& params = {});

/// The same for the model's environment and body.
inline TrajectoryFeatures ComputeTrajectoryFeatures(const deform::DeformationCostModel& model,
                                                    const std::vector<Eigen::Isometry3d>& poses,
                                                    const TrajectoryFeatureParams& params = {}) {
  return ComputeTrajectoryFeatures(model.environment(), model.body(), poses, params);
}

}  // namespace pliant::learning
