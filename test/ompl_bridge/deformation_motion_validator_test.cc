// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of deformation_motion_validator.h: a thin rigid wall between two valid states, the
/// valid/invalid counters (also under concurrent calls) and the lastValid overload.
#include <pliant/ompl_bridge/deformation_motion_validator.h>

#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>

#include "ompl_bridge/planning_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using testing::MakeProblem;
using testing::SetPosition;

TEST(DeformationMotionValidator, ThinRigidWallBetweenValidStatesIsRejected) {
  const test::TestScene scene = testing::ThinWallScene();
  const auto p = MakeProblem(scene, RigidBodySpace::kTranslation3);
  ASSERT_TRUE(p->si->isValid(p->start));
  ASSERT_TRUE(p->si->isValid(p->goal));
  EXPECT_FALSE(p->si->checkMotion(p->start, p->goal));

  // OMPL's default validator at a coarse resolution (half the extent) steps over the wall.
  auto coarse = std::make_shared<ob::SpaceInformation>(
      MakeRigidBodyStateSpace(RigidBodySpace::kTranslation3, testing::BodyInsideGridBox(scene)));
  coarse->setStateValidityChecker(std::make_shared<DeformationValidityChecker>(coarse, p->model, *p->map));
  coarse->setStateValidityCheckingResolution(0.5);
  coarse->setup();
  ASSERT_NE(dynamic_cast<ob::DiscreteMotionValidator*>(coarse->getMotionValidator().get()), nullptr);
  EXPECT_TRUE(coarse->checkMotion(p->start, p->goal));
  // Ours on the same coarse space information still checks at the grid resolution.
  const DeformationMotionValidator ours(coarse, p->model, *p->map);
  EXPECT_FALSE(ours.checkMotion(p->start, p->goal));
}

TEST(DeformationMotionValidator, CountsValidAndInvalidMotions) {
  const auto p = MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  const DeformationMotionValidator validator(p->si, p->model, *p->map);
  ob::ScopedState<> mid(p->si);
  SetPosition(*p, {0.105, 0.07, 0.105}, mid.get());  // through the soft slab, before the wall
  EXPECT_TRUE(validator.checkMotion(p->start, mid.get()));
  EXPECT_TRUE(validator.checkMotion(mid.get(), p->start));
  EXPECT_FALSE(validator.checkMotion(mid.get(), p->goal));
  EXPECT_EQ(validator.getValidMotionCount(), 2u);
  EXPECT_EQ(validator.getInvalidMotionCount(), 1u);
  EXPECT_DOUBLE_EQ(validator.getValidMotionFraction(), 2.0 / 3.0);
}

TEST(DeformationMotionValidator, LastValidStopsJustBeforeTheWall) {
  const auto p = MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  const DeformationMotionValidator validator(p->si, p->model, *p->map);
  ob::ScopedState<> last(p->si);
  std::pair<ob::State*, double> last_valid{last.get(), -1.0};
  EXPECT_FALSE(validator.checkMotion(p->start, p->goal, last_valid));
  const unsigned n = validator.sampler().SegmentCount(p->start, p->goal);
  EXPECT_GE(n, 17u);
  const double y = last[1];
  EXPECT_TRUE(p->si->isValid(last.get()));
  EXPECT_LT(y, 0.10);          // before the wall cell [0.10, 0.11)
  EXPECT_GE(y, 0.10 - 0.01);  // within one step of it
  EXPECT_NEAR(y, 0.015 + last_valid.second * 0.17, 1e-12);
  // The next sub-state is in the wall.
  ob::ScopedState<> next(p->si);
  p->si->getStateSpace()->interpolate(p->start, p->goal, last_valid.second + 1.0 / n, next.get());
  EXPECT_FALSE(p->si->isValid(next.get()));
  // A null lastValid.first only reports the fraction; a valid motion leaves lastValid alone.
  std::pair<ob::State*, double> fraction_only{nullptr, -1.0};
  EXPECT_FALSE(validator.checkMotion(p->start, p->goal, fraction_only));
  EXPECT_DOUBLE_EQ(fraction_only.second, last_valid.second);
  std::pair<ob::State*, double> untouched{nullptr, -1.0};
  EXPECT_TRUE(validator.checkMotion(p->start, p->start, untouched));
  EXPECT_DOUBLE_EQ(untouched.second, -1.0);
  EXPECT_EQ(validator.getValidMotionCount(), 1u);
  EXPECT_EQ(validator.getInvalidMotionCount(), 2u);
}

TEST(DeformationMotionValidator, CountersAreExactUnderConcurrentCalls) {
  const auto p = MakeProblem(testing::ThinWallScene(), RigidBodySpace::kTranslation3);
  const DeformationMotionValidator validator(p->si, p->model, *p->map);
  ob::ScopedState<> mid(p->si);
  SetPosition(*p, {0.105, 0.07, 0.105}, mid.get());
  constexpr int kThreads = 4, kCalls = 2000;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < kCalls; ++i) {
        EXPECT_TRUE(validator.checkMotion(p->start, mid.get()));
        EXPECT_FALSE(validator.checkMotion(mid.get(), p->goal));
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(validator.getValidMotionCount(), unsigned{kThreads * kCalls});
  EXPECT_EQ(validator.getInvalidMotionCount(), unsigned{kThreads * kCalls});
}

}  // namespace
}  // namespace pliant::ompl_bridge
