// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A robot scenario file (io/robot_scenario.h) in, a ready-to-solve OMPL joint-space problem
/// out: the URDF and every link mesh read once (io::LoadRobotAssets), the arm's cost model
/// (Phillips-Grafflin 2017 §3.2.2, Eq. 3.1 summed over the links) and the exact rigid checks,
/// wired by ompl_bridge::MakeSimpleSetup.
#pragma once

#include <memory>
#include <string>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <pliant/app/scenario_problem.h>
#include <pliant/collision/articulated_collision_checker.h>
#include <pliant/collision/hybrid_cost_model.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/model/articulated_cost_model.h>
#include <pliant/ompl_bridge/joint_space.h>
#include <pliant/ompl_bridge/objective_kind.h>
#include <pliant/ompl_bridge/path_report.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::app {

/// Everything one robot planning query needs.
struct RobotProblem {
  std::shared_ptr<const model::KinematicTree> tree;          ///< The arm.
  std::shared_ptr<const model::ArticulatedCostModel> model;  ///< Environment + per-link bodies.
  /// Exact rigid checks (self-collision, rigid environment shapes), or nullptr when the
  /// scenario asks for none (self_collision off and no rigid shape under rigid_environment = exact).
  std::shared_ptr<const collision::ArticulatedCollisionChecker> rigid;
  /// `model` with the exact rigid checks of `rigid`, or nullptr without them.
  std::shared_ptr<const collision::HybridCostModel> hybrid;
  std::shared_ptr<const ompl_bridge::JointStateMap> map;     ///< OMPL state ↔ q.
  std::shared_ptr<ompl::geometric::SimpleSetup> setup;       ///< Space, checker, validator, objective, start, goal.
  ompl_bridge::ObjectiveKind objective = ompl_bridge::ObjectiveKind::kWeighted;  ///< The objective installed.

  /// The cost model the validity checker uses: `hybrid` if set, else `model`.
  ompl_bridge::StateCostModel checked() const;
  /// The objective's cost model: `model`.
  ompl_bridge::StateCostModel cost() const;
  /// Why the validity checker rejects q, completing "<state> …": "is in collision: l1 touches l3
  /// (…)" or "is deformation-infeasible (…)".
  std::string ExplainInvalid(const Eigen::VectorXd& q) const;
};

/// Loads the robot's assets and builds the problem. The joint space is
/// ompl_bridge::MakeJointStateSpace, weighed by ompl_bridge::ReachJointWeights of the model's
/// lever arms under `joint_weight = auto`. Under `rigid_environment = exact` the rigid
/// shapes are meshed and left out of the grid; the rigid links' collision meshes are checked
/// against them and, with `self_collision`, against each other, by the validity checker through
/// a collision::HybridCostModel (options.rigid_check is for mesh scenarios and not used here).
/// The objective is built over `model` with options.p; kWeighted charges per state
/// (options.variant is not used: swept-once walks every link point's cell with no broad
/// phase, which for thousands of link points costs more than the motion check).
/// @throws ArgumentError / io::ConfigError / io::FileError for unusable scenarios, including a
///         start or goal outside the joint limits, in exact rigid collision (the message names
///         the pair) or deformation-infeasible.
RobotProblem MakeRobotProblem(const io::RobotScenario& scenario, const ProblemOptions& options);

/// ompl_bridge::EvaluatePath over the problem's checked and objective models.
ompl_bridge::PathReport EvaluatePath(const RobotProblem& problem, const ompl::geometric::PathGeometric& path);

}  // namespace pliant::app
