// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Folders the CLI tests let `pliant` write into, and reading back what it wrote (ReadText).
#pragma once

#include <filesystem>
#include <string>

#include "support/read_text.h"

namespace pliant::test {

/// <temp>/NAME, removed if present (not created: the command under test creates it).
inline std::filesystem::path FreshDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace pliant::test
