// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Why an input path cannot be read as a file (internal to pliant_io): the readers' shared
/// wording for a missing file, a symbolic link loop, a dangling link, a directory or another
/// non-regular file, so that a link loop is not reported as "no such file".
#pragma once

#include <optional>
#include <string>

namespace pliant::io::internal {

/// nullopt if `path` names a regular file (directly or through links); otherwise a short reason:
/// "no such file", "a symbolic link loop", "a dangling symbolic link", "a directory" or
/// "not a regular file".
std::optional<std::string> NotARegularFile(const std::string& path);

}  // namespace pliant::io::internal
