// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of surface_normal_grid.h.
#include <pliant/sim/surface_normal_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <pliant/core/error.h>

namespace pliant::sim {

SurfaceNormalGrid::SurfaceNormalGrid(std::shared_ptr<const grid::SignedDistanceField> sdf) : sdf_(std::move(sdf)) {
  PLIANT_THROW_UNLESS(sdf_ != nullptr, "SurfaceNormalGrid: the SDF is null");
  const grid::GridGeometry& g = sdf_->geometry();
  const grid::VoxelGrid<float>& d = sdf_->distances();
  slot_.assign(static_cast<std::size_t>(g.num_cells()), -1);
  const grid::GridIndex n = g.dims();
  for (std::int64_t linear = 0; linear < g.num_cells(); ++linear) {
    if (!(d[linear] < 0.0f)) continue;
    const grid::GridIndex c = g.IndexOf(linear);
    Eigen::Vector3d gradient_G;
    for (int axis = 0; axis < 3; ++axis) {
      grid::GridIndex lo = c, hi = c;
      lo[axis] = std::max(c[axis] - 1, 0);
      hi[axis] = std::min(c[axis] + 1, n[axis] - 1);
      const int span = hi[axis] - lo[axis];
      gradient_G[axis] = span == 0 ? 0.0 : (d.at(hi) - d.at(lo)) / span;
    }
    CellNormals cell;
    const double norm = gradient_G.norm();
    if (norm > 0.0 && std::isfinite(norm)) {
      cell.normals[0] = (g.X_WG().linear() * (gradient_G / norm)).cast<float>();
      cell.count = 1;
    }
    PLIANT_THROW_UNLESS(cells_.size() < static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()),
                        "SurfaceNormalGrid: too many filled cells");
    slot_[static_cast<std::size_t>(linear)] = static_cast<std::int32_t>(cells_.size());
    cells_.push_back(cell);
  }
}

void SurfaceNormalGrid::AddBox(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half_extents) {
  PLIANT_THROW_UNLESS(half_extents.allFinite() && (half_extents.array() > 0.0).all(),
                      "SurfaceNormalGrid::AddBox: half extents must be finite and > 0, got "
                          << half_extents.transpose());
  PLIANT_THROW_UNLESS(X_WB.matrix().allFinite(), "SurfaceNormalGrid::AddBox: the box pose is not finite");
  const grid::GridGeometry& g = geometry();
  const double band = 1.5 * g.resolution();
  const double slack = 1e-9 * g.resolution();
  const Eigen::Isometry3d X_BW = X_WB.inverse();
  // Only cells within the box's bounding box in the grid can qualify.
  const Eigen::Isometry3d X_GB = g.X_GW() * X_WB;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p_B((corner & 1 ? 1 : -1) * half_extents.x(), (corner & 2 ? 1 : -1) * half_extents.y(),
                              (corner & 4 ? 1 : -1) * half_extents.z());
    const Eigen::Vector3d p_G = X_GB * p_B / g.resolution();
    lo = lo.cwiseMin(p_G);
    hi = hi.cwiseMax(p_G);
  }
  grid::GridIndex first, last;
  for (int axis = 0; axis < 3; ++axis) {
    first[axis] = static_cast<int>(std::clamp(std::floor(lo[axis]) - 1.0, 0.0, g.dims()[axis] - 1.0));
    last[axis] = static_cast<int>(std::clamp(std::ceil(hi[axis]) + 1.0, 0.0, g.dims()[axis] - 1.0));
  }
  for (int k = first.z(); k <= last.z(); ++k)
    for (int j = first.y(); j <= last.y(); ++j)
      for (int i = first.x(); i <= last.x(); ++i) {
        const grid::GridIndex c(i, j, k);
        const std::int32_t slot = slot_[static_cast<std::size_t>(g.LinearIndex(c))];
        if (slot < 0) continue;
        const Eigen::Vector3d p_B = X_BW * g.CellCenter(c);
        if (((p_B.cwiseAbs() - half_extents).array() > slack).any()) continue;  // outside the box
        CellNormals cell;
        cell.from_box = true;
        for (int axis = 0; axis < 3; ++axis) {
          if (std::abs(p_B[axis]) < half_extents[axis] - band) continue;
          const Eigen::Vector3d n_W = X_WB.linear().col(axis) * (p_B[axis] < 0.0 ? -1.0 : 1.0);
          cell.normals[cell.count] = n_W.cast<float>();
          cell.entries[cell.count] = (-n_W).cast<float>();
          ++cell.count;
        }
        if (cell.count > 0) cells_[static_cast<std::size_t>(slot)] = cell;
      }
}

const CellNormals* SurfaceNormalGrid::Cell(const grid::GridIndex& index) const {
  const grid::GridGeometry& g = geometry();
  if (!g.Contains(index)) throw std::out_of_range("SurfaceNormalGrid::Cell: index outside the grid");
  const std::int32_t slot = slot_[static_cast<std::size_t>(g.LinearIndex(index))];
  return slot < 0 ? nullptr : &cells_[static_cast<std::size_t>(slot)];
}

std::optional<Eigen::Vector3d> SurfaceNormalGrid::Lookup(const Eigen::Vector3d& p_W,
                                                         const Eigen::Vector3d& motion_W) const {
  const std::optional<grid::GridIndex> index = geometry().WorldToIndex(p_W);
  if (!index) return std::nullopt;
  const CellNormals* cell = Cell(*index);
  if (cell == nullptr || cell->count == 0) return std::nullopt;
  int best = 0;
  if (cell->from_box && cell->count > 1) {
    const Eigen::Vector3f m = motion_W.cast<float>();
    for (int i = 1; i < cell->count; ++i)
      if (cell->entries[i].dot(m) > cell->entries[best].dot(m)) best = i;
  }
  return cell->normals[best].cast<double>();
}

}  // namespace pliant::sim
