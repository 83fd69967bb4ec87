// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of DeformationCostModel: input checks, out-of-bounds policies, agreement with a
/// plain double-precision reference on the thesis scenes, contacts and clearance (the
/// gradient is in deformation_cost_model_gradient_test.cc).
#include <pliant/deform/deformation_cost_model.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/parallel_for.h>
#include <pliant/core/random.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/non_finite.h"
#include "support/test_scenes.h"

namespace pliant::deform {
namespace {

using grid::GridGeometry;
using grid::GridIndex;
using Grid = grid::VoxelGrid<DeformationVoxel>;
using test::MatrixNear;

using test::kNaN;
using test::kOutOfBoundsPolicies;

using test::At;
using test::MakeModel;

// ---------------------------------------------------------------------------------------------
// Reference: the state cost written out with Eigen double math and PairCost, point by point.

struct ReferenceCost {
  bool feasible = true;
  double cost = 0.0;
  int out_of_bounds = 0;
  bool ambiguous = false;  // a point lies within 1e-4 cell of a cell face: float and double may disagree
};

ReferenceCost Reference(const Grid& env, const PointBody& body, OutOfBoundsPolicy policy, const Eigen::Isometry3d& X_WB) {
  const GridGeometry& g = env.geometry();
  ReferenceCost r;
  for (int i = 0; i < body.size(); ++i) {
    const Eigen::Vector3d u = g.X_GW() * (X_WB * body.point(i)) / g.resolution();
    for (int a = 0; a < 3; ++a) r.ambiguous |= std::abs(u[a] - std::round(u[a])) < 1e-4;
    const bool in = (u.array() >= 0.0).all() && (u.array() < g.dims().cast<double>().array()).all();
    DeformationVoxel e = DeformationVoxel::Empty();
    if (in) {
      e = env.at(GridIndex(static_cast<int>(std::floor(u.x())), static_cast<int>(std::floor(u.y())),
                           static_cast<int>(std::floor(u.z()))));
    } else {
      ++r.out_of_bounds;
      if (policy == OutOfBoundsPolicy::kInfeasible) r.feasible = false;
      if (policy == OutOfBoundsPolicy::kRigid) e = DeformationVoxel::Rigid(1.0f);
    }
    const std::optional<double> c = PairCost(e, body.material(i));
    if (c) r.cost += *c;
    else r.feasible = false;
  }
  if (!r.feasible) r.cost = 0.0;
  return r;
}

// Cube-wall poses: 40 % anywhere around the grid (some outside), 60 % near the wall.
Eigen::Isometry3d CubeWallPose(core::Rng* rng) {
  if (rng->Uniform(0, 1) < 0.4) return test::RandomPose(rng, Eigen::Vector3d::Constant(-0.03), Eigen::Vector3d::Constant(0.51));
  return test::RandomPose(rng, Eigen::Vector3d(0.05, 0.1, 0.16), Eigen::Vector3d(0.43, 0.38, 0.32));
}

// Triple-wall poses: anywhere in the grid; half yaw-only (the planar puck), half any rotation.
Eigen::Isometry3d TripleWallPose(core::Rng* rng) {
  Eigen::Isometry3d X = test::RandomPose(rng, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.24, 0.528, 0.24));
  if (rng->Uniform(0, 1) < 0.5) X.linear() = test::AxisRotation(rng->Uniform(-M_PI, M_PI), Eigen::Vector3d::UnitZ());
  return X;
}

// ---------------------------------------------------------------------------------------------

TEST(DeformationCostModel, RejectsNullAndInvalidInputs) {
  const test::TestScene scene = test::CubeWall(false);
  PLIANT_EXPECT_INVALID_ARGUMENT(DeformationCostModel(nullptr, scene.body), "environment grid is null");
  PLIANT_EXPECT_INVALID_ARGUMENT(DeformationCostModel(scene.environment, nullptr), "body is null");
  DeformationCostModelParams params;
  params.infeasible_point_weight = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(DeformationCostModel(scene.environment, scene.body, params),
                                 "infeasible_point_weight must be finite and >= 0, got -1");
  params.infeasible_point_weight = kNaN;
  PLIANT_EXPECT_INVALID_ARGUMENT(DeformationCostModel(scene.environment, scene.body, params), "got nan");

  auto env = std::make_shared<Grid>(GridGeometry(Eigen::Isometry3d::Identity(), 0.1, GridIndex(4, 4, 5)),
                                    DeformationVoxel::Empty());
  env->mutable_at(GridIndex(1, 2, 3)) = {2.0f, 1.0f, 0};
  PLIANT_EXPECT_INVALID_ARGUMENT(DeformationCostModel(env, scene.body),
                                 "environment cell (1, 2, 3): deformability must be in [0, 1], got 2");
  env->mutable_at(GridIndex(1, 2, 3)) = DeformationVoxel::Empty();
  env->mutable_at(GridIndex(0, 0, 4)) = {0.5f, std::numeric_limits<float>::quiet_NaN(), 0};
  PLIANT_EXPECT_INVALID_ARGUMENT(DeformationCostModel(env, scene.body),
                                 "environment cell (0, 0, 4): sensitivity must be >= 0 (or inf), got nan");
  env->mutable_at(GridIndex(0, 0, 4)) = {-0.0f, 1.0f, 0};  // −0 is a valid rigid voxel
  EXPECT_NO_THROW(DeformationCostModel(env, scene.body));
}

// A 10³ grid of 0.1 m, soft everywhere (D 0.5, S 0.5), and a three-point body along x.
struct OobFixture {
  std::shared_ptr<Grid> env = std::make_shared<Grid>(GridGeometry(Eigen::Isometry3d::Identity(), 0.1, GridIndex(10, 10, 10)),
                                                     DeformationVoxel{0.5f, 0.5f, 1});
  // Point 0 (rigid) lands inside, points 1 (soft, S 0.7) and 2 (as given) outside.
  std::shared_ptr<PointBody> Body(const DeformationVoxel& third) const {
    return std::make_shared<PointBody>(std::vector<Eigen::Vector3d>{{0, 0, 0}, {0.3, 0, 0}, {0.6, 0, 0}},
                                       std::vector<DeformationVoxel>{DeformationVoxel::Rigid(1.0f), {0.5f, 0.7f, 0}, third});
  }
  DeformationCostModel Model(const DeformationVoxel& third, OutOfBoundsPolicy policy) const {
    DeformationCostModelParams params;
    params.out_of_bounds = policy;
    return DeformationCostModel(env, Body(third), params);
  }
  Eigen::Isometry3d pose = At(Eigen::Vector3d(0.85, 0.55, 0.55));
};

TEST(DeformationCostModel, OutOfBoundsFreeCountsOnlyTheInsidePart) {
  const OobFixture f;
  const StateCost s = f.Model(DeformationVoxel::Rigid(1.0f), OutOfBoundsPolicy::kFree).EvaluateState(f.pose);
  EXPECT_TRUE(s.feasible);
  EXPECT_EQ(s.cost, 0.5);  // the rigid inside point pays the soft cell's S
  EXPECT_EQ(s.num_out_of_bounds_points, 2);
  EXPECT_EQ(s.num_infeasible_points, 0);
}

TEST(DeformationCostModel, OutOfBoundsRigidMakesRigidPointsInfeasibleAndSoftPointsPay) {
  const OobFixture f;
  const StateCost rigid = f.Model(DeformationVoxel::Rigid(1.0f), OutOfBoundsPolicy::kRigid).EvaluateState(f.pose);
  EXPECT_FALSE(rigid.feasible);
  EXPECT_EQ(rigid.cost, 0.0);
  // Infeasible: EvaluateState stops at the first infeasible point, so counts are lower bounds.
  EXPECT_EQ(rigid.num_infeasible_points, 1);
  EXPECT_GE(rigid.num_out_of_bounds_points, 1);
  EXPECT_LE(rigid.num_out_of_bounds_points, 2);
  // Replace the outside rigid point by an empty one: it pays nothing; the soft one pays S_r 0.7.
  const StateCost soft = f.Model(DeformationVoxel::Empty(), OutOfBoundsPolicy::kRigid).EvaluateState(f.pose);
  EXPECT_TRUE(soft.feasible);
  EXPECT_NEAR(soft.cost, 0.5 + 0.7, 1e-7);
  EXPECT_EQ(soft.num_infeasible_points, 0);
}

TEST(DeformationCostModel, OutOfBoundsInfeasible) {
  const OobFixture f;
  const StateCost s = f.Model(DeformationVoxel::Empty(), OutOfBoundsPolicy::kInfeasible).EvaluateState(f.pose);
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.cost, 0.0);
  EXPECT_GE(s.num_out_of_bounds_points, 1);  // stops at the first point outside
  EXPECT_EQ(s.num_infeasible_points, 0);
  // Fully inside, the same body is feasible.
  const StateCost inside =
      f.Model(DeformationVoxel::Empty(), OutOfBoundsPolicy::kInfeasible).EvaluateState(At(Eigen::Vector3d(0.15, 0.55, 0.55)));
  EXPECT_TRUE(inside.feasible);
  EXPECT_NEAR(inside.cost, 0.5 + 0.6, 1e-7);  // 0.5 (S_e) + (0.5·0.5 + 0.5·0.7)
}

