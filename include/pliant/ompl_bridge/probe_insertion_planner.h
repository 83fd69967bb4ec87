// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The probe-insertion planner of Phillips-Grafflin 2017, ch. 4 (ISRR 2015; research/algorithms.md
/// §2.1): any registered OMPL planner, plus the thesis' goal presampling, the final re-check of the
/// path from scratch (path-dependent puncture, §2.5) and puncture-respecting random shortcutting.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <pliant/ompl_bridge/planner_registry.h>

namespace pliant::ompl_bridge {

/// Parameters of ProbeInsertionPlanner (declared as OMPL parameters of the same names).
struct ProbeInsertionPlannerParams {
  /// Registry name of the inner planner (docs/decisions.md: RRT-Connect solves the probe scene
  /// most reliably; its second tree breaks path dependence, which the re-check catches).
  std::string planner = "rrtconnect";
  /// Goals drawn with ProbeTask::PresampleGoal when the goal is a ProbeGoalRegion; the best
  /// valid one (lowest objective state cost) becomes the inner problem's goal state. 0 = hand
  /// the region itself to the inner planner. ≥ 0.
  int presample = 20;
  /// Shortcut attempts after the inner planner's path re-checked valid, ≥ 0.
  int shortcut_iterations = 50;
  /// Consecutive failed attempts that end shortcutting, ≥ 1.
  int shortcut_failures = 10;
  /// Longest shortcut, as a fraction of the path's states, in (0, 1].
  double shortcut_fraction = 0.5;

  /// @throws std::invalid_argument naming the field and value for a negative presample or
  ///         shortcut_iterations, shortcut_failures < 1, or a fraction outside (0, 1].
  void Validate() const;
};

/// `ompl::base::Planner` named "ProbeInsertion", registered as `probeinsertion`.
///
/// solve(ptc):
/// 1. Inner problem: the outer starts and objective; the goal is the outer goal, except for a
///    ProbeGoalRegion with presample > 0: PresampleGoal draws that many goals, each ranked by
///    the objective's stateCost if there is an objective (else 0), +inf if si finds it invalid;
///    the best becomes a goal state (INVALID_GOAL if none is valid). Built once per clear().
/// 2. The inner planner solves it under ptc (its status is returned when it finds no path).
/// 3. The path is re-checked from scratch: PunctureMotionValidator::CheckPath when si's motion
///    validator is one, else si->isValid on the first state and si->checkMotion per segment.
///    If the re-check fails and ptc allows, the inner planner is cleared (with the validator's
///    store) and solves again; when time runs out, the last failed path is cut before its first
///    bad segment and reported as an APPROXIMATE solution — never EXACT for a path that does
///    not re-check.
/// 4. Random shortcutting (§2.1): pick a random state index i and an offset j in
///    [2, max(2, fraction · states)], drop the states strictly between i and i + j when the whole
///    new path re-checks (step 3's test) and, when the problem has an optimization objective,
///    does not cost more under it (the thesis' shortcut took any valid one, which can trade a
///    detour for a cut through stiffer material); stop after `shortcut_iterations` attempts,
///    `shortcut_failures` consecutive failures, or when ptc fires.
/// 5. EXACT iff the outer goal is satisfied by the last state, else APPROXIMATE.
///
/// Inner planner parameters are included in this planner's ParamSet as `planner.NAME` (e.g.
/// `planner.range=0.05`, `planner.goal_bias=0.1`); setting `planner` replaces the inner planner
/// and its `planner.*` parameters (so set `planner` before them: PlannerRegistry::Allocate
/// applies keys in sorted order, where `planner` comes first). Without a probe task (no
/// ProbeGoalRegion, another motion validator) this is a plain wrapper plus re-check and shortcuts.
class ProbeInsertionPlanner final : public ompl::base::Planner {
 public:
  /// @param registry where `planner` names are looked up (PlannerRegistry::Default() by default).
  /// @throws std::invalid_argument for a null si.
  explicit ProbeInsertionPlanner(const ompl::base::SpaceInformationPtr& si,
                                 PlannerRegistry registry = PlannerRegistry::Default());

  /// Allocator for the planner registry.
  static ompl::base::PlannerPtr Allocate(const ompl::base::SpaceInformationPtr& si);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /// Clears the inner planner, its problem (presampling runs again) and the motion validator's store.
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Replaces the inner planner by registry planner `name`, with OMPL's defaults.
  /// @throws std::invalid_argument for an unknown name or "probeinsertion" itself.
  void setInnerPlanner(const std::string& name);
  /// The inner planner's registry name.
  std::string getInnerPlanner() const { return params_.planner; }
  /// @throws std::invalid_argument for n < 0.
  void setPresample(int n);
  /// Goals presampled.
  int getPresample() const { return params_.presample; }
  /// @throws std::invalid_argument for n < 0.
  void setShortcutIterations(int n);
  /// Shortcut attempts.
  int getShortcutIterations() const { return params_.shortcut_iterations; }
  /// @throws std::invalid_argument for n < 1.
  void setShortcutFailures(int n);
  /// Consecutive failures that stop shortcutting.
  int getShortcutFailures() const { return params_.shortcut_failures; }
  /// @throws std::invalid_argument outside (0, 1].
  void setShortcutFraction(double fraction);
  /// Longest shortcut as a fraction of the path.
  double getShortcutFraction() const { return params_.shortcut_fraction; }

  /// The params.
  const ProbeInsertionPlannerParams& core_params() const { return params_; }
  /// The inner planner.
  const ompl::base::PlannerPtr& inner() const { return inner_; }
  /// True if the last solve()'s path failed the final re-check (and was reported approximate).
  bool last_recheck_failed() const { return last_recheck_failed_; }
  /// Shortcuts accepted in the last solve().
  int last_shortcuts() const { return shortcuts_.load(); }

  /// The re-check of step 3 on `path` (true iff valid), usable by callers on any path.
  bool Recheck(const ompl::geometric::PathGeometric& path, std::size_t* bad_segment = nullptr) const;

 private:
  ompl::base::PlannerStatus PrepareInnerProblem(const ompl::base::PlannerTerminationCondition& ptc);
  void Shortcut(ompl::geometric::PathGeometric* path, const ompl::base::PlannerTerminationCondition& ptc);

  PlannerRegistry registry_;
  ProbeInsertionPlannerParams params_;
  ompl::base::PlannerPtr inner_;
  ompl::base::ProblemDefinitionPtr inner_pdef_;
  ompl::RNG rng_;
  bool last_recheck_failed_ = false;
  std::atomic<int> shortcuts_{0};
};

}  // namespace pliant::ompl_bridge
