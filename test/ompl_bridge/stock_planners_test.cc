// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Stock OMPL planners (T-RRT, BiTRRT, RRT*, PRM*, RRTConnect) solve the triple-wall scene
/// (R^3, soft walls, rigid puck) and the cube-wall scene (SE(3), soft cube) through our checker,
/// motion validator and objectives; every solution is re-validated at a quarter cell.
///
/// Reproducibility: ompl::RNG::setSeed runs once at start-up (before any OMPL RNG exists) and
/// gtest_discover_tests runs each case in its own process, so every case sees the same seed.
/// T-RRT, BiTRRT and RRTConnect stop at their first solution (a time cap only guards against a
/// hang), RRT* stops after a fixed iteration count: these are bit-reproducible. PRM* grows its
/// roadmap in a second thread, so its result is not. Planning times are printed as "[plan]" lines.
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_bridge/planning_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using testing::MakeProblem;

constexpr unsigned kSeed = 1;
const bool kStockPlannersSeedSet = [] {
  ompl::RNG::setSeed(kSeed);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  return true;
}();

enum class Scene { kTripleWall, kCubeWall };
enum class Objective { kNone, kIntegral, kWork };

struct Case {
  std::string planner;
  Objective objective;
  std::map<std::string, std::string> params;
  unsigned iterations;  // 0: stop at the first solution (time cap only)
};

void SolveScene(Scene scene_kind, const Case& c) {
  ASSERT_TRUE(kStockPlannersSeedSet);
  const bool triple = scene_kind == Scene::kTripleWall;
  const auto p = triple ? MakeProblem(test::TripleWall(1), RigidBodySpace::kTranslation3)
                        : MakeProblem(test::CubeWall(false), RigidBodySpace::kSE3);
  ob::OptimizationObjectivePtr objective;
  if (c.objective == Objective::kIntegral)
    objective = std::make_shared<DeformationIntegralObjective>(p->si, p->model, *p->map);
  if (c.objective == Objective::kWork)
    objective = std::make_shared<DeformationWorkObjective>(p->si, p->model, *p->map);
  const ob::PlannerPtr planner = PlannerRegistry::Default().Allocate(c.planner, p->si, c.params);
  const double cap = 8.0;
  const testing::Outcome out =
      Solve(*p, planner, objective,
            c.iterations > 0 ? testing::IterationsOrSeconds(c.iterations, cap) : testing::TimeCap(cap));
  const double deformation =
      out.path ? testing::DensePathCost(*p, *out.path, deform::PathCostVariant::kSweptOnce).cost : -1.0;
  testing::Report((triple ? "triple_wall(1) r3 " : "cube_wall(soft) se3 ") + c.planner, out, deformation,
                  out.path ? out.path->length() : -1.0);
  ASSERT_EQ(out.status, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_NE(out.path, nullptr);
  EXPECT_TRUE(testing::RevalidatePath(*p, *out.path, 1e-6));
  EXPECT_TRUE(std::isfinite(deformation));
  EXPECT_GE(deformation, 0.0);
  if (objective) {
    const ob::Cost cost = out.path->cost(objective);
    EXPECT_TRUE(objective->isFinite(cost)) << cost.value();
  }
}

const Case kTrrt{"trrt", Objective::kWork, {}, 0};
// Default T-RRT range (0.035 · max extent) does not reach the SE(3) goal in the time cap; 0.2 does.
const Case kTrrtSE3{"trrt", Objective::kWork, {{"range", "0.2"}}, 0};
const Case kBiTrrt{"bitrrt", Objective::kWork, {}, 0};
const Case kRrtStar{"rrtstar", Objective::kIntegral, {}, 300};
const Case kPrmStar{"prmstar", Objective::kIntegral, {}, 1000};
const Case kRrtConnect{"rrtconnect", Objective::kNone, {}, 0};

TEST(StockPlanners, TrrtTripleWall) { SolveScene(Scene::kTripleWall, kTrrt); }
TEST(StockPlanners, TrrtCubeWall) { SolveScene(Scene::kCubeWall, kTrrtSE3); }
TEST(StockPlanners, BiTrrtTripleWall) { SolveScene(Scene::kTripleWall, kBiTrrt); }
TEST(StockPlanners, BiTrrtCubeWall) { SolveScene(Scene::kCubeWall, kBiTrrt); }
TEST(StockPlanners, RrtStarTripleWall) { SolveScene(Scene::kTripleWall, kRrtStar); }
TEST(StockPlanners, RrtStarCubeWall) { SolveScene(Scene::kCubeWall, kRrtStar); }
TEST(StockPlanners, PrmStarTripleWall) { SolveScene(Scene::kTripleWall, kPrmStar); }
TEST(StockPlanners, PrmStarCubeWall) { SolveScene(Scene::kCubeWall, kPrmStar); }
TEST(StockPlanners, RrtConnectTripleWall) { SolveScene(Scene::kTripleWall, kRrtConnect); }
TEST(StockPlanners, RrtConnectCubeWall) { SolveScene(Scene::kCubeWall, kRrtConnect); }

}  // namespace
}  // namespace pliant::ompl_bridge
