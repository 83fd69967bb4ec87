// SPDX-License-Identifier: BSD-3-Clause
#include <iostream>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include <pliant/deform/deformation_cost_model.h>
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

}  // namespace

int RunInfo(const InfoOptions& options, const std::string& /*argv0*/) {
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
  info["grid"] = {{"dims", {g.dims().x(), g.dims().y(), g.dims().z()}},
                  {"resolution", g.resolution()},
                  {"cells", g.num_cells()},
                  {"extent", {g.extent().x(), g.extent().y(), g.extent().z()}},
                  {"out_of_bounds", deform::ToString(params.out_of_bounds)},
                  {"padding", padding}};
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
            << "grid         " << g.dims().x() << " x " << g.dims().y() << " x " << g.dims().z() << " cells of "
            << FormatNumber(g.resolution()) << " m = " << g.num_cells() << " cells, out of bounds "
            << deform::ToString(params.out_of_bounds) << ", padding " << FormatNumber(padding) << " m\n";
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
