// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A rigid-body scenario file (io/scenario.h) in, a ready-to-solve OMPL problem out: the
/// scenario's assets read once (io::LoadScenarioAssets), the cost model and, with a robot and a
/// world mesh, exact FCL checks of the rigid parts (collision::HybridCostModel), wired by
/// ompl_bridge::MakeSimpleSetup. The app layer is the only one that reads files and builds OMPL
/// problems; ompl_bridge depends on the library layers and OMPL only.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <pliant/collision/hybrid_cost_model.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/io/scenario.h>
#include <pliant/learning/probe_task.h>
#include <pliant/ompl_bridge/learned_deformation_objective.h>
#include <pliant/ompl_bridge/objective_kind.h>
#include <pliant/ompl_bridge/path_report.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::app {

/// How a scenario with a robot and a world mesh checks its rigid parts.
enum class RigidCheck {
  kExact,  ///< collision::HybridCostModel: FCL mesh–mesh for rigid parts, the grid holds soft parts only.
  kVoxel,  ///< Every part in the voxel grid (DeformationValidityChecker), as for shape scenarios.
};

/// How to build a problem: its objective, and how rigid mesh parts are checked.
struct ProblemOptions : ompl_bridge::ObjectiveOptions {
  RigidCheck rigid_check = RigidCheck::kExact;  ///< Used only with both a robot and a world mesh.
  /// ompl_bridge::PlanningQuery::check_start_and_goal: off builds a problem whose start or goal
  /// is invalid, for checking states only.
  bool check_start_and_goal = true;
  /// More OMPL.app `[problem]` context (`sampler`, longest_valid_segment_fraction, … — e.g. a
  /// benchmark planner config's `problem.*` keys), applied after the scenario's own, so a key
  /// given in both takes this value.
  std::vector<std::pair<std::string, std::string>> ompl_context;
};

/// Everything one rigid-body planning query needs; the SimpleSetup owns the OMPL side.
struct DeformationProblem {
  std::shared_ptr<const deform::DeformationCostModel> model;  ///< Environment + body.
  ompl_bridge::RigidBodyStateMap map;                         ///< OMPL state ↔ body pose.
  std::shared_ptr<ompl::geometric::SimpleSetup> setup;        ///< Space, checker, validator, objective, start, goal.
  ompl_bridge::ObjectiveKind objective = ompl_bridge::ObjectiveKind::kWeighted;  ///< The objective installed.
  /// Set iff the hybrid cost model is the validity checker's (RigidCheck::kExact with meshes);
  /// `model` then holds the deformable parts only.
  std::shared_ptr<const collision::HybridCostModel> hybrid;
  /// Set iff the scenario has `[pliant.probe]`: the problem then plans the probe-insertion task
  /// (app::InstallProbeTask: puncture checks and a goal region instead of the goal pose).
  std::shared_ptr<const learning::ProbeTask> probe;
  /// Set iff app::InstallLearnedObjective replaced the objective (learned_problem.h).
  std::shared_ptr<const ompl_bridge::LearnedDeformationObjective> learned;

  /// The cost model the validity checker uses: `hybrid` if set, else `model` as a rigid body.
  ompl_bridge::StateCostModel checked() const;
  /// The objective's cost model: `model` as a rigid body.
  ompl_bridge::StateCostModel cost() const;
  /// Why the validity checker rejects q, completing "<state> …": "is in collision: <what
  /// touches what>" or "is infeasible: <its rigid–rigid and out-of-grid points>"; for a probe
  /// problem the PunctureValidityChecker's reason (a task constraint, "punctures object 3").
  std::string ExplainInvalid(const Eigen::VectorXd& q) const;
  /// Body poses of configurations (e.g. a PathReport's samples), for drawing and CSV.
  std::vector<Eigen::Isometry3d> Poses(const std::vector<Eigen::VectorXd>& configurations) const;
};

/// Builds the cost model from the scenario's assets (the grid's out-of-bounds policy applied)
/// and the OMPL problem around it. `[problem]` OMPL context keys (longest_valid_segment_fraction,
/// …) are applied to the SpaceInformation. A scenario with `[pliant.probe]` becomes the
/// probe-insertion problem (InstallProbeTask); every other scenario is unaffected.
/// @throws ArgumentError / io::ConfigError / io::FileError for unusable scenarios (start or
///         goal outside the volume or infeasible, unknown context keys, bad p, unreadable meshes).
DeformationProblem MakeDeformationProblem(const io::Scenario& scenario, const ProblemOptions& options);

/// ompl_bridge::EvaluatePath over the problem's checked and objective models.
ompl_bridge::PathReport EvaluatePath(const DeformationProblem& problem, const ompl::geometric::PathGeometric& path);

}  // namespace pliant::app
