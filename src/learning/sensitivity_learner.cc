// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/learning/sensitivity_learner.h>

#include <cmath>
#include <limits>
#include <utility>

#include <pliant/core/error.h>
#include <pliant/core/random.h>

namespace pliant::learning {

void SensitivityLearnerParams::Validate() const {
  PLIANT_THROW_UNLESS(std::isfinite(time_step) && time_step > 0.0,
                      "SensitivityLearnerParams: time_step must be finite and > 0, got " << time_step);
  PLIANT_THROW_UNLESS(
      std::isfinite(features.max_point_step) && features.max_point_step >= 0.0,
      "SensitivityLearnerParams: features.max_point_step must be finite and >= 0, got " << features.max_point_step);
  PLIANT_THROW_UNLESS(std::isfinite(features.metric.rotation_weight) && features.metric.rotation_weight >= 0.0,
                      "SensitivityLearnerParams: features.metric.rotation_weight must be finite and >= 0, got "
                          << features.metric.rotation_weight);
  PLIANT_THROW_UNLESS(tip_B.allFinite(), "SensitivityLearnerParams: tip_B must be finite, got " << tip_B.transpose());
  PLIANT_THROW_UNLESS(bootstrap_replicas >= 2,
                      "SensitivityLearnerParams: bootstrap_replicas must be >= 2, got " << bootstrap_replicas);
  sampler.Validate();
  piirl.Validate();
}

double MaxRatioError(const SensitivityEstimate& estimate, const std::map<std::uint32_t, double>& truth) {
  const std::size_t k = estimate.object_ids.size();
  PLIANT_THROW_UNLESS(
      static_cast<std::size_t>(estimate.sensitivities.size()) == k,
      "MaxRatioError: the estimate has " << estimate.sensitivities.size() << " sensitivities for " << k << " objects");
  if (k == 0) return std::numeric_limits<double>::infinity();  // nothing estimated yet
  std::vector<double> s(k);
  for (std::size_t i = 0; i < k; ++i) {
    const auto it = truth.find(estimate.object_ids[i]);
    PLIANT_THROW_UNLESS(it != truth.end(), "MaxRatioError: no true sensitivity for object " << estimate.object_ids[i]);
    PLIANT_THROW_UNLESS(
        std::isfinite(it->second) && it->second > 0.0,
        "MaxRatioError: the true sensitivity of object " << it->first << " must be finite and > 0, got " << it->second);
    s[i] = it->second;
  }
  double worst = 0.0;
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = 0; b < k; ++b) {
      if (a == b) continue;
      const double est_b = estimate.sensitivities[static_cast<Eigen::Index>(b)];
      if (!(est_b > 0.0)) return std::numeric_limits<double>::infinity();
      const double ratio = estimate.sensitivities[static_cast<Eigen::Index>(a)] / est_b;
      worst = std::max(worst, std::abs(ratio / (s[a] / s[b]) - 1.0));
    }
  }
  return worst;
}

SensitivityLearner::SensitivityLearner(std::shared_ptr<const deform::DeformationCostModel> model,
                                       SensitivityLearnerParams params)
    : model_(std::move(model)), params_(std::move(params)) {
  PLIANT_THROW_UNLESS(model_ != nullptr, "SensitivityLearner: the model must not be null");
  params_.Validate();
  object_ids_ = MaterialObjectIds(model_->environment());
  PLIANT_THROW_UNLESS(!object_ids_.empty(), "SensitivityLearner: the environment has no material objects to learn");
}

const LearnedDemonstration& SensitivityLearner::AddDemonstration(const Demonstration& demonstration,
                                                                 const SampleAcceptance& accept) {
  Validate(demonstration);
  PLIANT_THROW_UNLESS(static_cast<bool>(accept), "SensitivityLearner: the sample acceptance predicate is empty");
  LearnedDemonstration record;
  record.demonstration = demonstration;
  record.resampled = ResampleUniform(demonstration.poses, params_.time_step, params_.features.metric);
  PLIANT_THROW_UNLESS(record.resampled.size() >= 3, "SensitivityLearner: demonstration '"
                                                        << demonstration.task_id << "' has only "
                                                        << record.resampled.size() << " poses at time_step "
                                                        << params_.time_step << "; PIIRL needs >= 3 to perturb");
  record.features = ComputeTrajectoryFeatures(*model_, record.resampled, params_.features);
  PLIANT_THROW_UNLESS(record.features.object_ids == object_ids_,
                      "SensitivityLearner: the features' objects differ from the environment's");
  record.piirl.demo = record.features.increments;

  // One stream per demonstration, so adding one does not change the samples of the others.
  core::Rng rng(core::DeriveSeed(params_.seed, demonstrations_.size()));
  SampleAcceptance in_goal = accept;
  if (params_.sampler.free_end) {
    in_goal = [&](const std::vector<Eigen::Isometry3d>& poses) {
      return (poses.back() * params_.tip_B - demonstration.target).norm() <= demonstration.tolerance && accept(poses);
    };
  }
  DemonstrationSamplerResult sampled = SampleAroundDemonstration(record.resampled, params_.sampler, in_goal, rng);
  record.sampling = sampled.status;
  record.sample_attempts = sampled.attempts;
  record.sample_rejections = sampled.rejections;
  record.piirl.samples.reserve(sampled.samples.size());
  for (const auto& poses : sampled.samples)
    record.piirl.samples.push_back(ComputeTrajectoryFeatures(*model_, poses, params_.features).increments);
  demonstrations_.push_back(std::move(record));
  return demonstrations_.back();
}

SensitivityEstimate SensitivityLearner::Estimate() const {
  std::vector<PiirlDemonstration> demos;
  for (const auto& d : demonstrations_)
    if (!d.piirl.samples.empty()) demos.push_back(d.piirl);
  PLIANT_THROW_UNLESS(!demos.empty(), "SensitivityLearner: no demonstration with accepted samples to learn from");
  SensitivityEstimate estimate;
  estimate.object_ids = object_ids_;
  estimate.num_demonstrations = static_cast<int>(demos.size());
  const auto k = static_cast<Eigen::Index>(object_ids_.size());
  estimate.fit = SolvePiirl(demos, params_.piirl);
  estimate.sensitivities = estimate.fit.normalized_weights.tail(k);
  const PiirlBootstrapResult bootstrap =
      BootstrapPiirl(demos, params_.piirl, params_.bootstrap_replicas, core::DeriveSeed(params_.seed, 1u << 20));
  estimate.replicas = bootstrap.weights.rightCols(k);
  estimate.replicas_converged = bootstrap.num_converged;
  return estimate;
}

}  // namespace pliant::learning
