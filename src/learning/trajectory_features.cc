// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of trajectory_features.h.
#include <pliant/learning/trajectory_features.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <pliant/core/error.h>
#include <pliant/deform/internal/cell_transform.h>

namespace pliant::learning {
namespace {

void CheckFinite(const std::vector<Eigen::Isometry3d>& poses, const char* who) {
  for (std::size_t i = 0; i < poses.size(); ++i)
    PLIANT_THROW_UNLESS(poses[i].matrix().allFinite(), who << ": pose " << i << " is not finite");
}

// Rotation angle of R_aᵀR_b in [0, π], accurate for small angles (atan2 rather than acos).
double RotationAngle(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(X_a.linear()).conjugate() * Eigen::Quaterniond(X_b.linear());
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace

double PoseDistance(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b, const PoseMetric& metric) {
  return (X_b.translation() - X_a.translation()).norm() + metric.rotation_weight * RotationAngle(X_a, X_b);
}

Eigen::Isometry3d InterpolatePose(const Eigen::Isometry3d& X_a, const Eigen::Isometry3d& X_b, double s) {
  const Eigen::Quaterniond q_a(X_a.linear()), q_b(X_b.linear());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q_a.slerp(s, q_b).normalized().toRotationMatrix();  // Eigen's slerp takes the short way
  X.translation() = (1.0 - s) * X_a.translation() + s * X_b.translation();
  return X;
}

std::vector<Eigen::Isometry3d> ResampleUniform(const std::vector<Eigen::Isometry3d>& poses, double spacing,
                                               const PoseMetric& metric) {
  PLIANT_THROW_UNLESS(poses.size() >= 2, "ResampleUniform: needs at least 2 poses, got " << poses.size());
  PLIANT_THROW_UNLESS(std::isfinite(spacing) && spacing > 0.0,
                      "ResampleUniform: spacing must be finite and > 0, got " << spacing);
  PLIANT_THROW_UNLESS(std::isfinite(metric.rotation_weight) && metric.rotation_weight >= 0.0,
                      "ResampleUniform: rotation_weight must be finite and >= 0, got " << metric.rotation_weight);
  CheckFinite(poses, "ResampleUniform");
  std::vector<double> start(poses.size(), 0.0);  // arc length at each input pose
  for (std::size_t i = 1; i < poses.size(); ++i) start[i] = start[i - 1] + PoseDistance(poses[i - 1], poses[i], metric);
  const double total = start.back();
  std::vector<Eigen::Isometry3d> out{poses.front()};
  std::size_t seg = 0;
  for (std::int64_t j = 1;; ++j) {
    const double s = static_cast<double>(j) * spacing;  // no accumulated rounding
    if (s >= total - 1e-9 * spacing) break;
    while (seg + 2 < poses.size() && start[seg + 1] <= s) ++seg;
    const double length = start[seg + 1] - start[seg];
    out.push_back(length > 0.0 ? InterpolatePose(poses[seg], poses[seg + 1], (s - start[seg]) / length)
                               : poses[seg + 1]);
  }
  out.push_back(poses.back());
  return out;
}

std::vector<Eigen::Isometry3d> DensifyForSweep(const std::vector<Eigen::Isometry3d>& poses, double body_radius,
                                               double max_point_step) {
  PLIANT_THROW_UNLESS(!poses.empty(), "DensifyForSweep: empty path");
  PLIANT_THROW_UNLESS(std::isfinite(max_point_step) && max_point_step > 0.0,
                      "DensifyForSweep: max_point_step must be finite and > 0, got " << max_point_step);
  PLIANT_THROW_UNLESS(std::isfinite(body_radius) && body_radius >= 0.0,
                      "DensifyForSweep: body_radius must be finite and >= 0, got " << body_radius);
  CheckFinite(poses, "DensifyForSweep");
  std::vector<Eigen::Isometry3d> out{poses.front()};
  for (std::size_t t = 1; t < poses.size(); ++t) {
    // A point p_B moves by at most ‖Δt‖ + ‖p_B‖·θ over the step, linearly in s.
    const double travel = (poses[t].translation() - poses[t - 1].translation()).norm() +
                          body_radius * RotationAngle(poses[t - 1], poses[t]);
    const auto n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(travel / max_point_step)));
    for (std::int64_t i = 1; i < n; ++i)
      out.push_back(InterpolatePose(poses[t - 1], poses[t], static_cast<double>(i) / static_cast<double>(n)));
    out.push_back(poses[t]);
  }
  return out;
}

std::vector<std::uint32_t> MaterialObjectIds(const grid::VoxelGrid<deform::DeformationVoxel>& environment) {
  std::set<std::uint32_t> ids;
  for (std::int64_t c = 0; c < environment.num_cells(); ++c)
    if (environment[c].is_material()) ids.insert(environment[c].object_id);
  return {ids.begin(), ids.end()};
}

TrajectoryFeatures ComputeTrajectoryFeatures(const grid::VoxelGrid<deform::DeformationVoxel>& environment,
                                             const deform::PointBody& body, const std::vector<Eigen::Isometry3d>& poses,
                                             const TrajectoryFeatureParams& params) {
  PLIANT_THROW_UNLESS(poses.size() >= 2, "ComputeTrajectoryFeatures: needs at least 2 poses, got " << poses.size());
  PLIANT_THROW_UNLESS(
      std::isfinite(params.max_point_step) && params.max_point_step >= 0.0,
      "ComputeTrajectoryFeatures: max_point_step must be finite and >= 0, got " << params.max_point_step);
  PLIANT_THROW_UNLESS(
      std::isfinite(params.metric.rotation_weight) && params.metric.rotation_weight >= 0.0,
      "ComputeTrajectoryFeatures: rotation_weight must be finite and >= 0, got " << params.metric.rotation_weight);
  CheckFinite(poses, "ComputeTrajectoryFeatures");
  const grid::GridGeometry& geometry = environment.geometry();
  const double step = params.max_point_step > 0.0 ? params.max_point_step : geometry.resolution();

  TrajectoryFeatures f;
  f.object_ids = MaterialObjectIds(environment);
  std::map<std::uint32_t, Eigen::Index> column;
  for (std::size_t k = 0; k < f.object_ids.size(); ++k) column[f.object_ids[k]] = static_cast<Eigen::Index>(k) + 1;
  const auto rows = static_cast<Eigen::Index>(poses.size());
  f.increments = Eigen::MatrixXd::Zero(rows, 1 + static_cast<Eigen::Index>(f.object_ids.size()));

  // Only material body points sweep (as in the swept-once cost: empty lattice points remove nothing).
  std::vector<int> sweeping;
  for (int i = 0; i < body.size(); ++i)
    if (body.material(i).is_material()) sweeping.push_back(i);
  std::vector<bool> swept(static_cast<std::size_t>(environment.num_cells()), false);
  const auto visit = [&](const Eigen::Isometry3d& X_WB, Eigen::Index row) {
    ++f.num_evaluated_poses;
    const deform::internal::CellTransform cells(geometry, X_WB);  // the kernels' arithmetic, so cells agree
    for (const int i : sweeping) {
      std::int32_t linear;
      if (!cells.Cell(body.x()[i], body.y()[i], body.z()[i], &linear)) continue;
      const auto c = static_cast<std::size_t>(linear);
      if (swept[c] || !environment[linear].is_material()) continue;
      swept[c] = true;
      f.increments(row, column.at(environment[linear].object_id)) += 1.0;
    }
  };
  visit(poses.front(), 0);
  for (std::size_t t = 1; t < poses.size(); ++t) {
    const auto row = static_cast<Eigen::Index>(t);
    f.increments(row, 0) = PoseDistance(poses[t - 1], poses[t], params.metric);
    // The sub-poses of DensifyForSweep for this one step.
    const std::vector<Eigen::Isometry3d> sub = DensifyForSweep({poses[t - 1], poses[t]}, body.radius(), step);
    for (std::size_t s = 1; s < sub.size(); ++s) visit(sub[s], row);
  }
  f.totals = f.increments.colwise().sum().transpose();
  return f;
}

}  // namespace pliant::learning
