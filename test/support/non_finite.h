// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The non-finite values tests feed to validators and expect back, once for every test file (test
/// executables may be unity builds, where per-file copies would clash).
#pragma once

#include <limits>

namespace pliant::test {

/// Quiet NaN (double).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Positive infinity (double).
inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// Quiet NaN (float: voxel fields and float grids).
inline constexpr float kNaNFloat = std::numeric_limits<float>::quiet_NaN();
/// Positive infinity (float: voxel fields and float grids).
inline constexpr float kInfFloat = std::numeric_limits<float>::infinity();

}  // namespace pliant::test
