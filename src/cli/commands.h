// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The `pliant` subcommands: options structs filled by CLI11 in main.cc, and their runners.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace pliant::cli {

/// Options of `pliant plan`.
struct PlanOptions {
  std::string scenario;                 ///< Empty: the bundled default.
  std::vector<std::string> defines;     ///< Scenario overrides SECTION:KEY=VALUE.
  std::string planner = "trrt";         ///< Registry name.
  std::vector<std::string> params;      ///< Planner parameter overrides KEY=VALUE.
  std::string objective = "auto";       ///< auto | weighted | work | relative_work | integral | ….
  std::string variant = "swept";        ///< Deformation term of the weighted objective: swept | per_state.
  double p = 0.5;                       ///< Pareto weight.
  std::uint64_t seed = 1;               ///< OMPL's global seed, set before anything random exists.
  double time = 5.0;                    ///< Planning time limit, seconds.
  std::string out_dir;                  ///< Write path.csv, scene.svg, scene.ply here.
  bool json = false;                    ///< One JSON object on stdout.
  bool verbose = false;                 ///< OMPL's info log on stderr.
  std::string sensitivities;            ///< Sensitivity-ensemble file: plan with the learned objective.
  std::string risk;                     ///< With sensitivities: mean | worst | cvar; empty: mean.
  /// With risk cvar: the tail fraction in (0, 1]; NaN: not given (LearnedDeformationObjectiveParams' 0.1).
  double cvar_alpha = std::numeric_limits<double>::quiet_NaN();
};

/// Options of `pliant info`.
struct InfoOptions {
  std::string scenario;              ///< Scenario file.
  std::vector<std::string> defines;  ///< Overrides.
  bool json = false;                 ///< One JSON object on stdout.
};

/// Options of `pliant bench` (docs/benchmarking.md).
struct BenchOptions {
  std::string config;                 ///< Benchmark config (.cfg).
  std::vector<std::string> defines;   ///< Overrides SECTION:KEY=VALUE (config or scenario).
  int runs = 0;                       ///< > 0: replaces run_count.
  double time = 0.0;                  ///< > 0: replaces time_limit, seconds.
  std::string out;                    ///< Log file; empty: <output>/<config stem>.log.
  std::string shard;                  ///< "I/N": only runs with global index mod N == I-1.
  std::vector<std::string> planners;  ///< Only these planner configs (key, alias or log name).
  bool verbose = false;               ///< OMPL's info log, and the runs' stderr, on stderr.
};

/// Options of the hidden `pliant bench-run` (one run; the parent passes everything).
struct BenchRunOptions {
  std::string config;                ///< Benchmark config.
  std::vector<std::string> defines;  ///< Same overrides as the parent.
  std::size_t index = 0;             ///< Planner config index (file order).
  int run = 0;                       ///< Run index.
  std::optional<std::uint32_t> seed;  ///< Absent: io::RunSeed(base, index, run).
  double time = 0.0;                 ///< > 0: replaces time_limit.
  double mem_limit_mb = 0.0;         ///< > 0: RLIMIT_AS for this process, MB.
  bool save_path = false;            ///< Include the path matrix in the JSON.
  bool verbose = false;              ///< OMPL's info log on stderr.
};

/// Options of `pliant voxelize`.
struct VoxelizeOptions {
  std::string mesh;                    ///< Mesh file (.dae, .stl, .obj, .ply, .off).
  double resolution = 0.0;             ///< Cell edge, metres (required).
  std::vector<std::string> materials;  ///< "D,S,ID" for the whole mesh, or "NODE=D,S,ID" per node.
  double padding = 0.0;                ///< Obstacle padding, metres.
  int margin = 1;                      ///< Empty cells around the mesh (plus the padding's).
  double scale = 1.0;                  ///< Extra factor after the file's unit.
  std::string frame = "zup";           ///< zup | assimp (io::MeshFrame).
  bool shell_only = false;             ///< Surface cells only, no interior fill.
  int threads = 0;                     ///< Threads; 0: all hardware threads.
  std::string out;                     ///< Grid file to write (required).
  bool json = false;                   ///< One JSON object on stdout.
};

/// Options of `pliant pareto` (A* Pareto sweep; r3 and se2 scenarios).
struct ParetoOptions {
  std::string scenario;              ///< Empty: the bundled default.
  std::vector<std::string> defines;  ///< Scenario overrides SECTION:KEY=VALUE.
  std::string p = "0:0.01:1";        ///< Weights: FROM:STEP:TO, one value, or a comma list.
  std::string out_dir;               ///< Write pareto.csv, classes.csv, pareto.svg, class_<k>.svg here.
  bool json = false;                 ///< One JSON object on stdout.
};

