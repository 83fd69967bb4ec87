// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of MaterialShape validation, ShapeContains/ShapeBounds and RasterizeShapes (with padding).
#include <pliant/deform/material_shape.h>

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/non_finite.h"

namespace pliant::deform {
namespace {

using grid::GridGeometry;
using grid::GridIndex;
using Grid = grid::VoxelGrid<DeformationVoxel>;

using test::kNaN;
const DeformationVoxel kSoft{0.5f, 0.5f, 1};

MaterialShape Box(const Eigen::Vector3d& centre, const Eigen::Vector3d& size, const DeformationVoxel& m,
                  const std::string& name = "box") {
  MaterialShape s;
  s.name = name;
  s.kind = ShapeKind::kBox;
  s.pose.translation() = centre;
  s.size = size;
  s.material = m;
  return s;
}

MaterialShape Cylinder(const Eigen::Vector3d& centre, double radius, double length, const DeformationVoxel& m) {
  MaterialShape s;
  s.name = "cylinder";
  s.kind = ShapeKind::kCylinder;
  s.pose.translation() = centre;
  s.radius = radius;
  s.length = length;
  s.material = m;
  return s;
}

Grid MakeGrid(int n, double resolution, const Eigen::Isometry3d& X_WG = Eigen::Isometry3d::Identity()) {
  return Grid(GridGeometry(X_WG, resolution, GridIndex(n, n, n)), DeformationVoxel::Empty());
}

int CountEqual(const Grid& grid, const DeformationVoxel& m) {
  int n = 0;
  for (const DeformationVoxel& v : grid.values()) n += v == m ? 1 : 0;
  return n;
}

TEST(RasterizeShapes, BoxCellCount) {
  Grid grid = MakeGrid(10, 0.1);
  // x ∈ [0.3, 0.7] holds 4 centres, y ∈ [0.4, 0.6] 2, z ∈ [0.2, 0.8] 6.
  RasterizeShapes({Box({0.5, 0.5, 0.5}, {0.4, 0.2, 0.6}, kSoft)}, 0.0, &grid);
  EXPECT_EQ(CountEqual(grid, kSoft), 48);
  EXPECT_EQ(grid.at(GridIndex(3, 4, 2)), kSoft);
  EXPECT_EQ(grid.at(GridIndex(6, 5, 7)), kSoft);
  EXPECT_EQ(grid.at(GridIndex(2, 4, 2)), DeformationVoxel::Empty());
  EXPECT_EQ(grid.at(GridIndex(3, 6, 2)), DeformationVoxel::Empty());
}

TEST(RasterizeShapes, BoxFacesThroughCellCentresIncludeThem) {
  Grid grid = MakeGrid(10, 0.1);
  // Faces at 0.35 and 0.65 pass through centres, which count as inside: 4 per axis.
  RasterizeShapes({Box({0.5, 0.5, 0.5}, {0.3, 0.3, 0.3}, kSoft)}, 0.0, &grid);
  EXPECT_EQ(CountEqual(grid, kSoft), 64);
}

TEST(RasterizeShapes, BoxPartlyOutsideTheGrid) {
  Grid grid = MakeGrid(10, 0.1);
  RasterizeShapes({Box({0.0, 0.5, 0.5}, {0.4, 0.2, 0.6}, kSoft)}, 0.0, &grid);
  EXPECT_EQ(CountEqual(grid, kSoft), 2 * 2 * 6);
  Grid far = MakeGrid(10, 0.1);
  RasterizeShapes({Box({1e30, -1e30, 5.0}, {0.4, 0.2, 0.6}, kSoft)}, 0.0, &far);
  EXPECT_EQ(CountEqual(far, kSoft), 0);
}

TEST(RasterizeShapes, CylinderCellCount) {
  // Per layer: centre offsets (±0.05, ±0.15) in x and y (16 cells) plus (±0.05, ±0.25) and
  // (±0.25, ±0.05) (8 cells) lie within r = 0.26; z ∈ [0.3, 0.7] holds 4 layers.
  Grid grid = MakeGrid(10, 0.1);
  RasterizeShapes({Cylinder({0.5, 0.5, 0.5}, 0.26, 0.4, kSoft)}, 0.0, &grid);
  EXPECT_EQ(CountEqual(grid, kSoft), 96);
  EXPECT_EQ(grid.at(GridIndex(7, 5, 3)), kSoft);   // offset (0.25, 0.05)
  EXPECT_EQ(grid.at(GridIndex(7, 6, 3)), DeformationVoxel::Empty());  // offset (0.25, 0.15)
  EXPECT_EQ(grid.at(GridIndex(5, 5, 2)), DeformationVoxel::Empty());  // below the cylinder
  // The same cylinder with its axis along x (rotated about y).
  Grid along_x = MakeGrid(10, 0.1);
  MaterialShape c = Cylinder({0.5, 0.5, 0.5}, 0.26, 0.4, kSoft);
  c.pose.linear() = test::AxisRotation(M_PI / 2, Eigen::Vector3d::UnitY());
  RasterizeShapes({c}, 0.0, &along_x);
  EXPECT_EQ(CountEqual(along_x, kSoft), 96);
  EXPECT_EQ(along_x.at(GridIndex(3, 5, 7)), kSoft);
  EXPECT_EQ(along_x.at(GridIndex(2, 5, 5)), DeformationVoxel::Empty());
}

TEST(RasterizeShapes, RotatedTranslatedGrid) {
  // Grid x along world y, grid y along world −x; it covers world [0, 1]³.
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear() = test::AxisRotation(M_PI / 2, Eigen::Vector3d::UnitZ());
  X_WG.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  Grid grid = MakeGrid(10, 0.1, X_WG);
  RasterizeShapes({Box({0.5, 0.5, 0.5}, {0.4, 0.2, 0.6}, kSoft)}, 0.0, &grid);
  EXPECT_EQ(CountEqual(grid, kSoft), 48);
  // World x ∈ [0.3, 0.7] is grid y; world y ∈ [0.4, 0.6] is grid x.
  EXPECT_EQ(*grid.geometry().WorldToIndex(Eigen::Vector3d(0.35, 0.45, 0.25)), GridIndex(4, 6, 2));
  EXPECT_EQ(grid.at(GridIndex(4, 6, 2)), kSoft);
}

TEST(RasterizeShapes, MatchesCellCentreContainmentForRandomShapesAndGrids) {
  core::Rng rng(21);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Isometry3d X_WG = test::RandomPose(&rng, Eigen::Vector3d::Constant(-0.3), Eigen::Vector3d::Constant(0.3));
    Grid grid = MakeGrid(12, 0.05, X_WG);
    MaterialShape s = trial % 2 ? Box(Eigen::Vector3d::Zero(), Eigen::Vector3d(rng.Uniform(0.05, 0.5), rng.Uniform(0.05, 0.5), rng.Uniform(0.05, 0.5)), kSoft)
                                : Cylinder(Eigen::Vector3d::Zero(), rng.Uniform(0.03, 0.3), rng.Uniform(0.05, 0.5), kSoft);
    s.pose = test::RandomPose(&rng, X_WG * Eigen::Vector3d::Constant(0.1), X_WG * Eigen::Vector3d::Constant(0.5));
    const double padding = trial % 3 == 0 ? 0.0 : rng.Uniform(0.0, 0.05);
    RasterizeShapes({s}, padding, &grid);
    const GridGeometry& g = grid.geometry();
    int inside = 0;
    for (std::int64_t i = 0; i < g.num_cells(); ++i) {
      const bool expected = ShapeContains(s, g.CellCenter(g.IndexOf(i)), padding);
      inside += expected ? 1 : 0;
      ASSERT_EQ(grid[i] == kSoft, expected) << "trial " << trial << " cell " << g.IndexOf(i).transpose();
    }
    EXPECT_GT(inside, 0) << "trial " << trial;
  }
}

TEST(RasterizeShapes, LaterShapesOverwriteSoEmptyCarvesHoles) {
  const MaterialShape wall = Box({0.5, 0.5, 0.5}, {0.2, 1.0, 1.0}, kSoft);
  const MaterialShape hole = Box({0.5, 0.5, 0.5}, {0.4, 0.2, 0.2}, DeformationVoxel::Empty());
  Grid carved = MakeGrid(10, 0.1);
  RasterizeShapes({wall, hole}, 0.0, &carved);
  EXPECT_EQ(CountEqual(carved, kSoft), 2 * 10 * 10 - 2 * 2 * 2);
  EXPECT_EQ(carved.at(GridIndex(4, 4, 5)), DeformationVoxel::Empty());
  Grid uncarved = MakeGrid(10, 0.1);
  RasterizeShapes({hole, wall}, 0.0, &uncarved);
  EXPECT_EQ(CountEqual(uncarved, kSoft), 2 * 10 * 10);
  // A second material replaces the first where they overlap.
  const DeformationVoxel rigid = DeformationVoxel::Rigid(1.0f, 2);
  Grid layered = MakeGrid(10, 0.1);
  RasterizeShapes({wall, Box({0.5, 0.05, 0.5}, {0.2, 0.1, 1.0}, rigid)}, 0.0, &layered);
  EXPECT_EQ(CountEqual(layered, rigid), 2 * 1 * 10);
  EXPECT_EQ(CountEqual(layered, kSoft), 2 * 9 * 10);
}

// Wall 4 cells thick (x ∈ [0.08, 0.12]) across a 20³ grid of 1 cm with an 8×8-cell hole.
struct WallWithHole {
  Grid grid;
  int thickness = 0;   // wall cells along x through a solid part
  int hole_width = 0;  // empty cells along y through the hole centre, inside the wall
};

WallWithHole RasterizeWall(double padding) {
  const MaterialShape wall = Box({0.1, 0.1, 0.1}, {0.04, 0.2, 0.2}, kSoft, "wall");
  const MaterialShape hole = Box({0.1, 0.1, 0.1}, {0.2, 0.08, 0.08}, DeformationVoxel::Empty(), "hole");
  WallWithHole w{MakeGrid(20, 0.01), 0, 0};
  RasterizeShapes({wall, hole}, padding, &w.grid);
  for (int x = 0; x < 20; ++x) w.thickness += w.grid.at(GridIndex(x, 1, 1)) == kSoft ? 1 : 0;
  for (int y = 0; y < 20; ++y) w.hole_width += w.grid.at(GridIndex(10, y, 10)) == kSoft ? 0 : 1;
  return w;
}

TEST(RasterizeShapes, PaddingGrowsMaterialAndShrinksHoles) {
  const WallWithHole none = RasterizeWall(0.0);
  EXPECT_EQ(none.thickness, 4);
  EXPECT_EQ(none.hole_width, 8);
  EXPECT_EQ(CountEqual(none.grid, kSoft), 4 * (400 - 64));
  // 1 cm of padding: the wall grows one cell per face, the hole shrinks by 2 · 1 cm = 2 cells.
  const WallWithHole one = RasterizeWall(0.01);
  EXPECT_EQ(one.thickness, 6);
  EXPECT_EQ(one.hole_width, 6);
  EXPECT_EQ(CountEqual(one.grid, kSoft), 6 * (400 - 36));
  const WallWithHole two = RasterizeWall(0.02);
  EXPECT_EQ(two.thickness, 8);
  EXPECT_EQ(two.hole_width, 4);
  EXPECT_EQ(CountEqual(two.grid, kSoft), 8 * (400 - 16));
  // Padding below half a cell moves no face past a centre.
  const WallWithHole small = RasterizeWall(0.004);
  EXPECT_EQ(small.thickness, 4);
  EXPECT_EQ(small.hole_width, 8);
  // Padding wider than half the hole closes it.
  const WallWithHole closed = RasterizeWall(0.045);
  EXPECT_EQ(closed.hole_width, 0);
}

TEST(RasterizeShapes, RejectsBadPadding) {
  Grid grid = MakeGrid(4, 0.1);
  const std::vector<MaterialShape> shapes = {Box({0.2, 0.2, 0.2}, {0.1, 0.1, 0.1}, kSoft)};
  PLIANT_EXPECT_INVALID_ARGUMENT(RasterizeShapes(shapes, -0.01, &grid), "padding must be finite and >= 0, got -0.01");
  PLIANT_EXPECT_INVALID_ARGUMENT(RasterizeShapes(shapes, kNaN, &grid), "padding must be finite and >= 0, got nan");
}

TEST(ValidateMaterialShape, RejectsBadShapesNamingThem) {
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Box({0, 0, 0}, {-0.1, 0.1, 0.1}, kSoft, "lid")),
                                 "shape 'lid': box size must be finite and > 0, got (-0.1  0.1  0.1)");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Box({0, 0, 0}, {0.1, 0.0, 0.1}, kSoft, "flat")),
                                 "shape 'flat': box size must be finite and > 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Box({0, 0, 0}, {0.1, kNaN, 0.1}, kSoft, "nan")),
                                 "box size must be finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Cylinder({0, 0, 0}, 0.0, 0.1, kSoft)),
                                 "shape 'cylinder': cylinder radius must be finite and > 0, got 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Cylinder({0, 0, 0}, -1.0, 0.1, kSoft)), "got -1");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Cylinder({0, 0, 0}, 0.1, kNaN, kSoft)),
                                 "cylinder length must be finite and > 0, got nan");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Box({kNaN, 0, 0}, {0.1, 0.1, 0.1}, kSoft, "lost")),
                                 "shape 'lost': pose has non-finite entries");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Box({0, 0, 0}, {0.1, 0.1, 0.1}, {2.0f, 1.0f, 0}, "gel")),
                                 "shape 'gel': deformability must be in [0, 1], got 2");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateMaterialShape(Box({0, 0, 0}, {0.1, 0.1, 0.1}, {0.5f, -1.0f, 0}, "gel")),
                                 "shape 'gel': sensitivity must be >= 0");
  Grid grid = MakeGrid(4, 0.1);
  PLIANT_EXPECT_INVALID_ARGUMENT(RasterizeShapes({Cylinder({0, 0, 0}, 0.0, 0.1, kSoft)}, 0.0, &grid),
                                 "cylinder radius");
}

