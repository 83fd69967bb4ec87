// SPDX-License-Identifier: BSD-3-Clause
// Tests of learning/piirl.h and piirl_bootstrap.h: the objective's gradient and convexity,
// recovery of known weights on synthetic linear problems, the L1 term on an irrelevant feature,
// standardisation invariance, the bootstrap, and every class of bad input.
#include <pliant/learning/pair_selection.h>
#include <pliant/learning/piirl.h>
#include <pliant/learning/piirl_bootstrap.h>

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>

#include "support/expect_throws_message.h"

namespace pliant::learning {
namespace {

// Per-step features of one candidate trajectory: column 0 a length increment in [0.5, 1.5],
// the others counts-like values in [0, 2].
Eigen::MatrixXd RandomSteps(core::Rng& rng, int steps, int features) {
  Eigen::MatrixXd m(steps, features);
  for (int t = 0; t < steps; ++t)
    for (int f = 0; f < features; ++f) m(t, f) = f == 0 ? rng.Uniform(0.5, 1.5) : rng.Uniform(0.0, 2.0);
  return m;
}

// Demonstrations and samples with no relation to any weights: for the objective's calculus.
std::vector<PiirlDemonstration> RandomInstance(std::uint64_t seed, int demos, int samples, int steps, int features) {
  core::Rng rng(seed);
  std::vector<PiirlDemonstration> out(static_cast<std::size_t>(demos));
  for (PiirlDemonstration& d : out) {
    d.demo = RandomSteps(rng, steps, features);
    for (int k = 0; k < samples; ++k) d.samples.push_back(RandomSteps(rng, steps, features));
  }
  return out;
}

// A synthetic linear problem with true weights w*: each demonstration has samples + 1
// candidates; the demonstration is the candidate of least total cost w*ᵀΦ_0 (the planner that
// knows the sensitivities), the others are its samples.
std::vector<PiirlDemonstration> OptimalDemonstrations(const Eigen::VectorXd& w_true, std::uint64_t seed, int demos,
                                                      int samples, int steps) {
  core::Rng rng(seed);
  const auto features = static_cast<int>(w_true.size());
  std::vector<PiirlDemonstration> out;
  for (int d = 0; d < demos; ++d) {
    std::vector<Eigen::MatrixXd> candidates;
    int best = 0;
    for (int c = 0; c <= samples; ++c) {
      candidates.push_back(RandomSteps(rng, steps, features));
      if (candidates[c].colwise().sum().dot(w_true) < candidates[best].colwise().sum().dot(w_true)) best = c;
    }
    PiirlDemonstration demo;
    demo.demo = candidates[best];
    for (int c = 0; c <= samples; ++c)
      if (c != best) demo.samples.push_back(candidates[c]);
    out.push_back(std::move(demo));
  }
  return out;
}

// A synthetic problem that meets PIIRL's assumption: the demonstration is locally optimal under
// w*, so every perturbation raises its cost-to-go from every step on. A sample changes step t of
// the demonstration by δ = σ·P⊥u + κσ²‖u‖²·w*/‖w*‖ (u ~ N(0, I), P⊥ the projection orthogonal to
// w*): first order in σ along the level set of w*ᵀφ, second order uphill, as a small
// perturbation of a trajectory at a minimum moves its features.
std::vector<PiirlDemonstration> LocallyOptimalDemonstrations(const Eigen::VectorXd& w_true, std::uint64_t seed,
                                                             int demos, int samples, int steps) {
  constexpr double kSigma = 0.3, kKappa = 0.3;
  core::Rng rng(seed);
  const auto features = static_cast<int>(w_true.size());
  std::vector<PiirlDemonstration> out;
  for (int d = 0; d < demos; ++d) {
    PiirlDemonstration demo;
    demo.demo = RandomSteps(rng, steps, features);
    for (int k = 0; k < samples; ++k) {
      Eigen::MatrixXd sample = demo.demo;
      for (int t = 0; t < steps; ++t) {
        Eigen::VectorXd u(features);
        for (int f = 0; f < features; ++f) u(f) = rng.Normal(0.0, 1.0);
        const Eigen::VectorXd along_level_set = u - w_true * (w_true.dot(u) / w_true.squaredNorm());
        sample.row(t) +=
            (kSigma * along_level_set + kKappa * kSigma * kSigma * u.squaredNorm() * w_true / w_true.norm())
                .transpose();
      }
      demo.samples.push_back(std::move(sample));
    }
    out.push_back(std::move(demo));
  }
  return out;
}

Eigen::VectorXd RandomOrthantPoint(core::Rng& rng, int features, double lo, double hi) {
  Eigen::VectorXd w(features);
  for (int f = 0; f < features; ++f) w(f) = rng.Uniform(lo, hi);
  return w;
}

GTEST_TEST(Piirl, GradientMatchesCentralDifferences) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const int features = 3 + static_cast<int>(seed % 5);  // 3 .. 7
    const auto demos = RandomInstance(seed, 3, 6, 8, features);
    core::Rng rng(100 + seed);
    const Eigen::VectorXd w = RandomOrthantPoint(rng, features, 0.1, 2.0);
    const double l1 = 0.3;
    const PiirlObjectiveValue at = EvaluatePiirlObjective(demos, w, l1);
    ASSERT_EQ(at.gradient.size(), features);
    for (int f = 0; f < features; ++f) {
      const double h = 1e-6;
      Eigen::VectorXd up = w, down = w;
      up(f) += h;
      down(f) -= h;
      const double numeric =
          (EvaluatePiirlObjective(demos, up, l1).value - EvaluatePiirlObjective(demos, down, l1).value) / (2 * h);
      EXPECT_NEAR(at.gradient(f), numeric, 1e-6 * (1.0 + std::abs(numeric))) << "seed " << seed << " feature " << f;
    }
  }
}

