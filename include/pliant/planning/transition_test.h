// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// T-RRT's transition test with temperature adaptation and its minimum-expansion control,
/// exactly as OMPL 1.5.2's og::TRRT implements them.
///
/// Jaillet, Cortés, Siméon, "Sampling-based path planning on configuration-space costmaps",
/// IEEE TRO 26(4), 2010 (T-RRT), with the temperature adaptation of Devaurs, Siméon, Cortés,
/// ICRA 2013, as rewritten in OMPL 1.5.2's og::TRRT::transitionTest. OMPL 1.5.2's rule, which this
/// file reproduces value for value:
///
///   reject if !(c < cost_threshold)
///   accept if c < 1e-4
///   p = exp(−c / T)
///   if p > 0.5: accept; if |worst − best| > 1e-4: T /= exp(c / (0.1·(worst − best)))
///   else:       reject; T *= exp(temp_change_factor)
///
/// where c is the motion cost (the uphill cost increment) and best/worst are the lowest and
/// highest state costs in the tree. Unlike the TRO 2010 paper the test is deterministic
/// (p > 0.5 ⇔ c < T·ln 2), has no minimum temperature and no K normalisation, and OMPL heats
/// after every failure. `max_failures` (the paper's nFail_max, which OMPL dropped) heats only
/// after that many consecutive failures — the setting of the thesis' Table 3.1 (nFailMax 10, 20);
/// 0 keeps OMPL's rule. Heating and cooling stay OMPL's (the paper's α = 2 is not restored).
#pragma once

#include <cmath>
#include <limits>

#include <pliant/core/error.h>

namespace pliant::planning {

/// Parameters of TransitionTest (og::TRRT's names and defaults).
struct TransitionTestParams {
  /// Initial temperature T (> 0, finite).
  double init_temperature = 100.0;
  /// Natural log of the factor by which a failed test heats T (>= 0, finite; OMPL stores
  /// exp(temp_change_factor)).
  double temp_change_factor = 0.1;
  /// Motion costs not below this are rejected (not NaN; +inf = no threshold).
  double cost_threshold = std::numeric_limits<double>::infinity();
  /// nFail_max: heat only after this many consecutive failed tests (>= 0; 0 = after every
  /// failure, OMPL 1.5.2's rule).
  int max_failures = 0;
};

/// @throws std::invalid_argument naming the first bad field and its value.
inline void Validate(const TransitionTestParams& p) {
  PLIANT_THROW_UNLESS(std::isfinite(p.init_temperature) && p.init_temperature > 0.0,
                      "TransitionTestParams: init_temperature must be finite and > 0, got " << p.init_temperature);
  PLIANT_THROW_UNLESS(std::isfinite(p.temp_change_factor) && p.temp_change_factor >= 0.0,
                      "TransitionTestParams: temp_change_factor must be finite and >= 0, got " << p.temp_change_factor);
  PLIANT_THROW_UNLESS(!std::isnan(p.cost_threshold), "TransitionTestParams: cost_threshold must not be NaN");
  PLIANT_THROW_UNLESS(p.max_failures >= 0, "TransitionTestParams: max_failures must be >= 0, got " << p.max_failures);
}

/// The T-RRT transition test; holds the temperature (see the file comment).
class TransitionTest final {
 public:
  /// Motion costs below this are always accepted.
  static constexpr double kAlwaysAccept = 1e-4;
  /// Cooling divides T by exp(c / (kCoolingRangeFraction · (worst − best))).
  static constexpr double kCoolingRangeFraction = 0.1;
  /// Cooling is skipped when |worst − best| is not above this (no division by ~0).
  static constexpr double kMinCostRange = 1e-4;

  /// @throws std::invalid_argument for bad parameters (Validate).
  explicit TransitionTest(const TransitionTestParams& params = {}) : params_(params) {
    Validate(params_);
    Reset();
  }

