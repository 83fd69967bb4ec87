// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of robot_plan.h.
#include "robot_plan.h"

#include <filesystem>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include <pliant/app/robot_problem.h>
#include <pliant/core/error.h>
#include <pliant/io/robot_scenario.h>

#include "cli_support.h"
#include "plan_run.h"
#include "scene_drawing.h"

namespace og = ompl::geometric;

namespace pliant::cli {
namespace {

constexpr std::size_t kDrawnStates = 6;

// Link outlines (world-frame points of every link body) at ~kDrawnStates samples, and the trace
// of the last link's origin through every sample.
void DrawArm(const app::RobotProblem& problem, const ompl_bridge::PathReport& report,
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

// A link's cost model (each holds the environment grid), or nullptr for an arm without bodies.
const deform::DeformationCostModel* AnyLinkModel(const app::RobotProblem& problem) {
  for (int l = 0; l < problem.tree->num_links(); ++l)
    if (const deform::DeformationCostModel* m = problem.model->link_model(l)) return m;
  return nullptr;
}

// One joint configuration per path state.
void WritePathCsv(const app::RobotProblem& problem, const og::PathGeometric& path, std::ostream& out) {
  out << "index" << std::setprecision(9);
  for (int k = 0; k < problem.tree->num_positions(); ++k) out << ",q" << k;
  out << '\n';
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    out << i;
    const Eigen::VectorXd q = problem.map->ToConfiguration(path.getState(i));
    for (int k = 0; k < q.size(); ++k) out << ',' << q[k];
    out << '\n';
  }
}

// path.csv (if solved) and scene.svg into `out_dir`.
void WriteOutputs(const app::RobotProblem& problem, og::SimpleSetup& setup, const PlanRun& run,
                  const std::string& title, const std::string& out_dir) {
  std::vector<std::vector<Eigen::Vector3d>> outlines_W;
  std::vector<Eigen::Vector3d> trace_W;
  DrawArm(problem, run.report, &outlines_W, &trace_W);
  WritePlanFiles(out_dir, run, [&](std::ostream& out) { WritePathCsv(problem, setup.getSolutionPath(), out); },
                 {{"scene.svg", [&](std::ostream& out) {
                     WriteSceneSvgOutlines(AnyLinkModel(problem)->environment(), outlines_W, trace_W, title, out);
                   }}});
}

}  // namespace

int RunRobotPlan(const PlanOptions& options, const std::string& scenario_path) {
  const io::RobotScenario scenario = io::LoadRobotScenario(scenario_path, options.defines);
  const app::RobotProblem problem = app::MakeRobotProblem(scenario, ToProblemOptions(options));
  if (!options.out_dir.empty() && AnyLinkModel(problem) == nullptr)  // checked before planning
    throw ArgumentError("--out: robot '" + problem.tree->name() + "' of " + scenario_path +
                        " has no link with collision geometry, so there is no scene to draw");
  og::SimpleSetup& setup = *problem.setup;
  PlanRun run = SolvePlan(setup, options);
  if (run.solved) run.report = app::EvaluatePath(problem, setup.getSolutionPath());

  nlohmann::json result = ToJson(run, ompl_bridge::ToString(problem.objective), options);
  result["scenario"] = scenario.name;
  result["scenario_file"] = scenario_path;
  result["robot"] = problem.tree->name();
  if (!options.out_dir.empty()) {
    WriteOutputs(problem, setup, run, PlanTitle(scenario.name, run), options.out_dir);
    result["out_dir"] = options.out_dir;
  }

  if (options.json) {
    std::cout << result.dump() << std::endl;
    return ExitCode(run);
  }
  std::cout << "scenario   " << scenario.name << " (" << scenario_path << "), robot " << problem.tree->name()
            << "\nplanner    " << run.planner->getName() << ", objective " << result["objective"].get<std::string>()
            << ", seed " << options.seed << "\n";
  PrintResult(run, std::cout);
  if (!options.out_dir.empty()) std::cout << "wrote      " << options.out_dir << "/{path.csv,scene.svg}\n";
  return ExitCode(run);
}

}  // namespace pliant::cli