GTEST_TEST(Piirl, ObjectiveIsStableForLargeWeights) {
  const auto demos = RandomInstance(7, 2, 5, 6, 3);
  const PiirlObjectiveValue big = EvaluatePiirlObjective(demos, Eigen::Vector3d(1e4, 2e4, 3e4), 0.0);
  EXPECT_TRUE(std::isfinite(big.value));
  EXPECT_TRUE(big.gradient.allFinite());
  EXPECT_GE(big.value, 0.0);  // each term is log(1 + Σ exp(·)) ≥ 0
}

GTEST_TEST(Piirl, ObjectiveIsConvexAlongRandomSegments) {
  for (std::uint64_t seed = 11; seed <= 15; ++seed) {
    const int features = 3 + static_cast<int>(seed % 5);
    const auto demos = RandomInstance(seed, 3, 5, 7, features);
    core::Rng rng(seed * 31);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd a = RandomOrthantPoint(rng, features, 0.0, 3.0);
      const Eigen::VectorXd b = RandomOrthantPoint(rng, features, 0.0, 3.0);
      const PiirlObjectiveValue fa = EvaluatePiirlObjective(demos, a, 0.2);
      const PiirlObjectiveValue fb = EvaluatePiirlObjective(demos, b, 0.2);
      const double f_mid = EvaluatePiirlObjective(demos, 0.5 * (a + b), 0.2).value;
      EXPECT_LE(f_mid, 0.5 * (fa.value + fb.value) + 1e-12 * std::abs(fa.value + fb.value)) << "seed " << seed;
      EXPECT_GE((fa.gradient - fb.gradient).dot(a - b), -1e-10 * (1.0 + fa.gradient.norm() * (a - b).norm()))
          << "seed " << seed;
    }
  }
}

// Largest relative error of the normalised weights' ratios to the reference (column 0) against
// the true weights' ratios, over the columns whose true weight is > 0.
double RatioError(const Eigen::VectorXd& normalized, const Eigen::VectorXd& w_true) {
  double worst = 0.0;
  for (Eigen::Index f = 1; f < w_true.size(); ++f)
    if (w_true(f) > 0.0)
      worst = std::max(worst, std::abs(normalized(f) - w_true(f) / w_true(0)) / (w_true(f) / w_true(0)));
  return worst;
}

