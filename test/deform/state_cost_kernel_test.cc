// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of internal/state_cost_kernel.h: the scalar reference, the 4-lane loop and the AVX2
/// loop agree on the same random states over several scenes and out-of-bounds policies, both
/// through EvaluateState's broad phase and on every point of the body. The AVX2 path is skipped
/// (with a message) only on CPUs without AVX2; the 4-lane path runs everywhere with GCC/Clang.
#include <pliant/deform/internal/state_cost_kernel.h>

#include <sys/mman.h>

#include <cfloat>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>
#include <pliant/deform/deformation_cost_model.h>

#include "support/eigen_test_helpers.h"
#include "support/expect_throws_message.h"
#include "support/test_scenes.h"

namespace pliant::deform {
namespace {

using internal::StateKernelPath;
using Grid = grid::VoxelGrid<DeformationVoxel>;

using test::kOutOfBoundsPolicies;

/// A scene, and a box from which random body positions are drawn (reaching outside the grid).
struct KernelScene {
  std::string name;
  test::TestScene scene;
  Eigen::Vector3d lo, hi;
};

/// 40³ cells of 1 cm, 40 % material of mixed kinds (rigid, soft, infinitely sensitive), and a
/// body of 1001 random points of mixed materials (1001 = 1 mod 4 and mod 8: every loop has a
/// scalar tail).
test::TestScene RandomMaterialScene(std::uint64_t seed) {
  core::Rng rng(seed);
  const DeformationVoxel kinds[] = {test::Rigid(1),
                                    test::Soft(2),
                                    {0.25f, 2.0f, 3},
                                    {1.0f, 0.75f, 4},
                                    {0.5f, std::numeric_limits<float>::infinity(), 5}};
  test::TestScene scene;
  scene.environment = std::make_shared<Grid>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), 0.01, {40, 40, 40}), DeformationVoxel::Empty());
  for (std::int64_t i = 0; i < scene.environment->geometry().num_cells(); ++i)
    if (rng.Uniform(0, 1) < 0.4) (*scene.environment)[i] = kinds[rng.UniformInt(0, 4)];
  const DeformationVoxel body_kinds[] = {{0.0f, 0.0f, 0}, {0.5f, 1.0f, 0}, {0.8f, 0.3f, 0}, DeformationVoxel::Empty()};
  std::vector<Eigen::Vector3d> points;
  std::vector<DeformationVoxel> materials;
  for (int i = 0; i < 1001; ++i) {
    points.push_back(Eigen::Vector3d(rng.Uniform(-0.06, 0.06), rng.Uniform(-0.06, 0.06), rng.Uniform(-0.06, 0.06)));
    materials.push_back(body_kinds[rng.UniformInt(0, 3)]);
  }
  scene.body = std::make_shared<PointBody>(points, materials);
  return scene;
}

std::vector<KernelScene> Scenes() {
  return {{"cube_wall_soft", test::CubeWall(false), Eigen::Vector3d::Constant(-0.03), Eigen::Vector3d::Constant(0.51)},
          {"cube_wall_rigid", test::CubeWall(true), Eigen::Vector3d::Constant(-0.03), Eigen::Vector3d::Constant(0.51)},
          {"triple_wall_rigid", test::TripleWall(0), Eigen::Vector3d(-0.02, -0.02, -0.02),
           Eigen::Vector3d(0.26, 0.55, 0.26)},
          {"triple_wall_soft_soft", test::TripleWall(3), Eigen::Vector3d(-0.02, -0.02, -0.02),
           Eigen::Vector3d(0.26, 0.55, 0.26)},
          {"random_materials", RandomMaterialScene(7), Eigen::Vector3d::Constant(-0.05),
           Eigen::Vector3d::Constant(0.45)}};
}

/// Float lanes versus a double chain: each lane sums at most n non-negative float costs, so the
/// difference is within n · FLT_EPSILON of the total (plus the float rounding of each cost).
double FloatSumTolerance(int n, double total) { return (n + 2) * static_cast<double>(FLT_EPSILON) * total + 1e-12; }

