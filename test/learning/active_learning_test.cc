// SPDX-License-Identifier: BSD-3-Clause
// Tests of learning/sensitivity_learner.h and learning/active_learning.h on a synthetic row of
// three soft boxes (S 1, 3, 9) with 4 cm gaps (three_boxes_fixture.h): demonstrations are featurised and sampled, the
// estimate has one sensitivity per object, the loop asks for tasks between facing objects, stops
// for the reasons it names, is deterministic per seed, and rejects bad input.
#include <pliant/learning/active_learning.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "learning/three_boxes_fixture.h"
#include "support/expect_throws_message.h"

namespace pliant::learning {
namespace {

using namespace three_boxes;  // NOLINT: the fixture's scene and helpers

GTEST_TEST(SensitivityLearner, FeaturisesSamplesAndEstimatesOneSensitivityPerObject) {
  SensitivityLearner learner(Model(ThreeBoxes()), Learner());
  EXPECT_EQ(learner.object_ids(), (std::vector<std::uint32_t>{1, 2, 3}));
  EXPECT_THROW(learner.Estimate(), std::invalid_argument);  // nothing to learn from yet
  const DemonstrationRequest request{0, "task-01", {ObjectPair(1, 2), {0.12, 0.08, 0.08}, {0.12, 0.08, 0.08}}};
  const LearnedDemonstration& d = learner.AddDemonstration(Descend(request), AcceptAll);
  EXPECT_EQ(d.resampled.size(), 7u);  // 6 cm at 1 cm steps
  EXPECT_EQ(d.piirl.demo.rows(), 7);
  EXPECT_EQ(d.piirl.demo.cols(), 4);  // length and three objects
  ASSERT_EQ(d.piirl.samples.size(), 6u);
  for (const Eigen::MatrixXd& s : d.piirl.samples) EXPECT_EQ(s.rows(), 7);
  EXPECT_EQ(d.sampling, SamplingStatus::kComplete);
  const SensitivityEstimate e = learner.Estimate();
  EXPECT_EQ(e.object_ids, learner.object_ids());
  EXPECT_EQ(e.sensitivities.size(), 3);
  EXPECT_EQ(e.replicas.rows(), 4);
  EXPECT_EQ(e.replicas.cols(), 3);
  EXPECT_EQ(e.num_demonstrations, 1);
}

GTEST_TEST(SensitivityLearner, KeepsADemonstrationWithoutSamplesButDoesNotLearnFromIt) {
  SensitivityLearner learner(Model(ThreeBoxes()), Learner());
  const DemonstrationRequest request{0, "task-01", {ObjectPair(1, 2), {0.12, 0.08, 0.08}, {0.12, 0.08, 0.08}}};
  const LearnedDemonstration& d =
      learner.AddDemonstration(Descend(request), [](const std::vector<Eigen::Isometry3d>&) { return false; });
  EXPECT_TRUE(d.piirl.samples.empty());
  EXPECT_EQ(d.sampling, SamplingStatus::kIncomplete);
  EXPECT_EQ(d.sample_rejections, d.sample_attempts);
  EXPECT_EQ(learner.demonstrations().size(), 1u);
  PLIANT_EXPECT_INVALID_ARGUMENT(learner.Estimate(), "no demonstration with accepted samples");
}

GTEST_TEST(SensitivityLearner, RejectsBadInput) {
  PLIANT_EXPECT_INVALID_ARGUMENT(SensitivityLearner(nullptr, Learner()), "model must not be null");
  SensitivityLearnerParams p = Learner();
  p.time_step = 0.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(SensitivityLearner(Model(ThreeBoxes()), p), "time_step");
  p = Learner();
  p.bootstrap_replicas = 1;
  PLIANT_EXPECT_INVALID_ARGUMENT(SensitivityLearner(Model(ThreeBoxes()), p), "bootstrap_replicas");
  PLIANT_EXPECT_INVALID_ARGUMENT(SensitivityLearner(Model(ThreeBoxes(0)), Learner()), "no material objects");
  SensitivityLearner learner(Model(ThreeBoxes()), Learner());
  const DemonstrationRequest request{0, "task-01", {ObjectPair(1, 2), {0.12, 0.08, 0.08}, {0.12, 0.08, 0.08}}};
  PLIANT_EXPECT_INVALID_ARGUMENT(learner.AddDemonstration(Descend(request), SampleAcceptance()), "predicate is empty");
  Demonstration short_one = Descend(request);
  short_one.poses.resize(2);
  short_one.poses[1] = short_one.poses[0];
  short_one.poses[1].translation().z() -= 0.005;
  PLIANT_EXPECT_INVALID_ARGUMENT(learner.AddDemonstration(short_one, AcceptAll), "needs >= 3");
  Demonstration broken = Descend(request);
  broken.task_id.clear();
  PLIANT_EXPECT_INVALID_ARGUMENT(learner.AddDemonstration(broken, AcceptAll), "task_id");
}

GTEST_TEST(MaxRatioError, IsTheWorstRelativeErrorOfAnyRatio) {
  SensitivityEstimate e;
  e.object_ids = {1, 2, 3};
  e.sensitivities = Eigen::Vector3d(2.0, 6.0, 18.0);  // the truth up to scale
  const std::map<std::uint32_t, double> truth{{1, 1.0}, {2, 3.0}, {3, 9.0}};
  EXPECT_NEAR(MaxRatioError(e, truth), 0.0, 1e-12);
  e.sensitivities = Eigen::Vector3d(1.0, 3.3, 9.0);  // S2/S1 10 % high, S1/S2 9.1 % low
  EXPECT_NEAR(MaxRatioError(e, truth), 0.1, 1e-12);
  e.sensitivities = Eigen::Vector3d(1.0, 0.0, 9.0);
  EXPECT_EQ(MaxRatioError(e, truth), std::numeric_limits<double>::infinity());
  PLIANT_EXPECT_INVALID_ARGUMENT(MaxRatioError(e, {{1, 1.0}, {2, 3.0}}), "no true sensitivity for object 3");
  EXPECT_EQ(MaxRatioError(SensitivityEstimate{}, truth), std::numeric_limits<double>::infinity());
  PLIANT_EXPECT_INVALID_ARGUMENT(MaxRatioError(e, {{1, 1.0}, {2, 0.0}, {3, 9.0}}), "must be finite and > 0");
}

GTEST_TEST(RunActiveLearning, AsksForTasksBetweenFacingObjectsUntilTheLimit) {
  SensitivityLearner learner(Model(ThreeBoxes()), Learner());
  const TaskGenerator generator(ThreeBoxes(), Tasks());
  ActiveLearningParams params;
  params.max_demonstrations = 4;
  params.min_demonstrations = 4;
  int progress_calls = 0;
  const LearningResult r = RunActiveLearning(
      learner, generator, [](const DemonstrationRequest& q) { return std::optional<Demonstration>(Descend(q)); },
      AcceptAll, params, [&](const LearningStep&) { ++progress_calls; });
  EXPECT_EQ(r.stop, LearningStop::kMaxDemonstrations);
  ASSERT_EQ(r.steps.size(), 4u);
  EXPECT_EQ(progress_calls, 4);
  const char* ids[] = {"task-01", "task-02", "task-03", "task-04"};
  for (int i = 0; i < 4; ++i) {
    const LearningStep& step = r.steps[static_cast<std::size_t>(i)];
    EXPECT_EQ(step.request.task_id, ids[i]);
    EXPECT_EQ(step.request.index, i);
    EXPECT_TRUE(step.request.task.pair == ObjectPair(1, 2) || step.request.task.pair == ObjectPair(2, 3))
        << step.request.task.pair;
    EXPECT_TRUE(generator.IsTargetCandidate(step.request.task.pair, step.request.task.target));
    EXPECT_EQ(step.estimate.num_demonstrations, i + 1);
    EXPECT_EQ(step.estimate.sensitivities.size(), 3);
    EXPECT_GE(step.update_seconds, 0.0);
    // The active rule had an estimate to consult from the second step on.
    EXPECT_EQ(step.selected.has_value(), i > 0);
  }
  EXPECT_EQ(learner.demonstrations().size(), 4u);
}

GTEST_TEST(RunActiveLearning, IsDeterministicPerSeedAndTheRandomRuleDrawsPairs) {
  const auto run = [](TaskRule rule, std::uint64_t seed) {
    SensitivityLearner learner(Model(ThreeBoxes()), Learner());
    ActiveLearningParams params;
    params.rule = rule;
    params.seed = seed;
    params.max_demonstrations = 3;
    return RunActiveLearning(
        learner, TaskGenerator(ThreeBoxes(), Tasks()),
        [](const DemonstrationRequest& q) { return std::optional<Demonstration>(Descend(q)); }, AcceptAll, params);
  };
  const LearningResult a = run(TaskRule::kActive, 4), b = run(TaskRule::kActive, 4);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].request.task.target, b.steps[i].request.task.target);
    EXPECT_EQ(a.steps[i].estimate.sensitivities, b.steps[i].estimate.sensitivities);
  }
  // Random draws over seeds reach both facing pairs, never the pair without a gap.
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    for (const LearningStep& s : run(TaskRule::kRandom, seed).steps) {
      seen.insert({s.request.task.pair.first(), s.request.task.pair.second()});
      EXPECT_FALSE(s.selected.has_value());
    }
  EXPECT_EQ(seen, (std::set<std::pair<std::uint32_t, std::uint32_t>>{{1, 2}, {2, 3}}));
}