GTEST_TEST(Piirl, RecoversKnownWeightsOfLocallyOptimalDemonstrations) {
  const Eigen::Vector4d w_true(1.0, 3.0, 1.5, 0.0);  // length, two objects, an irrelevant feature
  PiirlParams params;
  params.l1_weight = 0.05;
  std::vector<double> errors;
  for (const int n : {5, 300}) {
    const PiirlResult r = SolvePiirl(LocallyOptimalDemonstrations(w_true, 42, n, 20, 10), params);
    ASSERT_TRUE(r.converged) << r.status_text;
    ASSERT_EQ(r.normalization, PiirlNormalization::kReference) << r.status_text;
    EXPECT_DOUBLE_EQ(r.normalized_weights(0), 1.0);
    EXPECT_LT(r.normalized_weights(3), 1e-3) << r.normalized_weights.transpose();  // the L1 term and the bound
    errors.push_back(RatioError(r.normalized_weights, w_true));
  }
  EXPECT_LT(errors[1], 0.05) << "ratio error with 300 demonstrations";
  EXPECT_LT(errors[1], errors[0]);
}

GTEST_TEST(Piirl, RecoversKnownWeightsWhenTheDemonstrationIsTheBestCandidate) {
  // Independent candidates, the demonstration the best by total cost: PIIRL's later time steps
  // are misspecified here (the demonstration's suffix need not be the best suffix), so the
  // estimate converges more slowly, to within a few per cent (docs/decisions.md "PIIRL").
  const Eigen::Vector4d w_true(1.0, 3.0, 1.5, 0.0);
  PiirlParams params;
  params.l1_weight = 0.05;
  std::vector<double> errors;
  for (const int n : {10, 300}) {
    const PiirlResult r = SolvePiirl(OptimalDemonstrations(w_true, 42, n, 20, 10), params);
    ASSERT_TRUE(r.converged) << r.status_text;
    errors.push_back(RatioError(r.normalized_weights, w_true));
    if (n == 300) {
      EXPECT_LT(r.normalized_weights(3), 0.05) << r.normalized_weights.transpose();
    }
  }
  EXPECT_LT(errors[1], 0.10) << "ratio error with 300 demonstrations";
  EXPECT_LT(errors[1], errors[0]);
}

GTEST_TEST(Piirl, UnconstrainedColumnCanTurnNegative) {
  // A feature the demonstrator seeks (negative cost) is recovered negative once it may be.
  const Eigen::Vector3d w_true(1.0, 2.0, -0.8);
  const auto demos = OptimalDemonstrations(w_true, 5, 150, 15, 8);
  PiirlParams params;
  params.l1_weight = 0.05;
  params.nonnegative = {true, true, false};
  const PiirlResult r = SolvePiirl(demos, params);
  ASSERT_TRUE(r.converged) << r.status_text;
  EXPECT_LT(r.normalized_weights(2), -0.4) << r.normalized_weights.transpose();
  params.nonnegative.clear();  // all constrained: the bound holds it at 0
  const PiirlResult bounded = SolvePiirl(demos, params);
  EXPECT_GE(bounded.normalized_weights(2), 0.0);
  EXPECT_LT(bounded.normalized_weights(2), 1e-6);
}

