// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of scenario_assets.h.
#include <pliant/io/scenario_assets.h>

#include "robot_scenario_internal.h"
#include "scenario_internal.h"

namespace pliant::io {

ScenarioAssets LoadScenarioAssets(const Scenario& scenario, bool include_rigid_mesh_parts) {
  ScenarioAssets assets;
  if (scenario.meshes) assets.meshes = LoadScenarioMeshes(scenario);
  // Each builder below reads a mesh only when the scenario names one; those cases take the
  // meshes read above instead.
  if (!scenario.problem.world.empty())
    assets.environment = BuildMeshEnvironment(scenario, *assets.meshes, include_rigid_mesh_parts);
  else
    assets.environment = BuildEnvironment(scenario);
  assets.body = scenario.problem.robot.empty() ? BuildBody(scenario) : internal::BuildMeshBody(scenario, *assets.meshes);
  if (!scenario.problem.volume && !scenario.grid && assets.meshes)
    assets.volume = assets.meshes->world_bounds;
  else
    assets.volume = PlanningVolume(scenario);
  return assets;
}

RobotAssets LoadRobotAssets(const RobotScenario& scenario) {
  RobotAssets assets;
  assets.tree = std::make_shared<const model::KinematicTree>(LoadScenarioRobot(scenario));
  const std::vector<model::TriangleMesh> mesh_files_L = internal::LoadLinkMeshFiles(*assets.tree);
  assets.bodies = std::make_shared<const model::ArticulatedPointBody>(
      internal::BuildRobotBodies(scenario, *assets.tree, mesh_files_L));
  assets.link_meshes_L = internal::LinkCollisionMeshes(scenario, *assets.tree, mesh_files_L);
  assets.environment = BuildRobotEnvironment(scenario);
  assets.rigid_environment_W = BuildRigidEnvironmentMesh(scenario);
  return assets;
}

}  // namespace pliant::io
