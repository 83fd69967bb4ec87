// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `pliant bench-run`: one benchmark run in its own process (seeded before any OMPL RNG
/// exists, memory capped with setrlimit), printing one JSON object; and the planner-config
/// builder the parent shares.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>

#include <ompl/base/PlannerData.h>
#include <ompl/util/RandomNumbers.h>
#include <nlohmann/json.hpp>

#include <pliant/app/learned_problem.h>
#include <pliant/core/error.h>
#include <pliant/core/number_parser.h>
#include <pliant/io/benchmark_log.h>
#include <pliant/io/sensitivity_ensemble_file.h>
#include <pliant/ompl_bridge/planner_registry.h>

#include "bench_internal.h"
#include "cli_support.h"
#include "commands.h"
#include "plan_run.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pliant::cli {
namespace {

static_assert(static_cast<int>(io::RunStatus::kExactSolution) == ob::PlannerStatus::EXACT_SOLUTION &&
                  static_cast<int>(io::RunStatus::kCrash) == ob::PlannerStatus::CRASH &&
                  static_cast<int>(io::RunStatus::kAbort) == ob::PlannerStatus::ABORT,
              "io::RunStatus must mirror ompl::base::PlannerStatus::StatusType");

[[noreturn]] void FailAt(const std::string& file, int line, const std::string& problem) {
  throw io::ConfigError(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + problem, file, line);
}

deform::PathCostVariant Variant(const std::string& name) {
  return name == "per_state" ? deform::PathCostVariant::kPerState : deform::PathCostVariant::kSweptOnce;
}

// Peak resident set of this process image, MB (VmHWM: counted from exec, unlike getrusage's
// ru_maxrss, which a spawned child inherits from its parent).
double PeakResidentMb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return std::nan("");
}

// `[benchmark] pliant.sensitivities`: the learned objective over the file, as `plan --sensitivities`.
void InstallBenchSensitivities(const io::BenchmarkConfig& config, double p, BenchPlanner* bench) {
  const io::BenchmarkSettings& b = config.benchmark;
  auto* problem = std::get_if<app::DeformationProblem>(&bench->problem);
  if (problem == nullptr)
    throw ArgumentError("[benchmark] pliant.sensitivities = " + b.sensitivities +
                        ": the learned objective plans rigid bodies and probes, not robot scenarios");
  const io::SensitivityEnsembleFile file = io::ReadSensitivityEnsemble(b.sensitivities);
  app::ScenarioEnsembleResult scaled =
      app::ScenarioEnsemble(file, b.sensitivities, config.scenario, problem->model->environment());
  ompl_bridge::LearnedDeformationObjectiveParams params;
  params.p = p;
  params.risk = app::ParseSensitivityRisk(b.risk);
  params.cvar_alpha = b.cvar_alpha;
  try {
    app::InstallLearnedObjective(std::move(scaled.ensemble), params, problem);
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(b.sensitivities + ": " + e.what());
  }
}

}  // namespace

std::vector<std::string> BenchPlannerNames() { return ompl_bridge::PlannerRegistry::Default().Names(); }

BenchPlanner MakeBenchPlanner(const io::BenchmarkConfig& config, std::size_t index) {
  PLIANT_THROW_UNLESS(index < config.planners.size(), "planner config index " << index
                                                                              << " out of range (the config has "
                                                                              << config.planners.size() << ")");
  const io::BenchmarkPlanner& p = config.planners[index];
  const io::BenchmarkSettings& b = config.benchmark;
  const std::string where = "[planner] " + p.planner;
  app::ProblemOptions options;
  options.objective = ompl_bridge::ParseObjectiveKind(b.objective);
  options.planner_name = p.planner;
  options.p = p.p.value_or(b.p);  // `<planner>.pliant.p` wins over `[benchmark] pliant.p`
  options.variant = Variant(b.variant);
  for (const io::BenchmarkSetting& c : p.context)
    if (c.key != "objective.threshold") options.ompl_context.emplace_back(c.key, c.value);
  const auto make_problem = [&]() -> BenchProblem {
    try {
      if (config.robot) return app::MakeRobotProblem(*config.robot, options);
      return app::MakeDeformationProblem(config.scenario, options);
    } catch (const ConfigError&) {
      throw;
    } catch (const FileError&) {  // a missing mesh is the mesh file's error, not the config's
      throw;
    } catch (const std::exception& e) {
      FailAt(p.file, p.line, where + ": " + e.what());
    }
  };
  BenchPlanner result{make_problem(), nullptr, "", {}};
  if (!b.sensitivities.empty()) InstallBenchSensitivities(config, options.p, &result);
  if (p.p && result.objective() != ompl_bridge::ObjectiveKind::kWeighted)
    FailAt(p.file, p.p_line,
           "[planner] " + p.planner + ".pliant.p = '" + FormatNumber(*p.p) +
               "': p weighs the weighted objective, but this config uses the " +
               ompl_bridge::ToString(result.objective()) +
               " objective (set [benchmark] pliant.objective = weighted)");
  og::SimpleSetup& setup = result.setup();
  std::optional<double> threshold = config.scenario.problem.objective_threshold;
  for (const io::BenchmarkSetting& c : p.context)
    if (c.key == "objective.threshold") threshold = core::ParseDouble(c.value).value();  // checked by the reader
  if (threshold) setup.getOptimizationObjective()->setCostThreshold(ob::Cost(*threshold));

  const ompl_bridge::PlannerRegistry registry = ompl_bridge::PlannerRegistry::Default();
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  std::map<std::string, std::string> params;
  for (const io::BenchmarkSetting& s : p.params) {
    try {
      (void)registry.Allocate(p.planner, si, {{s.key, s.value}});  // names the key and value on failure
    } catch (const std::exception& e) {
      FailAt(s.file, s.line, "[planner] " + p.planner + "." + s.key + " = '" + s.value + "': " + e.what());
    }
    params[s.key] = s.value;
  }
  result.planner = registry.Allocate(p.planner, si, params);
  if (!p.alias.empty()) result.planner->setName(p.alias);
  setup.setPlanner(result.planner);
  try {
    setup.setup();
  } catch (const std::exception& e) {
    FailAt(p.file, p.line, where + ": setup failed: " + e.what());
  }
  result.log_name = "geometric_" + result.planner->getName();
  result.planner->params().getParams(result.common);
  si->params().getParams(result.common);
  result.common["objective"] = ompl_bridge::ToString(result.objective());
  if (result.objective() == ompl_bridge::ObjectiveKind::kWeighted) {
    result.common["objective.p"] = FormatNumber(options.p);
    result.common["objective.variant"] = config.robot ? "per_state" : b.variant;  // arms charge per state
  }
  if (!b.sensitivities.empty()) {
    result.common["objective"] = "learned";
    result.common["objective.sensitivities"] = b.sensitivities;
    result.common["objective.risk"] = b.risk;
    if (b.risk == "cvar") result.common["objective.cvar_alpha"] = FormatNumber(b.cvar_alpha);
  }
  if (threshold) result.common["objective.threshold"] = FormatNumber(*threshold);
  return result;
}

