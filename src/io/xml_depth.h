// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A cheap scan of an XML text's element nesting, run before TinyXML (URDF) or assimp (Collada)
/// parse it: both parse recursively, so a file nesting tens of thousands of elements overflows
/// the stack and kills the process with no message. Not API.
#pragma once

#include <cstddef>
#include <istream>
#include <string>

namespace pliant::io::internal {

/// Deepest element nesting pliant lets its XML parsers see (docs/limits.md). Real URDF and
/// Collada files nest a few tens of levels; TinyXML and assimp overflow an 8 MiB stack at a few
/// tens of thousands.
inline constexpr int kMaxXmlDepth = 1000;

/// Reads `in` (the text of `path`) to its end, tracking element depth: start tags deepen it,
/// end tags and `/>` close it; comments, CDATA, processing instructions, declarations and
/// quoted attribute values are skipped. @throws FileError naming the path and the line where
/// the nesting first exceeds `max_depth`.
void CheckXmlDepth(std::istream& in, const std::string& path, int max_depth = kMaxXmlDepth);

}  // namespace pliant::io::internal
