// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A synthetic expert for the probe-insertion task of Phillips-Grafflin 2017, ch. 4: it knows
/// the true sensitivities and inserts the probe the way a needle is inserted — moved through free
/// space to an entry pose, then pushed straight along its own axis to the target — choosing, of a
/// fixed family of straight insertions (axis directions in a cone, tip offsets within the goal
/// tolerance), the one of least true cost (1 − p)·length + p·Σ_k S_k·n_k that a caller's
/// predicate accepts (valid, not punctured). The thesis' demonstrations came from a planner with
/// the hidden sensitivities; a sampling-based planner through the path-dependent puncture checks
/// is slow and far from optimal in the probe scene's 1 cm gaps (docs/decisions.md, "Learning
/// loop"), while this search is exhaustive over its family and deterministic.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/learning/active_learning.h>
#include <pliant/learning/demonstration.h>
#include <pliant/learning/demonstration_sampler.h>
#include <pliant/learning/probe_task.h>
#include <pliant/learning/trajectory_features.h>

namespace pliant::learning {

/// Options of InsertionDemonstrator.
struct InsertionDemonstratorParams {
  /// World direction the tip moves in during the insertion (need not be unit; not zero).
  Eigen::Vector3d approach = -Eigen::Vector3d::UnitZ();
  /// Largest angle between the probe's axis and `approach`, radians, in [0, π/2).
  double max_tilt = 0.3;
  /// Axis directions tried, spread evenly over the cone (a Fibonacci spiral), ≥ 1.
  int num_directions = 48;
  /// Tip offsets tried per direction: the target itself and, when > 1, num_offsets − 1 points on
  /// a circle of half the goal tolerance perpendicular to the axis. ≥ 1.
  int num_offsets = 7;
  /// The entry pose holds the tip this far outside the material's bounding box, m, > 0.
  double entry_clearance = 0.005;
  /// Spacing of the poses along the insertion, m, > 0.
  double step = 0.0025;
  /// Pareto weight p of the true cost, in [0, 1].
  double p = 0.5;
  /// How length and swept voxels are measured (the learner should use the same).
  TrajectoryFeatureParams features{0.0, PoseMetric{0.05}};

  /// @throws std::invalid_argument naming the field and its value.
  void Validate() const;
};

/// One straight insertion and what it costs under the truth.
struct InsertionCandidate {
  std::vector<Eigen::Isometry3d> poses;            ///< Start, entry, then the insertion to the goal pose.
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  ///< Probe axis (body +z, tip direction) in the world.
  double length = 0.0;                             ///< PoseMetric length of `poses`.
  double cost = 0.0;                               ///< (1 − p)·length + p·Σ_k S_k·n_k.
};

/// The synthetic expert of the file comment. Immutable after construction; operator() is const
/// but calls the predicate, so it is as thread safe as the predicate.
class InsertionDemonstrator final {
 public:
  /// @param model environment with the TRUE sensitivities, and the probe.
  /// @param task the task's params (probe length, tolerance; the target is replaced per request).
  /// @param X_start the probe's start pose (every demonstration starts there).
  /// @param accept validity of a whole demonstration (e.g. app::MakeProbeSampleAcceptance).
  /// @throws std::invalid_argument for a null model, invalid params or task, a non-finite start,
  ///         an empty predicate, or an environment without material.
  InsertionDemonstrator(std::shared_ptr<const deform::DeformationCostModel> model, ProbeTaskParams task,
                        const Eigen::Isometry3d& X_start, InsertionDemonstratorParams params, SampleAcceptance accept);

  /// Every candidate for `target` in the family, cheapest first (validity not checked).
  std::vector<InsertionCandidate> Candidates(const Eigen::Vector3d& target) const;
  /// The cheapest candidate the predicate accepts, or nullopt if none is.
  std::optional<InsertionCandidate> Best(const Eigen::Vector3d& target) const;
  /// The Demonstration of Best(request.task.target) (source kPlanner, planner "insertion", the
  /// true sensitivities), or nullopt.
  std::optional<Demonstration> operator()(const DemonstrationRequest& request) const;

  /// The truth: object id → S of the model's environment.
  const std::map<std::uint32_t, double>& true_sensitivities() const { return truth_; }

 private:
  std::shared_ptr<const deform::DeformationCostModel> model_;
  ProbeTask task_;
  Eigen::Isometry3d X_start_;
  InsertionDemonstratorParams params_;
  SampleAcceptance accept_;
  std::map<std::uint32_t, double> truth_;
  Eigen::AlignedBox3d material_box_;  // world box around every material cell
  Eigen::VectorXd weights_;           // (1 − p, p·S_k): the true cost over the feature columns
};

}  // namespace pliant::learning
