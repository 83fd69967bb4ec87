// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of velocity_samples.h.
#include <pliant/io/velocity_samples.h>

#include <limits>

#include "csv_table.h"
#include "input_file.h"

namespace pliant::io {

VelocitySamplesByAxis ParseVelocitySamples(const std::string& text, const std::string& name) {
  VelocitySamplesByAxis samples;
  internal::ReadCsvTable(text, name, {"axis", "commanded", "actual"}, {"commanded", "actual"}, "axis,commanded,actual",
                         [&](const internal::CsvRow& row) {
                           std::int64_t axis = 0;
                           if (row.Has("axis")) {
                             axis = row.Integer("axis", 0, "expected an integer in [0, 2^31)");
                             if (axis > std::numeric_limits<int>::max()) row.Fail("axis", "expected an integer in [0, 2^31)");
                           }
                           samples[static_cast<int>(axis)].push_back({row.Number("commanded"), row.Number("actual")});
                         });
  return samples;
}

VelocitySamplesByAxis ReadVelocitySamples(const std::string& path) {
  return ParseVelocitySamples(internal::ReadTextFile(path, "the velocity samples file"), path);
}

}  // namespace pliant::io
