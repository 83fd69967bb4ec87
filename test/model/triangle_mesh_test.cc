// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/model/triangle_mesh.h>

#include <cmath>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"
#include "support/test_meshes.h"

namespace pliant::model {
namespace {

using test::BoxTop;

TEST(TriangleMesh, BoxMeasures) {
  const TriangleMesh box = test::MakeBoxMesh({0, 0, 0}, {1, 2, 3});
  EXPECT_EQ(box.num_triangles(), 12u);
  EXPECT_EQ(box.num_vertices(), 8u);
  EXPECT_NEAR(ComputeSurfaceArea(box), 22.0, 1e-12);  // 2 (1·2 + 1·3 + 2·3)
  EXPECT_NEAR(ComputeSignedVolume(box), 6.0, 1e-12);
  const Eigen::AlignedBox3d b = ComputeBounds(box);
  EXPECT_EQ(b.min(), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(b.max(), Eigen::Vector3d(1, 2, 3));
}

TEST(TriangleMesh, VolumeIsIndependentOfTheOriginAndFlipsWithOrientation) {
  TriangleMesh box = test::MakeBoxMesh({10, -20, 30}, {11, -18, 33});
  EXPECT_NEAR(ComputeSignedVolume(box), 6.0, 1e-9);
  for (auto& t : box.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(ComputeSignedVolume(box), -6.0, 1e-9);
}

TEST(TriangleMesh, IcosphereApproachesTheSphere) {
  const TriangleMesh s = test::MakeIcosphere(2.0, 4, {1, 2, 3});
  EXPECT_EQ(s.num_triangles(), 20u * 256u);
  const double v = ComputeSignedVolume(s), sphere = 4.0 / 3.0 * M_PI * 8.0;
  EXPECT_GT(v, 0.99 * sphere);  // inscribed polyhedron: a little smaller
  EXPECT_LT(v, sphere);
  EXPECT_NEAR(ComputeSurfaceArea(s), 4.0 * M_PI * 4.0, 0.01 * 4.0 * M_PI * 4.0);
}

TEST(TriangleMesh, MirrorTransformKeepsOutwardOrientation) {
  const TriangleMesh box = test::MakeBoxMesh({0, 0, 0}, {1, 2, 3});
  Eigen::Affine3d mirror = Eigen::Affine3d::Identity();
  mirror.linear() = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  mirror.translation() = Eigen::Vector3d(5, 0, 0);
  const TriangleMesh m = TransformMesh(box, mirror);
  EXPECT_NEAR(ComputeSignedVolume(m), 6.0, 1e-12);
  EXPECT_EQ(ComputeBounds(m).min(), Eigen::Vector3d(4, 0, 0));
  Eigen::Affine3d scale = Eigen::Affine3d::Identity();
  scale.linear() *= 2.0;
  EXPECT_NEAR(ComputeSignedVolume(TransformMesh(box, scale)), 48.0, 1e-12);
}

TEST(TriangleMesh, AppendShiftsIndices) {
  TriangleMesh all = test::MakeBoxMesh({0, 0, 0}, {1, 1, 1});
  AppendMesh(test::MakeBoxMesh({2, 0, 0}, {3, 1, 1}), &all);
  EXPECT_EQ(all.num_triangles(), 24u);
  EXPECT_EQ(all.num_vertices(), 16u);
  EXPECT_EQ(all.triangles[12], Eigen::Vector3i(8, 10, 11));
  EXPECT_NEAR(ComputeSignedVolume(all), 2.0, 1e-12);
  EXPECT_NO_THROW(ValidateTriangleMesh(all, "two boxes"));
}

TEST(TriangleMesh, OpenBoxHasNoMeaningfulVolumeButAnArea) {
  const TriangleMesh open = test::MakeBoxMesh({0, 0, 0}, {1, 1, 1}, BoxTop::kMissing);
  EXPECT_EQ(open.num_triangles(), 10u);
  EXPECT_NEAR(ComputeSurfaceArea(open), 5.0, 1e-12);
}

TEST(TriangleMesh, ValidationNamesTheBadElement) {
  TriangleMesh m = test::MakeBoxMesh({0, 0, 0}, {1, 1, 1});
  m.triangles[3] = Eigen::Vector3i(0, 1, 8);
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateTriangleMesh(m, "box"), "box: triangle 3 refers to vertex 8 of 8");
  m.triangles[3] = Eigen::Vector3i(0, -1, 2);
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateTriangleMesh(m, "box"), "refers to vertex -1");
  m = test::MakeBoxMesh({0, 0, 0}, {1, 1, 1});
  m.vertices[5].y() = std::nan("");
  PLIANT_EXPECT_INVALID_ARGUMENT(ValidateTriangleMesh(m, "box"), "box: vertex 5 is not finite");
}

TEST(TriangleMesh, EmptyMeshHasEmptyBounds) {
  const TriangleMesh empty;
  EXPECT_TRUE(ComputeBounds(empty).isEmpty());
  EXPECT_EQ(ComputeSurfaceArea(empty), 0.0);
  EXPECT_EQ(ComputeSignedVolume(empty), 0.0);
}

}  // namespace
}  // namespace pliant::model
