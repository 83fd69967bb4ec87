// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The OMPL configuration space of a model::KinematicTree (R^n with the joint limits) and the
/// map from its states to the tree's configuration q.
#pragma once

#include <vector>

#include <ompl/base/State.h>
#include <ompl/base/StateSpace.h>
#include <Eigen/Core>

#include <pliant/model/kinematic_tree.h>
#include <pliant/ompl_bridge/state_map.h>

namespace pliant::ompl_bridge {

/// The joint space of `tree`:
/// - without continuous joints, one RealVectorStateSpace of dimension n whose bounds are the
///   joint limits and whose dimension names are the joint names;
/// - with continuous joints, a CompoundStateSpace: component 0 is that RealVectorStateSpace
///   over the bounded coordinates (if any), then one SO2StateSpace per continuous joint, in
///   q order, so distance and interpolation wrap at ±π (wide bounds would make the planner
///   unable to cross ±π). All component weights are 1; OMPL sums component distances.
/// Coordinates whose lower and upper limits are equal get a 1e-9 wide box (OMPL needs
/// low < high). @throws std::invalid_argument if the tree has no coordinates.
ompl::base::StateSpacePtr MakeJointStateSpace(const model::KinematicTree& tree);

/// The joint space of `tree` with the same layout, bounds and interpolation, its coordinates
/// weighed by `weights`: the R^m component is a WeightedRealVectorStateSpace (Euclidean in
/// coordinates scaled by the bounded coordinates' weights), each SO(2) component has its
/// coordinate's weight as compound weight (OMPL adds component distances and extents). With
/// `weights` = ReachJointWeights(model) a unit of distance moves no body point more than
/// sqrt(n) units of length (the reach-weighted metric, `[pliant.robot] joint_weight = auto`).
/// @throws std::invalid_argument if the tree has no coordinates, `weights` does not have one
///         entry per coordinate, or a weight is not finite and > 0.
ompl::base::StateSpacePtr MakeJointStateSpace(const model::KinematicTree& tree, const std::vector<double>& weights);

/// Per-coordinate weights from lever arms r_k (model::ArticulatedCostModel::lever_arms(): the
/// bound on how far a body point moves per unit of q_k): r_k itself where positive; a
/// coordinate that moves no body point (r_k = 0) gets the smallest positive r (1 if none), so
/// the distance still tells its values apart and the goal tolerance still constrains it.
/// @throws std::invalid_argument if `lever_arms` is empty or has a negative or non-finite entry.
std::vector<double> ReachJointWeights(const std::vector<double>& lever_arms);

/// Converts states of MakeJointStateSpace(tree) to q and back. Immutable; thread-safe.
class JointStateMap final : public StateMap {
 public:
  /// @throws std::invalid_argument if the tree has no coordinates.
  explicit JointStateMap(const model::KinematicTree& tree);

  using StateMap::ToConfiguration;
  /// Writes the state's configuration into *q (resized to n). SO(2) values are in [−π, π).
  void ToConfiguration(const ompl::base::State* state, Eigen::VectorXd* q) const override;
  /// Writes q into `state`; continuous coordinates are wrapped into [−π, π).
  /// @throws std::invalid_argument if q has the wrong size.
  void FromConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q, ompl::base::State* state) const override;

  /// @throws std::invalid_argument unless `space` has the layout MakeJointStateSpace builds
  ///         for this map's tree (naming both).
  void CheckCompatible(const ompl::base::StateSpace& space) const override;

  /// Dimension n of q.
  int num_positions() const override { return static_cast<int>(slots_.size()); }
  /// True if coordinate k is a continuous joint (an SO(2) component).
  bool is_continuous(int k) const { return slots_[static_cast<std::size_t>(k)].so2 >= 0; }

 private:
  struct Slot {
    int real = -1;  // index in the R^m component, or −1
    int so2 = -1;   // compound component index of the SO(2) space, or −1
  };
  std::vector<Slot> slots_;
  int num_real_ = 0;
  bool compound_ = false;
};

}  // namespace pliant::ompl_bridge
