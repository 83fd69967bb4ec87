// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Placement and shape of a dense voxel grid: pose X_WG, cubic cell size, and cell counts.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <Eigen/Geometry>

#include <pliant/core/error.h>

namespace pliant::grid {

/// Integer cell index (x, y, z), 0-based.
using GridIndex = Eigen::Vector3i;

/// Geometry of a dense grid (the OpenVDB grid/transform split: storage lives in VoxelGrid).
///
/// Frame G has its origin at the outer corner of cell (0,0,0) and its axes along the grid axes.
/// Cell (i,j,k) covers [i,i+1)×[j,j+1)×[k,k+1) · resolution in G and its centre is at
/// (i+½, j+½, k+½) · resolution. Linear index = i + nx·(j + ny·k) (x fastest). See
/// docs/conventions.md.
///
/// Invariants: resolution finite and > 0; every dimension >= 1; the cell count fits in
/// 31 bits (kernels use 32-bit indices), computed in 64-bit with overflow checks.
/// Immutable and cheap to copy; safe to share between threads.
class GridGeometry final {
 public:
  /// Largest cell count a grid may have (kernels index with int32).
  static constexpr std::int64_t kMaxCells = std::numeric_limits<std::int32_t>::max();

  /// @throws std::invalid_argument for a non-finite or non-positive resolution, a dimension < 1,
  ///         a cell count above kMaxCells, or a pose with a non-finite or non-rigid rotation.
  GridGeometry(const Eigen::Isometry3d& X_WG, double resolution, const GridIndex& dims);

  /// Pose of the grid frame G in the world.
  const Eigen::Isometry3d& X_WG() const { return X_WG_; }
  /// Inverse pose, world in grid frame.
  const Eigen::Isometry3d& X_GW() const { return X_GW_; }
  /// Edge length of a cubic cell, metres.
  double resolution() const { return resolution_; }
  /// Cell counts along x, y, z.
  const GridIndex& dims() const { return dims_; }
  /// Total cell count nx·ny·nz.
  std::int64_t num_cells() const { return num_cells_; }
  /// Size of the grid box in G, metres.
  Eigen::Vector3d extent() const { return dims_.cast<double>() * resolution_; }

  /// True if the index lies inside the grid.
  bool Contains(const GridIndex& index) const {
    return (index.array() >= 0).all() && (index.array() < dims_.array()).all();
  }
  /// Linear index of an in-bounds cell. @pre Contains(index).
  std::int64_t LinearIndex(const GridIndex& index) const {
    PLIANT_ASSERT(Contains(index));
    return index.x() + static_cast<std::int64_t>(dims_.x()) * (index.y() + static_cast<std::int64_t>(dims_.y()) * index.z());
  }
  /// Cell index of a linear index. @pre 0 <= linear < num_cells().
  GridIndex IndexOf(std::int64_t linear) const {
    PLIANT_ASSERT(linear >= 0 && linear < num_cells_);
    const std::int64_t nx = dims_.x(), ny = dims_.y();
    return GridIndex(static_cast<int>(linear % nx), static_cast<int>((linear / nx) % ny),
                     static_cast<int>(linear / (nx * ny)));
  }
  /// The cell containing a world point, or nullopt outside the grid (or for non-finite input).
  std::optional<GridIndex> WorldToIndex(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d u = (X_GW_ * p_W) / resolution_;
    if (!u.allFinite()) return std::nullopt;
    if ((u.array() < 0.0).any() || (u.array() >= dims_.cast<double>().array()).any()) return std::nullopt;
    return GridIndex(static_cast<int>(u.x()), static_cast<int>(u.y()), static_cast<int>(u.z()));
  }
  /// Centre of a cell in the world frame (the index need not be inside the grid).
  Eigen::Vector3d CellCenter(const GridIndex& index) const {
    return X_WG_ * ((index.cast<double>().array() + 0.5).matrix() * resolution_);
  }
  /// Centre of a cell in the grid frame G.
  Eigen::Vector3d CellCenterInGrid(const GridIndex& index) const {
    return (index.cast<double>().array() + 0.5).matrix() * resolution_;
  }

 private:
  Eigen::Isometry3d X_WG_;
  Eigen::Isometry3d X_GW_;
  double resolution_;
  GridIndex dims_;
  std::int64_t num_cells_ = 0;
};

}  // namespace pliant::grid