TEST(ShapeContains, BoxAndCylinderWithInflation) {
  MaterialShape box = Box({1, 0, 0}, {0.2, 0.4, 0.6}, kSoft);
  box.pose.linear() = test::AxisRotation(M_PI / 2, Eigen::Vector3d::UnitZ());  // box x along world y
  EXPECT_TRUE(ShapeContains(box, Eigen::Vector3d(1.0, 0.09, 0.0), 0.0));
  EXPECT_TRUE(ShapeContains(box, Eigen::Vector3d(1.19, 0.0, 0.29), 0.0));
  EXPECT_FALSE(ShapeContains(box, Eigen::Vector3d(1.0, 0.11, 0.0), 0.0));
  EXPECT_TRUE(ShapeContains(box, Eigen::Vector3d(1.0, 0.11, 0.0), 0.02));
  EXPECT_FALSE(ShapeContains(box, Eigen::Vector3d(1.0, 0.09, 0.0), -0.02));
  const MaterialShape cyl = Cylinder({0, 0, 0}, 0.1, 0.2, kSoft);
  EXPECT_TRUE(ShapeContains(cyl, Eigen::Vector3d(0.07, 0.07, 0.1), 0.0));
  EXPECT_FALSE(ShapeContains(cyl, Eigen::Vector3d(0.08, 0.08, 0.0), 0.0));
  EXPECT_FALSE(ShapeContains(cyl, Eigen::Vector3d(0.0, 0.0, 0.11), 0.0));
  EXPECT_TRUE(ShapeContains(cyl, Eigen::Vector3d(0.0, 0.0, 0.11), 0.02));
}

