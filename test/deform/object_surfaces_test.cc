// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of ObjectSurfaces: carving by probe points, surfaces, the puncture test, copies, inputs.
#include <pliant/deform/object_surfaces.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace pliant::deform {
namespace {

using grid::GridIndex;
using Env = grid::VoxelGrid<DeformationVoxel>;

constexpr double kRes = 0.01;
const DeformationVoxel kSoftObject{0.5f, 1.0f, 1};

std::shared_ptr<Env> MakeEnv(int n = 12) {
  return std::make_shared<Env>(grid::GridGeometry(Eigen::Isometry3d::Identity(), kRes, GridIndex(n, n, n)),
                               DeformationVoxel::Empty());
}
void Fill(Env& env, const GridIndex& lo, const GridIndex& hi, const DeformationVoxel& v) {  // inclusive
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) env.mutable_at({x, y, z}) = v;
}
Eigen::Vector3d Centre(int x, int y, int z) { return (Eigen::Vector3d(x, y, z).array() + 0.5).matrix() * kRes; }

// Probe points every half cell along z through the centre of column (x, y), covering the cells
// z_top down to z_bottom.
std::vector<Eigen::Vector3d> Column(int x, int y, int z_top, int z_bottom) {
  std::vector<Eigen::Vector3d> points;
  for (double z = z_top + 0.5; z >= z_bottom + 0.5; z -= 0.5)
    points.emplace_back((x + 0.5) * kRes, (y + 0.5) * kRes, z * kRes);
  return points;
}

// A soft 8×8×8 block (cells 2..9) in a 12³ grid.
std::shared_ptr<Env> SoftBlock() {
  auto env = MakeEnv();
  Fill(*env, {2, 2, 2}, {9, 9, 9}, kSoftObject);
  return env;
}

TEST(ObjectSurfaces, IntactBlockHasItsShellAsSurface) {
  const ObjectSurfaces s(SoftBlock());
  EXPECT_EQ(s.object_ids(), std::vector<std::uint32_t>{1});
  EXPECT_EQ(s.SurfaceVoxels(1).size(), 8u * 8u * 8u - 6u * 6u * 6u);
  EXPECT_FALSE(s.Punctured());
  EXPECT_TRUE(s.CarvedObjects().empty());
  EXPECT_EQ(s.Object(1).intact, (VoxelTopology{1, 0, 0}));
}

TEST(ObjectSurfaces, ProbePartwayIntoSoftBlockIsNoPuncture) {
  ObjectSurfaces s(SoftBlock());
  s.Carve(Column(5, 5, 11, 5));  // starts above the block, stops in its middle
  EXPECT_FALSE(s.Punctured());
  const std::vector<std::int64_t> removed = s.RemovedVoxels(1);
  ASSERT_EQ(removed.size(), 5u);  // cells z = 9 .. 5
  const grid::GridGeometry& g = s.environment().geometry();
  const std::vector<std::int64_t> surface = s.SurfaceVoxels(1);
  for (const std::int64_t r : removed) EXPECT_FALSE(std::binary_search(surface.begin(), surface.end(), r));
  // The pit's walls and floor are surface now, deep inside the block.
  EXPECT_TRUE(std::binary_search(surface.begin(), surface.end(), g.LinearIndex({5, 5, 4})));
  EXPECT_TRUE(std::binary_search(surface.begin(), surface.end(), g.LinearIndex({4, 5, 6})));
  const ObjectPuncture p = s.Object(1);
  EXPECT_EQ(p.carved, (VoxelTopology{1, 0, 0}));
  EXPECT_EQ(p.removed_voxels, 5);
  EXPECT_FALSE(p.punctured());
  // The environment grid itself is untouched.
  EXPECT_EQ(s.environment().at({5, 5, 5}), kSoftObject);
}

TEST(ObjectSurfaces, CarvingStraightThroughIsOneHole) {
  ObjectSurfaces s(SoftBlock());
  s.Carve(Column(5, 5, 11, 0));
  EXPECT_TRUE(s.Punctured());
  const std::vector<ObjectPuncture> carved = s.CarvedObjects();
  ASSERT_EQ(carved.size(), 1u);
  EXPECT_EQ(carved[0].object_id, 1u);
  EXPECT_EQ(carved[0].carved, (VoxelTopology{1, 1, 0}));
  EXPECT_TRUE(carved[0].punctured());
}

// A tilted probe rasterised from points leaves cells that touch only at corners. With a
// 6-connected object (26-connected background) that pit still opens to the outside: no false
// cavity, and carving all the way through is still a tunnel.
TEST(ObjectSurfaces, CornerConnectedCarvingIsAPitOrATunnel) {
  ObjectSurfaces pit(SoftBlock());
  pit.Carve({Centre(5, 5, 9), Centre(6, 6, 8), Centre(7, 7, 7)});
  EXPECT_FALSE(pit.Punctured());
  ObjectSurfaces through(SoftBlock());
  std::vector<Eigen::Vector3d> diagonal;
  for (int k = 0; k < 8; ++k) diagonal.push_back(Centre(2 + k, 2 + k, 9 - k));
  through.Carve(diagonal);
  EXPECT_TRUE(through.Punctured());
  EXPECT_EQ(through.Object(1).carved.holes, 1);
}

