// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of EvaluatePathCost: per-state and swept-once totals computed by hand, first-state
/// handling, infeasibility, and kSweptOnce <= kPerState on random paths in the thesis scenes.
#include <pliant/deform/path_cost.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>

#include "support/eigen_test_helpers.h"
#include "support/test_scenes.h"

namespace pliant::deform {
namespace {

using grid::GridGeometry;
using grid::GridIndex;
using Grid = grid::VoxelGrid<DeformationVoxel>;

const DeformationVoxel kSoftWall{0.5f, 0.5f, 1};
const DeformationVoxel kRigidBody{0.0f, 1.0f, 0};

using test::At;

// A 10×3×3 grid of 1 m cells; `wall` fills cells x ∈ [4, 7) (a 3-cell slab) or the given range.
std::shared_ptr<Grid> SlabEnvironment(const DeformationVoxel& wall, int lo = 4, int hi = 7) {
  auto env = std::make_shared<Grid>(GridGeometry(Eigen::Isometry3d::Identity(), 1.0, GridIndex(10, 3, 3)),
                                    DeformationVoxel::Empty());
  for (int x = lo; x < hi; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 3; ++z) env->mutable_at(GridIndex(x, y, z)) = wall;
  return env;
}

// A body of points at (0,0,0), (1,0,0), ... with the given materials.
std::shared_ptr<PointBody> RowBody(const std::vector<DeformationVoxel>& materials) {
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < materials.size(); ++i) points.emplace_back(static_cast<double>(i), 0, 0);
  return std::make_shared<PointBody>(points, materials);
}

// Body origin at the centre of cell (k, 1, 1), for k in [first, last].
std::vector<Eigen::Isometry3d> StepsAlongX(int first, int last) {
  std::vector<Eigen::Isometry3d> poses;
  if (first <= last) {
    for (int k = first; k <= last; ++k) poses.push_back(At(Eigen::Vector3d(k + 0.5, 1.5, 1.5)));
  } else {
    for (int k = first; k >= last; --k) poses.push_back(At(Eigen::Vector3d(k + 0.5, 1.5, 1.5)));
  }
  return poses;
}

DeformationCostModel Model(std::shared_ptr<Grid> env, std::shared_ptr<PointBody> body,
                           OutOfBoundsPolicy policy = OutOfBoundsPolicy::kInfeasible) {
  DeformationCostModelParams params;
  params.out_of_bounds = policy;
  return DeformationCostModel(std::move(env), std::move(body), params);
}

// n + 1 poses from a to b: linear translation, slerped rotation.
std::vector<Eigen::Isometry3d> StraightPath(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, int n) {
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  std::vector<Eigen::Isometry3d> path;
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = qa.slerp(t, qb).toRotationMatrix();
    X.translation() = (1 - t) * a.translation() + t * b.translation();
    path.push_back(X);
  }
  return path;
}

// Two rigid points one cell apart step through a 3-cell soft slab (each pair costs S_e 0.5).
// Points in the slab per state k = 0..8: 0 0 0 1 2 2 1 0 0.
TEST(EvaluatePathCost, HandComputedTotalsThroughASoftSlab) {
  const DeformationCostModel model = Model(SlabEnvironment(kSoftWall), RowBody({kRigidBody, kRigidBody}));
  const std::vector<Eigen::Isometry3d> path = StepsAlongX(0, 8);
  const double per_state[9] = {0, 0, 0, 0.5, 1.0, 1.0, 0.5, 0, 0};
  for (int k = 0; k < 9; ++k) EXPECT_EQ(model.EvaluateState(path[static_cast<std::size_t>(k)]).cost, per_state[k]);
  const PathCost a = EvaluatePathCost(model, path, PathCostVariant::kPerState);
  EXPECT_TRUE(a.feasible);
  EXPECT_EQ(a.cost, 3.0);  // 6 point-cell overlaps × 0.5
  // Each of the three slab cells along the row is charged once.
  const PathCost b = EvaluatePathCost(model, path, PathCostVariant::kSweptOnce);
  EXPECT_TRUE(b.feasible);
  EXPECT_EQ(b.cost, 1.5);
}