TEST(DeformationCostModel, InfiniteSensitivityCellsFollowThePairRule) {
  // Cell (1,1,1): soft but never to be deformed (D 0.5, S inf); cell (2,1,1): rigid with S inf.
  auto env = std::make_shared<Grid>(GridGeometry(Eigen::Isometry3d::Identity(), 0.1, GridIndex(4, 3, 3)),
                                    DeformationVoxel::Empty());
  const float inf = std::numeric_limits<float>::infinity();
  env->mutable_at(GridIndex(1, 1, 1)) = {0.5f, inf, 1};
  env->mutable_at(GridIndex(2, 1, 1)) = {0.0f, inf, 2};
  auto rigid = std::make_shared<PointBody>(std::vector<Eigen::Vector3d>{{0, 0, 0}},
                                           std::vector<DeformationVoxel>{DeformationVoxel::Rigid()});
  auto soft = std::make_shared<PointBody>(std::vector<Eigen::Vector3d>{{0, 0, 0}},
                                          std::vector<DeformationVoxel>{{0.5f, 0.25f, 0}});
  const DeformationCostModel rigid_model(env, rigid), soft_model(env, soft);
  const Eigen::Isometry3d in_soft = At(Eigen::Vector3d(0.15, 0.15, 0.15));
  const Eigen::Isometry3d in_rigid = At(Eigen::Vector3d(0.25, 0.15, 0.15));
  EXPECT_FALSE(rigid_model.IsFeasible(in_soft));
  EXPECT_EQ(rigid_model.EvaluateState(in_soft).num_infeasible_points, 1);
  EXPECT_FALSE(soft_model.IsFeasible(in_soft));
  EXPECT_FALSE(rigid_model.IsFeasible(in_rigid));
  const StateCost s = soft_model.EvaluateState(in_rigid);
  EXPECT_TRUE(s.feasible);
  EXPECT_EQ(s.cost, 0.25);  // the rigid cell's S does not matter: the soft point pays its own
}