TEST(ShapeBounds, RotatedBoxAndInflation) {
  MaterialShape box = Box({1, 2, 3}, {0.2, 0.4, 0.6}, kSoft);
  box.pose.linear() = test::AxisRotation(M_PI / 2, Eigen::Vector3d::UnitZ());
  const Eigen::AlignedBox3d b = ShapeBounds(box, 0.0);
  EXPECT_TRUE(test::MatrixNear(b.min(), Eigen::Vector3d(0.8, 1.9, 2.7), 1e-12));
  EXPECT_TRUE(test::MatrixNear(b.max(), Eigen::Vector3d(1.2, 2.1, 3.3), 1e-12));
  const Eigen::AlignedBox3d grown = ShapeBounds(Cylinder({0, 0, 0}, 0.1, 0.2, kSoft), 0.05);
  EXPECT_TRUE(test::MatrixNear(grown.max(), Eigen::Vector3d(0.15, 0.15, 0.15), 1e-12));
  // Negative inflation never grows the bounds.
  const Eigen::AlignedBox3d shrunk = ShapeBounds(Cylinder({0, 0, 0}, 0.1, 0.2, kSoft), -0.05);
  EXPECT_TRUE(test::MatrixNear(shrunk.max(), Eigen::Vector3d(0.1, 0.1, 0.1), 1e-12));
}

}  // namespace
}  // namespace pliant::deform