TEST(EvaluatePathCost, SoftBodyThroughSoftSlab) {
  // Soft/soft: 0.5·0.5 + 0.5·1 = 0.75 per pair. A 3-point body over k = 1..7.
  const DeformationVoxel soft_body{0.5f, 1.0f, 0};
  const DeformationCostModel model = Model(SlabEnvironment(kSoftWall), RowBody({soft_body, soft_body, soft_body}));
  const std::vector<Eigen::Isometry3d> path = StepsAlongX(1, 7);
  // Overlaps per state k = 1..7: 0 1 2 3 2 1 0 = 9.
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kPerState).cost, 9 * 0.75);
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kSweptOnce).cost, 3 * 0.75);
}

TEST(EvaluatePathCost, ChargeFirstStateFalseSkipsTheFirstStatesCost) {
  const DeformationCostModel model = Model(SlabEnvironment(kSoftWall), RowBody({kRigidBody, kRigidBody}));
  // Start at k = 4 (cells 4, 5 in the slab), continue to k = 8.
  const std::vector<Eigen::Isometry3d> path = StepsAlongX(4, 8);
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kPerState, true).cost, 3.0 - 0.5);
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kPerState, false).cost, 1.5);  // 1.0 + 0.5
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kSweptOnce, true).cost, 1.5);
  // Cells 4 and 5 were paid by the parent motion: only cell 6 is left.
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kSweptOnce, false).cost, 0.5);
  // A single-state motion whose start is not charged costs nothing.
  EXPECT_EQ(EvaluatePathCost(model, StepsAlongX(5, 5), PathCostVariant::kSweptOnce, false).cost, 0.0);
  EXPECT_EQ(EvaluatePathCost(model, StepsAlongX(5, 5), PathCostVariant::kPerState, false).cost, 0.0);
}

TEST(EvaluatePathCost, RevisitingCellsChargesPerStateAgainButSweptOnceNot) {
  const DeformationCostModel model = Model(SlabEnvironment(kSoftWall), RowBody({kRigidBody, kRigidBody}));
  std::vector<Eigen::Isometry3d> path = StepsAlongX(4, 5);
  const std::vector<Eigen::Isometry3d> back = StepsAlongX(4, 5);
  path.insert(path.end(), back.begin(), back.end());  // 4, 5, 4, 5
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kPerState).cost, 4.0);
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kSweptOnce).cost, 1.5);  // cells 4, 5, 6
}

TEST(EvaluatePathCost, TwoPointsInOneCellBothPayWithinAState) {
  auto body = std::make_shared<PointBody>(std::vector<Eigen::Vector3d>{{0, 0, 0}, {0.3, 0, 0}},
                                          std::vector<DeformationVoxel>{kRigidBody, kRigidBody});
  const DeformationCostModel model = Model(SlabEnvironment(kSoftWall), body);
  const std::vector<Eigen::Isometry3d> path = {At(Eigen::Vector3d(4.2, 1.5, 1.5))};
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kSweptOnce).cost, 1.0);
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kPerState).cost, 1.0);
}

TEST(EvaluatePathCost, EmptyPathIsFreeAndFeasible) {
  const DeformationCostModel model = Model(SlabEnvironment(kSoftWall), RowBody({kRigidBody}));
  for (PathCostVariant v : {PathCostVariant::kPerState, PathCostVariant::kSweptOnce})
    for (bool first : {true, false}) {
      const PathCost c = EvaluatePathCost(model, {}, v, first);
      EXPECT_TRUE(c.feasible);
      EXPECT_EQ(c.cost, 0.0);
    }
}

TEST(EvaluatePathCost, AnInfeasibleStateMakesThePathInfeasible) {
  // Rigid against rigid.
  const DeformationCostModel rigid = Model(SlabEnvironment(DeformationVoxel::Rigid(1.0f, 1)), RowBody({kRigidBody}));
  // Outside the grid under kInfeasible (the path runs past x = 10).
  const DeformationCostModel soft = Model(SlabEnvironment(kSoftWall), RowBody({kRigidBody}));
  std::vector<Eigen::Isometry3d> nan_path = StepsAlongX(0, 3);
  nan_path[2].translation().z() = std::numeric_limits<double>::quiet_NaN();
  for (PathCostVariant v : {PathCostVariant::kPerState, PathCostVariant::kSweptOnce}) {
    for (bool first : {true, false}) {
      const PathCost a = EvaluatePathCost(rigid, StepsAlongX(0, 8), v, first);
      EXPECT_FALSE(a.feasible);
      EXPECT_EQ(a.cost, 0.0);
      EXPECT_FALSE(EvaluatePathCost(soft, StepsAlongX(5, 10), v, first).feasible);
      EXPECT_FALSE(EvaluatePathCost(soft, nan_path, v, first).feasible);
      // The first state counts for feasibility even when its cost is not charged.
      EXPECT_FALSE(EvaluatePathCost(rigid, StepsAlongX(5, 8), v, first).feasible);
    }
    EXPECT_TRUE(EvaluatePathCost(soft, StepsAlongX(0, 9), v).feasible);
  }
}

