// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The active-learning loop of Phillips-Grafflin 2017, §4.4 (research notes §2.4): choose the
/// object pair whose sensitivity ratio is least determined, generate a task between the two
/// (TaskGenerator), obtain a demonstration of it, update the estimate (SensitivityLearner), and
/// stop when every ratio is determined. The rule that picks the pair is ours (the original's is
/// not public): pair_selection.h. The baseline draws the pair uniformly. OMPL-free: the
/// demonstrator (a planner under hidden sensitivities, or files a person recorded) and the
/// sample predicate are callbacks.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <pliant/learning/pair_selection.h>
#include <pliant/learning/sensitivity_learner.h>
#include <pliant/learning/task_generator.h>

namespace pliant::learning {

/// How the next pair is chosen.
enum class TaskRule {
  kActive,  ///< The least determined ratio (SelectNextPair).
  kRandom,  ///< Uniformly among the pairs the generator serves (the study's baseline).
};

/// "active" or "random".
const char* ToString(TaskRule rule);

/// Options of RunActiveLearning.
struct ActiveLearningParams {
  /// Pair rule.
  TaskRule rule = TaskRule::kActive;
  /// Demonstrations to stop at (thesis: a dozen), ≥ 1.
  int max_demonstrations = 12;
  /// The active rule never stops before this many demonstrations (≥ 1): a bootstrap of one or
  /// two demonstrations has no spread to speak of.
  int min_demonstrations = 3;
  /// Consecutive demonstrations that fail (the demonstrator gives none) before the loop gives
  /// up, ≥ 1. A pair the generator finds no target for is dropped instead (see failures).
  int max_consecutive_failures = 10;
  /// The stop tolerance and spread measure of the active rule.
  PairSelectionParams selection;
  /// Seed of the pair and task draws.
  std::uint64_t seed = 1;

  /// @throws std::invalid_argument naming the field and its value.
  void Validate() const;
};

/// What the loop asks the demonstrator for.
struct DemonstrationRequest {
  int index = 0;           ///< 0-based number of the demonstration asked for.
  std::string task_id;     ///< "task-01", "task-02", … (1-based; no blanks).
  DemonstrationTask task;  ///< The pair, edge point and target.
};

/// Obtains a demonstration of a task: nullopt if it could not (a planner found no path, no file).
using Demonstrator = std::function<std::optional<Demonstration>(const DemonstrationRequest&)>;

/// One completed round.
struct LearningStep {
  DemonstrationRequest request;  ///< The task.
  std::optional<PairUncertainty>
      selected;  ///< What the active rule saw for the pair (none before the first estimate or for kRandom).
  SensitivityEstimate estimate;  ///< After this demonstration.
  double update_seconds = 0.0;   ///< Featurising, sampling and estimating (wall clock).
};

/// Why the loop ended.
enum class LearningStop {
  kDetermined,         ///< Every served pair's ratio within the tolerance (active rule).
  kMaxDemonstrations,  ///< max_demonstrations reached.
  kNoPairs,            ///< The generator serves no pair (objects never face each other across a gap).
  kFailures,           ///< max_consecutive_failures tasks in a row gave no demonstration.
};

/// "determined", "max-demonstrations", "no-pairs" or "failures".
const char* ToString(LearningStop stop);

/// The whole run.
struct LearningResult {
  std::vector<LearningStep> steps;                       ///< One per demonstration used.
  LearningStop stop = LearningStop::kMaxDemonstrations;  ///< Why it ended.
  std::vector<std::string> failures;                     ///< One line per failed task (task id, pair, reason).
};

/// Runs the loop on `learner` (which may already hold demonstrations). The pairs are the
/// generator's PairsWithEdgePoints(). A demonstrator's exception propagates (a broken file is
/// the user's to fix); a nullopt is a failure, counted.
/// @param progress called after every step (may be empty).
/// @throws std::invalid_argument for invalid params or an empty demonstrator or predicate.
LearningResult RunActiveLearning(SensitivityLearner& learner, const TaskGenerator& generator,
                                 const Demonstrator& demonstrator, const SampleAcceptance& accept,
                                 const ActiveLearningParams& params,
                                 const std::function<void(const LearningStep&)>& progress = {});

}  // namespace pliant::learning
