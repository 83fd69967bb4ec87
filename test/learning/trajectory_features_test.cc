// SPDX-License-Identifier: BSD-3-Clause
// Tests of learning/trajectory_features.h: swept-once counts per object, path-length column,
// the cost identity C = Σ_k S_k·n_k against deform::EvaluatePathCost, and uniform resampling.
#include <pliant/learning/trajectory_features.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/deform/path_cost.h>

#include "support/expect_throws_message.h"
#include "support/test_scenes.h"

namespace pliant::learning {
namespace {

using deform::DeformationVoxel;
using test::At;
using test::CellBox;

constexpr double kRes = 0.01;

// 40×20×20 cells of 1 cm: object 1 (D 0.5, S 0.5) in cells x [10, 20), object 2 (D 0.25, S 2)
// in x [25, 30); both y, z [4, 16). Object 3 (D 0.8, S 0.3) in x [32, 36), y, z [4, 16).
std::shared_ptr<grid::VoxelGrid<DeformationVoxel>> TwoBoxes(bool third = false) {
  auto env = std::make_shared<grid::VoxelGrid<DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), kRes, {40, 20, 20}), DeformationVoxel::Empty());
  std::vector<deform::MaterialShape> shapes{CellBox("a", {10, 4, 4}, {20, 16, 16}, kRes, {0.5f, 0.5f, 1u}),
                                            CellBox("b", {25, 4, 4}, {30, 16, 16}, kRes, {0.25f, 2.0f, 2u})};
  if (third) shapes.push_back(CellBox("c", {32, 4, 4}, {36, 16, 16}, kRes, {0.8f, 0.3f, 3u}));
  deform::RasterizeShapes(shapes, 0.0, env.get());
  return env;
}

// A rigid (D 0, S 1) n×n×m lattice of points `spacing` apart, centred on the body origin.
std::shared_ptr<deform::PointBody> Lattice(int nx, int ny, int nz, double spacing) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        points.push_back(spacing * Eigen::Vector3d(i - 0.5 * (nx - 1), j - 0.5 * (ny - 1), k - 0.5 * (nz - 1)));
  return std::make_shared<deform::PointBody>(
      points, std::vector<DeformationVoxel>(points.size(), DeformationVoxel::Rigid(1.0f)));
}

// World point at the centre of cell (i, j, k).
Eigen::Vector3d Centre(double i, double j, double k) { return kRes * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5); }

GTEST_TEST(TrajectoryFeatures, StraightPassCountsEachVoxelOnceEvenBackAndForth) {
  const auto env = TwoBoxes();
  const auto body = Lattice(1, 3, 3, kRes);  // a 3×3 cross-section moving along x
  const std::vector<Eigen::Isometry3d> once{At(Centre(2, 10, 10)), At(Centre(22, 10, 10))};
  const TrajectoryFeatures f = ComputeTrajectoryFeatures(*env, *body, once);
  ASSERT_EQ(f.object_ids, (std::vector<std::uint32_t>{1, 2}));
  ASSERT_EQ(f.increments.rows(), 2);
  ASSERT_EQ(f.increments.cols(), 3);
  EXPECT_EQ(f.totals[1], 9 * 10);  // 9 rows through the 10 cells of box a
  EXPECT_EQ(f.totals[2], 0);
  EXPECT_EQ(f.increments(0, 1), 0);  // the start is in free space
  // Back and forth three times: nothing new after the first pass.
  const std::vector<Eigen::Isometry3d> zigzag{At(Centre(2, 10, 10)), At(Centre(22, 10, 10)), At(Centre(2, 10, 10)),
                                              At(Centre(22, 10, 10))};
  const TrajectoryFeatures g = ComputeTrajectoryFeatures(*env, *body, zigzag);
  EXPECT_EQ(g.totals[1], 90);
  EXPECT_EQ(g.increments(1, 1), 90);
  EXPECT_EQ(g.increments(2, 1), 0);
  EXPECT_EQ(g.increments(3, 1), 0);
  EXPECT_NEAR(g.totals[0], 3 * 0.2, 1e-12);
}