// A body whose soft leading point meets a rigid cell first, and whose rigid trailing point
// reaches the same cell one step later: that later state is infeasible (rigid–rigid), whatever
// the earlier state did to the cell.
TEST(EvaluatePathCost, RigidCellsStayRigidAfterBeingTouched) {
  const DeformationVoxel soft_body{0.5f, 1.0f, 0};
  const DeformationCostModel model =
      Model(SlabEnvironment(DeformationVoxel::Rigid(1.0f, 1), 5, 6), RowBody({kRigidBody, soft_body}));
  const std::vector<Eigen::Isometry3d> path = StepsAlongX(2, 5);
  EXPECT_TRUE(model.IsFeasible(path[2]));   // k = 4: the soft point is in the rigid cell, paying S_r 1
  EXPECT_FALSE(model.IsFeasible(path[3]));  // k = 5: the rigid point is in it
  EXPECT_FALSE(EvaluatePathCost(model, path, PathCostVariant::kPerState).feasible);
  EXPECT_FALSE(EvaluatePathCost(model, path, PathCostVariant::kSweptOnce).feasible);
  // Up to k = 4 the path is feasible and charges the soft point's deformation once.
  const std::vector<Eigen::Isometry3d> before = StepsAlongX(2, 4);
  EXPECT_EQ(EvaluatePathCost(model, before, PathCostVariant::kSweptOnce).cost, 1.0);
}

// Points that do not deform anything (empty points of a bounding lattice) do not remove cells.
TEST(EvaluatePathCost, EmptyBodyPointsDoNotRemoveCells) {
  const DeformationCostModel model =
      Model(SlabEnvironment(kSoftWall, 5, 6), RowBody({kRigidBody, DeformationVoxel::Empty()}));
  const std::vector<Eigen::Isometry3d> path = StepsAlongX(3, 6);
  // k = 4: only the empty point is in the slab (free); k = 5: the rigid point pays 0.5.
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kPerState).cost, 0.5);
  EXPECT_EQ(EvaluatePathCost(model, path, PathCostVariant::kSweptOnce).cost, 0.5);
}

TEST(EvaluatePathCost, OutOfBoundsRigidChargesSoftPointsEveryState) {
  // Outside counts as rigid: the soft point past x = 10 pays its own S (1) at every state;
  // there is no cell to remove.
  const DeformationVoxel soft_body{0.5f, 1.0f, 0};
  const DeformationCostModel model =
      Model(SlabEnvironment(kSoftWall, 0, 0), RowBody({DeformationVoxel::Empty(), soft_body}), OutOfBoundsPolicy::kRigid);
  const std::vector<Eigen::Isometry3d> path = StepsAlongX(9, 9);
  const std::vector<Eigen::Isometry3d> three = {path[0], path[0], path[0]};
  EXPECT_EQ(EvaluatePathCost(model, three, PathCostVariant::kPerState).cost, 3.0);
  EXPECT_EQ(EvaluatePathCost(model, three, PathCostVariant::kSweptOnce).cost, 3.0);
}

