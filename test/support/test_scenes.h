// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The thesis scenes built in code, for tests: the low-resolution triple wall with the hockey
/// puck (research notes §1.10, WPI-ARC deformable_astar main.cpp as read in our notes) and our
/// reconstruction of the 6-DoF cube-through-a-wall scene. data/scenarios/*.cfg describe the
/// same scenes in the scenario format; test/io checks that both agree cell for cell.
#pragma once

#include <memory>
#include <vector>

#include <pliant/deform.h>

namespace pliant::test {

/// Every out-of-bounds policy, for tests that must hold under each.
inline constexpr deform::OutOfBoundsPolicy kOutOfBoundsPolicies[] = {
    deform::OutOfBoundsPolicy::kFree, deform::OutOfBoundsPolicy::kRigid, deform::OutOfBoundsPolicy::kInfeasible};

/// Rigid = S 1, D 0; soft = S 0.5, D 0.5 (thesis §3.3.1).
inline deform::DeformationVoxel Rigid(std::uint32_t id) { return {0.0f, 1.0f, id}; }
inline deform::DeformationVoxel Soft(std::uint32_t id) { return {0.5f, 0.5f, id}; }

/// A scene: environment, body, start and goal body positions (world, metres).
struct TestScene {
  std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> environment;
  std::shared_ptr<deform::PointBody> body;
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
};

/// The scene's cost model with the given out-of-bounds policy and gradient weight.
inline deform::DeformationCostModel MakeModel(const TestScene& scene, deform::OutOfBoundsPolicy policy,
                                              double infeasible_weight = 1.0) {
  deform::DeformationCostModelParams params;
  params.out_of_bounds = policy;
  params.infeasible_point_weight = infeasible_weight;
  return deform::DeformationCostModel(scene.environment, scene.body, params);
}

/// X_WB with translation p and rotation R.
inline Eigen::Isometry3d At(const Eigen::Vector3d& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

/// An axis-aligned box from cell `lo` (inclusive) to `hi` (exclusive) of a grid at the origin.
inline deform::MaterialShape CellBox(const std::string& name, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                                     double resolution, const deform::DeformationVoxel& material) {
  deform::MaterialShape s;
  s.name = name;
  s.size = (hi - lo).cast<double>() * resolution;
  s.pose.translation() = 0.5 * (hi + lo).cast<double>() * resolution;
  s.material = material;
  return s;
}

/// Triple wall, 30×66×30 cells of 8 mm. `option` 0: rigid env & rigid robot, 1: soft env &
/// rigid robot, 2: rigid env & soft robot, 3: soft & soft. Start cell (24,6,24), goal (6,60,24).
inline TestScene TripleWall(int option) {
  const double r = 0.008;
  const deform::DeformationVoxel wall = (option == 1 || option == 3) ? Soft(1) : Rigid(1);
  const deform::DeformationVoxel robot = (option == 2 || option == 3) ? Soft(0) : Rigid(0);
  const deform::DeformationVoxel empty = deform::DeformationVoxel::Empty();
  std::vector<deform::MaterialShape> shapes;
  const int wall_y[3] = {12, 30, 48};
  for (int w = 0; w < 3; ++w) {
    const int y0 = wall_y[w], y1 = y0 + 6;
    shapes.push_back(CellBox("wall", {0, y0, 0}, {30, y1, 30}, r, wall));
    if (w == 1) shapes.push_back(CellBox("big_hole", {0, y0, 18}, {30, y1, 30}, r, empty));
    else shapes.push_back(CellBox("big_hole", {0, y0, 0}, {30, y1, 12}, r, empty));
    shapes.push_back(CellBox("little_hole", {12, y0, 12}, {18, y1, 18}, r, empty));
    if (w == 0) shapes.push_back(CellBox("tiny_hole", {15, y0, 27}, {18, y1, 30}, r, empty));
    if (w == 2) shapes.push_back(CellBox("tiny_hole", {12, y0, 27}, {15, y1, 30}, r, empty));
  }
  TestScene scene;
  scene.environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), r, {30, 66, 30}), empty);
  deform::RasterizeShapes(shapes, 0.0, scene.environment.get());
  // Hockey puck: 9×9×3 robot grid with centre cell (5,5,1); a cell is filled if its (i,j) is
  // within 4.5 cells of (5,5). Empty cells are kept (they take part in the bounds test).
  deform::MaterialShape puck;
  puck.name = "puck";
  puck.kind = deform::ShapeKind::kCylinder;
  puck.radius = 4.5 * r;
  puck.length = 3.0 * r;
  puck.material = robot;
  deform::PointBodySamplingParams sampling;
  sampling.include_empty = true;
  sampling.use_lattice_range = true;
  sampling.lattice_min = Eigen::Vector3i(-5, -5, -1);
  sampling.lattice_max = Eigen::Vector3i(3, 3, 1);
  scene.body = std::make_shared<deform::PointBody>(deform::PointBody::FromShapes({puck}, r, sampling));
  scene.start = Eigen::Vector3d(24.5, 6.5, 24.5) * r;
  scene.goal = Eigen::Vector3d(6.5, 60.5, 24.5) * r;
  return scene;
}

