// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Dense voxel storage over a GridGeometry, with an explicit memory cap on allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pliant/core/error.h>
#include <pliant/grid/grid_geometry.h>

namespace pliant::grid {

/// Default upper bound on one grid's storage: 4 GiB. Larger grids must be asked for explicitly.
inline constexpr std::size_t kDefaultMaxGridBytes = std::size_t{4} << 30;

/// A dense grid of T, one value per cell, in GridGeometry's linear order (x fastest).
///
/// Construction checks `num_cells · sizeof(T)` against `max_bytes` and throws instead of being
/// killed by the OOM handler. Value semantics (copyable, movable). Concurrent reads are safe;
/// writes need external synchronisation.
template <typename T>
class VoxelGrid final {
 public:
  /// @param geometry placement and dimensions.
  /// @param fill value of every cell.
  /// @param max_bytes allocation cap; @throws std::invalid_argument if the grid would exceed it.
  VoxelGrid(const GridGeometry& geometry, const T& fill, std::size_t max_bytes = kDefaultMaxGridBytes)
      : geometry_(geometry) {
    const auto cells = static_cast<std::uint64_t>(geometry.num_cells());
    std::uint64_t bytes = 0;
    const bool overflow = __builtin_mul_overflow(cells, static_cast<std::uint64_t>(sizeof(T)), &bytes);
    PLIANT_THROW_UNLESS(!overflow && bytes <= max_bytes,
                        "VoxelGrid: " << cells << " cells of " << sizeof(T) << " bytes need " << bytes
                                      << " bytes, above the memory cap of " << max_bytes
                                      << " bytes (raise max_bytes to allow it)");
    values_.assign(static_cast<std::size_t>(cells), fill);
  }

  /// Geometry of the grid.
  const GridGeometry& geometry() const { return geometry_; }
  /// Number of cells.
  std::int64_t num_cells() const { return geometry_.num_cells(); }
  /// Bytes of cell storage.
  std::size_t memory_bytes() const { return values_.size() * sizeof(T); }

  /// Bounds-checked access. @throws std::out_of_range outside the grid.
  const T& at(const GridIndex& index) const { return values_[CheckedLinear(index)]; }
  /// Bounds-checked mutable access. @throws std::out_of_range outside the grid.
  T& mutable_at(const GridIndex& index) { return values_[CheckedLinear(index)]; }
  /// Unchecked access by linear index.
  const T& operator[](std::int64_t linear) const { return values_[static_cast<std::size_t>(linear)]; }
  /// Unchecked mutable access by linear index.
  T& operator[](std::int64_t linear) { return values_[static_cast<std::size_t>(linear)]; }
  /// All values in linear order.
  const std::vector<T>& values() const { return values_; }
  /// Pointer to the first value, for kernels.
  const T* data() const { return values_.data(); }
  /// Mutable pointer to the first value.
  T* mutable_data() { return values_.data(); }

 private:
  std::size_t CheckedLinear(const GridIndex& index) const {
    if (!geometry_.Contains(index))
      throw std::out_of_range("VoxelGrid: index (" + std::to_string(index.x()) + ", " + std::to_string(index.y()) +
                              ", " + std::to_string(index.z()) + ") is outside the grid");
    return static_cast<std::size_t>(geometry_.LinearIndex(index));
  }

  GridGeometry geometry_;
  std::vector<T> values_;
};

}  // namespace pliant::grid
