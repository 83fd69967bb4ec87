// SPDX-License-Identifier: BSD-3-Clause
// Tests of learning/demonstration_sampler.h: fixed endpoints, the tent envelope, smoothness
// against white noise of the same variance, determinism per seed, rejections by a predicate
// built from the probe task, the cost model and puncture, and bad input.
#include <pliant/learning/demonstration_sampler.h>

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/deform/object_surfaces.h>
#include <pliant/learning/probe_task.h>
#include <pliant/learning/trajectory_features.h>

#include "support/expect_throws_message.h"
#include "support/test_scenes.h"

namespace pliant::learning {
namespace {

using deform::DeformationVoxel;

// The probe vertical, tip down (π about x), centre at p.
Eigen::Isometry3d Down(const Eigen::Vector3d& p) {
  return test::At(p, Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
}

// A turning, descending demonstration resampled at 1 mm of translation: 41 poses.
std::vector<Eigen::Isometry3d> DemonstrationPoses() {
  Eigen::Isometry3d end = Down({0.0, 0.0, 0.07});
  end.linear() = end.linear() * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return ResampleUniform({Down({0.0, 0.0, 0.11}), end}, 0.001, PoseMetric{0.0});
}

DemonstrationSamplerParams Params(int k) {
  DemonstrationSamplerParams p;
  p.num_samples = k;
  return p;
}

const SampleAcceptance kAcceptAll = [](const std::vector<Eigen::Isometry3d>&) { return true; };

// Rotation vector of R_aᵀ R_b.
Eigen::Vector3d RotationDelta(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::AngleAxisd aa(a.linear().transpose() * b.linear());
  return aa.angle() * aa.axis();
}

// Mean squared second difference of the perturbations over mean squared perturbation, over all
// interior steps, samples and axes (position if !rotation, else rotation).
double RoughnessRatio(const std::vector<Eigen::Isometry3d>& demo, const DemonstrationSamplerResult& r, bool rotation) {
  double second = 0.0, value = 0.0;
  for (const auto& s : r.samples) {
    std::vector<Eigen::Vector3d> d;
    for (std::size_t t = 0; t < demo.size(); ++t)
      d.push_back(rotation ? RotationDelta(demo[t], s[t])
                           : Eigen::Vector3d(s[t].translation() - demo[t].translation()));
    for (std::size_t t = 1; t + 1 < d.size(); ++t) {
      second += (d[t + 1] - 2.0 * d[t] + d[t - 1]).squaredNorm();
      value += d[t].squaredNorm();
    }
  }
  return second / value;
}

GTEST_TEST(DemonstrationSampler, SamplesKeepLengthAndEndpointsAndMoveTheInterior) {
  const auto demo = DemonstrationPoses();
  ASSERT_EQ(demo.size(), 41u);
  core::Rng rng(11);
  const DemonstrationSamplerResult r = SampleAroundDemonstration(demo, Params(12), kAcceptAll, rng);
  EXPECT_EQ(r.status, SamplingStatus::kComplete);
  EXPECT_EQ(r.attempts, 12);
  EXPECT_EQ(r.rejections, 0);
  ASSERT_EQ(r.samples.size(), 12u);
  for (const auto& s : r.samples) {
    ASSERT_EQ(s.size(), demo.size());
    EXPECT_TRUE(s.front().matrix() == demo.front().matrix());
    EXPECT_TRUE(s.back().matrix() == demo.back().matrix());
    EXPECT_GT((s[20].translation() - demo[20].translation()).norm(), 0.0);
    EXPECT_GT(RotationDelta(demo[20], s[20]).norm(), 0.0);
    for (const auto& X : s) {  // proper rigid transforms
      EXPECT_LT((X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_GT(X.linear().determinant(), 0.0);
    }
  }
}

GTEST_TEST(DemonstrationSampler, NoiseFollowsTheTentEnvelope) {
  const std::vector<double> e = TentEnvelope(41);
  EXPECT_EQ(e.front(), 0.0);
  EXPECT_EQ(e.back(), 0.0);
  EXPECT_EQ(e[20], 1.0);
  for (int t = 1; t <= 20; ++t) {
    EXPECT_NEAR(e[t] - e[t - 1], 1.0 / 20.0, 1e-15) << t;  // linear rise, symmetric fall
    EXPECT_EQ(e[t], e[40 - t]) << t;
  }
  EXPECT_DOUBLE_EQ(TentEnvelope(4)[1], 2.0 / 3.0);  // even count: the peak falls between steps
  // Empirical per-axis standard deviation at step t ≈ σ·e(t).
  const auto demo = DemonstrationPoses();
  DemonstrationSamplerParams p = Params(600);
  core::Rng rng(3);
  const DemonstrationSamplerResult r = SampleAroundDemonstration(demo, p, kAcceptAll, rng);
  for (int t : {4, 10, 20, 30}) {
    double ss_p = 0.0, ss_r = 0.0;
    for (const auto& s : r.samples) {
      ss_p += (s[t].translation() - demo[t].translation()).squaredNorm();
      ss_r += RotationDelta(demo[t], s[t]).squaredNorm();
    }
    const double n = 3.0 * static_cast<double>(r.samples.size());
    EXPECT_NEAR(std::sqrt(ss_p / n), p.position_stddev * e[t], 0.08 * p.position_stddev * e[t]) << t;
    EXPECT_NEAR(std::sqrt(ss_r / n), p.rotation_stddev * e[t], 0.08 * p.rotation_stddev * e[t]) << t;
  }
}

GTEST_TEST(DemonstrationSampler, SmoothedNoiseIsFarLessJaggedThanWhiteNoise) {
  const auto demo = DemonstrationPoses();
  DemonstrationSamplerParams smooth = Params(50), white = Params(50);
  white.smoothing_steps = 0.0;
  core::Rng a(5), b(5);
  const auto rs = SampleAroundDemonstration(demo, smooth, kAcceptAll, a);
  const auto rw = SampleAroundDemonstration(demo, white, kAcceptAll, b);
  // White noise: E[(Δ²x)²]/E[x²] ≈ 6; Gaussian-smoothed over 4 steps, ≈ 0.003 (+ the envelope's kink).
  EXPECT_GT(RoughnessRatio(demo, rw, false), 4.0);
  EXPECT_LT(RoughnessRatio(demo, rs, false), 0.01 * RoughnessRatio(demo, rw, false));
  EXPECT_LT(RoughnessRatio(demo, rs, true), 0.01 * RoughnessRatio(demo, rw, true));
  // Both keep the variance: SmoothNoise has unit variance whatever the smoothing.
  for (double sigma : {0.0, 1.0, 4.0}) {
    core::Rng rng(9);
    double ss = 0.0;
    int n = 0;
    for (int rep = 0; rep < 400; ++rep)
      for (double v : SmoothNoise(30, sigma, rng)) {
        ss += v * v;
        ++n;
      }
    EXPECT_NEAR(ss / n, 1.0, 0.1) << sigma;
  }
}

GTEST_TEST(DemonstrationSampler, DeterministicPerSeed) {
  const auto demo = DemonstrationPoses();
  core::Rng a(42), b(42), c(43);
  const auto ra = SampleAroundDemonstration(demo, Params(5), kAcceptAll, a);
  const auto rb = SampleAroundDemonstration(demo, Params(5), kAcceptAll, b);
  const auto rc = SampleAroundDemonstration(demo, Params(5), kAcceptAll, c);
  ASSERT_EQ(ra.samples.size(), rb.samples.size());
  bool differs = false;
  for (std::size_t k = 0; k < ra.samples.size(); ++k)
    for (std::size_t t = 0; t < demo.size(); ++t) {
      EXPECT_TRUE(ra.samples[k][t].matrix() == rb.samples[k][t].matrix());
      differs = differs || !(ra.samples[k][t].matrix() == rc.samples[k][t].matrix());
    }
  EXPECT_TRUE(differs);
}

// A 8 × 8 × 12 cm scene of 2.5 mm cells: a soft block (object 1) under the probe's path, whose
// tip ends 5 mm inside it, and a rigid pillar (object 2) 2.5 mm beside the probe's side.
struct ProbeScene {
  ProbeTask task{ProbeTaskParams{}};
  std::shared_ptr<const deform::DeformationCostModel> model;
  std::shared_ptr<const deform::ObjectSurfaces> surfaces;
};

ProbeScene MakeProbeScene() {
  const double res = 0.0025;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  X_WG.translation() = Eigen::Vector3d(-0.04, -0.04, 0.0);
  auto env = std::make_shared<grid::VoxelGrid<DeformationVoxel>>(grid::GridGeometry(X_WG, res, {32, 32, 48}),
                                                                 DeformationVoxel::Empty());
  for (int i = 0; i < 32; ++i)
    for (int j = 0; j < 32; ++j)
      for (int k = 0; k < 48; ++k) {
        if (k < 12) env->mutable_at({i, j, k}) = DeformationVoxel{0.5f, 1.0f, 1u};  // z < 3 cm
        if (i >= 19 && i < 23 && j >= 14 && j < 18 && k >= 12 && k < 40)            // x ∈ [7.5, 17.5) mm
          env->mutable_at({i, j, k}) = DeformationVoxel::Rigid(1.0f, 2u);
      }
  ProbeTaskParams tp;
  tp.collision_planes.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()});
  ProbeScene scene;
  scene.task = ProbeTask(tp);
  deform::DeformationCostModelParams mp;
  mp.out_of_bounds = deform::OutOfBoundsPolicy::kFree;
  scene.model =
      std::make_shared<deform::DeformationCostModel>(env, std::make_shared<deform::PointBody>(MakeProbeBody(tp)), mp);
  scene.surfaces = std::make_shared<deform::ObjectSurfaces>(env);
  return scene;
}

// The kind of predicate the OMPL layer supplies: constraints, feasibility, then no puncture
// after carving every pose in order.
SampleAcceptance MakeAcceptance(const ProbeScene& scene, int* calls) {
  return [&scene, calls](const std::vector<Eigen::Isometry3d>& poses) {
    ++*calls;
    for (const auto& X : poses)
      if (!scene.task.SatisfiesConstraints(X) || !scene.model->IsFeasible(X)) return false;
    deform::ObjectSurfaces carved = *scene.surfaces;
    for (const auto& X : poses) carved.Carve(scene.model->body(), X);
    carved.UpdateTopology();
    return !carved.Punctured();
  };
}

GTEST_TEST(DemonstrationSampler, PredicateRejectionsAreCountedAndAcceptedSamplesPassIt) {
  const ProbeScene scene = MakeProbeScene();
  const auto demo = ResampleUniform({Down({0.0, 0.0, 0.11}), Down({0.0, 0.0, 0.075})}, 0.001);
  int calls = 0;
  const SampleAcceptance accept = MakeAcceptance(scene, &calls);
  ASSERT_TRUE(accept(demo));  // the demonstration itself is valid
  calls = 0;
  DemonstrationSamplerParams p = Params(10);
  p.max_attempts_per_sample = 30;
  core::Rng rng(2015);
  const DemonstrationSamplerResult r = SampleAroundDemonstration(demo, p, accept, rng);
  EXPECT_EQ(calls, r.attempts);
  EXPECT_EQ(r.attempts, static_cast<int>(r.samples.size()) + r.rejections);
  EXPECT_GT(r.rejections, 0);  // the pillar is within a σ of the probe's side mid-way
  EXPECT_EQ(r.status, SamplingStatus::kComplete);
  int recheck = 0;
  const SampleAcceptance again = MakeAcceptance(scene, &recheck);
  for (const auto& s : r.samples) EXPECT_TRUE(again(s));
  // A predicate that refuses everything: a status, not an exception; the whole budget is used.
  const DemonstrationSamplerResult none = SampleAroundDemonstration(
      demo, p, [](const std::vector<Eigen::Isometry3d>&) { return false; }, rng);
  EXPECT_EQ(none.status, SamplingStatus::kIncomplete);
  EXPECT_TRUE(none.samples.empty());
  EXPECT_EQ(none.attempts, p.num_samples * p.max_attempts_per_sample);
  EXPECT_EQ(none.rejections, none.attempts);
  EXPECT_STREQ(ToString(none.status), "incomplete");
}

GTEST_TEST(DemonstrationSampler, BadInputThrowsNamingIt) {
  const auto demo = DemonstrationPoses();
  core::Rng rng(1);
  const auto bad = [&](auto mutate, const char* what) {
    DemonstrationSamplerParams p;
    mutate(p);
    PLIANT_EXPECT_INVALID_ARGUMENT(p.Validate(), what);
    PLIANT_EXPECT_INVALID_ARGUMENT(SampleAroundDemonstration(demo, p, kAcceptAll, rng), what);
  };
  bad([](DemonstrationSamplerParams& p) { p.num_samples = 0; }, "num_samples");
  bad([](DemonstrationSamplerParams& p) { p.position_stddev = -1e-3; }, "position_stddev");
  bad([](DemonstrationSamplerParams& p) { p.position_stddev = std::nan(""); }, "position_stddev");
  bad([](DemonstrationSamplerParams& p) { p.rotation_stddev = INFINITY; }, "rotation_stddev");
  bad([](DemonstrationSamplerParams& p) { p.smoothing_steps = -1.0; }, "smoothing_steps");
  bad([](DemonstrationSamplerParams& p) { p.smoothing_steps = 1e9; }, "smoothing_steps");
  bad([](DemonstrationSamplerParams& p) { p.max_attempts_per_sample = 0; }, "max_attempts_per_sample");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      SampleAroundDemonstration({demo.front(), demo.back()}, DemonstrationSamplerParams{}, kAcceptAll, rng),
      "at least 3 poses");
  auto broken = demo;
  broken[7].translation().x() = std::nan("");
  PLIANT_EXPECT_INVALID_ARGUMENT(SampleAroundDemonstration(broken, DemonstrationSamplerParams{}, kAcceptAll, rng),
                                 "pose 7");
  PLIANT_EXPECT_INVALID_ARGUMENT(SampleAroundDemonstration(demo, DemonstrationSamplerParams{}, SampleAcceptance{}, rng),
                                 "accept");
  PLIANT_EXPECT_INVALID_ARGUMENT(TentEnvelope(2), "at least 3");
  PLIANT_EXPECT_INVALID_ARGUMENT(SmoothNoise(0, 1.0, rng), "num_poses");
}

}  // namespace
}  // namespace pliant::learning
