// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of LabelConnectedComponents: known layouts and a union-find reference.
#include <pliant/grid/connected_components.h>

#include <cstdint>
#include <functional>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>

#include "support/occupancy_mask.h"

namespace pliant::grid {
namespace {

using Mask = VoxelGrid<std::uint8_t>;

using test::Occupied;

Mask EmptyMask(const GridIndex& dims) { return Mask(GridGeometry(Eigen::Isometry3d::Identity(), 1.0, dims), 0); }

// Sets every cell of [lo, hi) to 1.
void Fill(const GridIndex& lo, const GridIndex& hi, Mask* mask) {
  for (int k = lo.z(); k < hi.z(); ++k)
    for (int j = lo.y(); j < hi.y(); ++j)
      for (int i = lo.x(); i < hi.x(); ++i) mask->mutable_at(GridIndex(i, j, k)) = 1;
}

std::uint32_t Count(const Mask& mask, Connectivity c) {
  return LabelConnectedComponents(mask, Occupied, c).num_components;
}

TEST(LabelConnectedComponents, CubesTouchingAtACorner) {
  Mask mask = EmptyMask(GridIndex(4, 4, 4));
  Fill({0, 0, 0}, {2, 2, 2}, &mask);
  Fill({2, 2, 2}, {4, 4, 4}, &mask);
  EXPECT_EQ(Count(mask, Connectivity::kFace), 2u);
  EXPECT_EQ(Count(mask, Connectivity::kEdge), 2u);
  EXPECT_EQ(Count(mask, Connectivity::kVertex), 1u);
}

TEST(LabelConnectedComponents, CubesTouchingAlongAnEdge) {
  Mask mask = EmptyMask(GridIndex(4, 4, 4));
  Fill({0, 0, 0}, {2, 2, 4}, &mask);
  Fill({2, 2, 0}, {4, 4, 4}, &mask);
  EXPECT_EQ(Count(mask, Connectivity::kFace), 2u);
  EXPECT_EQ(Count(mask, Connectivity::kEdge), 1u);
  EXPECT_EQ(Count(mask, Connectivity::kVertex), 1u);
}

TEST(LabelConnectedComponents, CubesSharingAFace) {
  Mask mask = EmptyMask(GridIndex(4, 2, 2));
  Fill({0, 0, 0}, {2, 2, 2}, &mask);
  Fill({2, 0, 0}, {4, 2, 2}, &mask);
  for (Connectivity c : {Connectivity::kFace, Connectivity::kEdge, Connectivity::kVertex}) EXPECT_EQ(Count(mask, c), 1u);
}

TEST(LabelConnectedComponents, SeparatedBlocksAndEmptyAndFullGrids) {
  Mask mask = EmptyMask(GridIndex(7, 3, 3));
  EXPECT_EQ(Count(mask, Connectivity::kVertex), 0u);
  Fill({0, 0, 0}, {2, 3, 3}, &mask);
  Fill({3, 0, 0}, {4, 1, 1}, &mask);  // gap of one cell: separate under every connectivity
  Fill({5, 0, 0}, {7, 3, 3}, &mask);
  for (Connectivity c : {Connectivity::kFace, Connectivity::kEdge, Connectivity::kVertex}) EXPECT_EQ(Count(mask, c), 3u);
  Fill({0, 0, 0}, {7, 3, 3}, &mask);
  for (Connectivity c : {Connectivity::kFace, Connectivity::kEdge, Connectivity::kVertex}) EXPECT_EQ(Count(mask, c), 1u);
}

TEST(LabelConnectedComponents, Checkerboard) {
  // Cells with i+j+k even: no two share a face; every pair differing in two coordinates shares
  // an edge, so the whole board is one component under edge and vertex connectivity.
  const GridIndex dims(4, 3, 3);
  Mask mask = EmptyMask(dims);
  int occupied = 0;
  for (std::int64_t i = 0; i < mask.num_cells(); ++i)
    if (mask.geometry().IndexOf(i).sum() % 2 == 0) {
      mask[i] = 1;
      ++occupied;
    }
  EXPECT_EQ(Count(mask, Connectivity::kFace), static_cast<std::uint32_t>(occupied));
  EXPECT_EQ(Count(mask, Connectivity::kEdge), 1u);
  EXPECT_EQ(Count(mask, Connectivity::kVertex), 1u);
}

TEST(LabelConnectedComponents, LabelsAreNumberedByFirstCellInLinearOrder) {
  Mask mask = EmptyMask(GridIndex(5, 1, 1));
  mask[1] = mask[3] = mask[4] = 1;
  const ComponentLabels result = LabelConnectedComponents(mask, Occupied);
  EXPECT_EQ(result.num_components, 2u);
  const std::vector<std::uint32_t> expected = {0, 1, 0, 2, 2};
  EXPECT_EQ(result.labels.values(), expected);
  EXPECT_EQ(result.labels.geometry().dims(), mask.geometry().dims());
}

// Union-find reference, relabelled by first cell in linear order.
std::vector<std::uint32_t> ReferenceLabels(const Mask& mask, Connectivity connectivity, std::uint32_t* count) {
  const GridGeometry& g = mask.geometry();
  const std::size_t n = static_cast<std::size_t>(g.num_cells());
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<std::size_t(std::size_t)> find = [&](std::size_t x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  const int max_order = connectivity == Connectivity::kFace ? 1 : (connectivity == Connectivity::kEdge ? 2 : 3);
  for (std::int64_t a = 0; a < g.num_cells(); ++a) {
    if (!mask[a]) continue;
    for (std::int64_t b = a + 1; b < g.num_cells(); ++b) {
      if (!mask[b]) continue;
      const GridIndex d = (g.IndexOf(a) - g.IndexOf(b)).cwiseAbs();
      if (d.maxCoeff() <= 1 && d.sum() <= max_order) parent[find(static_cast<std::size_t>(a))] = find(static_cast<std::size_t>(b));
    }
  }
  std::vector<std::uint32_t> root_label(n, 0), labels(n, 0);
  *count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!mask[static_cast<std::int64_t>(i)]) continue;
    const std::size_t r = find(i);
    if (root_label[r] == 0) root_label[r] = ++*count;
    labels[i] = root_label[r];
  }
  return labels;
}

TEST(LabelConnectedComponents, MatchesUnionFindReferenceOnRandomGrids) {
  core::Rng rng(11);
  for (const GridIndex& dims : {GridIndex(6, 5, 4), GridIndex(1, 9, 7), GridIndex(12, 1, 1), GridIndex(5, 5, 5)}) {
    for (const double density : {0.1, 0.3, 0.5, 0.7}) {
      Mask mask = EmptyMask(dims);
      for (std::int64_t i = 0; i < mask.num_cells(); ++i) mask[i] = rng.Uniform(0, 1) < density ? 1 : 0;
      for (Connectivity c : {Connectivity::kFace, Connectivity::kEdge, Connectivity::kVertex}) {
        std::uint32_t expected_count = 0;
        const std::vector<std::uint32_t> expected = ReferenceLabels(mask, c, &expected_count);
        const ComponentLabels result = LabelConnectedComponents(mask, Occupied, c);
        EXPECT_EQ(result.num_components, expected_count);
        EXPECT_EQ(result.labels.values(), expected) << "dims " << dims.transpose() << " density " << density;
        // Deterministic: a second run gives the same labels.
        EXPECT_EQ(LabelConnectedComponents(mask, Occupied, c).labels.values(), result.labels.values());
      }
    }
  }
}

}  // namespace
}  // namespace pliant::grid
