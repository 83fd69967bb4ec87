// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The thesis' soft/rigid options change the route that stock planners find through our seams:
/// - cube wall: a rigid cube must take the big hole B (x 0.34); a soft cube may squeeze through
///   the small hole A (x 0.16) when only validity matters (RRTConnect), and a cost-aware
///   planner with the weighted objective at high p goes round through B instead;
/// - triple wall: with rigid walls (option 0) every path is a zero-cost detour through the big
///   holes; with soft walls (option 1) minimising length alone (p = 0) cuts through them, while
///   p = 0.9 avoids them.
/// Seeded once per process (each case runs in its own process under ctest). PRM* is not
/// bit-reproducible (second roadmap thread), so its assertions hold with margin.
#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_bridge/planning_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
namespace og = ompl::geometric;
using deform::PathCostVariant;
using testing::MakeProblem;

const bool kSeeded = [] {
  ompl::RNG::setSeed(1);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  return true;
}();

constexpr double kWallZ = 0.24;  // cube-wall: the wall's mid-plane
constexpr double kHoleA = 0.16, kHoleB = 0.34;

/// Deformation (swept once) of a solved path, after re-validating it.
double SolvedDeformation(const testing::Problem& p, const testing::Outcome& out, const std::string& what) {
  const double d = out.path ? testing::DensePathCost(p, *out.path, PathCostVariant::kSweptOnce).cost : -1.0;
  testing::Report(what, out, d, out.path ? out.path->length() : -1.0);
  EXPECT_EQ(out.status, ob::PlannerStatus::EXACT_SOLUTION) << what;
  if (out.path) {
    EXPECT_TRUE(testing::RevalidatePath(p, *out.path, 1e-6)) << what;
  }
  return d;
}

/// Cost of the straight start → goal motion through hole A.
double StraightDeformation(const testing::Problem& p) {
  og::PathGeometric straight(p.si, p.start, p.goal);
  return testing::DensePathCost(p, straight, PathCostVariant::kSweptOnce).cost;
}

TEST(CubeWallRoute, StraightMotionThroughHoleAIsValidOnlyForTheSoftCube) {
  const auto soft = MakeProblem(test::CubeWall(false), RigidBodySpace::kSE3);
  const auto rigid = MakeProblem(test::CubeWall(true), RigidBodySpace::kSE3);
  EXPECT_TRUE(soft->si->checkMotion(soft->start, soft->goal));
  EXPECT_FALSE(rigid->si->checkMotion(rigid->start, rigid->goal));
  // 16 ring points per layer, 2 layers in the 4 cm wall at a time, 1 per point: well above 0.
  EXPECT_GT(StraightDeformation(*soft), 30.0);
}

TEST(CubeWallRoute, RigidCubeTakesHoleB) {
  ASSERT_TRUE(kSeeded);
  const auto p = MakeProblem(test::CubeWall(true), RigidBodySpace::kSE3);
  const testing::Outcome out = Solve(*p, PlannerRegistry::Default().Allocate("rrtconnect", p->si), nullptr,
                                     testing::TimeCap(8.0));
  const double d = SolvedDeformation(*p, out, "cube_wall(rigid) rrtconnect");
  ASSERT_NE(out.path, nullptr);
  const Eigen::Vector2d xy = testing::CrossingXY(*p, *out.path, kWallZ);
  EXPECT_NEAR(xy.x(), kHoleB, 0.03);
  EXPECT_NEAR(xy.y(), 0.24, 0.03);
  EXPECT_EQ(d, 0.0);  // a rigid cube can only touch empty space
}

TEST(CubeWallRoute, SoftCubeWithValidityOnlyPassesHoleA) {
  ASSERT_TRUE(kSeeded);
  const auto p = MakeProblem(test::CubeWall(false), RigidBodySpace::kSE3);
  const testing::Outcome out = Solve(*p, PlannerRegistry::Default().Allocate("rrtconnect", p->si), nullptr,
                                     testing::TimeCap(8.0));
  const double d = SolvedDeformation(*p, out, "cube_wall(soft) rrtconnect validity-only");
  ASSERT_NE(out.path, nullptr);
  EXPECT_NEAR(testing::CrossingXY(*p, *out.path, kWallZ).x(), kHoleA, 0.04);
  EXPECT_GT(d, 0.0);
}

