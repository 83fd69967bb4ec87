// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Convex-region labels: given boxes label exactly the free cells whose centres they contain
/// (overlaps give two bits), the automatic spatial segments give every free cell one bit and
/// split two rooms at their door, plateaus and ridges are one maximum, excess segments merge
/// into their neighbours, and bad input throws naming the field and value.
#include <pliant/sim/convex_region_grid.h>

#include <bitset>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include <support/expect_throws_message.h>

namespace pliant::sim {
namespace {

constexpr double kFieldResolution = 0.1;

// A grid of 0.1 m cells from the origin, occupied where `filled(centre)`.
std::shared_ptr<const grid::SignedDistanceField> Field(const grid::GridIndex& dims,
                                                       const std::function<bool(const Eigen::Vector3d&)>& filled) {
  const grid::GridGeometry g(Eigen::Isometry3d::Identity(), kFieldResolution, dims);
  grid::VoxelGrid<std::uint8_t> occupied(g, 0);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) occupied[i] = filled(g.CellCenter(g.IndexOf(i))) ? 1 : 0;
  return std::make_shared<const grid::SignedDistanceField>(
      grid::BuildSignedDistanceField(occupied, [](std::uint8_t v) { return v != 0; }));
}

int Bits(std::uint64_t mask) { return static_cast<int>(std::bitset<64>(mask).count()); }

// Free cells have exactly one bit, occupied cells none.
void ExpectOneBitPerFreeCell(const ConvexRegionGrid& regions, const grid::SignedDistanceField& sdf) {
  int wrong = 0;
  for (std::int64_t i = 0; i < sdf.geometry().num_cells(); ++i) {
    const bool free = sdf.distances()[i] >= 0.0f;
    if (Bits(regions.masks()[i]) == (free ? 1 : 0)) continue;
    if (++wrong <= 5)
      ADD_FAILURE() << "cell " << sdf.geometry().IndexOf(i).transpose() << " mask " << regions.masks()[i];
  }
  EXPECT_EQ(wrong, 0);
}

// The segments (masks) met at the free cells of a world box.
std::set<std::uint64_t> MasksIn(const ConvexRegionGrid& regions, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::set<std::uint64_t> masks;
  const grid::GridGeometry& g = regions.geometry();
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const Eigen::Vector3d c = g.CellCenter(g.IndexOf(i));
    if ((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all() && regions.masks()[i] != 0)
      masks.insert(regions.masks()[i]);
  }
  return masks;
}

TEST(ConvexRegionGrid, GivenBoxesLabelTheFreeCellsWhoseCentresTheyContain) {
  // 20 x 10 x 1 cells, one occupied cell at (0.25, 0.25).
  const auto sdf = Field(
      {20, 10, 1}, [](const Eigen::Vector3d& c) { return (c - Eigen::Vector3d(0.25, 0.25, 0.05)).norm() < 0.01; });
  // a: x in [0, 1] (centres 0.05 .. 0.95); b: x from the centre 0.55 (closed: that column is in)
  // to 1.5; the two overlap in the five columns 0.55 .. 0.95.
  const ConvexRegionGrid regions =
      ConvexRegionGrid::FromBoxes(sdf, {{"a", Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0.1)},
                                        {"b", Eigen::Vector3d(0.55, 0, -1), Eigen::Vector3d(1.5, 1, 1)}});
  ASSERT_EQ(regions.num_regions(), 2);
  EXPECT_EQ(regions.names(), (std::vector<std::string>{"a", "b"}));
  int a = 0, b = 0, both = 0;
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 20; ++i) {
      const grid::GridIndex cell(i, j, 0);
      const std::uint64_t m = regions.CellMask(cell);
      const bool occupied = i == 2 && j == 2;
      const bool in_a = i < 10 && !occupied, in_b = i >= 5 && i < 15;
      EXPECT_EQ(m, (in_a ? 1u : 0u) | (in_b ? 2u : 0u)) << i << " " << j;
      a += m & 1 ? 1 : 0;
      b += m & 2 ? 1 : 0;
      both += m == 3 ? 1 : 0;
    }
  EXPECT_EQ(a, 100 - 1);
  EXPECT_EQ(b, 100);
  EXPECT_EQ(both, 50);
  // Lookup by world point; outside the grid: no region.
  EXPECT_EQ(regions.Mask(Eigen::Vector3d(0.72, 0.31, 0.05)), 3u);
  EXPECT_EQ(regions.Mask(Eigen::Vector3d(1.72, 0.31, 0.05)), 0u);
  EXPECT_EQ(regions.Mask(Eigen::Vector3d(-0.1, 0.31, 0.05)), 0u);
  EXPECT_EQ(regions.Mask(Eigen::Vector3d(0.2, 0.31, std::nan(""))), 0u);
  EXPECT_THROW(regions.CellMask({20, 0, 0}), std::out_of_range);
}

