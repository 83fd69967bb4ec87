// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Interleaved timing of several implementations of one query over the same poses, for ratios
/// that survive a noisy shared machine: the contenders alternate in blocks of poses, each
/// block is timed on the thread's CPU clock, and the ratio is the median over blocks of
/// time(contender) / time(reference).
#pragma once

#include <algorithm>
#include <ctime>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Geometry>

#include "bench_stats.h"  // ThreadCpuNanoseconds

namespace pliant::bench {

/// One implementation under test: a name (counter prefix) and a pose query.
struct Contender {
  std::string name;                                       ///< Counter prefix.
  std::function<double(const Eigen::Isometry3d&)> query;  ///< Result is fed to DoNotOptimize.
};

/// Benchmark body. Each iteration runs every contender over the next `block` poses (cycling
/// through `poses`), in turn. Counters: `<name>_ns` = mean CPU ns per query over the whole
/// run, and for each (i, j) in `ratio_pairs` `<name i>/<name j>` = median over blocks of
/// time(i) / time(j).
inline void RunPaired(benchmark::State& state, const std::vector<Eigen::Isometry3d>& poses,
                      const std::vector<Contender>& contenders, const std::vector<std::pair<int, int>>& ratio_pairs,
                      int block) {
  const std::size_t m = contenders.size();
  std::vector<double> total(m, 0.0), elapsed(m, 0.0);
  std::vector<std::vector<double>> ratios(ratio_pairs.size());
  std::size_t start = 0;
  std::int64_t queries = 0;
  for (auto _ : state) {
    for (std::size_t c = 0; c < m; ++c) {
      const double t0 = ThreadCpuNanoseconds();
      for (int k = 0; k < block; ++k) {
        const double r = contenders[c].query(poses[(start + static_cast<std::size_t>(k)) % poses.size()]);
        benchmark::DoNotOptimize(r);
      }
      elapsed[c] = ThreadCpuNanoseconds() - t0;
      total[c] += elapsed[c];
    }
    for (std::size_t p = 0; p < ratio_pairs.size(); ++p)
      ratios[p].push_back(elapsed[static_cast<std::size_t>(ratio_pairs[p].first)] /
                          elapsed[static_cast<std::size_t>(ratio_pairs[p].second)]);
    start = (start + static_cast<std::size_t>(block)) % poses.size();
    queries += block;
  }
  for (std::size_t c = 0; c < m; ++c)
    state.counters[contenders[c].name + "_ns"] = total[c] / static_cast<double>(queries);
  for (std::size_t p = 0; p < ratio_pairs.size(); ++p) {
    std::vector<double>& r = ratios[p];
    std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
    state.counters[contenders[static_cast<std::size_t>(ratio_pairs[p].first)].name + "/" +
                   contenders[static_cast<std::size_t>(ratio_pairs[p].second)].name] = r[r.size() / 2];
  }
}

}  // namespace pliant::bench
