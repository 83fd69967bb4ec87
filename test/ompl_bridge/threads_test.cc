// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Thread safety of the seams: concurrent isValid / clearance / stateCost / motionCost calls
/// give exactly the single-threaded answers, and multi-threaded OMPL planners (pRRT, CForest)
/// return valid paths through our checker, validator and objectives.
#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_bridge/planning_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using deform::PathCostVariant;
using testing::MakeProblem;

const bool kThreadsSeedSet = [] {
  ompl::RNG::setSeed(3);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  return true;
}();

/// Every query answer for one state and one motion starting there.
struct Answers {
  bool valid = false;
  double clearance = 0.0;
  std::vector<double> state_costs, motion_costs;
  bool operator==(const Answers& o) const {  // exact, bit for bit (no NaN is ever produced)
    return valid == o.valid && clearance == o.clearance && state_costs == o.state_costs &&
           motion_costs == o.motion_costs;
  }
};

TEST(Threads, ConcurrentQueriesMatchSingleThreadedAnswers) {
  ASSERT_TRUE(kThreadsSeedSet);
  const auto p = MakeProblem(test::CubeWall(false), RigidBodySpace::kSE3);
  const std::vector<ob::OptimizationObjectivePtr> objectives = {
      std::make_shared<DeformationIntegralObjective>(p->si, p->model, *p->map),
      std::make_shared<DeformationWorkObjective>(p->si, p->model, *p->map),
      std::make_shared<WeightedDeformationObjective>(p->si, p->model, *p->map, 0.7, PathCostVariant::kPerState),
      std::make_shared<WeightedDeformationObjective>(p->si, p->model, *p->map, 0.7, PathCostVariant::kSweptOnce)};
  // States near the wall (so costs are non-trivial) and short motions from them.
  constexpr int kStates = 300;
  std::vector<ob::ScopedState<>> from, to;
  ob::ScopedState<> far(p->si);
  for (int i = 0; i < kStates; ++i) {
    from.emplace_back(p->si);
    to.emplace_back(p->si);
    from.back().random();
    from.back()[2] = 0.16 + 0.16 * i / kStates;  // z through the wall
    far.random();
    p->si->getStateSpace()->interpolate(from.back().get(), far.get(), 0.05, to.back().get());
  }
  const auto answer = [&](int i) {
    Answers a;
    a.valid = p->si->isValid(from[i].get());
    a.clearance = p->si->getStateValidityChecker()->clearance(from[i].get());
    for (const auto& o : objectives) {
      a.state_costs.push_back(o->stateCost(from[i].get()).value());
      a.motion_costs.push_back(o->motionCost(from[i].get(), to[i].get()).value());
    }
    return a;
  };
  std::vector<Answers> expected;
  int invalid = 0, costly = 0;
  for (int i = 0; i < kStates; ++i) {
    expected.push_back(answer(i));
    invalid += expected.back().valid ? 0 : 1;
    costly += expected.back().valid && expected.back().state_costs[0] > 0.0 ? 1 : 0;
  }
  ASSERT_GT(invalid, 10);  // the sample hits the wall ...
  ASSERT_GT(costly, 10);   // ... and pays to deform in it
  constexpr int kThreads = 4, kRounds = 10;
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int r = 0; r < kRounds; ++r) {
        for (int k = 0; k < kStates; ++k) {
          const int i = (k * 7 + t * 31 + r * 101) % kStates;  // different orders per thread
          if (!(answer(i) == expected[i])) ++mismatches;
        }
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(mismatches.load(), 0);
}

void ExpectMultiThreadedSolve(test::TestScene scene, RigidBodySpace kind, const std::string& planner_name,
                              const std::map<std::string, std::string>& params, bool with_objective,
                              const ob::PlannerTerminationCondition& ptc, const std::string& what) {
  ASSERT_TRUE(kThreadsSeedSet);
  const auto p = MakeProblem(scene, kind);
  ob::OptimizationObjectivePtr objective;
  if (with_objective) objective = std::make_shared<DeformationIntegralObjective>(p->si, p->model, *p->map);
  const testing::Outcome out =
      Solve(*p, PlannerRegistry::Default().Allocate(planner_name, p->si, params), objective, ptc);
  const double d = out.path ? testing::DensePathCost(*p, *out.path, PathCostVariant::kSweptOnce).cost : -1.0;
  testing::Report(what, out, d, out.path ? out.path->length() : -1.0);
  ASSERT_EQ(out.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(testing::RevalidatePath(*p, *out.path, 1e-6));
  const auto& mv = *p->si->getMotionValidator();
  EXPECT_GT(mv.getValidMotionCount(), 0u);
}

TEST(Threads, ParallelRrtPathsAreValid) {
  ExpectMultiThreadedSolve(test::TripleWall(0), RigidBodySpace::kTranslation3, "prrt", {{"thread_count", "2"}}, false,
                           testing::TimeCap(8.0), "triple_wall(0) prrt 2 threads");
  // pRRT stops at its first solution (~1.5 s here); the generous limit keeps the test stable
  // under sanitizers (3–5× slower) and on a loaded machine.
  ExpectMultiThreadedSolve(test::CubeWall(true), RigidBodySpace::kSE3, "prrt", {{"thread_count", "2"}}, false,
                           testing::TimeCap(30.0), "cube_wall(rigid) prrt 2 threads");
}

TEST(Threads, CForestWithTheIntegralObjectiveFindsAValidPath) {
  ExpectMultiThreadedSolve(test::TripleWall(1), RigidBodySpace::kTranslation3, "cforest", {{"num_threads", "2"}}, true,
                           ob::timedPlannerTerminationCondition(3.0), "triple_wall(1) cforest 2 threads integral");
}

}  // namespace
}  // namespace pliant::ompl_bridge
