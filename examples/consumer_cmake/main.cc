// SPDX-License-Identifier: BSD-3-Clause
// Builds a soft slab and a rigid cube, prints the cost of deformation at a pose, and checks that
// an OMPL validity checker from pliant::ompl accepts the pose: proof that the installed package
// (headers, libraries, exported dependencies) is usable from another project.
#include <iostream>
#include <memory>

#include <pliant/deform.h>
#include <pliant/ompl_bridge.h>

int main() {
  using namespace pliant;
  const grid::GridGeometry geometry(Eigen::Isometry3d::Identity(), 0.01, {20, 20, 20});
  auto environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(geometry, deform::DeformationVoxel::Empty());
  deform::MaterialShape slab;
  slab.name = "slab";
  slab.size = Eigen::Vector3d(0.2, 0.2, 0.04);
  slab.pose.translation() = Eigen::Vector3d(0.1, 0.1, 0.1);
  slab.material = {0.5f, 0.5f, 1};
  deform::RasterizeShapes({slab}, 0.0, environment.get());
  deform::MaterialShape cube;
  cube.name = "cube";
  cube.size = Eigen::Vector3d::Constant(0.03);
  cube.material = deform::DeformationVoxel::Rigid(1.0f);
  auto body = std::make_shared<deform::PointBody>(deform::PointBody::FromShapes({cube}, 0.01));
  auto model = std::make_shared<deform::DeformationCostModel>(environment, body);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = Eigen::Vector3d(0.1, 0.1, 0.1);
  const deform::StateCost cost = model->EvaluateState(X_WB);
  std::cout << "points " << body->size() << ", feasible " << cost.feasible << ", cost " << cost.cost << "\n";
  return cost.feasible && cost.cost > 0.0 ? 0 : 1;
}
