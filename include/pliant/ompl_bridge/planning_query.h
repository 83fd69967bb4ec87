// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// One planning query over the cost-model seam, in library objects (a state space, cost models,
/// start and goal configurations; no files), turned into a ready-to-solve og::SimpleSetup: the
/// validity checker, motion validator and deformation objective installed, start and goal
/// checked. Rigid bodies and arms alike; the app layer (pliant/app) builds queries from
/// scenario files.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <pliant/ompl_bridge/objective_kind.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::ompl_bridge {

/// What MakeSimpleSetup needs.
struct PlanningQuery {
  /// @param checked judges validity (validity checker and motion validator): the deformable
  ///        parts and any exact rigid checks; @param cost the objective's model (the deformable
  ///        parts; often the same as `checked`). Both must map the states of `space`.
  PlanningQuery(std::string name_, ompl::base::StateSpacePtr space_, StateCostModel checked_, StateCostModel cost_)
      : name(std::move(name_)), space(std::move(space_)), checked(std::move(checked_)), cost(std::move(cost_)) {}

  std::string name;                 ///< Names the query in error messages (e.g. the scenario file).
  ompl::base::StateSpacePtr space;  ///< The bounded state space (MakeRigidBodyStateSpace, MakeJointStateSpace).
  StateCostModel checked;           ///< The validity checker's and motion validator's model.
  StateCostModel cost;              ///< The objective's model.
  Eigen::VectorXd start;            ///< Start configuration.
  Eigen::VectorXd goal;             ///< Goal configuration.
  double threshold = 1e-6;          ///< Goal tolerance in the space's metric.
  /// SpaceInformation parameters (longest_valid_segment_fraction, …) as (key, value), applied in order.
  std::vector<std::pair<std::string, std::string>> space_params;
  /// OMPL.app's `sampler`: the valid-state sampler planners such as PRM draw from — uniform,
  /// gaussian, obstacle_based, max_clearance or bridge_test (OMPL's samplers); empty: OMPL's default.
  std::string valid_state_sampler;
  /// One OMPL.app `[problem]` context key: `sampler` sets valid_state_sampler, any other key is
  /// appended to space_params (checked by MakeSimpleSetup).
  void AddContext(const std::string& key, const std::string& value) {
    if (key == "sampler")
      valid_state_sampler = value;
    else
      space_params.emplace_back(key, value);
  }
  std::string start_name = "start";  ///< The start in error messages (e.g. "start.q").
  std::string goal_name = "goal";    ///< The goal in error messages.
  std::string bounds_name = "the state space bounds";  ///< The bounds in error messages.
  /// Reject a start or goal outside the bounds or invalid (off: a problem only for checking
  /// states, as `pliant validate` does; OMPL's planners would refuse it).
  bool check_start_and_goal = true;
  /// What a configuration the validity checker rejects is, completing "<start_name> …" in the
  /// error (e.g. "is in collision: l1 touches l3"); unset: "is infeasible".
  std::function<std::string(const Eigen::VectorXd& q)> explain_invalid;
};

/// The SimpleSetup of `query`: space parameters applied, DeformationValidityChecker and
/// DeformationMotionValidator over `checked`, start and goal (each within the bounds and valid),
/// and the objective ResolveObjective(options.objective, options.planner_name) over `cost`.
/// @throws ArgumentError naming `query.name` for an unknown or rejected space parameter, a start
///         or goal outside the bounds or invalid, a p outside [0, 1] or a mismatched map.
std::shared_ptr<ompl::geometric::SimpleSetup> MakeSimpleSetup(const PlanningQuery& query,
                                                              const ObjectiveOptions& options);

}  // namespace pliant::ompl_bridge
