// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of PointBody: construction checks, FromShapes lattices, FromGrid, radius.
#include <pliant/deform/point_body.h>

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/non_finite.h"
#include "support/test_scenes.h"

namespace pliant::deform {
namespace {

using test::MatrixNear;

using test::kNaN;
const DeformationVoxel kShell{0.5f, 1.0f, 0};
const DeformationVoxel kCore{0.0f, 2.0f, 0};

MaterialShape CubeShape(double side, const DeformationVoxel& m) {
  MaterialShape s;
  s.name = "cube";
  s.size = Eigen::Vector3d::Constant(side);
  s.material = m;
  return s;
}

TEST(PointBody, StoresPointsAndMaterials) {
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {0.1, -0.2, 0.3}, {-1, 2, -2}};
  const PointBody body(points, {kShell, kCore, DeformationVoxel::Empty()});
  ASSERT_EQ(body.size(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(MatrixNear(body.point(i), points[static_cast<std::size_t>(i)], 1e-7));
    EXPECT_EQ(body.x()[i], static_cast<float>(points[static_cast<std::size_t>(i)].x()));
    EXPECT_EQ(body.y()[i], static_cast<float>(points[static_cast<std::size_t>(i)].y()));
    EXPECT_EQ(body.z()[i], static_cast<float>(points[static_cast<std::size_t>(i)].z()));
    EXPECT_EQ(body.deformability()[i], body.material(i).deformability);
    EXPECT_EQ(body.sensitivity()[i], body.material(i).sensitivity);
  }
  EXPECT_EQ(body.material(1), kCore);
  EXPECT_DOUBLE_EQ(body.radius(), 3.0);
}

TEST(PointBody, RejectsBadInput) {
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody({}, {}), "a body needs at least one point");
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {kShell, kShell}),
                                 "3 points but 2 materials");
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody({{0, 0, 0}, {kNaN, 0, 0}}, {kShell, kShell}), "point 1 is not finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      PointBody({{0, 0, 0}, {0, std::numeric_limits<double>::infinity(), 0}}, {kShell, kShell}), "point 1 is not finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {kShell, kShell, {-0.5f, 1.0f, 0}}),
                                 "PointBody: point 2: deformability must be in [0, 1], got -0.5");
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody({{0, 0, 0}}, {{0.5f, std::numeric_limits<float>::quiet_NaN(), 0}}),
                                 "PointBody: point 0: sensitivity must be >= 0");
}

TEST(PointBody, FromShapesCubeLattice) {
  // A 0.1 m cube at 0.02 m: lattice points k · 0.02 with |k| <= 2, i.e. 5 × 5 × 5.
  const PointBody body = PointBody::FromShapes({CubeShape(0.1, kShell), CubeShape(0.02, kCore)}, 0.02);
  ASSERT_EQ(body.size(), 125);
  int core = 0;
  for (int i = 0; i < body.size(); ++i) {
    const Eigen::Vector3d p = body.point(i);
    const Eigen::Vector3d k = p / 0.02;
    EXPECT_TRUE(MatrixNear(k, k.array().round().matrix(), 1e-5)) << "not on the lattice: " << p.transpose();
    EXPECT_LE(k.cwiseAbs().maxCoeff(), 2.0 + 1e-5);
    if (p.norm() < 1e-6) {
      EXPECT_EQ(body.material(i), kCore);
      ++core;
    } else {
      EXPECT_EQ(body.material(i), kShell) << p.transpose();
    }
  }
  EXPECT_EQ(core, 1);
  EXPECT_NEAR(body.radius(), std::sqrt(3.0) * 0.04, 1e-6);
}

TEST(PointBody, CubeWallSceneBodies) {
  const test::TestScene deformable = test::CubeWall(false);
  ASSERT_EQ(deformable.body->size(), 125);
  int rigid_points = 0;
  for (int i = 0; i < deformable.body->size(); ++i) rigid_points += deformable.body->material(i).is_rigid() ? 1 : 0;
  EXPECT_EQ(rigid_points, 1);
  const test::TestScene rigid = test::CubeWall(true);
  ASSERT_EQ(rigid.body->size(), 125);
  for (int i = 0; i < rigid.body->size(); ++i) EXPECT_EQ(rigid.body->material(i), (DeformationVoxel{0.0f, 1.0f, 0}));
}

TEST(PointBody, FromShapesIncludeEmptyKeepsTheWholeLattice) {
  PointBodySamplingParams params;
  params.include_empty = true;
  // The shapes' bounds ±0.05 m give lattice cells −3..3 (7 per axis).
  const PointBody body = PointBody::FromShapes({CubeShape(0.1, kShell)}, 0.02, params);
  ASSERT_EQ(body.size(), 7 * 7 * 7);
  int empty = 0;
  for (int i = 0; i < body.size(); ++i) empty += body.material(i) == DeformationVoxel::Empty() ? 1 : 0;
  EXPECT_EQ(empty, 343 - 125);
}

