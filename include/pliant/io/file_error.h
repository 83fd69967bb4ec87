// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `io::FileError`: the file error of the family in core/error.h, under its io name.
#pragma once

#include <pliant/core/error.h>

namespace pliant::io {

/// A file could not be found, opened, read or written, or its binary content is malformed.
/// what() is "<path>: <problem>"; a std::runtime_error and a pliant::Error (core/error.h).
using FileError = ::pliant::FileError;

}  // namespace pliant::io
