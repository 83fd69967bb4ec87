// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Scenario files: an OMPL.app-style `[problem]` plus `[pliant.*]` sections describing a voxel
/// environment of materials and a point body (docs/file_formats.md), and the builders that turn
/// them into the deform layer's grid and body.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/deformation_voxel.h>
#include <pliant/deform/material_shape.h>
#include <pliant/deform/out_of_bounds_policy.h>
#include <pliant/deform/point_body.h>
#include <pliant/grid/grid_geometry.h>
#include <pliant/grid/voxel_grid.h>
#include <pliant/io/ini_file.h>
#include <pliant/io/scenario_simulation.h>
#include <pliant/learning/probe_task.h>
#include <pliant/model/rigid_body_space.h>
#include <pliant/model/triangle_mesh.h>

namespace pliant::io {

using model::RigidBodySpace;  // `statespace`: r3 (never inferred), se2, se3 (see ScenarioProblem)

/// Name of the predefined empty-space material (D 1, S 0, object 0).
inline constexpr const char* kEmptyMaterialName = "empty";
/// Default memory cap of one grid, MiB (`[pliant.grid] max_memory_mb`).
inline constexpr int kDefaultMaxMemoryMb = 4096;

/// A start or goal pose of the body origin in the world frame.
struct ScenarioPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< Metres; z = 0 for SE(2).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();     ///< Unit rotation axis (SE(3)); z otherwise.
  double theta = 0.0;                                  ///< Rotation angle about `axis`, radians.

  /// X_WB: translation `position`, rotation AngleAxis(theta, axis).
  Eigen::Isometry3d ToIsometry() const;
};

/// The `[problem]` section (OMPL.app key names).
struct ScenarioProblem {
  std::string name;                                   ///< `name`; defaults to the file's stem.
  RigidBodySpace state_space = RigidBodySpace::kSE2;  ///< `statespace`, or inferred (OMPL.app rules).
  ScenarioPose start;                                 ///< `start.*`.
  ScenarioPose goal;                                  ///< `goal.*`.
  /// `volume.min.*`/`volume.max.*`: bounds of the body origin's position (SE(2): z = [0, 0]).
  /// Absent: later layers use PlanningVolume().
  std::optional<Eigen::AlignedBox3d> volume;
  double threshold = 1e-6;                    ///< `threshold`: goal tolerance (OMPL.app default).
  std::string robot;                          ///< `robot` mesh as written (see ScenarioMeshes).
  std::string world;                          ///< `world` mesh as written (see ScenarioMeshes).
  std::string objective;                      ///< `objective` name, checked by later layers.
  std::optional<double> objective_threshold;  ///< `objective.threshold`.
  std::string control;                        ///< `control` system name (kept for later layers).
  std::optional<double> turning_radius;       ///< `turningradius` (OMPL.app car spaces).
  /// OMPL SpaceInformation parameters OMPL.app passes through from `[problem]`
  /// (longest_valid_segment_fraction, valid_segment_count_factor, projection.cellsize_factor,
  /// sampler), as (key, value) in file order.
  std::vector<std::pair<std::string, std::string>> ompl_context;
};

/// A named material (`[pliant.material.NAME]`).
struct ScenarioMaterial {
  std::string name;                ///< NAME.
  deform::DeformationVoxel voxel;  ///< D, S and object id (auto-assigned ids are > 0).
};

/// The environment grid (`[pliant.grid]`).
struct ScenarioGrid {
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();                            ///< `origin` and `rpy`, or `min`.
  double resolution = 0.0;                                                           ///< Cell edge, metres.
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();                                    ///< Cells along x, y, z.
  deform::OutOfBoundsPolicy out_of_bounds = deform::OutOfBoundsPolicy::kInfeasible;  ///< Outside the grid.
  double padding = 0.0;  ///< Obstacle padding, metres (§1.8).
  std::size_t max_memory_bytes = static_cast<std::size_t>(kDefaultMaxMemoryMb) << 20;  ///< Grid cap.