/// The paths compared with the scalar reference, or a skip message.
std::vector<StateKernelPath> PathsUnderTest() {
  std::vector<StateKernelPath> paths = {StateKernelPath::kLanes4};
  if (internal::StateKernelPathAvailable(StateKernelPath::kAvx2)) paths.push_back(StateKernelPath::kAvx2);
  return paths;
}

const char* Name(StateKernelPath path) { return path == StateKernelPath::kAvx2 ? "avx2" : "lanes4"; }

void ExpectAgrees(const StateCost& reference, const StateCost& other, int n, const std::string& where) {
  ASSERT_EQ(other.feasible, reference.feasible) << where;
  if (!reference.feasible) return;  // counts are lower bounds then, cost 0
  EXPECT_EQ(other.num_infeasible_points, reference.num_infeasible_points) << where;
  EXPECT_EQ(other.num_out_of_bounds_points, reference.num_out_of_bounds_points) << where;
  EXPECT_NEAR(other.cost, reference.cost, FloatSumTolerance(n, reference.cost)) << where;
}

/// Runs one path over every point of the body at X_WB (no broad phase).
StateCost RunAllPoints(const DeformationCostModel& model, const Eigen::Isometry3d& X_WB, StateKernelPath path) {
  const PointBody& body = model.body();
  const internal::StateKernelInput in{internal::CellTransform(model.environment().geometry(), X_WB),
                                      model.environment().data(),
                                      body.x(),
                                      body.y(),
                                      body.z(),
                                      body.deformability(),
                                      body.sensitivity(),
                                      body.size(),
                                      model.out_of_bounds_voxel(),
                                      model.params().out_of_bounds == OutOfBoundsPolicy::kInfeasible};
  internal::StateKernelSums sums;
  internal::RunStateKernel(path, in, &sums);
  StateCost result;
  result.feasible = sums.infeasible == 0 && !(in.outside_is_fatal && sums.outside > 0);
  result.cost = result.feasible ? sums.sum : 0.0;
  result.num_infeasible_points = sums.infeasible;
  result.num_out_of_bounds_points = sums.outside;
  return result;
}

TEST(StateCostKernel, ScalarAndFourLanesAreAvailableAndBestIsEvaluateState) {
  EXPECT_TRUE(internal::StateKernelPathAvailable(StateKernelPath::kScalar));
  EXPECT_TRUE(internal::StateKernelPathAvailable(StateKernelPath::kBest));
#if PLIANT_DEFORM_VECTOR_KERNEL
  EXPECT_TRUE(internal::StateKernelPathAvailable(StateKernelPath::kLanes4));
#endif
  const test::TestScene scene = test::CubeWall(false);
  const DeformationCostModel model = test::MakeModel(scene, OutOfBoundsPolicy::kFree);
  core::Rng rng(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Isometry3d X =
        test::RandomPose(&rng, Eigen::Vector3d::Constant(0.0), Eigen::Vector3d::Constant(0.48));
    const StateCost a = model.EvaluateState(X), b = internal::EvaluateStateKernel(model, X, StateKernelPath::kBest);
    EXPECT_EQ(a.feasible, b.feasible);
    EXPECT_EQ(a.cost, b.cost);  // the same loop: bit-identical
  }
}

TEST(StateCostKernel, UnavailablePathThrows) {
  const test::TestScene scene = test::CubeWall(false);
  const DeformationCostModel model = test::MakeModel(scene, OutOfBoundsPolicy::kFree);
  const auto unknown = static_cast<StateKernelPath>(99);
  EXPECT_FALSE(internal::StateKernelPathAvailable(unknown));
  PLIANT_EXPECT_INVALID_ARGUMENT(internal::EvaluateStateKernel(model, Eigen::Isometry3d::Identity(), unknown),
                                 "path unknown is not available");
}

