// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of per-link point bodies and ArticulatedCostModel: the arm's cost is the sum of its
/// links' rigid-body costs, and its C-space gradient (Eq. 3.2 for R^n) matches finite
/// differences of the frozen-weight penetration energy on a small scene.
#include <pliant/model/articulated_cost_model.h>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>
#include <pliant/deform/material_shape.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/test_robots.h"
#include "support/test_scenes.h"

namespace pliant::model {
namespace {

using test::MatrixNear;
using test::XyzRpy;

constexpr double kResolution = 0.01;

// 40³ cells of 1 cm at the origin: a soft slab (x > 0.26) and a small rigid block on it.
std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> MakeEnvironment() {
  const grid::GridGeometry geometry(Eigen::Isometry3d::Identity(), kResolution, grid::GridIndex(40, 40, 40));
  auto env = std::make_shared<grid::VoxelGrid<deform::DeformationVoxel>>(geometry, deform::DeformationVoxel::Empty());
  deform::RasterizeShapes({test::CellBox("slab", {26, 0, 0}, {40, 40, 40}, kResolution, test::Soft(1)),
                           test::CellBox("block", {26, 30, 0}, {30, 34, 8}, kResolution, test::Rigid(2))},
                          0.0, env.get());
  return env;
}

const Eigen::Isometry3d kBase = XyzRpy({0.2, 0.2, 0.05}, {0, 0, 0});

TEST(MakePrimitivePointBodies, SamplesEachLinksPrimitivesInItsFrame) {
  const KinematicTree tree = test::MakeTestArm();
  PrimitivePointBodyParams params;
  params.resolution = kResolution;
  const ArticulatedPointBody body = MakePrimitivePointBodies(tree, params);
  ASSERT_EQ(body.num_links(), tree.num_links());
  EXPECT_EQ(body.link_body(tree.LinkIndex("base")), nullptr);
  EXPECT_EQ(body.link_body(tree.LinkIndex("sensor")), nullptr);
  // The sphere (r 2.5 cm, centred on l3's origin): lattice points k·1 cm with |k|² ≤ 6.25.
  const auto& sphere = body.link_body(tree.LinkIndex("l3"));
  ASSERT_NE(sphere, nullptr);
  int expected = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k) expected += i * i + j * j + k * k <= 6 ? 1 : 0;
  EXPECT_EQ(sphere->size(), expected);
  for (int i = 0; i < sphere->size(); ++i) EXPECT_LE(sphere->point(i).norm(), 0.025 + 1e-6);
  // The box of l1 (3 × 3 × 10 cm, centred at z = 5 cm): 3 × 3 × 11 lattice points.
  EXPECT_EQ(body.link_body(tree.LinkIndex("l1"))->size(), 3 * 3 * 11);
  int total = 0;
  for (int l = 0; l < body.num_links(); ++l) total += body.link_body(l) ? body.link_body(l)->size() : 0;
  EXPECT_EQ(body.num_points(), total);
}

TEST(MakePrimitivePointBodies, RejectsMeshesUnlessSkippedAndBodilessTrees) {
  KinematicTreeBuilder b("meshy");
  CollisionGeometry mesh;
  mesh.type = GeometryType::kMesh;
  mesh.mesh_path = "/robots/link.stl";
  b.AddLink("base", {mesh, test::Sphere(0.02, Eigen::Isometry3d::Identity())});
  b.AddLink("empty");
  b.AddJoint(test::MakeJoint("j", JointType::kRevolute, "base", "empty", Eigen::Isometry3d::Identity()));
  const KinematicTree tree = b.Build();
  PrimitivePointBodyParams params;
  PLIANT_EXPECT_INVALID_ARGUMENT(MakePrimitivePointBodies(tree, params),
                                 "link 'base' has mesh collision geometry '/robots/link.stl'");
  params.skip_meshes = true;
  EXPECT_GT(MakePrimitivePointBodies(tree, params).link_body(0)->size(), 0);
  params.resolution = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(MakePrimitivePointBodies(tree, params),
                                 "link 'base': PointBody::FromShapes: resolution");
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedPointBody(tree, {nullptr, nullptr}), "no link of tree 'meshy' has a body");
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedPointBody(tree, {nullptr}), "1 bodies for the 2 links");
}