namespace {

// A memory cap for this process only (the parent records what happens when it is hit). Not in
// sanitizer builds: ASan reserves terabytes of address space, so any RLIMIT_AS kills it at once.
void LimitAddressSpace(double mem_limit_mb) {
#ifndef PLIANT_SANITIZE
  if (mem_limit_mb <= 0.0) return;
  const double bytes = mem_limit_mb * 1024.0 * 1024.0;
  struct rlimit limit {};
  limit.rlim_cur = limit.rlim_max = bytes >= 1.8e19 ? RLIM_INFINITY : static_cast<rlim_t>(bytes);
  setrlimit(RLIMIT_AS, &limit);
#else
  (void)mem_limit_mb;
#endif
}

// The "solution" object of a run with a path: the planner's own path (no simplification, so
// the cost is the planner's result) measured by pliant, plus OMPL's path properties.
nlohmann::json SolutionJson(const BenchPlanner& bench, bool exact, bool save_path) {
  og::SimpleSetup& setup = bench.setup();
  og::PathGeometric& path = setup.getSolutionPath();
  const ompl_bridge::PathReport report = bench.Evaluate(path);
  nlohmann::json s = ToJson(report, true);
  s["approximate"] = !exact;
  s["correct"] = report.feasible && path.check();
  s["clearance"] = path.clearance();
  s["smoothness"] = path.smoothness();
  s["segments"] = path.getStateCount() > 0 ? path.getStateCount() - 1 : 0;
  s["difference"] = setup.getProblemDefinition()->getSolutionDifference();
  s["best_cost"] = path.cost(setup.getOptimizationObjective()).value();
  if (save_path) {
    std::ostringstream matrix;
    path.printAsMatrix(matrix);
    s["path"] = matrix.str();
  }
  return s;
}

// Loads the config, seeds OMPL, builds the planner config, solves and fills `result` (the seed
// first, so that an error object still names it).
void RunOne(const BenchRunOptions& options, nlohmann::json* result) {
  const io::BenchmarkConfig config = io::LoadBenchmarkConfig(options.config, options.defines, BenchPlannerNames());
  PLIANT_THROW_UNLESS(options.index < config.planners.size(),
                      "--index " << options.index << " out of range (" << config.planners.size()
                                 << " planner configs)");
  PLIANT_THROW_UNLESS(options.run >= 0, "--run must be >= 0, got " << options.run);
  const std::uint32_t seed = options.seed ? *options.seed : io::RunSeed(config.benchmark.seed, options.index, options.run);
  // OMPL 1.5.2 honours the seed only before its first RNG exists: nothing random exists yet.
  ompl::RNG::setSeed(seed);
  RouteOmplLogToStderr(options.verbose);
  const double time_limit = options.time > 0.0 ? options.time : config.benchmark.time_limit;
  (*result)["seed"] = seed;
  BenchPlanner bench = MakeBenchPlanner(config, options.index);
  og::SimpleSetup& setup = bench.setup();
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  si->getMotionValidator()->resetMotionCounter();

  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.solve(time_limit);
  (*result)["time"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const bool has_path = setup.haveSolutionPath();
  const bool exact = has_path && setup.haveExactSolutionPath();
  (*result)["status"] = static_cast<int>(ob::PlannerStatus::StatusType(status));
  (*result)["exact"] = exact;
  ob::PlannerData data(si);
  bench.planner->getPlannerData(data);
  (*result)["graph_states"] = data.numVertices();
  (*result)["graph_motions"] = data.numEdges();
  const auto& validator = si->getMotionValidator();
  const unsigned valid = validator->getValidMotionCount(), invalid = validator->getInvalidMotionCount();
  if (valid + invalid > 0) (*result)["valid_segment_fraction"] = double(valid) / double(valid + invalid);
  if (has_path) (*result)["solution"] = SolutionJson(bench, exact, options.save_path);
  (*result)["memory_mb"] = PeakResidentMb();
}

}  // namespace

int RunBenchRun(const BenchRunOptions& options) {
  LimitAddressSpace(options.mem_limit_mb);
  nlohmann::json result;
  try {
    RunOne(options, &result);
  } catch (const std::exception& e) {
    result["error"] = e.what();  // with whatever was known before the failure (the seed)
    std::cout << result.dump() << std::endl;
    return kBenchRunFailed;
  }
  std::cout << result.dump() << std::endl;
  return 0;
}

}  // namespace pliant::cli
