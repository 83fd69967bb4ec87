// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of learned_deformation_objective.h in two-object scenes (R^3, a 3×3 rigid probe): with
/// the grid's own sensitivities it is WeightedDeformationObjective(kSweptOnce); scaling S scales
/// the deformation term; the mean is the point estimate at the mean; worst case and CVaR by
/// hand; infinite exactly when a rigid voxel is hit; RRT* under the worst case goes around an
/// uncertain object that it crosses under the mean; bad inputs.
#include <pliant/ompl_bridge/learned_deformation_objective.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_bridge/planning_fixture.h"

#include "support/non_finite.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
namespace og = ompl::geometric;
using deform::DeformationVoxel;
using grid::GridIndex;

constexpr double kRes = 0.05;
using test::kInf;
constexpr std::uint32_t kA = 1, kB = 2, kWall = 3;

// Fills cells [lo, hi) of every z layer of `env` with `v`.
void Fill(grid::VoxelGrid<DeformationVoxel>* env, int x0, int x1, int y0, int y1, const DeformationVoxel& v) {
  for (int x = x0; x < x1; ++x)
    for (int y = y0; y < y1; ++y)
      for (int z = 0; z < env->geometry().dims().z(); ++z) env->mutable_at(GridIndex(x, y, z)) = v;
}

// A 40×40×3 grid of 5 cm (2 × 2 × 0.15 m) and a rigid 3×3 probe (points 5 cm apart, D 0 S 1).
test::TestScene EmptyScene() {
  test::TestScene scene;
  scene.environment = std::make_shared<grid::VoxelGrid<DeformationVoxel>>(
      grid::GridGeometry(Eigen::Isometry3d::Identity(), kRes, GridIndex(40, 40, 3)), DeformationVoxel::Empty());
  std::vector<Eigen::Vector3d> points;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) points.emplace_back(i * kRes, j * kRes, 0.0);
  scene.body = std::make_shared<deform::PointBody>(points, std::vector<DeformationVoxel>(9, DeformationVoxel::Rigid()));
  return scene;
}

// Soft object A (D 0.5, S 1; x cells 18–21, y 12–27), soft object B (D 0.3, S 2; x 6–11, y
// 30–37) and a rigid wall (x 30–31, y 0–14).
test::TestScene TwoObjectScene() {
  test::TestScene scene = EmptyScene();
  Fill(scene.environment.get(), 18, 22, 12, 28, {0.5f, 1.0f, kA});
  Fill(scene.environment.get(), 6, 12, 30, 38, {0.3f, 2.0f, kB});
  Fill(scene.environment.get(), 30, 32, 0, 15, {0.0f, 1.0f, kWall});
  scene.start = Eigen::Vector3d(0.3, 1.0, 0.075);
  scene.goal = Eigen::Vector3d(1.7, 1.0, 0.075);
  return scene;
}

SensitivityEnsemble Ensemble(std::vector<std::uint32_t> ids, const Eigen::MatrixXd& replicas) {
  return SensitivityEnsemble{std::move(ids), replicas};
}

LearnedDeformationObjectiveParams Params(double p, SensitivityRisk risk = SensitivityRisk::kMean, double alpha = 0.1) {
  LearnedDeformationObjectiveParams params;
  params.p = p;
  params.risk = risk;
  params.cvar_alpha = alpha;
  return params;
}

class LearnedObjectiveTest : public ::testing::Test {
 protected:
  LearnedObjectiveTest() : p_(testing::MakeProblem(TwoObjectScene(), RigidBodySpace::kTranslation3)) {
    ompl::RNG::setSeed(17);
    sampler_ = p_->si->allocStateSampler();
  }

  ob::ScopedState<> At(double x, double y) const {
    ob::ScopedState<> s(p_->si);
    testing::SetPosition(*p_, {x, y, 0.075}, s.get());
    return s;
  }

