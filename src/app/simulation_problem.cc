// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of simulation_problem.h.
#include <pliant/app/simulation_problem.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pliant/collision/articulated_collision_checker.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/io/scenario_assets.h>
#include <pliant/model/articulated_cost_model.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/sim/surface_normal_grid.h>

namespace pliant::app {
namespace {

const io::ScenarioSimulation& Settings(const std::optional<io::ScenarioSimulation>& simulation,
                                       const std::string& source) {
  if (!simulation)
    throw io::ConfigError(source + ": the scenario has no [pliant.sim] section (the simulator's controller)", source,
                          0);
  return *simulation;
}

// The SDF pass, then the exact normals of every material box (grown by the padding).
std::shared_ptr<sim::SurfaceNormalGrid> ShapeNormals(const deform::DeformationCostModel& environment,
                                                     const io::Scenario& scenario) {
  auto normals = std::make_shared<sim::SurfaceNormalGrid>(environment.sdf_ptr());
  const double padding = scenario.grid ? scenario.grid->padding : 0.0;
  for (const deform::MaterialShape& shape : scenario.environment_shapes)
    if (shape.kind == deform::ShapeKind::kBox && shape.material.is_material())
      normals->AddBox(shape.pose, 0.5 * shape.size + Eigen::Vector3d::Constant(padding));
  return normals;
}

void CopySettings(const io::ScenarioSimulation& settings, SimulationProblem* problem) {
  problem->noise = settings.noise;
  problem->noise_model = settings.noise_model;
  problem->particles = settings.particles;
}

// The scenario's convex-region labels (see ScenarioSimulation::regions): `given` boxes, or the
// automatic spatial segments.
std::shared_ptr<const sim::ConvexRegionGrid> MakeRegions(const io::ScenarioSimulation& settings,
                                                         const std::vector<io::ScenarioRegion>& regions,
                                                         const std::string& source,
                                                         const std::shared_ptr<const grid::SignedDistanceField>& sdf) {
  if (settings.regions == io::ScenarioRegionSource::kAutomatic) {
    sim::SpatialSegmentParams params;
    params.threshold = settings.regions_threshold.value_or(2.0 * sdf->geometry().resolution());
    return std::make_shared<const sim::ConvexRegionGrid>(sim::ConvexRegionGrid::FromSpatialSegments(sdf, params));
  }
  std::vector<sim::ConvexRegionBox> boxes;
  for (const io::ScenarioRegion& r : regions) boxes.push_back({r.name, r.min, r.max});
  try {
    return std::make_shared<const sim::ConvexRegionGrid>(sim::ConvexRegionGrid::FromBoxes(sdf, boxes));
  } catch (const std::invalid_argument&) {
    // The reader checked names, count and bounds, so one region has no free cell: find it alone
    // and name its section.
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      try {
        (void)sim::ConvexRegionGrid::FromBoxes(sdf, {boxes[k]});
      } catch (const std::invalid_argument& error) {
        const io::ScenarioRegion& r = regions[k];
        throw io::ConfigError(
            source + ":" + std::to_string(r.line) + ": [pliant.region." + r.name + "] " + error.what(), source, r.line);
      }
    }
    throw;
  }
}

}  // namespace

SimulationProblem MakeSimulationProblem(const io::Scenario& scenario) {
  const io::ScenarioSimulation& settings = Settings(scenario.simulation, scenario.source);
  deform::DeformationCostModelParams params;
  params.out_of_bounds = io::ScenarioOutOfBounds(scenario);
  const io::ScenarioAssets assets = io::LoadScenarioAssets(scenario);
  auto environment_model =
      std::make_shared<const deform::DeformationCostModel>(assets.environment, assets.body, params);
  const model::RigidBodyPoseMap map(scenario.problem.state_space);
  SimulationProblem problem;
  problem.name = scenario.problem.name;
  problem.robot = std::make_shared<const model::RigidBodyCostModel>(environment_model, map);
  std::shared_ptr<sim::SurfaceNormalGrid> normals = ShapeNormals(*environment_model, scenario);
  if (assets.meshes)  // mesh worlds: every material group's triangles
    for (const auto& [material, mesh_W] : assets.meshes->world_groups)
      if (material.is_material() && mesh_W.num_triangles() > 0) normals->AddTriangles(mesh_W);
  problem.simulator = std::make_shared<const sim::ContactSimulator>(problem.robot, std::move(normals), settings.params);
  CopySettings(settings, &problem);
  problem.regions = MakeRegions(settings, scenario.regions, scenario.source, environment_model->sdf_ptr());
  problem.start = map.FromPose(scenario.problem.start.ToIsometry());
  problem.goal = map.FromPose(scenario.problem.goal.ToIsometry());
  switch (scenario.problem.state_space) {
    case model::RigidBodySpace::kTranslation3:
      problem.coordinates = {"x", "y", "z"};
      break;
    case model::RigidBodySpace::kSE2:
      problem.coordinates = {"x", "y", "theta"};
      break;
    case model::RigidBodySpace::kSE3:
      problem.coordinates = {"x", "y", "z", "qx", "qy", "qz", "qw"};
      problem.quaternion = true;
      break;
  }
  return problem;
}

SimulationProblem MakeSimulationProblem(const io::RobotScenario& scenario) {
  const io::ScenarioSimulation& settings = Settings(scenario.simulation, scenario.source);
  auto tree = std::make_shared<const model::KinematicTree>(io::LoadScenarioRobot(scenario));
  const model::ArticulatedPointBody bodies = io::BuildRobotBodies(scenario, *tree);
  // Every shape in the grid: the simulator has no exact rigid checks.
  const auto environment = io::BuildEnvironment(scenario.environment);
  auto robot = std::make_shared<const model::ArticulatedCostModel>(tree, bodies, environment);

  sim::ContactSimulatorParams params = settings.params;
  if (scenario.robot.self_collision) {
    std::vector<bool> has_points(static_cast<std::size_t>(tree->num_links()));
    for (int l = 0; l < tree->num_links(); ++l)
      has_points[static_cast<std::size_t>(l)] = robot->body_model(l) != nullptr;
    params.self_collision_pairs =
        collision::ComputeSelfCollisionPairs(*tree, has_points, scenario.robot.self_collision_ignore);
  }
  SimulationProblem problem;
  problem.name = scenario.name;
  problem.robot = robot;
  problem.simulator = std::make_shared<const sim::ContactSimulator>(
      robot, ShapeNormals(robot->environment_model(), scenario.environment), std::move(params));
  CopySettings(settings, &problem);
  problem.regions = MakeRegions(settings, {}, scenario.source, robot->environment_model().sdf_ptr());
  problem.start = scenario.start_q;
  problem.goal = scenario.goal_q;
  for (int k = 0; k < tree->num_positions(); ++k)
    problem.coordinates.push_back(tree->joint(tree->position_joint(k)).name);
  problem.trace_body = scenario.tools.empty() ? 0 : tree->FindLink(scenario.tools.front().link);
  if (scenario.tools.empty())
    for (int l = 0; l < tree->num_links(); ++l)
      if (robot->body_model(l) != nullptr) problem.trace_body = l;
  return problem;
}

SimulationProblem LoadSimulationProblem(const std::string& path, const std::vector<std::string>& overrides) {
  if (io::IsRobotScenario(path)) return MakeSimulationProblem(io::LoadRobotScenario(path, overrides));
  return MakeSimulationProblem(io::LoadScenario(path, overrides));
}

}  // namespace pliant::app