TEST(DeformationCostModel, NonFinitePoseIsInfeasibleUnderEveryPolicy) {
  const OobFixture f;
  for (OutOfBoundsPolicy policy : kOutOfBoundsPolicies) {
    const DeformationCostModel model = f.Model(DeformationVoxel::Empty(), policy);
    Eigen::Isometry3d nan_pose = f.pose;
    nan_pose.translation().y() = kNaN;
    EXPECT_FALSE(model.EvaluateState(nan_pose).feasible) << ToString(policy);
    EXPECT_FALSE(model.IsFeasible(nan_pose));
    EXPECT_TRUE(model.ComputeContacts(nan_pose).empty());
    Eigen::Isometry3d nan_rotation = At(Eigen::Vector3d(0.15, 0.55, 0.55));
    nan_rotation.linear()(0, 0) = kNaN;
    EXPECT_FALSE(model.EvaluateState(nan_rotation).feasible) << ToString(policy);
    Eigen::Isometry3d inf_pose = f.pose;
    inf_pose.translation().x() = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(model.EvaluateState(inf_pose).feasible) << ToString(policy);
  }
}

TEST(DeformationCostModel, OutOfBoundsVoxelAndContactsFollowThePolicy) {
  const OobFixture f;
  EXPECT_EQ(f.Model(DeformationVoxel::Empty(), OutOfBoundsPolicy::kFree).out_of_bounds_voxel(), DeformationVoxel::Empty());
  EXPECT_EQ(f.Model(DeformationVoxel::Empty(), OutOfBoundsPolicy::kInfeasible).out_of_bounds_voxel(),
            DeformationVoxel::Empty());
  EXPECT_EQ(f.Model(DeformationVoxel::Empty(), OutOfBoundsPolicy::kRigid).out_of_bounds_voxel(),
            DeformationVoxel::Rigid(1.0f));
  const DeformationVoxel rigid = DeformationVoxel::Rigid(1.0f);
  // kFree: outside points are not contacts.
  const std::vector<PointContact> free = f.Model(rigid, OutOfBoundsPolicy::kFree).ComputeContacts(f.pose);
  ASSERT_EQ(free.size(), 1u);
  EXPECT_EQ(free[0].point_index, 0);
  EXPECT_FALSE(free[0].out_of_bounds);
  EXPECT_EQ(free[0].voxel, GridIndex(8, 5, 5));
  EXPECT_EQ(free[0].object_id, 1u);
  EXPECT_EQ(free[0].cost, std::optional<double>(0.5));
  // kRigid: the soft outside point pays 0.7, the rigid one is infeasible.
  const std::vector<PointContact> hard = f.Model(rigid, OutOfBoundsPolicy::kRigid).ComputeContacts(f.pose);
  ASSERT_EQ(hard.size(), 3u);
  EXPECT_TRUE(hard[1].out_of_bounds);
  EXPECT_EQ(hard[1].voxel, GridIndex::Constant(-1));
  EXPECT_EQ(hard[1].object_id, 0u);
  ASSERT_TRUE(hard[1].cost.has_value());
  EXPECT_NEAR(*hard[1].cost, 0.7, 1e-7);
  EXPECT_FALSE(hard[2].cost.has_value());
  // kInfeasible: every outside point is an infeasible contact.
  const std::vector<PointContact> none = f.Model(rigid, OutOfBoundsPolicy::kInfeasible).ComputeContacts(f.pose);
  ASSERT_EQ(none.size(), 3u);
  EXPECT_FALSE(none[1].cost.has_value());
  EXPECT_FALSE(none[2].cost.has_value());
}

