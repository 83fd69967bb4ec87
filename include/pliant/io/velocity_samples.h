// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Reader of measured actuator velocity samples for sim::BinnedNoise (CSV; docs/file_formats.md,
/// "Velocity samples"): the data-driven actuation noise of the thesis' Baxter joints.
///
/// Header with the columns `axis`, `commanded`, `actual` (any order; `axis` may be left out for
/// a single-axis file, then every row is axis 0); then one row per sample. `axis` is an integer
/// >= 0, `commanded` and `actual` are finite numbers in the axis' velocity units. The CSV dialect
/// (comments, BOM, trimming, no quotes) is the calibration samples'.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <pliant/io/file_error.h>
#include <pliant/io/ini_file.h>
#include <pliant/sim/actuation_noise.h>

namespace pliant::io {

/// The samples of each axis, in file order.
using VelocitySamplesByAxis = std::map<int, std::vector<sim::VelocitySample>>;

/// Parses sample text; `name` stands in for the file name in messages.
/// @throws ConfigError "NAME:LINE:COLUMN: ..." naming the column and the value, for a missing or
///         bad header, a row with the wrong number of fields, a bad value, or no samples.
VelocitySamplesByAxis ParseVelocitySamples(const std::string& text, const std::string& name);

/// ParseVelocitySamples of a file. @throws FileError for a missing or unreadable file,
/// ConfigError for bad content.
VelocitySamplesByAxis ReadVelocitySamples(const std::string& path);

}  // namespace pliant::io
