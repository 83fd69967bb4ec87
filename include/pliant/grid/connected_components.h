// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Connected-component labelling of the occupied cells of a voxel grid.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <vector>

#include <pliant/grid/voxel_grid.h>

namespace pliant::grid {

/// Which cells count as neighbours.
enum class Connectivity {
  kFace,    ///< 6-connected: cells sharing a face.
  kEdge,    ///< 18-connected: sharing a face or an edge.
  kVertex,  ///< 26-connected: sharing a face, an edge or a corner.
};

/// Result of LabelConnectedComponents.
struct ComponentLabels {
  /// 0 for unoccupied cells, 1..num_components for occupied ones, numbered in the order of
  /// their first cell in linear order (deterministic).
  VoxelGrid<std::uint32_t> labels;
  /// Number of components.
  std::uint32_t num_components = 0;
};

/// Labels the connected components of the cells for which `is_occupied(value)` is true, by
/// breadth-first flood fill (linear time, no recursion).
template <typename T, typename IsOccupied>
ComponentLabels LabelConnectedComponents(const VoxelGrid<T>& grid, IsOccupied&& is_occupied,
                                         Connectivity connectivity = Connectivity::kFace) {
  const GridGeometry& g = grid.geometry();
  ComponentLabels result{VoxelGrid<std::uint32_t>(g, 0u), 0u};
  std::vector<GridIndex> offsets;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int order = std::abs(dx) + std::abs(dy) + std::abs(dz);
        const int max_order = connectivity == Connectivity::kFace ? 1 : (connectivity == Connectivity::kEdge ? 2 : 3);
        if (order >= 1 && order <= max_order) offsets.emplace_back(dx, dy, dz);
      }
  std::vector<std::int64_t> queue;
  for (std::int64_t seed = 0; seed < g.num_cells(); ++seed) {
    if (result.labels[seed] != 0 || !is_occupied(grid[seed])) continue;
    const std::uint32_t label = ++result.num_components;
    result.labels[seed] = label;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const GridIndex cell = g.IndexOf(queue[head]);
      for (const GridIndex& offset : offsets) {
        const GridIndex next = cell + offset;
        if (!g.Contains(next)) continue;
        const std::int64_t linear = g.LinearIndex(next);
        if (result.labels[linear] != 0 || !is_occupied(grid[linear])) continue;
        result.labels[linear] = label;
        queue.push_back(linear);
      }
    }
  }
  return result;
}

}  // namespace pliant::grid