// EvaluateState against the reference on 1000 random poses per scene and policy. Poses with a
// point within 1e-4 cell of a cell face are skipped: the kernel maps points to cells in float
// (error ~1e-6 cell here), the reference in double, and either answer is right there.
TEST(DeformationCostModel, EvaluateStateMatchesReferenceOnThesisScenes) {
  struct Case {
    const char* name;
    test::TestScene scene;
    bool cube;
  };
  // A 1331-point cube (1 cm lattice) exercises the broad phase's partial skips near the wall.
  test::TestScene dense = test::CubeWall(false);
  deform::MaterialShape dense_shell;
  dense_shell.size = Eigen::Vector3d::Constant(0.1);  // 11 × 11 × 11 lattice points
  dense_shell.material = DeformationVoxel{0.5f, 1.0f, 0u};
  dense.body = std::make_shared<PointBody>(PointBody::FromShapes({dense_shell}, 0.01));
  ASSERT_EQ(dense.body->size(), 1331);
  const Case cases[] = {{"cube-wall deformable", test::CubeWall(false), true},
                        {"cube-wall dense", dense, true},
                        {"cube-wall rigid", test::CubeWall(true), true},
                        {"triple-wall 0", test::TripleWall(0), false},
                        {"triple-wall 1", test::TripleWall(1), false},
                        {"triple-wall 2", test::TripleWall(2), false},
                        {"triple-wall 3", test::TripleWall(3), false}};
  for (const Case& c : cases) {
    for (OutOfBoundsPolicy policy : kOutOfBoundsPolicies) {
      const DeformationCostModel model = MakeModel(c.scene, policy);
      core::Rng rng(1234);
      int compared = 0, skipped = 0, feasible = 0, paying = 0;
      for (int k = 0; compared < 1000; ++k) {
        const Eigen::Isometry3d X = c.cube ? CubeWallPose(&rng) : TripleWallPose(&rng);
        const ReferenceCost expected = Reference(*c.scene.environment, *c.scene.body, policy, X);
        if (expected.ambiguous) {
          ++skipped;
          continue;
        }
        const StateCost actual = model.EvaluateState(X);
        ASSERT_EQ(actual.feasible, expected.feasible) << c.name << " " << ToString(policy) << " pose " << k;
        ASSERT_NEAR(actual.cost, expected.cost, 1e-4 * std::max(1.0, expected.cost)) << c.name << " pose " << k;
        // Counts are exact for feasible states (EvaluateState stops early once infeasible).
        if (actual.feasible) {
          ASSERT_EQ(actual.num_out_of_bounds_points, expected.out_of_bounds) << c.name << " pose " << k;
        } else {
          ASSERT_LE(actual.num_out_of_bounds_points, expected.out_of_bounds) << c.name << " pose " << k;
        }
        EXPECT_GE(actual.cost, 0.0);
        ++compared;
        feasible += actual.feasible ? 1 : 0;
        paying += actual.cost > 0 ? 1 : 0;
      }
      // With 125–243 points, ~7–9 % of random poses have a point that close to a face; with
      // 1331 points about half of them.
      EXPECT_LT(skipped, c.scene.body->size() < 500 ? 200 : 2000) << c.name;
      EXPECT_GT(feasible, 50) << c.name << " " << ToString(policy) << ": too few feasible poses to mean much";
      if (std::string(c.name) != "cube-wall rigid" && std::string(c.name) != "triple-wall 0") {
        EXPECT_GT(paying, 50) << c.name << " " << ToString(policy);
      }
    }
  }
}

