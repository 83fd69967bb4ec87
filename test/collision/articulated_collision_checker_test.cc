// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// ArticulatedCollisionChecker on the planar folding arm (test/data/urdf/folding_arm.urdf):
/// which pairs are checked (adjacent, welded and geometry-less links excluded), the exact pairs
/// of a folded pose, the pair list, the environment, threads and bad inputs.
#include <pliant/collision/articulated_collision_checker.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/collision/mesh_collision_checker.h>
#include <pliant/io/robot_loader.h>
#include <pliant/model/forward_kinematics.h>
#include <pliant/model/shape_mesh.h>

#include "pliant_test/test_data.h"
#include "support/expect_throws_message.h"

namespace pliant::collision {
namespace {

using Pairs = std::vector<std::pair<int, int>>;

// Link indices of the folding arm (URDF order, depth first).
constexpr int kBase = 0, kL1 = 1, kL2 = 2, kWrist = 3, kL3 = 4, kFlange = 5, kTool = 6;

class FoldingArm : public ::testing::Test {
 protected:
  FoldingArm() : tree_(io::LoadRobot(std::string(PLIANT_TEST_FIXTURE_DIR) + "/urdf/folding_arm.urdf")), data_(tree_) {
    meshes_.resize(static_cast<std::size_t>(tree_.num_links()));
    for (int l = 0; l < tree_.num_links(); ++l)
      for (const model::CollisionGeometry& g : tree_.link(l).collisions)
        model::AppendMesh(model::MakeGeometryMesh(g), &meshes_[static_cast<std::size_t>(l)]);
    // A 10 cm cube the arm reaches when it points along +y (j1 = π/2).
    environment_ = model::TransformMesh(model::MakeBoxMesh(Eigen::Vector3d::Constant(0.1)),
                                        Eigen::Affine3d(Eigen::Translation3d(0.0, 0.5, 0.08)));
  }
  const std::vector<Eigen::Isometry3d>& Poses(double q1, double q2, double q3, double q4) {
    model::ForwardKinematics(tree_, Eigen::Vector4d(q1, q2, q3, q4), &data_);
    return data_.X_WL;
  }
  static std::vector<std::string> Names(const std::vector<LinkCollision>& collisions) {
    std::vector<std::string> names;
    for (const LinkCollision& c : collisions) names.push_back(c.link_name + "-" + c.other_name);
    return names;
  }