TEST(ConvexRegionGrid, GivenBoxesRejectBadInput) {
  const auto sdf = Field({10, 10, 1}, [](const Eigen::Vector3d&) { return false; });
  const Eigen::Vector3d lo(0, 0, 0), hi(0.5, 0.5, 0.1);
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromBoxes(nullptr, {{"a", lo, hi}}), "the SDF is null");
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromBoxes(sdf, {{"", lo, hi}}), "region 0 has an empty name");
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromBoxes(sdf, {{"a", lo, hi}, {"a", lo, hi}}),
                                 "region name 'a' is repeated");
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromBoxes(sdf, {{"a", hi, lo}}),
                                 "region 'a' needs max > min on every axis, got min (0.5, 0.5, 0.1), max (0, 0, 0)");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      ConvexRegionGrid::FromBoxes(sdf, {{"a", lo, Eigen::Vector3d(0.5, 0.5, 0.05)}, {"b", lo, lo}}),
      "region 'b' needs max > min");
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromBoxes(sdf, {{"a", lo, Eigen::Vector3d(0.5, std::nan(""), 1)}}),
                                 "region 'a' has a non-finite corner");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      ConvexRegionGrid::FromBoxes(sdf, {{"far", Eigen::Vector3d(5, 5, 5), Eigen::Vector3d(6, 6, 6)}}),
      "region 'far' (min (5, 5, 5), max (6, 6, 6)) contains no free cell centre");
  std::vector<ConvexRegionBox> many;
  for (int k = 0; k < 65; ++k) many.push_back({"r" + std::to_string(k), lo, hi});
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromBoxes(sdf, many), "65 regions, at most 64");
  many.pop_back();
  EXPECT_EQ(ConvexRegionGrid::FromBoxes(sdf, many).CellMask({0, 0, 0}), ~std::uint64_t{0}) << "64 regions fit";
  // The plain constructor checks its masks against the names.
  grid::VoxelGrid<std::uint64_t> masks(sdf->geometry(), 0);
  masks[3] = 4;
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid(masks, {"a", "b"}), "has mask 0x4, but only 2 regions are named");
  EXPECT_EQ(ConvexRegionGrid(masks, {"a", "b", "c"}).masks()[3], 4u);
}

// Two 1.9 x 2 rooms side by side, a one-cell border around both and a 0.2 wall between them
// with a door of two cells (y in (0.9, 1.1)): 42 x 22 cells, one layer.
bool TwoRoomsFilled(const Eigen::Vector3d& c) {
  const bool border = c.x() < 0.1 || c.x() > 4.1 || c.y() < 0.1 || c.y() > 2.1;
  const bool wall = c.x() > 2.0 && c.x() < 2.2 && !(c.y() > 1.0 && c.y() < 1.2);
  return border || wall;
}

TEST(ConvexRegionGrid, SpatialSegmentsSplitTwoRoomsAtTheirDoor) {
  for (const double threshold : {0.0, 0.2, 0.5}) {
    const auto sdf = Field({42, 22, 1}, TwoRoomsFilled);
    const ConvexRegionGrid regions = ConvexRegionGrid::FromSpatialSegments(sdf, {threshold});
    EXPECT_GE(regions.num_regions(), 2) << threshold;
    ExpectOneBitPerFreeCell(regions, *sdf);
    // Each room's interior (two cells away from its walls and the door) is one segment.
    const std::set<std::uint64_t> left = MasksIn(regions, {0.3, 0.3, 0}, {1.8, 1.9, 1});
    const std::set<std::uint64_t> right = MasksIn(regions, {2.4, 0.3, 0}, {3.9, 1.9, 1});
    ASSERT_EQ(left.size(), 1u) << threshold;
    ASSERT_EQ(right.size(), 1u) << threshold;
    EXPECT_NE(*left.begin(), *right.begin()) << threshold;
    EXPECT_EQ(regions.names()[0], "segment_0");
  }
}

