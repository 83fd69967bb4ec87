// SPDX-License-Identifier: BSD-3-Clause
// Tests of learning/insertion_demonstrator.h on the three-box scene (three_boxes_fixture.h) with
// a probe wider than the gaps: candidates are straight insertions ending in the goal region,
// sorted by their true cost; the expert leans into the softer neighbour; the predicate decides;
// bad input is rejected.
#include <pliant/learning/insertion_demonstrator.h>

#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "learning/three_boxes_fixture.h"
#include "support/expect_throws_message.h"

namespace pliant::learning {
namespace {

using namespace three_boxes;  // NOLINT: the fixture's scene and helpers

// A 5 cm probe: wider than the 4 cm gaps, so every insertion between two boxes pushes into one
// or both of them.
constexpr double kWide = 0.025;
const Eigen::Vector3d kTarget(0.12, 0.08, 0.08);  // mid-gap between objects 1 (S 1) and 2 (S 3)

Eigen::Isometry3d Start() { return TipDown(Eigen::Vector3d(0.12, 0.08, 0.15)); }

ProbeTaskParams Task() {
  ProbeTaskParams t = Probe(kWide);
  t.target = kTarget;
  t.target_tolerance = 0.01;
  return t;
}

GTEST_TEST(InsertionDemonstrator, CandidatesAreStraightInsertionsSortedByTrueCost) {
  const auto model = Model(ThreeBoxes(), kWide);
  InsertionDemonstratorParams params;
  params.num_directions = 8;
  params.num_offsets = 5;
  const InsertionDemonstrator expert(model, Task(), Start(), params, AcceptAll);
  const std::vector<InsertionCandidate> all = expert.Candidates(kTarget);
  ASSERT_EQ(all.size(), 40u);
  const ProbeTask task(Task());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const InsertionCandidate& c = all[i];
    if (i > 0) {
      EXPECT_LE(all[i - 1].cost, c.cost);
    }
    EXPECT_TRUE(c.poses.front().isApprox(Start()));
    EXPECT_TRUE(task.InGoal(c.poses.back())) << i;
    EXPECT_LE(std::acos(std::min(1.0, c.axis.dot(-Eigen::Vector3d::UnitZ()))), params.max_tilt + 1e-9);
    // After the move to the entry pose the probe only slides along its own axis.
    for (std::size_t k = 2; k < c.poses.size(); ++k) {
      EXPECT_TRUE(c.poses[k].linear().isApprox(c.poses[1].linear()));
      const Eigen::Vector3d d = c.poses[k].translation() - c.poses[k - 1].translation();
      EXPECT_NEAR(d.normalized().dot(c.axis), 1.0, 1e-9);
    }
    // The cost is the truth's: (1 - p) length + p sum S_k n_k.
    const TrajectoryFeatures f = ComputeTrajectoryFeatures(*model, c.poses, params.features);
    EXPECT_NEAR(c.cost, 0.5 * f.totals(0) + 0.5 * (1.0 * f.totals(1) + 3.0 * f.totals(2) + 9.0 * f.totals(3)), 1e-9);
  }
}

GTEST_TEST(InsertionDemonstrator, TheExpertLeansIntoTheSofterNeighbour) {
  const auto model = Model(ThreeBoxes(), kWide);
  const InsertionDemonstrator expert(model, Task(), Start(), InsertionDemonstratorParams{}, AcceptAll);
  const std::optional<InsertionCandidate> best = expert.Best(kTarget);
  ASSERT_TRUE(best.has_value());
  const TrajectoryFeatures f = ComputeTrajectoryFeatures(*model, best->poses, InsertionDemonstratorParams{}.features);
  EXPECT_GT(f.totals(1), f.totals(2)) << "object 1 (S 1) should give way more than object 2 (S 3)";
  EXPECT_EQ(f.totals(3), 0.0);
  EXPECT_EQ(expert.true_sensitivities(), (std::map<std::uint32_t, double>{{1, 1.0}, {2, 3.0}, {3, 9.0}}));
}

GTEST_TEST(InsertionDemonstrator, ThePredicateDecides) {
  const auto model = Model(ThreeBoxes(), kWide);
  InsertionDemonstratorParams params;
  params.num_directions = 4;
  params.num_offsets = 1;
  const InsertionDemonstrator all(model, Task(), Start(), params, AcceptAll);
  const std::vector<InsertionCandidate> sorted = all.Candidates(kTarget);
  // Refuse the cheapest: the next one is chosen.
  const double cheapest = sorted.front().cost;
  const InsertionDemonstrator picky(model, Task(), Start(), params, [&](const std::vector<Eigen::Isometry3d>& poses) {
    return !poses.back().isApprox(sorted.front().poses.back());
  });
  const std::optional<InsertionCandidate> second = picky.Best(kTarget);
  ASSERT_TRUE(second.has_value());
  EXPECT_GE(second->cost, cheapest);
  EXPECT_FALSE(second->poses.back().isApprox(sorted.front().poses.back()));
  // Refuse everything: no demonstration.
  const InsertionDemonstrator none(model, Task(), Start(), params,
                                   [](const std::vector<Eigen::Isometry3d>&) { return false; });
  const DemonstrationRequest request{0, "task-01", {ObjectPair(1, 2), kTarget, kTarget}};
  EXPECT_FALSE(none(request).has_value());
  const std::optional<Demonstration> d = all(request);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->task_id, "task-01");
  EXPECT_EQ(d->planner, "insertion");
  EXPECT_EQ(d->source, DemonstrationSource::kPlanner);
  EXPECT_NO_THROW(Validate(*d));
}

GTEST_TEST(InsertionDemonstrator, RejectsBadInput) {
  const auto model = Model(ThreeBoxes(), kWide);
  PLIANT_EXPECT_INVALID_ARGUMENT(InsertionDemonstrator(nullptr, Task(), Start(), {}, AcceptAll),
                                 "model must not be null");
  PLIANT_EXPECT_INVALID_ARGUMENT(InsertionDemonstrator(model, Task(), Start(), {}, SampleAcceptance()),
                                 "predicate is empty");
  PLIANT_EXPECT_INVALID_ARGUMENT(InsertionDemonstrator(Model(ThreeBoxes(0), kWide), Task(), Start(), {}, AcceptAll),
                                 "no material");
  InsertionDemonstratorParams p;
  p.max_tilt = 2.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(InsertionDemonstrator(model, Task(), Start(), p, AcceptAll), "max_tilt");
  p = {};
  p.approach.setZero();
  PLIANT_EXPECT_INVALID_ARGUMENT(InsertionDemonstrator(model, Task(), Start(), p, AcceptAll), "approach");
  p = {};
  p.num_directions = 0;
  PLIANT_EXPECT_INVALID_ARGUMENT(InsertionDemonstrator(model, Task(), Start(), p, AcceptAll), "num_directions");
  p = {};
  p.step = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(InsertionDemonstrator(model, Task(), Start(), p, AcceptAll), "step");
  p = {};
  p.p = 1.5;
  PLIANT_EXPECT_INVALID_ARGUMENT(InsertionDemonstrator(model, Task(), Start(), p, AcceptAll), "p must be in [0, 1]");
  const InsertionDemonstrator expert(model, Task(), Start(), {}, AcceptAll);
  PLIANT_EXPECT_INVALID_ARGUMENT(expert.Candidates(Eigen::Vector3d(NAN, 0, 0)), "target must be finite");
}

}  // namespace
}  // namespace pliant::learning
