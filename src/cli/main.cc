// SPDX-License-Identifier: BSD-3-Clause
// The `pliant` command-line tool: plan deformation-aware motions with stock OMPL planners.
#include <cstdint>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include <pliant/ompl_bridge/planner_registry.h>

#include "command_line.h"
#include "commands.h"

int main(int argc, char** argv) {
  using namespace pliant::cli;
  CLI::App app{"pliant — motion planning with the cost of deformation (Phillips-Grafflin 2017)"};
  app.require_subcommand(1);

  PlanOptions plan;
  CLI::App* plan_cmd = app.add_subcommand("plan", "Plan a scenario with an OMPL planner and report the path");
  plan_cmd->add_option("scenario", plan.scenario, "Scenario file (.cfg); default: the bundled triple wall");
  plan_cmd->add_option("--planner", plan.planner, "Planner name (see `pliant planners`)")->capture_default_str();
  plan_cmd->add_option("--param", plan.params, "Planner parameter KEY=VALUE (repeatable)");
  plan_cmd->add_option("--define,-D", plan.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  plan_cmd->add_option("--objective", plan.objective, "auto | weighted | work | integral")->capture_default_str();
  plan_cmd->add_option("--variant", plan.variant, "deformation term of the weighted objective: swept | per_state")
      ->capture_default_str();
  AddNumberOption(plan_cmd, "--p", plan.p, "Pareto weight p of (1-p)*length + p*deformation")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  AddNumberOption(plan_cmd, "--seed", plan.seed, "OMPL random seed")->capture_default_str();
  AddNumberOption(plan_cmd, "--time", plan.time, "Planning time limit, seconds")->check(CLI::PositiveNumber)->capture_default_str();
  plan_cmd->add_option("--out", plan.out_dir, "Write path.csv, scene.svg and scene.ply into this folder");
  plan_cmd->add_flag("--json", plan.json, "Print exactly one JSON object on stdout");
  plan_cmd->add_flag("--verbose,-v", plan.verbose, "Show OMPL's log on stderr");

  InfoOptions info;
  CLI::App* info_cmd = app.add_subcommand("info", "Print a scenario's grid, materials, body and memory");
  info_cmd->add_option("scenario", info.scenario, "Scenario file (.cfg)")->required();
  info_cmd->add_option("--define,-D", info.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  info_cmd->add_flag("--json", info.json, "Print exactly one JSON object on stdout");

  CLI::App* planners_cmd = app.add_subcommand("planners", "List the planner names");

  BenchOptions bench;
  CLI::App* bench_cmd = app.add_subcommand("bench", "Benchmark planners on a config; write an OMPL .log");
  bench_cmd->add_option("config", bench.config, "Benchmark config (.cfg, docs/benchmarking.md)")->required();
  AddNumberOption(bench_cmd, "--runs", bench.runs, "Runs per planner config (replaces run_count)")->check(CLI::PositiveNumber);
  AddNumberOption(bench_cmd, "--time", bench.time, "Seconds per run (replaces time_limit)")->check(CLI::PositiveNumber);
  bench_cmd->add_option("--out", bench.out, "Log file (default: <output>/<config stem>.log)");
  bench_cmd->add_option("--shard", bench.shard, "Run only shard I of N (I/N): global run index mod N == I-1");
  bench_cmd->add_option("--define,-D", bench.defines, "Override SECTION:KEY=VALUE (repeatable)");
  bench_cmd->add_option("--planner", bench.planners, "Only this planner config (key, alias or log name; repeatable)");
  bench_cmd->add_flag("--verbose,-v", bench.verbose, "Show OMPL's log and the runs' stderr");

  BenchRunOptions bench_run;
  std::uint32_t bench_run_seed = 0;
  CLI::App* bench_run_cmd = app.add_subcommand("bench-run", "One benchmark run (used by bench); prints JSON");
  bench_run_cmd->group("");  // hidden
  bench_run_cmd->add_option("config", bench_run.config, "Benchmark config")->required();
  AddNumberOption(bench_run_cmd, "--index", bench_run.index, "Planner config index (file order, from 0)");
  AddNumberOption(bench_run_cmd, "--run", bench_run.run, "Run index (from 0)");
  CLI::Option* seed_option = AddNumberOption(bench_run_cmd, "--seed", bench_run_seed, "Seed (default: derived)");
  AddNumberOption(bench_run_cmd, "--time", bench_run.time, "Seconds (default: time_limit)");
  AddNumberOption(bench_run_cmd, "--mem-limit", bench_run.mem_limit_mb, "Address-space limit, MB (default: none)");
  bench_run_cmd->add_option("--define,-D", bench_run.defines, "Override SECTION:KEY=VALUE (repeatable)");
  bench_run_cmd->add_flag("--save-path", bench_run.save_path, "Include the solution path matrix");
  bench_run_cmd->add_flag("--verbose,-v", bench_run.verbose, "Show OMPL's log on stderr");

  VoxelizeOptions voxelize;
  CLI::App* voxelize_cmd = app.add_subcommand("voxelize", "Voxelize a mesh file into a grid file of materials");
  voxelize_cmd->add_option("mesh", voxelize.mesh, "Mesh file (.dae, .stl, .obj, .ply, .off)")->required();
  AddNumberOption(voxelize_cmd, "--resolution,-r", voxelize.resolution, "Cell edge, metres")->required();
  voxelize_cmd->add_option("--material", voxelize.materials,
                           "D,S,ID for the whole mesh (default 0,1,1: rigid) or NODE=D,S,ID for a scene node (repeatable)");
  AddNumberOption(voxelize_cmd, "--padding", voxelize.padding, "Obstacle padding, metres")->capture_default_str();
  AddNumberOption(voxelize_cmd, "--margin", voxelize.margin, "Empty cells around the mesh")->capture_default_str();
  AddNumberOption(voxelize_cmd, "--scale", voxelize.scale, "Factor after the file's unit (0.001 for mm STL)")->capture_default_str();
  voxelize_cmd->add_option("--frame", voxelize.frame, "zup (file frame, Z up) | assimp (OMPL.app's frame)")->capture_default_str();
  voxelize_cmd->add_flag("--shell-only", voxelize.shell_only, "Surface cells only (no interior fill)");
  AddNumberOption(voxelize_cmd, "--threads", voxelize.threads, "Threads (0: all)")->capture_default_str();
  voxelize_cmd->add_option("--out,-o", voxelize.out, "Grid file to write (.pgrid)")->required();
  voxelize_cmd->add_flag("--json", voxelize.json, "Print exactly one JSON object on stdout");

  ParetoOptions pareto;
  CLI::App* pareto_cmd = app.add_subcommand("pareto", "A* Pareto sweep over p: table, CSV, classes and a plot (r3/se2)");
  pareto_cmd->add_option("scenario", pareto.scenario, "Scenario file (.cfg); default: the bundled triple wall");
  pareto_cmd->add_option("--p", pareto.p, "Weights FROM:STEP:TO (inclusive), one value, or a comma list")
      ->capture_default_str();
  pareto_cmd->add_option("--out", pareto.out_dir, "Write pareto.csv, classes.csv, pareto.svg, class_<k>.svg here");
  pareto_cmd->add_option("--define,-D", pareto.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  pareto_cmd->add_flag("--json", pareto.json, "Print exactly one JSON object on stdout");

  CalibrateOptions calibrate;
  CLI::App* calibrate_cmd =
      app.add_subcommand("calibrate", "Fit the scale between computed deformation cost and measured deformation");
  calibrate_cmd->add_option("samples", calibrate.samples, "Samples CSV (docs/file_formats.md)")->required();
  calibrate_cmd->add_option("--paths", calibrate.paths, "Paths whose factors form the final factor (a,b,...)")
      ->delimiter(',');
  AddNumberOption(calibrate_cmd, "--noise-floor", calibrate.noise_floor, "Subtracted from |measured|, clamped at 0")
      ->check(CLI::NonNegativeNumber);
  calibrate_cmd->add_flag("--json", calibrate.json, "Print exactly one JSON object on stdout");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*plan_cmd) return RunPlan(plan, argv[0]);
    if (*info_cmd) return RunInfo(info, argv[0]);
    if (*pareto_cmd) return RunPareto(pareto, argv[0]);
    if (*calibrate_cmd) return RunCalibrate(calibrate);
    if (*voxelize_cmd) return RunVoxelize(voxelize);
    if (*bench_cmd) return RunBench(bench, argv[0]);
    if (*bench_run_cmd) {
      if (seed_option->count() > 0) bench_run.seed = bench_run_seed;
      return RunBenchRun(bench_run);
    }
    if (*planners_cmd) {
      for (const std::string& name : pliant::ompl_bridge::PlannerRegistry::Default().Names()) std::cout << name << "\n";
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "pliant: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
