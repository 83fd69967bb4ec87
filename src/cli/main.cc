// SPDX-License-Identifier: BSD-3-Clause
// The `pliant` command-line tool: plan deformation-aware motions with stock OMPL planners.
#include <algorithm>
#include <cstdint>
#include <exception>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <pliant/core/error.h>
#include <pliant/io/atomic_file.h>
#include <pliant/ompl_bridge/planner_registry.h>

#include "command_line.h"
#include "commands.h"

namespace pliant::cli {
namespace {

// A registered subcommand and what runs it once the command line is parsed.
struct Subcommand {
  CLI::App* app;
  std::function<int()> run;
};

// Every subcommand's options, filled by CLI11: they outlive parsing.
struct AllOptions {
  PlanOptions plan;
  InfoOptions info;
  BenchOptions bench;
  BenchRunOptions bench_run;
  std::uint32_t bench_run_seed = 0;
  VoxelizeOptions voxelize;
  ParetoOptions pareto;
  CalibrateOptions calibrate;
  ValidateOptions validate;
  SimulateOptions simulate;
  LearnOptions learn;
};

Subcommand AddPlan(CLI::App& app, PlanOptions& plan, const std::string& argv0) {
  CLI::App* cmd = app.add_subcommand("plan", "Plan a scenario with an OMPL planner and report the path");
  cmd->add_option("scenario", plan.scenario, "Scenario file (.cfg); default: the bundled triple wall");
  cmd->add_option("--planner", plan.planner, "Planner name (see `pliant planners`)")->capture_default_str();
  cmd->add_option("--param", plan.params, "Planner parameter KEY=VALUE (repeatable)");
  cmd->add_option("--define,-D", plan.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  cmd->add_option(
         "--objective", plan.objective,
         "auto | weighted | work | relative_work | integral | length | max_min_clearance | mechanical_work (OMPL's)")
      ->capture_default_str();
  cmd->add_option("--variant", plan.variant, "deformation term of the weighted objective: swept | per_state")
      ->capture_default_str();
  AddNumberOption(cmd, "--p", plan.p, "Pareto weight p of (1-p)*length + p*deformation")
      ->check(InRange(0.0, 1.0))
      ->capture_default_str();
  AddNumberOption(cmd, "--seed", plan.seed, "OMPL random seed")->capture_default_str();
  AddNumberOption(cmd, "--time", plan.time, "Planning time limit, seconds")->check(Positive())->capture_default_str();
  cmd->add_option("--out", plan.out_dir, "Write path.csv, scene.svg and scene.ply into this folder");
  cmd->add_option("--sensitivities", plan.sensitivities,
                  "Plan with learned sensitivities: a sensitivity-ensemble file (.ens, e.g. from pliant learn --out)");
  cmd->add_option("--risk", plan.risk, "With --sensitivities: mean | worst | cvar over the replicas (default mean)");
  AddNumberOption(cmd, "--cvar-alpha", plan.cvar_alpha, "With --risk cvar: tail fraction in (0, 1] (default 0.1)");
  cmd->add_flag("--json", plan.json, "Print exactly one JSON object on stdout");
  cmd->add_flag("--verbose,-v", plan.verbose, "Show OMPL's log on stderr");
  return {cmd, [&plan, argv0] { return RunPlan(plan, argv0); }};
}

Subcommand AddInfo(CLI::App& app, InfoOptions& info, const std::string& argv0) {
  CLI::App* cmd = app.add_subcommand("info", "Print a scenario's grid, materials, body and memory");
  cmd->add_option("scenario", info.scenario, "Scenario file (.cfg)")->required();
  cmd->add_option("--define,-D", info.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  cmd->add_flag("--json", info.json, "Print exactly one JSON object on stdout");
  return {cmd, [&info, argv0] { return RunInfo(info, argv0); }};
}

Subcommand AddPlanners(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("planners", "List the planner names");
  return {cmd, [] {
            for (const std::string& name : ompl_bridge::PlannerRegistry::Default().Names()) std::cout << name << "\n";
            return 0;
          }};
}

Subcommand AddBench(CLI::App& app, BenchOptions& bench, const std::string& argv0) {
  CLI::App* cmd = app.add_subcommand("bench", "Benchmark planners on a config; write an OMPL .log");
  cmd->add_option("config", bench.config, "Benchmark config (.cfg, docs/benchmarking.md)")->required();
  AddNumberOption(cmd, "--runs", bench.runs, "Runs per planner config (replaces run_count)")->check(Positive());
  AddNumberOption(cmd, "--time", bench.time, "Seconds per run (replaces time_limit)")->check(Positive());
  cmd->add_option("--out", bench.out, "Log file (default: <output>/<config stem>.log)");
  cmd->add_option("--shard", bench.shard, "Run only shard I of N (I/N): global run index mod N == I-1")
      ->check(CLI::Validator(  // an empty value is a mistake, not "unsharded"; the form is checked by RunBench
          [](std::string& text) { return text.empty() ? std::string("expects I/N with 1 <= I <= N, got ''") : ""; },
          "I/N"));
  cmd->add_option("--define,-D", bench.defines, "Override SECTION:KEY=VALUE (repeatable)");
  cmd->add_option("--planner", bench.planners, "Only this planner config (key, alias or log name; repeatable)");
  cmd->add_flag("--verbose,-v", bench.verbose, "Show OMPL's log and the runs' stderr");
  return {cmd, [&bench, argv0] { return RunBench(bench, argv0); }};
}

Subcommand AddBenchRun(CLI::App& app, BenchRunOptions& run, std::uint32_t& seed) {
  CLI::App* cmd = app.add_subcommand("bench-run", "One benchmark run (used by bench); prints JSON");
  cmd->group("");  // hidden
  cmd->add_option("config", run.config, "Benchmark config")->required();
  AddNumberOption(cmd, "--index", run.index, "Planner config index (file order, from 0)");
  AddNumberOption(cmd, "--run", run.run, "Run index (from 0)");
  CLI::Option* seed_option = AddNumberOption(cmd, "--seed", seed, "Seed (default: derived)");
  AddNumberOption(cmd, "--time", run.time, "Seconds (default: time_limit)");
  AddNumberOption(cmd, "--mem-limit", run.mem_limit_mb, "Address-space limit, MB (default: none)");
  cmd->add_option("--define,-D", run.defines, "Override SECTION:KEY=VALUE (repeatable)");
  cmd->add_flag("--save-path", run.save_path, "Include the solution path matrix");
  cmd->add_flag("--verbose,-v", run.verbose, "Show OMPL's log on stderr");
  return {cmd, [&run, &seed, seed_option] {
            if (seed_option->count() > 0) run.seed = seed;
            return RunBenchRun(run);
          }};
}

Subcommand AddVoxelize(CLI::App& app, VoxelizeOptions& voxelize) {
  CLI::App* cmd = app.add_subcommand("voxelize", "Voxelize a mesh file into a grid file of materials");
  cmd->add_option("mesh", voxelize.mesh, "Mesh file (.dae, .stl, .obj, .ply, .off)")->required();
  AddNumberOption(cmd, "--resolution,-r", voxelize.resolution, "Cell edge, metres")->required();
  cmd->add_option("--material", voxelize.materials,
                  "D,S,ID for the whole mesh (default 0,1,1: rigid) or NODE=D,S,ID for a scene node (repeatable)");
  AddNumberOption(cmd, "--padding", voxelize.padding, "Obstacle padding, metres")->capture_default_str();
  AddNumberOption(cmd, "--margin", voxelize.margin, "Empty cells around the mesh")->capture_default_str();
  AddNumberOption(cmd, "--scale", voxelize.scale, "Factor after the file's unit (0.001 for mm STL)")->capture_default_str();
  cmd->add_option("--frame", voxelize.frame, "zup (file frame, Z up) | assimp (OMPL.app's frame)")->capture_default_str();
  cmd->add_flag("--shell-only", voxelize.shell_only, "Surface cells only (no interior fill)");
  AddNumberOption(cmd, "--threads", voxelize.threads, "Threads (0: all)")->capture_default_str();
  cmd->add_option("--out,-o", voxelize.out, "Grid file to write (.pgrid)")->required();
  cmd->add_flag("--json", voxelize.json, "Print exactly one JSON object on stdout");
  return {cmd, [&voxelize] { return RunVoxelize(voxelize); }};
}

Subcommand AddPareto(CLI::App& app, ParetoOptions& pareto, const std::string& argv0) {
  CLI::App* cmd = app.add_subcommand("pareto", "A* Pareto sweep over p: table, CSV, classes and a plot (r3/se2)");
  cmd->add_option("scenario", pareto.scenario, "Scenario file (.cfg); default: the bundled triple wall");
  cmd->add_option("--p", pareto.p, "Weights FROM:STEP:TO (inclusive), one value, or a comma list")->capture_default_str();
  cmd->add_option("--out", pareto.out_dir, "Write pareto.csv, classes.csv, pareto.svg, class_<k>.svg here");
  cmd->add_option("--define,-D", pareto.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  cmd->add_flag("--json", pareto.json, "Print exactly one JSON object on stdout");
  return {cmd, [&pareto, argv0] { return RunPareto(pareto, argv0); }};
}

Subcommand AddCalibrate(CLI::App& app, CalibrateOptions& calibrate) {
  CLI::App* cmd =
      app.add_subcommand("calibrate", "Fit the scale between computed deformation cost and measured deformation");
  cmd->add_option("samples", calibrate.samples, "Samples CSV (docs/file_formats.md)")->required();
  cmd->add_option("--paths", calibrate.paths, "Paths whose factors form the final factor (a,b,...)")->delimiter(',');
  AddNumberOption(cmd, "--noise-floor", calibrate.noise_floor, "Subtracted from |measured|, clamped at 0")
      ->check(NonNegative());
  cmd->add_flag("--json", calibrate.json, "Print exactly one JSON object on stdout");
  return {cmd, [&calibrate] { return RunCalibrate(calibrate); }};
}

Subcommand AddValidate(CLI::App& app, ValidateOptions& validate, const std::string& argv0) {
  CLI::App* cmd = app.add_subcommand("validate", "Check every state of a path file (OMPL.app .path or path.csv)");
  cmd->add_option("scenario", validate.scenario, "Scenario file (.cfg)")->required();
  cmd->add_option("path", validate.path, "Path file: OMPL.app .path, or path.csv from `pliant plan --out`")->required();
  cmd->add_option("--define,-D", validate.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  cmd->add_flag("--costs", validate.costs, "Also print each valid state's cost");
  cmd->add_flag("--json", validate.json, "Print exactly one JSON object on stdout");
  return {cmd, [&validate, argv0] { return RunValidate(validate, argv0); }};
}

Subcommand AddSimulate(CLI::App& app, SimulateOptions& simulate) {
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Simulate particles of the compliant controller toward a target through contact (thesis App. B)");
  cmd->add_option("scenario", simulate.scenario, "Scenario file (.cfg) with a [pliant.sim] section")->required();
  cmd->add_option("--define,-D", simulate.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  cmd->add_option("--from", simulate.from,
                  "Start configuration: x,y,z (r3), x,y,theta (se2) or x,y,z,qx,qy,qz,qw (se3); default: the start");
  cmd->add_option("--to", simulate.to, "Target configuration, as --from; default: the goal");
  AddNumberOption(cmd, "--particles,-n", simulate.particles, "Particles (default: [pliant.sim] particles)")
      ->check(Positive());
  cmd->add_option("--noise", simulate.noise,
                  "Noise model replacing [pliant.sim] noise: none, additive, proportional, thesis, binned "
                  "(its parameters come from the scenario)");
  AddNumberOption(cmd, "--seed", simulate.seed, "Seed; particle i draws from DeriveSeed(seed, i)")->capture_default_str();
  AddNumberOption(cmd, "--threads", simulate.threads, "Threads (0: all)")->check(NonNegative())->capture_default_str();
  cmd->add_option("--out,-o", simulate.out_dir, "Write particles.csv and trajectories.svg into this folder");
  cmd->add_flag("--json", simulate.json, "Print exactly one JSON object on stdout");
  return {cmd, [&simulate] { return RunSimulate(simulate); }};
}

Subcommand AddLearn(CLI::App& app, LearnOptions& learn) {
  CLI::App* cmd = app.add_subcommand(
      "learn",
      "Learn object sensitivities from demonstrations of probe insertion, choosing tasks actively (thesis ch. 4)");
  cmd->add_option("scenario", learn.scenario, "Scenario file (.cfg) with a [pliant.probe] section")->required();
  cmd->add_option("--demos", learn.demos, "Demonstrations folder: DIR/task-NN.demo is read if present, else written");
  cmd->add_option("--demonstrator", learn.demonstrator,
                  "Who demonstrates a task without a file: insertion (the straight-insertion expert) | planner "
                  "(probeinsertion with RRT*, --time each) | files (write task-NN.task, exit 3)")
      ->check(CLI::IsMember({"insertion", "planner", "files"}))
      ->capture_default_str();
  CLI::Option* active = cmd->add_flag("--active", learn.active, "Ask about the least determined ratio (default)");
  cmd->add_flag("--random", learn.random, "Ask about a uniformly drawn pair (the baseline)")->excludes(active);
  // Caps (docs/limits.md): every demonstration is planned and re-estimated, every sample and
  // replica is held and solved.
  AddNumberOption(cmd, "--max-demos", learn.max_demos, "Stop after this many demonstrations")
      ->check(InRange(1, 1000))
      ->capture_default_str();
  AddNumberOption(cmd, "--min-demos", learn.min_demos, "The active rule never stops before this many")
      ->check(InRange(1, 1000))
      ->capture_default_str();
  AddNumberOption(cmd, "--seed", learn.seed, "Seed of OMPL, the task draws and the learner")->capture_default_str();
  AddNumberOption(cmd, "--time", learn.time, "Planning seconds per planned demonstration")
      ->check(Positive())
      ->capture_default_str();
  AddNumberOption(cmd, "--samples", learn.samples, "Perturbed samples per demonstration")
      ->check(InRange(1, 10000))
      ->capture_default_str();
  AddNumberOption(cmd, "--replicas", learn.replicas, "Bootstrap replicas (>= 2)")
      ->check(InRange(2, 10000))
      ->capture_default_str();
  cmd->add_option("--out", learn.out_dir, "Write learning.json and learning.svg into this folder");
  cmd->add_option("--define,-D", learn.defines, "Scenario override SECTION:KEY=VALUE (repeatable)");
  cmd->add_flag("--json", learn.json, "Print exactly one JSON object on stdout");
  cmd->add_flag("--verbose,-v", learn.verbose, "Show OMPL's log on stderr");
  return {cmd, [&learn] { return RunLearn(learn); }};
}

// Runs the parsed subcommand; an error is printed on stderr with exit code 1.
// The error object a --json run prints on stdout (docs/file_formats.md, "Errors"), so that a
// script reading stdout never gets an empty document: the message, its kind and, where known, the
// file, line, section, key and value. Flat, as `pliant bench-run`'s {"error": …}.
nlohmann::json ErrorJson(const std::string& kind, const std::string& message) {
  return {{"error", message}, {"kind", kind}};
}

nlohmann::json ErrorJson(const std::exception& e) {
  if (const auto* c = dynamic_cast<const ConfigError*>(&e)) {
    nlohmann::json j = ErrorJson("config", e.what());
    if (!c->file().empty()) j["file"] = c->file();
    if (c->line() > 0) j["line"] = c->line();
    if (!c->section().empty()) j["section"] = c->section();
    if (!c->key().empty()) j["key"] = c->key();
    if (!c->value().empty()) j["value"] = c->value();
    return j;
  }
  if (const auto* f = dynamic_cast<const FileError*>(&e)) {
    nlohmann::json j = ErrorJson("file", e.what());
    j["file"] = f->path();
    return j;
  }
  if (dynamic_cast<const ArgumentError*>(&e) != nullptr) return ErrorJson("argument", e.what());
  return ErrorJson("internal", e.what());
}

// Prints an error (stderr always; with --json also the error object on stdout) and returns 1.
int ReportError(const nlohmann::json& error, bool json) {
  std::cerr << "pliant: error: " << error["error"].get<std::string>() << std::endl;
  if (json) std::cout << error.dump() << std::endl;
  return 1;
}

// True if the subcommand has a --json flag and it was given.
bool WantsJson(const CLI::App& command) {
  const CLI::Option* json = command.get_option_no_throw("--json");
  return json != nullptr && json->count() > 0;
}

int RunParsed(const std::vector<Subcommand>& commands) {
  for (const Subcommand& c : commands) {
    if (!*c.app) continue;
    try {
      return c.run();
    } catch (const std::bad_alloc&) {
      // Inputs are bounded before anything is allocated (docs/limits.md); reaching this means a
      // limit is missing or the machine is short of memory for a legal input.
      return ReportError(ErrorJson("memory", "out of memory while running '" + c.app->get_name() +
                                                 "' (the inputs' limits are in docs/limits.md)"),
                         WantsJson(*c.app));
    } catch (const std::exception& e) {
      return ReportError(ErrorJson(e), WantsJson(*c.app));
    }
  }
  return 0;
}

}  // namespace
}  // namespace pliant::cli

int main(int argc, char** argv) {
  using namespace pliant::cli;
  pliant::io::RemoveTemporariesOnSignal();  // Ctrl-C during voxelize leaves no .tmp-… behind
  CLI::App app{"pliant — motion planning with the cost of deformation (Phillips-Grafflin 2017)"};
  app.require_subcommand(1);
  AllOptions o;
  const std::string argv0 = argv[0];
  const std::vector<Subcommand> commands = {
      AddPlan(app, o.plan, argv0),         AddInfo(app, o.info, argv0),
      AddPlanners(app),                    AddBench(app, o.bench, argv0),
      AddBenchRun(app, o.bench_run, o.bench_run_seed), AddVoxelize(app, o.voxelize),
      AddPareto(app, o.pareto, argv0),     AddCalibrate(app, o.calibrate),
      AddValidate(app, o.validate, argv0), AddSimulate(app, o.simulate),
      AddLearn(app, o.learn)};
  // Before parsing, so that a usage error still gets its error object.
  const bool json = std::any_of(argv + 1, argv + argc, [](const char* a) { return std::string(a) == "--json"; });
  if (argc > 1 && argv[1][0] != '-') {  // CLI11 would only say "A subcommand is required"
    std::string known;
    bool found = false;
    for (const Subcommand& c : commands) {
      found = found || c.app->get_name() == argv[1];
      if (!c.app->get_group().empty()) known += (known.empty() ? "" : ", ") + c.app->get_name();
    }
    if (!found) {
      return ReportError(
          ErrorJson("usage", "unknown command '" + std::string(argv[1]) + "' (commands: " + known + ")"), json);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help: usage on stdout, exit 0
    // Every usage error exits 1 with the tool's prefix, like every other error (CLI11's own
    // codes are 100 and up).
    std::cerr << "pliant: error: " << e.what() << "\nRun with --help for more information." << std::endl;
    if (json) std::cout << ErrorJson("usage", e.what()).dump() << std::endl;
    return 1;
  }
  return RunParsed(commands);
}