GTEST_TEST(TrajectoryFeatures, TwoObjectsAreCountedSeparately) {
  const auto env = TwoBoxes();
  const auto body = Lattice(1, 2, 2, kRes);
  // The 2×2 points sit at cell centres (y, z 6.5 and 7.5 cells) while the body moves along x.
  const auto at = [](double x) { return At(kRes * Eigen::Vector3d(x + 0.5, 7, 7)); };
  const std::vector<Eigen::Isometry3d> path{at(1), at(15), at(38)};
  const TrajectoryFeatures f = ComputeTrajectoryFeatures(*env, *body, path);
  // Step 1 (x 1 → 15) enters box a up to cell 15 (6 cells), step 2 the rest of a and all of b.
  EXPECT_EQ(f.increments(1, 1), 4 * 6);
  EXPECT_EQ(f.increments(1, 2), 0);
  EXPECT_EQ(f.increments(2, 1), 4 * 4);
  EXPECT_EQ(f.increments(2, 2), 4 * 5);
  EXPECT_EQ(f.totals[1], 40);
  EXPECT_EQ(f.totals[2], 20);
}

GTEST_TEST(TrajectoryFeatures, PathLengthIncrementsSumToPathLength) {
  const auto env = TwoBoxes();
  const auto body = Lattice(2, 2, 2, 2 * kRes);
  std::vector<Eigen::Isometry3d> path;
  double length = 0.0, translation = 0.0;
  for (int t = 0; t < 7; ++t) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    path.push_back(At(Centre(5 + 4 * t, 10 + (t % 2), 9), R));
    if (t > 0) {
      translation += (path[t].translation() - path[t - 1].translation()).norm();
      length += PoseDistance(path[t - 1], path[t], PoseMetric{0.05});
    }
  }
  TrajectoryFeatureParams params;
  params.metric.rotation_weight = 0.05;
  const TrajectoryFeatures f = ComputeTrajectoryFeatures(*env, *body, path, params);
  EXPECT_NEAR(f.totals[0], length, 1e-12);
  EXPECT_NEAR(length - translation, 0.05 * 0.3 * 6, 1e-9);  // each step turns 0.3 rad
  EXPECT_EQ(f.increments(0, 0), 0.0);
  params.metric.rotation_weight = 0.0;
  EXPECT_NEAR(ComputeTrajectoryFeatures(*env, *body, path, params).totals[0], translation, 1e-12);
}

// The header's identity: a rigid body whose points never share a cell pays S_k per swept voxel
// of object k, so deform's swept-once cost on the densified path is Σ_k S_k · n_k.
GTEST_TEST(TrajectoryFeatures, SweptOnceCostIsLinearInSensitivities) {
  const auto env = TwoBoxes(/*third=*/true);
  const auto body = Lattice(3, 2, 3, 2 * kRes);  // 2 cells apart > √3: never two points in a cell
  deform::DeformationCostModelParams model_params;
  model_params.out_of_bounds = deform::OutOfBoundsPolicy::kFree;
  const deform::DeformationCostModel model(env, body, model_params);
  const double sensitivity[4] = {0.0, 0.5, 2.0, static_cast<double>(0.3f)};  // as stored (floats)
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Eigen::Isometry3d> path;
    for (int t = 0; t < 6; ++t) {
      const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      const Eigen::Matrix3d R = Eigen::AngleAxisd(1.5 * u(rng), axis).toRotationMatrix();
      path.push_back(At(Centre(4 + 6.4 * t, 10 + 2 * u(rng), 10 + 2 * u(rng)), R));
    }
    path.push_back(path[2]);  // and back through what is already swept
    const TrajectoryFeatures f = ComputeTrajectoryFeatures(model, path);
    ASSERT_EQ(f.object_ids, (std::vector<std::uint32_t>{1, 2, 3}));
    double linear = 0.0;
    for (std::size_t k = 0; k < f.object_ids.size(); ++k) {
      EXPECT_GT(f.totals[1 + static_cast<Eigen::Index>(k)], 0) << "trial " << trial << " misses object " << k + 1;
      linear += sensitivity[f.object_ids[k]] * f.totals[1 + static_cast<Eigen::Index>(k)];
    }
    const std::vector<Eigen::Isometry3d> dense = DensifyForSweep(path, body->radius(), kRes);
    EXPECT_EQ(f.num_evaluated_poses, static_cast<std::int64_t>(dense.size()));
    const deform::PathCost cost = deform::EvaluatePathCost(model, dense, deform::PathCostVariant::kSweptOnce);
    ASSERT_TRUE(cost.feasible);
    EXPECT_NEAR(cost.cost, linear, 1e-9 * linear) << "trial " << trial;
  }
}

