// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Reader of calibration sample files (CSV; docs/file_formats.md, "Calibration samples").
///
/// One header line naming the columns (any order): `path`, `run`, `computed`, `measured`
/// (required) and `state` (optional); then one row per sample with as many fields. Blank lines
/// and lines starting with `#` are skipped; a trailing `\r` is ignored. Fields are trimmed and
/// not quoted (they may not contain commas or quotes). `computed` is a finite number >= 0,
/// `measured` a finite number, `state` an integer >= 0, `path` and `run` non-empty names.
#pragma once

#include <string>
#include <vector>

#include <pliant/deform/calibration.h>
#include <pliant/io/ini_file.h>

namespace pliant::io {

/// Parses sample text; `name` stands in for the file name in messages.
/// @throws ConfigError "NAME:LINE:COLUMN: ..." (COLUMN is the 1-based character column of the
///         field) naming the column and the value, for a missing or bad header, a row with the
///         wrong number of fields, a bad value, or no samples.
std::vector<deform::CalibrationSample> ParseCalibrationSamples(const std::string& text, const std::string& name);

/// ParseCalibrationSamples of a file. @throws FileError for a missing or unreadable file,
/// ConfigError for bad content.
std::vector<deform::CalibrationSample> ReadCalibrationSamples(const std::string& path);

}  // namespace pliant::io
