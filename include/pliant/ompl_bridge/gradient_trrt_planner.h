// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL planner wrapping the GradienT-RRT core (planning::GradientTrrt; Phillips-Grafflin 2017
/// §3.2.4, Eq. 3.2, on T-RRT of Jaillet et al., IEEE TRO 2010) over the cost-model seam:
/// R^3, SE(2) and SE(3) bodies and arms in joint space alike.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <mutex>
#include <optional>

#include <ompl/base/Planner.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/ompl_bridge/state_cost_model.h>
#include <pliant/planning/gradient_trrt.h>

namespace pliant::ompl_bridge {

/// `ompl::base::Planner` named "GradientTRRT".
///
/// State cost and motion cost come from the problem's OptimizationObjective, as in og::TRRT
/// (give it DeformationWorkObjective, the objective kAuto resolves to); a state that fails
/// si->isValid costs +inf. Without an objective in the problem definition the planner installs
/// DeformationWorkObjective over its model (og::TRRT would install a flat mechanical-work
/// objective, under which nothing is ever pushed). The push direction is the cost model's
/// ComputeCostGradient (Eq. 3.2) in its tangent space and the step is its Integrate: SE(3)
/// translates by −α·∂t and rotates by exp(−α·∂ω) in the world frame about the body origin;
/// SE(2) uses (∂x, ∂y, ∂yaw); R^3 translates only; an arm moves q by −α·∂q.
///
/// Declared parameters (og::TRRT's names and meanings): `range` (0 = auto, og::TRRT's rule),
/// `goal_bias`, `temp_change_factor`, `init_temperature`, `frontier_threshold` (0 = 1 % of the
/// space's maximum extent), `frontier_node_ratio`, `cost_threshold`; ours: `gradient_steps`,
/// `gradient_step` (metres/radians, 0 = kAutoGradientStepCells grid cells), `reconnect_after_push`,
/// `push_goal_extensions`.
///
/// Parameters live in one requested-params struct: each setter changes one field and validates
/// the struct (ResolveParams, std::invalid_argument naming the bad parameter), and setup()
/// resolves the auto (0) values against the space; the getters return the resolved value after
/// setup(), the requested one before. Changing a parameter discards the tree (the next
/// solve() starts over). stats() and the progress properties are safe to read while solve()
/// runs in another thread.
///
/// Like og::TRRT: approximate solutions (the node closest to the goal) when time runs out;
/// solve() continues the same tree; clear() starts over. Nearest neighbours: OMPL's default
/// structure for this planner (GNAT), injected through planning::NearestNeighborIndex. Random
/// numbers come from OMPL (its state sampler and a per-planner ompl::RNG), so a run is
/// reproducible per process seed (ompl::RNG::setSeed) and an iteration-bounded condition.
class GradientTrrtPlanner final : public ompl::base::Planner {
 public:
  /// The core's parameters.
  using Params = planning::GradientTrrtParams;
  /// Default `range` when the parameter is 0: this fraction of the space's maximum extent
  /// (og::TRRT's: SelfConfig's 0.2 × COST_MAX_MOTION_LENGTH_AS_SPACE_EXTENT_FRACTION 0.175).
  static constexpr double kAutoRangeFraction = 0.035;
  /// Default `gradient_step` when the parameter is 0: this many environment cells (how it was
  /// chosen: docs/decisions.md). For an arm the step is in radians of joint motion.
  static constexpr double kAutoGradientStepCells = 2.0;
  /// Default `frontier_threshold` when the parameter is 0 (og::TRRT's): this fraction of the
  /// space's maximum extent.
  static constexpr double kAutoFrontierFraction = 0.01;
  /// No motion-cost threshold.
  static constexpr double kNone = std::numeric_limits<double>::infinity();

  /// @throws std::invalid_argument for a null si, or a state space the map does not fit.
  GradientTrrtPlanner(const ompl::base::SpaceInformationPtr& si, StateCostModel cost);
  /// A rigid body: StateCostModel(model, map).
  GradientTrrtPlanner(const ompl::base::SpaceInformationPtr& si,
                      std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map)
      : GradientTrrtPlanner(si, StateCostModel(std::move(model), map)) {}
  ~GradientTrrtPlanner() override;

