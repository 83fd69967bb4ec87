// SPDX-License-Identifier: BSD-3-Clause
// Grid files: fixed little-endian header + checksummed DeformationVoxel payload.
#include <pliant/io/grid_file.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <pliant/io/atomic_file.h>

#include "input_file.h"

namespace pliant::io {
namespace {

constexpr std::array<char, 8> kMagic{'P', 'L', 'I', 'A', 'N', 'T', 'G', 'R'};
constexpr std::uint32_t kValueTypeDeformationVoxel = 1;
constexpr std::size_t kChunkCells = 1 << 16;

// Header field offsets (docs/file_formats.md, "Grid files").
constexpr std::size_t kOffVersion = 8, kOffHeaderBytes = 12, kOffValueType = 16, kOffValueBytes = 20, kOffDims = 24,
                      kOffReserved0 = 36, kOffResolution = 40, kOffPose = 48, kOffCount = 144, kOffPayloadBytes = 152,
                      kOffChecksum = 160, kOffReserved1 = 168;

void PutU32(std::uint8_t* p, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) p[b] = static_cast<std::uint8_t>(v >> (8 * b));
}
void PutU64(std::uint8_t* p, std::uint64_t v) {
  for (int b = 0; b < 8; ++b) p[b] = static_cast<std::uint8_t>(v >> (8 * b));
}
void PutF32(std::uint8_t* p, float v) {
  std::uint32_t u;
  std::memcpy(&u, &v, sizeof u);
  PutU32(p, u);
}
void PutF64(std::uint8_t* p, double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  PutU64(p, u);
}
std::uint32_t GetU32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int b = 0; b < 4; ++b) v |= static_cast<std::uint32_t>(p[b]) << (8 * b);
  return v;
}
std::uint64_t GetU64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int b = 0; b < 8; ++b) v |= static_cast<std::uint64_t>(p[b]) << (8 * b);
  return v;
}
float GetF32(const std::uint8_t* p) {
  const std::uint32_t u = GetU32(p);
  float v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}
