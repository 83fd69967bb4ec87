// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of learned_plan.h.
#include "learned_plan.h"

#include <cmath>

#include <pliant/app/learned_problem.h>
#include <pliant/core/error.h>
#include <pliant/io/sensitivity_ensemble_file.h>

#include "cli_support.h"

namespace pliant::cli {
namespace {

nlohmann::json JsonNumber(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

void CheckLearnedOptions(const PlanOptions& options) {
  const bool alpha_given = !std::isnan(options.cvar_alpha);
  if (options.sensitivities.empty()) {
    if (!options.risk.empty()) throw ArgumentError("--risk needs --sensitivities FILE");
    if (alpha_given) throw ArgumentError("--cvar-alpha needs --sensitivities FILE and --risk cvar");
    return;
  }
  const ompl_bridge::SensitivityRisk risk =
      options.risk.empty() ? ompl_bridge::SensitivityRisk::kMean : app::ParseSensitivityRisk(options.risk);
  if (alpha_given && risk != ompl_bridge::SensitivityRisk::kCvar)
    throw ArgumentError("--cvar-alpha needs --risk cvar, got --risk " + app::RiskName(risk));
  if (alpha_given && !(options.cvar_alpha > 0.0 && options.cvar_alpha <= 1.0))
    throw ArgumentError("--cvar-alpha must be in (0, 1], got " + FormatNumber(options.cvar_alpha));
  if (options.objective != "auto" && options.objective != "weighted")
    throw ArgumentError("--sensitivities plans with the learned (weighted, swept-once) objective; --objective " +
                        options.objective + " asks for another");
  if (options.variant != "swept")
    throw ArgumentError("--sensitivities charges each cell once (swept); --variant " + options.variant +
                        " is not available with it");
}

nlohmann::json InstallSensitivities(const PlanOptions& options, const io::Scenario& scenario,
                                    app::DeformationProblem* problem) {
  const std::string& path = options.sensitivities;
  if (!scenario.problem.objective.empty() && scenario.problem.objective != "weighted")
    throw ArgumentError(scenario.source + ": [problem] objective = " + scenario.problem.objective +
                        " contradicts --sensitivities (the learned objective is weighted)");
  const io::SensitivityEnsembleFile file = io::ReadSensitivityEnsemble(path);
  app::ScenarioEnsembleResult scaled = app::ScenarioEnsemble(file, path, scenario, problem->model->environment());
  ompl_bridge::LearnedDeformationObjectiveParams params;
  params.p = options.p;
  params.risk = options.risk.empty() ? ompl_bridge::SensitivityRisk::kMean : app::ParseSensitivityRisk(options.risk);
  if (!std::isnan(options.cvar_alpha)) params.cvar_alpha = options.cvar_alpha;
  const std::size_t replicas = static_cast<std::size_t>(scaled.ensemble.replicas.rows());
  try {
    app::InstallLearnedObjective(std::move(scaled.ensemble), params, problem);
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(path + ": " + e.what());
  }
  nlohmann::json j = {{"file", path},
                      {"file_scenario", file.scenario},
                      {"file_source", file.source},
                      {"risk", app::RiskName(params.risk)},
                      {"cvar_alpha", params.cvar_alpha},
                      {"replicas", replicas},
                      {"objects", file.object_ids},
                      {"reference", file.reference ? nlohmann::json(*file.reference) : nlohmann::json(nullptr)},
                      {"scale", scaled.scale},
                      {"unlearned_objects", scaled.unlearned_objects}};
  return j;
}

nlohmann::json LearnedPathJson(const app::DeformationProblem& problem, const ompl::geometric::PathGeometric& path) {
  PLIANT_THROW_UNLESS(problem.learned != nullptr, "LearnedPathJson: the problem has no learned objective");
  const app::LearnedPathReport report = app::EvaluateLearnedPath(*problem.learned, path);
  nlohmann::json costs = nlohmann::json::array();
  for (Eigen::Index b = 0; b < report.replica_costs.size(); ++b) costs.push_back(JsonNumber(report.replica_costs[b]));
  return {{"replica_costs", costs},
          {"mean", JsonNumber(report.mean)},
          {"worst", JsonNumber(report.worst)},
          {"risk", JsonNumber(report.risk)}};
}

}  // namespace pliant::cli