// Dense straight-line paths in the thesis scenes: kSweptOnce <= kPerState, same feasibility,
// and equality for a single state.
TEST(EvaluatePathCost, SweptOnceNeverExceedsPerStateOnRandomPaths) {
  struct Case {
    test::TestScene scene;
    Eigen::Vector3d lo, hi;
  };
  const Case cases[] = {{test::CubeWall(false), Eigen::Vector3d(0.08, 0.08, 0.1), Eigen::Vector3d(0.40, 0.40, 0.38)},
                        {test::TripleWall(3), Eigen::Vector3d(0.04, 0.04, 0.04), Eigen::Vector3d(0.20, 0.49, 0.20)},
                        {test::TripleWall(1), Eigen::Vector3d(0.04, 0.04, 0.04), Eigen::Vector3d(0.20, 0.49, 0.20)}};
  core::Rng rng(17);
  for (const Case& c : cases) {
    const DeformationCostModel model(c.scene.environment, c.scene.body);
    int paying = 0, strictly_less = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const Eigen::Isometry3d a = test::RandomPose(&rng, c.lo, c.hi), b = test::RandomPose(&rng, c.lo, c.hi);
      const std::vector<Eigen::Isometry3d> path = StraightPath(a, b, 60);
      for (bool first : {true, false}) {
        const PathCost per_state = EvaluatePathCost(model, path, PathCostVariant::kPerState, first);
        const PathCost swept = EvaluatePathCost(model, path, PathCostVariant::kSweptOnce, first);
        ASSERT_EQ(per_state.feasible, swept.feasible) << "trial " << trial;
        EXPECT_LE(swept.cost, per_state.cost + 1e-9);
        EXPECT_GE(swept.cost, 0.0);
        if (first && per_state.feasible && per_state.cost > 0) ++paying;
        if (first && swept.cost < per_state.cost) ++strictly_less;
      }
      const std::vector<Eigen::Isometry3d> single = {a};
      EXPECT_EQ(EvaluatePathCost(model, single, PathCostVariant::kSweptOnce).cost,
                EvaluatePathCost(model, single, PathCostVariant::kPerState).cost);
    }
    EXPECT_GT(paying, 5);
    EXPECT_GT(strictly_less, 5);
  }
}

// The swept-once rule point by point, with no broad phase: the reference the kernel
// (internal::SweptStateKernel, which skips the points its sphere tree proves clear) must match.
PathCost ReferenceSweptOnce(const DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& poses,
                            bool charge_first_state) {
  std::vector<std::int64_t> removed;  // sorted
  PathCost result;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    double cost = 0.0;
    bool feasible = true;
    std::vector<std::int64_t> touched;
    model.VisitPointCells(poses[k], [&](int i, bool in, std::int64_t linear) {
      if (!in && model.params().out_of_bounds == OutOfBoundsPolicy::kInfeasible) feasible = false;
      const bool gone = in && std::binary_search(removed.begin(), removed.end(), linear);
      const DeformationVoxel e = in ? model.environment()[linear] : model.out_of_bounds_voxel();
      // A removed cell costs nothing more; a removed rigid cell still blocks rigid points.
      const DeformationVoxel& r = model.body().material(i);
      const std::optional<double> c =
          !gone ? PairCost(e, r) : (e.is_rigid() && r.is_rigid() ? std::nullopt : std::optional<double>(0.0));
      if (!c) feasible = false;
      else cost += *c;
      if (in && !gone && e.is_material() && model.body().material(i).is_material()) touched.push_back(linear);
    });
    if (!feasible) return PathCost{false, 0.0};
    if (charge_first_state || k > 0) result.cost += cost;
    removed.insert(removed.end(), touched.begin(), touched.end());
    std::sort(removed.begin(), removed.end());
  }
  return result;
}

// Random straight-line paths through free space, soft and rigid material and out of the grid
// (both policies): the kernel's swept-once cost equals the point-by-point reference.
TEST(EvaluatePathCost, SweptOnceMatchesThePointByPointReference) {
  struct Case {
    test::TestScene scene;
    Eigen::Vector3d lo, hi;  // reaching past the grid's edge
  };
  const Case cases[] = {{test::CubeWall(false), Eigen::Vector3d(-0.02, 0.05, 0.05), Eigen::Vector3d(0.5, 0.45, 0.45)},
                        {test::CubeWall(true), Eigen::Vector3d(-0.02, 0.05, 0.05), Eigen::Vector3d(0.5, 0.45, 0.45)},
                        {test::TripleWall(3), Eigen::Vector3d(-0.01, 0.02, 0.02), Eigen::Vector3d(0.22, 0.5, 0.22)}};
  core::Rng rng(23);
  int paying = 0, infeasible = 0;
  for (const Case& c : cases)
    for (const OutOfBoundsPolicy policy : {OutOfBoundsPolicy::kInfeasible, OutOfBoundsPolicy::kRigid}) {
      const DeformationCostModel model = test::MakeModel(c.scene, policy);
      for (int trial = 0; trial < 40; ++trial) {
        const Eigen::Isometry3d a = test::RandomPose(&rng, c.lo, c.hi), b = test::RandomPose(&rng, c.lo, c.hi);
        const std::vector<Eigen::Isometry3d> path = StraightPath(a, b, 40);
        for (bool first : {true, false}) {
          const PathCost kernel = EvaluatePathCost(model, path, PathCostVariant::kSweptOnce, first);
          const PathCost reference = ReferenceSweptOnce(model, path, first);
          ASSERT_EQ(kernel.feasible, reference.feasible) << "trial " << trial;
          EXPECT_NEAR(kernel.cost, reference.cost, 1e-9 * (1.0 + reference.cost)) << "trial " << trial;
          paying += kernel.feasible && kernel.cost > 0.0;
          infeasible += !kernel.feasible;
        }
      }
    }
  EXPECT_GT(paying, 20);      // the paths do cross material
  EXPECT_GT(infeasible, 10);  // and rigid material or the grid's edge
}

