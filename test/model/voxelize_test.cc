// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/model/voxelize.h>

#include <cmath>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"
#include "support/test_meshes.h"

namespace pliant::model {
namespace {

using deform::DeformationVoxel;
using test::BoxTop;

const Eigen::Vector3d kHalf(0.5, 0.5, 0.5);

TEST(TriangleOverlapsBox, ClassicCases) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  // Inside, crossing, far away.
  EXPECT_TRUE(TriangleOverlapsBox({-0.1, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, o, kHalf));
  EXPECT_TRUE(TriangleOverlapsBox({-5, -5, 0}, {5, -5, 0}, {0, 5, 0}, o, kHalf));  // box inside the triangle
  EXPECT_FALSE(TriangleOverlapsBox({2, 2, 2}, {3, 2, 2}, {2, 3, 2}, o, kHalf));
  // Touching a face, an edge or a corner counts; a hair beyond does not.
  EXPECT_TRUE(TriangleOverlapsBox({0.5, -1, -1}, {0.5, 1, -1}, {0.5, 0, 1}, o, kHalf));
  EXPECT_FALSE(TriangleOverlapsBox({0.5 + 1e-9, -1, -1}, {0.5 + 1e-9, 1, -1}, {0.5 + 1e-9, 0, 1}, o, kHalf));
  EXPECT_TRUE(TriangleOverlapsBox({0.5, 0.5, 0.5}, {2, 0.5, 0.5}, {2, 2, 0.5}, o, kHalf));
  // Bounding boxes overlap but the triangle plane x+y+z = 1.6 passes beyond the corner (1.5).
  EXPECT_FALSE(TriangleOverlapsBox({1.6, 0, 0}, {0, 1.6, 0}, {0, 0, 1.6}, o, kHalf));
  EXPECT_TRUE(TriangleOverlapsBox({1.4, 0, 0}, {0, 1.4, 0}, {0, 0, 1.4}, o, kHalf));
  // Bounding boxes overlap and the plane z = 0 cuts the box, but the triangle (x + y >= 1.2)
  // misses the corner (x + y <= 1): only an edge axis separates.
  EXPECT_FALSE(TriangleOverlapsBox({1.2, 0, 0}, {1.2, 1.2, 0}, {0, 1.2, 0}, o, kHalf));
  EXPECT_TRUE(TriangleOverlapsBox({0.9, 0, 0}, {0.9, 0.9, 0}, {0, 0.9, 0}, o, kHalf));
  // Degenerate triangles: a segment through the box, a segment missing a corner, a point.
  EXPECT_TRUE(TriangleOverlapsBox({-2, 0, 0}, {2, 0, 0}, {0, 0, 0}, o, kHalf));
  EXPECT_FALSE(TriangleOverlapsBox({1.1, 0, 0}, {0, 1.1, 0}, {0.55, 0.55, 0}, o, kHalf));
  EXPECT_TRUE(TriangleOverlapsBox({0.2, 0.2, 0.2}, {0.2, 0.2, 0.2}, {0.2, 0.2, 0.2}, o, kHalf));
}

TEST(BoundingGridGeometry, SnapsToTheWorldLatticeWithAMargin) {
  const grid::GridGeometry g = BoundingGridGeometry(Eigen::AlignedBox3d(Eigen::Vector3d(0.3, -0.3, 1.0),
                                                                        Eigen::Vector3d(0.9, 0.2, 1.0)),
                                                    0.25, 1);
  // z: the bound 1.0 lies on a cell face, so cell 3 ([0.75, 1]) touches it too.
  EXPECT_EQ(g.X_WG().translation(), Eigen::Vector3d(0.0, -0.75, 0.5));
  EXPECT_EQ(g.dims(), grid::GridIndex(5, 5, 4));
  EXPECT_TRUE(g.X_WG().linear().isIdentity());
  PLIANT_EXPECT_INVALID_ARGUMENT(BoundingGridGeometry(Eigen::AlignedBox3d(), 0.1, 1), "empty or not finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      BoundingGridGeometry(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), 0.0, 1), "resolution");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      BoundingGridGeometry(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), 0.1, -1), "margin");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      BoundingGridGeometry(Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(1e6)), 1e-6, 1),
      "too far or too large");
}

// Box [0.125, 2.125]^3 at 0.25 m cells: its faces pass through cell centres, so the occupied
// cells are 9 per axis (cells 0..8) and the interior 7 per axis: exact counts.
constexpr double kRes = 0.25;
model::TriangleMesh OffsetBox(BoxTop top = BoxTop::kClosed) {
  return test::MakeBoxMesh(Eigen::Vector3d::Constant(0.125), Eigen::Vector3d::Constant(2.125), top,
                     Eigen::Vector2d(1.05, 1.05), Eigen::Vector2d(1.15, 1.15));
}
grid::GridGeometry OffsetBoxGrid() {
  return BoundingGridGeometry(ComputeBounds(OffsetBox()), kRes, 1);
}

TEST(VoxelizeMesh, BoxGivesExactShellAndInterior) {
  const grid::VoxelGrid<MeshCell> cells = VoxelizeMesh(OffsetBox(), OffsetBoxGrid());
  EXPECT_EQ(cells.geometry().dims(), grid::GridIndex(11, 11, 11));
  const MeshCellCounts n = CountMeshCells(cells);
  EXPECT_EQ(n.occupied(), 9 * 9 * 9);
  EXPECT_EQ(n.interior, 7 * 7 * 7);
  EXPECT_EQ(n.surface, 9 * 9 * 9 - 7 * 7 * 7);
  EXPECT_EQ(n.outside + n.occupied(), cells.num_cells());
  EXPECT_EQ(cells.at({1, 1, 1}), MeshCell::kSurface);  // grid cell 1 = lattice cell 0 (margin 1)
  EXPECT_EQ(cells.at({5, 5, 5}), MeshCell::kInterior);
  EXPECT_EQ(cells.at({0, 5, 5}), MeshCell::kOutside);
  // Conservative: interior volume <= true volume <= occupied volume; within one voxel layer.
  const double cell = kRes * kRes * kRes, v = 8.0, layer = 24.0 * kRes;
  EXPECT_LE(n.interior * cell, v);
  EXPECT_GE(n.occupied() * cell, v);
  EXPECT_LE(n.occupied() * cell - v, layer);
  EXPECT_LE(v - n.interior * cell, layer);
}

TEST(VoxelizeMesh, FacesOnCellFacesTouchBothLayers) {
  // Box [0, 2]^3: each face lies on a grid plane and so touches two cell layers.
  const model::TriangleMesh box = test::MakeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(2.0));
  const MeshCellCounts n = CountMeshCells(VoxelizeMesh(box, BoundingGridGeometry(ComputeBounds(box), kRes, 2)));
  EXPECT_EQ(n.occupied(), 10 * 10 * 10);  // cells -1 .. 8
  EXPECT_EQ(n.interior, 6 * 6 * 6);       // cells 1 .. 6
}

TEST(VoxelizeMesh, ResultDoesNotDependOnTheThreadCount) {
  const model::TriangleMesh sphere = test::MakeIcosphere(1.0, 3, {0.01, 0.02, 0.03});
  const grid::GridGeometry g = BoundingGridGeometry(ComputeBounds(sphere), 0.07, 1);
  const auto serial = VoxelizeMesh(sphere, g);
  for (int threads : {2, 3, 7}) {
    VoxelizeParams p;
    p.num_threads = threads;
    EXPECT_EQ(VoxelizeMesh(sphere, g, p).values(), serial.values()) << threads << " threads";
  }
}

TEST(VoxelizeMesh, SphereVolumeWithinOneVoxelLayer) {
  const double radius = 1.0, res = 0.05;
  const model::TriangleMesh sphere = test::MakeIcosphere(radius, 4, {0.013, -0.021, 0.008});
  const MeshCellCounts n = CountMeshCells(VoxelizeMesh(sphere, BoundingGridGeometry(ComputeBounds(sphere), res, 1)));
  const double cell = res * res * res, v_mesh = ComputeSignedVolume(sphere);
  const double v_sphere = 4.0 / 3.0 * M_PI * radius * radius * radius, layer = 4.0 * M_PI * radius * radius * res;
  EXPECT_LE(n.interior * cell, v_mesh);  // exact sandwich for the polyhedron
  EXPECT_GE(n.occupied() * cell, v_mesh);
  EXPECT_LE(std::abs(n.occupied() * cell - v_sphere), layer);
  EXPECT_LE(std::abs(n.interior * cell - v_sphere), layer);
}

TEST(VoxelizeMesh, RotatedGridFrame) {
  // The same box in a grid turned 90° about z and shifted: the counts are the same.
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WG.translation() = Eigen::Vector3d(2.5, -0.25, -0.25);  // grid x along world y, grid y along world −x
  const grid::GridGeometry g(X_WG, kRes, grid::GridIndex(11, 11, 11));
  const MeshCellCounts n = CountMeshCells(VoxelizeMesh(OffsetBox(), g));
  EXPECT_EQ(n.occupied(), 9 * 9 * 9);
  EXPECT_EQ(n.interior, 7 * 7 * 7);
}

TEST(VoxelizeMesh, OpenMeshWithALargeHoleKeepsOnlyTheShell) {
  // Documented behaviour: a hole wider than a cell lets the outside flood in.
  const MeshCellCounts n = CountMeshCells(VoxelizeMesh(OffsetBox(BoxTop::kMissing), OffsetBoxGrid()));
  EXPECT_EQ(n.interior, 0);
  EXPECT_EQ(n.surface, 9 * 9 * 9 - 7 * 7 * 7 - 7 * 7);  // the closed shell minus the top face's own cells
}

TEST(VoxelizeMesh, HoleSmallerThanACellIsSealed) {
  const auto closed = VoxelizeMesh(OffsetBox(), OffsetBoxGrid());
  const auto holed = VoxelizeMesh(OffsetBox(BoxTop::kHole), OffsetBoxGrid());
  EXPECT_EQ(holed.values(), closed.values());
}

TEST(VoxelizeMesh, ShellOnlyWithoutFill) {
  VoxelizeParams p;
  p.fill_interior = false;
  const MeshCellCounts n = CountMeshCells(VoxelizeMesh(OffsetBox(), OffsetBoxGrid(), p));
  EXPECT_EQ(n.interior, 0);
  EXPECT_EQ(n.surface, 9 * 9 * 9 - 7 * 7 * 7);
}

TEST(VoxelizeMesh, MeshPartlyOutsideTheGridIsClipped) {
  const grid::GridGeometry small(Eigen::Isometry3d::Identity(), kRes, grid::GridIndex(4, 4, 4));
  const MeshCellCounts n = CountMeshCells(VoxelizeMesh(OffsetBox(), small));
  // Cells 0..3 of the 0..8 box: the faces at lattice 0 are in the grid, the others are not.
  EXPECT_EQ(n.surface, 4 * 4 * 4 - 3 * 3 * 3);
  EXPECT_EQ(n.interior, 0);  // the border flood reaches the clipped inside (documented)
}

TEST(VoxelizeMesh, RejectsBadInput) {
  model::TriangleMesh bad = OffsetBox();
  bad.triangles[0] = Eigen::Vector3i(0, 1, 99);
  PLIANT_EXPECT_INVALID_ARGUMENT(VoxelizeMesh(bad, OffsetBoxGrid()), "triangle 0 refers to vertex 99");
  bad = OffsetBox();
  bad.vertices[2].x() = INFINITY;
  PLIANT_EXPECT_INVALID_ARGUMENT(VoxelizeMesh(bad, OffsetBoxGrid()), "vertex 2 is not finite");
  VoxelizeParams p;
  p.max_bytes = 100;
  PLIANT_EXPECT_INVALID_ARGUMENT(VoxelizeMesh(OffsetBox(), OffsetBoxGrid(), p), "memory cap");
  p = VoxelizeParams();
  p.num_threads = -1;
  PLIANT_EXPECT_INVALID_ARGUMENT(VoxelizeMesh(OffsetBox(), OffsetBoxGrid(), p), "num_threads");
}

TEST(RasterizeMesh, WritesTheMaterialAndPads) {
  const DeformationVoxel wall{0.0f, 1.0f, 3u};
  grid::VoxelGrid<DeformationVoxel> env(BoundingGridGeometry(ComputeBounds(OffsetBox()), kRes, 2),
                                        DeformationVoxel::Empty());
  EXPECT_EQ(RasterizeMesh(OffsetBox(), wall, {}, &env), 9 * 9 * 9);
  EXPECT_EQ(env.at({2, 2, 2}), wall);
  EXPECT_EQ(env.at({1, 2, 2}), DeformationVoxel::Empty());
  // One cell of padding adds the face neighbours (centre distance 1 cell), not the diagonals.
  grid::VoxelGrid<DeformationVoxel> padded(env.geometry(), DeformationVoxel::Empty());
  MeshRasterizeParams p;
  p.padding = kRes;
  EXPECT_EQ(RasterizeMesh(OffsetBox(), wall, p, &padded), 9 * 9 * 9 + 6 * 9 * 9);
  EXPECT_EQ(padded.at({1, 2, 2}), wall);
  EXPECT_EQ(padded.at({1, 1, 2}), DeformationVoxel::Empty());
  // Later meshes overwrite earlier ones.
  const DeformationVoxel soft{0.5f, 0.5f, 4u};
  RasterizeMesh(test::MakeBoxMesh(Eigen::Vector3d::Constant(0.9), Eigen::Vector3d::Constant(1.1)), soft, {}, &env);
  EXPECT_EQ(env.at({5, 5, 5}), soft);
  PLIANT_EXPECT_INVALID_ARGUMENT(RasterizeMesh(OffsetBox(), DeformationVoxel{2.0f, 1.0f, 0u}, {}, &env), "deformability");
  p.padding = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(RasterizeMesh(OffsetBox(), wall, p, &env), "padding");
}

TEST(SampleMeshBody, MatchesTheShapeSamplerOnTheSameLattice) {
  const DeformationVoxel body{0.0f, 1.0f, 0u};
  const deform::PointBody from_mesh =
      SampleMeshBody(test::MakeBoxMesh(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5)), kRes, body);
  deform::MaterialShape cube;
  cube.name = "cube";
  cube.size = Eigen::Vector3d::Ones();
  cube.material = body;
  const deform::PointBody from_shape = deform::PointBody::FromShapes({cube}, kRes);
  ASSERT_EQ(from_mesh.size(), 125);  // lattice points k·0.25, k = -2 .. 2
  ASSERT_EQ(from_shape.size(), from_mesh.size());
  std::set<std::tuple<float, float, float>> a, b;
  for (int i = 0; i < from_mesh.size(); ++i) a.emplace(from_mesh.x()[i], from_mesh.y()[i], from_mesh.z()[i]);
  for (int i = 0; i < from_shape.size(); ++i) b.emplace(from_shape.x()[i], from_shape.y()[i], from_shape.z()[i]);
  EXPECT_EQ(a, b);
  EXPECT_EQ(from_mesh.material(0), body);
}

TEST(SampleMeshBody, ShellOnlyAndErrors) {
  MeshBodySamplingParams p;
  p.fill_interior = false;
  const model::TriangleMesh cube = test::MakeBoxMesh(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5));
  EXPECT_EQ(SampleMeshBody(cube, kRes, DeformationVoxel::Rigid(), p).size(), 125 - 27);
  PLIANT_EXPECT_INVALID_ARGUMENT(SampleMeshBody(model::TriangleMesh(), kRes, DeformationVoxel::Rigid()), "no triangles");
  PLIANT_EXPECT_INVALID_ARGUMENT(SampleMeshBody(cube, -1.0, DeformationVoxel::Rigid()), "resolution");
  PLIANT_EXPECT_INVALID_ARGUMENT(SampleMeshBody(cube, kRes, DeformationVoxel::Empty()), "must occupy");
}

}  // namespace
}  // namespace pliant::model
