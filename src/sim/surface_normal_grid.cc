// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of surface_normal_grid.h.
#include <pliant/sim/surface_normal_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include <pliant/core/error.h>

namespace pliant::sim {

namespace {

// Calls visit(cell, slot) for every filled cell (slot >= 0) whose index lies in the grid-frame
// box [lo_G, hi_G] (in cell units) grown by `margin` cells.
template <typename Visit>
void VisitFilledCells(const grid::GridGeometry& g, const std::vector<std::int32_t>& slots, const Eigen::Vector3d& lo_G,
                      const Eigen::Vector3d& hi_G, double margin, Visit&& visit) {
  grid::GridIndex first, last;
  for (int axis = 0; axis < 3; ++axis) {
    const double from = std::floor(lo_G[axis] - margin), to = std::ceil(hi_G[axis] + margin);
    if (to < 0.0 || from > g.dims()[axis] - 1.0) return;  // misses the grid
    first[axis] = static_cast<int>(std::clamp(from, 0.0, g.dims()[axis] - 1.0));
    last[axis] = static_cast<int>(std::clamp(to, 0.0, g.dims()[axis] - 1.0));
  }
  for (int k = first.z(); k <= last.z(); ++k)
    for (int j = first.y(); j <= last.y(); ++j)
      for (int i = first.x(); i <= last.x(); ++i) {
        const grid::GridIndex cell(i, j, k);
        const std::int32_t slot = slots[static_cast<std::size_t>(g.LinearIndex(cell))];
        if (slot >= 0) visit(cell, slot);
      }
}

}  // namespace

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
      // lo and hi are clamped into the grid: unchecked access (this loop visits every filled cell).
      gradient_G[axis] = span == 0 ? 0.0 : (d[g.LinearIndex(hi)] - d[g.LinearIndex(lo)]) / span;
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
  PLIANT_THROW_UNLESS(
      half_extents.allFinite() && (half_extents.array() > 0.0).all(),
      "SurfaceNormalGrid::AddBox: half extents must be finite and > 0, got " << half_extents.transpose());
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
  VisitFilledCells(g, slot_, lo, hi, 1.0, [&](const grid::GridIndex& c, std::int32_t slot) {
    const Eigen::Vector3d p_B = X_BW * g.CellCenter(c);
    if (((p_B.cwiseAbs() - half_extents).array() > slack).any()) return;  // outside the box
    CellNormals cell;
    cell.from_box = true;
    for (int axis = 0; axis < 3; ++axis) {
      if (std::abs(p_B[axis]) < half_extents[axis] - band) continue;
      const double side = p_B[axis] < 0.0 ? -1.0 : 1.0;
      const Eigen::Vector3d n_W = X_WB.linear().col(axis) * side;
      // A face is a surface only where free space lies beyond it: not on the grid's
      // boundary, not against other material (a wall box inside a fill, a carved box's rim).
      Eigen::Vector3d on_face_B = p_B;
      on_face_B[axis] = side * half_extents[axis];
      const std::optional<grid::GridIndex> beyond = g.WorldToIndex(X_WB * on_face_B + 0.5 * g.resolution() * n_W);
      if (!beyond || !(sdf_->distances().at(*beyond) > 0.0f)) continue;
      cell.normals[cell.count] = n_W.cast<float>();
      cell.entries[cell.count] = (-n_W).cast<float>();
      cell.offsets[cell.count] = static_cast<float>(n_W.dot(X_WB * on_face_B));
      ++cell.count;
    }
    if (cell.count > 0) cells_[static_cast<std::size_t>(slot)] = cell;
  });
}

namespace {

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, §5.1.5).
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

void SurfaceNormalGrid::AddTriangles(const model::TriangleMesh& mesh_W) {
  model::ValidateTriangleMesh(mesh_W, "SurfaceNormalGrid::AddTriangles");
  const grid::GridGeometry& g = geometry();
  const double band = 1.5 * g.resolution();
  // Per touched cell: (distance, normal) of the nearest triangles, at most three distinct normals.
  struct Near {
    double distance;
    Eigen::Vector3d normal;
    double offset;  // the nearest such triangle's plane
  };
  std::unordered_map<std::int32_t, std::vector<Near>> near;  // by slot; meshes touch few cells
  for (std::size_t t = 0; t < mesh_W.num_triangles(); ++t) {
    Eigen::Vector3d a, b, c;
    model::TriangleCorners(mesh_W, t, &a, &b, &c);
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    if (!(cross.norm() > 1e-12 * (b - a).squaredNorm() + 1e-300)) continue;  // degenerate
    const Eigen::Vector3d normal = cross.normalized();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Eigen::Vector3d& v : {a, b, c}) {
      const Eigen::Vector3d v_G = g.X_GW() * v / g.resolution();
      lo = lo.cwiseMin(v_G);
      hi = hi.cwiseMax(v_G);
    }
    VisitFilledCells(g, slot_, lo, hi, 1.5, [&](const grid::GridIndex& cell, std::int32_t slot) {
      const Eigen::Vector3d centre = g.CellCenter(cell);
      const double distance = (ClosestPointOnTriangle(centre, a, b, c) - centre).norm();
      if (distance > band) return;
      std::vector<Near>& list = near[slot];
      auto same = std::find_if(list.begin(), list.end(), [&](const Near& n) { return n.normal.dot(normal) > 0.999; });
      if (same == list.end()) {
        list.push_back(Near{distance, normal, normal.dot(a)});
      } else if (distance < same->distance) {
        *same = Near{distance, same->normal, same->normal.dot(a)};
      }
    });
  }
  for (auto& [slot, list] : near) {
    std::sort(list.begin(), list.end(), [](const Near& x, const Near& y) { return x.distance < y.distance; });
    CellNormals cell;
    cell.from_box = true;
    for (const Near& n : list) {
      if (cell.count == 3) break;
      cell.normals[cell.count] = n.normal.cast<float>();
      cell.entries[cell.count] = (-n.normal).cast<float>();
      cell.offsets[cell.count] = static_cast<float>(n.offset);
      ++cell.count;
    }
    cells_[static_cast<std::size_t>(slot)] = cell;
  }
}

const CellNormals* SurfaceNormalGrid::Cell(const grid::GridIndex& index) const {
  const grid::GridGeometry& g = geometry();
  if (!g.Contains(index)) throw std::out_of_range("SurfaceNormalGrid::Cell: index outside the grid");
  const std::int32_t slot = slot_[static_cast<std::size_t>(g.LinearIndex(index))];
  return slot < 0 ? nullptr : &cells_[static_cast<std::size_t>(slot)];
}

std::optional<SurfaceNormal> SurfaceNormalGrid::Lookup(const Eigen::Vector3d& p_W,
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
  SurfaceNormal out;
  out.normal = cell->normals[best].cast<double>();
  if (cell->from_box) out.depth = static_cast<double>(cell->offsets[best]) - out.normal.dot(p_W);
  return out;
}

}  // namespace pliant::sim
