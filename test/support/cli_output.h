// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Folders the CLI tests let `pliant` write into, and reading back what it wrote.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pliant::test {

/// The whole content of the text file at `path` ("" when it cannot be read).
inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// <temp>/NAME, removed if present (not created: the command under test creates it).
inline std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace pliant::test
