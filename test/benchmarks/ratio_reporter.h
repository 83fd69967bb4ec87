// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A console reporter that also prints time ratios between benchmarks of the same run, so one
/// invocation gives "ours" and "peer" side by side (DESIGN.md §6: every speed claim is a ratio
/// measured in one run on this noisy shared machine).
#pragma once

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

namespace pliant::bench {

/// One ratio to print: time(numerator) / time(denominator), by benchmark function name.
struct RatioSpec {
  std::string label;        ///< Printed in front of the value.
  std::string numerator;    ///< Benchmark name (as registered).
  std::string denominator;  ///< Benchmark name (as registered).
};

/// Console output plus a ratio summary. Uses each benchmark's median aggregate when
/// repetitions were run, else the single run; compares CPU time (the benchmarks whose name
/// ends in "/real_time" report and compare wall time).
class RatioReporter final : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(std::vector<RatioSpec> ratios)
      : benchmark::ConsoleReporter(OO_Tabular), ratios_(std::move(ratios)) {}

  void ReportRuns(const std::vector<Run>& reports) override {
    benchmark::ConsoleReporter::ReportRuns(reports);
    for (const Run& run : reports) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool single = run.run_type == Run::RT_Iteration;
      if (!median && !single) continue;
      const bool real = run.run_name.time_type == "real_time";
      const double t = real ? run.GetAdjustedRealTime() : run.GetAdjustedCPUTime();
      Entry& e = times_[run.run_name.function_name];
      if (median) {
        e.median = t;
        e.has_median = true;
      } else {
        e.sum += t;
        e.count += 1;
      }
      e.unit = benchmark::GetTimeUnitString(run.time_unit);
    }
  }

  void Finalize() override {
    benchmark::ConsoleReporter::Finalize();
    std::printf("\n== ratios (median of repetitions if any; CPU time unless /real_time) ==\n");
    for (const RatioSpec& r : ratios_) {
      const auto n = times_.find(r.numerator), d = times_.find(r.denominator);
      if (n == times_.end() || d == times_.end()) {
        std::printf("%-48s  (not run)\n", r.label.c_str());
        continue;
      }
      const double tn = n->second.Value(), td = d->second.Value();
      std::printf("%-48s  %8.3f   (%.4g %s / %.4g %s)\n", r.label.c_str(), tn / td, tn, n->second.unit.c_str(), td,
                  d->second.unit.c_str());
    }
    std::fflush(stdout);
  }

 private:
  struct Entry {
    double median = 0.0, sum = 0.0;
    int count = 0;
    bool has_median = false;
    std::string unit;
    double Value() const { return has_median ? median : sum / count; }
  };
  std::vector<RatioSpec> ratios_;
  std::map<std::string, Entry> times_;
};

/// main() body: initialise, run with a RatioReporter, shut down. @returns the exit status.
inline int RunWithRatios(int argc, char** argv, std::vector<RatioSpec> ratios) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter(std::move(ratios));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace pliant::bench
