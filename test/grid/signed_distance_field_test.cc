// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of SignedDistanceField and BuildSignedDistanceField: signs, known values, the cap,
/// and the trilinear gradient against finite differences (also in rotated grids).
#include <pliant/grid/signed_distance_field.h>

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include <pliant/core/random.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/occupancy_mask.h"

namespace pliant::grid {
namespace {

using Mask = VoxelGrid<std::uint8_t>;
using test::MatrixNear;

using test::Occupied;

// 10×4×3 grid of 0.1 m with cells x ∈ {lo, ..., hi − 1} occupied (a slab across y and z).
Mask Slab(int lo, int hi, const Eigen::Isometry3d& X_WG = Eigen::Isometry3d::Identity()) {
  Mask mask(GridGeometry(X_WG, 0.1, GridIndex(10, 4, 3)), 0);
  for (std::int64_t i = 0; i < mask.num_cells(); ++i) {
    const int x = mask.geometry().IndexOf(i).x();
    mask[i] = x >= lo && x < hi ? 1 : 0;
  }
  return mask;
}

// Random blobs: a few spheres of occupied cells.
Mask Blobs(const GridGeometry& g, core::Rng* rng) {
  Mask mask(g, 0);
  for (int b = 0; b < 4; ++b) {
    const Eigen::Vector3d c(rng->Uniform(0, g.dims().x()), rng->Uniform(0, g.dims().y()), rng->Uniform(0, g.dims().z()));
    const double r = rng->Uniform(1.0, 3.0);
    for (std::int64_t i = 0; i < mask.num_cells(); ++i)
      if ((g.IndexOf(i).cast<double>() - c).norm() < r) mask[i] = 1;
  }
  return mask;
}

// A point in G-cell units u (cell centres at integers + ½) kept at least 0.1 cell from every
// plane through cell centres, inside the centre lattice, where the interpolant is smooth.
Eigen::Vector3d SmoothPointInGrid(const GridGeometry& g, core::Rng* rng) {
  Eigen::Vector3d p_G;
  for (int a = 0; a < 3; ++a) {
    const int n = g.dims()[a];
    const double centre_coordinate = n == 1 ? rng->Uniform(-0.4, 0.4)
                                            : static_cast<double>(rng->UniformInt(0, n - 2)) + rng->Uniform(0.1, 0.9);
    p_G[a] = (centre_coordinate + 0.5) * g.resolution();
  }
  return p_G;
}

Eigen::Vector3d FiniteDifferenceGradient(const SignedDistanceField& sdf, const Eigen::Vector3d& p_W, double h) {
  Eigen::Vector3d fd;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(a) * h;
    fd[a] = (sdf.Value(p_W + e) - sdf.Value(p_W - e)) / (2 * h);
  }
  return fd;
}

TEST(SignedDistanceField, SlabValuesInMetres) {
  const SignedDistanceField sdf = BuildSignedDistanceField(Slab(4, 6), Occupied);
  const double expected[10] = {0.4, 0.3, 0.2, 0.1, -0.1, -0.1, 0.1, 0.2, 0.3, 0.4};
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 3; ++z) EXPECT_NEAR(sdf.CellValue(GridIndex(x, y, z)), expected[x], 1e-6) << x;
  const SignedDistanceField thick = BuildSignedDistanceField(Slab(2, 9), Occupied);
  EXPECT_NEAR(thick.CellValue(GridIndex(5, 1, 1)), -0.4, 1e-6);  // 4 cells to free cells 1 and 9
  EXPECT_NEAR(thick.CellValue(GridIndex(2, 0, 0)), -0.1, 1e-6);
  EXPECT_NEAR(thick.CellValue(GridIndex(0, 0, 0)), 0.2, 1e-6);
  EXPECT_NEAR(thick.CellValue(GridIndex(9, 3, 2)), 0.1, 1e-6);
}

TEST(SignedDistanceField, SignConventionAndZeroLevelSet) {
  core::Rng rng(5);
  const GridGeometry g(Eigen::Isometry3d::Identity(), 0.05, GridIndex(9, 8, 7));
  const Mask mask = Blobs(g, &rng);
  const SignedDistanceField sdf = BuildSignedDistanceField(mask, Occupied);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    if (mask[i]) EXPECT_LT(sdf.distances()[i], 0.0f);
    else EXPECT_GT(sdf.distances()[i], 0.0f);
  }
  // Between an occupied centre (−0.1) and a free centre (+0.1) of the slab the value is 0.
  const SignedDistanceField slab = BuildSignedDistanceField(Slab(4, 6), Occupied);
  EXPECT_NEAR(slab.Value(Eigen::Vector3d(0.4, 0.2, 0.15)), 0.0, 1e-7);
  EXPECT_NEAR(slab.Value(Eigen::Vector3d(0.375, 0.2, 0.15)), 0.05, 1e-7);
  EXPECT_NEAR(slab.Value(Eigen::Vector3d(0.5, 0.2, 0.15)), -0.1, 1e-7);  // inside the slab
}

