// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Small statistics and clocks shared by the benchmarks' own mains (the plain benchmarks do not
/// link Google Benchmark): the thread's CPU clock, the median and an interpolated quantile.
#pragma once

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <vector>

namespace pliant::bench {

/// Thread CPU time, nanoseconds (excludes time while descheduled by other processes).
inline double ThreadCpuNanoseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

/// The upper median (v[n/2] of the sorted values); 0 for no values.
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

/// Quantile q ∈ [0, 1] by linear interpolation between order statistics; NaN for no values.
/// Where a neighbour is infinite the nearer order statistic is returned (inf − inf is NaN).
inline double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double at = q * (static_cast<double>(v.size()) - 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  const double f = at - static_cast<double>(lo);
  if (!std::isfinite(v[lo]) || !std::isfinite(v[hi])) return v[f < 0.5 ? lo : hi];
  return v[lo] + f * (v[hi] - v[lo]);
}

}  // namespace pliant::bench
