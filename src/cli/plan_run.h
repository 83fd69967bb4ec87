// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What `pliant plan` does the same way for rigid bodies and arms: allocate the planner, solve
/// for the time limit, and report the result and the measured path (one JSON form, one text form).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include <pliant/app/scenario_problem.h>
#include <pliant/ompl_bridge/path_report.h>

#include "commands.h"

namespace pliant::cli {

/// One solve of a set-up problem.
struct PlanRun {
  ompl::base::PlannerPtr planner;     ///< The registry's planner, parameters applied.
  ompl::base::PlannerStatus status;   ///< What solve() returned.
  double time_s = 0.0;                ///< Wall time of solve().
  bool solved = false;                ///< A solution path exists (exact or approximate).
  bool exact = false;                 ///< The path reaches the goal.
  ompl_bridge::PathReport report;     ///< The path measured (ompl_bridge::EvaluatePath); empty if !solved.
};

/// Throws ArgumentError for a --time that is not finite and > 0 (checked before any file is read).
void CheckPlanOptions(const PlanOptions& options);

/// The problem options a plan's --objective, --planner, --p and --variant ask for.
/// @throws ArgumentError for an unknown objective or variant.
app::ProblemOptions ToProblemOptions(const PlanOptions& options);

/// Allocates `options.planner` with its --param values on `setup`, sets it up and solves for
/// `options.time` seconds. The report is left for the caller (it knows the problem's models).
PlanRun SolvePlan(ompl::geometric::SimpleSetup& setup, const PlanOptions& options);

/// A path report as JSON: states, length, deformation_cost (swept once), deformation_cost_per_state,
/// max_state_cost, path_state_cost and path_feasible; every value but states null when `solved` is false.
nlohmann::json ToJson(const ompl_bridge::PathReport& report, bool solved);

/// The keys every plan prints: planner, objective, p, seed, time limit, status, solved, exact,
/// time_s and the path report's keys (ToJson).
nlohmann::json ToJson(const PlanRun& run, const std::string& objective, const PlanOptions& options);

/// Exit code of a plan: 0 for an exact solution, 2 otherwise.
int ExitCode(const PlanRun& run);

/// The "result" and "path" lines of the text summary.
void PrintResult(const PlanRun& run, std::ostream& out);

/// Writes one output file (atomically, cli_support.h).
using FileWriter = std::function<void(std::ostream&)>;

/// --out: creates `out_dir`, writes path.csv with `path_csv` if the plan solved, then each
/// (file name, writer) of `scene`.
void WritePlanFiles(const std::string& out_dir, const PlanRun& run, const FileWriter& path_csv,
                    const std::vector<std::pair<std::string, FileWriter>>& scene);

/// "<name> — <planner>, solved|approximate|not solved": the title of a plan's pictures.
std::string PlanTitle(const std::string& scenario_name, const PlanRun& run);

}  // namespace pliant::cli
