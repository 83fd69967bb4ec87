// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of TransitionTest and MinExpansionControl against OMPL 1.5.2 og::TRRT's rules, value
/// for value.
#include <pliant/planning/transition_test.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <support/expect_throws_message.h>

#include "support/non_finite.h"

namespace pliant::planning {
namespace {

using test::kInf;

TEST(TransitionTestTest, DefaultsAreOmplTrrts) {
  const TransitionTestParams p;
  EXPECT_EQ(p.init_temperature, 100.0);
  EXPECT_EQ(p.temp_change_factor, 0.1);
  EXPECT_EQ(p.cost_threshold, kInf);
  const TransitionTest test;
  EXPECT_EQ(test.temperature(), 100.0);
}

TEST(TransitionTestTest, AcceptsTinyCostsWithoutCooling) {
  TransitionTest test;
  EXPECT_TRUE(test.Accept(0.0, 0.0, 50.0));
  EXPECT_TRUE(test.Accept(0.99e-4, 0.0, 50.0));
  EXPECT_TRUE(test.Accept(-3.0, 0.0, 50.0));
  EXPECT_EQ(test.temperature(), 100.0);
}

TEST(TransitionTestTest, CoolsOnSuccessRelativeToTheCostRange) {
  TransitionTest test;
  // exp(−10/100) > 0.5: accepted; T /= exp(10 / (0.1·(25 − 5))) = exp(5).
  EXPECT_TRUE(test.Accept(10.0, 5.0, 25.0));
  EXPECT_DOUBLE_EQ(test.temperature(), 100.0 / std::exp(5.0));
  // A cost range of at most 1e-4 leaves T as it is.
  TransitionTest flat;
  EXPECT_TRUE(flat.Accept(10.0, 3.0, 3.0 + 0.5e-4));
  EXPECT_EQ(flat.temperature(), 100.0);
}

TEST(TransitionTestTest, HeatsOnFailureByExpOfTheFactor) {
  TransitionTestParams p;
  p.init_temperature = 1.0;
  p.temp_change_factor = 0.25;
  TransitionTest test(p);
  // exp(−1/1) = 0.37 < 0.5: rejected; T *= exp(0.25).
  EXPECT_FALSE(test.Accept(1.0, 0.0, 10.0));
  EXPECT_DOUBLE_EQ(test.temperature(), std::exp(0.25));
  EXPECT_FALSE(test.Accept(1.0, 0.0, 10.0));
  EXPECT_DOUBLE_EQ(test.temperature(), std::exp(0.25) * std::exp(0.25));
  // The boundary: accepted iff c < T·ln 2.
  TransitionTest edge(p);
  EXPECT_TRUE(edge.Accept(0.69, 0.0, 0.0));
  EXPECT_FALSE(edge.Accept(0.70, 0.0, 0.0));
  edge.Reset();
  EXPECT_EQ(edge.temperature(), 1.0);
}

// nFail_max (the thesis' Table 3.1 setting): heat only after that many consecutive failures; a
// success resets the count.
TEST(TransitionTestTest, MaxFailuresHeatsOnlyAfterThatManyConsecutiveFailures) {
  TransitionTestParams p;
  p.init_temperature = 1.0;
  p.temp_change_factor = 0.25;
  p.max_failures = 3;
  TransitionTest test(p);
  EXPECT_FALSE(test.Accept(1.0, 0.0, 10.0));
  EXPECT_FALSE(test.Accept(1.0, 0.0, 10.0));
  EXPECT_EQ(test.temperature(), 1.0);
  EXPECT_FALSE(test.Accept(1.0, 0.0, 10.0));  // the third: heated once
  EXPECT_DOUBLE_EQ(test.temperature(), std::exp(0.25));
  EXPECT_FALSE(test.Accept(10.0, 0.0, 10.0));
  EXPECT_TRUE(test.Accept(1e-5, 0.0, 10.0));   // a success resets the count
  EXPECT_FALSE(test.Accept(10.0, 0.0, 10.0));
  EXPECT_FALSE(test.Accept(10.0, 0.0, 10.0));
  EXPECT_DOUBLE_EQ(test.temperature(), std::exp(0.25));
  EXPECT_FALSE(test.Accept(10.0, 0.0, 10.0));
  EXPECT_DOUBLE_EQ(test.temperature(), std::exp(0.5));
  p.max_failures = -1;
  PLIANT_EXPECT_INVALID_ARGUMENT(TransitionTest{p}, "max_failures must be >= 0, got -1");
}

TEST(TransitionTestTest, CostThresholdRejectsWithoutChangingTheTemperature) {
  TransitionTestParams p;
  p.cost_threshold = 2.0;
  TransitionTest test(p);
  EXPECT_FALSE(test.Accept(2.0, 0.0, 10.0));
  EXPECT_FALSE(test.Accept(kInf, 0.0, 10.0));
  EXPECT_EQ(test.temperature(), 100.0);
  EXPECT_TRUE(test.Accept(1.5, 0.0, 0.0));
  TransitionTest unlimited;
  EXPECT_FALSE(unlimited.Accept(kInf, 0.0, 10.0));
  EXPECT_FALSE(unlimited.Accept(std::nan(""), 0.0, 10.0));
  EXPECT_EQ(unlimited.temperature(), 100.0);
}

TEST(TransitionTestTest, RejectsBadParametersNamingTheValue) {
  TransitionTestParams p;
  p.init_temperature = 0.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(TransitionTest{p}, "init_temperature must be finite and > 0, got 0");
  p = {};
  p.temp_change_factor = -0.5;
  PLIANT_EXPECT_INVALID_ARGUMENT(TransitionTest{p}, "temp_change_factor must be finite and >= 0, got -0.5");
  p = {};
  p.cost_threshold = std::nan("");
  PLIANT_EXPECT_INVALID_ARGUMENT(TransitionTest{p}, "cost_threshold must not be NaN");
}

TEST(MinExpansionControlTest, CountsLikeOmplTrrt) {
  MinExpansionControlParams p;
  p.frontier_threshold = 0.1;
  p.frontier_node_ratio = 0.5;
  MinExpansionControl control(p);
  EXPECT_EQ(control.frontier_count(), 1);
  EXPECT_EQ(control.non_frontier_count(), 1);
  // 1/1 > 0.5: a refinement motion is refused and not counted.
  EXPECT_FALSE(control.Accept(0.05));
  EXPECT_EQ(control.non_frontier_count(), 1);
  // Frontier motions always pass and are counted.
  EXPECT_TRUE(control.Accept(0.2));
  EXPECT_TRUE(control.Accept(0.2));
  EXPECT_EQ(control.frontier_count(), 3);
  // 1/3 <= 0.5: passes; then 2/3 > 0.5: refused. A motion equal to the threshold refines.
  EXPECT_TRUE(control.Accept(0.1));
  EXPECT_EQ(control.non_frontier_count(), 2);
  EXPECT_FALSE(control.Accept(0.0));
  control.Reset();
  EXPECT_EQ(control.frontier_count(), 1);
  EXPECT_EQ(control.non_frontier_count(), 1);
}

TEST(MinExpansionControlTest, RejectsBadParametersNamingTheValue) {
  MinExpansionControlParams p;
  p.frontier_threshold = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(MinExpansionControl{p}, "frontier_threshold must be finite and >= 0, got -1");
  p = {};
  p.frontier_node_ratio = kInf;
  PLIANT_EXPECT_INVALID_ARGUMENT(MinExpansionControl{p}, "frontier_node_ratio must be finite and >= 0, got inf");
}

}  // namespace
}  // namespace pliant::planning