TEST(ObjectSurfaces, CuttingABlockInTwoIsAPuncture) {
  ObjectSurfaces s(SoftBlock());
  std::vector<Eigen::Vector3d> blade;
  for (int y = 2; y <= 9; ++y)
    for (int z = 2; z <= 9; ++z) blade.push_back(Centre(5, y, z));
  s.Carve(blade);
  EXPECT_TRUE(s.Punctured());
  EXPECT_EQ(s.Object(1).carved, (VoxelTopology{2, 0, 0}));
}

// A closed pocket cannot be carved from outside: a probe reaching it must cross the wall, and the
// moment it does the cavity joins the outside — the void disappears, which is a topology change:
// the wall of a hollow organ has been pierced. Stopping inside the wall is fine.
TEST(ObjectSurfaces, PiercingAHollowObjectsWallOpensItsVoid) {
  auto env = SoftBlock();
  Fill(*env, {4, 4, 4}, {7, 7, 7}, DeformationVoxel::Empty());
  const auto shared_env = std::shared_ptr<const Env>(env);
  ObjectSurfaces s(shared_env);
  EXPECT_EQ(s.Object(1).intact, (VoxelTopology{1, 0, 1}));
  EXPECT_FALSE(s.Punctured());
  s.Carve(Column(5, 5, 11, 9));  // into the wall only
  EXPECT_FALSE(s.Punctured());
  s.Carve(Column(5, 5, 9, 8));  // through the wall's last layer
  EXPECT_TRUE(s.Punctured());
  EXPECT_EQ(s.Object(1).carved, (VoxelTopology{1, 0, 0}));
  // Probe points in the cavity are empty space and carve nothing.
  EXPECT_EQ(s.RemovedVoxels(1).size(), 2u);
}

TEST(ObjectSurfaces, ObjectWithAHoleIsNotPuncturedByItsOwnShape) {
  auto env = SoftBlock();
  Fill(*env, {5, 5, 2}, {5, 5, 9}, DeformationVoxel::Empty());  // a ring-shaped object
  ObjectSurfaces s(env);
  EXPECT_EQ(s.Object(1).intact.holes, 1);
  s.Carve(Column(3, 3, 11, 6));
  EXPECT_FALSE(s.Punctured());
  s.Carve(Column(3, 3, 6, 0));
  EXPECT_TRUE(s.Punctured());
  EXPECT_EQ(s.Object(1).carved.holes, 2);
}

TEST(ObjectSurfaces, OnlyCarvedObjectsAreEvaluatedAndRigidOnesAreNotTracked) {
  auto env = MakeEnv(20);
  Fill(*env, {1, 1, 1}, {6, 6, 6}, kSoftObject);
  Fill(*env, {8, 1, 1}, {13, 6, 6}, DeformationVoxel{0.2f, 3.0f, 7});
  Fill(*env, {15, 1, 1}, {18, 6, 6}, DeformationVoxel::Rigid(1.0f, 9));
  ObjectSurfaces s(env);
  EXPECT_EQ(s.object_ids(), (std::vector<std::uint32_t>{1, 7}));
  std::vector<Eigen::Vector3d> points = Column(10, 3, 19, 0);
  const std::vector<Eigen::Vector3d> rigid = Column(16, 3, 19, 0);
  points.insert(points.end(), rigid.begin(), rigid.end());
  s.Carve(points);
  const std::vector<ObjectPuncture> carved = s.CarvedObjects();
  ASSERT_EQ(carved.size(), 1u);
  EXPECT_EQ(carved[0].object_id, 7u);
  EXPECT_TRUE(s.Punctured());
  EXPECT_FALSE(s.Object(1).punctured());
  EXPECT_TRUE(s.RemovedVoxels(1).empty());
  PLIANT_EXPECT_INVALID_ARGUMENT(s.Object(9), "object id 9 is not a trackable object");
  PLIANT_EXPECT_INVALID_ARGUMENT(s.SurfaceVoxels(0), "object id 0");
}

TEST(ObjectSurfaces, CopiesCarveIndependently) {
  ObjectSurfaces parent(SoftBlock());
  parent.Carve(Column(5, 5, 11, 6));
  parent.UpdateTopology();
  ObjectSurfaces child = parent;
  child.Carve(Column(5, 5, 6, 0));
  EXPECT_TRUE(child.Punctured());
  EXPECT_FALSE(parent.Punctured());
  EXPECT_EQ(parent.RemovedVoxels(1).size(), 4u);
  EXPECT_EQ(child.RemovedVoxels(1).size(), 8u);
  ObjectSurfaces sibling = parent;
  sibling.Carve(Column(3, 3, 11, 8));
  EXPECT_FALSE(sibling.Punctured());
  EXPECT_EQ(&sibling.environment(), &parent.environment());  // shared, not copied
}

