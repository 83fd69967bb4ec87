// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of robot_plan.h.
#include "robot_plan.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include <pliant/io/robot_scenario.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <pliant/ompl_bridge/robot_problem.h>

#include "cli_support.h"
#include "scene_drawing.h"

namespace og = ompl::geometric;

namespace pliant::cli {
namespace {

constexpr std::size_t kDrawnStates = 6;

// Link outlines (world-frame points of every link body) at ~kDrawnStates samples, and the trace
// of the last link's origin through every sample.
void DrawArm(const ompl_bridge::RobotProblem& problem, const ompl_bridge::RobotPathReport& report,
             std::vector<std::vector<Eigen::Vector3d>>* outlines_W, std::vector<Eigen::Vector3d>* trace_W) {
  const model::KinematicTree& tree = *problem.tree;
  model::KinematicData data(tree);
  const std::size_t n = report.configurations.size();
  const std::size_t stride = std::max<std::size_t>(1, (n + kDrawnStates - 2) / (kDrawnStates - 1));
  for (std::size_t k = 0; k < n; ++k) {
    model::ForwardKinematics(tree, report.configurations[k], &data);
    trace_W->push_back(data.X_WL.back().translation());
    if (k % stride != 0 && k + 1 != n) continue;
    for (int l = 0; l < tree.num_links(); ++l) {
      const deform::DeformationCostModel* m = problem.model->link_model(l);
      if (m == nullptr) continue;
      outlines_W->emplace_back();
      for (int i = 0; i < m->body().size(); ++i)
        outlines_W->back().push_back(data.X_WL[static_cast<std::size_t>(l)] * m->body().point(i));
    }
  }
}

}  // namespace

int RunRobotPlan(const PlanOptions& options, const std::string& scenario_path) {
  const io::RobotScenario scenario = io::LoadRobotScenario(scenario_path, options.defines);
  ompl_bridge::ProblemOptions problem_options;
  problem_options.objective = ompl_bridge::ParseObjectiveKind(options.objective);
  problem_options.planner_name = options.planner;
  problem_options.p = options.p;
  PLIANT_THROW_UNLESS(std::isfinite(options.time) && options.time > 0.0,
                      "--time must be finite and > 0, got " << options.time);
  const ompl_bridge::RobotProblem problem = ompl_bridge::MakeRobotProblem(scenario, problem_options);
  og::SimpleSetup& setup = *problem.setup;
  const auto planner = ompl_bridge::PlannerRegistry::Default().Allocate(options.planner, setup.getSpaceInformation(),
                                                                        ParseKeyValues(options.params, "--param"));
  setup.setPlanner(planner);
  setup.setup();

  const auto t0 = std::chrono::steady_clock::now();
  const ompl::base::PlannerStatus status = setup.solve(options.time);
  const double time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool solved = static_cast<bool>(status) && setup.haveSolutionPath();
  const bool exact = solved && setup.haveExactSolutionPath();
  ompl_bridge::RobotPathReport report;
  if (solved) report = ompl_bridge::EvaluateRobotPath(problem, setup.getSolutionPath());

  nlohmann::json result;
  result["scenario"] = scenario.name;
  result["scenario_file"] = scenario_path;
  result["robot"] = problem.tree->name();
  result["planner"] = planner->getName();
  result["objective"] = ompl_bridge::ToString(problem.objective);
  result["seed"] = options.seed;
  result["status"] = status.asString();
  result["solved"] = solved;
  result["exact"] = exact;
  result["time_s"] = time_s;
  result["length"] = solved ? nlohmann::json(report.length) : nlohmann::json(nullptr);
  result["deformation_cost_per_state"] = solved ? nlohmann::json(report.deformation_cost) : nlohmann::json(nullptr);
  result["max_state_cost"] = solved ? nlohmann::json(report.max_state_cost) : nlohmann::json(nullptr);
  result["path_feasible"] = solved ? nlohmann::json(report.feasible) : nlohmann::json(nullptr);
  result["states"] = report.states;

  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    const std::filesystem::path dir(options.out_dir);
    const std::string title =
        scenario.name + " — " + planner->getName() + (solved ? (exact ? ", solved" : ", approximate") : ", not solved");
    if (solved)
      WriteFileAtomically((dir / "path.csv").string(), [&](std::ostream& out) {
        out << "index" << std::setprecision(9);
        for (int k = 0; k < problem.tree->num_positions(); ++k) out << ",q" << k;
        out << '\n';
        const og::PathGeometric& path = setup.getSolutionPath();
        for (std::size_t i = 0; i < path.getStateCount(); ++i) {
          out << i;
          const Eigen::VectorXd q = problem.map->ToConfiguration(path.getState(i));
          for (int k = 0; k < q.size(); ++k) out << ',' << q[k];
          out << '\n';
        }
      });
    std::vector<std::vector<Eigen::Vector3d>> outlines_W;
    std::vector<Eigen::Vector3d> trace_W;
    DrawArm(problem, report, &outlines_W, &trace_W);
    const deform::DeformationCostModel* any = nullptr;
    for (int l = 0; l < problem.tree->num_links() && any == nullptr; ++l) any = problem.model->link_model(l);
    WriteFileAtomically((dir / "scene.svg").string(), [&](std::ostream& out) {
      WriteSceneSvgOutlines(any->environment(), outlines_W, trace_W, title, out);
    });
    result["out_dir"] = options.out_dir;
  }

  if (options.json) {
    std::cout << result.dump() << std::endl;
  } else {
    std::cout << "scenario   " << scenario.name << " (" << scenario_path << "), robot " << problem.tree->name()
              << "\nplanner    " << planner->getName() << ", objective " << result["objective"].get<std::string>()
              << ", seed " << options.seed << "\nresult     "
              << (solved ? (exact ? "solved" : "approximate solution") : "not solved") << " in " << FormatNumber(time_s)
              << " s (" << status.asString() << ")\n";
    if (solved)
      std::cout << "path       " << report.states << " states, length " << FormatNumber(report.length)
                << ", deformation cost " << FormatNumber(report.deformation_cost) << " (per state), max state cost "
                << FormatNumber(report.max_state_cost) << (report.feasible ? "" : ", RE-VALIDATION FAILED") << "\n";
    if (!options.out_dir.empty()) std::cout << "wrote      " << options.out_dir << "/{path.csv,scene.svg}\n";
  }
  return exact ? 0 : 2;
}

}  // namespace pliant::cli
