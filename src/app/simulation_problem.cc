// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of simulation_problem.h.
#include <pliant/app/simulation_problem.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/io/scenario_assets.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/sim/surface_normal_grid.h>

namespace pliant::app {
namespace {

// The scenario's convex-region labels (see ScenarioSimulation::regions).
std::shared_ptr<const sim::ConvexRegionGrid> MakeRegions(const io::Scenario& scenario,
                                                         const std::shared_ptr<const grid::SignedDistanceField>& sdf) {
  const io::ScenarioSimulation& settings = *scenario.simulation;
  if (settings.regions == io::ScenarioRegionSource::kAutomatic) {
    sim::SpatialSegmentParams params;
    params.threshold = settings.regions_threshold.value_or(2.0 * sdf->geometry().resolution());
    return std::make_shared<const sim::ConvexRegionGrid>(sim::ConvexRegionGrid::FromSpatialSegments(sdf, params));
  }
  std::vector<sim::ConvexRegionBox> boxes;
  for (const io::ScenarioRegion& r : scenario.regions) boxes.push_back({r.name, r.min, r.max});
  try {
    return std::make_shared<const sim::ConvexRegionGrid>(sim::ConvexRegionGrid::FromBoxes(sdf, boxes));
  } catch (const std::invalid_argument&) {
    // The reader checked names, count and bounds, so one region has no free cell: find it alone
    // and name its section.
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      try {
        (void)sim::ConvexRegionGrid::FromBoxes(sdf, {boxes[k]});
      } catch (const std::invalid_argument& error) {
        const io::ScenarioRegion& r = scenario.regions[k];
        throw io::ConfigError(
            scenario.source + ":" + std::to_string(r.line) + ": [pliant.region." + r.name + "] " + error.what(),
            scenario.source, r.line);
      }
    }
    throw;
  }
}

}  // namespace

SimulationProblem MakeSimulationProblem(const io::Scenario& scenario) {
  if (!scenario.simulation)
    throw io::ConfigError(scenario.source + ": the scenario has no [pliant.sim] section (the simulator's controller)",
                          scenario.source, 0);
  const io::ScenarioSimulation& settings = *scenario.simulation;
  deform::DeformationCostModelParams params;
  params.out_of_bounds = io::ScenarioOutOfBounds(scenario);
  const io::ScenarioAssets assets = io::LoadScenarioAssets(scenario);
  auto environment_model =
      std::make_shared<const deform::DeformationCostModel>(assets.environment, assets.body, params);
  const model::RigidBodyPoseMap map(scenario.problem.state_space);
  SimulationProblem problem;
  problem.robot = std::make_shared<const model::RigidBodyCostModel>(environment_model, map);

  auto normals = std::make_shared<sim::SurfaceNormalGrid>(environment_model->sdf_ptr());
  const double padding = scenario.grid ? scenario.grid->padding : 0.0;
  for (const deform::MaterialShape& shape : scenario.environment_shapes)
    if (shape.kind == deform::ShapeKind::kBox && shape.material.is_material())
      normals->AddBox(shape.pose, 0.5 * shape.size + Eigen::Vector3d::Constant(padding));
  if (assets.meshes)  // mesh worlds: every material group's triangles
    for (const auto& [material, mesh_W] : assets.meshes->world_groups)
      if (material.is_material() && mesh_W.num_triangles() > 0) normals->AddTriangles(mesh_W);
  problem.simulator = std::make_shared<const sim::ContactSimulator>(problem.robot, std::move(normals), settings.params);
  problem.regions = MakeRegions(scenario, environment_model->sdf_ptr());
  problem.noise = settings.noise;
  problem.start = map.FromPose(scenario.problem.start.ToIsometry());
  problem.goal = map.FromPose(scenario.problem.goal.ToIsometry());
  problem.particles = settings.particles;
  return problem;
}

}  // namespace pliant::app