// The broad phase reads the SDF as one byte per cell: floor(2·SDF/res) clamped to [0, 255],
// never more than the SDF (so a skip it allows is exact), 0 in material. A 300-cell-long grid
// with material at one end exercises the clamp; EvaluateState must still match the reference
// far from the material (clamped cells allow skips) and next to it.
TEST(DeformationCostModel, BroadPhaseClearanceIsALowerBoundOfTheSdfInHalfCells) {
  const GridGeometry g(Eigen::Isometry3d::Identity(), 0.01, {300, 8, 8});
  auto env = std::make_shared<Grid>(g, DeformationVoxel::Empty());
  for (std::int64_t i = 0; i < g.num_cells(); ++i)
    if (g.IndexOf(i).x() < 4) (*env)[i] = DeformationVoxel{0.5f, 1.0f, 1u};
  const grid::SignedDistanceField sdf =
      grid::BuildSignedDistanceField(*env, [](const DeformationVoxel& v) { return v.is_material(); });
  const std::vector<std::uint8_t> clearance = internal::BuildClearanceField(sdf);
  ASSERT_EQ(clearance.size(), static_cast<std::size_t>(g.num_cells()));
  int clamped = 0;
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const double d = sdf.distances().data()[i];
    const int c = clearance[static_cast<std::size_t>(i)];
    if ((*env)[i].is_material()) {
      ASSERT_EQ(c, 0) << i;
      continue;
    }
    ASSERT_LE(0.5 * c * g.resolution(), d + 1e-12) << i;
    if (c < 255) {
      ASSERT_GT(0.5 * (c + 1) * g.resolution(), d - 1e-9) << i;  // floor, not lower
    } else {
      ++clamped;
    }
  }
  EXPECT_GT(clamped, 0);
  MaterialShape cube;
  cube.size = Eigen::Vector3d::Constant(0.04);
  cube.material = DeformationVoxel{0.5f, 1.0f, 0u};
  const auto body = std::make_shared<PointBody>(PointBody::FromShapes({cube}, 0.01));
  const DeformationCostModel model(env, body, {OutOfBoundsPolicy::kFree, {}, 1.0});
  core::Rng rng(5);
  int compared = 0, paying = 0;
  for (int k = 0; k < 2000 && compared < 400; ++k) {
    const Eigen::Isometry3d X =
        test::RandomPose(&rng, Eigen::Vector3d(0.0, 0.035, 0.035), Eigen::Vector3d(2.9, 0.045, 0.045));
    const ReferenceCost expected = Reference(*env, *body, OutOfBoundsPolicy::kFree, X);
    if (expected.ambiguous) continue;
    const StateCost actual = model.EvaluateState(X);
    ASSERT_EQ(actual.feasible, expected.feasible);
    ASSERT_NEAR(actual.cost, expected.cost, 1e-4 * std::max(1.0, expected.cost));
    ++compared;
    paying += expected.cost > 0.0 ? 1 : 0;
  }
  EXPECT_EQ(compared, 400);
  EXPECT_GT(paying, 5);
}

