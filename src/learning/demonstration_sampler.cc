// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of demonstration_sampler.h.
#include <pliant/learning/demonstration_sampler.h>

#include <algorithm>
#include <cmath>

#include <pliant/core/error.h>

namespace pliant::learning {
namespace {

// Kernel half-width: ±3σ holds all but 0.3 % of the Gaussian's mass.
int KernelRadius(double smoothing_steps) { return static_cast<int>(std::ceil(3.0 * smoothing_steps)); }

// Gaussian weights g_k ∝ exp(−k²/2σ²), k ∈ [−radius, radius], scaled so Σ g_k² = 1: filtered
// unit white noise then has unit variance.
std::vector<double> UnitPowerKernel(double smoothing_steps) {
  const int radius = KernelRadius(smoothing_steps);
  std::vector<double> g(static_cast<std::size_t>(2 * radius + 1), 1.0);
  if (radius > 0)
    for (int k = -radius; k <= radius; ++k)
      g[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * k * k / (smoothing_steps * smoothing_steps));
  double power = 0.0;
  for (double w : g) power += w * w;
  for (double& w : g) w /= std::sqrt(power);
  return g;
}

// exp([v]×) as a rotation matrix (AngleAxis handles v = 0).
Eigen::Matrix3d RotationOfVector(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

}  // namespace

const char* ToString(SamplingStatus status) { return status == SamplingStatus::kComplete ? "complete" : "incomplete"; }

void DemonstrationSamplerParams::Validate() const {
  PLIANT_THROW_UNLESS(num_samples >= 1, "DemonstrationSamplerParams: num_samples must be >= 1, got " << num_samples);
  PLIANT_THROW_UNLESS(std::isfinite(position_stddev) && position_stddev >= 0.0,
                      "DemonstrationSamplerParams: position_stddev must be finite and >= 0, got " << position_stddev);
  PLIANT_THROW_UNLESS(std::isfinite(rotation_stddev) && rotation_stddev >= 0.0,
                      "DemonstrationSamplerParams: rotation_stddev must be finite and >= 0, got " << rotation_stddev);
  PLIANT_THROW_UNLESS(
      std::isfinite(smoothing_steps) && smoothing_steps >= 0.0 && smoothing_steps <= 1e6,
      "DemonstrationSamplerParams: smoothing_steps must be finite, >= 0 and <= 1e6, got " << smoothing_steps);
  PLIANT_THROW_UNLESS(
      max_attempts_per_sample >= 1,
      "DemonstrationSamplerParams: max_attempts_per_sample must be >= 1, got " << max_attempts_per_sample);
}

std::vector<double> TentEnvelope(int num_poses) {
  PLIANT_THROW_UNLESS(num_poses >= 3, "TentEnvelope: needs at least 3 poses, got " << num_poses);
  const double half = 0.5 * (num_poses - 1);
  std::vector<double> e(static_cast<std::size_t>(num_poses));
  for (int t = 0; t < num_poses; ++t) e[static_cast<std::size_t>(t)] = std::min(t, num_poses - 1 - t) / half;
  return e;
}

std::vector<double> RampEnvelope(int num_poses) {
  PLIANT_THROW_UNLESS(num_poses >= 3, "RampEnvelope: needs at least 3 poses, got " << num_poses);
  const double half = 0.5 * (num_poses - 1);
  std::vector<double> e(static_cast<std::size_t>(num_poses));
  for (int t = 0; t < num_poses; ++t) e[static_cast<std::size_t>(t)] = std::min(1.0, t / half);
  return e;
}

std::vector<double> SmoothNoise(int num_poses, double smoothing_steps, core::Rng& rng) {
  PLIANT_THROW_UNLESS(num_poses >= 1, "SmoothNoise: num_poses must be >= 1, got " << num_poses);
  PLIANT_THROW_UNLESS(std::isfinite(smoothing_steps) && smoothing_steps >= 0.0 && smoothing_steps <= 1e6,
                      "SmoothNoise: smoothing_steps must be finite, >= 0 and <= 1e6, got " << smoothing_steps);
  const std::vector<double> g = UnitPowerKernel(smoothing_steps);
  const int radius = KernelRadius(smoothing_steps);
  std::vector<double> white(static_cast<std::size_t>(num_poses + 2 * radius));
  for (double& w : white) w = rng.Normal(0.0, 1.0);
  std::vector<double> out(static_cast<std::size_t>(num_poses), 0.0);
  for (int t = 0; t < num_poses; ++t)
    for (int k = 0; k <= 2 * radius; ++k)
      out[static_cast<std::size_t>(t)] += g[static_cast<std::size_t>(k)] * white[static_cast<std::size_t>(t + k)];
  return out;
}

DemonstrationSamplerResult SampleAroundDemonstration(const std::vector<Eigen::Isometry3d>& poses,
                                                     const DemonstrationSamplerParams& params,
                                                     const SampleAcceptance& accept, core::Rng& rng) {
  params.Validate();
  PLIANT_THROW_UNLESS(poses.size() >= 3,
                      "SampleAroundDemonstration: needs at least 3 poses (one to perturb), got " << poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    PLIANT_THROW_UNLESS(poses[i].matrix().allFinite(), "SampleAroundDemonstration: pose " << i << " is not finite");
  PLIANT_THROW_UNLESS(static_cast<bool>(accept), "SampleAroundDemonstration: accept must be a callable predicate");
  const int n = static_cast<int>(poses.size());
  const std::vector<double> envelope = params.free_end ? RampEnvelope(n) : TentEnvelope(n);
  const int last_perturbed = params.free_end ? n - 1 : n - 2;
  DemonstrationSamplerResult result;
  for (int k = 0; k < params.num_samples; ++k) {
    for (int attempt = 0; attempt < params.max_attempts_per_sample; ++attempt) {
      // Six processes, drawn in a fixed order: position x, y, z, then rotation x, y, z.
      std::vector<std::vector<double>> noise;
      for (int axis = 0; axis < 6; ++axis) noise.push_back(SmoothNoise(n, params.smoothing_steps, rng));
      std::vector<Eigen::Isometry3d> sample = poses;
      for (int t = 1; t <= last_perturbed; ++t) {
        const auto ti = static_cast<std::size_t>(t);
        Eigen::Vector3d dp, dr;
        for (int axis = 0; axis < 3; ++axis) {
          dp[axis] = params.position_stddev * envelope[ti] * noise[static_cast<std::size_t>(axis)][ti];
          dr[axis] = params.rotation_stddev * envelope[ti] * noise[static_cast<std::size_t>(axis + 3)][ti];
        }
        sample[ti].translation() += dp;
        sample[ti].linear() = sample[ti].linear() * RotationOfVector(dr);
      }
      ++result.attempts;
      if (accept(sample)) {
        result.samples.push_back(std::move(sample));
        break;
      }
      ++result.rejections;
    }
  }
  result.status = static_cast<int>(result.samples.size()) == params.num_samples ? SamplingStatus::kComplete
                                                                                : SamplingStatus::kIncomplete;
  return result;
}

}  // namespace pliant::learning