TEST(PointBody, FromShapesExplicitLatticeRange) {
  // The triple-wall puck: lattice −5..3 × −5..3 × −1..1 with empty points kept.
  const test::TestScene scene = test::TripleWall(1);
  const PointBody& body = *scene.body;
  ASSERT_EQ(body.size(), 9 * 9 * 3);
  // Filled: i² + j² <= 4.5² over i, j ∈ [−5, 3] — 8 + 2·8 + 2·8 + 2·7 + 5 = 59 per layer.
  int filled = 0;
  for (int p = 0; p < body.size(); ++p) {
    const Eigen::Vector3d k = body.point(p) / 0.008;
    EXPECT_GE(k.minCoeff(), -5 - 1e-4);
    EXPECT_LE(k.head<2>().maxCoeff(), 3 + 1e-4);
    EXPECT_LE(std::abs(k.z()), 1 + 1e-4);
    const bool inside = k.head<2>().squaredNorm() <= 4.5 * 4.5;
    EXPECT_EQ(body.material(p).is_material(), inside) << k.transpose();
    filled += body.material(p).is_material() ? 1 : 0;
  }
  EXPECT_EQ(filled, 59 * 3);
  // A range alone (no shapes) gives an all-empty lattice, which is allowed with include_empty.
  PointBodySamplingParams params;
  params.use_lattice_range = true;
  params.include_empty = true;
  params.lattice_min = Eigen::Vector3i(0, 0, 0);
  params.lattice_max = Eigen::Vector3i(1, 2, 0);
  const PointBody lattice = PointBody::FromShapes({}, 0.5, params);
  ASSERT_EQ(lattice.size(), 6);
  EXPECT_TRUE(MatrixNear(lattice.point(5), Eigen::Vector3d(0.5, 1.0, 0.0), 1e-7));
}

TEST(PointBody, FromShapesRejectsBadInput) {
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromShapes({CubeShape(0.1, kShell)}, 0.0),
                                 "resolution must be finite and > 0, got 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromShapes({CubeShape(0.1, kShell)}, kNaN), "got nan");
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromShapes({CubeShape(0.1, kShell)}, -0.01), "got -0.01");
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromShapes({}, 0.01), "no shapes and no lattice range");
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromShapes({CubeShape(-0.1, kShell)}, 0.01), "box size must be finite");
  PointBodySamplingParams reversed;
  reversed.use_lattice_range = true;
  reversed.lattice_min = Eigen::Vector3i(0, 3, 0);
  reversed.lattice_max = Eigen::Vector3i(1, 2, 0);
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromShapes({CubeShape(0.1, kShell)}, 0.01, reversed), "empty lattice range");
  // Only empty material and no include_empty: no point.
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromShapes({CubeShape(0.1, DeformationVoxel::Empty())}, 0.02),
                                 "no material cells");
  // A lattice too fine for the cell limit is refused, not allocated.
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromShapes({CubeShape(1.0, kShell)}, 1e-4), "exceeds the limit");
}

TEST(PointBody, FromGrid) {
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
  X_BG.translation() = Eigen::Vector3d(-0.15, -0.15, -0.05);
  grid::VoxelGrid<DeformationVoxel> g(grid::GridGeometry(X_BG, 0.1, grid::GridIndex(3, 3, 1)), DeformationVoxel::Empty());
  g.mutable_at(grid::GridIndex(1, 1, 0)) = kCore;
  g.mutable_at(grid::GridIndex(2, 0, 0)) = kShell;
  g.mutable_at(grid::GridIndex(0, 2, 0)) = {1.0f, 0.0f, 5};  // empty space (D 1, S 0): no point
  const PointBody body = PointBody::FromGrid(g);
  ASSERT_EQ(body.size(), 2);
  EXPECT_TRUE(MatrixNear(body.point(0), Eigen::Vector3d(0.1, -0.1, 0.0), 1e-7));  // cell (2,0,0) first
  EXPECT_EQ(body.material(0), kShell);
  EXPECT_TRUE(MatrixNear(body.point(1), Eigen::Vector3d(0.0, 0.0, 0.0), 1e-7));
  EXPECT_EQ(body.material(1), kCore);
  EXPECT_NEAR(body.radius(), std::sqrt(0.02), 1e-7);
  const PointBody all = PointBody::FromGrid(g, true);
  EXPECT_EQ(all.size(), 9);
  EXPECT_EQ(all.material(6), (DeformationVoxel{1.0f, 0.0f, 5}));
  grid::VoxelGrid<DeformationVoxel> empty(g.geometry(), DeformationVoxel::Empty());
  PLIANT_EXPECT_INVALID_ARGUMENT(PointBody::FromGrid(empty), "the body grid has no material cells");
}

}  // namespace
}  // namespace pliant::deform
