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
  void Interpolate(const Eigen::Vector3d& p_W, double* value, Eigen::Vector3d* gradient_W) const {
    const GridGeometry& g = geometry();
    const Eigen::Vector3d u = (g.X_GW() * p_W) / g.resolution() - Eigen::Vector3d::Constant(0.5);
    int i0[3];
    double t[3];
    bool active[3];  // false where the axis is clamped (or has a single cell)
    for (int a = 0; a < 3; ++a) {
      const int n = g.dims()[a];
      if (n == 1 || !(u[a] > 0.0)) {
        i0[a] = 0;
        t[a] = 0.0;
        active[a] = n > 1 && u[a] == 0.0;
      } else if (u[a] >= n - 1) {
        i0[a] = n - 2;
        t[a] = 1.0;
        active[a] = false;
      } else {
        i0[a] = std::min(static_cast<int>(u[a]), n - 2);
        t[a] = u[a] - i0[a];
        active[a] = true;
      }
    }
    const int step[3] = {g.dims().x() > 1 ? 1 : 0, g.dims().y() > 1 ? 1 : 0, g.dims().z() > 1 ? 1 : 0};
    double c[2][2][2];
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx)
          c[dx][dy][dz] = distances_[g.LinearIndex(
              GridIndex(i0[0] + dx * step[0], i0[1] + dy * step[1], i0[2] + dz * step[2]))];
    const double tx = t[0], ty = t[1], tz = t[2];
    auto lerp = [](double a, double b, double s) { return a + (b - a) * s; };
    const double c00 = lerp(c[0][0][0], c[1][0][0], tx), c10 = lerp(c[0][1][0], c[1][1][0], tx);
    const double c01 = lerp(c[0][0][1], c[1][0][1], tx), c11 = lerp(c[0][1][1], c[1][1][1], tx);
    const double c0 = lerp(c00, c10, ty), c1 = lerp(c01, c11, ty);
    *value = lerp(c0, c1, tz);
    if (gradient_W == nullptr) return;
    Eigen::Vector3d grad_G;
    const double dx0 = lerp(c[1][0][0] - c[0][0][0], c[1][1][0] - c[0][1][0], ty);
    const double dx1 = lerp(c[1][0][1] - c[0][0][1], c[1][1][1] - c[0][1][1], ty);
    grad_G.x() = active[0] ? lerp(dx0, dx1, tz) : 0.0;
    grad_G.y() = active[1] ? lerp(c10 - c00, c11 - c01, tz) : 0.0;
    grad_G.z() = active[2] ? c1 - c0 : 0.0;
    *gradient_W = g.X_WG().linear() * (grad_G / g.resolution());
  }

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
