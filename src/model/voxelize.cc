// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Mesh voxelization (voxelize.h): surface slabs, outside flood fill, rasterizing and sampling.

#include <pliant/model/voxelize.h>

#include <array>
#include <limits>

namespace pliant::model {

/// @cond internal
namespace voxelize_internal {

/// False if `axis` separates the triangle (v0, v1, v2; box at the origin) from the box.
bool OverlapOnAxis(const Eigen::Vector3d& axis, const Eigen::Vector3d& v0, const Eigen::Vector3d& v1,
                   const Eigen::Vector3d& v2, const Eigen::Vector3d& half) {
  const double p0 = axis.dot(v0), p1 = axis.dot(v1), p2 = axis.dot(v2);
  const double r = half.dot(axis.cwiseAbs());
  return !(std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r);
}

/// Converts a cell coordinate to an index clamped to [lo, hi] without overflowing the int cast.
int ClampToIndex(double value, int lo, int hi) {
  return static_cast<int>(std::clamp(value, static_cast<double>(lo), static_cast<double>(hi)));
}

/// Marks the surface cells of triangles whose cell range meets the z-slab [k_begin, k_end).
/// `u` holds the vertices in cell units of G (p_G / resolution); cell (i,j,k) is the closed box
/// [i,i+1]x[j,j+1]x[k,k+1].
void MarkSurfaceSlab(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& u,
                     const grid::GridIndex& dims, int k_begin, int k_end, MeshCell* cells) {
  const Eigen::Vector3d half(0.5, 0.5, 0.5);
  const std::int64_t nx = dims.x(), nxy = nx * dims.y();
  std::array<Eigen::Vector3d, 9> edge_axes;
  for (const Eigen::Vector3i& tri : mesh.triangles) {
    const Eigen::Vector3d& a = u[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3d& b = u[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3d& c = u[static_cast<std::size_t>(tri[2])];
    const Eigen::Vector3d lo_u = a.cwiseMin(b).cwiseMin(c), hi_u = a.cwiseMax(b).cwiseMax(c);
    if ((hi_u.array() < 0.0).any() || (lo_u.array() > dims.cast<double>().array()).any()) continue;
    // Cells whose closed box meets the triangle's bounding box (a coordinate exactly on a face
    // touches both cells); this settles the three box-normal axes of the test.
    const Eigen::Vector3d first = (lo_u.array().ceil() - 1.0).matrix(), last = hi_u.array().floor().matrix();
    grid::GridIndex lo, hi;
    for (int d = 0; d < 3; ++d) {
      lo[d] = ClampToIndex(first[d], 0, dims[d] - 1);
      hi[d] = ClampToIndex(last[d], 0, dims[d] - 1);
    }
    // A triangle whose (unclamped) box range is one cell meets that cell: nothing left to test.
    const bool single_cell = (first.array() == last.array()).all();
    lo.z() = std::max(lo.z(), k_begin);
    hi.z() = std::min(hi.z(), k_end - 1);
    if (lo.z() > hi.z()) continue;
    const std::array<Eigen::Vector3d, 3> edges{b - a, c - b, a - c};
    const Eigen::Vector3d normal = edges[0].cross(edges[1]);
    for (int d = 0; d < 3; ++d)
      for (int e = 0; e < 3; ++e)
        edge_axes[static_cast<std::size_t>(3 * d + e)] = Eigen::Vector3d::Unit(d).cross(edges[static_cast<std::size_t>(e)]);
    for (int k = lo.z(); k <= hi.z(); ++k)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int i = lo.x(); i <= hi.x(); ++i) {
          MeshCell& cell = cells[i + nx * j + nxy * k];
          if (cell == MeshCell::kSurface) continue;
          bool overlap = single_cell;
          if (!overlap) {  // the triangle plane and the 9 edge axes
            const Eigen::Vector3d center(i + 0.5, j + 0.5, k + 0.5);
            const Eigen::Vector3d v0 = a - center, v1 = b - center, v2 = c - center;
            overlap = OverlapOnAxis(normal, v0, v1, v2, half);
            for (std::size_t x = 0; overlap && x < edge_axes.size(); ++x)
              overlap = OverlapOnAxis(edge_axes[x], v0, v1, v2, half);
          }
          if (overlap) cell = MeshCell::kSurface;
        }
  }
}

/// Flood-fills kOutside (6-connected) from the border through non-surface cells; the rest
/// stays kInterior. On entry every non-surface cell holds kInterior. Scanline fill: each seed
/// grows into its whole x-run, then seeds the runs it touches in the four neighbouring rows.
void FloodOutside(const grid::GridIndex& dims, MeshCell* cells) {
  const int nx = dims.x(), ny = dims.y(), nz = dims.z();
  auto row = [&](int j, int k) { return cells + static_cast<std::int64_t>(nx) * (j + static_cast<std::int64_t>(ny) * k); };
  std::vector<std::array<int, 3>> stack;  // (i, j, k) seeds
  // Pushes one seed per run of kInterior cells within [l, r] of row (j, k).
  auto seed_runs = [&](int l, int r, int j, int k) {
    const MeshCell* cell = row(j, k);
    for (int i = l; i <= r; ++i) {
      if (cell[i] != MeshCell::kInterior) continue;
      stack.push_back({i, j, k});
      while (i <= r && cell[i] == MeshCell::kInterior) ++i;
    }
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      if (j == 0 || k == 0 || j == ny - 1 || k == nz - 1) {
        seed_runs(0, nx - 1, j, k);
      } else {
        seed_runs(0, 0, j, k);
        seed_runs(nx - 1, nx - 1, j, k);
      }
    }
  while (!stack.empty()) {
    const auto [i, j, k] = stack.back();
    stack.pop_back();
    MeshCell* cell = row(j, k);
    if (cell[i] != MeshCell::kInterior) continue;
    int l = i, r = i;
    while (l > 0 && cell[l - 1] == MeshCell::kInterior) --l;
    while (r < nx - 1 && cell[r + 1] == MeshCell::kInterior) ++r;
    std::fill(cell + l, cell + r + 1, MeshCell::kOutside);
    if (j > 0) seed_runs(l, r, j - 1, k);
    if (j < ny - 1) seed_runs(l, r, j + 1, k);
    if (k > 0) seed_runs(l, r, j, k - 1);
    if (k < nz - 1) seed_runs(l, r, j, k + 1);
  }
}

}  // namespace voxelize_internal
/// @endcond

bool TriangleOverlapsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                         const Eigen::Vector3d& center, const Eigen::Vector3d& half) {
  using voxelize_internal::OverlapOnAxis;
  const Eigen::Vector3d v0 = a - center, v1 = b - center, v2 = c - center;
  const std::array<Eigen::Vector3d, 3> edges{v1 - v0, v2 - v1, v0 - v2};
  for (int d = 0; d < 3; ++d)  // box normals: the triangle's bounding box against the box
    if (!OverlapOnAxis(Eigen::Vector3d::Unit(d), v0, v1, v2, half)) return false;
  if (!OverlapOnAxis(edges[0].cross(edges[1]), v0, v1, v2, half)) return false;  // triangle plane
  for (int d = 0; d < 3; ++d)
    for (const Eigen::Vector3d& e : edges)
      if (!OverlapOnAxis(Eigen::Vector3d::Unit(d).cross(e), v0, v1, v2, half)) return false;
  return true;
}

grid::GridGeometry BoundingGridGeometry(const Eigen::AlignedBox3d& bounds_W, double resolution,
                                        int margin_cells) {
  PLIANT_THROW_UNLESS(std::isfinite(resolution) && resolution > 0.0,
                      "BoundingGridGeometry: resolution must be finite and > 0, got " << resolution);
  PLIANT_THROW_UNLESS(margin_cells >= 0, "BoundingGridGeometry: margin_cells must be >= 0, got " << margin_cells);
  PLIANT_THROW_UNLESS(!bounds_W.isEmpty() && bounds_W.min().allFinite() && bounds_W.max().allFinite(),
                      "BoundingGridGeometry: the bounds are empty or not finite");
  constexpr double kLimit = 1 << 30;  // keeps every cell coordinate inside int
  grid::GridIndex dims;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  for (int d = 0; d < 3; ++d) {
    // The first cell the closed bounds touch (a minimum on a cell face touches the cell below).
    const double lo = std::ceil(bounds_W.min()[d] / resolution) - 1.0 - margin_cells;
    const double hi = std::floor(bounds_W.max()[d] / resolution) + margin_cells;
    PLIANT_THROW_UNLESS(std::abs(lo) < kLimit && std::abs(hi) < kLimit,
                        "BoundingGridGeometry: bounds (" << bounds_W.min().transpose() << ") .. ("
                                                         << bounds_W.max().transpose() << ") are too far or too large at "
                                                         << resolution << " m cells");
    X_WG.translation()[d] = lo * resolution;
    dims[d] = static_cast<int>(hi - lo) + 1;
  }
  return grid::GridGeometry(X_WG, resolution, dims);
}

grid::VoxelGrid<MeshCell> VoxelizeMesh(const TriangleMesh& mesh_W, const grid::GridGeometry& geometry,
                                       const VoxelizeParams& params) {
  PLIANT_THROW_UNLESS(params.num_threads >= 0, "VoxelizeMesh: num_threads must be >= 0, got " << params.num_threads);
  ValidateTriangleMesh(mesh_W, "VoxelizeMesh: mesh");
  grid::VoxelGrid<MeshCell> grid(geometry, params.fill_interior ? MeshCell::kInterior : MeshCell::kOutside,
                                 params.max_bytes);
  // Vertices in cell units of G: cell (i,j,k) is the box [i,i+1]x[j,j+1]x[k,k+1].
  std::vector<Eigen::Vector3d> u;
  u.reserve(mesh_W.vertices.size());
  for (const Eigen::Vector3d& p_W : mesh_W.vertices) u.push_back(geometry.X_GW() * p_W / geometry.resolution());
  const grid::GridIndex& dims = geometry.dims();
  // Each thread writes only the cells of its own z-slab: no data race, and the result does not
  // depend on the thread count.
  MeshCell* cells = grid.mutable_data();
  core::ParallelForChunks(0, dims.z(), params.num_threads, [&](std::int64_t k0, std::int64_t k1) {
    voxelize_internal::MarkSurfaceSlab(mesh_W, u, dims, static_cast<int>(k0), static_cast<int>(k1), cells);
  });
  if (params.fill_interior) voxelize_internal::FloodOutside(dims, cells);
  return grid;
}

MeshCellCounts CountMeshCells(const grid::VoxelGrid<MeshCell>& cells) {
  MeshCellCounts counts;
  for (const MeshCell c : cells.values()) {
    if (c == MeshCell::kSurface) ++counts.surface;
    else if (c == MeshCell::kInterior) ++counts.interior;
    else ++counts.outside;
  }
  return counts;
}

std::int64_t RasterizeMesh(const TriangleMesh& mesh_W, const deform::DeformationVoxel& material,
                           const MeshRasterizeParams& params, grid::VoxelGrid<deform::DeformationVoxel>* grid) {
  PLIANT_THROW_UNLESS(grid != nullptr, "RasterizeMesh: grid must not be null");
  PLIANT_THROW_UNLESS(std::isfinite(params.padding) && params.padding >= 0.0,
                      "RasterizeMesh: padding must be finite and >= 0, got " << params.padding);
  deform::ValidateDeformationVoxel(material, "RasterizeMesh: material");
  VoxelizeParams voxelize;
  voxelize.fill_interior = params.fill_interior;
  voxelize.num_threads = params.num_threads;
  const grid::VoxelGrid<MeshCell> cells = VoxelizeMesh(mesh_W, grid->geometry(), voxelize);
  std::vector<std::uint8_t> occupied(static_cast<std::size_t>(cells.num_cells()));
  for (std::int64_t i = 0; i < cells.num_cells(); ++i)
    occupied[static_cast<std::size_t>(i)] = cells[i] != MeshCell::kOutside ? 1 : 0;
  if (params.padding > 0.0) {
    const double reach = params.padding / grid->geometry().resolution();
    const double reach2 = reach * reach * (1.0 + 1e-12);
    const std::vector<float> d2 = grid::SquaredDistanceToSeeds(grid->geometry().dims(), occupied, params.num_threads);
    for (std::size_t i = 0; i < d2.size(); ++i) occupied[i] = static_cast<double>(d2[i]) <= reach2 ? 1 : 0;
  }
  std::int64_t written = 0;
  for (std::int64_t i = 0; i < cells.num_cells(); ++i)
    if (occupied[static_cast<std::size_t>(i)] != 0) {
      (*grid)[i] = material;
      ++written;
    }
  return written;
}

deform::PointBody SampleMeshBody(const TriangleMesh& mesh_B, double resolution,
                                 const deform::DeformationVoxel& material, const MeshBodySamplingParams& params) {
  PLIANT_THROW_UNLESS(std::isfinite(resolution) && resolution > 0.0,
                      "SampleMeshBody: resolution must be finite and > 0, got " << resolution);
  deform::ValidateDeformationVoxel(material, "SampleMeshBody: material");
  PLIANT_THROW_UNLESS(material.is_material(),
                      "SampleMeshBody: the material must occupy its cells (rigid or S > 0), got D "
                          << material.deformability << ", S " << material.sensitivity);
  PLIANT_THROW_UNLESS(!mesh_B.triangles.empty(), "SampleMeshBody: the mesh has no triangles");
  ValidateTriangleMesh(mesh_B, "SampleMeshBody: mesh");
  // Lattice points k·resolution are cell centres: the grid frame sits half a cell below them.
  const grid::GridGeometry lattice = BoundingGridGeometry(
      ComputeBounds(mesh_B).translated(Eigen::Vector3d::Constant(0.5 * resolution)), resolution, 1);
  Eigen::Isometry3d X_BG = lattice.X_WG();
  X_BG.translation() -= Eigen::Vector3d::Constant(0.5 * resolution);
  grid::VoxelGrid<deform::DeformationVoxel> body(grid::GridGeometry(X_BG, resolution, lattice.dims()),
                                                 deform::DeformationVoxel::Empty());
  MeshRasterizeParams raster;
  raster.fill_interior = params.fill_interior;
  raster.num_threads = params.num_threads;
  RasterizeMesh(mesh_B, material, raster, &body);
  return deform::PointBody::FromGrid(body);
}

}  // namespace pliant::model
