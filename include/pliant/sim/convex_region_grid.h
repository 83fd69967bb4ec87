// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Per-cell convex-region labels of free space, one bit per region: the "convex region
/// signature" (CRS) the belief-space planner clusters particles by (Phillips-Grafflin 2017,
/// ch. 5 §"Particle clustering" and App. B; research notes §3.4, §4.1). A particle's signature
/// is the masks of all its robot points; two particles differ where both points are labelled
/// and share no bit. The thesis' environments label (weakly) convex regions by hand (§3.8), so
/// a cell may lie in several; later code segments free space automatically ("spatial segments").
///
/// Two builders:
///  - FromBoxes: named axis-aligned world boxes. A free cell is in region k iff its centre c
///    satisfies min_k <= c <= max_k on every axis (closed, with 1e-9 m slack: the rule
///    deform::RasterizeShapes uses, so a region written like a carved `[pliant.box.*]` labels
///    exactly that box's cells). The thesis writes half-open intervals (a, b]; on its lattices
///    every bound lies on a cell face, never on a centre, so both rules label the same cells.
///  - FromSpatialSegments: from every free cell, discrete gradient ascent on the distance field
///    (step to the 26-neighbour of largest value until none is larger) to a local maximum.
///    A connected set of equal-valued cells is one plateau: if some of its cells have a larger
///    neighbour the rest drain to the nearest of them, else the whole plateau is one maximum (the
///    ridge of an even-width corridor, or a slab whose field does not vary along an axis, is
///    one maximum, not hundreds). Maxima are then grouped with union-find, as the original
///    (voxelized_geometry_tools `UpdateSpatialSegments`) groups cells: two 26-adjacent free
///    cells whose ascents end within `threshold` metres of each other join their maxima. Each
///    group is one segment; every free cell gets exactly one bit. Beyond `max_segments`, the
///    smallest segment (fewest cells; ties: lower index) merges into the neighbour it shares
///    the most adjacent cell pairs with, or, isolated, into the segment whose maximum is
///    nearest, until `max_segments` remain (a documented rule rather than a failure, so any
///    scene can be labelled).
///
/// Gradient ascent sends a dead end (a hole, a pocket) to the space it opens onto, so the
/// automatic segments of peg_in_hole are one segment with the hole in it; scenes whose
/// signature must separate such places label them by hand (FromBoxes).
///
/// Free means SDF >= 0 at the cell centre; occupied cells and points outside the grid have
/// mask 0 (no region: such a point never makes two signatures differ).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/grid/signed_distance_field.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::sim {

/// Most regions a grid can hold: one bit each of a std::uint64_t.
inline constexpr int kMaxConvexRegions = 64;

/// A named axis-aligned box in the world frame (min < max on every axis).
struct ConvexRegionBox {
  std::string name;       ///< Non-empty, unique among the regions.
  Eigen::Vector3d min_W;  ///< Lower corner, metres.
  Eigen::Vector3d max_W;  ///< Upper corner, metres.
};

/// Options of ConvexRegionGrid::FromSpatialSegments.
struct SpatialSegmentParams {
  /// Two adjacent cells whose ascents end at most this far apart (metres) join their maxima.
  /// 0: only plateaus join. Finite, >= 0.
  double threshold = 0.0;
  /// Segments kept; more are merged (see the file comment). In [1, kMaxConvexRegions].
  int max_segments = kMaxConvexRegions;
};

/// @throws std::invalid_argument naming the field and its value.
void Validate(const SpatialSegmentParams& params);

/// One std::uint64_t region mask per cell (bit k = region k) over a grid geometry, with the
/// regions' names. Invariant: every set bit is < num_regions() <= kMaxConvexRegions.
/// Immutable; safe to query from many threads.
class ConvexRegionGrid final {
 public:
  /// Wraps precomputed masks. @throws std::invalid_argument for more than kMaxConvexRegions
  /// names, an empty or repeated name, or a mask with a bit at or above names.size().
  ConvexRegionGrid(grid::VoxelGrid<std::uint64_t> masks, std::vector<std::string> names);

  /// Labels the free cells of `sdf`'s grid with the boxes, bit k for regions[k].
  /// @throws std::invalid_argument for a null SDF, more than kMaxConvexRegions regions, an
  ///         empty or repeated name, a non-finite corner, min >= max on an axis, or a region
  ///         that contains no free cell centre (a typo, or a box outside the grid).
  static ConvexRegionGrid FromBoxes(const std::shared_ptr<const grid::SignedDistanceField>& sdf,
                                    const std::vector<ConvexRegionBox>& regions);

  /// Segments the free space of `sdf` (see the file comment); segment k is named
  /// "segment_k", numbered in the order of the first cell (linear index) of each.
  /// @throws std::invalid_argument for a null SDF or invalid params.
  static ConvexRegionGrid FromSpatialSegments(const std::shared_ptr<const grid::SignedDistanceField>& sdf,
                                              const SpatialSegmentParams& params = {});

  /// Geometry of the labelled grid.
  const grid::GridGeometry& geometry() const { return masks_.geometry(); }
  /// Number of regions (bits in use).
  int num_regions() const { return static_cast<int>(names_.size()); }
  /// Region names, by bit.
  const std::vector<std::string>& names() const { return names_; }
  /// The masks, one per cell in linear order.
  const grid::VoxelGrid<std::uint64_t>& masks() const { return masks_; }

  /// Mask of the cell containing p_W; 0 outside the grid (or for a non-finite point).
  std::uint64_t Mask(const Eigen::Vector3d& p_W) const {
    const std::optional<grid::GridIndex> index = geometry().WorldToIndex(p_W);
    return index ? masks_[geometry().LinearIndex(*index)] : 0;
  }
  /// Mask of a cell. @throws std::out_of_range outside the grid.
  std::uint64_t CellMask(const grid::GridIndex& index) const { return masks_.at(index); }

 private:
  grid::VoxelGrid<std::uint64_t> masks_;
  std::vector<std::string> names_;
};

}  // namespace pliant::sim
