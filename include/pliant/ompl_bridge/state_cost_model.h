// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A model::CostModel (the one cost-model seam, rigid bodies and arms alike) seen through the
/// states of an OMPL state space: what the validity checker, motion validator, objectives and
/// GradienT-RRT planner of ompl_bridge are written over.
#pragma once

#include <limits>
#include <memory>
#include <type_traits>
#include <utility>

#include <ompl/base/State.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/model/cost_model.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/ompl_bridge/state_map.h>

namespace pliant::ompl_bridge {

/// A cost model and the map from OMPL states to its configurations. A cheap value (two shared
/// pointers to immutable objects); thread safe.
class StateCostModel final {
 public:
  /// @throws std::invalid_argument for a null model or map, or a map whose number of
  ///         coordinates differs from the model's.
  StateCostModel(std::shared_ptr<const model::CostModel> model, std::shared_ptr<const StateMap> map);
  /// As above, copying `map` (any StateMap, e.g. JointStateMap).
  template <typename Map, typename = std::enable_if_t<std::is_base_of_v<StateMap, Map>>>
  StateCostModel(std::shared_ptr<const model::CostModel> model, const Map& map)
      : StateCostModel(std::move(model), std::make_shared<const Map>(map)) {}
  /// A rigid body: model::RigidBodyCostModel over `model` with the pose map of `map`.
  /// @throws std::invalid_argument for a null model.
  StateCostModel(std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map);

  /// The configuration of `state`.
  Eigen::VectorXd Configuration(const ompl::base::State* state) const { return map_->ToConfiguration(state); }
  /// Cost, feasibility and counts of `state` (model::CostModel::EvaluateState).
  deform::StateCost Evaluate(const ompl::base::State* state) const {
    return model_->EvaluateState(map_->ToConfiguration(state));
  }
  /// c(state), or +inf if infeasible.
  double CostOrInfinity(const ompl::base::State* state) const {
    const deform::StateCost c = Evaluate(state);
    return c.feasible ? c.cost : std::numeric_limits<double>::infinity();
  }

  /// The cost model.
  const model::CostModel& model() const { return *model_; }
  /// Shared pointer to the cost model.
  const std::shared_ptr<const model::CostModel>& model_ptr() const { return model_; }
  /// The state map.
  const StateMap& map() const { return *map_; }

 private:
  std::shared_ptr<const model::CostModel> model_;
  std::shared_ptr<const StateMap> map_;
};

}  // namespace pliant::ompl_bridge
