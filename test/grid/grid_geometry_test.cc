// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of GridGeometry: validation, index arithmetic, world/index conversion.
#include <pliant/grid/grid_geometry.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/non_finite.h"

namespace pliant::grid {
namespace {

using test::MatrixNear;

using test::kInf;
using test::kNaN;

Eigen::Isometry3d RotatedPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = test::AxisRotation(0.7, Eigen::Vector3d(1, -2, 0.5));
  X.translation() = Eigen::Vector3d(-0.3, 1.25, 4.0);
  return X;
}

TEST(GridGeometry, Accessors) {
  const GridGeometry g(Eigen::Isometry3d::Identity(), 0.25, GridIndex(4, 5, 6));
  EXPECT_EQ(g.num_cells(), 120);
  EXPECT_EQ(g.dims(), GridIndex(4, 5, 6));
  EXPECT_EQ(g.resolution(), 0.25);
  EXPECT_TRUE(MatrixNear(g.extent(), Eigen::Vector3d(1.0, 1.25, 1.5), 0.0));
  const GridGeometry r(RotatedPose(), 0.1, GridIndex(2, 3, 4));
  EXPECT_TRUE(MatrixNear((r.X_WG() * r.X_GW()).matrix(), Eigen::Matrix4d::Identity(), 1e-12));
}

TEST(GridGeometry, RejectsBadResolution) {
  const GridIndex dims(2, 2, 2);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, 0.0, dims), "resolution must be finite and > 0, got 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, -0.1, dims), "resolution must be finite and > 0, got -0.1");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, kNaN, dims), "resolution must be finite and > 0, got nan");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, kInf, dims), "resolution must be finite and > 0, got inf");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, 1e-12, dims), "below 1 nm");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, std::numeric_limits<double>::denorm_min(), dims), "below 1 nm");
}

TEST(GridGeometry, RejectsBadDimensions) {
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, 1.0, GridIndex(0, 3, 3)), "every dimension must be >= 1, got (0, 3, 3)");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, 1.0, GridIndex(3, -2, 3)), "got (3, -2, 3)");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, 1.0, GridIndex(3, 3, 0)), "got (3, 3, 0)");
}

TEST(GridGeometry, RejectsCellCountsAboveTheLimit) {
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  const int kMax = std::numeric_limits<int>::max();
  // kMax³ overflows int64 (the overflow path); 2^31 and 2^33 do not (the limit path).
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, 1.0, GridIndex(kMax, kMax, kMax)), "exceeds the limit of 2147483647");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, 1.0, GridIndex(65536, 32768, 1)),
                                 "65536 x 32768 x 1 cells exceeds the limit");
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(I, 1.0, GridIndex(2048, 2048, 2048)), "exceeds the limit");
  // Exactly at the limit is allowed (no storage is allocated by a geometry).
  const GridGeometry at_limit(I, 1.0, GridIndex(kMax, 1, 1));
  EXPECT_EQ(at_limit.num_cells(), GridGeometry::kMaxCells);
}

TEST(GridGeometry, RejectsNonRigidOrNonFinitePoses) {
  const GridIndex dims(2, 2, 2);
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 2.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(scaled, 1.0, dims), "not a proper rotation");
  Eigen::Isometry3d reflected = Eigen::Isometry3d::Identity();
  reflected.linear()(2, 2) = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(reflected, 1.0, dims), "not a proper rotation");
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.1;
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(sheared, 1.0, dims), "not a proper rotation");
  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose.translation().x() = kNaN;
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(nan_pose, 1.0, dims), "non-finite");
  Eigen::Isometry3d inf_pose = Eigen::Isometry3d::Identity();
  inf_pose.linear()(1, 1) = kInf;
  PLIANT_EXPECT_INVALID_ARGUMENT(GridGeometry(inf_pose, 1.0, dims), "non-finite");
}

