// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Error macros: always-on input checks that throw, and debug-only assertions for hot loops.
#pragma once

#include <cassert>
#include <sstream>
#include <stdexcept>

/// Throws std::invalid_argument with a streamed message unless `condition` holds.
/// Use for caller input (values, sizes, ranges): the message names the argument and its value.
/// Example: `PLIANT_THROW_UNLESS(r > 0, "GridGeometry: resolution must be > 0, got " << r);`
#define PLIANT_THROW_UNLESS(condition, message)            \
  do {                                                     \
    if (!(condition)) {                                    \
      std::ostringstream pliant_error_stream_;             \
      pliant_error_stream_ << message;                     \
      throw std::invalid_argument(pliant_error_stream_.str()); \
    }                                                      \
  } while (false)

/// Internal invariant; compiled out with NDEBUG. Never used to check user input.
#define PLIANT_ASSERT(condition) assert(condition)