  model::KinematicTree tree_;
  model::KinematicData data_;
  std::vector<model::TriangleMesh> meshes_;
  model::TriangleMesh environment_;
};

TEST_F(FoldingArm, ChecksOnlyNonAdjacentPairsOfLinksWithGeometry) {
  ASSERT_EQ(tree_.num_links(), 7);
  ASSERT_EQ(tree_.link(kWrist).name, "wrist");
  ASSERT_EQ(tree_.link(kFlange).name, "flange");
  const ArticulatedCollisionChecker checker(tree_, meshes_, environment_);
  EXPECT_EQ(checker.geometry_links(), (std::vector<int>{kBase, kL1, kL2, kL3, kTool}));
  // Excluded: parent-child (base-l1, l1-l2), l2-l3 (joined through the geometry-less wrist),
  // l2-tool (tool is welded to l3), l3-tool (welded through the geometry-less flange).
  EXPECT_EQ(checker.self_pairs(), (Pairs{{kBase, kL2}, {kBase, kL3}, {kBase, kTool}, {kL1, kL3}, {kL1, kTool}}));
  EXPECT_EQ(checker.num_links(), 7);
  EXPECT_EQ(checker.link_name(kTool), "tool");
  EXPECT_EQ(checker.num_environment_triangles(), 12u);
}

TEST_F(FoldingArm, AGeometryLessLinkSeparatesNothingButAGeometricOneDoes) {
  std::vector<bool> has_geometry(7, false);
  for (int l : {kBase, kL1, kL2, kL3, kTool}) has_geometry[l] = true;
  EXPECT_EQ(ComputeSelfCollisionPairs(tree_, has_geometry, {}),
            (Pairs{{kBase, kL2}, {kBase, kL3}, {kBase, kTool}, {kL1, kL3}, {kL1, kTool}}));
  has_geometry[kWrist] = true;  // now l2-wrist and wrist-l3 are the adjacent pairs; l2-l3 is checked
  const Pairs pairs = ComputeSelfCollisionPairs(tree_, has_geometry, {});
  EXPECT_EQ(pairs, (Pairs{{kBase, kL2}, {kBase, kWrist}, {kBase, kL3}, {kBase, kTool}, {kL1, kWrist}, {kL1, kL3},
                          {kL1, kTool}, {kL2, kL3}, {kL2, kTool}}));
}

TEST_F(FoldingArm, FoldedArmCollidesExactlyInTheNonAdjacentPair) {
  const ArticulatedCollisionChecker checker(tree_, meshes_, environment_);
  EXPECT_FALSE(checker.Collides(Poses(0, 0, 0, 0)));
  EXPECT_FALSE(checker.FindCollision(Poses(0, 0, 0, 0)).has_value());
  // Folded twice: l2 lies back over l1 and l3 crosses l1 at x ≈ 0.14 m.
  const std::vector<Eigen::Isometry3d>& X_WL = Poses(0, 2.84, 2.84, 0);
  EXPECT_TRUE(checker.Collides(X_WL));
  EXPECT_EQ(Names(checker.FindCollisions(X_WL)), (std::vector<std::string>{"l1-l3"}));
  const std::optional<LinkCollision> first = checker.FindCollision(X_WL);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->link, kL1);
  EXPECT_EQ(first->other, kL3);
  // The excluded pairs do overlap there (so the exclusion, not the geometry, keeps them out).
  auto overlap = [&](int a, int b) {
    const MeshCollisionChecker pair(meshes_[static_cast<std::size_t>(a)],
                                    model::TransformMesh(meshes_[static_cast<std::size_t>(b)],
                                                         Eigen::Affine3d(X_WL[static_cast<std::size_t>(b)].matrix())));
    return pair.Collides(X_WL[static_cast<std::size_t>(a)]);
  };
  EXPECT_TRUE(overlap(kL1, kL2));   // parent-child
  EXPECT_TRUE(overlap(kL2, kL3));   // through the geometry-less wrist
  EXPECT_TRUE(overlap(kL3, kTool)); // welded
  EXPECT_TRUE(overlap(kL1, kL3));
  EXPECT_FALSE(overlap(kL1, kTool));
}

TEST_F(FoldingArm, ThePairListSuppressesAPairInEitherOrder) {
  ArticulatedCollisionOptions options;
  options.ignored_pairs = {{"l3", "l1"}, {"wrist", "base"}};  // wrist has no geometry: no effect
  const ArticulatedCollisionChecker checker(tree_, meshes_, environment_, options);
  EXPECT_EQ(checker.self_pairs(), (Pairs{{kBase, kL2}, {kBase, kL3}, {kBase, kTool}, {kL1, kTool}}));
  EXPECT_FALSE(checker.Collides(Poses(0, 2.84, 2.84, 0)));
}

TEST_F(FoldingArm, SelfCollisionOffStillChecksTheEnvironment) {
  ArticulatedCollisionOptions options;
  options.self_collision = false;
  const ArticulatedCollisionChecker checker(tree_, meshes_, environment_, options);
  EXPECT_TRUE(checker.self_pairs().empty());
  EXPECT_FALSE(checker.Collides(Poses(0, 2.84, 2.84, 0)));
  EXPECT_EQ(Names(checker.FindCollisions(Poses(M_PI / 2, 0, 0, 0))), (std::vector<std::string>{"l2-environment"}));
}

TEST_F(FoldingArm, EnvironmentCollisionNamesTheLink) {
  const ArticulatedCollisionChecker checker(tree_, meshes_, environment_);
  const std::optional<LinkCollision> c = checker.FindCollision(Poses(M_PI / 2, 0, 0, 0));
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->link, kL2);
  EXPECT_EQ(c->other, LinkCollision::kEnvironment);
  EXPECT_EQ(c->other_name, "environment");
  EXPECT_FALSE(checker.Collides(Poses(-M_PI / 2, 0, 0, 0)));
  // Without an environment nothing but self pairs can collide.
  const ArticulatedCollisionChecker bare(tree_, meshes_, model::TriangleMesh{});
  EXPECT_FALSE(bare.Collides(Poses(M_PI / 2, 0, 0, 0)));
  EXPECT_EQ(bare.num_environment_triangles(), 0u);
}