GTEST_TEST(Piirl, StandardisationMakesWeightsInverselyProportionalToColumnScale) {
  const Eigen::Vector3d w_true(1.0, 2.0, 0.7);
  const auto demos = OptimalDemonstrations(w_true, 9, 40, 12, 8);
  const PiirlResult base = SolvePiirl(demos);
  ASSERT_TRUE(base.converged) << base.status_text;
  for (const double c : {8.0, 0.37, 250.0}) {
    auto scaled = demos;
    for (PiirlDemonstration& d : scaled) {
      d.demo.col(2) *= c;
      for (Eigen::MatrixXd& s : d.samples) s.col(2) *= c;
    }
    const PiirlResult r = SolvePiirl(scaled);
    ASSERT_TRUE(r.converged) << r.status_text;
    EXPECT_NEAR(r.weights(2) * c, base.weights(2), 1e-5 * base.weights(2)) << "c = " << c;
    EXPECT_NEAR(r.weights(0), base.weights(0), 1e-5 * base.weights(0)) << "c = " << c;
    EXPECT_NEAR(r.weights(1), base.weights(1), 1e-5 * base.weights(1)) << "c = " << c;
    EXPECT_NEAR(r.feature_scales(2), c * base.feature_scales(2), 1e-12 * c * base.feature_scales(2));
  }
}

GTEST_TEST(Piirl, ConstantColumnGetsZeroWeightAndIsReported) {
  auto demos = OptimalDemonstrations(Eigen::Vector3d(1.0, 2.0, 0.0), 3, 30, 10, 6);
  for (PiirlDemonstration& d : demos) {  // column 2 the same in every trajectory of a demonstration
    const Eigen::VectorXd same = d.demo.col(2);
    for (Eigen::MatrixXd& s : d.samples) s.col(2) = same;
  }
  const PiirlResult r = SolvePiirl(demos);
  ASSERT_TRUE(r.converged) << r.status_text;
  EXPECT_EQ(r.constant_features, std::vector<int>{2});
  EXPECT_EQ(r.weights(2), 0.0);
  EXPECT_NE(r.status_text.find("constant"), std::string::npos) << r.status_text;
  EXPECT_GT(r.weights(1), 0.0);
}

GTEST_TEST(Piirl, ZeroReferenceWeightFallsBackToL1Norm) {
  // The reference column (0) is the same in every trajectory, so its weight is exactly 0.
  auto demos = LocallyOptimalDemonstrations(Eigen::Vector3d(1.0, 2.0, 1.0), 4, 40, 15, 8);
  for (PiirlDemonstration& d : demos)
    for (Eigen::MatrixXd& s : d.samples) s.col(0) = d.demo.col(0);
  const PiirlResult r = SolvePiirl(demos);
  ASSERT_TRUE(r.converged) << r.status_text;
  EXPECT_EQ(r.normalization, PiirlNormalization::kL1Norm) << r.status_text;
  EXPECT_NEAR(r.normalized_weights.cwiseAbs().sum(), 1.0, 1e-12);
  EXPECT_NE(r.status_text.find("normalised by the L1 norm"), std::string::npos) << r.status_text;
  EXPECT_NEAR(r.normalized_weights(1) / r.normalized_weights(2), 2.0, 0.2);
  PiirlParams by_one;
  by_one.reference_feature = 1;
  const PiirlResult r1 = SolvePiirl(demos, by_one);
  EXPECT_EQ(r1.normalization, PiirlNormalization::kReference);
  EXPECT_DOUBLE_EQ(r1.normalized_weights(1), 1.0);
  EXPECT_NEAR(r1.normalized_weights(2), 0.5, 0.05);
}

GTEST_TEST(Piirl, AllWeightsZeroWhenTheL1TermDominates) {
  PiirlParams params;
  params.l1_weight = 1e6;
  const PiirlResult r = SolvePiirl(LocallyOptimalDemonstrations(Eigen::Vector3d(1.0, 2.0, 1.0), 4, 5, 6, 5), params);
  EXPECT_TRUE(r.converged) << r.status_text;
  EXPECT_EQ(r.normalization, PiirlNormalization::kNone);
  EXPECT_EQ(r.normalized_weights, Eigen::Vector3d::Zero());
  EXPECT_NE(r.status_text.find("all weights are 0"), std::string::npos) << r.status_text;
}

