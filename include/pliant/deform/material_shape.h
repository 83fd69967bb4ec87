// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Boxes, cylinders and spheres carrying a material, and their rasterisation into a voxel grid, with
/// the obstacle padding of Phillips-Grafflin 2017 §3.3 (the ISRR 2015 planner enlarged every
/// obstacle so the planner's geometry matched the simulator's edge effects).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/deformation_voxel.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::deform {

/// Solid primitive kinds.
enum class ShapeKind {
  kBox,       ///< Axis-aligned in its own frame, centred on its origin; `size` = full extents.
  kCylinder,  ///< Axis along its own z, centred on its origin; `radius`, `length`.
  kSphere,    ///< Centred on its origin; `radius`.
};

/// A solid with a material, placed by `pose` (X_PS: shape frame in its parent — the world for
/// environments, the body frame for bodies).
struct MaterialShape {
  std::string name;                                  ///< For error messages and pictures.
  ShapeKind kind = ShapeKind::kBox;                  ///< Primitive.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_PS.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    ///< Box full extents, metres.
  double radius = 0.0;                               ///< Cylinder or sphere radius, metres.
  double length = 0.0;                               ///< Cylinder length along z, metres.
  DeformationVoxel material = DeformationVoxel::Empty();  ///< Written into covered cells.
};

/// @throws std::invalid_argument for non-finite poses, non-positive box sizes, cylinder
///         radius/length, sphere radius, or an invalid material; the message names the shape.
void ValidateMaterialShape(const MaterialShape& s);

/// True if p_P (in the shape's parent frame) lies inside the shape grown by `inflate` metres
/// on every face (negative shrinks). Boundary points count as inside (1e-9 m slack).
bool ShapeContains(const MaterialShape& s, const Eigen::Vector3d& p_P, double inflate);

/// Axis-aligned bounds of a shape (grown by `inflate`) in its parent frame.
Eigen::AlignedBox3d ShapeBounds(const MaterialShape& s, double inflate);

/// Writes each shape's material into every cell whose centre it contains, in order (later
/// shapes overwrite earlier ones, so an Empty shape carves a hole).
///
/// Padding (metres, >= 0): material shapes grow by `padding` on every face and empty shapes
/// shrink by it, so a wall with a carved hole is dilated consistently (the hole narrows).
/// Padding is a scene-building choice for planning; evaluate given paths without it.
/// @throws std::invalid_argument for an invalid shape or a negative/non-finite padding.
void RasterizeShapes(const std::vector<MaterialShape>& shapes, double padding,
                     grid::VoxelGrid<DeformationVoxel>* grid);

}  // namespace pliant::deform
