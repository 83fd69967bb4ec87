// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Triangle mesh → voxel grid: a conservative surface pass with the exact triangle–box test,
/// an interior fill that tolerates open meshes, and the two products the deform layer needs
/// (environment voxels with a material, and a point body sampled at cell centres).
///
/// Surface: a cell is a surface cell iff its closed box meets a triangle, decided by the
/// separating-axis test of T. Akenine-Möller, "Fast 3D Triangle-Box Overlap Testing", Journal
/// of Graphics Tools 6(1):29–33, 2001 (13 candidate axes:
/// the 3 box normals, the triangle normal, and the 9 cross products of box and triangle edges).
///
/// Interior: the outside is flood-filled (6-connected) from every non-surface cell on the grid
/// border through non-surface cells; the non-surface cells it never reaches are interior. No
/// inside/outside query on the mesh itself is made, so self-intersections, duplicate sheets and
/// inconsistent orientation do not matter. **Open meshes:** a hole narrower than about one cell
/// is sealed by the surface cells around it and the interior is filled as if it were closed; a
/// hole wider than a cell lets the outside flood in, and then only the shell (surface cells) is
/// occupied — the result errs towards "not solid", never towards filling open space. Meshes
/// must lie at least one cell inside the grid for the interior to be right: non-surface border
/// cells always count as outside (BoundingGridGeometry() leaves such a margin).
///
/// Conservative: every cell whose box meets the solid is occupied, so for a closed mesh
/// V(interior) <= V(solid) <= V(interior) + V(surface) (cell volumes, exact).
/// The Phillips-Grafflin 2017 thesis (§3.2.1) voxelises its environments and bodies the same
/// way, one material per object.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/error.h>
#include <pliant/core/parallel_for.h>
#include <pliant/deform/deformation_voxel.h>
#include <pliant/deform/point_body.h>
#include <pliant/grid/distance_transform.h>
#include <pliant/grid/grid_geometry.h>
#include <pliant/grid/voxel_grid.h>
#include <pliant/model/triangle_mesh.h>

namespace pliant::model {

/// Class of a cell after voxelisation.
enum class MeshCell : std::uint8_t {
  kOutside = 0,   ///< Reached by the outside flood (or not filled: VoxelizeParams::fill_interior off).
  kSurface = 1,   ///< The cell's closed box meets a triangle.
  kInterior = 2,  ///< Enclosed by surface cells, not reached from the border.
};

/// True if the triangle (a, b, c) meets the closed axis-aligned box centred at `center` with
/// half extents `half` (touching counts). Akenine-Möller 2001 separating-axis test; degenerate
/// triangles (collinear or repeated corners) are handled (their zero axes never separate).
bool TriangleOverlapsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                         const Eigen::Vector3d& center, const Eigen::Vector3d& half);

/// Knobs of VoxelizeMesh.
struct VoxelizeParams {
  bool fill_interior = true;  ///< Run the flood fill; off: only surface cells are occupied.
  int num_threads = 1;        ///< Threads of the surface pass (z-slabs; deterministic).
  std::size_t max_bytes = grid::kDefaultMaxGridBytes;  ///< Memory cap of the output grid.
};

/// Cell counts of a voxelised grid.
struct MeshCellCounts {
  std::int64_t outside = 0;   ///< kOutside cells.
  std::int64_t surface = 0;   ///< kSurface cells.
  std::int64_t interior = 0;  ///< kInterior cells.
  /// Surface plus interior.
  std::int64_t occupied() const { return surface + interior; }
};

/// An axis-aligned grid (identity rotation) holding every cell whose closed box touches
/// `bounds_W` (a bound exactly on a cell face touches the cells on both sides) plus
/// `margin_cells` more on every side, with its origin on the world lattice {k · resolution} so
/// that grids of different meshes at one resolution line up cell for cell.
/// @throws std::invalid_argument for an empty or non-finite box, a bad resolution, a negative
///         margin, or a grid above GridGeometry::kMaxCells.
grid::GridGeometry BoundingGridGeometry(const Eigen::AlignedBox3d& bounds_W, double resolution, int margin_cells);

/// Classifies every cell of `geometry` as outside, surface or interior of `mesh_W` (vertices
/// in the world frame; the grid is placed by X_WG). See the file comment for the rules and the
/// behaviour on open meshes. @throws std::invalid_argument for an invalid mesh (non-finite
/// vertex, index out of range), num_threads < 0, or a grid above params.max_bytes.
grid::VoxelGrid<MeshCell> VoxelizeMesh(const TriangleMesh& mesh_W, const grid::GridGeometry& geometry,
                                       const VoxelizeParams& params = {});

/// Counts the cells of each class.
MeshCellCounts CountMeshCells(const grid::VoxelGrid<MeshCell>& cells);

/// Knobs of RasterizeMesh.
struct MeshRasterizeParams {
  bool fill_interior = true;  ///< Occupy interior cells too (else the shell only).
  /// Obstacle padding, metres, >= 0 (thesis §3.3, as in deform::RasterizeShapes): a cell is also
  /// written if its centre lies within `padding` of the centre of an occupied cell (exact EDT
  /// distance in cells). 0: no growth.
  double padding = 0.0;
  int num_threads = 1;  ///< Threads of the surface pass and the distance transform.
};

/// Writes `material` into every occupied cell of `mesh_W` (surface and, if asked, interior,
/// grown by the padding) in `*grid`, overwriting what was there — call it once per material, in
/// order, as with deform::RasterizeShapes. Returns the number of cells written.
/// @throws std::invalid_argument for an invalid material, mesh, or a negative/non-finite padding.
std::int64_t RasterizeMesh(const TriangleMesh& mesh_W, const deform::DeformationVoxel& material,
                           const MeshRasterizeParams& params, grid::VoxelGrid<deform::DeformationVoxel>* grid);

/// Knobs of SampleMeshBody.
struct MeshBodySamplingParams {
  bool fill_interior = true;  ///< Interior points too (else surface cells only).
  int num_threads = 1;        ///< Threads of the surface pass.
};

/// A point body from a mesh posed in the body frame B: one point with `material` at the centre
/// of every occupied cell of the lattice whose cell centres are {k · resolution} in B — the
/// lattice deform::PointBody::FromShapes uses, so mesh and shape bodies agree point for point.
/// @throws std::invalid_argument for a bad resolution, material or mesh, a mesh without
///         triangles, or a lattice above GridGeometry::kMaxCells.
deform::PointBody SampleMeshBody(const TriangleMesh& mesh_B, double resolution,
                                 const deform::DeformationVoxel& material, const MeshBodySamplingParams& params = {});

}  // namespace pliant::model

