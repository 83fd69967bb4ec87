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
  PointBody(const std::vector<Eigen::Vector3d>& points_B, std::vector<DeformationVoxel> materials)
      : materials_(std::move(materials)) {
    PLIANT_THROW_UNLESS(!points_B.empty(), "PointBody: a body needs at least one point");
    PLIANT_THROW_UNLESS(points_B.size() == materials_.size(), "PointBody: " << points_B.size() << " points but "
                                                                            << materials_.size() << " materials");
    x_.reserve(points_B.size());
    y_.reserve(points_B.size());
    z_.reserve(points_B.size());
    for (std::size_t i = 0; i < points_B.size(); ++i) {
      PLIANT_THROW_UNLESS(points_B[i].allFinite(), "PointBody: point " << i << " is not finite");
      ValidateDeformationVoxel(materials_[i], "PointBody: point " + std::to_string(i));
      x_.push_back(static_cast<float>(points_B[i].x()));
      y_.push_back(static_cast<float>(points_B[i].y()));
      z_.push_back(static_cast<float>(points_B[i].z()));
      d_.push_back(materials_[i].deformability);
      s_.push_back(materials_[i].sensitivity);
      radius_ = std::max(radius_, points_B[i].norm());
    }
  }

  /// Samples shapes (posed in B) on the lattice {k · resolution} of B: a lattice point takes
  /// the material of the last shape containing it. @throws std::invalid_argument for a bad
  /// resolution or shape, or if no point results.
  static PointBody FromShapes(const std::vector<MaterialShape>& shapes_B, double resolution,
                              const PointBodySamplingParams& params = {}) {
    PLIANT_THROW_UNLESS(std::isfinite(resolution) && resolution > 0.0,
                        "PointBody::FromShapes: resolution must be finite and > 0, got " << resolution);
    Eigen::Vector3i lo = params.lattice_min, hi = params.lattice_max;
    if (!params.use_lattice_range) {
      PLIANT_THROW_UNLESS(!shapes_B.empty(), "PointBody::FromShapes: no shapes and no lattice range");
      Eigen::AlignedBox3d bounds;
      for (const MaterialShape& s : shapes_B) {
        ValidateMaterialShape(s);
        bounds.extend(ShapeBounds(s, 0.0));
      }
      for (int a = 0; a < 3; ++a) {
        lo[a] = static_cast<int>(std::floor(bounds.min()[a] / resolution - 1e-9));
        hi[a] = static_cast<int>(std::ceil(bounds.max()[a] / resolution + 1e-9));
      }
    }
    PLIANT_THROW_UNLESS((hi.array() >= lo.array()).all(), "PointBody::FromShapes: empty lattice range");
    // A grid whose cell centres are the lattice points: frame G at (lo − ½) · resolution in B.
    Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
    X_BG.translation() = (lo.cast<double>().array() - 0.5).matrix() * resolution;
    grid::VoxelGrid<DeformationVoxel> lattice(grid::GridGeometry(X_BG, resolution, hi - lo + Eigen::Vector3i::Ones()),
                                              DeformationVoxel::Empty());
    RasterizeShapes(shapes_B, 0.0, &lattice);
    return FromGrid(lattice, params.include_empty);
  }

  /// One point per cell centre of a body grid (whose X_WG is read as X_BG). Cells that are
  /// not material are dropped unless `include_empty`. @throws if no point results.
  static PointBody FromGrid(const grid::VoxelGrid<DeformationVoxel>& body_grid, bool include_empty = false) {
    std::vector<Eigen::Vector3d> points;
    std::vector<DeformationVoxel> materials;
    const grid::GridGeometry& g = body_grid.geometry();
    for (std::int64_t i = 0; i < g.num_cells(); ++i) {
      if (!include_empty && !body_grid[i].is_material()) continue;
      points.push_back(g.CellCenter(g.IndexOf(i)));
      materials.push_back(body_grid[i]);
    }
    PLIANT_THROW_UNLESS(!points.empty(), "PointBody::FromGrid: the body grid has no material cells");
    return PointBody(points, std::move(materials));
  }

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
