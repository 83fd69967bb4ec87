// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Demonstrations in, sensitivities out: the estimation half of Phillips-Grafflin 2017, ch. 4
/// (ISRR 2015; research notes §2.2–2.3). Each demonstration is resampled at a uniform step,
/// featurised (path length and swept voxels per object, trajectory_features.h), surrounded by
/// perturbed samples that a caller's predicate accepts (valid, not punctured;
/// demonstration_sampler.h), and the whole set is handed to PIIRL (piirl.h) with a bootstrap
/// for the uncertainty (piirl_bootstrap.h). OMPL-free: validity and puncture come in through
/// the predicate, so the OMPL layer's checkers decide them.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/learning/demonstration.h>
#include <pliant/learning/demonstration_sampler.h>
#include <pliant/learning/piirl.h>
#include <pliant/learning/piirl_bootstrap.h>
#include <pliant/learning/trajectory_features.h>

namespace pliant::learning {

/// Options of SensitivityLearner.
struct SensitivityLearnerParams {
  /// Arc-length step of the uniform resampling (PoseMetric of `features`), metres, > 0. PIIRL's
  /// time steps are these steps. Default 2.5 mm: one cell of the shipped probe scene.
  double time_step = 0.0025;
  /// Sweep resolution and the metric of the length feature. Default rotation weight 0.05 m/rad,
  /// half the shipped probe's length, so a radian costs about what the tip moves.
  TrajectoryFeatureParams features{0.0, PoseMetric{0.05}};
  /// Samples around each demonstration (PIIRL's partition-function estimate). Default: the
  /// end is free within the demonstration's goal region (free_end), see `tip_B`; 2 mm and
  /// 0.02 rad of noise mid-way (chosen on another assignment of sensitivities than the one the
  /// study reports: docs/decisions.md "Learning loop").
  DemonstrationSamplerParams sampler = [] {
    DemonstrationSamplerParams p;
    p.free_end = true;
    p.position_stddev = 0.002;
    p.rotation_stddev = 0.02;
    return p;
  }();
  /// The probe's tip in its body frame (ProbeTask: +length/2 on z; here the shipped 10 cm
  /// probe's). With sampler.free_end, a sample is kept only if its last pose holds the tip within
  /// the demonstration's tolerance of its target (and the caller's predicate accepts it).
  Eigen::Vector3d tip_B = Eigen::Vector3d(0.0, 0.0, 0.05);
  /// The solver. Default L1 weight 0.01 (chosen with the sampler's noise, above).
  PiirlParams piirl = [] {
    PiirlParams p;
    p.l1_weight = 0.01;
    return p;
  }();
  /// Bootstrap replicas of every estimate, ≥ 2.
  int bootstrap_replicas = 30;
  /// Seed of the sampling and of the bootstrap.
  std::uint64_t seed = 1;

  /// @throws std::invalid_argument naming the field and its value (sub-params included).
  void Validate() const;
};

/// One demonstration as the learner holds it.
struct LearnedDemonstration {
  Demonstration demonstration;                          ///< As given.
  std::vector<Eigen::Isometry3d> resampled;             ///< At `time_step` (ResampleUniform).
  TrajectoryFeatures features;                          ///< Of `resampled`.
  PiirlDemonstration piirl;                             ///< Its increments and those of its samples.
  SamplingStatus sampling = SamplingStatus::kComplete;  ///< kIncomplete: fewer samples than asked.
  int sample_attempts = 0;                              ///< Candidates drawn.
  int sample_rejections = 0;                            ///< Candidates the predicate refused.
};

/// The sensitivities PIIRL recovers from the demonstrations so far.
struct SensitivityEstimate {
  /// Environment objects, ascending (the feature columns 1..K).
  std::vector<std::uint32_t> object_ids;
  /// Per object, the weight relative to the length weight (PiirlResult::normalized_weights
  /// 1..K): S_k·p/(1 − p) when the length weight is the reference. Ratios between objects are the
  /// sensitivity ratios.
  Eigen::VectorXd sensitivities;
  /// B × K: the bootstrap replicas of `sensitivities` (each row on its replica's own scale).
  Eigen::MatrixXd replicas;
  /// The full solve (length weight included).
  PiirlResult fit;
  /// Replicas whose solve converged.
  int replicas_converged = 0;
  /// Demonstrations it is based on.
  int num_demonstrations = 0;
};

/// Largest relative error of any sensitivity ratio S_a/S_b (a ≠ b) of `estimate` against
/// `truth` (object id → S): max |(ŝ_a/ŝ_b)/(s_a/s_b) − 1| over ordered pairs; +inf if an
/// estimated ratio is undefined (ŝ_b = 0) or nothing is estimated yet (no objects: a step before
/// any demonstration had samples). @throws std::invalid_argument if `truth` lacks an
/// object of the estimate or holds a value that is not finite and > 0.
double MaxRatioError(const SensitivityEstimate& estimate, const std::map<std::uint32_t, double>& truth);

/// Accumulates demonstrations and estimates the sensitivities from them. Not thread safe (one
/// learning loop owns it); Estimate() is const.
class SensitivityLearner final {
 public:
  /// @param model the environment and the rigid probe (its body is what the features sweep).
  /// @throws std::invalid_argument for a null model, invalid params or an environment without
  ///         material objects.
  SensitivityLearner(std::shared_ptr<const deform::DeformationCostModel> model, SensitivityLearnerParams params);

  /// Resamples and featurises `demonstration`, draws its samples (each kept iff `accept` says so)
  /// and keeps it. Returns the stored record.
  /// @throws std::invalid_argument for an invalid demonstration (Validate) or one too short to
  ///         perturb (fewer than 3 poses after resampling: make time_step smaller), or an empty
  ///         `accept`. A demonstration none of whose samples was accepted is kept without
  ///         samples and is left out of Estimate (it carries no information); see `sampling`.
  const LearnedDemonstration& AddDemonstration(const Demonstration& demonstration, const SampleAcceptance& accept);

  /// PIIRL on every demonstration with at least one sample, and the bootstrap over them.
  /// @throws std::invalid_argument if there is no such demonstration.
  SensitivityEstimate Estimate() const;

  /// Demonstrations so far, in the order added.
  const std::vector<LearnedDemonstration>& demonstrations() const { return demonstrations_; }
  /// The environment's material objects, ascending.
  const std::vector<std::uint32_t>& object_ids() const { return object_ids_; }
  /// The params.
  const SensitivityLearnerParams& params() const { return params_; }
  /// The model.
  const deform::DeformationCostModel& model() const { return *model_; }

 private:
  std::shared_ptr<const deform::DeformationCostModel> model_;
  SensitivityLearnerParams params_;
  std::vector<std::uint32_t> object_ids_;
  std::vector<LearnedDemonstration> demonstrations_;
};

}  // namespace pliant::learning