TEST_F(FoldingArm, ConcurrentQueriesAgreeWithSerialOnes) {
  const ArticulatedCollisionChecker checker(tree_, meshes_, environment_);
  std::vector<std::vector<Eigen::Isometry3d>> poses;
  std::vector<bool> expected;
  for (int i = 0; i < 64; ++i) {
    poses.push_back(Poses(0.05 * i, 2.9 * std::sin(0.37 * i), 2.9 * std::cos(0.23 * i), 0.0));
    expected.push_back(checker.Collides(poses.back()));
  }
  EXPECT_NE(std::count(expected.begin(), expected.end(), true), 0);
  EXPECT_NE(std::count(expected.begin(), expected.end(), false), 0);
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 20; ++round)
        for (std::size_t i = 0; i < poses.size(); ++i) mismatches[t] += checker.Collides(poses[i]) != expected[i];
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches, (std::vector<int>{0, 0, 0, 0}));
}

TEST_F(FoldingArm, RejectsBadInputs) {
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedCollisionChecker(tree_, {}, environment_),
                                 "0 link meshes for the 7 links of tree 'folding_arm'");
  ArticulatedCollisionOptions options;
  options.ignored_pairs = {{"l1", "nope"}};
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedCollisionChecker(tree_, meshes_, environment_, options),
                                 "ignored pair (l1, nope): robot 'folding_arm' has no link 'nope'");
  options.ignored_pairs = {{"l2", "l2"}};
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedCollisionChecker(tree_, meshes_, environment_, options),
                                 "ignored pair (l2, l2) names link 'l2' twice");
  options.self_collision = false;  // the list is checked even when it is not used
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedCollisionChecker(tree_, meshes_, environment_, options), "twice");
  std::vector<model::TriangleMesh> broken = meshes_;
  broken[kL2].triangles.push_back(Eigen::Vector3i(0, 1, 99));
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedCollisionChecker(tree_, broken, environment_),
                                 "mesh of link 'l2': triangle 12 refers to vertex 99 of 8");
  model::TriangleMesh bad_environment = environment_;
  bad_environment.vertices[0].x() = std::nan("");
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedCollisionChecker(tree_, meshes_, bad_environment),
                                 "environment: vertex 0 is not finite");

  const ArticulatedCollisionChecker checker(tree_, meshes_, environment_);
  PLIANT_EXPECT_INVALID_ARGUMENT(checker.Collides({}), "0 link poses for 7 links");
  std::vector<Eigen::Isometry3d> X_WL = Poses(0, 0, 0, 0);
  X_WL[kFlange].translation().x() = std::nan("");  // no geometry: ignored
  EXPECT_FALSE(checker.Collides(X_WL));
  X_WL[kL3].translation().x() = std::nan("");
  EXPECT_TRUE(checker.Collides(X_WL));
  const std::optional<LinkCollision> c = checker.FindCollision(X_WL);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->link, kL3);
  EXPECT_EQ(c->other, kL3);
}

}  // namespace
}  // namespace pliant::collision
