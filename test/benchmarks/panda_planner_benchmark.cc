// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// GradienT-RRT against stock T-RRT on the Panda soft-reach scenario
/// (data/scenarios/panda_soft_reach.cfg), side by side in one process: both on the T-RRT work
/// objective (ObjectiveKind::kWork), the same parameters (goal bias from the command line, OMPL's
/// defaults otherwise), runs interleaved (T-RRT run i, GradienT-RRT run i) so that machine noise
/// falls on both. Per planner: solved count, time quartiles, and quartiles of the path's work
/// cost and per-state deformation cost (EvaluatePath), plus the number of distinct paths
/// (so that "the same cost" is not one path found twice). Not a Google Benchmark: planning runs
/// are seconds long. docs/benchmarks.md has the figures.
///
/// Usage: panda_planner_benchmark [runs=30] [time_limit_s=20] [goal_bias=0.5]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/io/robot_scenario.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <pliant/app/robot_problem.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pliant;

namespace {

struct Runs {
  int solved = 0;
  std::vector<double> seconds, work, deformation;  // seconds of every run; costs of solved runs
  std::set<long long> distinct;                    // solved paths by rounded length
};

// The q-quantile (linear interpolation) of `v`; NaN if empty.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double x = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(x);
  return i + 1 < v.size() ? v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]) : v[i];
}

std::string Quartiles(const std::vector<double>& v, const char* format) {
  char buffer[160];
  const std::string f = std::string(format) + " [" + format + ", " + format + "]";
  std::snprintf(buffer, sizeof buffer, f.c_str(), Quantile(v, 0.5), Quantile(v, 0.25), Quantile(v, 0.75));
  return buffer;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::stoi(argv[1]) : 30;
  const double time_limit = argc > 2 ? std::stod(argv[2]) : 20.0;
  const std::string goal_bias = argc > 3 ? argv[3] : "0.5";
  const std::string urdf =
      std::string(PLIANT_SHARED_DATA_DIR) + "/example-robot-data/robots/panda_description/urdf/panda.urdf";
  if (!std::filesystem::exists(urdf)) {
    std::printf("skipped: %s not found (set PLIANT_SHARED_DATA_DIR)\n", urdf.c_str());
    return 0;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);  // one seed for the process: the run sequence is reproducible as a whole
  const io::RobotScenario scenario =
      io::LoadRobotScenario(std::string(PLIANT_SOURCE_DATA_DIR) + "/scenarios/panda_soft_reach.cfg",
                            {"pliant.robot:data_dir=" + std::string(PLIANT_SHARED_DATA_DIR)});
  app::ProblemOptions options;
  options.objective = ompl_bridge::ObjectiveKind::kWork;
  const app::RobotProblem problem = app::MakeRobotProblem(scenario, options);
  const std::vector<std::string> planners{"trrt", "gradienttrrt"};
  std::map<std::string, Runs> results;
  for (int run = 0; run < runs; ++run) {
    for (const std::string& name : planners) {
      og::SimpleSetup& setup = *problem.setup;
      setup.clear();
      std::map<std::string, std::string> params = {{"goal_bias", goal_bias}};
      if (name == "gradienttrrt") params["push"] = "every";  // the variant docs/benchmarks.md's figures used
      setup.setPlanner(ompl_bridge::PlannerRegistry::Default().Allocate(name, setup.getSpaceInformation(), params));
      const ob::PlannerStatus status = setup.solve(time_limit);
      Runs& r = results[name];
      r.seconds.push_back(setup.getLastPlanComputationTime());
      if (status != ob::PlannerStatus::EXACT_SOLUTION) continue;
      const og::PathGeometric& path = setup.getSolutionPath();
      const ompl_bridge::PathReport report = app::EvaluatePath(problem, path);
      if (!report.feasible) {
        std::printf("run %d %s: the returned path is not valid when re-checked\n", run, name.c_str());
        continue;
      }
      ++r.solved;
      r.work.push_back(path.cost(setup.getOptimizationObjective()).value());
      r.deformation.push_back(report.deformation_cost_per_state);
      r.distinct.insert(std::llround(report.length * 1e6));
    }
    std::fprintf(stderr, "\r%d/%d runs", run + 1, runs);
  }
  std::fprintf(stderr, "\n");
  std::printf("panda_soft_reach, objective work, goal_bias %s, %d runs per planner, %.0f s limit\n",
              goal_bias.c_str(), runs, time_limit);
  std::printf("| planner | solved | time s, median [q1, q3] | work cost | deformation cost (per state) | distinct paths |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  for (const std::string& name : planners) {
    const Runs& r = results[name];
    std::printf("| %s | %d/%d | %s | %s | %s | %zu |\n", name.c_str(), r.solved, runs,
                Quartiles(r.seconds, "%.3f").c_str(), Quartiles(r.work, "%.4g").c_str(),
                Quartiles(r.deformation, "%.4g").c_str(), r.distinct.size());
  }
  return 0;
}
