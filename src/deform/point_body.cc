// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// PointBody's validating constructor and samplers (point_body.h).

#include <pliant/deform/point_body.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <pliant/core/error.h>

namespace pliant::deform {

PointBody::PointBody(const std::vector<Eigen::Vector3d>& points_B, std::vector<DeformationVoxel> materials)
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

PointBody PointBody::FromShapes(const std::vector<MaterialShape>& shapes_B, double resolution,
                                const PointBodySamplingParams& params) {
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

PointBody PointBody::FromGrid(const grid::VoxelGrid<DeformationVoxel>& body_grid, bool include_empty) {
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

}  // namespace pliant::deform
