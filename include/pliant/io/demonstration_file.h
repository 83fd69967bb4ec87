// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Demonstration files (`.demo`): one learning::Demonstration per file, in a versioned text
/// format (docs/file_formats.md, "Demonstration files"; thesis §4.2).
///
/// ```
/// pliant-demonstration 1          <- magic and version, the first line
/// # comment lines start with '#'
/// task_id = target-03             <- header: key = value, each key at most once
/// target = 0.1 0.2 0.3
/// tolerance = 0.01
/// source = planner
/// planner = rrtstar
/// true_sensitivity.1 = 0.5        <- one per object id
/// 0 0 0 0 0 0 1                   <- then one pose per line: x y z qx qy qz qw
/// 0.1 0 0 0 0 0 1
/// ```
#pragma once

#include <string>
#include <vector>

#include <pliant/learning/demonstration.h>

namespace pliant::io {

/// Version written by WriteDemonstration, and the only one read.
inline constexpr int kDemonstrationFormatVersion = 1;

/// A quaternion whose norm differs from 1 by at most this is normalised; farther off is an error.
inline constexpr double kDemonstrationQuaternionTolerance = 1e-3;

/// Parses the text of a demonstration file; `name` stands in for the file in messages.
/// @throws ConfigError "name:line: problem" for a wrong magic line or version, a malformed,
///         unknown or duplicate header key, a missing required key, a non-numeric or non-finite
///         number, a pose line without 7 fields, a quaternion far from unit norm, a header line
///         after the poses, fewer than 2 poses, or metadata that fails learning::Validate.
learning::Demonstration ParseDemonstration(const std::string& text, const std::string& name);

/// Reads a demonstration file. @throws FileError for a missing or unreadable file;
/// ConfigError as ParseDemonstration.
learning::Demonstration ReadDemonstration(const std::string& path);

/// Writes `demo` (learning::Validate first) through AtomicFile, numbers with 17 significant digits
/// so a file reads back to the same values.
/// @throws std::invalid_argument if the demonstration is invalid; FileError if it cannot be written.
void WriteDemonstration(const std::string& path, const learning::Demonstration& demo);

/// Every `*.demo` regular file directly in `directory`, read in ascending file-name order (an empty
/// vector if there are none). @throws FileError if `directory` is not a readable directory;
/// whatever ReadDemonstration throws for a bad file.
std::vector<learning::Demonstration> ReadDemonstrations(const std::string& directory);

}  // namespace pliant::io
