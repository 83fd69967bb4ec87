// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Perturbed samples around a demonstration, the trajectories PIIRL compares it with
/// (Kalakrishnan, Pastor, Righetti, Schaal, "Learning Objective Functions for Manipulation",
/// ICRA 2013; Phillips-Grafflin 2017, §4.3; research notes §2.3).
///
/// Every sample has the demonstration's number of poses with the first pose fixed and, unless `free_end`, the last. An
/// interior pose t of N is moved by σ_p·e(t)·n_p(t) in position and turned by the rotation vector
/// σ_r·e(t)·n_r(t) in the body frame (X' = (p + δp, R·exp([δr]×))), where
///   e(t) = min(t, N−1−t) / ((N−1)/2)
/// is the thesis' "tent" envelope (0 at both ends, 1 mid-way) and n_p, n_r are six independent
/// unit-variance Gaussian processes along the time index: white noise filtered by a Gaussian
/// kernel of `smoothing_steps` steps (normalised so each value keeps unit variance; the noise is
/// drawn beyond both ends so every step sees the whole kernel). Smooth noise makes samples a
/// planner or a person could have produced, instead of the jagged per-way-point noise of the
/// thesis' 2-D prototype, so PIIRL's comparison is about deformation, not jitter.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/random.h>

namespace pliant::learning {

/// Options of SampleAroundDemonstration. Lengths in metres, angles in radians.
struct DemonstrationSamplerParams {
  /// Samples wanted, K ≥ 1.
  int num_samples = 20;
  /// Standard deviation of the position noise mid-way (e = 1), per axis, finite and ≥ 0.
  double position_stddev = 0.005;
  /// Standard deviation of the rotation-vector noise mid-way, per axis, finite and ≥ 0.
  double rotation_stddev = 0.1;
  /// σ of the Gaussian smoothing kernel in time steps, finite and ≥ 0 (0: white noise).
  double smoothing_steps = 4.0;
  /// Draws per sample before that sample is given up, ≥ 1.
  int max_attempts_per_sample = 20;
  /// Perturb the last pose too, with the envelope held at its maximum from mid-way on (a ramp,
  /// RampEnvelope) instead of falling back to 0 (the tent). For tasks whose goal is a region
  /// (the probe's tip within a tolerance): the predicate must then check the goal, and the
  /// samples explore where in the region to end — which is where a probe's deformation happens.
  bool free_end = false;

  /// @throws std::invalid_argument naming the field and its value.
  void Validate() const;
};

/// Says whether a candidate trajectory may be used: false for samples that violate the task's
/// constraints, are infeasible or puncture an object (the OMPL layer supplies the full check).
using SampleAcceptance = std::function<bool(const std::vector<Eigen::Isometry3d>&)>;

/// Whether all K samples were accepted.
enum class SamplingStatus {
  kComplete,    ///< K samples.
  kIncomplete,  ///< Fewer: some sample used up its attempts (a status, not an error).
};

/// "complete" or "incomplete".
const char* ToString(SamplingStatus status);

/// Result of SampleAroundDemonstration.
struct DemonstrationSamplerResult {
  SamplingStatus status = SamplingStatus::kComplete;    ///< kIncomplete if samples.size() < K.
  std::vector<std::vector<Eigen::Isometry3d>> samples;  ///< Accepted samples, in draw order.
  int attempts = 0;                                     ///< Candidates drawn.
  int rejections = 0;                                   ///< Candidates the predicate refused.
};

/// The tent envelope e(t) of the file comment for t = 0 … num_poses−1.
/// @throws std::invalid_argument for num_poses < 3.
std::vector<double> TentEnvelope(int num_poses);

/// The ramp envelope of `free_end`: e(t) = min(1, t / ((num_poses − 1)/2)), 0 at the start
/// only. @throws std::invalid_argument for num_poses < 3.
std::vector<double> RampEnvelope(int num_poses);

/// Unit-variance Gaussian-smoothed noise: num_poses values of one process (see the file
/// comment), drawn from `rng` (num_poses + 2·⌈3σ⌉ normal draws).
/// @throws std::invalid_argument for num_poses < 1 or a smoothing σ not finite and ≥ 0.
std::vector<double> SmoothNoise(int num_poses, double smoothing_steps, core::Rng& rng);

/// K perturbed copies of `poses` (a uniformly resampled demonstration, ResampleUniform): for each
/// sample up to max_attempts_per_sample candidates, each kept iff `accept` says so. Deterministic
/// given `rng`'s state.
/// @throws std::invalid_argument for fewer than 3 poses (nothing to perturb), a non-finite pose,
///         an empty `accept`, or invalid params.
DemonstrationSamplerResult SampleAroundDemonstration(const std::vector<Eigen::Isometry3d>& poses,
                                                     const DemonstrationSamplerParams& params,
                                                     const SampleAcceptance& accept, core::Rng& rng);

}  // namespace pliant::learning