  /// The grid's geometry (validated when the file was read).
  grid::GridGeometry geometry() const { return grid::GridGeometry(X_WG, resolution, dims); }
};

/// The moving body (`[pliant.body]` and its shapes, posed in the body frame B).
struct ScenarioBody {
  double resolution = 0.0;                    ///< Point spacing, metres.
  deform::PointBodySamplingParams sampling;   ///< include_empty, lattice range.
  std::vector<deform::MaterialShape> shapes;  ///< `[pliant.body.box.*]`, `[pliant.body.cylinder.*]`.
  /// `rotation_weight`: metres per radian of rotation in the state space's distance (se2, se3).
  /// nullopt: OMPL's 1; 0 stands for `auto`, the body's radius (ScenarioRotationWeight).
  std::optional<double> rotation_weight;
};

/// Cells along the longest side of a mesh world's grid when `[pliant.mesh] resolution` is absent.
inline constexpr int kDefaultMeshGridCells = 200;

/// A world-mesh scene node with its own material (`[pliant.mesh.NODE] material = NAME`).
struct ScenarioMeshNode {
  std::string node;                   ///< Node name as io::LoadMeshParts reports it.
  std::string material_name;          ///< NAME of a `[pliant.material.NAME]` (or `rigid`).
  deform::DeformationVoxel material;  ///< That material.
  int line = 0;                       ///< Line of the section, for errors.
};

/// OMPL.app mesh robot and world (`[problem] robot`/`world`, `[pliant.mesh]`); present iff
/// either key is. Meshes are read in OMPL.app's frame (io::MeshFrame::kAsImported), the robot
/// recentred on its bounding-box centre as OMPL.app does.
struct ScenarioMeshes {
  std::string robot;                    ///< Resolved robot path, empty if none.
  std::string world;                    ///< Resolved world path, empty if none.
  double resolution = 0.0;              ///< `resolution`: cell edge and body point spacing; 0: default.
  std::vector<ScenarioMeshNode> nodes;  ///< `[pliant.mesh.NODE]` in file order.
  /// Material of every world node not named in `nodes`, and of the robot: rigid, S 1, with an
  /// object id above every material's.
  deform::DeformationVoxel rigid = deform::DeformationVoxel::Rigid(1.0f, 1u);
};

/// A named convex region of free space (`[pliant.region.NAME]`): an axis-aligned world box
/// whose free cells (by centre, bounds included) carry the region's bit in the simulator's
/// convex-region labels (sim::ConvexRegionGrid::FromBoxes).
struct ScenarioRegion {
  std::string name;                               ///< NAME.
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< `min`, world frame, metres.
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< `max` (> min on every axis).
  int line = 0;                                   ///< Line of the section, for errors.
};

/// A whole scenario, plain data. Every value was range-checked when read.
struct Scenario {
  std::string source;                                     ///< File name it was read from.
  ScenarioProblem problem;                                ///< `[problem]`.
  std::vector<ScenarioMaterial> materials;                ///< Materials in file order (not `empty`).
  std::optional<ScenarioGrid> grid;                       ///< Absent only with a `world` mesh.
  std::vector<deform::MaterialShape> environment_shapes;  ///< World-frame shapes in file order.
  std::optional<ScenarioBody> body;                       ///< Absent only with a `robot` mesh.
  std::optional<ScenarioMeshes> meshes;                   ///< Present iff `robot` or `world` is given.
  std::optional<ScenarioSimulation> simulation;           ///< `[pliant.sim]`, if present.
  /// `[pliant.region.NAME]` in file order, which is bit order (at most 64; inside the grid).
  std::vector<ScenarioRegion> regions;
  /// `[pliant.probe]`, the probe-insertion task's parameters (io::ReadProbeTaskSection), if present.
  std::optional<learning::ProbeTaskParams> probe;
};

/// The weight of rotation in the planning space's distance: `[pliant.body] rotation_weight`
/// (`auto`: `body_radius`, the largest distance of a body point from the body origin), or 1
/// (OMPL's) without it.
double ScenarioRotationWeight(const Scenario& scenario, double body_radius);

