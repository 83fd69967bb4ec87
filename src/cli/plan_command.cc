// SPDX-License-Identifier: BSD-3-Clause
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/app/scenario_problem.h>
#include <pliant/core/error.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>
#include <pliant/ompl_bridge/deformation_motion_validator.h>
#include <pliant/ompl_bridge/puncture_motion_validator.h>

#include "cli_support.h"
#include "commands.h"
#include "learned_plan.h"
#include "plan_run.h"
#include "robot_plan.h"
#include "scene_drawing.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pliant::cli {
namespace {

void WritePathCsv(const app::DeformationProblem& problem, const og::PathGeometric& path, std::ostream& out) {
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

// path.csv (if solved), scene.svg and scene.ply into `out_dir`.
void WriteOutputs(const app::DeformationProblem& problem, og::SimpleSetup& setup, const PlanRun& run,
                  const std::string& title, const std::string& out_dir) {
  const std::vector<Eigen::Isometry3d> poses = problem.Poses(run.report.configurations);
  WritePlanFiles(
      out_dir, run, [&](std::ostream& out) { WritePathCsv(problem, setup.getSolutionPath(), out); },
      {{"scene.svg", [&](std::ostream& out) { WriteSceneSvg(*problem.model, poses, title, out); }},
       {"scene.ply", [&](std::ostream& out) { WriteScenePly(*problem.model, poses, out); }}});
}

}  // namespace

int RunPlan(const PlanOptions& options, const std::string& argv0) {
  // OMPL 1.5.2 honours the seed only before its first RNG exists: seed before building anything.
  ompl::RNG::setSeed(options.seed);
  RouteOmplLogToStderr(options.verbose);
  CheckPlanOptions(options);
  CheckLearnedOptions(options);
  const std::string scenario_path =
      options.scenario.empty() ? FindBundledScenario(kDefaultScenario, argv0) : options.scenario;
  if (io::IsRobotScenario(scenario_path)) {  // [pliant.robot]
    if (!options.sensitivities.empty())
      throw ArgumentError(scenario_path + ": --sensitivities plans rigid bodies and probes, not robot scenarios");
    return RunRobotPlan(options, scenario_path);
  }
  const io::Scenario scenario = io::LoadOmplAppProblem(scenario_path, options.defines);  // [benchmark] ignored

  app::DeformationProblem problem = app::MakeDeformationProblem(scenario, ToProblemOptions(options));
  nlohmann::json sensitivities;
  if (!options.sensitivities.empty()) sensitivities = InstallSensitivities(options, scenario, &problem);
  og::SimpleSetup& setup = *problem.setup;
  PlanRun run = SolvePlan(setup, options);
  // The raw solution path: no simplification, so the reported cost is the planner's own path.
  if (run.solved) run.report = app::EvaluatePath(problem, setup.getSolutionPath());

  ob::PlannerData data(setup.getSpaceInformation());
  run.planner->getPlannerData(data);
  nlohmann::json result = ToJson(run, problem.learned ? "learned" : ompl_bridge::ToString(problem.objective), options);
  result["scenario"] = scenario.problem.name;
  result["scenario_file"] = scenario_path;
  result["variant"] = options.variant;
  result["planner_vertices"] = data.numVertices();
  const auto* validator = dynamic_cast<const ompl_bridge::DeformationMotionValidator*>(
      setup.getSpaceInformation()->getMotionValidator().get());
  if (validator) {
    result["valid_motions"] = validator->getValidMotionCount();
    result["invalid_motions"] = validator->getInvalidMotionCount();
  }
  // A probe scenario ([pliant.probe]): the path re-checked from scratch for puncture (path
  // dependence: what the motion validator accepted along a tree need not hold along the path).
  if (const auto* puncture = dynamic_cast<const ompl_bridge::PunctureMotionValidator*>(
          setup.getSpaceInformation()->getMotionValidator().get())) {
    result["valid_motions"] = puncture->getValidMotionCount();
    result["invalid_motions"] = puncture->getInvalidMotionCount();
    if (run.solved) {
      const ompl_bridge::PathCheckResult recheck = puncture->CheckPath(setup.getSolutionPath());
      result["puncture_free"] = recheck.valid;
      if (!recheck.valid) result["recheck_failure"] = recheck.reason;
    }
  }
  if (problem.learned) {
    sensitivities["path"] = run.solved ? LearnedPathJson(problem, setup.getSolutionPath()) : nlohmann::json(nullptr);
    result["sensitivities"] = sensitivities;
  }
  if (!options.out_dir.empty()) {
    WriteOutputs(problem, setup, run, PlanTitle(scenario.problem.name, run), options.out_dir);
    result["out_dir"] = options.out_dir;
  }

  if (options.json) {
    std::cout << result.dump() << std::endl;
    return ExitCode(run);
  }
  std::cout << "scenario   " << scenario.problem.name << " (" << scenario_path << ")\n"
            << "planner    " << run.planner->getName() << ", objective " << result["objective"].get<std::string>()
            << ", p " << options.p << ", seed " << options.seed << "\n";
  PrintResult(run, std::cout);
  if (problem.learned) {
    std::cout << "learned    " << options.sensitivities << ": " << sensitivities["replicas"].get<std::size_t>()
              << " replicas of " << sensitivities["objects"].size() << " objects, risk "
              << sensitivities["risk"].get<std::string>();
    if (run.solved) {
      const nlohmann::json& path = sensitivities["path"];
      const auto number = [](const nlohmann::json& v) {
        return v.is_null() ? std::string("inf") : FormatNumber(v.get<double>());
      };
      std::cout << "; path cost over the replicas: mean " << number(path["mean"]) << ", worst " << number(path["worst"])
                << ", risk " << number(path["risk"]);
    }
    std::cout << "\n";
  }
  std::cout << "planner    " << data.numVertices() << " vertices\n";
  if (!options.out_dir.empty()) std::cout << "wrote      " << options.out_dir << "/{path.csv,scene.svg,scene.ply}\n";
  return ExitCode(run);
}

}  // namespace pliant::cli
