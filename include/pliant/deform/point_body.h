// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A moving object as a set of points, each with its own material (Phillips-Grafflin 2017,
/// §3.2.2: the robot is a voxel set; ISRR 2015 code stores it as a point list).
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/material_shape.h>

namespace pliant::deform {

/// Options for sampling shapes into a PointBody.
struct PointBodySamplingParams {
  /// Keep lattice points that no shape covers, as Empty points. They cost nothing but take
  /// part in the out-of-bounds test, which reproduces the thesis' A* (its whole robot bounding
  /// grid had to be inside the environment).
  bool include_empty = false;
  /// Explicit lattice range (inclusive, in cells); if unset the shapes' bounds are used.
  bool use_lattice_range = false;
  /// First lattice cell (multiples of the resolution along each body axis).
  Eigen::Vector3i lattice_min = Eigen::Vector3i::Zero();
  /// Last lattice cell.
  Eigen::Vector3i lattice_max = Eigen::Vector3i::Zero();
};

/// Points in the body frame B with per-point materials, stored structure-of-arrays in floats
/// for the cost kernel. Immutable after construction; share it between threads.
class PointBody final {
 public:
  /// @param points_B point positions in B (metres); @param materials one per point.
  /// @throws std::invalid_argument if empty, sizes differ, a point is non-finite, or a
  ///         material is invalid (the message names the point index).
  PointBody(const std::vector<Eigen::Vector3d>& points_B, std::vector<DeformationVoxel> materials);

  /// Samples shapes (posed in B) on the lattice {k · resolution} of B: a lattice point takes
  /// the material of the last shape containing it. @throws std::invalid_argument for a bad
  /// resolution or shape, or if no point results.
  static PointBody FromShapes(const std::vector<MaterialShape>& shapes_B, double resolution,
                              const PointBodySamplingParams& params = {});

  /// One point per cell centre of a body grid (whose X_WG is read as X_BG). Cells that are
  /// not material are dropped unless `include_empty`. @throws if no point results.
  static PointBody FromGrid(const grid::VoxelGrid<DeformationVoxel>& body_grid, bool include_empty = false);

  /// Number of points.
  int size() const { return static_cast<int>(x_.size()); }
  /// Position of point i in B.
  Eigen::Vector3d point(int i) const { return Eigen::Vector3d(x_[i], y_[i], z_[i]); }
  /// Material of point i.
  const DeformationVoxel& material(int i) const { return materials_[static_cast<std::size_t>(i)]; }
  /// Largest distance of a point from the body origin, metres.
  double radius() const { return radius_; }
  /// Structure-of-arrays views for kernels.
  const float* x() const { return x_.data(); }
  const float* y() const { return y_.data(); }
  const float* z() const { return z_.data(); }
  const float* deformability() const { return d_.data(); }
  const float* sensitivity() const { return s_.data(); }

 private:
  std::vector<DeformationVoxel> materials_;
  std::vector<float> x_, y_, z_, d_, s_;
  double radius_ = 0.0;
};

}  // namespace pliant::deform
