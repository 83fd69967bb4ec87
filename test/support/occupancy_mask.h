// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The occupancy predicate the grid tests pass with their 0/1 masks (one definition for every test
/// file: unity-built test executables would see two copies clash).
#pragma once

#include <cstdint>

namespace pliant::test {

/// A mask cell is occupied when it is non-zero.
inline bool Occupied(std::uint8_t v) { return v != 0; }

}  // namespace pliant::test
