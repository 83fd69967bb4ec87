// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Signed distance field over a voxel grid, in metres, with trilinear value and gradient.
///
/// Built from two exact EDTs (distance to the nearest occupied cell and to the nearest free
/// cell), as in Phillips-Grafflin, "Enabling Motion Planning and Execution for Tasks Involving
/// Deformation and Uncertainty", WPI PhD thesis 2017, §3.2.1 (SDF = d_occupied − d_free).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/parallel_for.h>
#include <pliant/grid/distance_transform.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::grid {

/// Options of BuildSignedDistanceField.
struct SdfParams {
  /// Threads for the EDT passes (<= 1: serial).
  int num_threads = 1;
  /// Storage cap for the field, as for VoxelGrid.
  std::size_t max_bytes = kDefaultMaxGridBytes;
};

/// Signed distance, in metres, sampled at cell centres: positive in free cells (distance to
/// the nearest occupied cell centre), negative in occupied cells (minus the distance to the
/// nearest free cell centre). The zero level set lies between occupied and free centres.
/// Where no occupied (or no free) cell exists, |distance| is capped at the grid diagonal plus
/// one cell, so every value is finite.
///
/// Value() and Gradient() interpolate trilinearly between cell centres; Gradient() is the exact
/// derivative of that interpolant (so it matches finite differences of Value() away from cell
/// boundaries). Outside the centre lattice the nearest boundary value is held constant along
/// the offending axis (zero gradient along it). Immutable; safe to query from many threads.
class SignedDistanceField final {
 public:
  /// Wraps precomputed distances (metres, one per cell). Use BuildSignedDistanceField instead.
  explicit SignedDistanceField(VoxelGrid<float> distances) : distances_(std::move(distances)) {}

  /// Geometry of the sampled field.
  const GridGeometry& geometry() const { return distances_.geometry(); }
  /// The sampled values.
  const VoxelGrid<float>& distances() const { return distances_; }
  /// Value at a cell centre. @throws std::out_of_range outside the grid.
  double CellValue(const GridIndex& index) const { return distances_.at(index); }

  /// Trilinear signed distance at a world point, metres.
  double Value(const Eigen::Vector3d& p_W) const {
    double value;
    Interpolate(p_W, &value, nullptr);
    return value;
  }
  /// Gradient of the trilinear interpolant at a world point, in the world frame (unitless).
  Eigen::Vector3d Gradient(const Eigen::Vector3d& p_W) const {
    double value;
    Eigen::Vector3d gradient_W;
    Interpolate(p_W, &value, &gradient_W);
    return gradient_W;
  }
  /// Value and gradient in one pass.
  void ValueAndGradient(const Eigen::Vector3d& p_W, double* value, Eigen::Vector3d* gradient_W) const {
    Interpolate(p_W, value, gradient_W);
  }

 private:
  // Compiled (src/grid/signed_distance_field.cc).
  void Interpolate(const Eigen::Vector3d& p_W, double* value, Eigen::Vector3d* gradient_W) const;

  VoxelGrid<float> distances_;
};

/// Builds the signed distance field of a grid; `is_occupied(value)` says which cells are
/// material. @throws std::invalid_argument if the field would exceed params.max_bytes.
template <typename T, typename IsOccupied>
SignedDistanceField BuildSignedDistanceField(const VoxelGrid<T>& grid, IsOccupied&& is_occupied,
                                             const SdfParams& params = {}) {
  const GridGeometry& g = grid.geometry();
  VoxelGrid<float> result(g, 0.0f, params.max_bytes);
  const std::int64_t n = g.num_cells();
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(n)), free(occupied.size());
  // The per-cell loops are split over the same threads as the EDT passes (each thread first
  // touches its own pages, which on a VM costs as much as the arithmetic).
  core::ParallelForChunks(0, n, params.num_threads, [&](std::int64_t lo, std::int64_t hi) {
    for (std::int64_t i = lo; i < hi; ++i) {
      const bool o = is_occupied(grid[i]);
      occupied[static_cast<std::size_t>(i)] = o ? 1 : 0;
      free[static_cast<std::size_t>(i)] = o ? 0 : 1;
    }
  });
  const std::vector<float> to_occupied = SquaredDistanceToSeeds(g.dims(), occupied, params.num_threads);
  const std::vector<float> to_free = SquaredDistanceToSeeds(g.dims(), free, params.num_threads);
  const double cap = g.extent().norm() + g.resolution();
  core::ParallelForChunks(0, n, params.num_threads, [&](std::int64_t lo, std::int64_t hi) {
    for (std::int64_t i = lo; i < hi; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const double d = occupied[k] ? -std::sqrt(static_cast<double>(to_free[k])) * g.resolution()
                                   : std::sqrt(static_cast<double>(to_occupied[k])) * g.resolution();
      result[i] = static_cast<float>(std::clamp(d, -cap, cap));
    }
  });
  return SignedDistanceField(std::move(result));
}

}  // namespace pliant::grid
