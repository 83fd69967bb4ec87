// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The broad phase's distance field in one byte per cell. EvaluateState's broad phase reads one
/// distance per sphere-tree node at scattered cells and is bound by those cache misses; a byte
/// per cell instead of the SDF's float keeps a 400 k-cell scene in a core's L2 cache (measured on
/// the Panda scene: 3.6× → 7.4× FCL's speed; a 16-bit (D, S) palette for the narrow phase's
/// gathers was also tried and was slower, since its gathers then depend on a first one). Exact:
/// values are rounded down. Built in src/deform/clearance_field.cc. Not API.
/// @cond internal
#pragma once

#include <cstdint>
#include <vector>

#include <pliant/grid/signed_distance_field.h>

namespace pliant::deform::internal {

/// Per cell: floor(2 · SDF / resolution) clamped to [0, 255], a lower bound, in half cells, of
/// the distance from the cell centre to the nearest material cell centre (0 in material).
std::vector<std::uint8_t> BuildClearanceField(const grid::SignedDistanceField& sdf);

}  // namespace pliant::deform::internal

/// @endcond
