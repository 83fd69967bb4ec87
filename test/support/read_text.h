// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Reading a whole text file back, for tests that check what was written or mutate a bundled file.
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

}  // namespace pliant::test
