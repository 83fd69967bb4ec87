// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Topological invariants of a binary voxel object — connected pieces, holes (tunnels, the first
/// Betti number) and voids (enclosed cavities) — for the puncture check of Phillips-Grafflin 2017
/// (WPI PhD thesis, ch. 4 / ISRR 2015; research notes §2.5).
///
/// Two independent methods:
/// - ComputeVoxelTopology: the Euler characteristic of a cubical complex, χ = V − E + F − C, with
///   b0 and b2 from connected components and b1 = b0 + b2 − χ. Exact for every voxel set. This is
///   the one the product (ObjectSurfaces) uses.
/// - ComputeVoxelTopologyChenRong: the surface-vertex formula of L. Chen and Y. Rong, "Linear time
///   recognition algorithms for topological invariants in 3D" (ICPR 2008), as the thesis code used
///   it, corrected: genus per closed connected surface g = 1 + (M5 + 2·M6 − M3)/8, holes = Σ g,
///   voids = surfaces − pieces. It holds only where the surface is a 2-manifold (a well-composed
///   set, IsWellComposed) and throws otherwise.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <pliant/grid/voxel_grid.h>

namespace pliant::deform {

/// Which object voxels are connected; the background always gets the complementary adjacency,
/// so that a closed surface separates inside from outside (digital Jordan theorem).
enum class VoxelAdjacency {
  /// Object 6-connected (sharing a face), background 26-connected. The complex is the voxel-centre
  /// graph with its unit squares and cubes. Used by the puncture check: a probe rasterised from
  /// points carves channels that may be only corner-connected, and they must still reach outside.
  kFace,
  /// Object 26-connected, background 6-connected: the union of the object's closed unit cubes.
  kVertex,
};

/// Betti numbers of a voxel object. The thesis code reported holes + voids as "holes" and
/// derived voids from one connected object; here the three are separate.
struct VoxelTopology {
  /// Connected pieces (b0).
  int components = 0;
  /// Independent tunnels (b1): the sum of the genera of the boundary surfaces.
  int holes = 0;
  /// Enclosed cavities (b2): background pieces that do not reach the outside.
  int voids = 0;

  friend bool operator==(const VoxelTopology& a, const VoxelTopology& b) {
    return a.components == b.components && a.holes == b.holes && a.voids == b.voids;
  }
  friend bool operator!=(const VoxelTopology& a, const VoxelTopology& b) { return !(a == b); }
};

/// Topology of the voxels with `occupied != 0` in a box of `dims` cells (x fastest, as
/// grid::GridGeometry). Everything outside the box is background. Linear in the box volume.
/// @throws std::invalid_argument if a dimension is < 1 or `occupied.size()` is not the cell count.
VoxelTopology ComputeVoxelTopology(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occupied,
                                   VoxelAdjacency adjacency = VoxelAdjacency::kFace);

/// Topology of the non-zero cells of a grid (its pose and resolution do not matter).
inline VoxelTopology ComputeVoxelTopology(const grid::VoxelGrid<std::uint8_t>& occupied,
                                          VoxelAdjacency adjacency = VoxelAdjacency::kFace) {
  return ComputeVoxelTopology(occupied.geometry().dims(), occupied.values(), adjacency);
}

/// True if removing the centre voxel of a 3×3×3 neighbourhood from a 6-connected object
/// (26-connected background) keeps the topology: it is a simple point (Bertrand and Malandain,
/// 1994: T6(x, X) = 1 and T26(x, X̄) = 1). Bit (dx+1) + 3·(dy+1) + 9·(dz+1) of `neighbourhood` is
/// set for object voxels, dx, dy, dz in {−1, 0, 1}; the centre bit (13) is ignored. Removing a
/// sequence of voxels each simple at its turn leaves pieces, holes and voids unchanged.
bool IsSimpleVoxel(std::uint32_t neighbourhood);

/// True if the set's boundary is a 2-manifold: no 2×2 square of cells with a diagonal pattern and
/// no 2×2×2 block whose only two cells of one kind are opposite corners (Latecki's critical
/// configurations), counting the outside of the box as background. Then 6- and 26-adjacency
/// give the same answer and the Chen–Rong formula applies.
/// @throws std::invalid_argument as ComputeVoxelTopology.
bool IsWellComposed(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occupied);

/// Topology by the Chen–Rong surface-vertex formula (see the file comment). Surface vertices are
/// the lattice points whose eight cells are mixed; a surface edge is a lattice edge whose four
/// cells are mixed; M_k counts the vertices with k surface edges.
/// @throws std::invalid_argument as ComputeVoxelTopology, or if the set is not well-composed
///         (the formula then gives non-integer or wrong genera).
VoxelTopology ComputeVoxelTopologyChenRong(const Eigen::Vector3i& dims, const std::vector<std::uint8_t>& occupied);

/// Chen–Rong topology of the non-zero cells of a grid.
inline VoxelTopology ComputeVoxelTopologyChenRong(const grid::VoxelGrid<std::uint8_t>& occupied) {
  return ComputeVoxelTopologyChenRong(occupied.geometry().dims(), occupied.values());
}

}  // namespace pliant::deform
