// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of VoxelGrid: storage, access, bounds checks and the memory cap.
#include <pliant/grid/voxel_grid.h>

#include <cstdint>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace pliant::grid {
namespace {

GridGeometry Geometry(const GridIndex& dims) { return GridGeometry(Eigen::Isometry3d::Identity(), 0.1, dims); }

TEST(VoxelGrid, FillsEveryCellAndReportsSizes) {
  const VoxelGrid<double> grid(Geometry(GridIndex(3, 4, 5)), 2.5);
  EXPECT_EQ(grid.num_cells(), 60);
  EXPECT_EQ(grid.values().size(), 60u);
  EXPECT_EQ(grid.memory_bytes(), 60 * sizeof(double));
  EXPECT_EQ(grid.geometry().dims(), GridIndex(3, 4, 5));
  for (double v : grid.values()) EXPECT_EQ(v, 2.5);
}

TEST(VoxelGrid, AccessByIndexAndLinearIndexAgree) {
  VoxelGrid<int> grid(Geometry(GridIndex(3, 4, 5)), 0);
  for (std::int64_t i = 0; i < grid.num_cells(); ++i) grid[i] = static_cast<int>(i);
  const GridGeometry& g = grid.geometry();
  for (std::int64_t i = 0; i < grid.num_cells(); ++i) {
    EXPECT_EQ(grid.at(g.IndexOf(i)), i);
    EXPECT_EQ(grid.data()[i], i);
  }
  grid.mutable_at(GridIndex(2, 3, 4)) = -7;
  EXPECT_EQ(grid[59], -7);
  grid.mutable_data()[0] = 11;
  EXPECT_EQ(grid.at(GridIndex(0, 0, 0)), 11);
}

TEST(VoxelGrid, BoundsCheckedAccessThrowsOutOfRange) {
  VoxelGrid<float> grid(Geometry(GridIndex(2, 2, 2)), 0.0f);
  PLIANT_EXPECT_THROWS_MESSAGE(grid.at(GridIndex(2, 0, 0)), std::out_of_range, "index (2, 0, 0) is outside the grid");
  PLIANT_EXPECT_THROWS_MESSAGE(grid.at(GridIndex(0, -1, 0)), std::out_of_range, "index (0, -1, 0)");
  PLIANT_EXPECT_THROWS_MESSAGE(grid.mutable_at(GridIndex(0, 0, 5)), std::out_of_range, "outside the grid");
}

TEST(VoxelGrid, MemoryCapIsEnforcedBeforeAllocating) {
  const GridGeometry g = Geometry(GridIndex(10, 10, 10));  // 1000 doubles = 8000 bytes
  EXPECT_NO_THROW(VoxelGrid<double>(g, 0.0, 8000));
  PLIANT_EXPECT_INVALID_ARGUMENT(VoxelGrid<double>(g, 0.0, 7999),
                                 "1000 cells of 8 bytes need 8000 bytes, above the memory cap of 7999 bytes");
  PLIANT_EXPECT_INVALID_ARGUMENT(VoxelGrid<char>(g, 'a', 0), "memory cap of 0 bytes");
  // The largest geometry (2^31 − 1 cells) of doubles needs 16 GiB, above the default 4 GiB cap:
  // refused with a message, not an OOM kill.
  const GridGeometry huge(Eigen::Isometry3d::Identity(), 1.0, GridIndex(GridGeometry::kMaxCells, 1, 1));
  PLIANT_EXPECT_INVALID_ARGUMENT(VoxelGrid<double>(huge, 0.0), "raise max_bytes");
}

TEST(VoxelGrid, HasValueSemantics) {
  VoxelGrid<int> a(Geometry(GridIndex(2, 1, 1)), 1);
  VoxelGrid<int> b = a;
  b[0] = 5;
  EXPECT_EQ(a[0], 1);
  EXPECT_EQ(b[0], 5);
  VoxelGrid<int> c = std::move(b);
  EXPECT_EQ(c[0], 5);
  EXPECT_EQ(c.num_cells(), 2);
}

TEST(VoxelGrid, OneCellGrid) {
  VoxelGrid<int> grid(Geometry(GridIndex(1, 1, 1)), 3);
  EXPECT_EQ(grid.num_cells(), 1);
  EXPECT_EQ(grid.at(GridIndex(0, 0, 0)), 3);
}

}  // namespace
}  // namespace pliant::grid
