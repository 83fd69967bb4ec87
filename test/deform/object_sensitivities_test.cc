// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of WithObjectSensitivities: per-object replacement (soft and rigid voxels, others and
/// empty space untouched, +inf, S 0 making D-1 voxels empty) and its errors; and that the
/// swept-once cost in the replaced grid is Σ_k S_k·n_k with CountSweptObjects' counts.
#include <pliant/deform/object_sensitivities.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/deform/path_cost.h>

namespace pliant::deform {
namespace {

using grid::GridGeometry;
using grid::GridIndex;
using Grid = grid::VoxelGrid<DeformationVoxel>;

// 12×3×3 cells of 1 m: x 2–3 object 1 (D 0.5, S 1), x 5–6 object 2 (D 0.25, S 3), x 8 object 3
// (D 1, S 0.5: material though fully deformable), x 10 a rigid object 4 (D 0, S 1).
Grid Scene() {
  Grid env(GridGeometry(Eigen::Isometry3d::Identity(), 1.0, GridIndex(12, 3, 3)), DeformationVoxel::Empty());
  auto fill = [&](int x0, int x1, const DeformationVoxel& v) {
    for (int x = x0; x < x1; ++x)
      for (int y = 0; y < 3; ++y)
        for (int z = 0; z < 3; ++z) env.mutable_at(GridIndex(x, y, z)) = v;
  };
  fill(2, 4, {0.5f, 1.0f, 1});
  fill(5, 7, {0.25f, 3.0f, 2});
  fill(8, 9, {1.0f, 0.5f, 3});
  fill(10, 11, {0.0f, 1.0f, 4});
  return env;
}

TEST(WithObjectSensitivities, ReplacesTheNamedObjectsOnly) {
  const Grid env = Scene();
  const Grid out = WithObjectSensitivities(env, {{1, 7.5}, {4, 2.0}});
  for (std::int64_t c = 0; c < env.num_cells(); ++c) {
    const DeformationVoxel& a = env[c];
    const DeformationVoxel& b = out[c];
    EXPECT_EQ(b.deformability, a.deformability);
    EXPECT_EQ(b.object_id, a.object_id);
    if (a.is_material() && (a.object_id == 1 || a.object_id == 4)) {
      EXPECT_EQ(b.sensitivity, a.object_id == 1 ? 7.5f : 2.0f);
    } else {
      EXPECT_EQ(b, a);
    }
  }
  EXPECT_TRUE(out.at(GridIndex(10, 1, 1)).is_rigid());  // a rigid voxel stays rigid
  EXPECT_EQ(WithObjectSensitivities(env, {}).values(), env.values());
}

TEST(WithObjectSensitivities, InfinityAndZero) {
  const Grid env = Scene();
  const Grid out = WithObjectSensitivities(env, {{2, std::numeric_limits<double>::infinity()}, {3, 0.0}});
  EXPECT_TRUE(std::isinf(out.at(GridIndex(5, 0, 0)).sensitivity));
  // Object 3 has D 1: with S 0 its voxels are empty space.
  EXPECT_FALSE(out.at(GridIndex(8, 0, 0)).is_material());
  EXPECT_THROW(WithObjectSensitivities(out, {{3, 1.0}}), std::invalid_argument);
}

TEST(WithObjectSensitivities, RejectsBadValuesAndUnknownIds) {
  const Grid env = Scene();
  EXPECT_THROW(WithObjectSensitivities(env, {{1, -0.5}}), std::invalid_argument);
  EXPECT_THROW(WithObjectSensitivities(env, {{1, std::nan("")}}), std::invalid_argument);
  EXPECT_THROW(WithObjectSensitivities(env, {{1, 1e300}}), std::invalid_argument);  // beyond float
  EXPECT_THROW(WithObjectSensitivities(env, {{0, 1.0}}), std::invalid_argument);    // empty space is no object
  try {
    WithObjectSensitivities(env, {{1, 1.0}, {9, 1.0}, {11, 2.0}});
    ADD_FAILURE() << "unknown ids accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("9"), std::string::npos) << what;
    EXPECT_NE(what.find("11"), std::string::npos) << what;
  }
}

// The identity the learned objective rests on, along a 2-point rigid body's path through the
// three soft objects: the swept-once cost in the replaced grid is Σ_k S_k·n_k.
TEST(WithObjectSensitivities, SweptOnceCostIsLinearInTheSensitivities) {
  auto env = std::make_shared<const Grid>(Scene());
  auto body = std::make_shared<const PointBody>(std::vector<Eigen::Vector3d>{{0, 0, 0}, {0, 1, 0}},
                                                std::vector<DeformationVoxel>(2, DeformationVoxel::Rigid()));
  std::vector<Eigen::Isometry3d> poses;
  for (int x = 0; x <= 9; ++x) poses.push_back(Eigen::Isometry3d(Eigen::Translation3d(x + 0.5, 0.5, 1.5)));
  const DeformationCostModel model(env, body);
  const SweptObjectCounts counts = CountSweptObjects(model, poses);
  ASSERT_TRUE(counts.feasible);
  ASSERT_EQ(counts.object_ids, (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_EQ(counts.counts, (std::vector<std::int64_t>{4, 4, 2}));  // 2 rows × cells in x
  EXPECT_DOUBLE_EQ(counts.cost, 4 * 1.0 + 4 * 3.0 + 2 * 0.5);
  const std::map<std::uint32_t, double> s{{1, 0.25}, {2, 4.0}, {3, 10.0}};
  const DeformationCostModel replaced(std::make_shared<const Grid>(WithObjectSensitivities(*env, s)), body);
  const PathCost cost = EvaluatePathCost(replaced, poses, PathCostVariant::kSweptOnce);
  ASSERT_TRUE(cost.feasible);
  EXPECT_DOUBLE_EQ(cost.cost, 4 * 0.25 + 4 * 4.0 + 2 * 10.0);
}

}  // namespace
}  // namespace pliant::deform
