// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The map between the states of an OMPL state space and the configurations q of a
/// model::CostModel (cost_model.h): one interface for rigid-body spaces (RigidBodyStateMap) and
/// joint spaces (JointStateMap), so that every OMPL seam is written once.
#pragma once

#include <Eigen/Core>
#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>

namespace pliant::ompl_bridge {

/// OMPL state ↔ configuration q. Implementations are immutable and thread safe.
class StateMap {
 public:
  virtual ~StateMap() = default;

  /// Number of configuration coordinates.
  virtual int num_positions() const = 0;
  /// Writes the state's configuration into *q (resized to num_positions()).
  virtual void ToConfiguration(const ompl::base::State* state, Eigen::VectorXd* q) const = 0;
  /// The state's configuration.
  Eigen::VectorXd ToConfiguration(const ompl::base::State* state) const {
    Eigen::VectorXd q;
    ToConfiguration(state, &q);
    return q;
  }
  /// Writes q into `state`. @throws std::invalid_argument if q has the wrong size.
  virtual void FromConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q, ompl::base::State* state) const = 0;
  /// @throws std::invalid_argument unless `space` is the state space this map reads (naming both).
  virtual void CheckCompatible(const ompl::base::StateSpace& space) const = 0;

 protected:
  StateMap() = default;
  StateMap(const StateMap&) = default;
  StateMap& operator=(const StateMap&) = default;
};

}  // namespace pliant::ompl_bridge
