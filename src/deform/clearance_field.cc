// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Construction of the broad phase's byte-per-cell clearance field.

#include <pliant/deform/internal/clearance_field.h>

#include <algorithm>
#include <cmath>

namespace pliant::deform::internal {

std::vector<std::uint8_t> BuildClearanceField(const grid::SignedDistanceField& sdf) {
  const grid::VoxelGrid<float>& distances = sdf.distances();
  const std::size_t n = static_cast<std::size_t>(distances.geometry().num_cells());
  const double half_cells = 2.0 / distances.geometry().resolution();
  std::vector<std::uint8_t> clearance(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = std::floor(static_cast<double>(distances.data()[i]) * half_cells);
    clearance[i] = static_cast<std::uint8_t>(h <= 0.0 ? 0.0 : std::min(h, 255.0));
  }
  return clearance;
}

}  // namespace pliant::deform::internal
