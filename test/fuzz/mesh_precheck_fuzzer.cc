// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes through the checks pliant runs on a mesh file before assimp
// sees it — the PLY header against the file (ply_header.h) and the XML nesting scan of Collada
// files (xml_depth.h). assimp itself is a third-party parser and is not fuzzed here. Every input
// must pass or throw io::FileError; anything else is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <pliant/io/file_error.h>

#include "ply_header.h"
#include "xml_depth.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("pliant_mesh_fuzz_" + std::to_string(::getpid()) + ".ply")).string();
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  try {
    pliant::io::internal::CheckPlyFitsFile(path, 60'000'000, 20'000'000);
  } catch (const pliant::io::FileError&) {
  }
  try {
    std::istringstream in(bytes);
    pliant::io::internal::CheckXmlDepth(in, "fuzz.dae");
  } catch (const pliant::io::FileError&) {
  }
  return 0;
}
