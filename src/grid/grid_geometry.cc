// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// GridGeometry's validating constructor (grid_geometry.h).

#include <pliant/grid/grid_geometry.h>

#include <cmath>

namespace pliant::grid {

GridGeometry::GridGeometry(const Eigen::Isometry3d& X_WG, double resolution, const GridIndex& dims)
    : X_WG_(X_WG), X_GW_(X_WG.inverse()), resolution_(resolution), dims_(dims) {
  PLIANT_THROW_UNLESS(std::isfinite(resolution) && resolution > 0.0,
                      "GridGeometry: resolution must be finite and > 0, got " << resolution);
  PLIANT_THROW_UNLESS(resolution >= 1e-9, "GridGeometry: resolution " << resolution << " m is below 1 nm");
  PLIANT_THROW_UNLESS(dims.minCoeff() >= 1, "GridGeometry: every dimension must be >= 1, got ("
                                                << dims.x() << ", " << dims.y() << ", " << dims.z() << ")");
  PLIANT_THROW_UNLESS(X_WG.matrix().allFinite(), "GridGeometry: pose X_WG has non-finite entries");
  const Eigen::Matrix3d R = X_WG.linear();
  PLIANT_THROW_UNLESS((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
                          R.determinant() > 0.0,
                      "GridGeometry: rotation of X_WG is not a proper rotation");
  std::int64_t count = 0;
  const bool overflow =
      __builtin_mul_overflow(static_cast<std::int64_t>(dims.x()), static_cast<std::int64_t>(dims.y()), &count) ||
      __builtin_mul_overflow(count, static_cast<std::int64_t>(dims.z()), &count);
  PLIANT_THROW_UNLESS(!overflow && count <= kMaxCells, "GridGeometry: " << dims.x() << " x " << dims.y() << " x "
                                                                         << dims.z() << " cells exceeds the limit of "
                                                                         << kMaxCells << " cells");
  num_cells_ = count;
}

}  // namespace pliant::grid
