// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of ply_header.h (format: Greg Turk's PLY, as assimp 5.2 reads it).
#include "ply_header.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include <pliant/core/number_parser.h>
#include <pliant/io/file_error.h>

namespace pliant::io::internal {
namespace {

constexpr std::uint64_t kMaxHeaderBytes = 64 * 1024;

// Bytes of a PLY scalar type, 0 if unknown.
std::uint64_t TypeBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// a·b + c, saturating (declared counts are hostile).
std::uint64_t MulAdd(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  if (b != 0 && a > (kMax - c) / b) return kMax;
  return a * b + c;
}

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t binary_bytes = 0;  // least bytes of one instance, binary
  std::uint64_t ascii_values = 0;  // least values of one instance, ASCII
};

}  // namespace

bool ReadPlyHeader(const std::string& path, PlyHeader* header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open mesh file");
  std::string line;
  std::uint64_t bytes = 0;
  std::vector<Element> elements;
  bool format_seen = false, first = true;
  while (std::getline(in, line)) {
    bytes += line.size() + 1;
    if (bytes > kMaxHeaderBytes) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (first) {  // the magic line
      if (keyword != "ply") return false;
      first = false;
      continue;
    }
    if (keyword == "format") {
      std::string format;
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") return false;
      header->ascii = format == "ascii";
      format_seen = true;
    } else if (keyword == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      const std::optional<std::uint64_t> n = core::ParseInteger<std::uint64_t>(count);
      if (!n) throw FileError(path, "PLY header: element '" + e.name + "' has count '" + count + "', not a number");
      e.count = *n;
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) return false;
      Element& e = elements.back();
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        const std::uint64_t c = TypeBytes(count_type), i = TypeBytes(item_type);
        if (c == 0 || i == 0) return false;
        const std::uint64_t min_items = e.name == "face" ? 3 : 0;  // a face is a polygon
        e.binary_bytes += c + min_items * i;
        e.ascii_values += 1 + min_items;
      } else {
        const std::uint64_t b = TypeBytes(type);
        if (b == 0) return false;
        e.binary_bytes += b;
        e.ascii_values += 1;
      }
    } else if (keyword == "end_header") {
      if (!format_seen) return false;
      header->header_bytes = bytes;
      for (const Element& e : elements) {
        if (e.name == "vertex") header->vertices = e.count;
        if (e.name == "face") header->faces = e.count;
        header->elements = MulAdd(1, header->elements, e.count);
        header->min_data_bytes =
            MulAdd(e.count, header->ascii ? 2 * e.ascii_values : e.binary_bytes, header->min_data_bytes);
      }
      return true;
    }
  }
  return false;
}

void CheckPlyFitsFile(const std::string& path, std::int64_t max_vertices, std::int64_t max_triangles) {
  PlyHeader h;
  if (!ReadPlyHeader(path, &h)) return;
  const std::string declared = "the PLY header declares " + std::to_string(h.vertices) + " vertices and " +
                               std::to_string(h.faces) + " faces";
  if (h.vertices > static_cast<std::uint64_t>(max_vertices))
    throw FileError(path, declared + ", more vertices than the limit of " + std::to_string(max_vertices) +
                              " (MeshLoadOptions::max_vertices)");
  if (h.faces > static_cast<std::uint64_t>(max_triangles))  // every face is at least one triangle
    throw FileError(path, declared + ", more faces than the limit of " + std::to_string(max_triangles) +
                              " triangles (MeshLoadOptions::max_triangles)");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw FileError(path, "cannot read the size of the mesh file: " + ec.message());
  const std::uint64_t data = size > h.header_bytes ? size - h.header_bytes : 0;
  if (data < h.min_data_bytes)
    throw FileError(path, "truncated PLY: " + declared + ", which take at least " + std::to_string(h.min_data_bytes) +
                              " bytes of data; the file has " + std::to_string(data));
  if (!h.ascii) return;
  // One element per line: count the non-empty data lines (bounded by the file size limit).
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(h.header_bytes));
  std::uint64_t lines = 0;
  for (std::string line; lines < h.elements && std::getline(in, line);)
    lines += line.find_first_not_of(" \t\r") != std::string::npos;
  if (lines < h.elements)
    throw FileError(path, "truncated PLY: " + declared + " (" + std::to_string(h.elements) +
                              " elements in all), but the file has only " + std::to_string(lines) + " data lines");
}

}  // namespace pliant::io::internal
