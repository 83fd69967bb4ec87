// SPDX-License-Identifier: BSD-3-Clause
// The cost of deformation (Eq. 3.1) of a deformable cube pushed into a rigid wall with a hole,
// the contacts it makes, and the C-space gradient (Eq. 3.2) that pushes it out again.
// Run: build/examples/deformation_cost
#include <iostream>
#include <memory>

#include <pliant/deform.h>

int main() {
  using namespace pliant;
  // 40 × 40 × 40 cells of 1 cm; a rigid wall at z = 0.2 m with a 6 cm hole.
  const grid::GridGeometry geometry(Eigen::Isometry3d::Identity(), 0.01, {40, 40, 40});
  auto environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(geometry, deform::DeformationVoxel::Empty());
  deform::MaterialShape wall, hole;
  wall.name = "wall";
  wall.size = Eigen::Vector3d(0.4, 0.4, 0.04);
  wall.pose.translation() = Eigen::Vector3d(0.2, 0.2, 0.2);
  wall.material = deform::DeformationVoxel::Rigid(1.0f, /*object_id=*/1);
  hole = wall;
  hole.name = "hole";
  hole.size = Eigen::Vector3d(0.06, 0.06, 0.04);
  hole.material = deform::DeformationVoxel::Empty();
  deform::RasterizeShapes({wall, hole}, /*padding=*/0.0, environment.get());

  // The thesis' cube: 5 × 5 × 5 points, soft shell (D 0.5, S 1) around a rigid core (D 0, S 2).
  deform::MaterialShape shell, core;
  shell.name = "shell";
  shell.size = Eigen::Vector3d::Constant(0.1);
  shell.material = {0.5f, 1.0f, 0};
  core = shell;
  core.name = "core";
  core.size = Eigen::Vector3d::Constant(0.02);
  core.material = {0.0f, 2.0f, 0};
  auto body = std::make_shared<deform::PointBody>(deform::PointBody::FromShapes({shell, core}, 0.02));
  const deform::DeformationCostModel model(environment, body);

  for (double x : {0.20, 0.21, 0.23}) {  // centred in the hole, then sliding sideways
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.translation() = Eigen::Vector3d(x, 0.2, 0.2);
    const deform::StateCost cost = model.EvaluateState(X_WB);
    const deform::SpatialGradient gradient = model.ComputeCostGradient(X_WB);
    std::cout << "x = " << x << ": " << (cost.feasible ? "feasible" : "infeasible") << ", cost " << cost.cost
              << ", contacts " << model.ComputeContacts(X_WB).size() << ", push −∂E/∂t = ("
              << -gradient.head<3>().transpose() << ")\n";
  }
  return 0;
}