GTEST_TEST(RunActiveLearning, StopsAfterConsecutiveFailuresAndWithoutPairs) {
  SensitivityLearner learner(Model(ThreeBoxes()), Learner());
  ActiveLearningParams params;
  params.max_consecutive_failures = 3;
  const LearningResult failed = RunActiveLearning(
      learner, TaskGenerator(ThreeBoxes(), Tasks()),
      [](const DemonstrationRequest&) { return std::optional<Demonstration>(); }, AcceptAll, params);
  EXPECT_EQ(failed.stop, LearningStop::kFailures);
  EXPECT_TRUE(failed.steps.empty());
  ASSERT_EQ(failed.failures.size(), 3u);
  EXPECT_NE(failed.failures[0].find("task-01"), std::string::npos) << failed.failures[0];
  EXPECT_NE(failed.failures[0].find("no demonstration"), std::string::npos) << failed.failures[0];

  // One object: no pair to ask about.
  SensitivityLearner lone(Model(ThreeBoxes(1)), Learner());
  const LearningResult none = RunActiveLearning(
      lone, TaskGenerator(ThreeBoxes(1), Tasks()),
      [](const DemonstrationRequest& q) { return std::optional<Demonstration>(Descend(q)); }, AcceptAll, params);
  EXPECT_EQ(none.stop, LearningStop::kNoPairs);
  EXPECT_STREQ(ToString(none.stop), "no-pairs");
}