GTEST_TEST(TrajectoryFeatures, DensifyMovesNoPointMoreThanTheStep) {
  const auto body = Lattice(3, 3, 3, 2 * kRes);
  const std::vector<Eigen::Isometry3d> path{
      At(Centre(5, 5, 5)), At(Centre(20, 8, 5), Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitY()).toRotationMatrix()),
      At(Centre(20, 8, 5), Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix())};
  const std::vector<Eigen::Isometry3d> dense = DensifyForSweep(path, body->radius(), kRes);
  EXPECT_TRUE(dense.back().isApprox(path.back()));
  for (std::size_t s = 1; s < dense.size(); ++s)
    for (int i = 0; i < body->size(); ++i)
      EXPECT_LE((dense[s] * body->point(i) - dense[s - 1] * body->point(i)).norm(), kRes * (1 + 1e-9));
}

GTEST_TEST(ResampleUniform, StepsHaveTheSpacingAndStayOnThePath) {
  // A straight line of length 1 in three uneven pieces, translation only.
  const std::vector<Eigen::Isometry3d> line{At({0, 0, 0}), At({0.1, 0, 0}), At({0.1, 0, 0}), At({0.75, 0, 0}),
                                            At({1.0, 0, 0})};
  const std::vector<Eigen::Isometry3d> r = ResampleUniform(line, 0.15, PoseMetric{0.0});
  ASSERT_EQ(r.size(), 8u);  // 0, 0.15, …, 0.90, then the end 1.0
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    EXPECT_NEAR(r[i].translation().x(), 0.15 * static_cast<double>(i), 1e-12);
    EXPECT_NEAR(r[i].translation().tail<2>().norm(), 0.0, 1e-15);
  }
  EXPECT_TRUE(r.back().isApprox(line.back()));
  // Rotation counts through the weight: a quarter turn about z with weight 2 is 2·π/2 long.
  const std::vector<Eigen::Isometry3d> turn{
      At({0, 0, 0}), At({0, 0, 0}, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix())};
  const std::vector<Eigen::Isometry3d> t = ResampleUniform(turn, 0.1, PoseMetric{2.0});
  ASSERT_EQ(t.size(), 33u);  // length π: s = 0, 0.1, …, 3.1, then the end
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    EXPECT_NEAR(PoseDistance(t[i - 1], t[i], PoseMetric{2.0}), 0.1, 1e-12);
    EXPECT_NEAR(PoseDistance(t[i - 1], t[i], PoseMetric{0.0}), 0.0, 1e-15);
  }
}

GTEST_TEST(ResampleUniform, ConsecutiveDistancesEqualSpacing) {
  std::vector<Eigen::Isometry3d> path;
  for (int t = 0; t < 5; ++t)
    path.push_back(At(Eigen::Vector3d(0.1 * t, 0.05 * t * t, 0),
                      Eigen::AngleAxisd(0.4 * t, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
  const PoseMetric metric{0.2};
  double total = 0.0;
  for (int t = 1; t < 5; ++t) total += PoseDistance(path[t - 1], path[t], metric);
  const double spacing = 0.07;
  const std::vector<Eigen::Isometry3d> r = ResampleUniform(path, spacing, metric);
  EXPECT_EQ(r.size(), static_cast<std::size_t>(std::ceil(total / spacing)) + 1);
  EXPECT_TRUE(r.front().isApprox(path.front()));
  EXPECT_TRUE(r.back().isApprox(path.back()));
  double sum = 0.0;
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double d = PoseDistance(r[i - 1], r[i], metric);
    sum += d;
    if (i + 1 < r.size()) {
      // Within one input segment the metric is exact; across a corner a step cuts it (≤ spacing).
      EXPECT_LE(d, spacing + 1e-12);
      EXPECT_GT(d, 0.5 * spacing);
    } else {
      EXPECT_LE(d, spacing + 1e-12);
    }
  }
  EXPECT_LE(sum, total + 1e-12);
}

GTEST_TEST(ResampleUniform, RejectsBadInput) {
  const std::vector<Eigen::Isometry3d> one{At({0, 0, 0})};
  PLIANT_EXPECT_INVALID_ARGUMENT(ResampleUniform(one, 0.1), "at least 2 poses");
  const std::vector<Eigen::Isometry3d> two{At({0, 0, 0}), At({1, 0, 0})};
  PLIANT_EXPECT_INVALID_ARGUMENT(ResampleUniform(two, 0.0), "spacing");
  PLIANT_EXPECT_INVALID_ARGUMENT(ResampleUniform(two, 0.1, PoseMetric{-1.0}), "rotation_weight");
  const std::vector<Eigen::Isometry3d> zero{At({0, 0, 0}), At({0, 0, 0})};
  EXPECT_EQ(ResampleUniform(zero, 0.1).size(), 2u);
}

}  // namespace
}  // namespace pliant::learning