// ICRA 2014 regression: options 1–3 of the triple wall give identical costs (0.5 per voxel);
// option 0 (rigid/rigid) is infeasible exactly where the others pay.
TEST(DeformationCostModel, TripleWallOptionsAgree) {
  const DeformationCostModel m0 = MakeModel(test::TripleWall(0), OutOfBoundsPolicy::kInfeasible);
  const DeformationCostModel m1 = MakeModel(test::TripleWall(1), OutOfBoundsPolicy::kInfeasible);
  const DeformationCostModel m2 = MakeModel(test::TripleWall(2), OutOfBoundsPolicy::kInfeasible);
  const DeformationCostModel m3 = MakeModel(test::TripleWall(3), OutOfBoundsPolicy::kInfeasible);
  core::Rng rng(77);
  int paying = 0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Isometry3d X = TripleWallPose(&rng);
    const StateCost s1 = m1.EvaluateState(X), s2 = m2.EvaluateState(X), s3 = m3.EvaluateState(X);
    EXPECT_EQ(s1.feasible, s2.feasible);
    EXPECT_EQ(s1.feasible, s3.feasible);
    EXPECT_EQ(s1.cost, s2.cost);
    EXPECT_EQ(s1.cost, s3.cost);
    EXPECT_EQ(std::fmod(s1.cost, 0.5), 0.0);
    if (s1.feasible) {
      EXPECT_EQ(m0.IsFeasible(X), s1.cost == 0.0) << "pose " << k;
    }
    paying += s1.cost > 0 ? 1 : 0;
  }
  EXPECT_GT(paying, 100);
  // The start and goal are in free space.
  const test::TestScene scene = test::TripleWall(1);
  EXPECT_EQ(m1.EvaluateState(At(scene.start)).cost, 0.0);
  EXPECT_TRUE(m0.IsFeasible(At(scene.start)));
  EXPECT_TRUE(m0.IsFeasible(At(scene.goal)));
}

TEST(DeformationCostModel, CostIsZeroInFreeSpace) {
  const test::TestScene scene = test::CubeWall(false);
  const DeformationCostModel model = MakeModel(scene, OutOfBoundsPolicy::kInfeasible);
  core::Rng rng(5);
  for (int k = 0; k < 200; ++k) {
    // Below the wall (z < 0.22 − 0.07, the cube's half diagonal) and inside the grid.
    const Eigen::Isometry3d X = test::RandomPose(&rng, Eigen::Vector3d(0.08, 0.08, 0.08), Eigen::Vector3d(0.40, 0.40, 0.14));
    const StateCost s = model.EvaluateState(X);
    EXPECT_TRUE(s.feasible);
    EXPECT_EQ(s.cost, 0.0);
    EXPECT_TRUE(model.ComputeContacts(X).empty());
  }
  EXPECT_EQ(model.EvaluateState(At(scene.start)).cost, 0.0);
  EXPECT_EQ(model.EvaluateState(At(scene.goal)).cost, 0.0);
}

TEST(DeformationCostModel, CostIsInvariantToWholeCellTranslationsInAUniformRegion) {
  // 40³ cells of 1 cm, soft (D 0.5, S 0.5) in cells [2, 38)³; the deformable cube inside.
  auto env = std::make_shared<Grid>(GridGeometry(Eigen::Isometry3d::Identity(), 0.01, GridIndex(40, 40, 40)),
                                    DeformationVoxel::Empty());
  RasterizeShapes({test::CellBox("block", {2, 2, 2}, {38, 38, 38}, 0.01, {0.5f, 0.5f, 1})}, 0.0, env.get());
  const DeformationCostModel model(env, test::CubeWall(false).body);
  // Shell points pay 0.5·0.5 + 0.5·1 = 0.75, the rigid core pays S_e = 0.5.
  const double expected = 124 * 0.75 + 0.5;
  core::Rng rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d R = trial == 0 ? Eigen::Matrix3d::Identity() : test::RandomRotation(&rng);
    const Eigen::Vector3d base(20.5 + rng.Uniform(-0.5, 0.5), 20.5 + rng.Uniform(-0.5, 0.5), 20.5 + rng.Uniform(-0.5, 0.5));
    for (int shift = 0; shift < 10; ++shift) {
      const Eigen::Vector3d cells(rng.UniformInt(-8, 8), rng.UniformInt(-8, 8), rng.UniformInt(-8, 8));
      const StateCost s = model.EvaluateState(At((base + cells) * 0.01, R));
      EXPECT_TRUE(s.feasible);
      EXPECT_DOUBLE_EQ(s.cost, expected);
    }
  }
}