/// The meshes of a scenario, loaded (scenario_meshes.cc).
struct ScenarioMeshData {
  model::TriangleMesh robot_B;  ///< Robot in its body frame (centred); empty without `robot`.
  /// World triangles grouped by material: the default (rigid) group first, then one group per
  /// `[pliant.mesh.NODE]` in file order; groups may be empty.
  std::vector<std::pair<deform::DeformationVoxel, model::TriangleMesh>> world_groups;
  model::TriangleMesh rigid_world_W;  ///< Every world triangle whose material is rigid (D 0).
  Eigen::AlignedBox3d world_bounds;   ///< Bounds of all world triangles (empty without `world`).
};

/// Loads the robot and world meshes. @throws FileError for a missing, unreadable or invalid mesh
/// (the loader's message, naming the scenario), ConfigError for a `[pliant.mesh.NODE]` that
/// names no node of the world.
ScenarioMeshData LoadScenarioMeshes(const Scenario& scenario);

/// The environment grid of a mesh world: `[pliant.grid]` if given, else the world bounds cut
/// to the volume grown by the robot's radius, at the mesh resolution with one margin cell;
/// then the world groups (all, or only the deformable ones when `include_rigid` is false),
/// then the environment shapes. @throws ConfigError as BuildEnvironment.
std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> BuildMeshEnvironment(const Scenario& scenario,
                                                                                const ScenarioMeshData& meshes,
                                                                                bool include_rigid);

/// Out-of-bounds policy of the scenario's cost model: `[pliant.grid] out_of_bounds`, or `free`
/// for a mesh world without `[pliant.grid]` (nothing lies outside the world's bounds).
deform::OutOfBoundsPolicy ScenarioOutOfBounds(const Scenario& scenario);

/// Reads `[problem]` and every `[pliant.*]` section of `ini` (marking them consumed) and
/// leaves other sections (e.g. OMPL.app's `[benchmark]`, `[planner]`) to the caller.
/// @throws ConfigError naming file, line, section, key and value for unknown `[pliant.*]`
///         sections, unknown keys, missing keys and bad values.
Scenario ReadScenario(const IniFile& ini);

/// Parses scenario text (`name` stands in for the file name), applies `overrides`
/// (`SECTION:KEY=VALUE`, see IniFile::ApplyOverrides) and reads it; any section other than
/// `[problem]` and `[pliant.*]` is an error. @throws ConfigError.
Scenario ParseScenario(const std::string& text, const std::string& name,
                       const std::vector<std::string>& overrides = {});

/// LoadScenario for a file path. @throws FileError for a missing or unreadable file,
/// ConfigError for bad content.
Scenario LoadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// LoadScenario, except that OMPL.app's `[benchmark]` and `[planner]` sections are accepted
/// and ignored, so `pliant plan` reads OMPL.app problem files unmodified. @throws ConfigError /
/// FileError as LoadScenario.
Scenario LoadOmplAppProblem(const std::string& path, const std::vector<std::string>& overrides = {});

/// The environment grid: Empty everywhere, then the environment shapes in file order with the
/// grid's padding (deform::RasterizeShapes); for a mesh world, BuildMeshEnvironment with every
/// part. @throws ConfigError if the scenario has neither a grid nor a world mesh; FileError as
/// LoadScenarioMeshes.
std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> BuildEnvironment(const Scenario& scenario);

/// The body: PointBody::FromShapes of the body shapes, or the robot mesh sampled at the mesh
/// resolution (model::SampleMeshBody, rigid). @throws ConfigError for a missing body.
std::shared_ptr<deform::PointBody> BuildBody(const Scenario& scenario);

/// Bounds of the body origin's position: `volume` if given, else the world-frame bounding box
/// of the grid (or of a world mesh). @throws ConfigError if none exists.
Eigen::AlignedBox3d PlanningVolume(const Scenario& scenario);

}  // namespace pliant::io
