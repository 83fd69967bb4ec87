// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL state validity for the probe-insertion task (Phillips-Grafflin 2017, ch. 4;
/// research/algorithms.md §2.1, §2.5): a probe state may push into soft objects but must not cut
/// through one, satisfy the task's constraints, and be feasible for the cost model.
#pragma once

#include <optional>
#include <string>

#include <ompl/base/StateValidityChecker.h>

#include <pliant/ompl_bridge/probe_model.h>

namespace pliant::ompl_bridge {

/// A state is valid iff it is within si's bounds, the cost model finds it feasible (as
/// DeformationValidityChecker), it satisfies the ProbeTask constraints (position bounds, mount
/// sphere, collision planes) and carving this state alone from the intact surfaces does not
/// puncture an object. The path-dependent part of puncture (what the states before it carved) is
/// the motion validator's (PunctureMotionValidator).
///
/// Thread safe: the model is immutable and each query carves its own copy of the surfaces.
class PunctureValidityChecker final : public ompl::base::StateValidityChecker {
 public:
  /// @throws std::invalid_argument for a null si or a state space the model's map does not fit.
  PunctureValidityChecker(const ompl::base::SpaceInformationPtr& si, ProbeModel model);

  using StateValidityChecker::clearance;
  using StateValidityChecker::isValid;

  /// True iff InvalidReason(state) is nullopt (the cheap tests first).
  bool isValid(const ompl::base::State* state) const override;
  /// Smallest signed distance from the probe's points to environment material (metres; see
  /// DeformationValidityChecker::clearance).
  double clearance(const ompl::base::State* state) const override;

  /// Which test `state` fails first (ProbeViolation::kNone if valid).
  ProbeViolation Violation(const ompl::base::State* state) const { return model_.Check(*si_, state); }
  /// Why `state` is invalid, completing "<state> …" (e.g. "violates the probe task: tip …",
  /// "punctures object 3"); nullopt if valid. For `pliant validate` style diagnostics.
  std::optional<std::string> InvalidReason(const ompl::base::State* state) const { return model_.Explain(*si_, state); }

  /// The probe model.
  const ProbeModel& model() const { return model_; }

 private:
  ProbeModel model_;
};

}  // namespace pliant::ompl_bridge
