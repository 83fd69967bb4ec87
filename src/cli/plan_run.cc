// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of plan_run.h.
#include "plan_run.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include <pliant/core/error.h>
#include <pliant/core/number_parser.h>
#include <pliant/ompl_bridge/planner_registry.h>

#include "cli_support.h"

namespace pliant::cli {
namespace {

std::string ResultWord(const PlanRun& run) {
  return run.solved ? (run.exact ? "solved" : "approximate solution") : "not solved";
}

deform::PathCostVariant ParseVariant(const std::string& name) {
  if (name == "swept") return deform::PathCostVariant::kSweptOnce;
  if (name == "per_state") return deform::PathCostVariant::kPerState;
  throw ArgumentError("--variant must be swept or per_state, got '" + name + "'");
}

}  // namespace

app::ProblemOptions ToProblemOptions(const PlanOptions& options) {
  app::ProblemOptions problem_options;
  problem_options.objective = ompl_bridge::ParseObjectiveKind(options.objective);
  problem_options.planner_name = options.planner;
  problem_options.p = options.p;
  problem_options.variant = ParseVariant(options.variant);
  return problem_options;
}

void CheckPlanOptions(const PlanOptions& options) {
  if (!(std::isfinite(options.time) && options.time > 0.0))
    throw ArgumentError("--time must be finite and > 0, got " + FormatNumber(options.time));
}

PlanRun SolvePlan(ompl::geometric::SimpleSetup& setup, const PlanOptions& options) {
  PlanRun run;
  run.planner = ompl_bridge::PlannerRegistry::Default().Allocate(options.planner, setup.getSpaceInformation(),
                                                                 ParseKeyValues(options.params, "--param"));
  setup.setPlanner(run.planner);
  setup.setup();
  const auto t0 = std::chrono::steady_clock::now();
  run.status = setup.solve(options.time);
  run.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.solved = static_cast<bool>(run.status) && setup.haveSolutionPath();
  run.exact = run.solved && setup.haveExactSolutionPath();
  return run;
}

nlohmann::json ToJson(const ompl_bridge::PathReport& report, bool solved) {
  const auto value = [solved](auto v) { return solved ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["states"] = report.states;
  j["length"] = value(report.length);
  j["deformation_cost"] = value(report.deformation_cost);
  j["deformation_cost_per_state"] = value(report.deformation_cost_per_state);
  j["max_state_cost"] = value(report.max_state_cost);
  j["path_state_cost"] = value(report.path_state_cost);
  j["integral_cost"] = value(report.integral_cost);
  j["path_feasible"] = value(report.feasible);
  return j;
}

nlohmann::json ToJson(const PlanRun& run, const std::string& objective, const PlanOptions& options) {
  nlohmann::json j;
  j["planner"] = run.planner->getName();
  j["objective"] = objective;
  // The p the search used: a planner's own pareto_weight (the lattice A* takes the objective's
  // unless --param sets it), else the objective's.
  j["p"] = run.planner->params().hasParam("pareto_weight")
               ? core::ParseDouble(run.planner->params().getParam("pareto_weight")->getValue()).value_or(options.p)
               : options.p;
  j["seed"] = options.seed;
  j["time_limit_s"] = options.time;
  j["status"] = run.status.asString();
  j["solved"] = run.solved;
  j["exact"] = run.exact;
  j["time_s"] = run.time_s;
  j.update(ToJson(run.report, run.solved));
  return j;
}

int ExitCode(const PlanRun& run) { return run.exact ? 0 : 2; }

void PrintResult(const PlanRun& run, std::ostream& out) {
  out << "result     " << ResultWord(run) << " in " << FormatNumber(run.time_s) << " s (" << run.status.asString()
      << ")\n";
  if (!run.solved) return;
  const ompl_bridge::PathReport& r = run.report;
  out << "path       " << r.states << " states, length " << FormatNumber(r.length) << ", deformation cost "
      << FormatNumber(r.deformation_cost) << " (per state " << FormatNumber(r.deformation_cost_per_state)
      << "), max state cost " << FormatNumber(r.max_state_cost) << (r.feasible ? "" : ", RE-VALIDATION FAILED")
      << "\n";
}

void WritePlanFiles(const std::string& out_dir, const PlanRun& run, const FileWriter& path_csv,
                    const std::vector<std::pair<std::string, FileWriter>>& scene) {
  CreateOutputFolder(out_dir);
  const std::filesystem::path dir(out_dir);
  if (run.solved) WriteFileAtomically((dir / "path.csv").string(), path_csv);
  for (const auto& [name, write] : scene) WriteFileAtomically((dir / name).string(), write);
}

std::string PlanTitle(const std::string& scenario_name, const PlanRun& run) {
  return scenario_name + " — " + run.planner->getName() +
         (run.solved ? (run.exact ? ", solved" : ", approximate") : ", not solved");
}

}  // namespace pliant::cli
