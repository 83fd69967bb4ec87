// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of contact_state_propagator.h.
#include <pliant/ompl_bridge/contact_state_propagator.h>

#include <cmath>
#include <utility>

#include <ompl/base/spaces/RealVectorBounds.h>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {

namespace oc = ompl::control;

namespace {

std::vector<int> CommandedAxes(const Eigen::VectorXd& max_offset) {
  std::vector<int> axes;
  for (int k = 0; k < max_offset.size(); ++k) {
    PLIANT_THROW_UNLESS(std::isfinite(max_offset[k]) && max_offset[k] >= 0.0,
                        "target offset bound " << k << " must be finite and >= 0, got " << max_offset[k]);
    if (max_offset[k] > 0.0) axes.push_back(k);
  }
  PLIANT_THROW_UNLESS(!axes.empty(), "target offset bounds: no axis is commanded (every bound is 0)");
  return axes;
}

}  // namespace

std::shared_ptr<oc::RealVectorControlSpace> MakeTargetOffsetControlSpace(const ompl::base::StateSpacePtr& space,
                                                                         const Eigen::VectorXd& max_offset) {
  PLIANT_THROW_UNLESS(space != nullptr, "MakeTargetOffsetControlSpace: space is null");
  const std::vector<int> axes = CommandedAxes(max_offset);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, static_cast<unsigned int>(axes.size()));
  ompl::base::RealVectorBounds bounds(static_cast<unsigned int>(axes.size()));
  for (std::size_t d = 0; d < axes.size(); ++d) {
    bounds.setLow(static_cast<unsigned int>(d), -max_offset[axes[d]]);
    bounds.setHigh(static_cast<unsigned int>(d), max_offset[axes[d]]);
  }
  controls->setBounds(bounds);
  return controls;
}

ContactStatePropagator::ContactStatePropagator(const oc::SpaceInformationPtr& si,
                                               std::shared_ptr<const sim::ContactSimulator> simulator,
                                               std::shared_ptr<const StateMap> map, const Eigen::VectorXd& max_offset)
    : oc::StatePropagator(si), simulator_(std::move(simulator)), map_(std::move(map)) {
  PLIANT_THROW_UNLESS(si != nullptr, "ContactStatePropagator: si is null");
  PLIANT_THROW_UNLESS(simulator_ != nullptr && map_ != nullptr, "ContactStatePropagator: simulator or map is null");
  const model::CostModel& robot = simulator_->robot();
  PLIANT_THROW_UNLESS(map_->num_positions() == robot.num_positions(),
                      "ContactStatePropagator: the map has " << map_->num_positions() << " coordinates, the robot "
                                                             << robot.num_positions());
  map_->CheckCompatible(*si->getStateSpace());
  PLIANT_THROW_UNLESS(max_offset.size() == robot.num_velocities(),
                      "ContactStatePropagator: " << max_offset.size() << " offset bounds, the robot has "
                                                 << robot.num_velocities() << " tangent axes");
  axes_ = CommandedAxes(max_offset);
  PLIANT_THROW_UNLESS(si->getControlSpace()->getDimension() == axes_.size(),
                      "ContactStatePropagator: the control space has " << si->getControlSpace()->getDimension()
                                                                       << " dimensions, " << axes_.size()
                                                                       << " axes are commanded");
}

Eigen::VectorXd ContactStatePropagator::Offset(const oc::Control* control) const {
  const auto* c = control->as<oc::RealVectorControlSpace::ControlType>();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(simulator_->robot().num_velocities());
  for (std::size_t d = 0; d < axes_.size(); ++d) v[axes_[d]] = c->values[d];
  return v;
}

void ContactStatePropagator::propagate(const ompl::base::State* state, const oc::Control* control, double duration,
                                       ompl::base::State* result) const {
  const Eigen::VectorXd q = map_->ToConfiguration(state);
  if (!(duration > 0.0) || !simulator_->IsFree(q)) {
    si_->copyState(result, state);
    return;
  }
  const Eigen::VectorXd target = simulator_->robot().Integrate(q, Offset(control));
  map_->FromConfiguration(simulator_->Simulate(q, target, {}, nullptr, duration).q, result);
}

ContactValidityChecker::ContactValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                               std::shared_ptr<const sim::ContactSimulator> simulator,
                                               std::shared_ptr<const StateMap> map)
    : ompl::base::StateValidityChecker(si), simulator_(std::move(simulator)), map_(std::move(map)) {
  PLIANT_THROW_UNLESS(si != nullptr, "ContactValidityChecker: si is null");
  PLIANT_THROW_UNLESS(simulator_ != nullptr && map_ != nullptr, "ContactValidityChecker: simulator or map is null");
  PLIANT_THROW_UNLESS(map_->num_positions() == simulator_->robot().num_positions(),
                      "ContactValidityChecker: the map has " << map_->num_positions() << " coordinates, the robot "
                                                             << simulator_->robot().num_positions());
  map_->CheckCompatible(*si->getStateSpace());
}

bool ContactValidityChecker::isValid(const ompl::base::State* state) const {
  return si_->satisfiesBounds(state) && simulator_->IsFree(map_->ToConfiguration(state));
}

oc::SpaceInformationPtr MakeContactControlSpaceInformation(const ompl::base::StateSpacePtr& space,
                                                           std::shared_ptr<const sim::ContactSimulator> simulator,
                                                           std::shared_ptr<const StateMap> map,
                                                           const Eigen::VectorXd& max_offset) {
  PLIANT_THROW_UNLESS(simulator != nullptr, "MakeContactControlSpaceInformation: simulator is null");
  auto si = std::make_shared<oc::SpaceInformation>(space, MakeTargetOffsetControlSpace(space, max_offset));
  si->setStatePropagator(std::make_shared<ContactStatePropagator>(si, simulator, map, max_offset));
  si->setStateValidityChecker(std::make_shared<ContactValidityChecker>(si, simulator, map));
  si->setPropagationStepSize(simulator->params().duration);
  si->setMinMaxControlDuration(1, 1);
  return si;
}

}  // namespace pliant::ompl_bridge
