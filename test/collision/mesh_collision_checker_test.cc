// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// MeshCollisionChecker against analytic box/box cases.
#include <pliant/collision/mesh_collision_checker.h>

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/test_meshes.h"

namespace pliant::collision {
namespace {

using test::MakeBoxMesh;

Eigen::Isometry3d PoseAt(double x, double y = 0.0, double z = 0.0, double yaw = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, y, z);
  return X;
}

// Unit robot cube [-0.5, 0.5]^3 against the fixed box [1, 3] x [-1, 1] x [-1, 1].
class BoxBoxTest : public ::testing::Test {
 protected:
  const MeshCollisionChecker checker{MakeBoxMesh(Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5)),
                                     MakeBoxMesh(Eigen::Vector3d(1, -1, -1), Eigen::Vector3d(3, 1, 1))};
};

TEST_F(BoxBoxTest, SeparatedBoxesAreFreeAtTheAnalyticDistance) {
  EXPECT_FALSE(checker.Collides(PoseAt(0.0)));
  EXPECT_NEAR(checker.Distance(PoseAt(0.0)), 0.5, 1e-9);  // faces at x = 0.5 and x = 1
  EXPECT_NEAR(checker.Distance(PoseAt(0.2)), 0.3, 1e-9);
  EXPECT_NEAR(checker.Distance(PoseAt(0.0, 0.0, 2.0)), std::sqrt(0.5 * 0.5 + 0.5 * 0.5), 1e-9);  // edge to edge
  EXPECT_DOUBLE_EQ(checker.MaxContactDepth(PoseAt(0.0)), 0.0);
}

TEST_F(BoxBoxTest, OverlappingBoxesCollide) {
  EXPECT_TRUE(checker.Collides(PoseAt(0.6)));            // 0.1 overlap along x
  EXPECT_TRUE(checker.Collides(PoseAt(2.0, 0.0, 1.4)));  // 0.1 overlap along z
  EXPECT_DOUBLE_EQ(checker.Distance(PoseAt(0.6)), 0.0);
  EXPECT_GT(checker.MaxContactDepth(PoseAt(0.6)), 0.0);
  EXPECT_LE(checker.MaxContactDepth(PoseAt(0.6)), 1.0 + 1e-9);  // never deeper than the robot is wide
}

TEST_F(BoxBoxTest, RotationDecidesNearTheFace) {
  // At x = 0.4 the face is 0.1 away; rotated 45° about z the cube's corner reaches 0.4 + √0.5.
  EXPECT_FALSE(checker.Collides(PoseAt(0.4)));
  EXPECT_TRUE(checker.Collides(PoseAt(0.4, 0.0, 0.0, M_PI / 4)));
  EXPECT_NEAR(checker.Distance(PoseAt(0.0, 0.0, 0.0, M_PI / 4)), 1.0 - std::sqrt(0.5), 1e-9);
}

TEST_F(BoxBoxTest, SurfaceSemanticsAndNonFinitePoses) {
  // A robot entirely inside a closed box touches no triangle: FCL meshes are surfaces.
  EXPECT_FALSE(checker.Collides(PoseAt(2.0)));
  Eigen::Isometry3d bad = PoseAt(0.0);
  bad.translation().x() = std::nan("");
  EXPECT_TRUE(checker.Collides(bad));
  EXPECT_THROW((void)checker.Distance(bad), std::invalid_argument);
}

TEST(MeshCollisionCheckerTest, EmptyEnvironmentNeverCollides) {
  const MeshCollisionChecker checker(MakeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()), {});
  EXPECT_FALSE(checker.Collides(PoseAt(0.0)));
  EXPECT_EQ(checker.num_environment_triangles(), 0u);
  EXPECT_TRUE(std::isinf(checker.Distance(PoseAt(0.0))));
}

TEST(MeshCollisionCheckerTest, RejectsBadMeshes) {
  const model::TriangleMesh box = MakeBoxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_THROW(MeshCollisionChecker(model::TriangleMesh{}, box), std::invalid_argument);
  model::TriangleMesh broken = box;
  broken.triangles.emplace_back(0, 1, 99);
  EXPECT_THROW(MeshCollisionChecker(box, broken), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::collision
