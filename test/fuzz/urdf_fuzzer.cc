// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: arbitrary bytes as a URDF file (io::LoadRobot reads a path, so each input
// is written to a scratch file first). Every input must load or throw io::FileError (the
// loader's one error type: malformed XML, urdfdom's refusals, pliant's checks, missing meshes);
// anything else — a crash in TinyXML or urdfdom included — is a bug pliant must guard against.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <pliant/io/file_error.h>
#include <pliant/io/robot_loader.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("pliant_urdf_fuzz_" + std::to_string(::getpid()) + ".urdf")).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  pliant::io::RobotLoaderOptions options;
  options.require_mesh_files = false;  // no mesh is read: the URDF reader alone is under test
  try {
    (void)pliant::io::LoadRobot(path, options);
  } catch (const pliant::io::FileError&) {
  }
  return 0;
}
