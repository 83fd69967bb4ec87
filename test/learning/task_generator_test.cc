// SPDX-License-Identifier: BSD-3-Clause
// Tests of learning/task_generator.h on synthetic grids where the answer is known: two boxes
// across a 4-cell gap (edge points, watershed, targets), touching and far-apart boxes, unknown
// objects, an impossible clearance, determinism and bad input.
#include <pliant/learning/task_generator.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "support/expect_throws_message.h"

namespace pliant::learning {
namespace {

using deform::DeformationVoxel;
using Environment = grid::VoxelGrid<DeformationVoxel>;

constexpr double kGapSceneResolution = 0.01;

// 24 × 16 × 16 cells of 1 cm at the origin: object 1 in cells x [4, 10), object 2 in x [14, 20),
// both y, z [4, 12): a gap of cells x 10..13 (4 cm) and a 4-cell margin all round.
std::shared_ptr<Environment> TwoBoxesWithGap() {
  auto env = std::make_shared<Environment>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), kGapSceneResolution, {24, 16, 16}), DeformationVoxel::Empty());
  for (int i = 0; i < 24; ++i)
    for (int j = 4; j < 12; ++j)
      for (int k = 4; k < 12; ++k) {
        if (i >= 4 && i < 10) env->mutable_at({i, j, k}) = DeformationVoxel{0.5f, 1.0f, 1u};
        if (i >= 14 && i < 20) env->mutable_at({i, j, k}) = DeformationVoxel{0.5f, 3.0f, 2u};
      }
  return env;
}

// Params at the synthetic scale: targets 0–3 cm from the edge point, 2 cells of clearance.
TaskGeneratorParams SyntheticParams() {
  TaskGeneratorParams p;
  p.min_target_distance = 0.005;
  p.max_target_distance = 0.03;
  p.min_clearance = 0.02;
  p.max_edge_distance = 0.05;
  p.tie_tolerance = 1e-6;
  return p;
}

grid::GridIndex CellOf(const Environment& env, const Eigen::Vector3d& p) {
  const auto cell = env.geometry().WorldToIndex(p);
  EXPECT_TRUE(cell.has_value()) << p.transpose();
  return cell.value_or(grid::GridIndex::Zero());
}

