// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A scenario turned into a ready-to-solve OMPL problem: state space, checker, motion
/// validator and deformation objective wired into an og::SimpleSetup, plus the path report
/// that recomputes length and deformation with pliant's own kernel (never the planner's books).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <pliant/collision/hybrid_cost_model.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/deform/path_cost.h>
#include <pliant/io/scenario.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::ompl_bridge {

/// Which optimization objective the problem installs.
enum class ObjectiveKind {
  kAuto,      ///< kWork for the T-RRT family (trrt, bitrrt, lbtrrt, gradienttrrt), kWeighted otherwise.
  kWeighted,  ///< WeightedDeformationObjective: (1−p)·length + p·deformation.
  kWork,      ///< DeformationWorkObjective (T-RRT compatible).
  kIntegral,  ///< DeformationIntegralObjective (∫ c ds).
};

/// "auto", "weighted", "work", "integral". @throws std::invalid_argument otherwise.
ObjectiveKind ParseObjectiveKind(const std::string& name);
/// Inverse of ParseObjectiveKind.
std::string ToString(ObjectiveKind kind);
/// kAuto resolved for a planner name.
ObjectiveKind ResolveObjective(ObjectiveKind kind, const std::string& planner_name);

/// How a scenario with a robot and a world mesh checks its rigid parts.
enum class RigidCheck {
  kExact,  ///< collision::HybridCostModel: FCL mesh–mesh for rigid parts, the grid holds soft parts only.
  kVoxel,  ///< Every part in the voxel grid (DeformationValidityChecker), as for shape scenarios.
};

/// How to build the problem.
struct ProblemOptions {
  ObjectiveKind objective = ObjectiveKind::kAuto;  ///< Resolved against `planner_name`.
  std::string planner_name;                        ///< Only used to resolve kAuto.
  double p = 0.5;                                  ///< Pareto weight of kWeighted, in [0, 1].
  deform::PathCostVariant variant = deform::PathCostVariant::kSweptOnce;  ///< Deformation term of kWeighted.
  RigidCheck rigid_check = RigidCheck::kExact;  ///< Used only with both a robot and a world mesh.
};

/// Everything one planning query needs; the SimpleSetup owns the OMPL side.
struct DeformationProblem {
  std::shared_ptr<const deform::DeformationCostModel> model;  ///< Environment + body.
  RigidBodyStateMap map;                                      ///< OMPL state ↔ body pose.
  std::shared_ptr<ompl::geometric::SimpleSetup> setup;        ///< Space, checker, validator, objective, start, goal.
  ObjectiveKind objective = ObjectiveKind::kWeighted;         ///< The objective installed.
  /// Set iff the hybrid cost model is the validity checker's (RigidCheck::kExact with meshes);
  /// `model` then holds the deformable parts only.
  std::shared_ptr<const collision::HybridCostModel> hybrid;
  /// The cost model the validity checker uses: `hybrid` if set, else `model` as a rigid body.
  StateCostModel checked() const;
};

/// Builds the cost model from the scenario (io::BuildEnvironment/BuildBody, the grid's
/// out-of-bounds policy) and the OMPL problem around it. With a robot and a world mesh and
/// RigidCheck::kExact, the validity checker uses a collision::HybridCostModel (rigid parts by FCL). `[problem]` OMPL context keys
/// (longest_valid_segment_fraction, …) are applied to the SpaceInformation.
/// @throws std::invalid_argument / io::ConfigError for unusable scenarios (start or goal
///         infeasible, unknown context keys, bad p).
DeformationProblem MakeDeformationProblem(const io::Scenario& scenario, const ProblemOptions& options);

/// Deformation objective of `kind` (not kAuto) over `cost` (rigid bodies and arms alike).
ompl::base::OptimizationObjectivePtr MakeDeformationObjective(ObjectiveKind kind,
                                                              const ompl::base::SpaceInformationPtr& si,
                                                              const StateCostModel& cost, double p,
                                                              deform::PathCostVariant variant);

/// A solution path measured by pliant's kernel.
struct PathReport {
  std::size_t states = 0;                 ///< States of the (unmodified) solution path.
  double length = 0.0;                    ///< OMPL path length (state-space metric).
  double deformation_cost = 0.0;          ///< kSweptOnce over the path sampled at grid resolution.
  double deformation_cost_per_state = 0.0;  ///< kPerState over the same samples.
  bool feasible = true;                   ///< Every sample feasible (the path re-validated, hybrid too).
  std::vector<Eigen::Isometry3d> poses;   ///< The samples (start to goal), for drawing and CSV.
};

/// Samples `path` at the grid resolution and evaluates both path-cost variants on it.
PathReport EvaluatePath(const DeformationProblem& problem, const ompl::geometric::PathGeometric& path);

}  // namespace pliant::ompl_bridge
