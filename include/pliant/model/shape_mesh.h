// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Closed, outward-oriented triangle meshes of boxes, cylinders and spheres (URDF collision
/// primitives and scenario shapes), for exact mesh–mesh checks of primitive geometry.
///
/// Boxes are exact (12 triangles). Cylinders and spheres are convex polyhedra that
/// *circumscribe* the solid (every face plane lies at distance >= r from the axis or centre),
/// so a polyhedron check never misses a true contact; it may report contact up to
/// r·(1/cos(π/n) − 1) early for a cylinder of n sides (0.48 % of r at n = 32) and similarly
/// for a sphere. Triangles are counter-clockwise seen from outside (ComputeSignedVolume > 0).
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include <pliant/core/error.h>
#include <pliant/deform/material_shape.h>
#include <pliant/model/kinematic_tree.h>
#include <pliant/model/triangle_mesh.h>

namespace pliant::model {

/// Sides of the cylinder and sphere polyhedra unless a caller asks otherwise.
inline constexpr int kDefaultShapeSegments = 32;

/// A box of full extents `size` centred on the origin, axis-aligned (8 vertices, 12 triangles).
/// @throws std::invalid_argument unless every extent is finite and > 0.
inline TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size) {
  PLIANT_THROW_UNLESS(size.allFinite() && (size.array() > 0.0).all(),
                      "MakeBoxMesh: size must be finite and > 0, got (" << size.transpose() << ")");
  TriangleMesh mesh;
  const Eigen::Vector3d h = 0.5 * size;
  for (int c = 0; c < 8; ++c)  // bit 0: x, bit 1: y, bit 2: z
    mesh.vertices.emplace_back((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(), (c & 4) ? h.z() : -h.z());
  // Two triangles per face, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.emplace_back(f[0], f[1], f[2]);
    mesh.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return mesh;
}

/// A cylinder of `radius` and `length` along z, centred on the origin, as a prism over a
/// regular `segments`-gon whose edges are tangent to the circle (circumscribed: vertex radius
/// radius / cos(π/segments)), with flat caps.
/// @throws std::invalid_argument for a non-positive or non-finite radius or length, or
///         segments < 3.
inline TriangleMesh MakeCylinderMesh(double radius, double length, int segments = kDefaultShapeSegments) {
  PLIANT_THROW_UNLESS(std::isfinite(radius) && radius > 0.0, "MakeCylinderMesh: radius must be finite and > 0, got "
                                                                 << radius);
  PLIANT_THROW_UNLESS(std::isfinite(length) && length > 0.0, "MakeCylinderMesh: length must be finite and > 0, got "
                                                                 << length);
  PLIANT_THROW_UNLESS(segments >= 3, "MakeCylinderMesh: segments must be >= 3, got " << segments);
  TriangleMesh mesh;
  const double rv = radius / std::cos(M_PI / segments);
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * M_PI * k / segments;
    mesh.vertices.emplace_back(rv * std::cos(a), rv * std::sin(a), -0.5 * length);
    mesh.vertices.emplace_back(rv * std::cos(a), rv * std::sin(a), 0.5 * length);
  }
  const int bottom = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, -0.5 * length);
  mesh.vertices.emplace_back(0.0, 0.0, 0.5 * length);
  const int top = bottom + 1;
  for (int k = 0; k < segments; ++k) {
    const int b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % segments), t1 = b1 + 1;
    mesh.triangles.emplace_back(b0, b1, t1);  // side
    mesh.triangles.emplace_back(b0, t1, t0);
    mesh.triangles.emplace_back(bottom, b1, b0);  // caps
    mesh.triangles.emplace_back(top, t0, t1);
  }
  return mesh;
}

/// A sphere of `radius` centred on the origin: a latitude–longitude polyhedron with `segments`
/// meridians and segments / 2 bands, scaled about the centre so that its nearest face plane
/// lies at `radius` (it contains the sphere). @throws std::invalid_argument for a non-positive
/// or non-finite radius, or segments < 4.
inline TriangleMesh MakeSphereMesh(double radius, int segments = kDefaultShapeSegments) {
  PLIANT_THROW_UNLESS(std::isfinite(radius) && radius > 0.0, "MakeSphereMesh: radius must be finite and > 0, got "
                                                               << radius);
  PLIANT_THROW_UNLESS(segments >= 4, "MakeSphereMesh: segments must be >= 4, got " << segments);
  const int bands = segments / 2;
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0.0, 0.0, -1.0);  // south pole
  for (int i = 1; i < bands; ++i) {
    const double polar = M_PI * i / bands;  // from the south pole
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * M_PI * k / segments;
      mesh.vertices.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar));
    }
  }
  const int north = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0.0, 0.0, 1.0);
  auto ring = [segments](int i, int k) { return 1 + (i - 1) * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) {
    mesh.triangles.emplace_back(0, ring(1, k + 1), ring(1, k));
    mesh.triangles.emplace_back(north, ring(bands - 1, k), ring(bands - 1, k + 1));
    for (int i = 1; i + 1 < bands; ++i) {
      mesh.triangles.emplace_back(ring(i, k), ring(i, k + 1), ring(i + 1, k + 1));
      mesh.triangles.emplace_back(ring(i, k), ring(i + 1, k + 1), ring(i + 1, k));
    }
  }
  // The unit polyhedron is inscribed; its nearest face plane sets the scale that circumscribes.
  double nearest = 1.0;
  Eigen::Vector3d a, b, c;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    TriangleCorners(mesh, t, &a, &b, &c);
    nearest = std::min(nearest, std::abs((b - a).cross(c - a).normalized().dot(a)));
  }
  for (Eigen::Vector3d& v : mesh.vertices) v *= radius / nearest;
  return mesh;
}

/// The mesh of a scenario shape, posed in its parent frame (shape.pose applied).
/// @throws std::invalid_argument for an invalid shape (deform::ValidateMaterialShape).
inline TriangleMesh MakeShapeMesh(const deform::MaterialShape& shape, int segments = kDefaultShapeSegments) {
  deform::ValidateMaterialShape(shape);
  const TriangleMesh mesh_S = shape.kind == deform::ShapeKind::kBox      ? MakeBoxMesh(shape.size)
                              : shape.kind == deform::ShapeKind::kSphere ? MakeSphereMesh(shape.radius, segments)
                                                                         : MakeCylinderMesh(shape.radius, shape.length, segments);
  return TransformMesh(mesh_S, Eigen::Affine3d(shape.pose.matrix()));
}

/// The mesh of a box, cylinder or sphere collision geometry, posed in the link frame (X_LG
/// applied). Mesh geometry is a file (io::LoadTriangleMesh reads it).
/// @throws std::invalid_argument for GeometryType::kMesh or invalid sizes.
inline TriangleMesh MakeGeometryMesh(const CollisionGeometry& geometry, int segments = kDefaultShapeSegments) {
  PLIANT_THROW_UNLESS(geometry.type != GeometryType::kMesh,
                      "MakeGeometryMesh: collision '" << geometry.name << "' is a mesh file (" << geometry.mesh_path
                                                      << "); load it with io::LoadTriangleMesh");
  const TriangleMesh mesh_G = geometry.type == GeometryType::kBox      ? MakeBoxMesh(geometry.size)
                              : geometry.type == GeometryType::kSphere ? MakeSphereMesh(geometry.radius, segments)
                                                                       : MakeCylinderMesh(geometry.radius, geometry.length, segments);
  return TransformMesh(mesh_G, Eigen::Affine3d(geometry.X_LG.matrix()));
}

}  // namespace pliant::model
