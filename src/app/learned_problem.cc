// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of learned_problem.h.
#include <pliant/app/learned_problem.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include <pliant/core/error.h>

namespace pliant::app {
namespace {

// Sensitivities of each material object (id > 0) of the environment: every value its voxels hold.
std::map<std::uint32_t, std::set<float>> MaterialObjects(const grid::VoxelGrid<deform::DeformationVoxel>& environment) {
  std::map<std::uint32_t, std::set<float>> objects;
  const deform::DeformationVoxel* v = environment.data();
  for (std::int64_t c = 0; c < environment.num_cells(); ++c)
    if (v[c].is_material() && v[c].object_id != 0) objects[v[c].object_id].insert(v[c].sensitivity);
  return objects;
}

std::string IdList(const std::map<std::uint32_t, std::set<float>>& objects) {
  std::ostringstream out;
  for (const auto& [id, unused] : objects) out << (out.tellp() > 0 ? " " : "") << id;
  return out.str().empty() ? "none" : out.str();
}

}  // namespace

ScenarioEnsembleResult ScenarioEnsemble(const io::SensitivityEnsembleFile& file, const std::string& file_name,
                                        const io::Scenario& scenario,
                                        const grid::VoxelGrid<deform::DeformationVoxel>& environment) {
  try {
    io::Validate(file);
  } catch (const std::invalid_argument& e) {
    throw ArgumentError(file_name + ": " + e.what());
  }
  const std::map<std::uint32_t, std::set<float>> objects = MaterialObjects(environment);
  for (const std::uint32_t id : file.object_ids)
    PLIANT_THROW_UNLESS(objects.count(id) == 1, file_name << ": object " << id << " is not a material object of "
                                                          << scenario.source << " (its objects: " << IdList(objects)
                                                          << ")");
  for (const auto& [id, name] : file.names) {
    std::vector<std::string> scenario_names;
    for (const io::ScenarioMaterial& m : scenario.materials)
      if (m.voxel.object_id == id) scenario_names.push_back(m.name);
    PLIANT_THROW_UNLESS(
        scenario_names.empty() || std::find(scenario_names.begin(), scenario_names.end(), name) != scenario_names.end(),
        file_name << ": object " << id << " is named '" << name << "' in the file but '" << scenario_names.front()
                  << "' in " << scenario.source << " (an ensemble of another scenario?)");
  }
  ScenarioEnsembleResult result;
  if (file.reference) {
    const std::set<float>& s = objects.at(*file.reference);
    const double s_ref = static_cast<double>(*s.begin());
    PLIANT_THROW_UNLESS(s.size() == 1 && std::isfinite(s_ref) && s_ref > 0.0,
                        file_name << ": the values are relative to object " << *file.reference
                                  << ", whose sensitivity in " << scenario.source
                                  << " must be one finite value > 0 to scale them, got "
                                  << (s.size() == 1 ? std::to_string(s_ref) : std::to_string(s.size()) + " values"));
    result.scale = s_ref;
  }
  result.ensemble.object_ids = file.object_ids;
  result.ensemble.replicas = file.replicas * result.scale;
  for (const auto& [id, unused] : objects)
    if (std::find(file.object_ids.begin(), file.object_ids.end(), id) == file.object_ids.end())
      result.unlearned_objects.push_back(id);
  return result;
}

void InstallLearnedObjective(ompl_bridge::SensitivityEnsemble ensemble,
                             const ompl_bridge::LearnedDeformationObjectiveParams& params,
                             DeformationProblem* problem) {
  PLIANT_THROW_UNLESS(problem != nullptr && problem->setup != nullptr, "InstallLearnedObjective: no problem");
  ompl::geometric::SimpleSetup& setup = *problem->setup;
  auto objective = std::make_shared<ompl_bridge::LearnedDeformationObjective>(
      setup.getSpaceInformation(), problem->cost(), std::move(ensemble), params);
  if (const ompl::base::OptimizationObjectivePtr& old = setup.getOptimizationObjective())
    objective->setCostThreshold(old->getCostThreshold());
  setup.setOptimizationObjective(objective);
  problem->learned = objective;
  problem->objective = ompl_bridge::ObjectiveKind::kWeighted;
}

LearnedPathReport EvaluateLearnedPath(const ompl_bridge::LearnedDeformationObjective& objective,
                                      const ompl::geometric::PathGeometric& path) {
  LearnedPathReport report;
  report.replica_costs = Eigen::VectorXd::Zero(objective.ensemble().replicas.rows());
  for (std::size_t i = 1; i < path.getStateCount(); ++i)
    report.replica_costs += objective.ReplicaMotionCosts(path.getState(i - 1), path.getState(i));
  report.mean = report.replica_costs.mean();
  report.worst = report.replica_costs.maxCoeff();
  switch (objective.params().risk) {
    case ompl_bridge::SensitivityRisk::kMean:
      report.risk = report.mean;
      break;
    case ompl_bridge::SensitivityRisk::kWorstCase:
      report.risk = report.worst;
      break;
    case ompl_bridge::SensitivityRisk::kCvar: {
      // The same tail as the objective's per-motion CVaR: the ⌈α·B⌉ largest (at least one).
      Eigen::VectorXd sorted = report.replica_costs;
      std::sort(sorted.data(), sorted.data() + sorted.size());
      const auto b = static_cast<double>(sorted.size());
      const auto tail = std::clamp<Eigen::Index>(
          static_cast<Eigen::Index>(std::ceil(objective.params().cvar_alpha * b - 1e-9)), 1, sorted.size());
      report.risk = sorted.tail(tail).mean();
      break;
    }
  }
  return report;
}

std::string RiskName(ompl_bridge::SensitivityRisk risk) {
  switch (risk) {
    case ompl_bridge::SensitivityRisk::kMean:
      return "mean";
    case ompl_bridge::SensitivityRisk::kWorstCase:
      return "worst";
    case ompl_bridge::SensitivityRisk::kCvar:
      return "cvar";
  }
  return "invalid";
}

ompl_bridge::SensitivityRisk ParseSensitivityRisk(const std::string& word) {
  for (const auto risk : {ompl_bridge::SensitivityRisk::kMean, ompl_bridge::SensitivityRisk::kWorstCase,
                          ompl_bridge::SensitivityRisk::kCvar})
    if (word == RiskName(risk)) return risk;
  throw ArgumentError("--risk must be mean, worst or cvar, got '" + word + "'");
}

}  // namespace pliant::app
