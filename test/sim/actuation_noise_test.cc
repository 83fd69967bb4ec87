// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The actuation noise models draw what their formulas say: bounds, means, variances of the
/// truncated normal, the thesis' low-speed floor, and the binned model's uniform choice within a
/// bin (chi-square); zero noise draws nothing.
#include <pliant/sim/actuation_noise.h>

#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include <support/expect_throws_message.h>

namespace pliant::sim {
namespace {

constexpr int kDraws = 200000;

// Variance of a normal (0, σ) truncated to [−1, 1]: σ²·(1 − 2a·φ(a) / (2Φ(a) − 1)), a = 1/σ.
double TruncatedNormalVariance(double sigma) {
  const double a = 1.0 / sigma;
  const double phi = std::exp(-0.5 * a * a) / std::sqrt(2.0 * M_PI);
  const double mass = std::erf(a / std::sqrt(2.0));  // 2Φ(a) − 1
  return sigma * sigma * (1.0 - 2.0 * a * phi / mass);
}

struct Moments {
  double mean = 0.0, variance = 0.0, min = INFINITY, max = -INFINITY;
};

Moments Draw(const ActuationNoise& noise, double v, double v_max, std::uint64_t seed) {
  core::Rng rng(seed);
  double sum = 0.0, sum2 = 0.0;
  Moments m;
  for (int i = 0; i < kDraws; ++i) {
    const double x = PerturbVelocity(noise, v, v_max, rng) - v;
    sum += x;
    sum2 += x * x;
    m.min = std::min(m.min, x);
    m.max = std::max(m.max, x);
  }
  m.mean = sum / kDraws;
  m.variance = sum2 / kDraws - m.mean * m.mean;
  return m;
}

TEST(ActuationNoise, NoNoiseReturnsTheCommandAndDrawsNothing) {
  core::Rng a(7), b(7);
  EXPECT_EQ(PerturbVelocity(NoActuationNoise{}, 0.37, 1.0, a), 0.37);
  EXPECT_EQ(a.NextSeed(), b.NextSeed());
  EXPECT_EQ(NoiseName(NoActuationNoise{}), "none");
}

TEST(ActuationNoise, AdditiveIsATruncatedNormalTimesTheBound) {
  for (const double sigma : {0.25, 0.5, 2.0}) {
    SCOPED_TRACE(sigma);
    const double bound = 0.125;
    const Moments m = Draw(AdditiveNoise{sigma, bound}, 0.6, 1.0, 11);
    const double var = bound * bound * TruncatedNormalVariance(sigma);
    EXPECT_LE(m.max, bound);
    EXPECT_GE(m.min, -bound);
    EXPECT_NEAR(m.mean, 0.0, 5.0 * std::sqrt(var / kDraws));
    EXPECT_NEAR(m.variance, var, 0.02 * var);
    // The draws reach close to the bound when σ is not small.
    if (sigma >= 0.5) {
      EXPECT_GT(m.max, 0.95 * bound);
    }
  }
}

TEST(ActuationNoise, ProportionalScalesWithTheSpeed) {
  const ProportionalNoise noise{0.5, 0.2};
  const Moments fast = Draw(noise, -0.8, 1.0, 3);
  EXPECT_LE(std::max(-fast.min, fast.max), 0.2 * 0.8 + 1e-15);
  EXPECT_NEAR(fast.variance, 0.16 * 0.16 * TruncatedNormalVariance(0.5), 0.02 * 0.16 * 0.16 * TruncatedNormalVariance(0.5));
  const Moments still = Draw(noise, 0.0, 1.0, 3);
  EXPECT_EQ(still.min, 0.0);
  EXPECT_EQ(still.max, 0.0);
}

TEST(ActuationNoise, ThesisModelHasAFloorAtLowSpeed) {
  const ThesisNoise noise{0.5, 0.1, 0.05};  // floor 0.05·v_max = 0.1 for v_max 2
  const Moments still = Draw(noise, 0.0, 2.0, 5);
  EXPECT_NEAR(still.variance, 0.01 * TruncatedNormalVariance(0.5), 0.02 * 0.01 * TruncatedNormalVariance(0.5));
  EXPECT_LE(still.max, 0.1);
  const Moments fast = Draw(noise, 1.8, 2.0, 5);  // 0.1·1.8 = 0.18 > floor
  EXPECT_NEAR(fast.variance, 0.18 * 0.18 * TruncatedNormalVariance(0.5), 0.02 * 0.18 * 0.18 * TruncatedNormalVariance(0.5));
  EXPECT_LE(fast.max, 0.18 + 1e-15);
}

TEST(ActuationNoise, BinnedDrawsUniformlyFromTheCommandsBin) {
  // Two bins over commanded [0, 1]: errors {−0.1, 0, 0.1} below 0.5, {0.2, 0.3} above.
  const BinnedNoise noise({{0.0, -0.1}, {0.2, 0.2}, {0.4, 0.5}, {0.6, 0.8}, {1.0, 1.3}}, 2);
  EXPECT_EQ(noise.Bin(0.1), 0);
  EXPECT_EQ(noise.Bin(0.9), 1);
  EXPECT_EQ(noise.Bin(-5.0), 0);  // outside the samples' range: the nearest bin
  EXPECT_EQ(noise.Bin(5.0), 1);
  core::Rng rng(9);
  std::map<double, int> counts;
  const int n = 30000;
  for (int i = 0; i < n; ++i) ++counts[std::round(1000.0 * (PerturbVelocity(noise, 0.3, 1.0, rng) - 0.3)) / 1000.0];
  ASSERT_EQ(counts.size(), 3u);
  double chi2 = 0.0;
  for (const auto& [error, count] : counts) {
    EXPECT_TRUE(error == -0.1 || error == 0.0 || error == 0.1) << error;
    chi2 += (count - n / 3.0) * (count - n / 3.0) / (n / 3.0);
  }
  EXPECT_LT(chi2, 13.8);  // chi-square, 2 degrees of freedom, p = 0.001
  counts.clear();
  for (int i = 0; i < 1000; ++i) ++counts[std::round(1000.0 * (PerturbVelocity(noise, 0.7, 1.0, rng) - 0.7)) / 1000.0];
  ASSERT_EQ(counts.size(), 2u);
  EXPECT_EQ(counts.begin()->first, 0.2);
}

TEST(ActuationNoise, SameSeedSameDraws) {
  const ActuationNoise noise = ThesisNoise{0.5, 0.1, 0.02};
  core::Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(PerturbVelocity(noise, 0.5, 1.0, a), PerturbVelocity(noise, 0.5, 1.0, b));
}

TEST(ActuationNoise, BadParametersAreClearErrors) {
  PLIANT_EXPECT_INVALID_ARGUMENT(Validate(AdditiveNoise{0.0, 0.1}), "additive noise: stddev must be in (0, 100], got 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(Validate(AdditiveNoise{0.5, -1.0}), "bound must be finite and >= 0, got -1");
  PLIANT_EXPECT_INVALID_ARGUMENT(Validate(ProportionalNoise{NAN, 0.1}), "proportional noise: stddev");
  PLIANT_EXPECT_INVALID_ARGUMENT(Validate(ThesisNoise{0.5, 0.1, INFINITY}), "k_min must be finite and >= 0, got inf");
  PLIANT_EXPECT_INVALID_ARGUMENT(BinnedNoise({}, 3), "BinnedNoise: no samples");
  PLIANT_EXPECT_INVALID_ARGUMENT(BinnedNoise({{0.0, 0.0}}, 0), "bins must be >= 1, got 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(BinnedNoise({{0.0, 0.0}, {NAN, 1.0}}, 1), "sample 1 is not finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(BinnedNoise({{0.0, 0.0}, {1.0, 1.0}}, 3), "bin 1 of 3 (commanded velocity in [0.333333, 0.666667)) has no samples");
  PLIANT_EXPECT_INVALID_ARGUMENT(BinnedNoise({{0.5, 0.4}, {0.5, 0.6}}, 4), "every sample commands 0.5");
  EXPECT_NO_THROW(Validate(BinnedNoise({{0.5, 0.4}, {0.5, 0.6}}, 1)));
}

}  // namespace
}  // namespace pliant::sim
