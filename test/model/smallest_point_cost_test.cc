// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of smallest_point_cost.h: the smallest positive Eq. 3.1 pair cost over the
/// environment's and the body's materials, including the out-of-grid material.
#include <pliant/model/smallest_point_cost.h>

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/model/rigid_body_cost_model.h>

namespace pliant::model {
namespace {

using deform::DeformationVoxel;

// A 4-cell row: empty, soft (D 0.5, S s1), soft (D 0.5, S s2), rigid (S 1) or empty; a body of
// the given point materials.
double Smallest(float s1, float s2, const std::vector<DeformationVoxel>& body_materials,
                deform::OutOfBoundsPolicy out_of_bounds = deform::OutOfBoundsPolicy::kInfeasible,
                bool rigid_cell = true) {
  auto grid = std::make_shared<grid::VoxelGrid<DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), 0.01, {4, 1, 1}), DeformationVoxel::Empty());
  (*grid)[1] = DeformationVoxel{0.5f, s1, 1};
  (*grid)[2] = DeformationVoxel{0.5f, s2, 2};
  if (rigid_cell) (*grid)[3] = DeformationVoxel::Rigid(1.0f, 3);
  std::vector<Eigen::Vector3d> points(body_materials.size(), Eigen::Vector3d::Zero());
  auto body = std::make_shared<deform::PointBody>(points, body_materials);
  deform::DeformationCostModelParams params;
  params.out_of_bounds = out_of_bounds;
  auto model = std::make_shared<deform::DeformationCostModel>(grid, body, params);
  return SmallestPointCost(RigidBodyCostModel(model, RigidBodyPoseMap(RigidBodySpace::kTranslation3)));
}

TEST(SmallestPointCost, RigidBodyPaysTheSoftestSensitivity) {
  EXPECT_DOUBLE_EQ(Smallest(3.0f, 5.0f, {DeformationVoxel::Rigid(0.0f)}), 3.0);
  EXPECT_DOUBLE_EQ(Smallest(5.0f, 0.25f, {DeformationVoxel::Rigid(0.0f)}), 0.25);
}

TEST(SmallestPointCost, SoftBodyPointsShareTheCost) {
  // A D 0.5, S 1 point against the rigid cell pays its own S (1); against a D 0.5, S 3 cell
  // the average 2; the cheapest pair wins.
  EXPECT_DOUBLE_EQ(Smallest(3.0f, 5.0f, {DeformationVoxel{0.5f, 1.0f, 0}}), 1.0);
  // Two point materials: the rigid one (S 0) pays 3 in the S 3 cell, the soft one at least 1.
  EXPECT_DOUBLE_EQ(Smallest(3.0f, 5.0f, {DeformationVoxel::Rigid(0.0f), DeformationVoxel{0.5f, 1.0f, 0}}), 1.0);
}

TEST(SmallestPointCost, OutOfGridMaterialCounts) {
  // No rigid cell; the S 10 cells charge a D 0.5, S 0.5 point 5.25. Under kRigid the outside
  // is DeformationVoxel::Rigid(1), where that point pays its own S, 0.5.
  const std::vector<DeformationVoxel> soft_point{DeformationVoxel{0.5f, 0.5f, 0}};
  EXPECT_DOUBLE_EQ(Smallest(10.0f, 10.0f, soft_point, deform::OutOfBoundsPolicy::kInfeasible, false), 5.25);
  EXPECT_DOUBLE_EQ(Smallest(10.0f, 10.0f, soft_point, deform::OutOfBoundsPolicy::kRigid, false), 0.5);
}

TEST(SmallestPointCost, NothingCostsAnythingGivesZero) {
  // Soft cells with S 0 and a rigid point: every pair costs 0 or is infeasible.
  EXPECT_DOUBLE_EQ(Smallest(0.0f, 0.0f, {DeformationVoxel::Rigid(0.0f)}), 0.0);
}

}  // namespace
}  // namespace pliant::model
