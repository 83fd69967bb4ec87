// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Robot scenarios: a URDF arm (per-link point bodies sampled from its collision meshes,
/// Phillips-Grafflin 2017 §3.2.2) planning in joint space through a deformable environment of
/// boxes. Format in docs/file_formats.md ("Robot scenarios").
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <pliant/deform/deformation_voxel.h>
#include <pliant/deform/material_shape.h>
#include <pliant/grid/voxel_grid.h>
#include <pliant/io/scenario.h>
#include <pliant/io/scenario_simulation.h>
#include <pliant/model/articulated_point_body.h>
#include <pliant/model/kinematic_tree.h>

namespace pliant::io {

/// A per-link material override (`material.LINK = D S`).
struct RobotLinkMaterial {
  std::string link;                                                        ///< Link name.
  deform::DeformationVoxel voxel = deform::DeformationVoxel::Rigid(1.0f);  ///< Its points' material.
  std::optional<IniEntry> entry;  ///< The `material.LINK` entry, kept for errors that name its file:line.
};

/// How a robot scenario judges its rigid environment shapes (`rigid_environment`).
enum class RigidEnvironment {
  /// Rigid (D = 0) boxes and cylinders become triangles (BuildRigidEnvironmentMesh), checked
  /// exactly against the rigid links' collision meshes, and stay out of the voxel grid; soft
  /// shapes stay in the grid. The default.
  kExact,
  /// Every shape is rasterized into the voxel grid and judged by Eq. 3.1 on link points.
  kVoxel,
};

/// How a robot scenario's joint space measures distance (`joint_weight`).
enum class JointWeight {
  /// `none`: OMPL's Euclidean distance over the joint coordinates (radians and metres alike).
  /// The default.
  kNone,
  /// `auto`: each coordinate scaled by its lever arm (ompl_bridge::ReachJointWeights), so a
  /// unit of distance moves no body point more than sqrt(n) units of length.
  kReach,
};

/// `[pliant.robot]`: the arm.
struct RobotSection {
  std::string urdf;                        ///< Absolute URDF path (resolved against data_dir).
  std::vector<std::string> package_paths;  ///< Absolute package roots (resolved against data_dir).
  double resolution = 0.0;                 ///< Mesh sampling lattice spacing, metres.
  deform::DeformationVoxel material = deform::DeformationVoxel::Rigid(1.0f);  ///< Default link material.
  std::vector<RobotLinkMaterial> link_materials;                              ///< Overrides by link name.
  /// `self_collision`: check rigid link pairs against each other exactly (default on).
  bool self_collision = true;
  /// `self_collision.ignore = A B, C D`: link pairs never checked (names checked against the
  /// tree by LoadScenarioRobot).
  std::vector<std::pair<std::string, std::string>> self_collision_ignore;
  /// The `self_collision.ignore` entry, kept for errors that name its file:line.
  std::optional<IniEntry> self_collision_ignore_entry;
  /// `rigid_environment = exact | voxel` (default exact).
  RigidEnvironment rigid_environment = RigidEnvironment::kExact;
  /// `joint_weight = none | auto` (default none).
  JointWeight joint_weight = JointWeight::kNone;
};

/// A shape rigidly attached to a link (`[pliant.tool.box.NAME]`, `[pliant.tool.cylinder.NAME]`):
/// a held peg, a probe, a tool. Its points join the link's point body and, when rigid, its
/// triangles join the link's collision mesh.
struct RobotTool {
  std::string link;               ///< `link`: the link it is attached to.
  deform::MaterialShape shape;    ///< Posed in the link frame; its material's object id is the robot's (0).
  std::optional<IniEntry> entry;  ///< The `link` entry, kept for errors that name its file:line.
};

/// A whole robot scenario.
struct RobotScenario {
  std::string source;            ///< File it was read from.
  std::string name;              ///< `[problem] name`, default the file stem.
  Eigen::VectorXd start_q;       ///< `[problem] start.q`.
  Eigen::VectorXd goal_q;        ///< `[problem] goal.q`.
  double threshold = 1e-6;       ///< `[problem] threshold`: joint-space goal tolerance.
  RobotSection robot;            ///< `[pliant.robot]`.
  std::vector<RobotTool> tools;  ///< `[pliant.tool.*]`, in file order.
  /// `[pliant.sim]`, if present (one value per coordinate of start.q; the reached distance
  /// defaults to `threshold`).
  std::optional<ScenarioSimulation> simulation;
  /// The environment: `grid`, `materials` and `environment_shapes` as in io::Scenario (other
  /// members unused), so io::BuildEnvironment rasterizes it.
  Scenario environment;
};

/// True iff the file at `path` has a `[pliant.robot]` section (the `pliant plan` dispatch).
/// @throws FileError / ConfigError if the file cannot be read or parsed as INI.
bool IsRobotScenario(const std::string& path);

/// Reads a robot scenario, applying SECTION:KEY=VALUE overrides first. Relative paths in
/// [pliant.robot] resolve against `data_dir` (itself relative to the file's directory; default
/// the file's directory). @throws FileError for a missing or unreadable file; ConfigError
/// (file:line) for anything missing or malformed, unknown sections or keys.
RobotScenario LoadRobotScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// The robot's tree (io::LoadRobot with the scenario's package paths). Checks that start.q and
/// goal.q have the tree's number of coordinates and that every `self_collision.ignore`,
/// `material.LINK` and tool link exists. @throws ConfigError (file:line, key and value) / FileError.
model::KinematicTree LoadScenarioRobot(const RobotScenario& scenario);

/// Per-link point bodies: every mesh collision geometry of a link sampled with
/// model::SampleMeshBody at robot.resolution (scaled and posed by X_LG), box/cylinder/sphere
/// geometry with deform::PointBody::FromShapes, merged per link, in the link's material; the
/// link's tools on the same lattice, in their own materials.
/// @throws std::invalid_argument / FileError for unreadable meshes or an unknown link name.
model::ArticulatedPointBody BuildRobotBodies(const RobotScenario& scenario, const model::KinematicTree& tree);

/// Rigid collision meshes of the links, one per link in its frame: every mesh collision file
/// (io::LoadTriangleMesh, scaled and posed by X_LG), every box/cylinder/sphere
/// (model::MakeGeometryMesh) and every rigid tool (model::MakeShapeMesh), merged per link. Links whose material
/// (`material`, `material.LINK`) is deformable (D > 0) get an empty mesh: the grid judges them.
/// @throws FileError for unreadable meshes, std::invalid_argument for an unknown link name.
std::vector<model::TriangleMesh> LoadLinkCollisionMeshes(const RobotScenario& scenario,
                                                         const model::KinematicTree& tree);

/// The environment grid the cost model sees: io::BuildEnvironment of every shape under
/// RigidEnvironment::kVoxel; under kExact the rigid (D = 0) shapes are left out (they are in
/// BuildRigidEnvironmentMesh). @throws ConfigError as BuildEnvironment.
std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> BuildRobotEnvironment(const RobotScenario& scenario);

/// World-frame triangles of the rigid environment shapes under RigidEnvironment::kExact
/// (model::MakeShapeMesh, grown by the grid's padding like the rasterized shapes); empty under
/// kVoxel or without rigid shapes.
model::TriangleMesh BuildRigidEnvironmentMesh(const RobotScenario& scenario);

}  // namespace pliant::io
