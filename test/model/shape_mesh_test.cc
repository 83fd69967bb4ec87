// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Box, cylinder and sphere meshes: closed and outward (exact signed volumes), circumscribing
/// (every face plane at least the radius away), posed, and bad sizes rejected.
#include <pliant/model/shape_mesh.h>

#include <cmath>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace pliant::model {
namespace {

// Smallest distance from the origin to a face plane (a convex mesh around the origin).
double NearestFacePlane(const TriangleMesh& mesh) {
  double nearest = INFINITY;
  Eigen::Vector3d a, b, c;
  for (std::size_t t = 0; t < mesh.num_triangles(); ++t) {
    TriangleCorners(mesh, t, &a, &b, &c);
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    EXPECT_GT(n.dot(a), 0.0) << "triangle " << t << " faces inward";
    nearest = std::min(nearest, n.dot(a));
  }
  return nearest;
}

TEST(ShapeMesh, BoxIsExactAndOutward) {
  const TriangleMesh box = MakeBoxMesh(Eigen::Vector3d(0.2, 0.4, 1.0));
  EXPECT_EQ(box.num_triangles(), 12u);
  EXPECT_EQ(box.num_vertices(), 8u);
  EXPECT_NEAR(ComputeSignedVolume(box), 0.08, 1e-15);
  EXPECT_NEAR(ComputeSurfaceArea(box), 2 * (0.08 + 0.2 + 0.4), 1e-14);
  EXPECT_NEAR(NearestFacePlane(box), 0.1, 1e-15);
}

TEST(ShapeMesh, CylinderCircumscribesTheCircle) {
  const int n = 32;
  const TriangleMesh cylinder = MakeCylinderMesh(0.1, 0.5, n);
  EXPECT_EQ(cylinder.num_triangles(), 4u * n);
  // A prism over the tangential n-gon: area n r² tan(π/n).
  EXPECT_NEAR(ComputeSignedVolume(cylinder), n * 0.01 * std::tan(M_PI / n) * 0.5, 1e-14);
  EXPECT_GT(ComputeSignedVolume(cylinder), M_PI * 0.01 * 0.5);
  EXPECT_NEAR(NearestFacePlane(cylinder), 0.1, 1e-12);  // the side faces touch the circle
  const Eigen::AlignedBox3d bounds = ComputeBounds(cylinder);
  EXPECT_NEAR(bounds.max().z(), 0.25, 1e-15);
  EXPECT_NEAR(bounds.max().x(), 0.1 / std::cos(M_PI / n), 1e-15);
}

TEST(ShapeMesh, SphereContainsTheSphere) {
  const TriangleMesh sphere = MakeSphereMesh(0.3, 16);
  EXPECT_NEAR(NearestFacePlane(sphere), 0.3, 1e-12);
  const double v = ComputeSignedVolume(sphere), exact = 4.0 / 3.0 * M_PI * 0.027;
  EXPECT_GT(v, exact);
  EXPECT_LT(v, 1.06 * exact);  // 16 meridians: 5.1 % over
  const TriangleMesh fine = MakeSphereMesh(0.3);
  EXPECT_NEAR(NearestFacePlane(fine), 0.3, 1e-12);
  EXPECT_GT(ComputeSignedVolume(fine), exact);
  EXPECT_LT(ComputeSignedVolume(fine), 1.015 * exact);  // 32 meridians: under 1.5 % over
}

TEST(ShapeMesh, ShapesAndGeometriesArePosed) {
  deform::MaterialShape shape;
  shape.kind = deform::ShapeKind::kBox;
  shape.size = Eigen::Vector3d(0.2, 0.2, 0.2);
  shape.pose.translation() = Eigen::Vector3d(1, 2, 3);
  const Eigen::AlignedBox3d bounds = ComputeBounds(MakeShapeMesh(shape));
  EXPECT_TRUE(bounds.min().isApprox(Eigen::Vector3d(0.9, 1.9, 2.9)));
  EXPECT_TRUE(bounds.max().isApprox(Eigen::Vector3d(1.1, 2.1, 3.1)));

  CollisionGeometry g;
  g.type = GeometryType::kCylinder;
  g.radius = 0.05;
  g.length = 0.4;
  g.X_LG.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // z → x
  EXPECT_NEAR(ComputeBounds(MakeGeometryMesh(g)).max().x(), 0.2, 1e-12);
  EXPECT_NEAR(ComputeSignedVolume(MakeGeometryMesh(g)), ComputeSignedVolume(MakeCylinderMesh(0.05, 0.4)), 1e-15);
}

TEST(ShapeMesh, RejectsBadInputs) {
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeBoxMesh(Eigen::Vector3d(1, 0, 1)), "MakeBoxMesh: size must be finite and > 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeCylinderMesh(-1, 1), "radius must be finite and > 0, got -1");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeCylinderMesh(1, INFINITY), "length must be finite and > 0, got inf");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeCylinderMesh(1, 1, 2), "segments must be >= 3, got 2");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeSphereMesh(NAN), "MakeSphereMesh: radius must be finite and > 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeSphereMesh(1, 3), "segments must be >= 4, got 3");
  CollisionGeometry mesh;
  mesh.type = GeometryType::kMesh;
  mesh.name = "shell";
  mesh.mesh_path = "/m/shell.stl";
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeGeometryMesh(mesh), "collision 'shell' is a mesh file (/m/shell.stl)");
  deform::MaterialShape shape;
  shape.name = "flat";
  PLIANT_EXPECT_INVALID_ARGUMENT(MakeShapeMesh(shape), "shape 'flat': box size must be finite and > 0");
}

}  // namespace
}  // namespace pliant::model
