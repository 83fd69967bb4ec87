// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The full 101-weight Pareto sweep (p = 0:0.01:1) of the lattice A* on the low-resolution
/// triple wall (Phillips-Grafflin 2017, Algorithm 1; research notes §1.10, §7.1): total time,
/// expansions and evaluated states per second; the sweep paired with the same 101 bare
/// DeformationAStar::Plan calls, so the sweep's own work (path classes, front) shows as a
/// ratio; and the passage map alone, built once per sweep. Rates are per CPU second of the benchmark thread
/// (Google Benchmark's default), which is what a shared, overloaded VM can still measure.
#include <algorithm>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include <pliant/planning/pareto_sweep.h>
#include <support/test_scenes.h>

#include "paired_timer.h"

namespace pliant::bench {
namespace {

const planning::LatticeState kStart{grid::GridIndex(24, 6, 24), 0}, kGoal{grid::GridIndex(6, 60, 24), 0};

std::shared_ptr<const deform::DeformationCostModel> TripleWallModel() {
  static const auto model = [] {
    const test::TestScene scene = test::TripleWall(1);
    return std::make_shared<const deform::DeformationCostModel>(scene.environment, scene.body);
  }();
  return model;
}

// The 101 weights 0, 0.01, ..., 1 of `pliant pareto`'s default sweep.
std::vector<double> Weights101() {
  std::vector<double> w;
  for (int i = 0; i <= 100; ++i) w.push_back(i / 100.0);
  return w;
}

void SetCounters(benchmark::State& state, std::int64_t expansions, std::int64_t evaluated) {
  const auto n = static_cast<double>(state.iterations());
  state.counters["expansions"] = benchmark::Counter(static_cast<double>(expansions) / n);
  state.counters["expanded_per_s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["evaluated_per_s"] = benchmark::Counter(static_cast<double>(evaluated), benchmark::Counter::kIsRate);
}

void BM_TripleWallSweep101(benchmark::State& state) {
  planning::ParetoSweepParams params;
  params.pareto_weights = Weights101();
  std::int64_t expansions = 0, evaluated = 0;
  std::size_t classes = 0;
  for (auto _ : state) {
    const planning::ParetoSweepResult r = planning::RunParetoSweep(TripleWallModel(), kStart, kGoal, params);
    expansions += r.total_expansions;
    evaluated += r.total_evaluated_states;
    classes = r.classes.size();
    benchmark::DoNotOptimize(r.front.data());
  }
  SetCounters(state, expansions, evaluated);
  state.counters["classes"] = static_cast<double>(classes);
}
BENCHMARK(BM_TripleWallSweep101)->Unit(benchmark::kSecond)->Iterations(1);

// Paired: each iteration runs the 101 bare Plan calls and then the sweep, each timed on the
// thread's CPU clock; `sweep/bare` is the median over iterations of the two times' ratio.
void BM_PairedSweepOverBareAStar(benchmark::State& state) {
  planning::ParetoSweepParams params;
  params.pareto_weights = Weights101();
  std::vector<double> ratios;
  double bare_total = 0.0, sweep_total = 0.0;
  for (auto _ : state) {
    double t0 = ThreadCpuNanoseconds();
    for (double p : params.pareto_weights) {
      planning::DeformationAStarParams astar;
      astar.pareto_weight = p;
      const planning::DeformationAStarResult r = planning::DeformationAStar(TripleWallModel(), astar).Plan(kStart, kGoal);
      benchmark::DoNotOptimize(r.path.data());
    }
    const double bare = ThreadCpuNanoseconds() - t0;
    t0 = ThreadCpuNanoseconds();
    const planning::ParetoSweepResult r = planning::RunParetoSweep(TripleWallModel(), kStart, kGoal, params);
    benchmark::DoNotOptimize(r.front.data());
    const double sweep = ThreadCpuNanoseconds() - t0;
    ratios.push_back(sweep / bare);
    bare_total += bare;
    sweep_total += sweep;
  }
  std::sort(ratios.begin(), ratios.end());
  const auto n = static_cast<double>(state.iterations());
  state.counters["bare_cpu_s"] = 1e-9 * bare_total / n;
  state.counters["sweep_cpu_s"] = 1e-9 * sweep_total / n;
  state.counters["sweep/bare"] = ratios[ratios.size() / 2];
}
BENCHMARK(BM_PairedSweepOverBareAStar)->Unit(benchmark::kSecond)->Iterations(5);

void BM_TripleWallPassageMap(benchmark::State& state) {
  for (auto _ : state) {
    const planning::PassageMap map(TripleWallModel()->environment());
    benchmark::DoNotOptimize(map.regions().data());
  }
}
BENCHMARK(BM_TripleWallPassageMap)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pliant::bench

BENCHMARK_MAIN();
