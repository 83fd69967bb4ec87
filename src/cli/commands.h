// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The `pliant` subcommands: options structs filled by CLI11 in main.cc, and their runners.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace pliant::cli {

/// Options of `pliant plan`.
struct PlanOptions {
  std::string scenario;                 ///< Empty: the bundled default.
  std::vector<std::string> defines;     ///< Scenario overrides SECTION:KEY=VALUE.
  std::string planner = "trrt";         ///< Registry name.
  std::vector<std::string> params;      ///< Planner parameter overrides KEY=VALUE.
  std::string objective = "auto";       ///< auto | weighted | work | integral.
  std::string variant = "swept";        ///< Deformation term of the weighted objective: swept | per_state.
  double p = 0.5;                       ///< Pareto weight.
  std::uint64_t seed = 1;               ///< OMPL's global seed, set before anything random exists.
  double time = 5.0;                    ///< Planning time limit, seconds.
  std::string out_dir;                  ///< Write path.csv, scene.svg, scene.ply here.
  bool json = false;                    ///< One JSON object on stdout.
  bool verbose = false;                 ///< OMPL's info log on stderr.
};

/// Options of `pliant info`.
struct InfoOptions {
  std::string scenario;              ///< Scenario file.
  std::vector<std::string> defines;  ///< Overrides.
  bool json = false;                 ///< One JSON object on stdout.
};

/// The default scenario of `pliant plan` without arguments.
inline constexpr const char* kDefaultScenario = "triple_wall.cfg";

/// Runs `pliant plan`; returns the process exit code (0 solved exactly, 2 not solved exactly).
int RunPlan(const PlanOptions& options, const std::string& argv0);
/// Runs `pliant info`; returns 0.
int RunInfo(const InfoOptions& options, const std::string& argv0);

}  // namespace pliant::cli
