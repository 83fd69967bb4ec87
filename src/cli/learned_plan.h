// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// `pliant plan --sensitivities FILE [--risk R] [--cvar-alpha A]`: a rigid-body or probe scenario
/// planned with ompl_bridge::LearnedDeformationObjective over a sensitivity-ensemble file (what
/// `pliant learn --out` writes; thesis ch. 4), and what the plan's JSON says about it.
#pragma once

#include <string>

#include <ompl/geometric/PathGeometric.h>
#include <nlohmann/json.hpp>

#include <pliant/app/scenario_problem.h>
#include <pliant/io/scenario.h>

#include "commands.h"

namespace pliant::cli {

/// Checks the learned-objective options before any file is read: --risk and --cvar-alpha need
/// --sensitivities (and --cvar-alpha needs --risk cvar), the risk is mean, worst or cvar, the
/// alpha is in (0, 1], and --objective / --variant do not ask for another objective than the
/// weighted swept-once one. @throws ArgumentError naming the option and its value.
void CheckLearnedOptions(const PlanOptions& options);

/// Reads options.sensitivities, checks it against `scenario` (app::ScenarioEnsemble) and installs
/// the learned objective on `problem`. Returns the plan JSON's "sensitivities" object without
/// its "path" part (file, scenario and source of the file, risk, cvar_alpha, replicas, objects,
/// reference, scale, unlearned_objects). @throws ArgumentError / ConfigError / FileError naming
/// the file, e.g. for an id that is not a material object of the scenario.
nlohmann::json InstallSensitivities(const PlanOptions& options, const io::Scenario& scenario,
                                    app::DeformationProblem* problem);

/// The "path" part of "sensitivities": the path's cost under each replica, their mean, largest
/// and the risk measure of the totals (app::EvaluateLearnedPath).
nlohmann::json LearnedPathJson(const app::DeformationProblem& problem, const ompl::geometric::PathGeometric& path);

}  // namespace pliant::cli
