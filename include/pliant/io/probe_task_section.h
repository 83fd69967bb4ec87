// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Reader of the `[pliant.probe]` section of a scenario file: the probe-insertion task's
/// parameters (Phillips-Grafflin 2017 ch. 4; research/algorithms.md §2.1) that the rest of the
/// format cannot express — mount sphere, position bounds, collision planes, target and tolerance.
#pragma once

#include <pliant/io/ini_file.h>
#include <pliant/learning/probe_task.h>

namespace pliant::io {

/// Reads `[pliant.probe]` (docs/file_formats.md); keys that are absent keep the defaults of
/// learning::ProbeTaskParams. Marks the section consumed.
/// @throws ConfigError with file:line, section, key and value for a bad value or an unknown key,
///         and (at the section's line) for values that pass one by one but not together
///         (ProbeTaskParams::Validate's message, e.g. bounds_max not above bounds_min).
learning::ProbeTaskParams ReadProbeTaskSection(const IniSection& s);

}  // namespace pliant::io
