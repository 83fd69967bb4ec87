// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A robot scenario (io/robot_scenario.h) as a ready-to-solve OMPL joint-space problem: joint
/// space, DeformationValidityChecker, DeformationMotionValidator and a deformation objective
/// over the arm's cost model in an og::SimpleSetup (Phillips-Grafflin 2017 §3.2.2, Eq. 3.1 summed over the arm).
#pragma once

#include <memory>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <Eigen/Core>

#include <pliant/io/robot_scenario.h>
#include <pliant/model/articulated_cost_model.h>
#include <pliant/collision/articulated_collision_checker.h>
#include <pliant/collision/hybrid_cost_model.h>
#include <pliant/ompl_bridge/joint_space.h>
#include <pliant/ompl_bridge/scenario_problem.h>

namespace pliant::ompl_bridge {

/// Everything one robot planning query needs.
struct RobotProblem {
  std::shared_ptr<const model::KinematicTree> tree;          ///< The arm.
  std::shared_ptr<const model::ArticulatedCostModel> model;  ///< Environment + per-link bodies.
  /// Exact rigid checks (self-collision, rigid environment shapes), or nullptr when the
  /// scenario asks for none (self_collision off and no rigid shape under rigid_environment = exact).
  std::shared_ptr<const collision::ArticulatedCollisionChecker> rigid;
  /// `model` with the exact rigid checks of `rigid`, or nullptr without them.
  std::shared_ptr<const collision::HybridCostModel> hybrid;
  std::shared_ptr<const JointStateMap> map;                  ///< OMPL state ↔ q.
  std::shared_ptr<ompl::geometric::SimpleSetup> setup;       ///< Space, checker, validator, objective, start, goal.
  ObjectiveKind objective = ObjectiveKind::kWeighted;        ///< The objective installed.

  /// The cost model the validity checker uses: `hybrid` if set, else `model`.
  StateCostModel checked() const;
};

/// Loads the robot and its bodies, rasterizes the environment and builds the problem.
/// Under `rigid_environment = exact` the rigid shapes are meshed (io::BuildRigidEnvironmentMesh)
/// and left out of the grid; the rigid links' collision meshes (io::LoadLinkCollisionMeshes)
/// are checked against them and, with `self_collision`, against each other, by the
/// validity checker through a collision::HybridCostModel (options.rigid_check is for mesh
/// scenarios and not used here). options.objective is resolved against options.planner_name
/// (ResolveObjective) and the objective is built over `model` (MakeDeformationObjective, with
/// options.p; kWeighted charges per state, options.variant is not used).
/// @throws std::invalid_argument / io::ConfigError / io::FileError for unusable scenarios,
///         including a start or goal outside the joint limits, in exact rigid collision (the
///         message names the pair) or deformation-infeasible.
RobotProblem MakeRobotProblem(const io::RobotScenario& scenario, const ProblemOptions& options);

/// A joint-space path measured by pliant's kernel.
struct RobotPathReport {
  std::size_t states = 0;                       ///< States of the solution path.
  double length = 0.0;                          ///< Joint-space length.
  double deformation_cost = 0.0;                ///< Σ c over the samples after the first (per state).
  double max_state_cost = 0.0;                  ///< Largest sample cost.
  bool feasible = true;                         ///< Every sample valid (limits, rigid check, feasibility).
  std::vector<Eigen::VectorXd> configurations;  ///< The samples (motion-validator resolution).
};

/// Samples every segment of `path` with MotionSampler and re-validates and costs each sample.
RobotPathReport EvaluateRobotPath(const RobotProblem& problem, const ompl::geometric::PathGeometric& path);

}  // namespace pliant::ompl_bridge
