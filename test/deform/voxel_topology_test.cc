// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the voxel topology routines: the §2.5 cases, both adjacencies, the Chen–Rong formula
/// against the Euler characteristic, and Alexander duality on random sets.
#include <pliant/deform/voxel_topology.h>

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace pliant::deform {
namespace {

// A binary box, x fastest.
struct CellMask {
  Eigen::Vector3i dims;
  std::vector<std::uint8_t> cells;

  explicit CellMask(const Eigen::Vector3i& d, std::uint8_t fill = 0)
      : dims(d), cells(static_cast<std::size_t>(d.prod()), fill) {}
  std::uint8_t& at(int x, int y, int z) { return cells[static_cast<std::size_t>(x + dims.x() * (y + dims.y() * z))]; }
  void Fill(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, std::uint8_t value) {  // inclusive
    for (int z = lo.z(); z <= hi.z(); ++z)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int x = lo.x(); x <= hi.x(); ++x) at(x, y, z) = value;
  }
};

VoxelTopology Topo(int components, int holes, int voids) { return VoxelTopology{components, holes, voids}; }

// Both Euler adjacencies and, for well-composed sets, Chen–Rong must give `expected`.
void ExpectAllMethods(const CellMask& b, const VoxelTopology& expected) {
  ASSERT_TRUE(IsWellComposed(b.dims, b.cells));
  const VoxelTopology face = ComputeVoxelTopology(b.dims, b.cells, VoxelAdjacency::kFace);
  const VoxelTopology vertex = ComputeVoxelTopology(b.dims, b.cells, VoxelAdjacency::kVertex);
  const VoxelTopology chen_rong = ComputeVoxelTopologyChenRong(b.dims, b.cells);
  EXPECT_EQ(face, expected) << "kFace: " << face.components << " " << face.holes << " " << face.voids;
  EXPECT_EQ(vertex, expected) << "kVertex: " << vertex.components << " " << vertex.holes << " " << vertex.voids;
  EXPECT_EQ(chen_rong, expected) << "Chen-Rong: " << chen_rong.components << " " << chen_rong.holes << " "
                                 << chen_rong.voids;
}

TEST(VoxelTopology, EmptyAndSingleVoxel) {
  ExpectAllMethods(CellMask({3, 3, 3}), Topo(0, 0, 0));
  CellMask one({1, 1, 1}, 1);
  ExpectAllMethods(one, Topo(1, 0, 0));
}

TEST(VoxelTopology, SolidCubeHasNoHoleNoVoid) { ExpectAllMethods(CellMask({5, 5, 5}, 1), Topo(1, 0, 0)); }

TEST(VoxelTopology, StraightTunnelIsOneHole) {
  CellMask b({5, 5, 5}, 1);
  b.Fill({2, 2, 0}, {2, 2, 4}, 0);
  ExpectAllMethods(b, Topo(1, 1, 0));
}

TEST(VoxelTopology, HollowCubeIsOneVoid) {
  CellMask b({5, 5, 5}, 1);
  b.Fill({1, 1, 1}, {3, 3, 3}, 0);
  ExpectAllMethods(b, Topo(1, 0, 1));
}

TEST(VoxelTopology, TwoTunnelsAreTwoHoles) {
  CellMask b({7, 5, 5}, 1);
  b.Fill({2, 2, 0}, {2, 2, 4}, 0);
  b.Fill({4, 2, 0}, {4, 2, 4}, 0);
  ExpectAllMethods(b, Topo(1, 2, 0));
}

// The thesis code's own case. What is left of the 3×3×3 block is its 8 corners and 12 edge cells:
// a thickened cube frame, whose graph has b1 = E − V + 1 = 12 − 8 + 1 = 5. Equivalently the carved
// channel is a star with 6 exits, and a solid minus a tree-like channel with k exits has genus k − 1.
// (Counting only the three axis tunnels would say 3.)
TEST(VoxelTopology, BlockMinusItsThreeCentreAxesHasGenusFive) {
  CellMask b({3, 3, 3}, 1);
  b.Fill({1, 1, 0}, {1, 1, 2}, 0);
  b.Fill({1, 0, 1}, {1, 2, 1}, 0);
  b.Fill({0, 1, 1}, {2, 1, 1}, 0);
  ExpectAllMethods(b, Topo(1, 5, 0));
}

TEST(VoxelTopology, SquareRingIsOneHole) {
  CellMask b({5, 5, 1}, 1);
  b.Fill({1, 1, 0}, {3, 3, 0}, 0);
  ExpectAllMethods(b, Topo(1, 1, 0));
  CellMask thick({9, 9, 3}, 1);
  thick.Fill({3, 3, 0}, {5, 5, 2}, 0);
  ExpectAllMethods(thick, Topo(1, 1, 0));
}

// A hollow ring (thick torus shell): two independent loops (around the ring and around its tube),
// one cavity — the boundary is two tori, and b1 is the sum of their genera.
TEST(VoxelTopology, HollowRingHasTwoHolesAndOneVoid) {
  CellMask b({9, 9, 5}, 1);
  b.Fill({3, 3, 0}, {5, 5, 4}, 0);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x)
      if (std::max(std::abs(x - 4), std::abs(y - 4)) == 3) b.at(x, y, 2) = 0;
  ExpectAllMethods(b, Topo(1, 2, 1));
}

