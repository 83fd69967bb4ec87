// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A PLY header checked against the file before assimp reads it (internal to pliant_io).
/// assimp allocates what the header declares before it reads the data, so a 200-byte file
/// claiming 2·10⁹ vertices took 23 GB; and it fills the faces a truncated file lacks, so a PLY
/// cut after 7 of its 12 faces loaded as 12 triangles.
#pragma once

#include <cstdint>
#include <string>

namespace pliant::io::internal {

/// What a PLY header declares (only what the checks need).
struct PlyHeader {
  bool ascii = false;                 ///< `format ascii 1.0` (else one of the binary formats).
  std::uint64_t header_bytes = 0;     ///< Bytes up to and including the `end_header` line.
  std::uint64_t vertices = 0;         ///< `element vertex N`.
  std::uint64_t faces = 0;            ///< `element face N`.
  std::uint64_t elements = 0;         ///< All element instances (vertices, faces and any others).
  /// Least bytes the data can take: binary, every scalar at its size and every face list with
  /// at least 3 indices; ASCII, one character and one separator per value.
  std::uint64_t min_data_bytes = 0;
};

/// Reads the header of the PLY file at `path`. Returns false if the file does not start with a
/// header this reader understands (unknown property types, no `end_header` within 64 KiB):
/// assimp then judges the file alone.
/// @throws FileError naming `path` for an element count that is not a number.
bool ReadPlyHeader(const std::string& path, PlyHeader* header);

/// Refuses a PLY whose header declares more vertices or faces than the limits, or more data than
/// the file holds (for ASCII, fewer non-empty data lines than declared elements).
/// @throws FileError naming `path`, the declared counts and the limit or the file's size.
void CheckPlyFitsFile(const std::string& path, std::int64_t max_vertices, std::int64_t max_triangles);

}  // namespace pliant::io::internal
