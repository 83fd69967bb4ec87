// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of probe_goal_region.h: the goal is "tip within tolerance of the target", distanceGoal
/// is the tip distance minus the tolerance, samples lie in the region and respect the planes,
/// also when drawn from several threads.
#include <pliant/ompl_bridge/probe_goal_region.h>

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_bridge/probe_fixture.h"

namespace pliant::ompl_bridge {
namespace {
namespace ob = ompl::base;
using testing::ProbeScene;
using V3 = Eigen::Vector3d;

TEST(ProbeGoalRegion, SatisfiedIffTheTipIsWithinTolerance) {
  ompl::RNG::setSeed(3);
  const ProbeScene scene;
  const ProbeGoalRegion goal(scene.si, scene.task, scene.map);
  // Identity orientation: tip = centre + 1.5 cm in z; target (0.10, 0.10, 0.10), tolerance 1 cm.
  const auto on = scene.At(V3(0.10, 0.10, 0.085));
  double d = -1.0;
  EXPECT_TRUE(goal.isSatisfied(on.get(), &d));
  EXPECT_EQ(d, 0.0);
  const auto edge = scene.At(V3(0.10, 0.10 + 0.0099, 0.085));
  EXPECT_TRUE(goal.isSatisfied(edge.get()));
  const auto off = scene.At(V3(0.10, 0.13, 0.085));  // tip 3 cm from the target
  EXPECT_FALSE(goal.isSatisfied(off.get(), &d));
  EXPECT_NEAR(d, 0.02, 1e-12);
  EXPECT_NEAR(goal.distanceGoal(off.get()), 0.02, 1e-12);
  // Turned over, the tip is 1.5 cm below the centre.
  const auto over = scene.At(V3(0.10, 0.10, 0.115), Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, V3::UnitX())));
  EXPECT_TRUE(goal.isSatisfied(over.get()));
  EXPECT_TRUE(goal.canSample());
}

TEST(ProbeGoalRegion, SamplesLieInTheRegionAndRespectThePlanes) {
  ompl::RNG::setSeed(4);
  ProbeScene scene;
  learning::ProbeTaskParams params = scene.task->params();
  params.collision_planes.push_back({params.target, V3::UnitX()});  // tip and tail at x >= 0.10
  scene.task = std::make_shared<const learning::ProbeTask>(params);
  const ProbeGoalRegion goal(scene.si, scene.task, scene.map);
  ob::ScopedState<> s(scene.si);
  for (int i = 0; i < 200; ++i) {
    goal.sampleGoal(s.get());
    const Eigen::Isometry3d X = scene.map.ToPose(s.get());
    EXPECT_TRUE(goal.isSatisfied(s.get()));
    EXPECT_GE(scene.task->Tip(X).x(), 0.10 - 1e-12);
    EXPECT_GE(scene.task->Tail(X).x(), 0.10 - 1e-12);
  }
}

TEST(ProbeGoalRegion, SamplingFromSeveralThreadsStaysInTheRegion) {
  ompl::RNG::setSeed(5);
  const ProbeScene scene;
  const ProbeGoalRegion goal(scene.si, scene.task, scene.map);
  std::atomic<int> outside{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      ob::ScopedState<> s(scene.si);
      for (int i = 0; i < 100; ++i) {
        goal.sampleGoal(s.get());
        if (!goal.isSatisfied(s.get())) ++outside;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(outside.load(), 0);
}

TEST(ProbeGoalRegion, RejectsBadInputs) {
  const ProbeScene scene;
  EXPECT_THROW(ProbeGoalRegion(nullptr, scene.task, scene.map), std::invalid_argument);
  EXPECT_THROW(ProbeGoalRegion(scene.si, nullptr, scene.map), std::invalid_argument);
  EXPECT_THROW(ProbeGoalRegion(scene.si, scene.task, RigidBodyStateMap(RigidBodySpace::kTranslation3)),
               std::invalid_argument);
  // Planes that leave no room for the tip ball: the target is behind a plane by more than the tolerance.
  learning::ProbeTaskParams params = scene.task->params();
  params.max_goal_attempts = 50;
  params.collision_planes.push_back({params.target + V3(0.05, 0.0, 0.0), V3::UnitX()});
  EXPECT_THROW(ProbeGoalRegion(scene.si, std::make_shared<const learning::ProbeTask>(params), scene.map),
               std::invalid_argument);
}

}  // namespace
}  // namespace pliant::ompl_bridge
