// SPDX-License-Identifier: BSD-3-Clause
// internal::MotionCostCache: a repeated motion is computed once, the key is the two states'
// values (direction included; a state freed and reallocated at the same address with other
// values is a miss), and concurrent callers get the computed values.
#include <pliant/ompl_bridge/internal/motion_cost_cache.h>

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace pliant::ompl_bridge::internal {
namespace {

namespace ob = ompl::base;

ob::StateSpacePtr Box3() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  space->setBounds(-1.0, 1.0);
  return space;
}

TEST(MotionCostCache, ARepeatedMotionIsComputedOnceAndTheDirectionCounts) {
  const ob::StateSpacePtr space = Box3();
  MotionCostCache cache(space);
  ASSERT_TRUE(cache.enabled());
  ob::ScopedState<> a(space), b(space);
  a = std::vector<double>{0.1, 0.2, 0.3};
  b = std::vector<double>{0.4, 0.5, 0.6};
  int calls = 0;
  const auto cost = [&](double v) {
    return [&calls, v] {
      ++calls;
      return v;
    };
  };
  EXPECT_EQ(cache.Get(a.get(), b.get(), cost(7.0)), 7.0);
  EXPECT_EQ(cache.Get(a.get(), b.get(), cost(99.0)), 7.0);  // stored
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(cache.Get(b.get(), a.get(), cost(3.0)), 3.0);  // b → a is another motion
  EXPECT_EQ(calls, 2);
  // The same memory with other values is another motion.
  a[0] = 0.11;
  EXPECT_EQ(cache.Get(a.get(), b.get(), cost(5.0)), 5.0);
  EXPECT_EQ(calls, 3);
}

TEST(MotionCostCache, ManyDistinctMotionsNeverReturnAnotherMotionsCost) {
  const ob::StateSpacePtr space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  bounds.setLow(-1.0);
  bounds.setHigh(1.0);
  space->as<ob::SE3StateSpace>()->setBounds(bounds);
  MotionCostCache cache(space);
  ob::ScopedState<> a(space), b(space);
  // More motions than slots: evictions, but every answer is the motion's own.
  for (int i = 0; i < 3 * static_cast<int>(MotionCostCache::kSlots / 16); ++i) {
    a.random();
    b.random();
    const double expected = static_cast<double>(i);
    ASSERT_EQ(cache.Get(a.get(), b.get(), [&] { return expected; }), expected);
    ASSERT_EQ(cache.Get(a.get(), b.get(), [] { return -1.0; }), expected);  // just stored
  }
}

TEST(MotionCostCache, ConcurrentCallersGetTheComputedValues) {
  const ob::StateSpacePtr space = Box3();
  MotionCostCache cache(space);
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      ob::ScopedState<> a(space), b(space);
      for (int i = 0; i < 20000; ++i) {
        const int k = (i * 7 + t) % 500;  // shared motions across threads
        a = std::vector<double>{k * 1e-3, 0.0, 0.0};
        b = std::vector<double>{0.0, k * 1e-3, 0.0};
        if (cache.Get(a.get(), b.get(), [k] { return static_cast<double>(k); }) != static_cast<double>(k)) ++wrong;
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(wrong.load(), 0);
}

}  // namespace
}  // namespace pliant::ompl_bridge::internal
