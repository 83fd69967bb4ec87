// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Benchmark configs: a scenario plus OMPL.app's `[benchmark]` and `[planner]` sections
/// (omplapp 1.5.2 `BenchmarkOptions`), with pliant's keys namespaced as `pliant.*`
/// (docs/file_formats.md, "Benchmark configs").
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pliant/io/ini_file.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>

namespace pliant::io {

/// `save_paths`: which solution paths `pliant bench` writes next to the log.
enum class SavePaths {
  kNone,      ///< `none` (default).
  kAll,       ///< `all`: every run that found a solution.
  kShortest,  ///< `shortest` or `best` (OMPL.app synonyms): the shortest exact solution per planner config.
};

/// Largest `run_count` (and `pliant bench --runs`): every run is planned before the first starts,
/// so a mistyped 1000000000 would otherwise exhaust memory rather than fail.
inline constexpr int kMaxRunCount = 1000000;
/// Largest number of planner configs in `[planner]`: each builds its problem (scene, cost model,
/// SpaceInformation) in the parent before the first run.
inline constexpr int kMaxPlannerConfigs = 1000;

/// The `[benchmark]` section: OMPL.app's keys and pliant's `pliant.*` keys.
struct BenchmarkSettings {
  double time_limit = 0.0;                  ///< `time_limit`, seconds per run (required, > 0).
  double mem_limit = 0.0;                   ///< `mem_limit`, MB per run (required, > 0).
  int run_count = 0;                        ///< `run_count`, runs per planner config (required, 1..kMaxRunCount).
  std::string output;                       ///< `output`: log directory, resolved against the config's folder.
  SavePaths save_paths = SavePaths::kNone;  ///< `save_paths`.
  std::string scenario_file;                ///< `pliant.scenario`, resolved; empty if the scenario is inline.
  std::string objective = "auto";  ///< `pliant.objective` (or `[problem] objective`): auto|weighted|work|integral.
  double p = 0.5;                  ///< `pliant.p`: Pareto weight of the weighted objective, in [0, 1].
  std::string variant = "swept";   ///< `pliant.variant`: swept | per_state.
  std::uint32_t seed = 1;          ///< `pliant.seed`: base seed of RunSeed, in [0, 2^31).
  double grace = 10.0;             ///< `pliant.grace`: seconds past time_limit before a run is killed (>= 0).
  /// `pliant.sensitivities`: a sensitivity-ensemble file (io/sensitivity_ensemble_file.h), resolved;
  /// non-empty: every planner config plans with the learned objective over it. Empty: none.
  std::string sensitivities;
  std::string risk = "mean";  ///< `pliant.risk` (only with sensitivities): mean | worst | cvar.
  double cvar_alpha = 0.1;    ///< `pliant.cvar_alpha` (only with risk cvar): tail fraction in (0, 1].
};

/// One `key = value` of a planner config, with its place in the file for error messages.
struct BenchmarkSetting {
  std::string key;    ///< Parameter name (after `<planner>.` or `problem.`).
  std::string value;  ///< Value as written (trimmed).
  std::string file;   ///< File it came from.
  int line = 0;       ///< 1-based line; 0 for an override.
};

/// One planner configuration of `[planner]` (OMPL.app: `trrt =`, `trrt.range = 0.1`, `trrt.name = X`).
struct BenchmarkPlanner {
  std::string planner;                   ///< Planner key as written (a registry name, lower case).
  std::string alias;                     ///< `<planner>.name`, or empty (then the planner's own name is used).
  std::vector<BenchmarkSetting> params;  ///< `<planner>.<param>` in file order (not `name`).
  /// `problem.<key>` lines that apply to this config (OMPL SpaceInformation keys,
  /// `objective.threshold`), in file order.
  std::vector<BenchmarkSetting> context;
  /// `<planner>.pliant.p`: this config's Pareto weight of the weighted objective, in [0, 1]
  /// (replaces `[benchmark] pliant.p` for this config only); nullopt if not given.
  std::optional<double> p;
  int p_line = 0;    ///< Line of `<planner>.pliant.p` (0 if not given or from an override).
  std::string file;  ///< File of the line that created the config.
  int line = 0;      ///< That line.
};

/// A whole benchmark config, plain data; every value was checked when read.
struct BenchmarkConfig {
  std::string source;                      ///< The config file.
  Scenario scenario;                       ///< Inline `[problem]`/`[pliant.*]` or `pliant.scenario`.
  /// Set when `pliant.scenario` names a robot scenario (a file with `[pliant.robot]`); `scenario`
  /// then holds only its `source` and `problem.name`.
  std::optional<RobotScenario> robot;
  BenchmarkSettings benchmark;             ///< `[benchmark]`.
  std::vector<BenchmarkPlanner> planners;  ///< Planner configs in file order (index = config index).
};

/// `problem.<key>` keys a `[planner]` section may set per planner config.
const std::vector<std::string>& PlannerContextKeys();

/// Reads a parsed benchmark config. Overrides must already be applied to `ini`; a referenced
/// scenario (`pliant.scenario`) is loaded with `scenario_overrides`. If `known_planners` is not
/// empty, a planner key outside it is an error.
/// @throws ConfigError naming file, line, section, key and value for any unknown section or
///         key, missing or bad value, unknown planner, or an inline scenario next to
///         `pliant.scenario`; FileError for a referenced scenario file that is missing or
///         unreadable (the message names the config line that refers to it).
BenchmarkConfig ReadBenchmarkConfig(const IniFile& ini, const std::vector<std::string>& scenario_overrides = {},
                                    const std::vector<std::string>& known_planners = {});

/// Parses config text (`name` stands in for the file name; `pliant.scenario` is resolved
/// against its folder) and reads it. Overrides `SECTION:KEY=VALUE` for `[benchmark]` and
/// `[planner]` apply to the config, all others to the scenario (inline or referenced).
/// @throws ConfigError.
BenchmarkConfig ParseBenchmarkConfig(const std::string& text, const std::string& name,
                                     const std::vector<std::string>& overrides = {},
                                     const std::vector<std::string>& known_planners = {});

/// ParseBenchmarkConfig for a file path. @throws FileError for a missing or unreadable file,
/// ConfigError for bad content.
BenchmarkConfig LoadBenchmarkConfig(const std::string& path, const std::vector<std::string>& overrides = {},
                                    const std::vector<std::string>& known_planners = {});

/// The seed of run `run_index` of planner config `config_index`: SplitMix64 applied to the base
/// seed, then mixed with the config index and the run index, keeping 31 bits (0 becomes 1,
/// which OMPL would do anyway). It depends on nothing else, so one run can be repeated alone and
/// a run's seed does not depend on sharding or on planner filters.
std::uint32_t RunSeed(std::uint32_t base_seed, std::size_t config_index, std::size_t run_index);

}  // namespace pliant::io
