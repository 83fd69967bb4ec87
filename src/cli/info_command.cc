// SPDX-License-Identifier: BSD-3-Clause
#include <iostream>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include <pliant/app/robot_problem.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>

#include "cli_support.h"
#include "commands.h"

namespace pliant::cli {
namespace {

/// Name of the scenario material equal to `v`, or a description.
std::string MaterialName(const io::Scenario& scenario, const deform::DeformationVoxel& v) {
  if (v == deform::DeformationVoxel::Empty()) return io::kEmptyMaterialName;
  for (const io::ScenarioMaterial& m : scenario.materials)
    if (m.voxel == v) return m.name;
  return "D" + FormatNumber(v.deformability) + "/S" + FormatNumber(v.sensitivity);
}

nlohmann::json CountMaterials(const io::Scenario& scenario, const std::vector<deform::DeformationVoxel>& values) {
  std::map<std::tuple<float, float, std::uint32_t>, std::int64_t> counts;
  for (const auto& v : values) ++counts[{v.deformability, v.sensitivity, v.object_id}];
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [key, n] : counts) {
    const deform::DeformationVoxel v{std::get<0>(key), std::get<1>(key), std::get<2>(key)};
    out.push_back({{"material", MaterialName(scenario, v)},
                   {"deformability", v.deformability},
                   {"sensitivity", v.sensitivity},
                   {"object_id", v.object_id},
                   {"count", n}});
  }
  return out;
}

// The grid's summary, as both scenario kinds print it.
nlohmann::json GridJson(const grid::GridGeometry& g, deform::OutOfBoundsPolicy out_of_bounds, double padding) {
  return {{"dims", {g.dims().x(), g.dims().y(), g.dims().z()}},
          {"resolution", g.resolution()},
          {"cells", g.num_cells()},
          {"extent", {g.extent().x(), g.extent().y(), g.extent().z()}},
          {"out_of_bounds", deform::ToString(out_of_bounds)},
          {"padding", padding}};
}

std::string GridLine(const grid::GridGeometry& g, deform::OutOfBoundsPolicy out_of_bounds, double padding) {
  return std::to_string(g.dims().x()) + " x " + std::to_string(g.dims().y()) + " x " + std::to_string(g.dims().z()) +
         " cells of " + FormatNumber(g.resolution()) + " m = " + std::to_string(g.num_cells()) +
         " cells, out of bounds " + deform::ToString(out_of_bounds) + ", padding " + FormatNumber(padding) + " m";
}

// `pliant info` on a robot scenario ([pliant.robot]): the arm, its link bodies, the grid and
// whether start.q and goal.q are valid (joint limits, exact rigid checks, Eq. 3.1 feasibility).
int RunRobotInfo(const InfoOptions& options) {
  const io::RobotScenario scenario = io::LoadRobotScenario(options.scenario, options.defines);
  app::ProblemOptions problem_options;
  problem_options.check_start_and_goal = false;  // reported below instead of thrown
  const app::RobotProblem problem = app::MakeRobotProblem(scenario, problem_options);
  const model::KinematicTree& tree = *problem.tree;
  const auto& environment = problem.model->environment();
  const double padding = scenario.environment.grid ? scenario.environment.grid->padding : 0.0;
  const deform::OutOfBoundsPolicy out_of_bounds = scenario.environment.grid->out_of_bounds;
  int points = 0, bodies = 0;
  for (int l = 0; l < tree.num_links(); ++l)
    if (const deform::DeformationCostModel* m = problem.model->link_model(l)) {
      points += m->body().size();
      ++bodies;
    }
  const std::size_t sdf_bytes = problem.model->environment_model().sdf().distances().memory_bytes();
  const auto end = [&](const Eigen::VectorXd& q) {
    const ompl::base::SpaceInformationPtr& si = problem.setup->getSpaceInformation();
    ompl::base::ScopedState<> state(si);
    problem.map->FromConfiguration(q, state.get());
    const bool in_limits = si->satisfiesBounds(state.get());
    const bool valid = in_limits && si->isValid(state.get());
    const deform::StateCost cost = problem.model->EvaluateState(q);
    nlohmann::json j = {{"valid", valid}, {"feasible", cost.feasible}, {"cost", cost.cost}};  // feasible: Eq. 3.1 alone
    if (!in_limits)
      j["why"] = "outside the joint limits";
    else if (!valid)
      j["why"] = problem.ExplainInvalid(q);
    return j;
  };

  nlohmann::json info;
  info["scenario"] = scenario.name;
  info["file"] = options.scenario;
  info["state_space"] = "joints";
  info["robot"] = {{"name", tree.name()},
                   {"links", tree.num_links()},
                   {"positions", tree.num_positions()},
                   {"links_with_points", bodies},
                   {"points", points},
                   {"rigid_checks", problem.rigid != nullptr}};
  info["grid"] = GridJson(environment.geometry(), out_of_bounds, padding);
  info["voxels"] = CountMaterials(scenario.environment, environment.values());
  info["memory_bytes"] = {{"environment", environment.memory_bytes()}, {"sdf", sdf_bytes},
                          {"total", environment.memory_bytes() + sdf_bytes}};
  info["start"] = end(scenario.start_q);
  info["goal"] = end(scenario.goal_q);

  if (options.json) {
    std::cout << info.dump() << std::endl;
    return 0;
  }
  std::cout << "scenario     " << scenario.name << " (" << options.scenario << "), joint space of "
            << tree.num_positions() << " positions\n"
            << "robot        " << tree.name() << ": " << tree.num_links() << " links, " << bodies << " with points ("
            << points << " points), exact rigid checks " << (problem.rigid ? "on" : "off") << "\n"
            << "grid         " << GridLine(environment.geometry(), out_of_bounds, padding) << "\n";
  std::cout << "voxels       ";
  for (const auto& m : info["voxels"])
    std::cout << m["material"].get<std::string>() << " " << m["count"].get<std::int64_t>() << "  ";
  std::cout << "\nmemory       environment " << environment.memory_bytes() << " B, SDF " << sdf_bytes << " B\n";
  for (const char* which : {"start", "goal"}) {
    const nlohmann::json& e = info[which];
    std::cout << (which[0] == 's' ? "start        " : "goal         ")
              << (e["valid"].get<bool>() ? "valid" : "INVALID: " + e["why"].get<std::string>()) << ", cost "
              << e["cost"].get<double>() << "\n";
  }
  return 0;
}

}  // namespace

