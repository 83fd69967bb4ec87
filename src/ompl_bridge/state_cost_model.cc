// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of state_cost_model.h.
#include <pliant/ompl_bridge/state_cost_model.h>

#include <pliant/core/error.h>
#include <pliant/model/rigid_body_cost_model.h>

namespace pliant::ompl_bridge {

StateCostModel::StateCostModel(std::shared_ptr<const model::CostModel> model, std::shared_ptr<const StateMap> map)
    : model_(std::move(model)), map_(std::move(map)) {
  PLIANT_THROW_UNLESS(model_ != nullptr, "StateCostModel: model is null");
  PLIANT_THROW_UNLESS(map_ != nullptr, "StateCostModel: state map is null");
  PLIANT_THROW_UNLESS(map_->num_positions() == model_->num_positions(),
                      "StateCostModel: the state map has " << map_->num_positions()
                                                           << " coordinates, the cost model has "
                                                           << model_->num_positions());
}

namespace {
std::shared_ptr<const model::CostModel> RigidBody(std::shared_ptr<const deform::DeformationCostModel> model,
                                                   const RigidBodyStateMap& map) {
  PLIANT_THROW_UNLESS(model != nullptr, "StateCostModel: model is null");
  return std::make_shared<const model::RigidBodyCostModel>(std::move(model), map.pose_map());
}
}  // namespace

StateCostModel::StateCostModel(std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map)
    : StateCostModel(RigidBody(std::move(model), map), map) {}

}  // namespace pliant::ompl_bridge