double GetF64(const std::uint8_t* p) {
  const std::uint64_t u = GetU64(p);
  double v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

/// FNV-1a, 64 bit, over the payload bytes.
struct Fnv1a64 {
  std::uint64_t h = 14695981039346656037ull;
  void Add(const std::uint8_t* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
};

void EncodeCell(const deform::DeformationVoxel& v, std::uint8_t* p) {
  PutF32(p, v.deformability);
  PutF32(p + 4, v.sensitivity);
  PutU32(p + 8, v.object_id);
}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::string GridFileErrno() { return std::strerror(errno); }

void WriteAll(std::FILE* f, const std::uint8_t* data, std::size_t n, const std::string& path) {
  if (std::fwrite(data, 1, n, f) != n) throw FileError(path, "write failed: " + GridFileErrno());
}

void ReadExactly(std::FILE* f, std::uint8_t* data, std::size_t n, const std::string& path, const char* what) {
  if (std::fread(data, 1, n, f) != n) throw FileError(path, std::string("truncated grid file: ") + what + " ends early");
}

}  // namespace

void WriteGridFile(const std::string& path, const grid::VoxelGrid<deform::DeformationVoxel>& grid) {
  const grid::GridGeometry& g = grid.geometry();
  AtomicFile out(path);  // removed again if anything below throws
  std::FILE* f = out.file();
  std::array<std::uint8_t, kGridFileHeaderBytes> header{};
  WriteAll(f, header.data(), header.size(), path);  // placeholder until the checksum is known
  Fnv1a64 hash;
  std::vector<std::uint8_t> chunk(kChunkCells * kGridFileCellBytes);
  for (std::int64_t begin = 0; begin < g.num_cells(); begin += static_cast<std::int64_t>(kChunkCells)) {
    const std::int64_t end = std::min<std::int64_t>(g.num_cells(), begin + static_cast<std::int64_t>(kChunkCells));
    for (std::int64_t i = begin; i < end; ++i)
      EncodeCell(grid[i], chunk.data() + static_cast<std::size_t>(i - begin) * kGridFileCellBytes);
    const std::size_t n = static_cast<std::size_t>(end - begin) * kGridFileCellBytes;
    hash.Add(chunk.data(), n);
    WriteAll(f, chunk.data(), n, path);
  }
  std::memcpy(header.data(), kMagic.data(), kMagic.size());
  PutU32(&header[kOffVersion], kGridFileVersion);
  PutU32(&header[kOffHeaderBytes], static_cast<std::uint32_t>(kGridFileHeaderBytes));
  PutU32(&header[kOffValueType], kValueTypeDeformationVoxel);
  PutU32(&header[kOffValueBytes], static_cast<std::uint32_t>(kGridFileCellBytes));
  for (int d = 0; d < 3; ++d) PutU32(&header[kOffDims + 4 * static_cast<std::size_t>(d)], static_cast<std::uint32_t>(g.dims()[d]));
  PutF64(&header[kOffResolution], g.resolution());
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      PutF64(&header[kOffPose + 8 * static_cast<std::size_t>(4 * r + c)], g.X_WG().matrix()(r, c));
  PutU64(&header[kOffCount], static_cast<std::uint64_t>(g.num_cells()));
  PutU64(&header[kOffPayloadBytes], static_cast<std::uint64_t>(g.num_cells()) * kGridFileCellBytes);
  PutU64(&header[kOffChecksum], hash.h);
  if (std::fseek(f, 0, SEEK_SET) != 0) throw FileError(path, "seek failed: " + GridFileErrno());
  WriteAll(f, header.data(), header.size(), path);
  out.Commit();
}

grid::VoxelGrid<deform::DeformationVoxel> ReadGridFile(const std::string& path, std::size_t max_bytes) {
  if (const std::optional<std::string> why = internal::NotARegularFile(path))
    throw FileError(path, "cannot open grid file (" + *why + ")");
  std::error_code ec;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  if (ec) throw FileError(path, "cannot read the size of the grid file: " + ec.message());
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw FileError(path, "cannot open grid file: " + GridFileErrno());

  std::array<std::uint8_t, kGridFileHeaderBytes> h{};
  if (file_bytes < kMagic.size()) throw FileError(path, "not a pliant grid file (" + std::to_string(file_bytes) + " bytes)");
  ReadExactly(f.get(), h.data(), kMagic.size(), path, "the magic");
  if (std::memcmp(h.data(), kMagic.data(), kMagic.size()) != 0)
    throw FileError(path, "not a pliant grid file (bad magic; expected 'PLIANTGR')");
  if (file_bytes < kGridFileHeaderBytes)
    throw FileError(path, "truncated grid file: " + std::to_string(file_bytes) + " bytes, shorter than the " +
                              std::to_string(kGridFileHeaderBytes) + "-byte header");
  ReadExactly(f.get(), h.data() + kMagic.size(), kGridFileHeaderBytes - kMagic.size(), path, "the header");
  const std::uint32_t version = GetU32(&h[kOffVersion]);
  if (version != kGridFileVersion)
    throw FileError(path, "unsupported grid file version " + std::to_string(version) + " (this build reads version " +
                              std::to_string(kGridFileVersion) + ")");
  if (GetU32(&h[kOffHeaderBytes]) != kGridFileHeaderBytes)
    throw FileError(path, "header size " + std::to_string(GetU32(&h[kOffHeaderBytes])) + " is not " +
                              std::to_string(kGridFileHeaderBytes));
  if (GetU32(&h[kOffValueType]) != kValueTypeDeformationVoxel || GetU32(&h[kOffValueBytes]) != kGridFileCellBytes)
    throw FileError(path, "unsupported value type " + std::to_string(GetU32(&h[kOffValueType])) + " of " +
                              std::to_string(GetU32(&h[kOffValueBytes])) + " bytes (expected type 1, DeformationVoxel, 12 bytes)");
  if (GetU32(&h[kOffReserved0]) != 0)
    throw FileError(path, "reserved header bytes are not zero");
  for (std::size_t i = kOffReserved1; i < kGridFileHeaderBytes; ++i)
    if (h[i] != 0) throw FileError(path, "reserved header bytes are not zero");

  grid::GridIndex dims;
  for (int d = 0; d < 3; ++d) {
    const std::uint32_t n = GetU32(&h[kOffDims + 4 * static_cast<std::size_t>(d)]);
    if (n < 1 || n > static_cast<std::uint32_t>(grid::GridGeometry::kMaxCells))
      throw FileError(path, "grid dimension " + std::to_string(d) + " is " + std::to_string(n) + " (must be 1 .. " +
                                std::to_string(grid::GridGeometry::kMaxCells) + ")");
    dims[d] = static_cast<int>(n);
  }
  std::uint64_t cells = 0, payload = 0;
  if (__builtin_mul_overflow(static_cast<std::uint64_t>(dims.x()), static_cast<std::uint64_t>(dims.y()), &cells) ||
      __builtin_mul_overflow(cells, static_cast<std::uint64_t>(dims.z()), &cells) ||
      cells > static_cast<std::uint64_t>(grid::GridGeometry::kMaxCells))
    throw FileError(path, "grid of " + std::to_string(dims.x()) + " x " + std::to_string(dims.y()) + " x " +
                              std::to_string(dims.z()) + " cells exceeds the limit of " +
                              std::to_string(grid::GridGeometry::kMaxCells) + " cells");
  if (GetU64(&h[kOffCount]) != cells)
    throw FileError(path, "header cell count " + std::to_string(GetU64(&h[kOffCount])) + " does not match the dims (" +
                              std::to_string(cells) + " cells)");
  payload = cells * kGridFileCellBytes;  // cells <= 2^31, no overflow
  if (GetU64(&h[kOffPayloadBytes]) != payload)
    throw FileError(path, "header payload size " + std::to_string(GetU64(&h[kOffPayloadBytes])) +
                              " does not match the cell count (" + std::to_string(payload) + " bytes)");
  if (payload > max_bytes)
    throw FileError(path, "the grid needs " + std::to_string(payload) + " bytes, above the memory cap of " +
                              std::to_string(max_bytes) + " bytes");
  if (file_bytes != kGridFileHeaderBytes + payload)
    throw FileError(path, std::string(file_bytes < kGridFileHeaderBytes + payload ? "truncated grid file" : "trailing bytes") +
                              ": " + std::to_string(file_bytes) + " bytes, expected " +
                              std::to_string(kGridFileHeaderBytes + payload));

  const double resolution = GetF64(&h[kOffResolution]);
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) X_WG.matrix()(r, c) = GetF64(&h[kOffPose + 8 * static_cast<std::size_t>(4 * r + c)]);
  std::unique_ptr<grid::GridGeometry> geometry;
  try {
    geometry = std::make_unique<grid::GridGeometry>(X_WG, resolution, dims);
  } catch (const std::invalid_argument& e) {
    throw FileError(path, std::string("invalid grid geometry: ") + e.what());
  }

  grid::VoxelGrid<deform::DeformationVoxel> out(*geometry, deform::DeformationVoxel::Empty(), max_bytes);
  Fnv1a64 hash;
  std::vector<std::uint8_t> chunk(kChunkCells * kGridFileCellBytes);
  const auto count = static_cast<std::int64_t>(cells);
  for (std::int64_t begin = 0; begin < count; begin += static_cast<std::int64_t>(kChunkCells)) {
    const std::int64_t end = std::min<std::int64_t>(count, begin + static_cast<std::int64_t>(kChunkCells));
    const std::size_t n = static_cast<std::size_t>(end - begin) * kGridFileCellBytes;
    ReadExactly(f.get(), chunk.data(), n, path, "the payload");
    hash.Add(chunk.data(), n);
    for (std::int64_t i = begin; i < end; ++i) {
      const std::uint8_t* p = chunk.data() + static_cast<std::size_t>(i - begin) * kGridFileCellBytes;
      out[i] = deform::DeformationVoxel{GetF32(p), GetF32(p + 4), GetU32(p + 8)};
    }
  }
  if (hash.h != GetU64(&h[kOffChecksum])) throw FileError(path, "payload checksum mismatch (the file is corrupt)");
  for (std::int64_t i = 0; i < count; ++i) {
    const deform::DeformationVoxel& v = out[i];
    const bool ok = std::isfinite(v.deformability) && v.deformability >= 0.0f && v.deformability <= 1.0f &&
                    !std::isnan(v.sensitivity) && v.sensitivity >= 0.0f;
    if (ok) continue;
    const grid::GridIndex at = geometry->IndexOf(i);
    try {
      deform::ValidateDeformationVoxel(v, "cell " + std::to_string(i) + " (" + std::to_string(at.x()) + ", " +
                                              std::to_string(at.y()) + ", " + std::to_string(at.z()) + ")");
    } catch (const std::invalid_argument& e) {
      throw FileError(path, e.what());
    }
  }
  return out;
}

}  // namespace pliant::io