int RunInfo(const InfoOptions& options, const std::string& /*argv0*/) {
  if (io::IsRobotScenario(options.scenario)) return RunRobotInfo(options);  // [pliant.robot]
  const io::Scenario scenario = io::LoadOmplAppProblem(options.scenario, options.defines);  // [benchmark] ignored
  const auto environment = io::BuildEnvironment(scenario);
  const auto body = io::BuildBody(scenario);
  deform::DeformationCostModelParams params;
  params.out_of_bounds = io::ScenarioOutOfBounds(scenario);
  const double padding = scenario.grid ? scenario.grid->padding : 0.0;  // mesh worlds may have no [pliant.grid]
  const deform::DeformationCostModel model(environment, body, params);
  const grid::GridGeometry& g = environment->geometry();
  std::vector<deform::DeformationVoxel> body_materials;
  for (int i = 0; i < body->size(); ++i) body_materials.push_back(body->material(i));
  const deform::StateCost start = model.EvaluateState(scenario.problem.start.ToIsometry());
  const deform::StateCost goal = model.EvaluateState(scenario.problem.goal.ToIsometry());
  const std::size_t sdf_bytes = model.sdf().distances().memory_bytes();

  nlohmann::json info;
  info["scenario"] = scenario.problem.name;
  info["file"] = options.scenario;
  info["state_space"] = model::ToString(scenario.problem.state_space);
  info["grid"] = GridJson(g, params.out_of_bounds, padding);
  info["voxels"] = CountMaterials(scenario, environment->values());
  info["body"] = {{"points", body->size()}, {"radius", body->radius()},
                  {"materials", CountMaterials(scenario, body_materials)}};
  info["memory_bytes"] = {{"environment", environment->memory_bytes()}, {"sdf", sdf_bytes},
                          {"total", environment->memory_bytes() + sdf_bytes}};
  info["start"] = {{"feasible", start.feasible}, {"cost", start.cost}};
  info["goal"] = {{"feasible", goal.feasible}, {"cost", goal.cost}};

  if (options.json) {
    std::cout << info.dump() << std::endl;
    return 0;
  }
  std::cout << "scenario     " << scenario.problem.name << " (" << options.scenario << "), state space "
            << model::ToString(scenario.problem.state_space) << "\n"
            << "grid         " << GridLine(g, params.out_of_bounds, padding) << "\n";
  std::cout << "voxels       ";
  for (const auto& m : info["voxels"])
    std::cout << m["material"].get<std::string>() << " " << m["count"].get<std::int64_t>() << "  ";
  std::cout << "\nbody         " << body->size() << " points, radius " << FormatNumber(body->radius()) << " m: ";
  for (const auto& m : info["body"]["materials"])
    std::cout << m["material"].get<std::string>() << " " << m["count"].get<std::int64_t>() << "  ";
  std::cout << "\nmemory       environment " << environment->memory_bytes() << " B, SDF " << sdf_bytes << " B\n"
            << "start / goal " << (start.feasible ? "feasible" : "INFEASIBLE") << " cost " << start.cost << " / "
            << (goal.feasible ? "feasible" : "INFEASIBLE") << " cost " << goal.cost << "\n";
  return 0;
}

}  // namespace pliant::cli