  /// Decides whether a motion of cost `motion_cost` enters the tree whose state costs span
  /// [best_cost, worst_cost], and adapts the temperature.
  bool Accept(double motion_cost, double best_cost, double worst_cost) {
    if (!(motion_cost < params_.cost_threshold)) return false;
    if (motion_cost < kAlwaysAccept) {
      failures_ = 0;
      return true;
    }
    if (std::exp(-motion_cost / temperature_) > 0.5) {
      const double range = worst_cost - best_cost;
      if (std::abs(range) > kMinCostRange) temperature_ /= std::exp(motion_cost / (kCoolingRangeFraction * range));
      failures_ = 0;
      return true;
    }
    if (params_.max_failures == 0 || ++failures_ >= params_.max_failures) {
      temperature_ *= heat_factor_;
      failures_ = 0;
    }
    return false;
  }

  /// Back to init_temperature.
  void Reset() {
    temperature_ = params_.init_temperature;
    heat_factor_ = std::exp(params_.temp_change_factor);
    failures_ = 0;
  }

  /// Current temperature.
  double temperature() const { return temperature_; }
  /// Parameters.
  const TransitionTestParams& params() const { return params_; }

 private:
  TransitionTestParams params_;
  double temperature_ = 0.0;
  double heat_factor_ = 1.0;
  int failures_ = 0;  // consecutive failed tests since the last heating or success
};

/// Parameters of MinExpansionControl (og::TRRT's names and defaults).
struct MinExpansionControlParams {
  /// Motions longer than this expand the frontier; shorter ones refine (>= 0, finite; og::TRRT
  /// uses 1 % of the space's maximum extent when it is 0, a choice the OMPL bridge makes).
  double frontier_threshold = 0.0;
  /// Largest accepted ratio of refinement to frontier motions (>= 0, finite).
  double frontier_node_ratio = 0.1;
};

/// @throws std::invalid_argument naming the first bad field and its value.
inline void Validate(const MinExpansionControlParams& p) {
  PLIANT_THROW_UNLESS(std::isfinite(p.frontier_threshold) && p.frontier_threshold >= 0.0,
                      "MinExpansionControlParams: frontier_threshold must be finite and >= 0, got "
                          << p.frontier_threshold);
  PLIANT_THROW_UNLESS(std::isfinite(p.frontier_node_ratio) && p.frontier_node_ratio >= 0.0,
                      "MinExpansionControlParams: frontier_node_ratio must be finite and >= 0, got "
                          << p.frontier_node_ratio);
}

/// T-RRT's minimum-expansion control (TRO 2010 §IV-B; OMPL 1.5.2's counting): a motion longer
/// than frontier_threshold is a frontier motion and always passes (frontier count + 1); a
/// shorter one refines and passes only while non_frontier / frontier <= frontier_node_ratio
/// (non-frontier count + 1 when it passes). Both counts start at 1.
class MinExpansionControl final {
 public:
  /// @throws std::invalid_argument for bad parameters (Validate).
  explicit MinExpansionControl(const MinExpansionControlParams& params = {}) : params_(params) { Validate(params_); }

  /// True if a motion of length `motion_distance` may be added; counts it.
  bool Accept(double motion_distance) {
    if (motion_distance > params_.frontier_threshold) {
      ++frontier_count_;
      return true;
    }
    if (static_cast<double>(non_frontier_count_) / static_cast<double>(frontier_count_) > params_.frontier_node_ratio)
      return false;
    ++non_frontier_count_;
    return true;
  }

  /// Both counts back to 1.
  void Reset() { frontier_count_ = non_frontier_count_ = 1; }

  /// Frontier motions accepted, plus 1.
  long long frontier_count() const { return frontier_count_; }
  /// Refinement motions accepted, plus 1.
  long long non_frontier_count() const { return non_frontier_count_; }
  /// Parameters.
  const MinExpansionControlParams& params() const { return params_; }

 private:
  MinExpansionControlParams params_;
  long long frontier_count_ = 1;
  long long non_frontier_count_ = 1;
};

}  // namespace pliant::planning
