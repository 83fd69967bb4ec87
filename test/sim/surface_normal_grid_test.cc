// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Surface normals: a box's face, edge and corner cells carry its exact normals, the lookup
/// picks the one whose entry direction matches the motion, rotated boxes rotate them, and the
/// SDF pass points outward on a shape that is not a box.
#include <pliant/sim/surface_normal_grid.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include <gtest/gtest.h>

#include <support/expect_throws_message.h>

namespace pliant::sim {
namespace {

constexpr double kRes = 0.1;

// A 20³ grid of 0.1 m cells from the origin, occupied where `inside(centre)`.
template <typename Inside>
std::shared_ptr<const grid::SignedDistanceField> Field(Inside&& inside) {
  const grid::GridGeometry g(Eigen::Isometry3d::Identity(), kRes, grid::GridIndex(20, 20, 20));
  grid::VoxelGrid<std::uint8_t> occupied(g, 0);
  for (std::int64_t i = 0; i < g.num_cells(); ++i) occupied[i] = inside(g.CellCenter(g.IndexOf(i))) ? 1 : 0;
  return std::make_shared<const grid::SignedDistanceField>(
      grid::BuildSignedDistanceField(occupied, [](std::uint8_t v) { return v != 0; }));
}

const Eigen::Vector3d kCentre(1.0, 1.0, 1.0), kHalf(0.5, 0.4, 0.3);

bool InBox(const Eigen::Isometry3d& X_BW, const Eigen::Vector3d& p_W) {
  return ((X_BW * p_W).cwiseAbs() - kHalf).maxCoeff() <= 1e-9;
}

TEST(SurfaceNormalGrid, BoxFaceEdgeAndCornerCellsCarryTheExactNormals) {
  const Eigen::Isometry3d X_WB = Eigen::Isometry3d(Eigen::Translation3d(kCentre));
  SurfaceNormalGrid normals(Field([&](const Eigen::Vector3d& p) { return InBox(X_WB.inverse(), p); }));
  normals.AddBox(X_WB, kHalf);
  const grid::GridGeometry& g = normals.geometry();
  const auto cell_at = [&](const Eigen::Vector3d& p) { return normals.Cell(*g.WorldToIndex(p)); };
  // Face cell: the middle of the +x face (one cell inside it).
  const CellNormals* face = cell_at(kCentre + Eigen::Vector3d(0.45, 0.0, 0.05));
  ASSERT_NE(face, nullptr);
  ASSERT_EQ(face->count, 1);
  EXPECT_TRUE(face->normals[0].isApprox(Eigen::Vector3f::UnitX()));
  // Edge cell: +x, +y edge.
  const CellNormals* edge = cell_at(kCentre + Eigen::Vector3d(0.45, 0.35, 0.05));
  ASSERT_NE(edge, nullptr);
  EXPECT_EQ(edge->count, 2);
  // Corner cell: +x, −y, +z.
  const Eigen::Vector3d corner_p = kCentre + Eigen::Vector3d(0.45, -0.35, 0.25);
  const CellNormals* corner = cell_at(corner_p);
  ASSERT_NE(corner, nullptr);
  EXPECT_EQ(corner->count, 3);
  // The lookup picks the normal of the face the motion enters through.
  EXPECT_TRUE(normals.Lookup(corner_p, Eigen::Vector3d(-1, 0, 0))->normal.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(normals.Lookup(corner_p, Eigen::Vector3d(0, 1, 0))->normal.isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(normals.Lookup(corner_p, Eigen::Vector3d(0.1, 0.2, -3))->normal.isApprox(Eigen::Vector3d::UnitZ()));
  // Deep inside (more than 1.5 cells from every face) only the SDF pass's normal remains.
  const CellNormals* deep = cell_at(kCentre + Eigen::Vector3d(0.05, 0.05, 0.05));
  ASSERT_NE(deep, nullptr);
  EXPECT_FALSE(deep->from_box);
  // Free cells and points outside the grid have no normal.
  EXPECT_EQ(cell_at(Eigen::Vector3d(0.05, 0.05, 0.05)), nullptr);
  EXPECT_FALSE(normals.Lookup(Eigen::Vector3d(0.05, 0.05, 0.05), Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(normals.Lookup(Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d::UnitX()));
}

TEST(SurfaceNormalGrid, RotatedBoxesRotateTheirNormals) {
  const Eigen::Isometry3d X_WB = Eigen::Translation3d(kCentre) * Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ());
  SurfaceNormalGrid normals(Field([&](const Eigen::Vector3d& p) { return InBox(X_WB.inverse(), p); }));
  normals.AddBox(X_WB, kHalf);
  const grid::GridGeometry& g = normals.geometry();
  int faces = 0;
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const CellNormals* cell = normals.Cell(g.IndexOf(i));
    if (cell == nullptr || !cell->from_box || cell->count != 1) continue;
    // A face cell's normal is one of the rotated box's six face normals, and the lookup returns it.
    const Eigen::Vector3d n = cell->normals[0].cast<double>();
    double best = 0.0;
    for (int axis = 0; axis < 3; ++axis) best = std::max(best, std::abs(n.dot(X_WB.linear().col(axis))));
    EXPECT_NEAR(best, 1.0, 1e-6);
    const Eigen::Vector3d p = g.CellCenter(g.IndexOf(i));
    const std::optional<SurfaceNormal> looked_up = normals.Lookup(p, -n);
    ASSERT_TRUE(looked_up);
    EXPECT_TRUE(looked_up->normal.isApprox(n, 1e-6));
    // The depth behind that face, exactly: the box-frame distance of p to the face's plane.
    const Eigen::Vector3d p_B = X_WB.inverse() * p, n_B = X_WB.linear().transpose() * n;
    int axis = 0;
    n_B.cwiseAbs().maxCoeff(&axis);
    ASSERT_TRUE(looked_up->depth);
    EXPECT_NEAR(*looked_up->depth, kHalf[axis] - std::abs(p_B[axis]), 1e-6);
    ++faces;
  }
  EXPECT_GT(faces, 50);
}

TEST(SurfaceNormalGrid, SdfNormalsPointOutwardOnASphere) {
  const SurfaceNormalGrid normals(Field([](const Eigen::Vector3d& p) { return (p - kCentre).norm() <= 0.6; }));
  const grid::GridGeometry& g = normals.geometry();
  int checked = 0;
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const grid::GridIndex c = g.IndexOf(i);
    const Eigen::Vector3d p = g.CellCenter(c);
    const double r = (p - kCentre).norm();
    if (r > 0.6 || r < 0.45) continue;  // the outer shell of filled cells
    const std::optional<SurfaceNormal> n = normals.Lookup(p, Eigen::Vector3d::Zero());
    ASSERT_TRUE(n) << c.transpose();
    EXPECT_FALSE(n->depth) << "an SDF normal has no face plane";
    EXPECT_NEAR(n->normal.norm(), 1.0, 1e-6);
    EXPECT_GT(n->normal.dot((p - kCentre) / r), 0.8) << c.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// A floor across the whole grid (z < 0.5): its x, y and bottom faces lie on the grid's boundary
// and are not surfaces; only the top face is. A wall box standing inside the floor adds nothing
// where it meets the floor.
TEST(SurfaceNormalGrid, FacesOnTheGridBoundaryOrAgainstMaterialAreNotSurfaces) {
  const auto floor = [](const Eigen::Vector3d& p) { return p.z() < 0.5 || (p.x() > 0.8 && p.x() < 1.2); };
  SurfaceNormalGrid normals(Field(floor));
  normals.AddBox(Eigen::Isometry3d(Eigen::Translation3d(1.0, 1.0, 0.25)), Eigen::Vector3d(1.0, 1.0, 0.25));
  normals.AddBox(Eigen::Isometry3d(Eigen::Translation3d(1.0, 1.0, 1.0)), Eigen::Vector3d(0.2, 1.0, 1.0));
  const grid::GridGeometry& g = normals.geometry();
  // Top layer of the floor at the grid's x = 0 edge: the top normal only.
  const CellNormals* edge = normals.Cell(*g.WorldToIndex(Eigen::Vector3d(0.05, 0.5, 0.45)));
  ASSERT_NE(edge, nullptr);
  ASSERT_EQ(edge->count, 1);
  EXPECT_TRUE(edge->normals[0].isApprox(Eigen::Vector3f::UnitZ()));
  // The floor's bottom layer touches no free space: the SDF pass's normal, no box normal.
  const CellNormals* bottom = normals.Cell(*g.WorldToIndex(Eigen::Vector3d(0.5, 0.5, 0.05)));
  ASSERT_NE(bottom, nullptr);
  EXPECT_FALSE(bottom->from_box);
  // The wall's side just above the floor: its −x face, not the floor's or its own bottom face.
  EXPECT_TRUE(normals.Lookup(Eigen::Vector3d(0.85, 1.0, 0.55), Eigen::Vector3d(1, 0, -1))
                  ->normal.isApprox(-Eigen::Vector3d::UnitX()));
}

// A mesh of a box's top face and one side: cells near each get that triangle's normal, a cell
// near both (the edge) gets both, the lookup picks by motion, far cells keep the SDF normal.
TEST(SurfaceNormalGrid, MeshTrianglesGiveTheirNormals) {
  const Eigen::Isometry3d X_WB = Eigen::Isometry3d(Eigen::Translation3d(kCentre));
  SurfaceNormalGrid normals(Field([&](const Eigen::Vector3d& p) { return InBox(X_WB.inverse(), p); }));
  const Eigen::Vector3d lo = kCentre - kHalf, hi = kCentre + kHalf;
  model::TriangleMesh mesh;
  mesh.vertices = {{lo.x(), lo.y(), hi.z()}, {hi.x(), lo.y(), hi.z()}, {hi.x(), hi.y(), hi.z()},
                   {lo.x(), hi.y(), hi.z()}, {hi.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), lo.z()}};
  mesh.triangles = {{0, 1, 2},
                    {0, 2, 3},  // top, +z
                    {1, 4, 5},
                    {1, 5, 2}};  // +x side
  normals.AddTriangles(mesh);
  const grid::GridGeometry& g = normals.geometry();
  const CellNormals* top = normals.Cell(*g.WorldToIndex(kCentre + Eigen::Vector3d(0.0, 0.0, 0.25)));
  ASSERT_NE(top, nullptr);
  ASSERT_EQ(top->count, 1);
  EXPECT_TRUE(top->normals[0].isApprox(Eigen::Vector3f::UnitZ()));
  const Eigen::Vector3d edge_p = kCentre + Eigen::Vector3d(0.45, 0.0, 0.25);
  ASSERT_EQ(normals.Cell(*g.WorldToIndex(edge_p))->count, 2);
  const std::optional<SurfaceNormal> side = normals.Lookup(edge_p, Eigen::Vector3d(-1, 0, 0));
  const std::optional<SurfaceNormal> up = normals.Lookup(edge_p, Eigen::Vector3d(0, 0, -1));
  EXPECT_TRUE(side->normal.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(up->normal.isApprox(Eigen::Vector3d::UnitZ()));
  // Each with the depth behind its own triangle's plane.
  EXPECT_NEAR(*side->depth, hi.x() - edge_p.x(), 1e-6);
  EXPECT_NEAR(*up->depth, hi.z() - edge_p.z(), 1e-6);
  EXPECT_FALSE(normals.Cell(*g.WorldToIndex(kCentre + Eigen::Vector3d(-0.45, 0.0, -0.25)))->from_box);
  model::TriangleMesh bad;
  bad.vertices = {{0, 0, 0}};
  bad.triangles = {{0, 0, 1}};
  PLIANT_EXPECT_INVALID_ARGUMENT(normals.AddTriangles(bad), "refers to vertex 1");
}

TEST(SurfaceNormalGrid, BadInputsAreClearErrors) {
  PLIANT_EXPECT_INVALID_ARGUMENT(SurfaceNormalGrid(nullptr), "the SDF is null");
  SurfaceNormalGrid normals(Field([](const Eigen::Vector3d&) { return false; }));
  PLIANT_EXPECT_INVALID_ARGUMENT(normals.AddBox(Eigen::Isometry3d::Identity(), Eigen::Vector3d(1, 0, 1)),
                                 "half extents must be finite and > 0");
  Eigen::Isometry3d nan = Eigen::Isometry3d::Identity();
  nan.translation().x() = NAN;
  PLIANT_EXPECT_INVALID_ARGUMENT(normals.AddBox(nan, kHalf), "the box pose is not finite");
}

}  // namespace
}  // namespace pliant::sim