// Several bodies per state (an arm's links): within a state every point of every body pays;
// swept once, a cell one body deformed is free for every body afterwards.
TEST(PathCostTest, BodiesOfOneStateShareTheSweptCells) {
  const DeformationCostModel a(SlabEnvironment(kSoftWall), RowBody({kRigidBody}));
  const DeformationCostModel b = a.WithBody(RowBody({kRigidBody}));
  const Eigen::Isometry3d in = At(Eigen::Vector3d(4.5, 1.5, 1.5)), out = At(Eigen::Vector3d(1.5, 1.5, 1.5));
  const double c = *PairCost(kSoftWall, kRigidBody);  // rigid point in the soft slab: S_e
  // State 0: a and b in the same cell (both pay); state 1: b again in it (removed), a outside.
  const std::vector<std::vector<PlacedBody>> states{{{&a, in}, {&b, in}}, {{&a, out}, {&b, in}}};
  EXPECT_DOUBLE_EQ(EvaluatePathCost(states, PathCostVariant::kPerState).cost, 3.0 * c);
  EXPECT_DOUBLE_EQ(EvaluatePathCost(states, PathCostVariant::kSweptOnce).cost, 2.0 * c);
  EXPECT_DOUBLE_EQ(EvaluatePathCost(states, PathCostVariant::kSweptOnce, false).cost, 0.0);
  EXPECT_DOUBLE_EQ(EvaluatePathCost(states, PathCostVariant::kPerState, false).cost, c);
  // One body per state is the single-body function.
  const std::vector<Eigen::Isometry3d> poses = StepsAlongX(2, 8);
  std::vector<std::vector<PlacedBody>> single;
  for (const Eigen::Isometry3d& X : poses) single.push_back({PlacedBody{&a, X}});
  for (PathCostVariant v : {PathCostVariant::kPerState, PathCostVariant::kSweptOnce})
    EXPECT_EQ(EvaluatePathCost(single, v).cost, EvaluatePathCost(a, poses, v).cost);
  // Any infeasible body (here outside the grid, OutOfBoundsPolicy::kInfeasible) makes the state
  // infeasible; a null model is an error.
  const Eigen::Isometry3d outside = At(Eigen::Vector3d(-5.0, 1.5, 1.5));
  for (PathCostVariant v : {PathCostVariant::kPerState, PathCostVariant::kSweptOnce})
    EXPECT_FALSE(EvaluatePathCost({{{&a, in}, {&b, outside}}}, v).feasible);
  EXPECT_THROW(EvaluatePathCost({{{nullptr, in}}}, PathCostVariant::kPerState), std::invalid_argument);
  // Bodies on different grids cannot share swept cells.
  const DeformationCostModel other(SlabEnvironment(kSoftWall), RowBody({kRigidBody}));
  for (PathCostVariant v : {PathCostVariant::kPerState, PathCostVariant::kSweptOnce})
    EXPECT_THROW(EvaluatePathCost({{{&a, in}}, {{&other, in}}}, v), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::deform

namespace pliant::deform {
namespace {

// CountSweptObjects returns EvaluatePathCost's kSweptOnce cost and feasibility on random paths,
// and for a rigid body (every charge pays its cell's S exactly) the cost is Σ over charges of S.
TEST(CountSweptObjects, AgreesWithTheSweptOnceCostOnRandomPaths) {
  const test::TestScene scene = test::CubeWall(true);  // rigid cube, rigid wall
  // Give the wall's hole A a soft lining (object 2) so that some paths pay.
  auto env = std::make_shared<Grid>(*scene.environment);
  const GridIndex dims = env->geometry().dims();
  for (int i = 0; i < dims.x(); ++i)
    for (int j = 0; j < dims.y(); ++j)
      for (int k = 0; k < dims.z(); ++k) {
        const GridIndex cell(i, j, k);
        const double z = env->geometry().CellCenter(cell).z();
        if (!env->at(cell).is_material() && z > 0.2 && z < 0.28) env->mutable_at(cell) = DeformationVoxel{0.5f, 0.75f, 2};
      }
  const DeformationCostModel model(env, scene.body);
  core::Rng rng(29);
  int paying = 0, infeasible = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const Eigen::Isometry3d a = test::RandomPose(&rng, Eigen::Vector3d(0.08, 0.08, 0.1), Eigen::Vector3d(0.4, 0.4, 0.38));
    const Eigen::Isometry3d b = test::RandomPose(&rng, Eigen::Vector3d(0.08, 0.08, 0.1), Eigen::Vector3d(0.4, 0.4, 0.38));
    const std::vector<Eigen::Isometry3d> path = StraightPath(a, b, 40);
    for (bool first : {true, false}) {
      const PathCost swept = EvaluatePathCost(model, path, PathCostVariant::kSweptOnce, first);
      const SweptObjectCounts counts = CountSweptObjects(model, path, first);
      ASSERT_EQ(counts.feasible, swept.feasible);
      EXPECT_EQ(counts.cost, swept.cost);
      ASSERT_EQ(counts.object_ids.size(), counts.counts.size());
      EXPECT_TRUE(std::is_sorted(counts.object_ids.begin(), counts.object_ids.end()));
      double by_charges = 0.0;
      for (std::size_t k = 0; k < counts.object_ids.size(); ++k) {
        EXPECT_EQ(counts.object_ids[k], 2u) << "only the soft lining can be charged by a rigid body";
        by_charges += 0.75 * static_cast<double>(counts.counts[k]);
      }
      EXPECT_NEAR(counts.cost, by_charges, 1e-9 * (1.0 + by_charges));
      if (!counts.feasible) {
        EXPECT_TRUE(counts.object_ids.empty());
        ++infeasible;
      }
      if (counts.cost > 0.0) ++paying;
    }
  }
  EXPECT_GT(paying, 5);
  EXPECT_GT(infeasible, 5);
}

TEST(CountSweptObjects, CountsChargesNotVoxels) {
  // Two points in one cell of one state are two charges; the first state is charged or not.
  auto body = std::make_shared<PointBody>(std::vector<Eigen::Vector3d>{{0, 0, 0}, {0.3, 0, 0}},
                                          std::vector<DeformationVoxel>{kRigidBody, kRigidBody});
  const DeformationCostModel model = Model(SlabEnvironment(kSoftWall), body);
  const SweptObjectCounts one = CountSweptObjects(model, {At(Eigen::Vector3d(4.2, 1.5, 1.5))});
  EXPECT_EQ(one.object_ids, std::vector<std::uint32_t>{1});
  EXPECT_EQ(one.counts, std::vector<std::int64_t>{2});
  EXPECT_TRUE(CountSweptObjects(model, {At(Eigen::Vector3d(4.2, 1.5, 1.5))}, false).object_ids.empty());
  // Across the slab (cells 4–6) and back: each cell once, the second pass free.
  const SweptObjectCounts across = CountSweptObjects(Model(SlabEnvironment(kSoftWall), RowBody({kRigidBody})),
                                                     [] {
                                                       std::vector<Eigen::Isometry3d> p = StepsAlongX(1, 8);
                                                       const std::vector<Eigen::Isometry3d> back = StepsAlongX(8, 1);
                                                       p.insert(p.end(), back.begin(), back.end());
                                                       return p;
                                                     }());
  EXPECT_EQ(across.counts, std::vector<std::int64_t>{3});
  EXPECT_THROW(CountSweptObjects({{PlacedBody{nullptr, Eigen::Isometry3d::Identity()}}}), std::invalid_argument);
}

}  // namespace
}  // namespace pliant::deform