TEST(GridGeometry, LinearIndexIsXFastest) {
  const GridGeometry g(Eigen::Isometry3d::Identity(), 1.0, GridIndex(4, 5, 6));
  EXPECT_EQ(g.LinearIndex(GridIndex(0, 0, 0)), 0);
  EXPECT_EQ(g.LinearIndex(GridIndex(1, 0, 0)), 1);
  EXPECT_EQ(g.LinearIndex(GridIndex(0, 1, 0)), 4);
  EXPECT_EQ(g.LinearIndex(GridIndex(0, 0, 1)), 20);
  EXPECT_EQ(g.LinearIndex(GridIndex(1, 2, 3)), 1 + 4 * (2 + 5 * 3));
  EXPECT_EQ(g.LinearIndex(GridIndex(3, 4, 5)), 119);
}

TEST(GridGeometry, LinearIndexAndIndexOfRoundTrip) {
  for (const GridIndex& dims : {GridIndex(4, 5, 6), GridIndex(1, 7, 5), GridIndex(9, 1, 1), GridIndex(1, 1, 1)}) {
    const GridGeometry g(Eigen::Isometry3d::Identity(), 1.0, dims);
    std::int64_t expected = 0;
    for (int k = 0; k < dims.z(); ++k)
      for (int j = 0; j < dims.y(); ++j)
        for (int i = 0; i < dims.x(); ++i, ++expected) {
          const GridIndex c(i, j, k);
          ASSERT_EQ(g.LinearIndex(c), expected);
          ASSERT_EQ(g.IndexOf(expected), c);
        }
    EXPECT_EQ(expected, g.num_cells());
  }
}

TEST(GridGeometry, LinearIndexOfLargeGridsUses64Bits) {
  const GridGeometry g(Eigen::Isometry3d::Identity(), 1.0, GridIndex(2000, 1000, 1000));
  const GridIndex last(1999, 999, 999);
  EXPECT_EQ(g.LinearIndex(last), 1999999999);
  EXPECT_EQ(g.IndexOf(1999999999), last);
}

TEST(GridGeometry, Contains) {
  const GridGeometry g(Eigen::Isometry3d::Identity(), 1.0, GridIndex(3, 4, 5));
  EXPECT_TRUE(g.Contains(GridIndex(0, 0, 0)));
  EXPECT_TRUE(g.Contains(GridIndex(2, 3, 4)));
  EXPECT_FALSE(g.Contains(GridIndex(3, 0, 0)));
  EXPECT_FALSE(g.Contains(GridIndex(0, 4, 0)));
  EXPECT_FALSE(g.Contains(GridIndex(0, 0, 5)));
  EXPECT_FALSE(g.Contains(GridIndex(-1, 0, 0)));
  EXPECT_FALSE(g.Contains(GridIndex(0, 0, -1)));
}

TEST(GridGeometry, CellCentresInAnAxisAlignedGrid) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(1.0, -2.0, 0.5);
  const GridGeometry g(X, 0.5, GridIndex(4, 4, 4));
  EXPECT_TRUE(MatrixNear(g.CellCenter(GridIndex(0, 0, 0)), Eigen::Vector3d(1.25, -1.75, 0.75), 0.0));
  EXPECT_TRUE(MatrixNear(g.CellCenter(GridIndex(3, 1, 2)), Eigen::Vector3d(2.75, -1.25, 1.75), 0.0));
  EXPECT_TRUE(MatrixNear(g.CellCenterInGrid(GridIndex(3, 1, 2)), Eigen::Vector3d(1.75, 0.75, 1.25), 0.0));
  // Indices outside the grid still have a centre.
  EXPECT_TRUE(MatrixNear(g.CellCenter(GridIndex(-1, 0, 0)), Eigen::Vector3d(0.75, -1.75, 0.75), 0.0));
}

