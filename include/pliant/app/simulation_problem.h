// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A scenario file with a `[pliant.sim]` section in, a ready contact simulator out: the robot
/// behind the cost-model seam, the environment's surface normals (the SDF pass, then every
/// material box of the scenario, grown by the padding), the simulator with the scenario's
/// controller and solver settings, its actuation noise, and the start and goal configurations.
/// Rigid-body scenarios: mesh worlds add their triangles' normals
/// (SurfaceNormalGrid::AddTriangles). Robot scenarios: the arm's links and tools as point
/// bodies, every environment shape in the grid (the simulator judges rigid shapes by the grid,
/// whatever `rigid_environment` says), and self-collision over the exact checker's link pairs.
/// Every file is read once. The convex-region labels of free space (for the CRS particle
/// clustering of the belief-space planner) come from the scenario's `[pliant.region.NAME]`
/// boxes or from spatial segments (`[pliant.sim] regions`; robot scenarios: spatial segments).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>
#include <pliant/model/cost_model.h>
#include <pliant/sim/contact_simulator.h>
#include <pliant/sim/convex_region_grid.h>

namespace pliant::app {

/// Everything `pliant simulate` and the simulator's users need from a scenario.
struct SimulationProblem {
  std::string name;                                        ///< `[problem] name`.
  std::shared_ptr<const model::CostModel> robot;           ///< The body (or arm) in the scenario's space.
  std::shared_ptr<const sim::ContactSimulator> simulator;  ///< Over the robot and the normals.
  /// Convex-region labels over the environment's SDF: the given regions in file order, or the
  /// automatic spatial segments.
  std::shared_ptr<const sim::ConvexRegionGrid> regions;
  sim::AxisNoise noise;              ///< The scenario's noise (empty: none).
  std::string noise_model = "none";  ///< `[pliant.sim] noise`.
  Eigen::VectorXd start;             ///< `[problem] start.*` as a configuration.
  Eigen::VectorXd goal;              ///< `[problem] goal.*` as a configuration.
  int particles = 24;                ///< `[pliant.sim] particles`.
  /// Names of the configuration's coordinates (x, y, theta; x … qw; the arm's joints).
  std::vector<std::string> coordinates;
  /// True for SE(3) configurations (a quaternion in the last four coordinates).
  bool quaternion = false;
  /// The body whose origin a trajectory drawing follows: the rigid body, an arm's last link.
  int trace_body = 0;
};

/// Builds the simulator of a rigid-body scenario (grid and body; mesh worlds as voxels).
/// @throws io::ConfigError without `[pliant.sim]`, or for a given region without a free cell
///         (naming file, line and region), and what the builders and the simulator reject
///         (e.g. a start in contact is reported when simulating, naming the point).
SimulationProblem MakeSimulationProblem(const io::Scenario& scenario);

/// Builds the simulator of a robot scenario. @throws as above, and io::ConfigError/FileError
/// for an unreadable URDF or meshes.
SimulationProblem MakeSimulationProblem(const io::RobotScenario& scenario);

/// Reads either kind of scenario file (io::IsRobotScenario), applying SECTION:KEY=VALUE
/// overrides, and builds its simulator.
SimulationProblem LoadSimulationProblem(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace pliant::app