  std::unique_ptr<LearnedDeformationObjective> Make(SensitivityEnsemble e,
                                                    const LearnedDeformationObjectiveParams& params) {
    return std::make_unique<LearnedDeformationObjective>(p_->si, p_->model, *p_->map, std::move(e), params);
  }

  // Calls f(a, b) on `count` random motions from feasible states (half of them short, to reach
  // the objects' insides), and returns how many had a deformation part.
  void ForRandomMotions(int count, const std::function<void(const ob::State*, const ob::State*)>& f) {
    ob::ScopedState<> a(p_->si), b(p_->si);
    for (int i = 0; i < count;) {
      sampler_->sampleUniform(a.get());
      if (!p_->si->isValid(a.get())) continue;
      sampler_->sampleUniformNear(b.get(), a.get(), (i % 2 == 0 ? 0.3 : 0.08) * p_->si->getMaximumExtent());
      f(a.get(), b.get());
      ++i;
    }
  }

  std::unique_ptr<testing::Problem> p_;
  ob::StateSamplerPtr sampler_;
};

TEST_F(LearnedObjectiveTest, GridSensitivitiesGiveTheWeightedSweptOnceObjective) {
  const WeightedDeformationObjective weighted(p_->si, p_->model, *p_->map, 0.4, deform::PathCostVariant::kSweptOnce);
  const auto both = Make(Ensemble({kA, kB}, Eigen::RowVector2d(1.0, 2.0)), Params(0.4));
  // Only A in the ensemble: B's cost is the fixed part c_0, at the grid's S.
  const auto only_a =
      Make(Ensemble({kA}, Eigen::MatrixXd::Constant(1, 1, 1.0)), Params(0.4, SensitivityRisk::kWorstCase));
  int deforming = 0, infinite = 0;
  ForRandomMotions(300, [&](const ob::State* a, const ob::State* b) {
    const double expected = weighted.motionCost(a, b).value();
    for (const LearnedDeformationObjective* o : {both.get(), only_a.get()}) {
      const double c = o->motionCost(a, b).value();
      if (std::isinf(expected)) {
        EXPECT_TRUE(std::isinf(c));
      } else {
        EXPECT_NEAR(c, expected, 1e-9 * (1.0 + expected));
      }
    }
    EXPECT_EQ(both->stateCost(b).value(), weighted.stateCost(b).value());
    const LearnedMotionCharges charges = both->Charges(a, b);
    if (charges.feasible && charges.counts.sum() > 0.0) ++deforming;
    if (!charges.feasible) ++infinite;
    EXPECT_EQ(charges.fixed_cost, 0.0);  // every object is in the ensemble
  });
  EXPECT_GT(deforming, 20);
  EXPECT_GT(infinite, 0);
}

TEST_F(LearnedObjectiveTest, ScalingTheSensitivitiesScalesTheDeformationTerm) {
  const double p = 0.5, c = 3.7;
  const auto truth = Make(Ensemble({kA, kB}, Eigen::RowVector2d(1.0, 2.0)), Params(p));
  const auto scaled = Make(Ensemble({kA, kB}, Eigen::RowVector2d(c * 1.0, c * 2.0)), Params(p));
  int compared = 0;
  ForRandomMotions(200, [&](const ob::State* a, const ob::State* b) {
    const double length = (1.0 - p) * p_->si->distance(a, b);
    const double d1 = truth->motionCost(a, b).value() - length, dc = scaled->motionCost(a, b).value() - length;
    if (std::isinf(d1)) {
      EXPECT_TRUE(std::isinf(dc));
      return;
    }
    EXPECT_NEAR(dc, c * d1, 1e-9 * (1.0 + dc));
    compared += d1 > 0.0 ? 1 : 0;
  });
  EXPECT_GT(compared, 10);
}