TEST(SignedDistanceField, ValueAtCellCentresEqualsSample) {
  core::Rng rng(6);
  const GridGeometry g(test::RandomPose(&rng, Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Constant(1)), 0.05,
                       GridIndex(6, 7, 5));
  const SignedDistanceField sdf = BuildSignedDistanceField(Blobs(g, &rng), Occupied);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const GridIndex c = g.IndexOf(i);
    EXPECT_NEAR(sdf.Value(g.CellCenter(c)), sdf.CellValue(c), 1e-9);
  }
}

TEST(SignedDistanceField, CappedWhenNoMaterialOrNoFreeSpace) {
  const GridGeometry g(Eigen::Isometry3d::Identity(), 0.1, GridIndex(3, 4, 12));
  const double cap = std::sqrt(0.3 * 0.3 + 0.4 * 0.4 + 1.2 * 1.2) + 0.1;  // 1.4 m
  const SignedDistanceField empty = BuildSignedDistanceField(Mask(g, 0), Occupied);
  const SignedDistanceField full = BuildSignedDistanceField(Mask(g, 1), Occupied);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    EXPECT_NEAR(empty.distances()[i], cap, 1e-6);
    EXPECT_NEAR(full.distances()[i], -cap, 1e-6);
  }
  EXPECT_TRUE(std::isfinite(empty.Value(Eigen::Vector3d(5, 5, 5))));
  EXPECT_TRUE(MatrixNear(empty.Gradient(Eigen::Vector3d(0.15, 0.2, 0.6)), Eigen::Vector3d::Zero(), 0.0));
}

TEST(SignedDistanceField, GradientMatchesFiniteDifferences) {
  core::Rng rng(7);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::Isometry3d X_WG =
        trial == 0 ? Eigen::Isometry3d(Eigen::Isometry3d::Identity())
                   : test::RandomPose(&rng, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2));
    const GridGeometry g(X_WG, 0.04, GridIndex(11, 9, 8));
    const SignedDistanceField sdf = BuildSignedDistanceField(Blobs(g, &rng), Occupied);
    for (int q = 0; q < 200; ++q) {
      const Eigen::Vector3d p_W = X_WG * SmoothPointInGrid(g, &rng);
      const Eigen::Vector3d gradient = sdf.Gradient(p_W);
      const Eigen::Vector3d fd = FiniteDifferenceGradient(sdf, p_W, 1e-6 * g.resolution());
      EXPECT_TRUE(MatrixNear(gradient, fd, 1e-6 * std::max(1.0, gradient.norm()))) << "trial " << trial;
      double value;
      Eigen::Vector3d gradient2;
      sdf.ValueAndGradient(p_W, &value, &gradient2);
      EXPECT_EQ(value, sdf.Value(p_W));
      EXPECT_EQ(gradient2, gradient);
    }
  }
}

TEST(SignedDistanceField, SlabGradientPointsOutOfMaterial) {
  const SignedDistanceField sdf = BuildSignedDistanceField(Slab(4, 6), Occupied);
  // Left of the slab the distance falls towards it (−x side is free): gradient −1 along x.
  EXPECT_TRUE(MatrixNear(sdf.Gradient(Eigen::Vector3d(0.22, 0.17, 0.13)), Eigen::Vector3d(-1, 0, 0), 1e-5));
  EXPECT_TRUE(MatrixNear(sdf.Gradient(Eigen::Vector3d(0.78, 0.17, 0.13)), Eigen::Vector3d(1, 0, 0), 1e-5));
  // Between the two occupied centres the field is flat at −0.1.
  EXPECT_TRUE(MatrixNear(sdf.Gradient(Eigen::Vector3d(0.5, 0.17, 0.13)), Eigen::Vector3d(0, 0, 0), 1e-5));
  // Across the boundary between centres 3 and 4: slope −0.2 m over 0.1 m.
  EXPECT_TRUE(MatrixNear(sdf.Gradient(Eigen::Vector3d(0.39, 0.17, 0.13)), Eigen::Vector3d(-2, 0, 0), 1e-5));
}