TEST(CubeWallRoute, SoftCubeWithWeightedHighPAvoidsDeformation) {
  ASSERT_TRUE(kSeeded);
  const auto p = MakeProblem(test::CubeWall(false), RigidBodySpace::kSE3);
  const auto objective =
      std::make_shared<WeightedDeformationObjective>(p->si, p->model, *p->map, 0.99, PathCostVariant::kSweptOnce);
  const testing::Outcome out = Solve(*p, PlannerRegistry::Default().Allocate("prmstar", p->si), objective,
                                     testing::IterationsOrSeconds(1000, 8.0));
  const double d = SolvedDeformation(*p, out, "cube_wall(soft) prmstar weighted p=0.99");
  ASSERT_NE(out.path, nullptr);
  EXPECT_NEAR(testing::CrossingXY(*p, *out.path, kWallZ).x(), kHoleB, 0.04);
  EXPECT_LT(d, StraightDeformation(*p));  // only grazes B's rim, never squeezes through A
}

TEST(CubeWallRoute, SoftCubeWithColdTrrtAvoidsDeformation) {
  ASSERT_TRUE(kSeeded);
  const auto p = MakeProblem(test::CubeWall(false), RigidBodySpace::kSE3);
  const auto objective = std::make_shared<DeformationWorkObjective>(p->si, p->model, *p->map);
  // A low initial temperature makes T-RRT reject uphill work (its default, 100, accepts a
  // cost-32 step into the wall on the first try: exp(−32/100) > 0.5).
  const testing::Outcome out =
      Solve(*p, PlannerRegistry::Default().Allocate("trrt", p->si, {{"range", "0.2"}, {"init_temperature", "1e-3"}}),
            objective, testing::TimeCap(8.0));
  const double d = SolvedDeformation(*p, out, "cube_wall(soft) trrt work T0=1e-3");
  ASSERT_NE(out.path, nullptr);
  EXPECT_NEAR(testing::CrossingXY(*p, *out.path, kWallZ).x(), kHoleB, 0.04);
  EXPECT_LT(d, 0.25 * StraightDeformation(*p));
}

/// Lower bound of the length of any path that stays out of the triple wall's walls: the puck
/// must drop below z 11 cells for walls 0 and 2 and rise above 19 for wall 1 while travelling
/// 54 cells in y: sqrt(54² + (13.5 + 8 + 8 + 13.5)²) ≈ 68.7 cells of 8 mm.
const double kZeroCostLengthBound = std::hypot(54.0, 43.0) * 0.008;

double PlanTripleWall(int option, double p_weight, double* length) {
  const auto p = MakeProblem(test::TripleWall(option), RigidBodySpace::kTranslation3);
  const auto objective = std::make_shared<WeightedDeformationObjective>(p->si, p->model, *p->map, p_weight);
  const testing::Outcome out = Solve(*p, PlannerRegistry::Default().Allocate("prmstar", p->si), objective,
                                     testing::IterationsOrSeconds(1000, 8.0));
  std::ostringstream what;
  what << "triple_wall(" << option << ") prmstar weighted p=" << p_weight;
  const double d = SolvedDeformation(*p, out, what.str());
  *length = out.path ? out.path->length() : -1.0;
  return d;
}

TEST(TripleWallRoute, RigidWallsForceAZeroCostDetour) {
  ASSERT_TRUE(kSeeded);
  double length = 0.0;
  EXPECT_EQ(PlanTripleWall(0, 0.0, &length), 0.0);
  EXPECT_GE(length, kZeroCostLengthBound);
}

TEST(TripleWallRoute, SoftWallsLengthOnlyCutsThroughAndHighPGoesAround) {
  ASSERT_TRUE(kSeeded);
  double short_length = 0.0, around_length = 0.0;
  const double cut = PlanTripleWall(1, 0.0, &short_length);
  EXPECT_GT(cut, 0.0);
  EXPECT_LT(short_length, kZeroCostLengthBound);  // shorter than any wall-avoiding path
  const double around = PlanTripleWall(1, 0.9, &around_length);
  EXPECT_LT(around, 0.1 * cut);
  EXPECT_GT(around_length, short_length);
}

}  // namespace
}  // namespace pliant::ompl_bridge