/// Options of `pliant calibrate` (thesis §3.3.5).
struct CalibrateOptions {
  std::string samples;               ///< Samples CSV (docs/file_formats.md).
  std::vector<std::string> paths;    ///< Paths whose factors form the final factor; empty: all usable.
  double noise_floor = 0.0;          ///< Subtracted from |measured| (clamped at 0).
  bool json = false;                 ///< One JSON object on stdout.
};

/// Options of `pliant validate`.
struct ValidateOptions {
  std::string scenario;              ///< Scenario file.
  std::string path;                  ///< OMPL.app .path file or pliant path.csv.
  std::vector<std::string> defines;  ///< Scenario overrides SECTION:KEY=VALUE.
  bool costs = false;                ///< Also print each valid state's cost.
  bool json = false;                 ///< One JSON object on stdout.
};

/// Options of `pliant simulate` (the contact simulator on a scenario with `[pliant.sim]`).
struct SimulateOptions {
  std::string scenario;              ///< Scenario file (required).
  std::vector<std::string> defines;  ///< Scenario overrides SECTION:KEY=VALUE.
  std::string from;                  ///< Start configuration; empty: the scenario's start.
  std::string to;                    ///< Target configuration; empty: the scenario's goal.
  int particles = 0;                 ///< > 0: replaces [pliant.sim] particles.
  std::string noise;                 ///< Non-empty: replaces [pliant.sim] noise (none, additive, ...).
  std::uint64_t seed = 1;            ///< Particle i draws from core::DeriveSeed(seed, i).
  int threads = 0;                   ///< 0: all hardware threads.
  std::string out_dir;               ///< Write particles.csv and trajectories.svg here.
  bool json = false;                 ///< One JSON object on stdout.
};

/// Options of `pliant learn` (the active-learning loop on a probe scenario, thesis ch. 4).
struct LearnOptions {
  std::string scenario;                  ///< Scenario file with `[pliant.probe]` (required).
  std::vector<std::string> defines;      ///< Scenario overrides SECTION:KEY=VALUE.
  std::string demos;                     ///< Demonstrations folder, read and written; empty: none.
  std::string demonstrator = "insertion";  ///< insertion | planner | files: who demonstrates a task without a file.
  bool active = false;                   ///< --active (the default rule).
  bool random = false;                   ///< --random: the uniform baseline rule.
  int max_demos = 12;                    ///< ActiveLearningParams::max_demonstrations.
  int min_demos = 3;                     ///< ActiveLearningParams::min_demonstrations.
  std::uint64_t seed = 1;                ///< OMPL's global seed and the source of the loop's and learner's seeds.
  double time = 5.0;                     ///< Planning seconds per demonstration.
  int samples = 20;                      ///< Samples per demonstration (DemonstrationSamplerParams::num_samples).
  int replicas = 30;                     ///< Bootstrap replicas.
  std::string out_dir;                   ///< Write learning.json and learning.svg here.
  bool json = false;                     ///< One JSON object on stdout.
  bool verbose = false;                  ///< OMPL's info log on stderr.
};

/// The default scenario of `pliant plan` without arguments.
inline constexpr const char* kDefaultScenario = "triple_wall.cfg";

/// Runs `pliant plan`; returns the process exit code (0 solved exactly, 2 not solved exactly).
int RunPlan(const PlanOptions& options, const std::string& argv0);
/// Runs `pliant bench`; returns 0 when the log was written (whatever the planners did), 1 on errors.
int RunBench(const BenchOptions& options, const std::string& argv0);
/// Runs `pliant bench-run`: prints one JSON object; returns 0, or kBenchRunFailed after an error.
int RunBenchRun(const BenchRunOptions& options);
/// Runs `pliant info`; returns 0.
int RunInfo(const InfoOptions& options, const std::string& argv0);
/// Runs `pliant pareto`; returns 0 when every weight was solved, 2 otherwise.
int RunPareto(const ParetoOptions& options, const std::string& argv0);
/// Runs `pliant calibrate`; returns 0.
int RunCalibrate(const CalibrateOptions& options);
/// Runs `pliant validate`; returns 0 when every state is valid, 2 when some are not.
int RunValidate(const ValidateOptions& options, const std::string& argv0);
/// Runs `pliant simulate`; returns 0.
int RunSimulate(const SimulateOptions& options);
/// Runs `pliant learn`; returns 0 when the loop ended (whatever the stop reason), 3 when it waits
/// for a person's demonstration file.
int RunLearn(const LearnOptions& options);
/// Runs `pliant voxelize`; returns 0 after writing the grid file.
int RunVoxelize(const VoxelizeOptions& options);

}  // namespace pliant::cli
