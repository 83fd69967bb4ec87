// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The robot-scenario builders over link meshes loaded once (robot_scenario.cc; not installed,
/// not API): io::LoadRobotAssets reads every mesh file once and hands the result to both.
#pragma once

#include <vector>

#include <pliant/io/robot_scenario.h>
#include <pliant/model/articulated_point_body.h>
#include <pliant/model/kinematic_tree.h>
#include <pliant/model/triangle_mesh.h>

namespace pliant::io::internal {

/// Every mesh collision file of each link, loaded, scaled, posed by X_LG and merged into one
/// link-frame mesh per link (empty for links without mesh geometry). @throws FileError.
std::vector<model::TriangleMesh> LoadLinkMeshFiles(const model::KinematicTree& tree);

/// io::LoadLinkCollisionMeshes over `mesh_files_L` (LoadLinkMeshFiles).
std::vector<model::TriangleMesh> LinkCollisionMeshes(const RobotScenario& scenario, const model::KinematicTree& tree,
                                                     const std::vector<model::TriangleMesh>& mesh_files_L);

/// io::BuildRobotBodies over `mesh_files_L` (LoadLinkMeshFiles).
model::ArticulatedPointBody BuildRobotBodies(const RobotScenario& scenario, const model::KinematicTree& tree,
                                             const std::vector<model::TriangleMesh>& mesh_files_L);

}  // namespace pliant::io::internal