class ArticulatedCostModelTest : public ::testing::Test {
 protected:
  ArticulatedCostModelTest()
      : tree_(std::make_shared<const KinematicTree>(test::MakeTestArm())),
        body_(MakePrimitivePointBodies(*tree_, Params())),
        environment_(MakeEnvironment()),
        model_(tree_, body_, environment_, deform::DeformationCostModelParams{}) {}

  static PrimitivePointBodyParams Params() {
    PrimitivePointBodyParams p;
    p.resolution = kResolution;
    p.material = deform::DeformationVoxel::Rigid(1.0f);
    return p;
  }

  // True if a contact lies within `margin` cells of a plane through SDF cell centres (where
  // the trilinear interpolant has a kink and finite differences mean nothing).
  bool NearKink(const KinematicData& data, double margin) const {
    for (const LinkContact& c : model_.ComputeContacts(data)) {
      const Eigen::Vector3d u = c.contact.p_W / kResolution - Eigen::Vector3d::Constant(0.5);
      for (int a = 0; a < 3; ++a)
        if (std::abs(u[a] - std::round(u[a])) < margin) return true;
    }
    return false;
  }

  std::shared_ptr<const KinematicTree> tree_;
  ArticulatedPointBody body_;
  std::shared_ptr<grid::VoxelGrid<deform::DeformationVoxel>> environment_;
  ArticulatedCostModel model_;
};

TEST_F(ArticulatedCostModelTest, CostIsTheSumOfIndependentLinkModelsAtTheLinkPoses) {
  std::vector<std::optional<deform::DeformationCostModel>> alone(static_cast<std::size_t>(tree_->num_links()));
  for (int l = 0; l < tree_->num_links(); ++l)
    if (body_.link_body(l)) alone[l].emplace(environment_, body_.link_body(l));  // each with its own SDF
  core::Rng rng(3);
  KinematicData data(*tree_);
  int feasible_with_cost = 0, infeasible = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // Drawn one by one (in GCC's order): argument evaluation order differs between compilers.
    const double q3 = rng.Uniform(-3, 3), q2 = rng.Uniform(0, 0.05), q1 = rng.Uniform(-1, 1.5);
    const Eigen::Vector4d q(rng.Uniform(-2, 2), q1, q2, q3);
    ForwardKinematics(*tree_, q, &data, kBase);
    double cost = 0.0;
    bool feasible = true;
    for (int l = 0; l < tree_->num_links(); ++l) {
      if (!alone[l]) continue;
      const deform::StateCost c = alone[l]->EvaluateState(data.X_WL[l]);
      feasible = feasible && c.feasible;
      cost += c.cost;
    }
    const deform::StateCost arm = model_.EvaluateState(data);
    ASSERT_EQ(arm.feasible, feasible);
    if (feasible) {
      EXPECT_NEAR(arm.cost, cost, 1e-9 * std::max(1.0, cost));
      feasible_with_cost += cost > 0.0 ? 1 : 0;
    } else {
      EXPECT_EQ(arm.cost, 0.0);
      EXPECT_GE(arm.num_infeasible_points + arm.num_out_of_bounds_points, 1);
      ++infeasible;
    }
  }
  EXPECT_GT(feasible_with_cost, 5);  // the scene exercises both outcomes
  EXPECT_GT(infeasible, 0);
  // Link models share one SDF (built once) and match a stand-alone model's.
  const deform::DeformationCostModel* l1 = model_.link_model(tree_->LinkIndex("l1"));
  const deform::DeformationCostModel* l2 = model_.link_model(tree_->LinkIndex("l2"));
  ASSERT_NE(l1, nullptr);
  EXPECT_EQ(&l1->sdf(), &l2->sdf());
  EXPECT_EQ(model_.link_model(0), nullptr);
}

