// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What a scenario's files build, each file read once: the environment grid, the body (or the
/// arm's per-link bodies) and the exact rigid geometry. The single place a planning problem
/// gets its assets from (the app layer builds OMPL problems from these).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/deformation_voxel.h>
#include <pliant/deform/point_body.h>
#include <pliant/grid/voxel_grid.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>
#include <pliant/model/articulated_point_body.h>
#include <pliant/model/kinematic_tree.h>
#include <pliant/model/triangle_mesh.h>

namespace pliant::io {

/// A rigid-body scenario's assets.
struct ScenarioAssets {
  std::optional<ScenarioMeshData> meshes;  ///< LoadScenarioMeshes; present iff the scenario names a mesh.
  std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> environment;  ///< See LoadScenarioAssets.
  std::shared_ptr<deform::PointBody> body;                                 ///< BuildBody.
  Eigen::AlignedBox3d volume;                                              ///< PlanningVolume.
};

/// Reads the robot and world meshes once (if any) and builds from them what BuildEnvironment,
/// BuildBody and PlanningVolume build. With `include_rigid_mesh_parts` false the grid holds only
/// the deformable world-mesh parts (BuildMeshEnvironment), for a caller that checks the rigid
/// ones exactly against `meshes->rigid_world_W`. @throws ConfigError / FileError as those.
ScenarioAssets LoadScenarioAssets(const Scenario& scenario, bool include_rigid_mesh_parts = true);

/// A robot scenario's assets.
struct RobotAssets {
  std::shared_ptr<const model::KinematicTree> tree;           ///< LoadScenarioRobot.
  std::shared_ptr<const model::ArticulatedPointBody> bodies;  ///< BuildRobotBodies.
  std::vector<model::TriangleMesh> link_meshes_L;             ///< LoadLinkCollisionMeshes.
  std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> environment;  ///< BuildRobotEnvironment.
  model::TriangleMesh rigid_environment_W;                    ///< BuildRigidEnvironmentMesh.
};

/// Reads the URDF and every link mesh file once and builds the tree, the per-link bodies, the
/// rigid links' collision meshes, the grid and the rigid environment mesh from them.
/// @throws ConfigError / FileError / std::invalid_argument as the functions named above.
RobotAssets LoadRobotAssets(const RobotScenario& scenario);

}  // namespace pliant::io
