// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// PIIRL's learning time per update (learning/piirl.h, Kalakrishnan et al., ICRA 2013): one
/// SolvePiirl on 12 demonstrations × 20 samples × 40 steps × 7 features (the six-object scene's
/// length + 6 objects), and a 20-replica BootstrapPiirl of the same data.
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include <pliant/core/random.h>
#include <pliant/learning/piirl.h>
#include <pliant/learning/piirl_bootstrap.h>

namespace pliant::bench {
namespace {

constexpr int kDemos = 12, kSamples = 20, kSteps = 40, kFeatures = 7;

/// Demonstrations locally optimal under w = (1, 1, 2, 3, 4, 5, 6): every sample perturbs each
/// step along the level set of wᵀφ (first order) and uphill (second order).
std::vector<learning::PiirlDemonstration> Problem() {
  core::Rng rng(2013);
  Eigen::VectorXd w(kFeatures);
  w << 1, 1, 2, 3, 4, 5, 6;
  std::vector<learning::PiirlDemonstration> demos(kDemos);
  for (learning::PiirlDemonstration& d : demos) {
    d.demo.resize(kSteps, kFeatures);
    for (int t = 0; t < kSteps; ++t)
      for (int f = 0; f < kFeatures; ++f) d.demo(t, f) = rng.Uniform(0.0, 2.0);
    for (int k = 0; k < kSamples; ++k) {
      Eigen::MatrixXd s = d.demo;
      for (int t = 0; t < kSteps; ++t) {
        Eigen::VectorXd u(kFeatures);
        for (int f = 0; f < kFeatures; ++f) u(f) = rng.Normal(0.0, 1.0);
        const Eigen::VectorXd level = u - w * (w.dot(u) / w.squaredNorm());
        s.row(t) += (0.3 * level + 0.03 * u.squaredNorm() * w / w.norm()).transpose();
      }
      d.samples.push_back(std::move(s));
    }
  }
  return demos;
}

void BM_PiirlSolve(benchmark::State& state) {
  const auto demos = Problem();
  int evaluations = 0;
  for (auto _ : state) {
    const learning::PiirlResult r = learning::SolvePiirl(demos);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.weights.data());
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_PiirlSolve)->Unit(benchmark::kMillisecond);

void BM_PiirlBootstrap20(benchmark::State& state) {
  const auto demos = Problem();
  for (auto _ : state) {
    const learning::PiirlBootstrapResult r = learning::BootstrapPiirl(demos, learning::PiirlParams{}, 20, 1);
    benchmark::DoNotOptimize(r.weights.data());
  }
}
BENCHMARK(BM_PiirlBootstrap20)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pliant::bench

BENCHMARK_MAIN();
