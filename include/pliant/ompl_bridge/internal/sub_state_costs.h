// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Accumulators over the sub-states of one motion, shared by the deformation objectives of
/// rigid bodies and articulated robots (Phillips-Grafflin 2017: the state cost c(s) of Eq. 3.1
/// integrated, as T-RRT's mechanical work, or summed per state, §3.2.3). Not API.
///
/// A Sampler is anything with `bool VisitSubStates(a, b, visit)` calling visit(k, n, state)
/// for k = 0 .. n (MotionSampler); a StateCost maps a state to c(s)
/// or +inf if infeasible. Every accumulator returns nullopt as soon as a sub-state is infeasible.
#pragma once

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

namespace pliant::ompl_bridge::internal {

/// Calls visit(k, n, state) for k = 0 .. n with the sub-state at fraction k/n of the state
/// space's interpolation a → b: k = 0 passes `a`, k = n passes `b`, interior states live in one
/// scratch state (valid only during the call). Stops early and returns false when visit does.
template <typename Visit>
bool VisitInterpolatedStates(const ompl::base::SpaceInformation& si, const ompl::base::State* a,
                             const ompl::base::State* b, unsigned n, Visit&& visit) {
  if (!visit(0u, n, a)) return false;
  if (n > 1) {
    struct Scratch {  // freed on every exit path (visit may throw)
      const ompl::base::SpaceInformation& si;
      ompl::base::State* state;
      ~Scratch() { si.freeState(state); }
    } scratch{si, si.allocState()};
    for (unsigned k = 1; k < n; ++k) {
      si.getStateSpace()->interpolate(a, b, static_cast<double>(k) / n, scratch.state);
      if (!visit(k, n, static_cast<const ompl::base::State*>(scratch.state))) return false;
    }
  }
  return visit(n, n, b);
}

/// Trapezoid rule Σ_k ½(c_k + c_{k+1})·distance/n over the sub-states.
template <typename Sampler, typename StateCost>
std::optional<double> TrapezoidIntegral(const Sampler& sampler, const ompl::base::State* a, const ompl::base::State* b,
                                        double distance, StateCost&& cost) {
  double total = 0.0, previous = 0.0;
  const bool feasible = sampler.VisitSubStates(a, b, [&](unsigned k, unsigned n, const ompl::base::State* s) {
    const double c = cost(s);
    if (std::isinf(c)) return false;
    if (k > 0) total += 0.5 * (previous + c) * (distance / n);
    previous = c;
    return true;
  });
  return feasible ? std::optional<double>(total) : std::nullopt;
}

/// Mechanical work Σ_k max(c_{k+1} − c_k, 0) over the sub-states.
template <typename Sampler, typename StateCost>
std::optional<double> PositiveIncrements(const Sampler& sampler, const ompl::base::State* a, const ompl::base::State* b,
                                         StateCost&& cost) {
  double work = 0.0, previous = 0.0;
  const bool feasible = sampler.VisitSubStates(a, b, [&](unsigned k, unsigned, const ompl::base::State* s) {
    const double c = cost(s);
    if (std::isinf(c)) return false;
    if (k > 0) work += std::max(c - previous, 0.0);
    previous = c;
    return true;
  });
  return feasible ? std::optional<double>(work) : std::nullopt;
}

/// OMPL's checkMotion contract over the sub-states: s1 is not checked, the others are with
/// si->isValid; on failure, if `last_valid` is not null, sets its fraction to that of the last
/// valid sub-state and interpolates that state into last_valid->first (when not null).
template <typename Sampler>
bool CheckSubStates(const Sampler& sampler, const ompl::base::SpaceInformation& si, const ompl::base::State* s1,
                    const ompl::base::State* s2, std::pair<ompl::base::State*, double>* last_valid) {
  unsigned failed = 0, segments = 1;
  const bool valid = sampler.VisitSubStates(s1, s2, [&](unsigned k, unsigned n, const ompl::base::State* s) {
    segments = n;
    if (k == 0 || si.isValid(s)) return true;
    failed = k;
    return false;
  });
  if (!valid && last_valid != nullptr) {
    const double fraction = static_cast<double>(failed - 1) / segments;
    last_valid->second = fraction;
    if (last_valid->first != nullptr) si.getStateSpace()->interpolate(s1, s2, fraction, last_valid->first);
  }
  return valid;
}

/// The motion validators of rigid bodies and articulated robots: every sub-state of `Sampler`
/// after s1 is checked with si->isValid (OMPL's contract: s1 is assumed valid). Thread safe: the
/// base class's valid_/invalid_ counters (the benchmark's "valid segment fraction") are
/// updated under a mutex.
template <typename Sampler>
class SubStateMotionValidator : public ompl::base::MotionValidator {
 public:
  /// True iff every sub-state after s1 is valid.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    return Count(CheckSubStates(sampler_, *si_, s1, s2, nullptr));
  }
  /// As above, walking from s1 to s2; on failure sets lastValid.second to the fraction of the
  /// last valid sub-state and, if lastValid.first is not null, copies that state into it.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override {
    return Count(CheckSubStates(sampler_, *si_, s1, s2, &lastValid));
  }
  /// The sub-state generator.
  const Sampler& sampler() const { return sampler_; }

 protected:
  SubStateMotionValidator(const ompl::base::SpaceInformationPtr& si, Sampler sampler)
      : ompl::base::MotionValidator(si), sampler_(std::move(sampler)) {}

 private:
  bool Count(bool valid) const {
    const std::lock_guard<std::mutex> lock(counter_mutex_);
    ++(valid ? valid_ : invalid_);
    return valid;
  }

  Sampler sampler_;
  mutable std::mutex counter_mutex_;
};

}  // namespace pliant::ompl_bridge::internal
