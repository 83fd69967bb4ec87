// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The OMPL side of learning sensitivities from demonstrations (Phillips-Grafflin 2017, ch. 4):
/// a demonstrator that plans each requested task through the probe seams under the scenario's
/// own sensitivities (hidden from the learner: the synthetic study of §4.5), and the sample
/// predicate that keeps PIIRL's perturbed samples valid and puncture-free (the
/// PunctureMotionValidator's re-check from scratch). learning::RunActiveLearning drives both.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <pliant/app/scenario_problem.h>
#include <pliant/io/scenario.h>
#include <pliant/learning/active_learning.h>
#include <pliant/learning/demonstration.h>
#include <pliant/learning/demonstration_sampler.h>

namespace pliant::app {

/// Options of PlannedDemonstrator.
struct PlannedDemonstratorParams {
  /// Registered planner that plans each demonstration (probeinsertion: goal presampling,
  /// re-check from scratch, cost-aware shortcuts).
  std::string planner = "probeinsertion";
  /// Its parameters (PlannerRegistry::Allocate). Default: RRT* inside probeinsertion, which
  /// optimises the objective for the whole `time` (a demonstration should be near-optimal).
  std::map<std::string, std::string> planner_params{{"planner", "rrtstar"}};
  /// Seconds per demonstration, finite and > 0.
  double time = 5.0;
  /// The objective's Pareto weight p of (1 − p)·length + p·deformation (swept once), in [0, 1].
  double p = 0.5;

  /// @throws std::invalid_argument naming the field and its value.
  void Validate() const;
};

/// Plans demonstrations of tasks on one probe scenario. Each request becomes the scenario with
/// its `[pliant.probe]` target moved to the task's target; the path found (exact solutions
/// only) is the demonstration, recorded with the planner's name and the scenario's true
/// sensitivities. Not reproducible run to run even for one OMPL seed: a time-limited planner's
/// result depends on how far it got (`pliant learn --demos` keeps what was planned). For a
/// deterministic expert use learning::InsertionDemonstrator. Not thread safe.
class PlannedDemonstrator final {
 public:
  /// @throws std::invalid_argument (ArgumentError) naming `scenario`'s file for a scenario
  ///         without `[pliant.probe]` or with a state space other than se3, or invalid params.
  PlannedDemonstrator(io::Scenario scenario, PlannedDemonstratorParams params);

  /// A demonstration of `request`, or nullopt if the planner found no exact solution in time.
  std::optional<learning::Demonstration> operator()(const learning::DemonstrationRequest& request) const;

  /// The scenario's sensitivity per material object id (the hidden truth of the study).
  const std::map<std::uint32_t, double>& true_sensitivities() const { return truth_; }

 private:
  io::Scenario scenario_;
  PlannedDemonstratorParams params_;
  std::map<std::uint32_t, double> truth_;
};

/// The predicate PIIRL's samples must pass: every pose is a state of `problem`'s space (bounds)
/// and the whole path re-checks from scratch under its PunctureMotionValidator (validity, task
/// constraints, no puncture). The problem must be a probe problem (problem.probe set); it is
/// shared, so keep it alive as long as the predicate. Thread safe as the validator is.
/// @throws std::invalid_argument for a null problem or one without the probe seams.
learning::SampleAcceptance MakeProbeSampleAcceptance(std::shared_ptr<const DeformationProblem> problem);

}  // namespace pliant::app
