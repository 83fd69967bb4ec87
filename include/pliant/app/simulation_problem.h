// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A scenario file with a `[pliant.sim]` section in, a ready contact simulator out: the robot
/// behind the cost-model seam, the environment's surface normals (the SDF pass, then every
/// material box of the scenario, grown by the padding), the simulator with the scenario's
/// controller and solver settings, its actuation noise, and the start and goal configurations.
/// Mesh worlds add their triangles' normals (SurfaceNormalGrid::AddTriangles); every file is
/// read once (io::LoadScenarioAssets). The convex-region labels of free space (for the CRS
/// particle clustering of the belief-space planner) come from the scenario's
/// `[pliant.region.NAME]` boxes or from spatial segments (`[pliant.sim] regions`).
#pragma once

#include <memory>

#include <Eigen/Core>

#include <pliant/io/scenario.h>
#include <pliant/model/cost_model.h>
#include <pliant/sim/contact_simulator.h>
#include <pliant/sim/convex_region_grid.h>

namespace pliant::app {

/// Everything `pliant simulate` and the simulator's users need from a scenario.
struct SimulationProblem {
  std::shared_ptr<const model::CostModel> robot;           ///< The body in the scenario's state space.
  std::shared_ptr<const sim::ContactSimulator> simulator;  ///< Over the robot and the normals.
  /// Convex-region labels over the environment's SDF: the given regions in file order, or the
  /// automatic spatial segments.
  std::shared_ptr<const sim::ConvexRegionGrid> regions;
  sim::AxisNoise noise;   ///< The scenario's noise (empty: none).
  Eigen::VectorXd start;  ///< `[problem] start.*` as a configuration.
  Eigen::VectorXd goal;   ///< `[problem] goal.*` as a configuration.
  int particles = 24;     ///< `[pliant.sim] particles`.
};

/// Builds the simulator of a rigid-body scenario (grid and body; mesh worlds as voxels).
/// @throws io::ConfigError without `[pliant.sim]`, or for a given region without a free cell
///         (naming file, line and region), and what the builders and the simulator reject
///         (e.g. a start in contact is reported when simulating, naming the point).
SimulationProblem MakeSimulationProblem(const io::Scenario& scenario);

}  // namespace pliant::app
