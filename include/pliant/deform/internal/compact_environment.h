// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A compact copy of the environment grid for EvaluateState's loops, which are bound by cache
/// misses: the broad phase reads one distance per sphere-tree node and the narrow phase gathers
/// (D, S) per point at scattered cells. Per cell it keeps a 16-bit index into a palette of the
/// grid's distinct (D, S) pairs (2 bytes instead of the voxel's 12) and the broad phase's
/// clearance in half cells (1 byte instead of the SDF's 4), so a 400 k-cell scene fits in a
/// core's L2 cache. Exact: palette entries are the voxels' own floats and clearances are rounded
/// down. Not API.
/// @cond internal
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

#include <pliant/deform/deformation_voxel.h>
#include <pliant/grid/signed_distance_field.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::deform::internal {

struct CompactEnvironment {
  /// Largest palette; grids with more distinct (D, S) pairs gather from the voxels instead.
  static constexpr std::size_t kMaxPalette = 1u << 16;

  /// Palette index per cell, plus one padding entry: a 32-bit gather at the last cell reads
  /// two bytes past it. Empty if the grid has more than kMaxPalette distinct pairs.
  std::vector<std::uint16_t> material;
  std::vector<float> palette_d, palette_s;  ///< (D, S) of each palette index.
  /// floor(2 · SDF / resolution) clamped to [0, 255]: a lower bound, in half cells, of the
  /// distance from the cell centre to the nearest material cell centre (0 in material).
  std::vector<std::uint8_t> clearance;

  bool has_palette() const { return !material.empty(); }
};

inline CompactEnvironment BuildCompactEnvironment(const grid::VoxelGrid<DeformationVoxel>& environment,
                                                  const grid::SignedDistanceField& sdf) {
  CompactEnvironment out;
  const std::size_t n = static_cast<std::size_t>(environment.geometry().num_cells());
  const float* distance = sdf.distances().data();
  const double half_cells = 2.0 / environment.geometry().resolution();
  out.clearance.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = std::floor(static_cast<double>(distance[i]) * half_cells);
    out.clearance[i] = static_cast<std::uint8_t>(h <= 0.0 ? 0.0 : std::min(h, 255.0));
  }
  // Palette keyed by the bit patterns of (D, S); runs of equal voxels skip the map.
  std::unordered_map<std::uint64_t, std::uint16_t> index;
  out.material.resize(n + 1, 0);
  std::uint64_t last_key = 0;
  std::uint16_t last = 0;
  const DeformationVoxel* cells = environment.data();
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t bits[2];
    std::memcpy(&bits[0], &cells[i].deformability, 4);
    std::memcpy(&bits[1], &cells[i].sensitivity, 4);
    const std::uint64_t key = (static_cast<std::uint64_t>(bits[0]) << 32) | bits[1];
    if (i == 0 || key != last_key) {
      const auto found = index.find(key);
      if (found != index.end()) {
        last = found->second;
      } else {
        if (out.palette_d.size() == CompactEnvironment::kMaxPalette) {
          out.material.clear();
          out.palette_d.clear();
          out.palette_s.clear();
          return out;
        }
        last = static_cast<std::uint16_t>(out.palette_d.size());
        index.emplace(key, last);
        out.palette_d.push_back(cells[i].deformability);
        out.palette_s.push_back(cells[i].sensitivity);
      }
      last_key = key;
    }
    out.material[i] = last;
  }
  return out;
}

}  // namespace pliant::deform::internal

/// @endcond