GTEST_TEST(TaskGenerator, EdgePointsAreTheMiddleOfTheGap) {
  const auto env = TwoBoxesWithGap();
  const TaskGenerator gen(env, SyntheticParams());
  EXPECT_EQ(gen.object_ids(), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_TRUE(gen.HasObject(2));
  EXPECT_FALSE(gen.HasObject(3));
  // Cells x 11 and 12 are 2 and 3 cells from the two boxes (|d1 − d2| = 1 cell, min 2 cells);
  // every other free cell is farther from one box or off the bisector.
  const std::vector<Eigen::Vector3d> edges = gen.EdgePoints(ObjectPair(2, 1));
  std::set<std::vector<int>> expected, got;
  for (int i : {11, 12})
    for (int j = 4; j < 12; ++j)
      for (int k = 4; k < 12; ++k) expected.insert({i, j, k});
  for (const auto& p : edges) {
    const grid::GridIndex c = CellOf(*env, p);
    EXPECT_TRUE(p.isApprox(env->geometry().CellCenter(c))) << p.transpose();
    got.insert({c.x(), c.y(), c.z()});
  }
  EXPECT_EQ(edges.size(), expected.size());
  EXPECT_EQ(got, expected);
  EXPECT_EQ(gen.PairsWithEdgePoints(), (std::vector<ObjectPair>{ObjectPair(1, 2)}));
}

GTEST_TEST(TaskGenerator, WatershedIsFiniteInsideTheGapAndInfiniteOutside) {
  const auto env = TwoBoxesWithGap();
  const TaskGenerator gen(env, SyntheticParams());
  // Deep in the gap the field is flat along the gap (a plateau of local maxima) ...
  for (const grid::GridIndex& c : {grid::GridIndex(11, 8, 8), grid::GridIndex(12, 6, 9)}) {
    const auto top = gen.WatershedMaximum(c);
    ASSERT_TRUE(top.has_value()) << c.transpose();
    EXPECT_TRUE(top->isApprox(env->geometry().CellCenter(c)));
  }
  // ... a cell next to a box ascends to it ...
  const auto from_side = gen.WatershedMaximum({10, 8, 8});
  ASSERT_TRUE(from_side.has_value());
  const grid::GridIndex m = CellOf(*env, *from_side);
  EXPECT_TRUE(m.x() == 11 || m.x() == 12) << m.transpose();
  EXPECT_NEAR(gen.sdf().CellValue(m), 2 * kGapSceneResolution, 1e-8);
  // ... while the open space around the pair rises to the border and out of the grid, from the
  // margin, from above the gap and from inside a box.
  for (const grid::GridIndex& c : {grid::GridIndex(1, 8, 8), grid::GridIndex(0, 0, 0), grid::GridIndex(11, 14, 8),
                                   grid::GridIndex(11, 12, 8), grid::GridIndex(6, 8, 8)})
    EXPECT_FALSE(gen.WatershedMaximum(c).has_value()) << c.transpose();
  // Every cell that can hold a target (clear by 2 cells, finite) is in the gap's middle slab.
  for (std::int64_t c = 0; c < env->num_cells(); ++c) {
    const grid::GridIndex i = env->geometry().IndexOf(c);
    if (!gen.IsTargetCandidate(ObjectPair(1, 2), env->geometry().CellCenter(i))) continue;
    EXPECT_TRUE(i.x() == 11 || i.x() == 12) << i.transpose();
    EXPECT_TRUE(i.y() >= 4 && i.y() < 12 && i.z() >= 4 && i.z() < 12) << i.transpose();
  }
  EXPECT_TRUE(gen.IsTargetCandidate(ObjectPair(1, 2), env->geometry().CellCenter({11, 8, 8})));
  EXPECT_FALSE(gen.IsTargetCandidate(ObjectPair(1, 3), env->geometry().CellCenter({11, 8, 8})));  // unknown
  EXPECT_FALSE(gen.IsTargetCandidate(ObjectPair(1, 2), Eigen::Vector3d(-0.01, 0.08, 0.08)));      // outside the grid
  PLIANT_EXPECT_THROWS_MESSAGE(gen.WatershedMaximum({24, 0, 0}), std::invalid_argument, "outside the grid");
}

GTEST_TEST(TaskGenerator, TargetsAreInTheShellInTheGapAndDeterministic) {
  const auto env = TwoBoxesWithGap();
  const TaskGeneratorParams p = SyntheticParams();
  const TaskGenerator gen(env, p);
  const auto edges = gen.EdgePoints(ObjectPair(1, 2));
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    core::Rng rng(seed), again(seed);
    const TaskGenerationResult r = gen.Generate(ObjectPair(1, 2), rng);
    ASSERT_EQ(r.status, TaskGenerationStatus::kOk) << seed;
    EXPECT_EQ(r.task.pair, ObjectPair(1, 2));
    EXPECT_EQ(r.num_edge_points, static_cast<int>(edges.size()));
    EXPECT_GE(r.target_checks, 1);
    EXPECT_NE(
        std::find_if(edges.begin(), edges.end(), [&](const Eigen::Vector3d& e) { return e == r.task.edge_point; }),
        edges.end());
    const double d = (r.task.target - r.task.edge_point).norm();
    EXPECT_GE(d, p.min_target_distance - 1e-12);
    EXPECT_LE(d, p.max_target_distance + 1e-12);
    const grid::GridIndex c = CellOf(*env, r.task.target);
    EXPECT_TRUE(c.x() == 11 || c.x() == 12) << c.transpose();
    EXPECT_GE(gen.sdf().CellValue(c), p.min_clearance - 1e-8);
    EXPECT_FALSE(env->at(c).is_material());
    const TaskGenerationResult same = gen.Generate(ObjectPair(2, 1), again);
    EXPECT_EQ(same.task.target, r.task.target);
    EXPECT_EQ(same.target_checks, r.target_checks);
  }
}