TEST(DeformationCostModel, CostEqualsTheSumOfContactCosts) {
  for (const test::TestScene& scene : {test::CubeWall(false), test::TripleWall(3), test::TripleWall(1)}) {
    for (OutOfBoundsPolicy policy : kOutOfBoundsPolicies) {
      const DeformationCostModel model = MakeModel(scene, policy);
      const GridGeometry& g = scene.environment->geometry();
      core::Rng rng(31);
      int with_contacts = 0;
      for (int k = 0; k < 300; ++k) {
        const Eigen::Isometry3d X = scene.body->size() == 125 ? CubeWallPose(&rng) : TripleWallPose(&rng);
        if (Reference(*scene.environment, *scene.body, policy, X).ambiguous) continue;
        const StateCost s = model.EvaluateState(X);
        const std::vector<PointContact> contacts = model.ComputeContacts(X);
        double sum = 0.0;
        int infeasible = 0, outside = 0;
        for (const PointContact& c : contacts) {
          if (c.cost) sum += *c.cost;
          else ++infeasible;
          outside += c.out_of_bounds ? 1 : 0;
          EXPECT_TRUE(!c.cost || *c.cost > 0.0 || c.out_of_bounds) << "zero-cost inside points are not contacts";
          EXPECT_TRUE(MatrixNear(c.p_W, X * scene.body->point(c.point_index), 1e-12));
          const double value = model.sdf().Value(c.p_W);
          EXPECT_EQ(c.penetration, std::max(0.0, -value));
          EXPECT_EQ(c.sdf_gradient_W, model.sdf().Gradient(c.p_W));
          if (!c.out_of_bounds) {
            EXPECT_EQ(c.voxel, *g.WorldToIndex(c.p_W));
            EXPECT_EQ(c.object_id, scene.environment->at(c.voxel).object_id);
          }
        }
        if (s.feasible) {
          EXPECT_NEAR(sum, s.cost, 1e-9 * std::max(1.0, s.cost));
        }
        if (s.feasible) {  // counts are exact only for feasible states
          const int expected_infeasible =
              s.num_infeasible_points + (policy == OutOfBoundsPolicy::kInfeasible ? s.num_out_of_bounds_points : 0);
          EXPECT_EQ(infeasible, expected_infeasible);
          EXPECT_EQ(outside, policy == OutOfBoundsPolicy::kFree ? 0 : s.num_out_of_bounds_points);
        } else {
          EXPECT_GE(infeasible, 1) << "an infeasible state has an infeasible contact";
        }
        with_contacts += contacts.empty() ? 0 : 1;
      }
      EXPECT_GT(with_contacts, 50);
    }
  }
}

TEST(DeformationCostModel, VisitPointCellsAgreesWithEvaluateState) {
  const test::TestScene scene = test::CubeWall(false);
  const DeformationCostModel model = MakeModel(scene, OutOfBoundsPolicy::kFree);
  const GridGeometry& g = scene.environment->geometry();
  core::Rng rng(41);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Isometry3d X = CubeWallPose(&rng);
    if (Reference(*scene.environment, *scene.body, OutOfBoundsPolicy::kFree, X).ambiguous) continue;
    std::vector<int> visits(static_cast<std::size_t>(scene.body->size()), 0);
    int outside = 0;
    model.VisitPointCells(X, [&](int i, bool in, std::int64_t linear) {
      ++visits[static_cast<std::size_t>(i)];
      if (!in) {
        ++outside;
        return;
      }
      EXPECT_EQ(g.IndexOf(linear), *g.WorldToIndex(X * scene.body->point(i)));
    });
    for (int v : visits) EXPECT_EQ(v, 1);
    const StateCost s = model.EvaluateState(X);
    if (s.feasible) EXPECT_EQ(outside, s.num_out_of_bounds_points);
    else EXPECT_LE(s.num_out_of_bounds_points, outside);
  }
}