TEST(ObjectSurfaces, CarvesWithAPosedPointBody) {
  std::vector<Eigen::Vector3d> points_B;
  for (int i = 0; i < 30; ++i) points_B.emplace_back(0, 0, -0.005 * i);  // a 15 cm needle along −z
  const PointBody probe(points_B, std::vector<DeformationVoxel>(points_B.size(), DeformationVoxel::Rigid(0.0f)));
  ObjectSurfaces s(SoftBlock());
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Centre(5, 5, 11);
  ObjectSurfaces partway = s;
  X_WB.translation().z() = 0.155;  // tip reaches z = 0.01: through the block (cells 2..9 = 0.02..0.10)
  s.Carve(probe, X_WB);
  EXPECT_TRUE(s.Punctured());
  X_WB.translation().z() = 0.20;  // tip at z = 0.055: halfway
  partway.Carve(probe, X_WB);
  EXPECT_FALSE(partway.Punctured());
  EXPECT_FALSE(partway.RemovedVoxels(1).empty());
}

// The simple-point fast path must give what the full Euler pass gives: random tilted probes pushed
// step by step into a block with a cavity, each step a copy of the last, as in a planner tree.
TEST(ObjectSurfaces, FastPathAgreesWithFullComputation) {
  auto env = MakeEnv(14);
  Fill(*env, {2, 2, 2}, {11, 11, 11}, kSoftObject);
  Fill(*env, {6, 6, 5}, {7, 7, 6}, DeformationVoxel::Empty());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int punctured = 0, intact = 0;
  for (int trial = 0; trial < 60; ++trial) {
    ObjectSurfaces fast(env, true), full(env, false);
    const Eigen::Vector3d entry(u(rng) * 0.03 + 0.07, u(rng) * 0.03 + 0.07, 0.125);
    const Eigen::Vector3d direction = Eigen::Vector3d(u(rng) * 0.6, u(rng) * 0.6, -1.0).normalized();
    const double radius = trial % 3 == 0 ? 0.0 : 0.006;
    for (int step = 1; step <= 14; ++step) {
      std::vector<Eigen::Vector3d> points;
      const Eigen::Vector3d tip = entry + direction * (step * kRes);
      for (double t = 0; t <= step * kRes; t += kRes / 2)
        for (int k = 0; k < (radius > 0 ? 9 : 1); ++k) {
          const double angle = k * 0.7;
          const Eigen::Vector3d offset =
              radius * (k == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(std::cos(angle), std::sin(angle), 0));
          points.push_back(tip - direction * t + offset);
        }
      ObjectSurfaces fast_child = fast, full_child = full;
      fast_child.Carve(points);
      full_child.Carve(points);
      if (step % 2 == 0) fast_child.UpdateTopology();
      ASSERT_EQ(fast_child.Object(1).carved, full_child.Object(1).carved) << "trial " << trial << " step " << step;
      ASSERT_EQ(fast_child.Punctured(), full_child.Punctured());
      (full_child.Punctured() ? punctured : intact) += 1;
      fast = fast_child;
      full = full_child;
    }
  }
  EXPECT_GT(punctured, 50);
  EXPECT_GT(intact, 50);
}

TEST(ObjectSurfaces, BorderCellsAreSurface) {
  auto env = MakeEnv(4);
  Fill(*env, {0, 0, 0}, {3, 3, 3}, kSoftObject);
  const ObjectSurfaces s(env);
  EXPECT_EQ(s.SurfaceVoxels(1).size(), 64u - 8u);
}

TEST(ObjectSurfaces, RejectsBadInput) {
  PLIANT_EXPECT_INVALID_ARGUMENT(ObjectSurfaces(nullptr), "environment grid is null");
  ObjectSurfaces s(SoftBlock());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PLIANT_EXPECT_INVALID_ARGUMENT(s.Carve({Centre(5, 5, 9), Eigen::Vector3d(0.05, nan, 0.05)}), "point 1 is not finite");
  EXPECT_TRUE(s.RemovedVoxels(1).empty());  // nothing carved by a rejected call
  const PointBody probe({Eigen::Vector3d::Zero()}, {DeformationVoxel::Rigid()});
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation().x() = std::numeric_limits<double>::infinity();
  PLIANT_EXPECT_INVALID_ARGUMENT(s.Carve(probe, X_WB), "pose X_WB is not finite");
  // Points outside the grid carve nothing and are not an error.
  s.Carve({Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(5, 5, 5)});
  EXPECT_TRUE(s.CarvedObjects().empty());
}

}  // namespace
}  // namespace pliant::deform