TEST_F(LearnedObjectiveTest, MeanIsThePointEstimateAtTheMeanAndBelowTheWorstCase) {
  Eigen::MatrixXd replicas(5, 2);
  replicas << 0.2, 2.0, 1.5, 1.0, 0.7, 4.0, 3.0, 0.1, 0.9, 2.5;
  const Eigen::RowVectorXd mean = replicas.colwise().mean();
  const auto at_mean = Make(Ensemble({kA, kB}, mean), Params(0.5));
  const auto expected = Make(Ensemble({kA, kB}, replicas), Params(0.5, SensitivityRisk::kMean));
  const auto worst = Make(Ensemble({kA, kB}, replicas), Params(0.5, SensitivityRisk::kWorstCase));
  ForRandomMotions(150, [&](const ob::State* a, const ob::State* b) {
    const double m = expected->motionCost(a, b).value(), w = worst->motionCost(a, b).value();
    const Eigen::VectorXd per_replica = expected->ReplicaMotionCosts(a, b);
    if (std::isinf(m)) {
      EXPECT_TRUE(std::isinf(w));
      EXPECT_TRUE(std::isinf(per_replica.maxCoeff()));
      return;
    }
    EXPECT_NEAR(m, at_mean->motionCost(a, b).value(), 1e-9 * (1.0 + m));
    EXPECT_NEAR(m, per_replica.mean(), 1e-9 * (1.0 + m));  // exact expectation: C is linear in S
    EXPECT_GE(w, m - 1e-12);
    EXPECT_NEAR(w, per_replica.maxCoeff(), 1e-12 * (1.0 + w));
  });
}

TEST_F(LearnedObjectiveTest, WorstCaseAndCvarByHandThroughOneObject) {
  // Along y = 1.025 (cell row 20) from x = 0.725 to 1.325: the probe's three rows each sweep A's
  // four x cells (18–21) once: 12 charges in A, none in B; the start state is not charged.
  Eigen::MatrixXd replicas(4, 2);
  replicas << 0.5, 9.0, 2.0, 9.0, 1.0, 9.0, 4.0, 9.0;
  const double p = 0.3;
  const ob::ScopedState<> a = At(0.725, 1.025), b = At(1.325, 1.025);
  const double length = (1.0 - p) * p_->si->distance(a.get(), b.get());
  const auto worst = Make(Ensemble({kA, kB}, replicas), Params(p, SensitivityRisk::kWorstCase));
  const LearnedMotionCharges charges = worst->Charges(a.get(), b.get());
  ASSERT_TRUE(charges.feasible);
  EXPECT_EQ(charges.counts[0], 12.0);
  EXPECT_EQ(charges.counts[1], 0.0);
  EXPECT_DOUBLE_EQ(worst->motionCost(a.get(), b.get()).value(), length + p * 12.0 * 4.0);
  const auto mean = Make(Ensemble({kA, kB}, replicas), Params(p));
  EXPECT_DOUBLE_EQ(mean->motionCost(a.get(), b.get()).value(), length + p * 12.0 * 1.875);
  // CVaR 0.5 of 4 replicas: the mean of the two largest (4 and 2); α = 1 is the mean; α = 0.25 the max.
  const auto cvar = Make(Ensemble({kA, kB}, replicas), Params(p, SensitivityRisk::kCvar, 0.5));
  EXPECT_DOUBLE_EQ(cvar->motionCost(a.get(), b.get()).value(), length + p * 12.0 * 3.0);
  const auto cvar_all = Make(Ensemble({kA, kB}, replicas), Params(p, SensitivityRisk::kCvar, 1.0));
  EXPECT_DOUBLE_EQ(cvar_all->motionCost(a.get(), b.get()).value(), mean->motionCost(a.get(), b.get()).value());
  const auto cvar_max = Make(Ensemble({kA, kB}, replicas), Params(p, SensitivityRisk::kCvar, 0.25));
  EXPECT_DOUBLE_EQ(cvar_max->motionCost(a.get(), b.get()).value(), worst->motionCost(a.get(), b.get()).value());
  const Eigen::VectorXd per_replica = worst->ReplicaMotionCosts(a.get(), b.get());
  for (int r = 0; r < 4; ++r) EXPECT_DOUBLE_EQ(per_replica[r], length + p * 12.0 * replicas(r, 0));
  // The state inside A: its 9 points each pay S_A (worst 4).
  EXPECT_DOUBLE_EQ(worst->stateCost(At(1.025, 1.025).get()).value(), p * 9.0 * 4.0);
  EXPECT_LE(worst->motionCostHeuristic(a.get(), b.get()).value(), worst->motionCost(a.get(), b.get()).value());
  EXPECT_FALSE(worst->isSymmetric());
}

