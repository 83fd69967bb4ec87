// SPDX-License-Identifier: BSD-3-Clause
#include <pliant/learning/active_learning.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include <pliant/core/error.h>
#include <pliant/core/random.h>

namespace pliant::learning {

const char* ToString(TaskRule rule) { return rule == TaskRule::kActive ? "active" : "random"; }

const char* ToString(LearningStop stop) {
  switch (stop) {
    case LearningStop::kDetermined:
      return "determined";
    case LearningStop::kMaxDemonstrations:
      return "max-demonstrations";
    case LearningStop::kNoPairs:
      return "no-pairs";
    case LearningStop::kFailures:
      return "failures";
  }
  return "unknown";
}

void ActiveLearningParams::Validate() const {
  PLIANT_THROW_UNLESS(max_demonstrations >= 1,
                      "ActiveLearningParams: max_demonstrations must be >= 1, got " << max_demonstrations);
  PLIANT_THROW_UNLESS(min_demonstrations >= 1,
                      "ActiveLearningParams: min_demonstrations must be >= 1, got " << min_demonstrations);
  PLIANT_THROW_UNLESS(max_consecutive_failures >= 1,
                      "ActiveLearningParams: max_consecutive_failures must be >= 1, got " << max_consecutive_failures);
  selection.Validate();
}

namespace {

std::string TaskId(int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "task-%02d", index + 1);
  return buffer;
}

/// The served pair with the fewest demonstrations so far, uniformly among ties.
ObjectPair LeastDemonstratedPair(const std::vector<ObjectPair>& served, const std::vector<ObjectPair>& demonstrated,
                                 core::Rng& rng) {
  std::vector<ObjectPair> fewest;
  std::ptrdiff_t least = -1;
  for (const ObjectPair& pair : served) {
    const std::ptrdiff_t n = std::count(demonstrated.begin(), demonstrated.end(), pair);
    if (least < 0 || n < least) {
      least = n;
      fewest.clear();
    }
    if (n == least) fewest.push_back(pair);
  }
  return SelectRandomPair(fewest, rng);
}

bool HasUsableDemonstration(const SensitivityLearner& learner) {
  return std::any_of(learner.demonstrations().begin(), learner.demonstrations().end(),
                     [](const LearnedDemonstration& d) { return !d.piirl.samples.empty(); });
}

}  // namespace

LearningResult RunActiveLearning(SensitivityLearner& learner, const TaskGenerator& generator,
                                 const Demonstrator& demonstrator, const SampleAcceptance& accept,
                                 const ActiveLearningParams& params,
                                 const std::function<void(const LearningStep&)>& progress) {
  params.Validate();
  PLIANT_THROW_UNLESS(static_cast<bool>(demonstrator), "RunActiveLearning: the demonstrator is empty");
  PLIANT_THROW_UNLESS(static_cast<bool>(accept), "RunActiveLearning: the sample acceptance predicate is empty");
  LearningResult result;
  std::vector<ObjectPair> served = generator.PairsWithEdgePoints();
  // Only pairs of objects the learner featurises can be asked about.
  const std::vector<std::uint32_t>& ids = learner.object_ids();
  served.erase(std::remove_if(served.begin(), served.end(),
                              [&](const ObjectPair& p) {
                                return !std::binary_search(ids.begin(), ids.end(), p.first()) ||
                                       !std::binary_search(ids.begin(), ids.end(), p.second());
                              }),
               served.end());
  // Pairs of this run's demonstrations (ones the learner held before carry no pair).
  std::vector<ObjectPair> demonstrated;
  core::Rng rng(params.seed);
  std::optional<SensitivityEstimate> estimate;
  if (HasUsableDemonstration(learner)) estimate = learner.Estimate();
  int consecutive_failures = 0;
  int asked = 0;
  while (static_cast<int>(result.steps.size()) < params.max_demonstrations) {
    if (served.empty()) {
      result.stop = LearningStop::kNoPairs;
      return result;
    }
    std::optional<PairUncertainty> selected;
    ObjectPair pair = served.front();
    if (params.rule == TaskRule::kRandom) {
      pair = SelectRandomPair(served, rng);
    } else if (!estimate) {
      pair = LeastDemonstratedPair(served, demonstrated, rng);
    } else {
      const PairSelectionResult choice =
          SelectNextPair(estimate->replicas, estimate->object_ids, served, demonstrated, params.selection);
      if (choice.status == PairSelectionStatus::kStop &&
          static_cast<int>(result.steps.size()) >= params.min_demonstrations) {
        result.stop = LearningStop::kDetermined;
        return result;
      }
      pair = choice.choice.pair;
      selected = choice.choice;
    }

    const TaskGenerationResult generated = generator.Generate(pair, rng);
    if (generated.status != TaskGenerationStatus::kOk) {
      // The generator cannot serve this pair (its gap admits no target): ask about the others.
      std::ostringstream line;
      line << "pair " << pair << ": " << ToString(generated.status) << " after " << generated.target_checks
           << " candidate targets; the pair is not asked about again";
      result.failures.push_back(line.str());
      // Not a failure to count: the list shrinks, so this ends.
      served.erase(std::remove(served.begin(), served.end(), pair), served.end());
      continue;
    }
    const DemonstrationRequest request{asked, TaskId(asked), generated.task};
    ++asked;
    std::optional<Demonstration> demonstration = demonstrator(request);
    if (!demonstration) {
      std::ostringstream line;
      line << request.task_id << " " << pair << ": no demonstration";
      result.failures.push_back(line.str());
      if (++consecutive_failures >= params.max_consecutive_failures) {
        result.stop = LearningStop::kFailures;
        return result;
      }
      continue;
    }
    consecutive_failures = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const LearnedDemonstration& record = learner.AddDemonstration(*demonstration, accept);
    demonstrated.push_back(pair);
    if (record.piirl.samples.empty()) {
      std::ostringstream line;
      line << request.task_id << " " << pair << ": no sample of the demonstration was accepted ("
           << record.sample_attempts << " drawn); it is kept but carries no information";
      result.failures.push_back(line.str());
    }
    if (HasUsableDemonstration(learner)) estimate = learner.Estimate();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.steps.push_back(LearningStep{request, selected, estimate.value_or(SensitivityEstimate{}), seconds});
    if (progress) progress(result.steps.back());
  }
  result.stop = LearningStop::kMaxDemonstrations;
  return result;
}

}  // namespace pliant::learning