GTEST_TEST(RunActiveLearning, DropsAPairItsGeneratorCannotServe) {
  // A clearance wider than half the gap: every target is refused, each pair is dropped once.
  TaskGeneratorParams tight = Tasks();
  tight.min_clearance = 0.03;
  SensitivityLearner learner(Model(ThreeBoxes()), Learner());
  const LearningResult r = RunActiveLearning(
      learner, TaskGenerator(ThreeBoxes(), tight),
      [](const DemonstrationRequest& q) { return std::optional<Demonstration>(Descend(q)); }, AcceptAll,
      ActiveLearningParams{});
  EXPECT_EQ(r.stop, LearningStop::kNoPairs);
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_NE(r.failures[0].find("no-target-points"), std::string::npos) << r.failures[0];
}

GTEST_TEST(RunActiveLearning, RejectsBadInput) {
  SensitivityLearner learner(Model(ThreeBoxes()), Learner());
  const TaskGenerator generator(ThreeBoxes(), Tasks());
  const Demonstrator demonstrator = [](const DemonstrationRequest& q) {
    return std::optional<Demonstration>(Descend(q));
  };
  ActiveLearningParams params;
  params.max_demonstrations = 0;
  PLIANT_EXPECT_INVALID_ARGUMENT(RunActiveLearning(learner, generator, demonstrator, AcceptAll, params),
                                 "max_demonstrations");
  params = ActiveLearningParams{};
  params.min_demonstrations = 0;
  PLIANT_EXPECT_INVALID_ARGUMENT(RunActiveLearning(learner, generator, demonstrator, AcceptAll, params),
                                 "min_demonstrations");
  params = ActiveLearningParams{};
  params.selection.tolerance = -1.0;
  PLIANT_EXPECT_INVALID_ARGUMENT(RunActiveLearning(learner, generator, demonstrator, AcceptAll, params), "tolerance");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      RunActiveLearning(learner, generator, Demonstrator(), AcceptAll, ActiveLearningParams{}),
      "demonstrator is empty");
  PLIANT_EXPECT_INVALID_ARGUMENT(
      RunActiveLearning(learner, generator, demonstrator, SampleAcceptance(), ActiveLearningParams{}),
      "predicate is empty");
}

}  // namespace
}  // namespace pliant::learning