TEST(VoxelTopology, SeparateCubesAreSeparateComponents) {
  CellMask b({7, 3, 3}, 0);
  b.Fill({0, 0, 0}, {2, 2, 2}, 1);
  b.Fill({4, 0, 0}, {6, 2, 2}, 1);
  ExpectAllMethods(b, Topo(2, 0, 0));
  // One of them hollow and one with a tunnel: the counts add up per piece.
  CellMask c({11, 5, 5}, 0);
  c.Fill({0, 0, 0}, {4, 4, 4}, 1);
  c.Fill({1, 1, 1}, {3, 3, 3}, 0);
  c.Fill({6, 0, 0}, {10, 4, 4}, 1);
  c.Fill({8, 2, 0}, {8, 2, 4}, 0);
  ExpectAllMethods(c, Topo(2, 1, 1));
}

TEST(VoxelTopology, AdjacencyDecidesDiagonalContacts) {
  CellMask edge({2, 2, 1}, 0);  // two cells sharing an edge
  edge.at(0, 0, 0) = 1;
  edge.at(1, 1, 0) = 1;
  EXPECT_FALSE(IsWellComposed(edge.dims, edge.cells));
  EXPECT_EQ(ComputeVoxelTopology(edge.dims, edge.cells, VoxelAdjacency::kFace), Topo(2, 0, 0));
  EXPECT_EQ(ComputeVoxelTopology(edge.dims, edge.cells, VoxelAdjacency::kVertex), Topo(1, 0, 0));
  PLIANT_EXPECT_INVALID_ARGUMENT(ComputeVoxelTopologyChenRong(edge.dims, edge.cells), "not well-composed");

  CellMask corner({2, 2, 2}, 0);  // two cells sharing a corner
  corner.at(0, 0, 0) = 1;
  corner.at(1, 1, 1) = 1;
  EXPECT_FALSE(IsWellComposed(corner.dims, corner.cells));
  EXPECT_EQ(ComputeVoxelTopology(corner.dims, corner.cells, VoxelAdjacency::kVertex), Topo(1, 0, 0));

  // A ring of four cells closed only through diagonal contacts: a loop for 26-adjacency only.
  CellMask diamond({3, 3, 1}, 0);
  diamond.at(1, 0, 0) = diamond.at(0, 1, 0) = diamond.at(2, 1, 0) = diamond.at(1, 2, 0) = 1;
  EXPECT_EQ(ComputeVoxelTopology(diamond.dims, diamond.cells, VoxelAdjacency::kFace), Topo(4, 0, 0));
  EXPECT_EQ(ComputeVoxelTopology(diamond.dims, diamond.cells, VoxelAdjacency::kVertex), Topo(1, 1, 0));

  // A cavity whose only way out is a corner: sealed for kVertex (6-connected background), open
  // for kFace (26-connected background).
  CellMask sealed({4, 4, 4}, 1);
  sealed.at(1, 1, 1) = sealed.at(2, 2, 2) = sealed.at(3, 3, 3) = 0;
  EXPECT_EQ(ComputeVoxelTopology(sealed.dims, sealed.cells, VoxelAdjacency::kVertex).voids, 2);
  EXPECT_EQ(ComputeVoxelTopology(sealed.dims, sealed.cells, VoxelAdjacency::kFace).voids, 0);
}

TEST(VoxelTopology, GridOverloadsReadNonZeroCells) {
  const grid::GridGeometry g(Eigen::Isometry3d::Identity(), 0.5, grid::GridIndex(5, 5, 5));
  grid::VoxelGrid<std::uint8_t> occupied(g, 7);
  for (int z = 0; z < 5; ++z) occupied.mutable_at({2, 2, z}) = 0;
  EXPECT_EQ(ComputeVoxelTopology(occupied), Topo(1, 1, 0));
  EXPECT_EQ(ComputeVoxelTopologyChenRong(occupied), Topo(1, 1, 0));
}

TEST(VoxelTopology, RejectsBadInput) {
  PLIANT_EXPECT_INVALID_ARGUMENT(ComputeVoxelTopology(Eigen::Vector3i(0, 2, 2), {}), "dimensions must be >= 1");
  PLIANT_EXPECT_INVALID_ARGUMENT(ComputeVoxelTopology(Eigen::Vector3i(2, 2, 2), std::vector<std::uint8_t>(7, 1)),
                                 "occupancy has 7 values, the box has 8 cells");
  PLIANT_EXPECT_INVALID_ARGUMENT(IsWellComposed(Eigen::Vector3i(2, 2, -1), {}), "IsWellComposed");
}

std::uint32_t Bit(int dx, int dy, int dz) { return 1u << ((dx + 1) + 3 * (dy + 1) + 9 * (dz + 1)); }

