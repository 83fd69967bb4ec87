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

/// The whole text of a regular file; `what` names it in errors ("the calibration samples
/// file"). @throws FileError for a path NotARegularFile refuses, an unreadable file or a read
/// error.
std::string ReadTextFile(const std::string& path, const std::string& what);

/// `s` without leading and trailing blanks (space, tab, CR, FF, VT): the INI reader's and the
/// demonstration reader's one rule.
inline std::string Trim(const std::string& s) {
  const char* ws = " \t\r\f\v";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

}  // namespace pliant::io::internal