TEST(GridGeometry, CellCentresInARotatedGrid) {
  // 90° about z: grid x runs along world y, grid y along world −x.
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = test::AxisRotation(M_PI / 2, Eigen::Vector3d::UnitZ());
  X.translation() = Eigen::Vector3d(10, 20, 30);
  const GridGeometry g(X, 2.0, GridIndex(3, 3, 3));
  EXPECT_TRUE(MatrixNear(g.CellCenter(GridIndex(0, 0, 0)), Eigen::Vector3d(9, 21, 31), 1e-12));
  EXPECT_TRUE(MatrixNear(g.CellCenter(GridIndex(1, 0, 0)), Eigen::Vector3d(9, 23, 31), 1e-12));
  EXPECT_TRUE(MatrixNear(g.CellCenter(GridIndex(0, 2, 1)), Eigen::Vector3d(5, 21, 33), 1e-12));
  ASSERT_TRUE(g.WorldToIndex(Eigen::Vector3d(5.2, 21.9, 33.1)).has_value());
  EXPECT_EQ(*g.WorldToIndex(Eigen::Vector3d(5.2, 21.9, 33.1)), GridIndex(0, 2, 1));
  // World points on the "wrong" side of the rotated grid are outside.
  EXPECT_FALSE(g.WorldToIndex(Eigen::Vector3d(11, 21, 31)).has_value());
}

TEST(GridGeometry, WorldToIndexRoundTripsCellCentresAndInteriorPoints) {
  core::Rng rng(3);
  for (const Eigen::Isometry3d& X : {Eigen::Isometry3d(Eigen::Isometry3d::Identity()), RotatedPose()}) {
    const GridGeometry g(X, 0.1, GridIndex(5, 3, 4));
    for (std::int64_t i = 0; i < g.num_cells(); ++i) {
      const GridIndex c = g.IndexOf(i);
      const std::optional<GridIndex> back = g.WorldToIndex(g.CellCenter(c));
      ASSERT_TRUE(back.has_value()) << c.transpose();
      EXPECT_EQ(*back, c);
      // Any point strictly inside the cell maps to it.
      const Eigen::Vector3d offset(rng.Uniform(0.01, 0.99), rng.Uniform(0.01, 0.99), rng.Uniform(0.01, 0.99));
      const Eigen::Vector3d p_W = X * ((c.cast<double>() + offset) * g.resolution());
      ASSERT_TRUE(g.WorldToIndex(p_W).has_value());
      EXPECT_EQ(*g.WorldToIndex(p_W), c);
    }
  }
}

TEST(GridGeometry, WorldToIndexHalfOpenCells) {
  const GridGeometry g(Eigen::Isometry3d::Identity(), 0.5, GridIndex(2, 2, 2));
  EXPECT_EQ(*g.WorldToIndex(Eigen::Vector3d(0, 0, 0)), GridIndex(0, 0, 0));       // lower faces belong
  EXPECT_EQ(*g.WorldToIndex(Eigen::Vector3d(0.5, 0.5, 0.5)), GridIndex(1, 1, 1));  // to the upper cell
  EXPECT_EQ(*g.WorldToIndex(Eigen::Vector3d(0.999, 0.25, 0.75)), GridIndex(1, 0, 1));
  EXPECT_FALSE(g.WorldToIndex(Eigen::Vector3d(1.0, 0.25, 0.25)).has_value());  // upper face is outside
  EXPECT_FALSE(g.WorldToIndex(Eigen::Vector3d(0.25, -1e-12, 0.25)).has_value());
}

TEST(GridGeometry, WorldToIndexOutsideOrNonFiniteIsNullopt) {
  const GridGeometry g(RotatedPose(), 0.1, GridIndex(5, 3, 4));
  EXPECT_FALSE(g.WorldToIndex(g.CellCenter(GridIndex(-1, 0, 0))).has_value());
  EXPECT_FALSE(g.WorldToIndex(g.CellCenter(GridIndex(5, 0, 0))).has_value());
  EXPECT_FALSE(g.WorldToIndex(g.CellCenter(GridIndex(0, 3, 0))).has_value());
  EXPECT_FALSE(g.WorldToIndex(g.CellCenter(GridIndex(0, 0, 4))).has_value());
  EXPECT_FALSE(g.WorldToIndex(Eigen::Vector3d(kNaN, 0, 0)).has_value());
  EXPECT_FALSE(g.WorldToIndex(Eigen::Vector3d(0, kInf, 0)).has_value());
  EXPECT_FALSE(g.WorldToIndex(Eigen::Vector3d(0, 0, -kInf)).has_value());
  EXPECT_FALSE(g.WorldToIndex(Eigen::Vector3d(1e300, 1e300, 1e300)).has_value());
}

}  // namespace
}  // namespace pliant::grid
