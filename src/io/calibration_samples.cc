// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of calibration_samples.h.
#include <pliant/io/calibration_samples.h>

#include "csv_table.h"
#include "input_file.h"

namespace pliant::io {

std::vector<deform::CalibrationSample> ParseCalibrationSamples(const std::string& text, const std::string& name) {
  std::vector<deform::CalibrationSample> samples;
  internal::ReadCsvTable(text, name, {"path", "run", "state", "computed", "measured"},
                         {"path", "run", "computed", "measured"}, "path,run,state,computed,measured",
                         [&](const internal::CsvRow& row) {
                           deform::CalibrationSample s;
                           s.path = row.Text("path");
                           if (s.path.empty()) row.Fail("path", "empty path id");
                           s.run = row.Text("run");
                           if (s.run.empty()) row.Fail("run", "empty run id");
                           if (row.Has("state")) s.state = row.Integer("state", 0, "expected an integer >= 0");
                           s.computed = row.Number("computed");
                           if (s.computed < 0.0) row.Fail("computed", "must be >= 0");
                           s.measured = row.Number("measured");
                           samples.push_back(s);
                         });
  return samples;
}

std::vector<deform::CalibrationSample> ReadCalibrationSamples(const std::string& path) {
  return ParseCalibrationSamples(internal::ReadTextFile(path, "the calibration samples file"), path);
}

}  // namespace pliant::io
