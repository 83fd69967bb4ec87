// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Shape validation, containment, bounds and rasterization (material_shape.h).

#include <pliant/deform/material_shape.h>

#include <algorithm>
#include <cmath>

#include <pliant/core/error.h>

namespace pliant::deform {

void ValidateMaterialShape(const MaterialShape& s) {
  const std::string who = "shape '" + s.name + "'";
  PLIANT_THROW_UNLESS(s.pose.matrix().allFinite(), who << ": pose has non-finite entries");
  if (s.kind == ShapeKind::kBox) {
    PLIANT_THROW_UNLESS(s.size.allFinite() && (s.size.array() > 0.0).all(),
                        who << ": box size must be finite and > 0, got (" << s.size.transpose() << ")");
  } else if (s.kind == ShapeKind::kSphere) {
    PLIANT_THROW_UNLESS(std::isfinite(s.radius) && s.radius > 0.0,
                        who << ": sphere radius must be finite and > 0, got " << s.radius);
  } else {
    PLIANT_THROW_UNLESS(std::isfinite(s.radius) && s.radius > 0.0,
                        who << ": cylinder radius must be finite and > 0, got " << s.radius);
    PLIANT_THROW_UNLESS(std::isfinite(s.length) && s.length > 0.0,
                        who << ": cylinder length must be finite and > 0, got " << s.length);
  }
  ValidateDeformationVoxel(s.material, who);
}

namespace {

// ShapeContains for a point already in the shape's frame: RasterizeShapes inverts each pose once,
// not once per cell (the same X_SP, so the same result bit for bit).
bool ContainsInShapeFrame(const MaterialShape& s, const Eigen::Vector3d& p_S, double inflate) {
  constexpr double kSlack = 1e-9;
  if (s.kind == ShapeKind::kBox)
    return (p_S.cwiseAbs().array() <= (0.5 * s.size.array() + inflate + kSlack)).all();
  const double r = s.radius + inflate + kSlack;
  if (s.kind == ShapeKind::kSphere) return p_S.squaredNorm() <= r * r;
  return std::abs(p_S.z()) <= 0.5 * s.length + inflate + kSlack && p_S.head<2>().squaredNorm() <= r * r;
}

}  // namespace

bool ShapeContains(const MaterialShape& s, const Eigen::Vector3d& p_P, double inflate) {
  return ContainsInShapeFrame(s, s.pose.inverse() * p_P, inflate);
}

Eigen::AlignedBox3d ShapeBounds(const MaterialShape& s, double inflate) {
  const Eigen::Vector3d half = s.kind == ShapeKind::kBox      ? Eigen::Vector3d(0.5 * s.size)
                               : s.kind == ShapeKind::kSphere ? Eigen::Vector3d::Constant(s.radius)
                                                              : Eigen::Vector3d(s.radius, s.radius, 0.5 * s.length);
  const Eigen::Vector3d h = (half.array() + std::max(inflate, 0.0)).matrix();
  Eigen::AlignedBox3d box;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(), (c & 4) ? h.z() : -h.z());
    box.extend(s.pose * corner);
  }
  return box;
}

void RasterizeShapes(const std::vector<MaterialShape>& shapes, double padding,
                     grid::VoxelGrid<DeformationVoxel>* grid) {
  PLIANT_THROW_UNLESS(std::isfinite(padding) && padding >= 0.0,
                      "RasterizeShapes: padding must be finite and >= 0, got " << padding);
  const grid::GridGeometry& g = grid->geometry();
  for (const MaterialShape& s : shapes) {
    ValidateMaterialShape(s);
    const double inflate = s.material == DeformationVoxel::Empty() ? -padding : padding;
    // Bounds of the shape in grid cell coordinates (rotate the world AABB into G).
    const Eigen::AlignedBox3d bounds_P = ShapeBounds(s, inflate);
    Eigen::AlignedBox3d bounds_G;
    for (int c = 0; c < 8; ++c)
      bounds_G.extend(g.X_GW() * bounds_P.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
    grid::GridIndex lo, hi;
    for (int a = 0; a < 3; ++a) {
      // Clamp in double before converting so far-away shapes cannot overflow the int cast.
      const double n = g.dims()[a];
      lo[a] = static_cast<int>(std::clamp(std::floor(bounds_G.min()[a] / g.resolution() - 0.5), 0.0, n));
      hi[a] = static_cast<int>(std::clamp(std::ceil(bounds_G.max()[a] / g.resolution()), -1.0, n - 1.0));
    }
    const Eigen::Isometry3d X_SP = s.pose.inverse();
    for (int k = lo.z(); k <= hi.z(); ++k)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int i = lo.x(); i <= hi.x(); ++i) {
          const grid::GridIndex cell(i, j, k);
          if (ContainsInShapeFrame(s, X_SP * g.CellCenter(cell), inflate)) (*grid)[g.LinearIndex(cell)] = s.material;
        }
  }
}

}  // namespace pliant::deform
