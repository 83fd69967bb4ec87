// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of input_file.h.
#include "input_file.h"

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <pliant/io/file_error.h>

namespace fs = std::filesystem;

namespace pliant::io::internal {

std::optional<std::string> NotARegularFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);  // follows links
  if (fs::is_regular_file(status)) return std::nullopt;
  if (ec.value() == ELOOP) return "a symbolic link loop";
  if (!fs::exists(status)) {
    std::error_code link_ec;
    return fs::is_symlink(fs::symlink_status(path, link_ec)) ? "a dangling symbolic link" : "no such file";
  }
  if (fs::is_directory(status)) return "a directory";
  return "not a regular file";
}

std::string ReadTextFile(const std::string& path, const std::string& what) {
  if (const std::optional<std::string> why = NotARegularFile(path)) {
    if (*why == "a directory") throw FileError(path, "cannot read " + what + ": it is a directory");
    throw FileError(path, "cannot open " + what + ": " + *why);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open " + what + " for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw FileError(path, "error while reading " + what);
  return text.str();
}

}  // namespace pliant::io::internal