TEST(VoxelTopology, SimpleVoxels) {
  EXPECT_FALSE(IsSimpleVoxel(0));                             // an isolated voxel: removing it deletes a piece
  EXPECT_TRUE(IsSimpleVoxel(Bit(1, 0, 0)));                   // the tip of a stick
  EXPECT_FALSE(IsSimpleVoxel((1u << 27) - 1));                // an interior voxel: removing it makes a void
  EXPECT_FALSE(IsSimpleVoxel(Bit(-1, 0, 0) | Bit(1, 0, 0)));  // a bridge: removing it splits
  EXPECT_FALSE(IsSimpleVoxel(Bit(1, 1, 0)));                  // only a diagonal neighbour: 6-isolated
  // The floor of a pit (everything but the voxel above): removing it deepens the pit.
  EXPECT_TRUE(IsSimpleVoxel(((1u << 27) - 1) & ~Bit(0, 0, 1)));
  // A ring's voxel: all of the plane z = 0 except the opposite side's cell — removing it opens the ring.
  std::uint32_t ring = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      if (!(dx == 0 && dy == 0)) ring |= Bit(dx, dy, 0);
  EXPECT_FALSE(IsSimpleVoxel(ring));
}

// Removing a voxel that IsSimpleVoxel calls simple never changes the counts (random sets).
TEST(VoxelTopology, RemovingSimpleVoxelsKeepsTopology) {
  std::mt19937 rng(42);
  int simple = 0, not_simple = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    CellMask x({5, 5, 5});
    std::bernoulli_distribution bit(std::uniform_real_distribution<double>(0.3, 0.8)(rng));
    for (auto& c : x.cells) c = bit(rng);
    x.at(2, 2, 2) = 1;
    std::uint32_t mask = 0;
    for (int i = 0; i < 27; ++i)
      if (x.at(1 + i % 3, 1 + i / 3 % 3, 1 + i / 9)) mask |= 1u << i;
    const VoxelTopology before = ComputeVoxelTopology(x.dims, x.cells);
    x.at(2, 2, 2) = 0;
    const VoxelTopology after = ComputeVoxelTopology(x.dims, x.cells);
    if (IsSimpleVoxel(mask)) {
      ++simple;
      ASSERT_EQ(after, before) << "trial " << trial;
    } else {
      ++not_simple;
    }
  }
  EXPECT_GE(simple, 500);
  EXPECT_GE(not_simple, 500);
}

// The complement Y of X in a box one cell larger, taken with the other adjacency, satisfies
// (Alexander duality, with the ball outside the box removed): b0(Y) = b2(X) + 1, b1(Y) = b1(X),
// b2(Y) = b0(X). This checks the Euler method on sets that are not well-composed too.
CellMask Complement(const CellMask& x) {
  CellMask y(x.dims + Eigen::Vector3i::Constant(2), 1);
  for (int k = 0; k < x.dims.z(); ++k)
    for (int j = 0; j < x.dims.y(); ++j)
      for (int i = 0; i < x.dims.x(); ++i)
        y.at(i + 1, j + 1, k + 1) = !x.cells[static_cast<std::size_t>(i + x.dims.x() * (j + x.dims.y() * k))];
  return y;
}

TEST(VoxelTopology, RandomSetsAgreeAcrossMethods) {
  std::mt19937 rng(20170517);
  int well_composed = 0, with_holes = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 3 + trial % 3;
    const double density = std::uniform_real_distribution<double>(0.3, 0.9)(rng);
    CellMask x({n, n, n});
    std::bernoulli_distribution bit(density);
    for (auto& c : x.cells) c = bit(rng);
    const CellMask y = Complement(x);
    for (const VoxelAdjacency a : {VoxelAdjacency::kFace, VoxelAdjacency::kVertex}) {
      const VoxelAdjacency other = a == VoxelAdjacency::kFace ? VoxelAdjacency::kVertex : VoxelAdjacency::kFace;
      const VoxelTopology tx = ComputeVoxelTopology(x.dims, x.cells, a);
      const VoxelTopology ty = ComputeVoxelTopology(y.dims, y.cells, other);
      ASSERT_GE(tx.holes, 0) << "trial " << trial;
      if (tx.components == 0) continue;
      ASSERT_EQ(ty.components, tx.voids + 1) << "trial " << trial;
      ASSERT_EQ(ty.holes, tx.holes) << "trial " << trial;
      ASSERT_EQ(ty.voids, tx.components) << "trial " << trial;
    }
    if (!IsWellComposed(x.dims, x.cells)) continue;
    ++well_composed;
    const VoxelTopology face = ComputeVoxelTopology(x.dims, x.cells, VoxelAdjacency::kFace);
    with_holes += face.holes > 0 || face.voids > 0;
    ASSERT_EQ(ComputeVoxelTopology(x.dims, x.cells, VoxelAdjacency::kVertex), face) << "trial " << trial;
    ASSERT_EQ(ComputeVoxelTopologyChenRong(x.dims, x.cells), face) << "trial " << trial;
  }
  // The comparison with Chen–Rong must not be vacuous.
  EXPECT_GE(well_composed, 30);
  EXPECT_GE(with_holes, 3);
}

}  // namespace
}  // namespace pliant::deform