TEST(ConvexRegionGrid, PlateausAndRidgesAreOneMaximum) {
  // A corridor four cells wide and 30 long, open along z (the field does not vary along z in
  // the 4 layers): its maxima are a 2-cell-wide ridge along the corridor, in every layer.
  const auto corridor = Field(
      {32, 6, 4}, [](const Eigen::Vector3d& c) { return c.x() < 0.1 || c.x() > 3.1 || c.y() < 0.1 || c.y() > 0.5; });
  const ConvexRegionGrid regions = ConvexRegionGrid::FromSpatialSegments(corridor);
  EXPECT_EQ(regions.num_regions(), 1);
  ExpectOneBitPerFreeCell(regions, *corridor);
  // An empty grid is one flat plateau.
  const auto empty = Field({5, 5, 5}, [](const Eigen::Vector3d&) { return false; });
  EXPECT_EQ(ConvexRegionGrid::FromSpatialSegments(empty).num_regions(), 1);
  // A full grid has no free cell and no segment.
  const auto full = Field({5, 5, 5}, [](const Eigen::Vector3d&) { return true; });
  const ConvexRegionGrid none = ConvexRegionGrid::FromSpatialSegments(full);
  EXPECT_EQ(none.num_regions(), 0);
  EXPECT_EQ(none.Mask(Eigen::Vector3d(0.25, 0.25, 0.25)), 0u);
}

TEST(ConvexRegionGrid, ExcessSegmentsMergeIntoTheirNeighbours) {
  // Three rooms in a row joined by doors, and two free cells sealed in the thick top wall.
  const auto filled = [](const Eigen::Vector3d& c) {
    const bool border = c.x() < 0.1 || c.x() > 6.1 || c.y() < 0.1 || c.y() > 2.1;
    const bool door = c.y() > 1.0 && c.y() < 1.2;
    const bool walls = ((c.x() > 2.0 && c.x() < 2.2) || (c.x() > 4.0 && c.x() < 4.2)) && !door;
    const bool pocket =
        (std::abs(c.x() - 0.55) < 0.01 || std::abs(c.x() - 5.55) < 0.01) && std::abs(c.y() - 2.35) < 0.01;
    return (border || walls) && !pocket;
  };
  const auto sdf = Field({62, 26, 1}, filled);
  const ConvexRegionGrid all = ConvexRegionGrid::FromSpatialSegments(sdf, {0.2});
  ASSERT_GE(all.num_regions(), 5) << "three rooms and two pockets";
  for (const int keep : {1, 2, 3}) {
    const ConvexRegionGrid merged = ConvexRegionGrid::FromSpatialSegments(sdf, {0.2, keep});
    EXPECT_EQ(merged.num_regions(), keep);
    ExpectOneBitPerFreeCell(merged, *sdf);
    // Merging only unites segments: cells that shared a segment still do.
    for (std::int64_t i = 1; i < sdf->geometry().num_cells(); ++i)
      if (all.masks()[i] != 0 && all.masks()[i] == all.masks()[i - 1]) {
        ASSERT_EQ(merged.masks()[i], merged.masks()[i - 1]) << keep;
      }
  }
  // Down to three: the pockets (smallest, isolated) join the room whose maximum is nearest;
  // the rooms stay apart.
  const ConvexRegionGrid three = ConvexRegionGrid::FromSpatialSegments(sdf, {0.2, 3});
  const std::set<std::uint64_t> left = MasksIn(three, {0.3, 0.3, 0}, {1.8, 1.9, 1});
  const std::set<std::uint64_t> middle = MasksIn(three, {2.4, 0.3, 0}, {3.8, 1.9, 1});
  const std::set<std::uint64_t> right = MasksIn(three, {4.4, 0.3, 0}, {5.9, 1.9, 1});
  ASSERT_EQ(left.size(), 1u);
  ASSERT_EQ(middle.size(), 1u);
  ASSERT_EQ(right.size(), 1u);
  EXPECT_EQ((std::set<std::uint64_t>{*left.begin(), *middle.begin(), *right.begin()}).size(), 3u);
  EXPECT_EQ(three.Mask({0.55, 2.35, 0.05}), *left.begin());
  EXPECT_EQ(three.Mask({5.55, 2.35, 0.05}), *right.begin());
}

TEST(ConvexRegionGrid, SpatialSegmentsRejectBadParams) {
  const auto sdf = Field({4, 4, 1}, [](const Eigen::Vector3d&) { return false; });
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromSpatialSegments(nullptr), "the SDF is null");
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromSpatialSegments(sdf, {-0.1}),
                                 "threshold must be finite and >= 0 (metres), got -0.1");
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromSpatialSegments(sdf, {std::nan("")}), "threshold");
  PLIANT_EXPECT_INVALID_ARGUMENT(ConvexRegionGrid::FromSpatialSegments(sdf, {0.0, 0}),
                                 "max_segments must be in [1, 64], got 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(Validate(SpatialSegmentParams{0.0, 65}), "got 65");
}

}  // namespace
}  // namespace pliant::sim