TEST(DeformationCostModel, ConcurrentQueriesAgreeWithSerialOnes) {
  const test::TestScene scene = test::CubeWall(false);
  const DeformationCostModel model = MakeModel(scene, OutOfBoundsPolicy::kRigid);
  core::Rng rng(51);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 400; ++k) poses.push_back(CubeWallPose(&rng));
  std::vector<double> serial, parallel(poses.size());
  for (const auto& X : poses) serial.push_back(model.EvaluateState(X).cost + 1000.0 * model.IsFeasible(X));
  core::ParallelForChunks(0, static_cast<std::int64_t>(poses.size()), 2, [&](std::int64_t lo, std::int64_t hi) {
    for (std::int64_t k = lo; k < hi; ++k) {
      const auto& X = poses[static_cast<std::size_t>(k)];
      parallel[static_cast<std::size_t>(k)] = model.EvaluateState(X).cost + 1000.0 * model.IsFeasible(X);
    }
  });
  EXPECT_EQ(serial, parallel);
}

// ---------------------------------------------------------------------------------------------

TEST(DeformationCostModel, ClearanceSignAndValues) {
  // Soft slab in cells x ∈ [6, 10) of a 10³ grid of 0.1 m.
  auto env = std::make_shared<Grid>(GridGeometry(Eigen::Isometry3d::Identity(), 0.1, GridIndex(10, 10, 10)),
                                    DeformationVoxel::Empty());
  RasterizeShapes({test::CellBox("slab", {6, 0, 0}, {10, 10, 10}, 0.1, {0.5f, 0.5f, 1})}, 0.0, env.get());
  // One material point, and an empty point 0.5 m further along +x that Clearance ignores.
  auto body = std::make_shared<PointBody>(std::vector<Eigen::Vector3d>{{0, 0, 0}, {0.5, 0, 0}},
                                          std::vector<DeformationVoxel>{DeformationVoxel::Rigid(), DeformationVoxel::Empty()});
  DeformationCostModelParams params;
  params.out_of_bounds = OutOfBoundsPolicy::kFree;
  const DeformationCostModel model(env, body, params);
  EXPECT_NEAR(model.Clearance(At(Eigen::Vector3d(0.25, 0.55, 0.55))), 0.4, 1e-6);   // 4 cells to cell 6
  EXPECT_NEAR(model.Clearance(At(Eigen::Vector3d(0.55, 0.55, 0.55))), 0.1, 1e-6);
  EXPECT_NEAR(model.Clearance(At(Eigen::Vector3d(0.75, 0.55, 0.55))), -0.2, 1e-6);  // 2 cells to free cell 5
  EXPECT_NEAR(model.Clearance(At(Eigen::Vector3d(0.60, 0.55, 0.55))), 0.0, 1e-6);   // on the zero level set
  // In the cube-wall scene: positive in free space, negative when pushed into the wall.
  const test::TestScene scene = test::CubeWall(false);
  const DeformationCostModel cube = MakeModel(scene, OutOfBoundsPolicy::kInfeasible);
  EXPECT_GT(cube.Clearance(At(scene.start)), 0.05);
  EXPECT_LT(cube.Clearance(At(Eigen::Vector3d(0.05, 0.05, 0.24))), 0.0);
  EXPECT_GT(cube.Clearance(At(Eigen::Vector3d(0.34, 0.24, 0.24))), 0.0);  // inside the larger hole B
  EXPECT_LT(cube.Clearance(At(Eigen::Vector3d(0.16, 0.24, 0.24))), 0.0);  // squeezed in hole A
  EXPECT_TRUE(cube.IsFeasible(At(Eigen::Vector3d(0.34, 0.24, 0.24))));
  EXPECT_EQ(cube.EvaluateState(At(Eigen::Vector3d(0.34, 0.24, 0.24))).cost, 0.0);
}

TEST(DeformationCostModel, SdfIsBuiltFromMaterialCells) {
  const test::TestScene scene = test::TripleWall(1);
  const DeformationCostModel model = MakeModel(scene, OutOfBoundsPolicy::kInfeasible);
  const Grid& env = model.environment();
  for (std::int64_t i = 0; i < env.num_cells(); ++i) {
    if (env[i].is_material()) EXPECT_LT(model.sdf().distances()[i], 0.0f);
    else EXPECT_GT(model.sdf().distances()[i], 0.0f);
  }
  EXPECT_EQ(&model.body(), scene.body.get());
  EXPECT_EQ(&model.environment(), scene.environment.get());
}

}  // namespace
}  // namespace pliant::deform