TEST(SignedDistanceField, RotatedGridRotatesValueAndGradient) {
  core::Rng rng(8);
  const GridIndex dims(10, 8, 6);
  const Mask reference = Blobs(GridGeometry(Eigen::Isometry3d::Identity(), 0.05, dims), &rng);
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear() = test::AxisRotation(1.1, Eigen::Vector3d(0.3, 1.0, -0.4));
  X_WG.translation() = Eigen::Vector3d(0.5, -1.0, 2.0);
  Mask rotated(GridGeometry(X_WG, 0.05, dims), 0);
  for (std::int64_t i = 0; i < rotated.num_cells(); ++i) rotated[i] = reference[i];
  const SignedDistanceField a = BuildSignedDistanceField(reference, Occupied);
  const SignedDistanceField b = BuildSignedDistanceField(rotated, Occupied);
  for (int q = 0; q < 100; ++q) {
    const Eigen::Vector3d p_G = SmoothPointInGrid(a.geometry(), &rng);
    EXPECT_NEAR(b.Value(X_WG * p_G), a.Value(p_G), 1e-9);
    EXPECT_TRUE(MatrixNear(b.Gradient(X_WG * p_G), X_WG.linear() * a.Gradient(p_G), 1e-9));
  }
  // A rotation of 90° about z swaps the slab's gradient from +x to +y in the world.
  Eigen::Isometry3d Rz = Eigen::Isometry3d::Identity();
  Rz.linear() = test::AxisRotation(M_PI / 2, Eigen::Vector3d::UnitZ());
  const SignedDistanceField slab = BuildSignedDistanceField(Slab(4, 6, Rz), Occupied);
  EXPECT_TRUE(MatrixNear(slab.Gradient(Rz * Eigen::Vector3d(0.78, 0.17, 0.13)), Eigen::Vector3d(0, 1, 0), 1e-5));
}

TEST(SignedDistanceField, OneCellAxisHasZeroGradientComponent) {
  core::Rng rng(9);
  const GridGeometry g(Eigen::Isometry3d::Identity(), 0.1, GridIndex(8, 7, 1));
  const SignedDistanceField sdf = BuildSignedDistanceField(Blobs(g, &rng), Occupied);
  for (int q = 0; q < 50; ++q) {
    Eigen::Vector3d p = SmoothPointInGrid(g, &rng);
    const Eigen::Vector3d gradient = sdf.Gradient(p);
    EXPECT_EQ(gradient.z(), 0.0);
    const double v = sdf.Value(p);
    p.z() += 0.37;  // any height: a 1-cell axis is constant
    EXPECT_EQ(sdf.Value(p), v);
    EXPECT_TRUE(MatrixNear(FiniteDifferenceGradient(sdf, p, 1e-7), gradient, 1e-6 * std::max(1.0, gradient.norm())));
  }
}

TEST(SignedDistanceField, OutsideTheCentreLatticeIsHeldConstant) {
  const SignedDistanceField sdf = BuildSignedDistanceField(Slab(4, 6), Occupied);
  // Beyond the last centre along x (x > 0.95) the boundary value 0.4 is held: zero x gradient.
  EXPECT_NEAR(sdf.Value(Eigen::Vector3d(0.98, 0.17, 0.13)), 0.4, 1e-6);
  EXPECT_NEAR(sdf.Value(Eigen::Vector3d(3.0, 0.17, 0.13)), 0.4, 1e-6);
  EXPECT_NEAR(sdf.Value(Eigen::Vector3d(-2.0, 0.17, 0.13)), 0.4, 1e-6);
  EXPECT_EQ(sdf.Gradient(Eigen::Vector3d(3.0, 0.17, 0.13)).x(), 0.0);
  EXPECT_EQ(sdf.Gradient(Eigen::Vector3d(0.22, -5.0, 9.0)).y(), 0.0);
}

TEST(SignedDistanceField, ThreadsGiveTheSameField) {
  core::Rng rng(10);
  const GridGeometry g(Eigen::Isometry3d::Identity(), 0.05, GridIndex(13, 11, 9));
  const Mask mask = Blobs(g, &rng);
  SdfParams two;
  two.num_threads = 2;
  EXPECT_EQ(BuildSignedDistanceField(mask, Occupied).distances().values(),
            BuildSignedDistanceField(mask, Occupied, two).distances().values());
}

TEST(SignedDistanceField, RespectsTheMemoryCap) {
  SdfParams small;
  small.max_bytes = 100;  // 120 floats need 480 bytes
  PLIANT_EXPECT_INVALID_ARGUMENT(BuildSignedDistanceField(Slab(4, 6), Occupied, small), "memory cap of 100 bytes");
}

}  // namespace
}  // namespace pliant::grid
