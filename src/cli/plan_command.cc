// SPDX-License-Identifier: BSD-3-Clause
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>
#include <pliant/ompl_bridge/deformation_motion_validator.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <pliant/ompl_bridge/scenario_problem.h>

#include "cli_support.h"
#include "commands.h"
#include "robot_plan.h"
#include "scene_drawing.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pliant::cli {
namespace {

deform::PathCostVariant ParseVariant(const std::string& name) {
  if (name == "swept") return deform::PathCostVariant::kSweptOnce;
  if (name == "per_state") return deform::PathCostVariant::kPerState;
  throw ArgumentError("--variant must be swept or per_state, got '" + name + "'");
}

void WritePathCsv(const ompl_bridge::DeformationProblem& problem, const og::PathGeometric& path, std::ostream& out) {
  out << "index,x,y,z,qw,qx,qy,qz,state_cost,feasible,cumulative_length\n" << std::setprecision(9);
  double length = 0.0;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    if (i > 0) length += problem.setup->getSpaceInformation()->distance(path.getState(i - 1), path.getState(i));
    const Eigen::Isometry3d X = problem.map.ToPose(path.getState(i));
    const Eigen::Quaterniond q(X.linear());
    const deform::StateCost c = problem.model->EvaluateState(X);
    out << i << ',' << X.translation().x() << ',' << X.translation().y() << ',' << X.translation().z() << ','
        << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z() << ',' << c.cost << ',' << (c.feasible ? 1 : 0)
        << ',' << length << '\n';
  }
}

}  // namespace

int RunPlan(const PlanOptions& options, const std::string& argv0) {
  // OMPL 1.5.2 honours the seed only before its first RNG exists: seed before building anything.
  ompl::RNG::setSeed(options.seed);
  RouteOmplLogToStderr(options.verbose);
  const std::string scenario_path =
      options.scenario.empty() ? FindBundledScenario(kDefaultScenario, argv0) : options.scenario;
  if (io::IsRobotScenario(scenario_path)) return RunRobotPlan(options, scenario_path);  // [pliant.robot]
  const io::Scenario scenario = io::LoadOmplAppProblem(scenario_path, options.defines);  // [benchmark] ignored

  ompl_bridge::ProblemOptions problem_options;
  problem_options.objective = ompl_bridge::ParseObjectiveKind(options.objective);
  problem_options.planner_name = options.planner;
  problem_options.p = options.p;
  problem_options.variant = ParseVariant(options.variant);
  PLIANT_THROW_UNLESS(std::isfinite(options.time) && options.time > 0.0,
                      "--time must be finite and > 0, got " << options.time);
  const ompl_bridge::DeformationProblem problem = ompl_bridge::MakeDeformationProblem(scenario, problem_options);
  og::SimpleSetup& setup = *problem.setup;
  const auto planner = ompl_bridge::PlannerRegistry::Default().Allocate(
      options.planner, setup.getSpaceInformation(), ParseKeyValues(options.params, "--param"));
  setup.setPlanner(planner);
  setup.setup();

  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.solve(options.time);
  const double time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const bool solved = static_cast<bool>(status) && setup.haveSolutionPath();
  const bool exact = solved && setup.haveExactSolutionPath();
  ob::PlannerData data(setup.getSpaceInformation());
  planner->getPlannerData(data);
  ompl_bridge::PathReport report;
  // The raw solution path: no simplification, so the reported cost is the planner's own path.
  if (solved) report = ompl_bridge::EvaluatePath(problem, setup.getSolutionPath());
  const auto* validator =
      dynamic_cast<const ompl_bridge::DeformationMotionValidator*>(setup.getSpaceInformation()->getMotionValidator().get());

  nlohmann::json result;
  result["scenario"] = scenario.problem.name;
  result["scenario_file"] = scenario_path;
  result["planner"] = planner->getName();
  result["objective"] = ompl_bridge::ToString(problem.objective);
  result["p"] = options.p;
  result["seed"] = options.seed;
  result["time_limit_s"] = options.time;
  result["status"] = status.asString();
  result["solved"] = solved;
  result["exact"] = exact;
  result["time_s"] = time_s;
  result["length"] = solved ? nlohmann::json(report.length) : nlohmann::json(nullptr);
  result["deformation_cost"] = solved ? nlohmann::json(report.deformation_cost) : nlohmann::json(nullptr);
  result["deformation_cost_per_state"] =
      solved ? nlohmann::json(report.deformation_cost_per_state) : nlohmann::json(nullptr);
  result["path_feasible"] = solved ? nlohmann::json(report.feasible) : nlohmann::json(nullptr);
  result["states"] = report.states;
  result["planner_vertices"] = data.numVertices();
  if (validator) {
    result["valid_motions"] = validator->getValidMotionCount();
    result["invalid_motions"] = validator->getInvalidMotionCount();
  }

  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    const std::filesystem::path dir(options.out_dir);
    const std::string title = scenario.problem.name + " — " + planner->getName() +
                              (solved ? (exact ? ", solved" : ", approximate") : ", not solved");
    if (solved)
      WriteFileAtomically((dir / "path.csv").string(),
                          [&](std::ostream& out) { WritePathCsv(problem, setup.getSolutionPath(), out); });
    WriteFileAtomically((dir / "scene.svg").string(),
                        [&](std::ostream& out) { WriteSceneSvg(*problem.model, report.poses, title, out); });
    WriteFileAtomically((dir / "scene.ply").string(),
                        [&](std::ostream& out) { WriteScenePly(*problem.model, report.poses, out); });
    result["out_dir"] = options.out_dir;
  }

  if (options.json) {
    std::cout << result.dump() << std::endl;
  } else {
    std::cout << "scenario   " << scenario.problem.name << " (" << scenario_path << ")\n"
              << "planner    " << planner->getName() << ", objective " << result["objective"].get<std::string>()
              << ", p " << options.p << ", seed " << options.seed << "\n"
              << "result     " << (solved ? (exact ? "solved" : "approximate solution") : "not solved") << " in "
              << FormatNumber(time_s) << " s (" << status.asString() << ")\n";
    if (solved)
      std::cout << "path       " << report.states << " states, length " << FormatNumber(report.length)
                << ", deformation cost " << FormatNumber(report.deformation_cost) << " (per state "
                << FormatNumber(report.deformation_cost_per_state) << ")"
                << (report.feasible ? "" : ", RE-VALIDATION FAILED") << "\n";
    std::cout << "planner    " << data.numVertices() << " vertices\n";
    if (!options.out_dir.empty()) std::cout << "wrote      " << options.out_dir << "/{path.csv,scene.svg,scene.ply}\n";
  }
  return exact ? 0 : 2;
}

}  // namespace pliant::cli