GTEST_TEST(TaskGenerator, StatusesForUnknownObjectsNoGapAndImpossibleClearance) {
  const auto env = TwoBoxesWithGap();
  core::Rng rng(1);
  const TaskGenerator gen(env, SyntheticParams());
  const TaskGenerationResult unknown = gen.Generate(ObjectPair(1, 7), rng);
  EXPECT_EQ(unknown.status, TaskGenerationStatus::kUnknownObject);
  EXPECT_STREQ(ToString(unknown.status), "unknown-object");
  EXPECT_TRUE(gen.EdgePoints(ObjectPair(1, 7)).empty());
  // The pair's closest approach (2 cells) beyond max_edge_distance: they do not face each other.
  TaskGeneratorParams tight = SyntheticParams();
  tight.max_edge_distance = 0.015;
  const TaskGenerator near_only(env, tight);
  EXPECT_EQ(near_only.Generate(ObjectPair(1, 2), rng).status, TaskGenerationStatus::kNoEdgePoints);
  EXPECT_TRUE(near_only.PairsWithEdgePoints().empty());
  // Touching boxes that fill the grid's cross-section: no free cell between them.
  auto touching = std::make_shared<Environment>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), kGapSceneResolution, {12, 4, 4}), DeformationVoxel::Empty());
  for (std::int64_t c = 0; c < touching->num_cells(); ++c)
    (*touching)[c] = DeformationVoxel{0.5f, 1.0f, touching->geometry().IndexOf(c).x() < 6 ? 1u : 2u};
  const TaskGenerationResult no_gap = TaskGenerator(touching, SyntheticParams()).Generate(ObjectPair(1, 2), rng);
  EXPECT_EQ(no_gap.status, TaskGenerationStatus::kNoEdgePoints);
  EXPECT_EQ(no_gap.num_edge_points, 0);
  // A clearance no cell has: the edge point is found, no target after the whole budget.
  TaskGeneratorParams clear = SyntheticParams();
  clear.min_clearance = 1.0;
  clear.max_target_checks = 50;
  const TaskGenerationResult none = TaskGenerator(env, clear).Generate(ObjectPair(1, 2), rng);
  EXPECT_EQ(none.status, TaskGenerationStatus::kNoTargetPoints);
  EXPECT_EQ(none.target_checks, 50);
  EXPECT_GT(none.num_edge_points, 0);
  const int edge_x = CellOf(*env, none.task.edge_point).x();
  EXPECT_TRUE(edge_x == 11 || edge_x == 12) << edge_x;
  EXPECT_STREQ(ToString(none.status), "no-target-points");
}

GTEST_TEST(TaskGenerator, WithTargetCopiesTheParamsAndValidates) {
  ProbeTaskParams base;
  base.target_tolerance = 0.004;
  const ProbeTaskParams p = WithTarget(base, Eigen::Vector3d(0.01, 0.02, 0.03));
  EXPECT_EQ(p.target, Eigen::Vector3d(0.01, 0.02, 0.03));
  EXPECT_EQ(p.target_tolerance, 0.004);
  EXPECT_EQ(base.target, Eigen::Vector3d::Zero());
  PLIANT_EXPECT_INVALID_ARGUMENT(WithTarget(base, Eigen::Vector3d(std::nan(""), 0, 0)), "target");
}

GTEST_TEST(TaskGenerator, BadInputThrowsNamingIt) {
  const auto env = TwoBoxesWithGap();
  PLIANT_EXPECT_INVALID_ARGUMENT(TaskGenerator(nullptr), "environment must not be null");
  const auto bad = [&](auto mutate, const char* what) {
    TaskGeneratorParams p;
    mutate(p);
    PLIANT_EXPECT_INVALID_ARGUMENT(p.Validate(), what);
    PLIANT_EXPECT_INVALID_ARGUMENT(TaskGenerator(env, p), what);
  };
  bad([](TaskGeneratorParams& p) { p.min_target_distance = -0.001; }, "min_target_distance");
  bad([](TaskGeneratorParams& p) { p.min_target_distance = INFINITY; }, "min_target_distance");
  bad([](TaskGeneratorParams& p) { p.max_target_distance = 0.001; }, "max_target_distance");  // < d_min
  bad([](TaskGeneratorParams& p) { p.max_target_distance = std::nan(""); }, "max_target_distance");
  bad([](TaskGeneratorParams& p) { p.min_clearance = -1.0; }, "min_clearance");
  bad([](TaskGeneratorParams& p) { p.max_edge_distance = 0.0; }, "max_edge_distance");
  bad([](TaskGeneratorParams& p) { p.max_edge_distance = std::nan(""); }, "max_edge_distance");
  bad([](TaskGeneratorParams& p) { p.tie_tolerance = -1e-9; }, "tie_tolerance");
  bad([](TaskGeneratorParams& p) { p.max_target_checks = 0; }, "max_target_checks");
  TaskGeneratorParams unbounded;
  unbounded.max_edge_distance = INFINITY;  // the original's behaviour is allowed
  EXPECT_NO_THROW(unbounded.Validate());
}

}  // namespace
}  // namespace pliant::learning
