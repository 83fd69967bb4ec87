// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The fast kinematic contact simulator (sim::ContactSimulator; Phillips-Grafflin 2017 App. B)
/// as OMPL's control seam, so that ompl::control planners (SST, KPIECE1, RRT) plan through
/// contact with it.
///
/// A control is a commanded target, as the thesis' actions are: a tangent offset v from the
/// state the command starts at, on the commanded axes only (the others are held: their offset is
/// 0, so the compliant controller keeps them where they are). Propagating control v from state
/// s for duration t simulates t seconds of the compliant controller driving toward
/// Integrate(q(s), v), sliding along or stopping at contacts. OMPL calls the propagator once
/// per propagation step, re-anchoring the target at each step's state, so one propagation step
/// is one command: give the SpaceInformation a step size of the command duration and a control
/// duration of 1 (MakeContactControlSpaceInformation does).
///
/// ContactValidityChecker is the matching validity seam: a state is valid iff it is in bounds
/// and the simulator finds it free (no point deeper than its collision tolerance), which is
/// exactly where simulated motions start and end; the deformation checker's cell test would
/// reject resting contacts, whose points lie within the tolerance of a surface.
#pragma once

#include <memory>
#include <vector>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <Eigen/Core>

#include <pliant/ompl_bridge/state_map.h>
#include <pliant/sim/contact_simulator.h>

namespace pliant::ompl_bridge {

/// A RealVectorControlSpace over `space` with one dimension per tangent axis k whose
/// max_offset[k] > 0, bounded to ±max_offset[k] (axes with 0 are not commanded).
/// @throws std::invalid_argument for a null space, a negative or non-finite bound, or no axis.
std::shared_ptr<ompl::control::RealVectorControlSpace> MakeTargetOffsetControlSpace(
    const ompl::base::StateSpacePtr& space, const Eigen::VectorXd& max_offset);

/// Simulated commands (see the file comment). Thread safe (the simulator is immutable and
/// noise-free here: OMPL's control planners expect a deterministic propagator).
class ContactStatePropagator final : public ompl::control::StatePropagator {
 public:
  /// @param max_offset the control space's bounds (MakeTargetOffsetControlSpace), one per
  ///        tangent axis of the simulator's robot.
  /// @throws std::invalid_argument for null arguments, a map or control space that does not
  ///         fit the robot, or max_offset of the wrong size.
  ContactStatePropagator(const ompl::control::SpaceInformationPtr& si,
                         std::shared_ptr<const sim::ContactSimulator> simulator, std::shared_ptr<const StateMap> map,
                         const Eigen::VectorXd& max_offset);

  /// Simulates the command of `control` from `state` for `duration` seconds into `result` (may
  /// alias `state`). A state the simulator does not find free (never one OMPL's planners pass,
  /// with ContactValidityChecker) stays where it is.
  void propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                 ompl::base::State* result) const override;
  /// A simulator has no inverse dynamics.
  bool canPropagateBackward() const override { return false; }

  /// The tangent offset of a control (zeros on the axes that are not commanded).
  Eigen::VectorXd Offset(const ompl::control::Control* control) const;
  /// The simulator.
  const sim::ContactSimulator& simulator() const { return *simulator_; }

 private:
  std::shared_ptr<const sim::ContactSimulator> simulator_;
  std::shared_ptr<const StateMap> map_;
  std::vector<int> axes_;  // tangent axis of each control dimension
};

/// Valid iff in bounds and sim::ContactSimulator::IsFree. Thread safe.
class ContactValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  /// @throws std::invalid_argument for null arguments or a map that does not fit the space.
  ContactValidityChecker(const ompl::base::SpaceInformationPtr& si,
                         std::shared_ptr<const sim::ContactSimulator> simulator, std::shared_ptr<const StateMap> map);
  using StateValidityChecker::isValid;
  bool isValid(const ompl::base::State* state) const override;

 private:
  std::shared_ptr<const sim::ContactSimulator> simulator_;
  std::shared_ptr<const StateMap> map_;
};

/// A control SpaceInformation over `space` with target-offset controls bounded by max_offset,
/// the ContactStatePropagator and ContactValidityChecker installed, propagation step = the
/// simulator's command duration and control duration 1 step (one command per motion). Not yet
/// set up (call setup(), or let a SimpleSetup do it).
/// @throws std::invalid_argument as the pieces do.
ompl::control::SpaceInformationPtr MakeContactControlSpaceInformation(
    const ompl::base::StateSpacePtr& space, std::shared_ptr<const sim::ContactSimulator> simulator,
    std::shared_ptr<const StateMap> map, const Eigen::VectorXd& max_offset);

}  // namespace pliant::ompl_bridge