TEST_F(LearnedObjectiveTest, InfiniteExactlyWhenARigidVoxelIsHit) {
  // B's sensitivity unbounded in one replica: motions into B are infinite under the worst case
  // and finite (never NaN) elsewhere.
  Eigen::MatrixXd replicas(2, 2);
  replicas << 1.0, 2.0, 1.0, kInf;
  const auto worst = Make(Ensemble({kA, kB}, replicas), Params(0.5, SensitivityRisk::kWorstCase));
  const auto only_b = Make(Ensemble({kA, kB}, Eigen::RowVector2d(0.0, 1.0)), Params(0.5));
  const MotionSampler& sampler = worst->sampler();
  int rigid_hits = 0, b_hits = 0;
  ForRandomMotions(300, [&](const ob::State* a, const ob::State* b) {
    bool feasible = true;
    for (const Eigen::VectorXd& q : sampler.Configurations(a, b))
      feasible = feasible && std::isfinite(p_->cost().model().StateCostOrInfinity(q));
    const LearnedMotionCharges charges = worst->Charges(a, b);
    EXPECT_EQ(charges.feasible, feasible);
    const double c = worst->motionCost(a, b).value();
    EXPECT_FALSE(std::isnan(c));
    const bool through_b = charges.feasible && charges.counts[1] > 0.0;
    EXPECT_EQ(std::isinf(c), !feasible || through_b);
    rigid_hits += feasible ? 0 : 1;
    b_hits += through_b ? 1 : 0;
    EXPECT_EQ(std::isinf(worst->stateCost(b).value()), !p_->si->isValid(b) || only_b->stateCost(b).value() > 0.0);
  });
  EXPECT_GT(rigid_hits, 0);
  EXPECT_GT(b_hits, 0);
  // A state in the rigid wall: infinite for every mode.
  EXPECT_TRUE(std::isinf(worst->stateCost(At(1.525, 0.3).get()).value()));
  EXPECT_TRUE(std::isinf(worst->motionCost(At(1.3, 0.3).get(), At(1.7, 0.3).get()).value()));
}

