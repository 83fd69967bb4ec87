// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The `[pliant.sim]` section of a scenario (docs/file_formats.md): the compliant controller,
/// the contact solver and the actuation noise of sim::ContactSimulator (Phillips-Grafflin 2017
/// App. B; research notes §3.7, §4.6).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <pliant/io/ini_file.h>
#include <pliant/sim/contact_simulator.h>

namespace pliant::io {

/// Source of the convex-region labels (sim::ConvexRegionGrid) of a simulated scenario.
enum class ScenarioRegionSource {
  kGiven,      ///< The scenario's `[pliant.region.NAME]` boxes (ConvexRegionGrid::FromBoxes).
  kAutomatic,  ///< Spatial segments of the free space (ConvexRegionGrid::FromSpatialSegments).
};

/// The simulator settings of a scenario, every value checked and expanded to one entry per
/// tangent axis of the robot.
struct ScenarioSimulation {
  sim::ContactSimulatorParams params;  ///< Controller, solver, reached distance.
  sim::AxisNoise noise;                ///< Empty: noise-free.
  std::string noise_model = "none";    ///< `noise`: none, additive, proportional, thesis, binned.
  int particles = 24;                  ///< `particles`: default particle count of `pliant simulate`.
  /// `regions`: where the convex-region labels come from (default: given iff the scenario has
  /// `[pliant.region.NAME]` sections).
  ScenarioRegionSource regions = ScenarioRegionSource::kAutomatic;
  /// `regions.threshold` (metres, automatic only): adjacent cells whose gradient ascents end this
  /// close join one segment (sim::SpatialSegmentParams::threshold). Absent: two grid cells.
  std::optional<double> regions_threshold;
  int line = 0;  ///< Line of the section, for messages.
};

/// Reads `[pliant.sim]` for a robot with `num_velocities` tangent axes. Per-axis keys take one
/// value (every axis) or one per axis. `threshold` (the problem's goal threshold) is the default
/// reached distance; `base_dir` resolves `noise.samples`; `num_regions` is the number of
/// `[pliant.region.NAME]` sections (the default of `regions`). @throws ConfigError naming file,
/// line, key and value for unknown keys, missing keys and bad values (also `regions = given`
/// without region sections), FileError/ConfigError for a missing or broken samples file.
ScenarioSimulation ReadScenarioSimulation(const IniSection& section, int num_velocities, double threshold,
                                          const std::string& base_dir, std::size_t num_regions = 0);

}  // namespace pliant::io
