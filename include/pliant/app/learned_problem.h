// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Planning a scenario with learned sensitivities (Phillips-Grafflin 2017, ch. 4; research notes
/// §2.2): a sensitivity-ensemble file (io/sensitivity_ensemble_file.h) checked against the
/// scenario's objects and put in its units, installed as the problem's
/// ompl_bridge::LearnedDeformationObjective, and a planned path measured under every replica.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <Eigen/Core>

#include <pliant/app/scenario_problem.h>
#include <pliant/io/scenario.h>
#include <pliant/io/sensitivity_ensemble_file.h>
#include <pliant/ompl_bridge/learned_deformation_objective.h>

namespace pliant::app {

/// A file's ensemble in a scenario's units, and how it got there.
struct ScenarioEnsembleResult {
  ompl_bridge::SensitivityEnsemble ensemble;  ///< The file's objects; values × `scale`.
  /// The factor applied: the scenario's sensitivity of the file's reference object, or 1 for a
  /// file of absolute values (reference none).
  double scale = 1.0;
  /// Material objects of the scenario that the file does not name: they keep the scenario's S.
  std::vector<std::uint32_t> unlearned_objects;
};

/// Checks `file` (read from `file_name`) against `scenario`'s environment and scales it: every
/// object id must be a material object (id > 0) of `environment` — the grid the scenario built —
/// and a name the file gives an object must be the name of a `[pliant.material.NAME]` of that id.
/// A relative file is multiplied by the scenario's sensitivity of its reference object (learning
/// recovers ratios only; the scenario supplies the one absolute value).
/// @throws ArgumentError naming `file_name` and the object for an id that is not a material
///         object of the scenario, a name that differs from the scenario's, or a reference
///         object whose voxels' sensitivities are not one finite value > 0.
ScenarioEnsembleResult ScenarioEnsemble(const io::SensitivityEnsembleFile& file, const std::string& file_name,
                                        const io::Scenario& scenario,
                                        const grid::VoxelGrid<deform::DeformationVoxel>& environment);

/// Replaces `problem`'s objective by a LearnedDeformationObjective over `ensemble` and the
/// problem's cost model (a rigid body), keeping the installed objective's cost threshold; sets
/// problem->learned and problem->objective (kWeighted: the learned objective is the weighted
/// swept-once objective at learned sensitivities). Probe problems plan with it unchanged
/// (probeinsertion ranks goals by its stateCost and checks shortcuts with its path costs).
/// @throws std::invalid_argument as LearnedDeformationObjective's constructor (a body with a
///         deformable point, bad params, ids without material voxels), or for a null problem.
void InstallLearnedObjective(ompl_bridge::SensitivityEnsemble ensemble,
                             const ompl_bridge::LearnedDeformationObjectiveParams& params, DeformationProblem* problem);

/// A path measured under every replica of a learned objective.
struct LearnedPathReport {
  /// B: Σ over the path's motions of (1 − p)·distance + p·C_b (ReplicaMotionCosts): the path's
  /// cost if replica b were the truth; +inf where a motion is infinite under b.
  Eigen::VectorXd replica_costs;
  double mean = 0.0;   ///< Mean of replica_costs: the path's expected cost (exact, C is linear in S).
  double worst = 0.0;  ///< Largest of replica_costs.
  /// The objective's risk measure applied to the path's totals (mean, worst, or CVaR: mean of the
  /// ⌈α·B⌉ largest): the path's true risk, at most the sum of per-motion risks a planner minimises.
  double risk = 0.0;
};

/// The per-replica costs of `path` under `objective` (its motions, not memoised).
LearnedPathReport EvaluateLearnedPath(const ompl_bridge::LearnedDeformationObjective& objective,
                                      const ompl::geometric::PathGeometric& path);

/// "mean", "worst" or "cvar" (the `--risk` words).
std::string RiskName(ompl_bridge::SensitivityRisk risk);
/// Inverse of RiskName. @throws ArgumentError for another word.
ompl_bridge::SensitivityRisk ParseSensitivityRisk(const std::string& word);

}  // namespace pliant::app