GTEST_TEST(Piirl, SolverStopsAtMaxEvaluationsWithAStatus) {
  PiirlParams params;
  params.max_evaluations = 2;
  const PiirlResult r = SolvePiirl(OptimalDemonstrations(Eigen::Vector3d(1.0, 2.0, 0.5), 6, 30, 10, 8), params);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, PiirlStatus::kMaxEvaluations) << r.status_text;
  EXPECT_LE(r.evaluations, 2);
  EXPECT_TRUE(r.weights.allFinite());
}

GTEST_TEST(PiirlBootstrap, DeterministicForASeedAndShrinksWithMoreDemonstrations) {
  const Eigen::Vector3d w_true(1.0, 3.0, 1.5);
  PiirlParams params;
  params.l1_weight = 0.05;
  const auto few = LocallyOptimalDemonstrations(w_true, 77, 10, 15, 8);
  const auto many = LocallyOptimalDemonstrations(w_true, 78, 120, 15, 8);
  const PiirlBootstrapResult a = BootstrapPiirl(few, params, 16, 5);
  const PiirlBootstrapResult b = BootstrapPiirl(few, params, 16, 5);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_NE(BootstrapPiirl(few, params, 16, 6).weights, a.weights);
  ASSERT_EQ(a.weights.rows(), 16);
  ASSERT_EQ(a.weights.cols(), 3);
  EXPECT_EQ(a.num_converged, 16);
  for (const PiirlNormalization n : a.normalization) EXPECT_EQ(n, PiirlNormalization::kReference);
  const PiirlBootstrapResult big = BootstrapPiirl(many, params, 16, 5);
  for (int f = 1; f < 3; ++f) EXPECT_LT(big.stddev(f), a.stddev(f)) << "feature " << f;
  EXPECT_DOUBLE_EQ(big.stddev(0), 0.0);  // the reference is 1 in every replica
  // The pair rule's spread (pair_selection.h) of the two sensitivities' log ratio shrinks too.
  const auto spread_of = [](const PiirlBootstrapResult& r) {
    return MeasureLogRatioSpread(r.weights.col(1), r.weights.col(2), SpreadMeasure::kStandardDeviation);
  };
  EXPECT_LT(spread_of(big), spread_of(a));
  const Eigen::VectorXd ratios = WeightRatioReplicas(big, 1, 2);
  ASSERT_EQ(ratios.size(), 16);
  EXPECT_DOUBLE_EQ(ratios(3), big.weights(3, 1) / big.weights(3, 2));
  EXPECT_NEAR(ratios.array().log().mean(), std::log(2.0), 0.1);
}

GTEST_TEST(PiirlBootstrap, RatioOfAZeroWeightIsInfinite) {
  PiirlBootstrapResult r;
  r.weights = Eigen::MatrixXd::Ones(4, 2);
  r.weights.col(1).setZero();
  EXPECT_TRUE(std::isinf(WeightRatioReplicas(r, 0, 1)(0)));
}

