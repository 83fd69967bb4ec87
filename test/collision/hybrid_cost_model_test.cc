// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// HybridCostModel: rigid parts by exact FCL, soft parts by the deformation cost.
#include <pliant/collision/hybrid_cost_model.h>
#include <pliant/model/rigid_body_cost_model.h>

#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include <pliant/deform/material_shape.h>
#include <pliant/model/voxelize.h>

#include "support/test_meshes.h"

namespace pliant::collision {
namespace {

using test::MakeBoxMesh;

// Configuration of the R^3 body at (x, 0, 0).
Eigen::VectorXd StateAt(double x) { return Eigen::Vector3d(x, 0.0, 0.0); }

// Robot: cube [-0.25, 0.25]^3. Rigid wall x in [2, 2.5] (exact FCL); soft slab x in [-2, -1]
// (grid, D 0.5, S 2) in a grid covering x in [-3, 3].
class HybridCostModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const model::TriangleMesh robot = MakeBoxMesh(Eigen::Vector3d::Constant(-0.25), Eigen::Vector3d::Constant(0.25));
    const model::TriangleMesh wall = MakeBoxMesh(Eigen::Vector3d(2, -1, -1), Eigen::Vector3d(2.5, 1, 1));
    auto rigid = std::make_shared<const MeshCollisionChecker>(robot, wall);
    const grid::GridGeometry geometry(Eigen::Isometry3d(Eigen::Translation3d(-3, -1.5, -1.5)), 0.1,
                                      Eigen::Vector3i(60, 30, 30));
    auto grid =
        std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(geometry, deform::DeformationVoxel::Empty());
    const deform::DeformationVoxel soft_material{0.5f, 2.0f, 2u};
    model::RasterizeMesh(MakeBoxMesh(Eigen::Vector3d(-2, -1, -1), Eigen::Vector3d(-1, 1, 1)), soft_material, {},
                         grid.get());
    auto body = std::make_shared<deform::PointBody>(
        model::SampleMeshBody(robot, 0.1, deform::DeformationVoxel::Rigid(1.0f, 1u)));
    num_points_ = body->size();
    deform::DeformationCostModelParams params;
    params.out_of_bounds = deform::OutOfBoundsPolicy::kFree;
    soft_ = std::make_shared<const model::RigidBodyCostModel>(
        std::make_shared<const deform::DeformationCostModel>(grid, body, params),
        model::RigidBodyPoseMap(model::RigidBodySpace::kTranslation3));
    checker_ = std::make_unique<HybridCostModel>(soft_, rigid);
  }
  std::shared_ptr<const model::CostModel> soft_;
  std::unique_ptr<HybridCostModel> checker_;
  int num_points_ = 0;
};

TEST_F(HybridCostModelTest, RigidPartsAreExact) {
  // The robot's face is at x + 0.25; the wall starts at 2. Exact to well below a grid cell.
  EXPECT_TRUE(checker_->IsFeasible(StateAt(1.74)));
  EXPECT_FALSE(checker_->IsFeasible(StateAt(1.76)));
  EXPECT_FALSE(checker_->EvaluateState(StateAt(1.76)).feasible);
  EXPECT_DOUBLE_EQ(checker_->EvaluateState(StateAt(1.76)).cost, 0.0);
  EXPECT_DOUBLE_EQ(checker_->EvaluateState(StateAt(0.0)).cost, 0.0);  // free space
}

TEST_F(HybridCostModelTest, SoftPartsCostAndStayFeasible) {
  // Rigid robot (D 0) in soft material (D 0.5, S 2): every point pays D_e/(D_e+0)·S_e = 2.
  const deform::StateCost inside = checker_->EvaluateState(StateAt(-1.5));
  EXPECT_TRUE(inside.feasible);
  EXPECT_TRUE(checker_->IsFeasible(StateAt(-1.5)));
  EXPECT_DOUBLE_EQ(inside.cost, 2.0 * num_points_);
  EXPECT_EQ(inside.cost, checker_->soft().EvaluateState(StateAt(-1.5)).cost);
}

TEST_F(HybridCostModelTest, ClearanceIsTheSmallerOfExactAndSoft) {
  // Face at x + 0.25, wall at 2: exact distance 1.75 − x; the soft slab ends at −1, 1.25 + x
  // from the face at x − 0.25 (SDF, approximate to a cell).
  EXPECT_NEAR(checker_->Clearance(StateAt(1.0)), 0.75, 1e-4);
  EXPECT_LT(checker_->Clearance(StateAt(1.76)), 1e-6);
  EXPECT_TRUE(checker_->Collides(StateAt(1.76)));
  EXPECT_FALSE(checker_->Collides(StateAt(-1.5)));  // soft contact is no rigid collision
  EXPECT_FALSE(checker_->DescribeCollision(StateAt(1.76)).empty());
  EXPECT_TRUE(checker_->DescribeCollision(StateAt(0.0)).empty());
}

TEST_F(HybridCostModelTest, PathCostIsInfeasibleThroughRigidParts) {
  const std::vector<Eigen::VectorXd> through{StateAt(1.5), StateAt(1.8), StateAt(1.5)};
  EXPECT_FALSE(checker_->EvaluatePathCost(through, deform::PathCostVariant::kSweptOnce).feasible);
  const std::vector<Eigen::VectorXd> soft{StateAt(-1.5), StateAt(-1.5)};
  const deform::PathCost c = checker_->EvaluatePathCost(soft, deform::PathCostVariant::kPerState);
  EXPECT_TRUE(c.feasible);
  EXPECT_DOUBLE_EQ(c.cost, 2.0 * 2.0 * num_points_);
}

TEST(HybridCostModelConstructionTest, NeedsASoftModel) {
  EXPECT_THROW(HybridCostModel(nullptr, std::shared_ptr<const MeshCollisionChecker>()), std::invalid_argument);
  EXPECT_THROW(HybridCostModel(nullptr, std::shared_ptr<const ArticulatedCollisionChecker>()), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::collision