  /// Allocator for the planner registry: takes the cost model from si's validity checker.
  /// @throws std::invalid_argument unless si's checker is a DeformationValidityChecker.
  static ompl::base::PlannerPtr Allocate(const ompl::base::SpaceInformationPtr& si);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  /// Validates the requested parameters, resolves those that are 0 (auto) and picks the objective.
  /// @throws std::invalid_argument naming the first bad parameter.
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Steering range (0 = kAutoRangeFraction · max extent).
  void setRange(double range) { Update([&](Params& p) { p.range = range; }); }
  /// Goal bias, in [0, 1].
  void setGoalBias(double goal_bias) { Update([&](Params& p) { p.goal_bias = goal_bias; }); }
  /// Log of the heating factor (>= 0).
  void setTempChangeFactor(double factor) { Update([&](Params& p) { p.transition.temp_change_factor = factor; }); }
  /// Initial temperature (> 0).
  void setInitTemperature(double temperature) { Update([&](Params& p) { p.transition.init_temperature = temperature; }); }
  /// Frontier threshold (0 = kAutoFrontierFraction · max extent).
  void setFrontierThreshold(double threshold) { Update([&](Params& p) { p.expansion.frontier_threshold = threshold; }); }
  /// Refinement/frontier ratio (>= 0).
  void setFrontierNodeRatio(double ratio) { Update([&](Params& p) { p.expansion.frontier_node_ratio = ratio; }); }
  /// Motion-cost threshold (values >= 1e308, what the registry reads from OMPL's printed "inf",
  /// mean none: +inf).
  void setCostThreshold(double threshold) { Update([&](Params& p) { p.transition.cost_threshold = threshold >= 1e308 ? kNone : threshold; }); }
  /// Number of descent steps (>= 0; 0 = plain T-RRT).
  void setGradientSteps(int steps) { Update([&](Params& p) { p.gradient_steps = steps; }); }
  /// First descent step length (metres/radians; 0 = kAutoGradientStepCells grid cells).
  void setGradientStep(double step) { Update([&](Params& p) { p.gradient_step = step; }); }
  /// Whether a pushed state is reconnected to its own nearest node.
  void setReconnectAfterPush(bool reconnect) { Update([&](Params& p) { p.reconnect_after_push = reconnect; }); }
  /// Whether extensions toward goal samples are pushed too.
  void setPushGoalExtensions(bool push) { Update([&](Params& p) { p.push_goal_extensions = push; }); }
  /// Which extensions are pushed: "rejected" (the thesis: those the transition test refuses;
  /// the default) or "every" (ours: every extension that pays, before the checks).
  /// @throws std::invalid_argument for any other value.
  void setPush(const std::string& push);
  /// nFail_max of the transition test (>= 0; 0 = heat after every failure, OMPL's rule).
  void setMaxFailures(int failures) { Update([&](Params& p) { p.transition.max_failures = failures; }); }

  double getRange() const { return core_params().range; }                                    ///< See setRange.
  double getGoalBias() const { return core_params().goal_bias; }                             ///< See setGoalBias.
  double getTempChangeFactor() const { return core_params().transition.temp_change_factor; }  ///< See setTempChangeFactor.
  double getInitTemperature() const { return core_params().transition.init_temperature; }    ///< See setInitTemperature.
  double getFrontierThreshold() const { return core_params().expansion.frontier_threshold; }  ///< See setFrontierThreshold.
  double getFrontierNodeRatio() const { return core_params().expansion.frontier_node_ratio; }  ///< See setFrontierNodeRatio.
  double getCostThreshold() const { return core_params().transition.cost_threshold; }        ///< See setCostThreshold.
  int getGradientSteps() const { return core_params().gradient_steps; }                      ///< See setGradientSteps.
  double getGradientStep() const { return core_params().gradient_step; }                     ///< See setGradientStep.
  bool getReconnectAfterPush() const { return core_params().reconnect_after_push; }          ///< See setReconnectAfterPush.
  bool getPushGoalExtensions() const { return core_params().push_goal_extensions; }          ///< See setPushGoalExtensions.
  std::string getPush() const;                                                               ///< See setPush.
  int getMaxFailures() const { return core_params().transition.max_failures; }               ///< See setMaxFailures.

  /// Core parameters: resolved by setup(), or as requested before it.
  const planning::GradientTrrtParams& core_params() const { return resolved_ ? *resolved_ : requested_; }
  /// Counters of the current tree (zero after clear()); safe while solve() runs.
  planning::GradientTrrtStats stats() const;

 private:
  struct Impl;

  /// Applies `change` to a copy of the requested parameters, validates it, keeps it, and
  /// discards the tree and the resolved parameters. @throws std::invalid_argument.
  template <typename Change>
  void Update(Change&& change) {
    planning::GradientTrrtParams next = requested_;
    change(next);
    ResolveParams(next, 1.0);  // validation only: any extent resolves the auto values
    requested_ = next;
    resolved_.reset();
    InvalidateCore();
  }
  /// `requested` with its auto (0) values resolved for a space of maximum extent `extent`,
  /// validated. @throws std::invalid_argument naming the first bad parameter.
  planning::GradientTrrtParams ResolveParams(const planning::GradientTrrtParams& requested, double extent) const;
  void ResetCore();
  void InvalidateCore();
  void PublishStats(const planning::GradientTrrtStats& stats, std::size_t nodes);

  StateCostModel cost_;
  planning::GradientTrrtParams requested_;                 // 0 = auto for range, frontier, step
  std::optional<planning::GradientTrrtParams> resolved_;  // set by setup()
  std::unique_ptr<Impl> impl_;
  mutable std::mutex stats_mutex_;
  planning::GradientTrrtStats stats_;  // published copy of the core's counters
  std::size_t nodes_ = 0;              // published tree size
};

}  // namespace pliant::ompl_bridge