GTEST_TEST(Piirl, RejectsBadDemonstrations) {
  const auto good = RandomInstance(1, 2, 3, 4, 3);
  PLIANT_EXPECT_INVALID_ARGUMENT(SolvePiirl({}), "no demonstrations");
  auto no_samples = good;
  no_samples[1].samples.clear();
  PLIANT_EXPECT_INVALID_ARGUMENT(SolvePiirl(no_samples), "demonstration 1 has no samples");
  auto short_sample = good;
  short_sample[1].samples[2] = Eigen::MatrixXd::Ones(3, 3);
  PLIANT_EXPECT_INVALID_ARGUMENT(SolvePiirl(short_sample), "demonstration 1 sample 2 is 3 × 3");
  auto narrow_sample = good;
  narrow_sample[0].samples[1] = Eigen::MatrixXd::Ones(4, 2);
  PLIANT_EXPECT_INVALID_ARGUMENT(SolvePiirl(narrow_sample), "demonstration 0 sample 1 is 4 × 2");
  auto other_width = good;
  other_width[1] = RandomInstance(2, 1, 3, 4, 5)[0];
  PLIANT_EXPECT_INVALID_ARGUMENT(SolvePiirl(other_width), "demonstration 1 has 5 feature columns");
  auto empty = good;
  empty[0].demo.resize(0, 3);
  PLIANT_EXPECT_INVALID_ARGUMENT(SolvePiirl(empty), "demonstration 0 has an empty feature matrix");
  auto nan_demo = good;
  nan_demo[1].demo(2, 1) = std::numeric_limits<double>::quiet_NaN();
  PLIANT_EXPECT_INVALID_ARGUMENT(SolvePiirl(nan_demo), "demonstration 1 feature (2, 1) is not finite");
  auto inf_sample = good;
  inf_sample[0].samples[2](3, 0) = std::numeric_limits<double>::infinity();
  PLIANT_EXPECT_INVALID_ARGUMENT(SolvePiirl(inf_sample), "demonstration 0 sample 2 feature (3, 0) is not finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(EvaluatePiirlObjective(nan_demo, Eigen::Vector3d::Ones(), 0.1), "not finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(BootstrapPiirl(no_samples, PiirlParams{}, 4, 1), "no samples");
}

GTEST_TEST(Piirl, RejectsBadParamsAndArguments) {
  const auto demos = RandomInstance(1, 2, 3, 4, 3);
  const auto solve_with = [&](auto edit) {
    PiirlParams p;
    edit(p);
    return SolvePiirl(demos, p);
  };
  PLIANT_EXPECT_INVALID_ARGUMENT(solve_with([](PiirlParams& p) { p.l1_weight = -0.1; }), "l1_weight");
  PLIANT_EXPECT_INVALID_ARGUMENT(solve_with([](PiirlParams& p) { p.l1_weight = std::nan(""); }), "l1_weight");
  PLIANT_EXPECT_INVALID_ARGUMENT(solve_with([](PiirlParams& p) { p.tolerance = 0.0; }), "tolerance");
  PLIANT_EXPECT_INVALID_ARGUMENT(solve_with([](PiirlParams& p) { p.tolerance = HUGE_VAL; }), "tolerance");
  PLIANT_EXPECT_INVALID_ARGUMENT(solve_with([](PiirlParams& p) { p.max_evaluations = 0; }), "max_evaluations");
  PLIANT_EXPECT_INVALID_ARGUMENT(solve_with([](PiirlParams& p) { p.reference_feature = -1; }), "reference_feature");
  PLIANT_EXPECT_INVALID_ARGUMENT(solve_with([](PiirlParams& p) { p.reference_feature = 3; }),
                                 "reference_feature 3 is not a column of 3");
  PLIANT_EXPECT_INVALID_ARGUMENT(solve_with([](PiirlParams& p) {
                                   p.nonnegative = {true, false};
                                 }),
                                 "nonnegative has 2 flags");
  PLIANT_EXPECT_INVALID_ARGUMENT(EvaluatePiirlObjective(demos, Eigen::Vector2d::Ones(), 0.1), "w has 2 entries");
  PLIANT_EXPECT_INVALID_ARGUMENT(EvaluatePiirlObjective(demos, Eigen::Vector3d(1, std::nan(""), 1), 0.1),
                                 "w is not finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(EvaluatePiirlObjective(demos, Eigen::Vector3d::Ones(), -1.0), "l1_weight");
  PLIANT_EXPECT_INVALID_ARGUMENT(BootstrapPiirl(demos, PiirlParams{}, 1, 1), "replicas must be >= 2, got 1");
  PiirlBootstrapResult r;
  r.weights = Eigen::MatrixXd::Ones(3, 2);
  PLIANT_EXPECT_INVALID_ARGUMENT(WeightRatioReplicas(r, 2, 0), "feature a = 2");
  PLIANT_EXPECT_INVALID_ARGUMENT(WeightRatioReplicas(r, 0, -1), "feature b = -1");
}

}  // namespace
}  // namespace pliant::learning