// Each SIMD path against the scalar reference, through EvaluateState's broad phase.
TEST(StateCostKernel, SimdPathsMatchScalarReferenceThroughBroadPhase) {
  int compared = 0, feasible = 0, infeasible = 0;
  for (const KernelScene& s : Scenes()) {
    for (OutOfBoundsPolicy policy : kOutOfBoundsPolicies) {
      const DeformationCostModel model = test::MakeModel(s.scene, policy);
      core::Rng rng(11);
      for (int k = 0; k < 300; ++k) {
        const Eigen::Isometry3d X = test::RandomPose(&rng, s.lo, s.hi);
        const StateCost reference = internal::EvaluateStateKernel(model, X, StateKernelPath::kScalar);
        (reference.feasible ? feasible : infeasible) += 1;
        for (StateKernelPath path : PathsUnderTest()) {
          ExpectAgrees(reference, internal::EvaluateStateKernel(model, X, path), model.body().size(),
                       s.name + " policy " + std::to_string(static_cast<int>(policy)) + " state " +
                           std::to_string(k) + " " + Name(path));
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(feasible, 500);  // both outcomes are well represented
  EXPECT_GT(infeasible, 500);
  EXPECT_GT(compared, 0);
}

// The same on every point of the body (no broad phase: many points lie in material).
TEST(StateCostKernel, SimdPathsMatchScalarReferenceOnAllPoints) {
  int with_cost = 0;
  for (const KernelScene& s : Scenes()) {
    for (OutOfBoundsPolicy policy : kOutOfBoundsPolicies) {
      const DeformationCostModel model = test::MakeModel(s.scene, policy);
      core::Rng rng(12);
      for (int k = 0; k < 300; ++k) {
        const Eigen::Isometry3d X = test::RandomPose(&rng, s.lo, s.hi);
        const StateCost reference = RunAllPoints(model, X, StateKernelPath::kScalar);
        with_cost += reference.feasible && reference.cost > 0.0;
        // The broad phase is exact: it agrees with the full scalar loop on feasibility.
        ASSERT_EQ(internal::EvaluateStateKernel(model, X, StateKernelPath::kScalar).feasible, reference.feasible)
            << s.name << " state " << k;
        for (StateKernelPath path : PathsUnderTest())
          ExpectAgrees(reference, RunAllPoints(model, X, path), model.body().size(),
                       s.name + " policy " + std::to_string(static_cast<int>(policy)) + " state " +
                           std::to_string(k) + " " + Name(path) + " (all points)");
      }
    }
  }
  EXPECT_GT(with_cost, 100);
}

// The AVX2 path on its own, so a machine without AVX2 reports the skip.
TEST(StateCostKernel, Avx2PathMatchesScalarReference) {
  if (!internal::StateKernelPathAvailable(StateKernelPath::kAvx2))
    GTEST_SKIP() << "this CPU lacks AVX2 (or the library was built without the AVX2 kernel); the 4-lane "
                    "path was compared with the scalar reference";
  for (const KernelScene& s : Scenes()) {
    const DeformationCostModel model = test::MakeModel(s.scene, OutOfBoundsPolicy::kRigid);
    core::Rng rng(13);
    for (int k = 0; k < 200; ++k) {
      const Eigen::Isometry3d X = test::RandomPose(&rng, s.lo, s.hi);
      ExpectAgrees(RunAllPoints(model, X, StateKernelPath::kScalar), RunAllPoints(model, X, StateKernelPath::kAvx2),
                   model.body().size(), s.name + " state " + std::to_string(k));
    }
  }
}

// Past kMaxAvx2Cells the AVX2 gather's 32-bit word offsets (3·linear) would overflow; such grids
// take the 4-lane path. A 1024 × 1024 × 700 grid (734 M cells, 8.8 GB) is mapped without
// reserving memory (untouched pages read as zeros, i.e. rigid D 0 S 0, and cost nothing), a few
// cells past the limit are written, and every path must read them where the scalar path does.
TEST(StateCostKernel, GridsPastTheAvx2IndexLimitGiveTheScalarResult) {
  const grid::GridIndex dims(1024, 1024, 700);
  const std::int64_t cells = std::int64_t{dims.x()} * dims.y() * dims.z();
  ASSERT_GT(cells, internal::kMaxAvx2Cells);
  const std::size_t bytes = static_cast<std::size_t>(cells) * sizeof(DeformationVoxel);
  void* memory = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (memory == MAP_FAILED) GTEST_SKIP() << "cannot map " << bytes << " bytes of address space";
  auto* env = static_cast<DeformationVoxel*>(memory);
  const grid::GridGeometry g(Eigen::Isometry3d::Identity(), 0.01, dims);
  // Eight body points in cells past the limit (z = 690..697), in soft material except one empty.
  std::vector<float> x, y, z, d, s;
  for (int k = 0; k < 8; ++k) {
    const grid::GridIndex c(1000 - k, 1000, 690 + k);
    ASSERT_GT(g.LinearIndex(c), internal::kMaxAvx2Cells);
    env[g.LinearIndex(c)] = k == 3 ? DeformationVoxel::Empty() : DeformationVoxel{0.5f, 1.0f + k, 1};
    const Eigen::Vector3d p = g.CellCenter(c);
    x.push_back(static_cast<float>(p.x()));
    y.push_back(static_cast<float>(p.y()));
    z.push_back(static_cast<float>(p.z()));
    d.push_back(0.0f);  // a rigid body: each point pays its cell's S
    s.push_back(1.0f);
  }
  const internal::StateKernelInput in{internal::CellTransform(g, Eigen::Isometry3d::Identity()),
                                      env, x.data(), y.data(), z.data(), d.data(), s.data(), 8,
                                      DeformationVoxel::Empty(), false};
  double expected = 0.0;
  for (int k = 0; k < 8; ++k) expected += k == 3 ? 0.0 : 1.0 + k;
  for (const StateKernelPath path : {StateKernelPath::kScalar, StateKernelPath::kLanes4, StateKernelPath::kAvx2}) {
    if (!internal::StateKernelPathAvailable(path)) continue;
    internal::StateKernelSums sums;
    internal::RunStateKernel(path, in, &sums);
    EXPECT_EQ(sums.infeasible, 0) << static_cast<int>(path);
    EXPECT_DOUBLE_EQ(sums.sum, expected) << static_cast<int>(path);
  }
  ::munmap(memory, bytes);
}

// Float lanes can sum huge finite pair costs to infinity while the scalar path's double sum stays
// finite: a total past the float range is infeasible on every path (it used to be "feasible"
// with an infinite cost on the SIMD paths and a finite one on the scalar path).
TEST(StateCostKernel, ANonFiniteTotalIsInfeasibleOnEveryPath) {
  const grid::GridGeometry g(Eigen::Isometry3d::Identity(), 0.1, grid::GridIndex(4, 4, 4));
  auto env = std::make_shared<Grid>(g, DeformationVoxel{0.5f, FLT_MAX, 1});  // every cell: S = the largest float
  std::vector<DeformationVoxel> materials(16, DeformationVoxel::Rigid(1.0f));
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 16; ++k) points.push_back(g.CellCenter(grid::GridIndex(k % 4, k / 4, 1)));
  const DeformationCostModel model(env, std::make_shared<PointBody>(points, materials));
  for (const StateKernelPath path : {StateKernelPath::kScalar, StateKernelPath::kLanes4, StateKernelPath::kAvx2}) {
    if (!internal::StateKernelPathAvailable(path)) continue;
    const StateCost c = internal::EvaluateStateKernel(model, Eigen::Isometry3d::Identity(), path);
    EXPECT_FALSE(c.feasible) << static_cast<int>(path) << ": cost " << c.cost;
  }
  EXPECT_FALSE(model.EvaluateState(Eigen::Isometry3d::Identity()).feasible);
}

}  // namespace
}  // namespace pliant::deform
