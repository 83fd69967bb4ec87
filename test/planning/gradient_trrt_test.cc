// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of the GradienT-RRT core on an analytic 2-D cost field: the descent lowers the cost and
/// leaves invalid regions, the planner solves, is deterministic for a seed, continues a tree,
/// and rejects bad parameters naming the value.
#include <pliant/planning/gradient_trrt.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <support/expect_throws_message.h>

#include "support/non_finite.h"

namespace pliant::planning {
namespace {

using test::kInf;

/// The unit square with a cost bump c(x) = 10·max(0, 1 − |x − m|²/r²), m = (0.5, 0.5),
/// r = 0.25, whose centre disc of radius 0.05 is invalid. Motion cost: mechanical work (the
/// positive cost increments every 5 mm) plus 1e-5 · length.
struct BumpSpace {
  using State = Eigen::Vector2d;
  using Tangent = Eigen::Vector2d;

  State goal{0.9, 0.5};
  double goal_tolerance = 0.05;
  int cost_evaluations = 0;

  static constexpr double kRadius = 0.25;
  static State Centre() { return State(0.5, 0.5); }

  State SampleUniform(core::Rng& rng) { return State(rng.Uniform(0.0, 1.0), rng.Uniform(0.0, 1.0)); }
  std::optional<State> SampleGoal(core::Rng&) { return goal; }
  double Distance(const State& a, const State& b) const { return (a - b).norm(); }
  State Interpolate(const State& a, const State& b, double t) const { return a + (b - a) * t; }
  double StateCost(const State& s) {
    ++cost_evaluations;
    if ((s.array() < 0.0).any() || (s.array() > 1.0).any() || (s - Centre()).norm() < 0.05) return kInf;
    return 10.0 * std::max(0.0, 1.0 - (s - Centre()).squaredNorm() / (kRadius * kRadius));
  }
  Tangent CostGradient(const State& s) const {
    if ((s - Centre()).norm() >= kRadius) return Tangent::Zero();
    return -20.0 / (kRadius * kRadius) * (s - Centre());
  }
  State Retract(const State& s, const Tangent& step) const { return s + step; }
  bool CheckMotion(const State& a, const State& b) {
    const int n = static_cast<int>(std::ceil(Distance(a, b) / 0.005)) + 1;
    for (int k = 0; k <= n; ++k)
      if (std::isinf(StateCost(Interpolate(a, b, static_cast<double>(k) / n)))) return false;
    return true;
  }
  double MotionCost(const State& a, const State& b) {
    const int n = static_cast<int>(std::ceil(Distance(a, b) / 0.005)) + 1;
    double work = 0.0, previous = StateCost(a);
    for (int k = 1; k <= n; ++k) {
      const double c = StateCost(Interpolate(a, b, static_cast<double>(k) / n));
      if (std::isinf(c)) return kInf;
      work += std::max(c - previous, 0.0);
      previous = c;
    }
    return work + 1e-5 * Distance(a, b);
  }
  bool IsGoal(const State& s, double* distance) const {
    *distance = Distance(s, goal);
    return *distance <= goal_tolerance;
  }
};

// The push-every variant: the tests below exercise its descent machinery; the thesis' variant
// (the default) has its own test.
GradientTrrtParams TestParams() {
  GradientTrrtParams p;
  p.push = GradientPush::kEvery;
  p.range = 0.05;
  p.expansion.frontier_threshold = 0.01;
  p.gradient_steps = 10;
  p.gradient_step = 0.01;
  return p;
}

/// Stops after `n` polls.
std::function<bool()> After(int n) {
  return [n, count = 0]() mutable { return ++count > n; };
}

TEST(GradientTrrtTest, DescentLowersTheCostAndStopsAtZero) {
  GradientTrrt<BumpSpace> planner(BumpSpace{}, TestParams());
  BumpSpace& space = planner.space();
  const Eigen::Vector2d start(0.62, 0.55);
  const double c0 = space.StateCost(start);
  ASSERT_GT(c0, 0.0);
  // One step of 0.01 straight away from the centre.
  GradientTrrtParams one = TestParams();
  one.gradient_steps = 1;
  GradientTrrt<BumpSpace> single(BumpSpace{}, one);
  const GradientDescent<Eigen::Vector2d> step = single.Descend(start, c0);
  EXPECT_EQ(step.evaluations, 1);
  EXPECT_EQ(step.steps_kept, 1);
  EXPECT_LT(step.cost, c0);
  EXPECT_NEAR((step.state - start).norm(), 0.01, 1e-12);
  EXPECT_NEAR((step.state - BumpSpace::Centre()).norm(), (start - BumpSpace::Centre()).norm() + 0.01, 1e-12);
  // Enough steps reach zero cost and stop there.
  GradientTrrtParams many = TestParams();
  many.gradient_steps = 40;
  GradientTrrt<BumpSpace> long_push(BumpSpace{}, many);
  const GradientDescent<Eigen::Vector2d> out = long_push.Descend(start, c0);
  EXPECT_EQ(out.cost, 0.0);
  EXPECT_LT(out.evaluations, 40);
  EXPECT_GE((out.state - BumpSpace::Centre()).norm(), BumpSpace::kRadius);
  // Zero cost: nothing to do.
  const GradientDescent<Eigen::Vector2d> none = long_push.Descend(Eigen::Vector2d(0.1, 0.1), 0.0);
  EXPECT_EQ(none.evaluations, 0);
  EXPECT_EQ(none.state, Eigen::Vector2d(0.1, 0.1));
}

TEST(GradientTrrtTest, DescentLeavesAnInvalidRegion) {
  GradientTrrt<BumpSpace> planner(BumpSpace{}, TestParams());
  const Eigen::Vector2d inside(0.52, 0.5);
  ASSERT_TRUE(std::isinf(planner.space().StateCost(inside)));
  const GradientDescent<Eigen::Vector2d> out = planner.Descend(inside, kInf);
  EXPECT_TRUE(std::isfinite(out.cost));
  EXPECT_LT(out.cost, 10.0);
  EXPECT_GT(out.state.x(), 0.55);
}

/// Every motion of the returned path is valid, the path is the tree's, each iteration ended in
/// one counted outcome (a node or one rejection counter), and every node's payload is its cost.
void ExpectValidPathAndTree(GradientTrrt<BumpSpace>& planner, const GradientTrrtResult<Eigen::Vector2d>& result) {
  for (std::size_t i = 0; i + 1 < result.path.size(); ++i)
    EXPECT_TRUE(planner.space().CheckMotion(result.path[i], result.path[i + 1])) << i;
  EXPECT_EQ(result.nodes, planner.tree().size());
  EXPECT_EQ(result.path, planner.tree().StatesFromRoot(result.last_node));
  const GradientTrrtStats& s = result.stats;
  EXPECT_EQ(static_cast<long long>(result.nodes) - 1 + s.rejected_by_motion_check + s.rejected_by_expansion_control +
                s.rejected_by_transition_test + s.rejected_invalid_after_push,
            s.iterations);
  for (const auto& node : planner.tree().nodes()) EXPECT_EQ(node.payload, planner.space().StateCost(node.state));
}

TEST(GradientTrrtTest, SolvesAroundTheBumpAndCountsPushes) {
  GradientTrrt<BumpSpace> planner(BumpSpace{}, TestParams());
  const Eigen::Vector2d start(0.1, 0.5);
  ASSERT_TRUE(planner.AddStart(start));
  EXPECT_FALSE(planner.AddStart(BumpSpace::Centre()));  // invalid: not added
  core::Rng rng(7);
  const GradientTrrtResult<Eigen::Vector2d> result = planner.Grow(After(50000), rng);
  ASSERT_TRUE(result.solved);
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.front(), start);
  EXPECT_LE((result.path.back() - planner.space().goal).norm(), 0.05);
  EXPECT_LE(result.goal_distance, 0.05);
  ExpectValidPathAndTree(planner, result);
  const GradientTrrtStats& s = result.stats;
  EXPECT_GT(s.iterations, 0);
  EXPECT_GT(s.gradient_pushes, 0);
  EXPECT_GT(s.pushes_to_zero_cost, 0);
  EXPECT_LE(s.pushes_to_zero_cost, s.gradient_pushes);
}

// The thesis' GradienT-RRT (the default): only extensions the transition test refuses are
// pushed, and they enter the tree once cheaper; every iteration ends in one counted outcome.
TEST(GradientTrrtTest, ThesisVariantPushesRefusedExtensionsAndAddsThemWhenCheaper) {
  GradientTrrtParams p = TestParams();
  p.push = GradientPush::kRejected;
  EXPECT_EQ(GradientTrrtParams{}.push, GradientPush::kRejected);
  GradientTrrt<BumpSpace> planner(BumpSpace{}, p);
  ASSERT_TRUE(planner.AddStart(Eigen::Vector2d(0.1, 0.5)));
  core::Rng rng(7);
  const GradientTrrtResult<Eigen::Vector2d> result = planner.Grow(After(50000), rng);
  ASSERT_TRUE(result.solved);
  ExpectValidPathAndTree(planner, result);
  const GradientTrrtStats& s = result.stats;
  EXPECT_GT(s.gradient_pushes, 0);
  EXPECT_GT(s.added_after_push, 0);
  EXPECT_LE(s.added_after_push, s.gradient_pushes);
}

TEST(GradientTrrtTest, IsDeterministicForASeed) {
  const auto run = [](std::uint64_t seed) {
    GradientTrrt<BumpSpace> planner(BumpSpace{}, TestParams());
    planner.AddStart(Eigen::Vector2d(0.1, 0.5));
    core::Rng rng(seed);
    return planner.Grow(After(50000), rng);
  };
  const GradientTrrtResult<Eigen::Vector2d> a = run(3), b = run(3), c = run(4);
  ASSERT_TRUE(a.solved);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_EQ(a.stats.gradient_pushes, b.stats.gradient_pushes);
  EXPECT_EQ(a.temperature, b.temperature);
  EXPECT_NE(a.stats.iterations, c.stats.iterations);
}

TEST(GradientTrrtTest, WithoutDescentStepsItIsPlainTrrt) {
  GradientTrrtParams p = TestParams();
  p.gradient_steps = 0;
  GradientTrrt<BumpSpace> planner(BumpSpace{}, p);
  planner.AddStart(Eigen::Vector2d(0.1, 0.5));
  core::Rng rng(5);
  const GradientTrrtResult<Eigen::Vector2d> result = planner.Grow(After(50000), rng);
  EXPECT_TRUE(result.solved);
  EXPECT_EQ(result.stats.gradient_pushes, 0);
  EXPECT_EQ(result.stats.descent_steps, 0);
}

TEST(GradientTrrtTest, GoalExtensionsArePushedOnlyWhenAsked) {
  // Only goal samples: the straight line from (0.1, 0.62) to the goal crosses the bump (and
  // passes 0.06 from its centre, outside the invalid disc).
  for (const bool push_goal : {false, true}) {
    SCOPED_TRACE(push_goal);
    GradientTrrtParams p = TestParams();
    p.goal_bias = 1.0;
    p.push_goal_extensions = push_goal;
    GradientTrrt<BumpSpace> planner(BumpSpace{}, p);
    planner.AddStart(Eigen::Vector2d(0.1, 0.62));
    core::Rng rng(2);
    const GradientTrrtResult<Eigen::Vector2d> result = planner.Grow(After(5000), rng);
    if (push_goal) {
      EXPECT_GT(result.stats.gradient_pushes, 0);
    } else {
      EXPECT_EQ(result.stats.gradient_pushes, 0);
      EXPECT_TRUE(result.solved);  // the transition test lets T-RRT's goal steps climb the bump
    }
  }
}

TEST(GradientTrrtTest, StopsWhenToldAndContinuesTheSameTree) {
  GradientTrrt<BumpSpace> planner(BumpSpace{}, TestParams());
  core::Rng rng(11);
  PLIANT_EXPECT_INVALID_ARGUMENT(planner.Grow(After(10), rng), "no start state");
  planner.AddStart(Eigen::Vector2d(0.1, 0.5));
  const GradientTrrtResult<Eigen::Vector2d> none = planner.Grow([] { return true; }, rng);
  EXPECT_FALSE(none.solved);
  EXPECT_EQ(none.stats.iterations, 0);
  EXPECT_EQ(none.path.size(), 1u);  // the start is the node closest to the goal
  const GradientTrrtResult<Eigen::Vector2d> some = planner.Grow(After(5), rng);
  EXPECT_EQ(some.stats.iterations, 5);
  const GradientTrrtResult<Eigen::Vector2d> more = planner.Grow(After(5), rng);
  EXPECT_EQ(more.stats.iterations, 10);
  EXPECT_GE(more.nodes, some.nodes);
  planner.Clear();
  EXPECT_TRUE(planner.tree().empty());
  EXPECT_EQ(planner.stats().iterations, 0);
  EXPECT_EQ(planner.temperature(), 100.0);
}

TEST(GradientTrrtTest, RejectsBadParametersNamingTheValue) {
  const auto make = [](const GradientTrrtParams& p) { GradientTrrt<BumpSpace> planner(BumpSpace{}, p); };
  GradientTrrtParams p = TestParams();
  p.range = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(make(p), "range must be finite and > 0, got -1");
  p = TestParams();
  p.goal_bias = 1.5;
  PLIANT_EXPECT_INVALID_ARGUMENT(make(p), "goal_bias must be in [0, 1], got 1.5");
  p = TestParams();
  p.gradient_steps = -2;
  PLIANT_EXPECT_INVALID_ARGUMENT(make(p), "gradient_steps must be >= 0, got -2");
  p = TestParams();
  p.gradient_step = 0.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(make(p), "gradient_step must be finite and > 0, got 0");
  p = TestParams();
  p.transition.init_temperature = -3.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(make(p), "init_temperature must be finite and > 0, got -3");
  p = TestParams();
  p.expansion.frontier_node_ratio = -0.25;
  PLIANT_EXPECT_INVALID_ARGUMENT(make(p), "frontier_node_ratio must be finite and >= 0, got -0.25");
}

}  // namespace
}  // namespace pliant::planning
