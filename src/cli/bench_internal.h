// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Pieces shared by `pliant bench` (the parent, bench_command.cc) and `pliant bench-run` (one
/// run in its own process, bench_run_command.cc).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include <ompl/base/Planner.h>

#include <pliant/app/robot_problem.h>
#include <pliant/app/scenario_problem.h>
#include <pliant/io/benchmark_config.h>

namespace pliant::cli {

/// What a benchmark plans: a rigid body among boxes and meshes, or a URDF arm (a robot scenario).
using BenchProblem = std::variant<app::DeformationProblem, app::RobotProblem>;

/// One planner config of a benchmark, built and set up: its problem and its planner.
struct BenchPlanner {
  BenchProblem problem;                       ///< Scenario with the config's `problem.*` context.
  ompl::base::PlannerPtr planner;             ///< Allocated, parameters set, alias applied, set up.
  std::string log_name;                       ///< "geometric_" + planner name, as OMPL's Benchmark.
  std::map<std::string, std::string> common;  ///< Planner + SpaceInformation params, objective.

  /// The problem's SimpleSetup (planner installed).
  ompl::geometric::SimpleSetup& setup() const {
    return *std::visit([](const auto& p) { return p.setup; }, problem);
  }
  /// The objective the problem installed.
  ompl_bridge::ObjectiveKind objective() const {
    return std::visit([](const auto& p) { return p.objective; }, problem);
  }
  /// app::EvaluatePath of the problem.
  ompl_bridge::PathReport Evaluate(const ompl::geometric::PathGeometric& path) const {
    return std::visit([&](const auto& p) { return app::EvaluatePath(p, path); }, problem);
  }
};

/// The registry's planner names (the `[planner]` keys a config may use).
std::vector<std::string> BenchPlannerNames();

/// Builds planner config `index` of `config`: the scenario problem with the config's context
/// and the benchmark's objective, then the planner with its parameters, then setup().
/// @throws io::ConfigError naming the file and line of the offending planner or parameter.
BenchPlanner MakeBenchPlanner(const io::BenchmarkConfig& config, std::size_t index);

/// Exit code of `pliant bench-run` when the run failed before or while solving (an error
/// object is still printed).
inline constexpr int kBenchRunFailed = 3;

}  // namespace pliant::cli