/// Cube through a rigid wall with two square holes (our reconstruction, docs/file_formats.md):
/// 48³ cells of 1 cm; wall z ∈ [0.22, 0.26) m; hole A (x 0.16, side 0.06 m) is smaller than
/// the cube, so only a deformable cube passes it, at a cost; hole B (x 0.34, side 0.1125 m)
/// is 12.5 % larger than the 0.1 m cube and free. Cube: 5×5×5 points 2 cm apart,
/// D 0.5 S 1 with a rigid core point (D 0, S 2); `rigid_cube` makes every point D 0 S 1.
inline TestScene CubeWall(bool rigid_cube) {
  const double r = 0.01;
  const deform::DeformationVoxel empty = deform::DeformationVoxel::Empty();
  std::vector<deform::MaterialShape> shapes;
  deform::MaterialShape wall;
  wall.name = "wall";
  wall.size = Eigen::Vector3d(0.48, 0.48, 0.04);
  wall.pose.translation() = Eigen::Vector3d(0.24, 0.24, 0.24);
  wall.material = Rigid(1);
  shapes.push_back(wall);
  deform::MaterialShape hole_a = wall;
  hole_a.name = "hole_a";
  hole_a.size = Eigen::Vector3d(0.06, 0.06, 0.04);
  hole_a.pose.translation() = Eigen::Vector3d(0.16, 0.24, 0.24);
  hole_a.material = empty;
  shapes.push_back(hole_a);
  deform::MaterialShape hole_b = hole_a;
  hole_b.name = "hole_b";
  hole_b.size = Eigen::Vector3d(0.1125, 0.1125, 0.04);
  hole_b.pose.translation() = Eigen::Vector3d(0.34, 0.24, 0.24);
  shapes.push_back(hole_b);
  TestScene scene;
  scene.environment = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), r, {48, 48, 48}), empty);
  deform::RasterizeShapes(shapes, 0.0, scene.environment.get());
  deform::MaterialShape shell;
  shell.name = "shell";
  shell.size = Eigen::Vector3d::Constant(0.1);
  shell.material = rigid_cube ? deform::DeformationVoxel{0.0f, 1.0f, 0} : deform::DeformationVoxel{0.5f, 1.0f, 0};
  deform::MaterialShape core = shell;
  core.name = "core";
  core.size = Eigen::Vector3d::Constant(0.02);
  core.material = rigid_cube ? shell.material : deform::DeformationVoxel{0.0f, 2.0f, 0};
  scene.body = std::make_shared<deform::PointBody>(deform::PointBody::FromShapes({shell, core}, 0.02));
  scene.start = Eigen::Vector3d(0.16, 0.24, 0.10);
  scene.goal = Eigen::Vector3d(0.16, 0.24, 0.38);
  return scene;
}

}  // namespace pliant::test
