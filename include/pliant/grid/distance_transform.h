// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Exact squared Euclidean distance transform of a binary seed mask.
///
/// P. F. Felzenszwalb and D. P. Huttenlocher, "Distance Transforms of Sampled Functions",
/// Theory of Computing 8(19), 2012, doi:10.4086/toc.2012.v008a019 — the lower envelope of
/// parabolas, one linear-time 1-D pass per axis (their Algorithm 1, applied separably).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include <pliant/grid/grid_geometry.h>

namespace pliant::grid {

/// Squared distance, in cells², from every cell to the nearest seed cell (0 at seeds).
///
/// @param dims grid dimensions (any may be 1).
/// @param is_seed one flag per cell in GridGeometry linear order (x fastest).
/// @param num_threads lines of each pass are split over this many threads (<= 1: serial).
/// @returns one value per cell; +infinity everywhere if there is no seed. Exact for integer
///          squared distances up to 2^24 (grids up to ~2400 cells along the longest diagonal).
/// @throws std::invalid_argument if is_seed.size() differs from the cell count.
/// Compiled (src/grid/distance_transform.cc).
std::vector<float> SquaredDistanceToSeeds(const GridIndex& dims, const std::vector<std::uint8_t>& is_seed,
                                          int num_threads = 1);

/// @cond internal
namespace internal {
/// The 1-D pass along `axis` for every line of the grid, in place (SquaredDistanceToSeeds runs
/// it for axes 0, 1, 2; sdf_build_benchmark times it alone).
void DistanceTransformAxis(const GridIndex& dims, int axis, int num_threads, std::vector<float>* values);
}  // namespace internal
/// @endcond

}  // namespace pliant::grid