TEST_F(ArticulatedCostModelTest, GradientMatchesFiniteDifferencesOfThePenetrationEnergy) {
  core::Rng rng(5);
  KinematicData data(*tree_), probe(*tree_);
  int checked = 0;
  for (int trial = 0; trial < 2000 && checked < 12; ++trial) {
    const Eigen::Vector4d q(rng.Uniform(-2, 2), rng.Uniform(-1, 1.5), rng.Uniform(0.005, 0.045), rng.Uniform(-3, 3));
    ForwardKinematics(*tree_, q, &data, kBase);
    if (!model_.EvaluateState(data).feasible || model_.ComputeContacts(data).size() < 4 || NearKink(data, 2e-3))
      continue;
    const Eigen::VectorXd gradient = model_.ComputeCostGradient(data);
    ASSERT_GT(gradient.norm(), 0.0);
    Eigen::VectorXd fd(4);
    const double h = 1e-7;
    for (int k = 0; k < 4; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      ForwardKinematics(*tree_, qp, &probe, kBase);
      const double ep = model_.PenetrationEnergy(probe, data);
      ForwardKinematics(*tree_, qm, &probe, kBase);
      fd[k] = (ep - model_.PenetrationEnergy(probe, data)) / (2 * h);
    }
    EXPECT_TRUE(MatrixNear(gradient, fd, 1e-5 * std::max(1.0, gradient.norm()))) << "q = " << q.transpose();
    ++checked;
  }
  EXPECT_EQ(checked, 12);
}

TEST_F(ArticulatedCostModelTest, GradientDescentLowersTheEnergy) {
  // One small step along −∇E from a configuration in contact lowers E (weights frozen).
  core::Rng rng(9);
  KinematicData data(*tree_), stepped(*tree_);
  int checked = 0;
  for (int trial = 0; trial < 2000 && checked < 5; ++trial) {
    const Eigen::Vector4d q(rng.Uniform(-2, 2), rng.Uniform(-1, 1.5), rng.Uniform(0.005, 0.045), rng.Uniform(-3, 3));
    ForwardKinematics(*tree_, q, &data, kBase);
    if (model_.ComputeContacts(data).size() < 4) continue;
    const Eigen::VectorXd g = model_.ComputeCostGradient(data);
    if (g.norm() == 0.0) continue;
    ForwardKinematics(*tree_, q - 1e-4 * g.normalized(), &stepped, kBase);
    EXPECT_LT(model_.PenetrationEnergy(stepped, data), model_.PenetrationEnergy(data, data));
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

TEST_F(ArticulatedCostModelTest, SharesAnExistingModelsEnvironmentAndRejectsMismatchedInputs) {
  const deform::DeformationCostModel scene(environment_, body_.link_body(1));
  const ArticulatedCostModel shared(tree_, body_, scene);
  EXPECT_EQ(&shared.link_model(1)->sdf(), &scene.sdf());
  KinematicData data(*tree_);
  ForwardKinematics(*tree_, Eigen::Vector4d(0.3, 0.5, 0.02, 0.1), &data, kBase);
  EXPECT_EQ(shared.EvaluateState(data).cost, model_.EvaluateState(data).cost);

  KinematicTreeBuilder b("other");
  b.AddLink("only", {test::Sphere(0.02, Eigen::Isometry3d::Identity())});
  const auto other = std::make_shared<const KinematicTree>(b.Build());
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedCostModel(other, body_, scene), "body has 7 links, tree 'other' has 1");
  PLIANT_EXPECT_INVALID_ARGUMENT(ArticulatedCostModel(nullptr, body_, scene), "tree is null");
  KinematicData wrong(*other);
  PLIANT_EXPECT_INVALID_ARGUMENT(model_.EvaluateState(wrong), "EvaluateState: data has 1 links");
  PLIANT_EXPECT_INVALID_ARGUMENT(scene.WithBody(nullptr), "WithBody: body is null");
}

}  // namespace
}  // namespace pliant::model
