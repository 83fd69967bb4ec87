// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A solution path measured by pliant's own kernel, never by the planner's books: the path is
/// sampled at the motion validator's resolution and every sample re-validated and costed, for
/// rigid bodies and arms alike (one report, one JSON form in the CLI).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::ompl_bridge {

/// What EvaluatePath measures.
struct PathReport {
  std::size_t states = 0;                   ///< States of the (unmodified) solution path.
  double length = 0.0;                      ///< OMPL path length (the state space's metric).
  double deformation_cost = 0.0;            ///< deform::PathCostVariant::kSweptOnce over the samples.
  double deformation_cost_per_state = 0.0;  ///< kPerState over the same samples.
  double max_state_cost = 0.0;              ///< Largest cost of a feasible sample.
  /// Σ of the state costs at the path's own states, first included (no sub-samples): what the
  /// lattice A* minimises as deformation and the thesis' tables count.
  double path_state_cost = 0.0;
  /// ∫ c ds by DeformationIntegralObjective's trapezoid rule over the samples of each motion (the
  /// "integral cost" of T-RRT papers and the thesis' Table 3.1); +inf if a sample is infeasible.
  double integral_cost = 0.0;
  bool feasible = true;                     ///< Every path state within bounds, every sample valid.
  std::vector<Eigen::VectorXd> configurations;  ///< The samples, start to goal.
};

/// Samples every motion of `path` with MotionSampler over `cost` (the sub-states the motion
/// validator and the objectives see; each path state once), re-validates every sample with
/// `checked` (exact rigid checks included) and evaluates both path-cost variants over the
/// samples with `cost` (model::CostModel::EvaluatePathCost, the first sample charged).
/// @throws std::invalid_argument if the maps do not fit si's space.
PathReport EvaluatePath(const ompl::base::SpaceInformationPtr& si, const StateCostModel& checked,
                        const StateCostModel& cost, const ompl::geometric::PathGeometric& path);

}  // namespace pliant::ompl_bridge