// A wall of A across the middle (x cells 18–21, y 4–35, D 0.5), B in a corner; start and goal
// on either side. Through A: 12 charges; around A: about 0.75 m longer. Replicas: S_B = 1
// always, S_A = 0 in nine replicas and 0.2 in one. Mean through ≈ 0.5·12·0.02 = 0.12 < 0.37 for
// the detour; worst through ≈ 0.5·12·0.2 = 1.2 > 0.37.
TEST(LearnedObjectivePlanning, WorstCaseGoesAroundTheUncertainObjectThatTheMeanCrosses) {
#if defined(PLIANT_SANITIZE)
  // A planning-quality check: 800 RRT* iterations of swept-once motion costs take 1.6 s in
  // Release and 200 s under ASan (measured). The objective's memory safety is exercised by the
  // other tests of this file, which run there.
  GTEST_SKIP() << "RRT* path quality, checked in the Release build (200 s under ASan)";
#endif
  test::TestScene scene = EmptyScene();
  Fill(scene.environment.get(), 18, 22, 4, 36, {0.5f, 1.0f, kA});
  Fill(scene.environment.get(), 34, 38, 34, 38, {0.5f, 1.0f, kB});
  scene.start = Eigen::Vector3d(0.3, 1.0, 0.075);
  scene.goal = Eigen::Vector3d(1.7, 1.0, 0.075);
  const auto problem = testing::MakeProblem(scene, RigidBodySpace::kTranslation3);
  Eigen::MatrixXd replicas = Eigen::MatrixXd::Zero(10, 2);
  replicas.col(1).setOnes();
  replicas(3, 0) = 0.2;
  auto a_charges = [&](const LearnedDeformationObjective& o, const og::PathGeometric& path) {
    double n = 0.0;
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
      n += o.Charges(path.getState(i - 1), path.getState(i)).counts[0];
    return n;
  };
  double charges[2];
  for (const SensitivityRisk risk : {SensitivityRisk::kMean, SensitivityRisk::kWorstCase}) {
    ompl::RNG::setSeed(5);
    auto objective = std::make_shared<LearnedDeformationObjective>(
        problem->si, problem->model, *problem->map, SensitivityEnsemble{{kA, kB}, replicas}, Params(0.5, risk));
    auto planner = std::make_shared<og::RRTstar>(problem->si);
    planner->setRange(0.3);
    const testing::Outcome out =
        testing::Solve(*problem, planner, objective, testing::IterationsOrSeconds(400, 10.0), 0.02);
    ASSERT_TRUE(out.path) << "no solution";
    charges[risk == SensitivityRisk::kMean ? 0 : 1] = a_charges(*objective, *out.path);
    std::printf("[learned] %s: path length %.3f, %g charges in A, cost %.3f\n",
                risk == SensitivityRisk::kMean ? "mean" : "worst case", out.path->length(),
                a_charges(*objective, *out.path), out.path->cost(objective).value());
  }
  EXPECT_GT(charges[0], 0.0) << "under the mean the path should cross the uncertain object";
  EXPECT_EQ(charges[1], 0.0) << "under the worst case the path should go around it";
}

TEST_F(LearnedObjectiveTest, RejectsBadInputs) {
  const Eigen::RowVector2d good(1.0, 2.0);
  EXPECT_NO_THROW(Make(Ensemble({kA, kB}, good), Params(0.5)));
  EXPECT_THROW(Make(Ensemble({}, Eigen::MatrixXd(0, 0)), Params(0.5)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA, kB}, Eigen::MatrixXd(0, 2)), Params(0.5)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA}, good), Params(0.5)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA, kA}, good), Params(0.5)), std::invalid_argument);
  try {
    Make(Ensemble({kA, 42}, good), Params(0.5));
    ADD_FAILURE() << "an unknown object id was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("42"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Make(Ensemble({kA, kB}, Eigen::RowVector2d(-1.0, 2.0)), Params(0.5)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA, kB}, Eigen::RowVector2d(std::nan(""), 2.0)), Params(0.5)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA, kB}, good), Params(-0.1)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA, kB}, good), Params(1.1)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA, kB}, good), Params(0.5, SensitivityRisk::kCvar, 0.0)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA, kB}, good), Params(0.5, SensitivityRisk::kCvar, 1.5)), std::invalid_argument);
  EXPECT_THROW(Make(Ensemble({kA, kB}, good), Params(0.5, static_cast<SensitivityRisk>(7))), std::invalid_argument);
  EXPECT_THROW(LearnedDeformationObjective(nullptr, p_->model, *p_->map, Ensemble({kA}, Eigen::MatrixXd::Ones(1, 1))),
               std::invalid_argument);
  // A soft probe: Eq. 3.1 is then not S_e per charge.
  std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
  auto soft = std::make_shared<const deform::DeformationCostModel>(
      std::make_shared<grid::VoxelGrid<DeformationVoxel>>(p_->model->environment()),
      std::make_shared<deform::PointBody>(points, std::vector<DeformationVoxel>{{0.5f, 1.0f, 0u}}));
  EXPECT_THROW(LearnedDeformationObjective(p_->si, soft, *p_->map, Ensemble({kA}, Eigen::MatrixXd::Ones(1, 1))),
               std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
