// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The active rule of the demonstration loop: which object pair to ask the expert about next
/// (Phillips-Grafflin 2017, §4.4; research notes §2.4 — the rule is not in the public code, this
/// is our design [I]). A demonstration between objects a and b informs their ratio S_a/S_b, so
/// the next pair is the one whose ratio is least determined across bootstrap replicas of the
/// learned sensitivities; learning stops when every ratio the task generator can serve is known
/// to the tolerance. The uniform rule is the baseline of the study.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <pliant/core/random.h>
#include <pliant/learning/object_pair.h>

namespace pliant::learning {

/// How the spread of log(S_a/S_b) over replicas is measured. Both are in "σ units", so one
/// tolerance serves both.
enum class SpreadMeasure {
  /// Sample standard deviation (B − 1 in the denominator); +inf if any replica's ratio is not
  /// finite.
  kStandardDeviation,
  /// Half the width of the central 68.27 % interval of the replicas (nearest-rank quantiles at
  /// Φ(∓1)): σ for a normal, robust to up to 15.8 % of replicas in either tail, infinite ones
  /// included.
  kCentralInterval,
};

/// "stddev" or "central-interval".
const char* ToString(SpreadMeasure measure);

/// Options of the active rule.
struct PairSelectionParams {
  /// Stop when every served pair's spread is below this (finite, > 0). Default log(1.1)/2:
  /// then 2σ < log 1.1, so the ratio's ~95 % band exp(±2σ) lies within ±10 % of the estimate.
  double tolerance = std::log(1.1) / 2.0;
  /// Spread measure.
  SpreadMeasure measure = SpreadMeasure::kStandardDeviation;

  /// @throws std::invalid_argument naming `tolerance` if it is not finite and > 0.
  void Validate() const;
};

/// What the replicas say about one pair.
struct PairUncertainty {
  ObjectPair pair;             ///< The two objects.
  double spread = 0.0;         ///< Spread of log(S_first/S_second) (≥ 0, may be +inf).
  int num_demonstrations = 0;  ///< Demonstrations of this pair so far.
  int num_undetermined = 0;    ///< Replicas with S_first = S_second = 0 (ratio undefined).
};

/// Spread of log(a_r / b_r) over replicas r (see SpreadMeasure). Zeros are handled explicitly:
/// a replica with exactly one of a_r, b_r zero has log ratio ∓inf (it says the one object costs
/// nothing next to the other); with both zero the ratio is undetermined, and undetermined
/// replicas are placed at −inf and +inf alternately (first −inf) — as uncertain as possible.
/// Any non-finite ratio makes the standard deviation +inf; the central interval is +inf when one
/// of its ends is.
/// @throws std::invalid_argument for sizes that differ, fewer than 2 replicas, or an entry that
///         is negative, NaN or infinite.
double MeasureLogRatioSpread(const Eigen::VectorXd& a, const Eigen::VectorXd& b, SpreadMeasure measure);

/// PairUncertainty of every unordered pair of `object_ids`, sorted by pair.
/// @param replicas B × K bootstrap replicas of the sensitivities (B ≥ 2), column k for
///        object_ids[k]; entries finite and ≥ 0.
/// @param object_ids K ≥ 2 distinct ids > 0.
/// @param demonstrated the pair of every demonstration so far (repeats count), each made of ids
///        in object_ids.
/// @throws std::invalid_argument for a shape mismatch, bad entries, bad or repeated ids, a
///         demonstrated pair naming an unknown id, or invalid params.
std::vector<PairUncertainty> ComputePairUncertainty(const Eigen::MatrixXd& replicas,
                                                    const std::vector<std::uint32_t>& object_ids,
                                                    const std::vector<ObjectPair>& demonstrated,
                                                    const PairSelectionParams& params = {});

/// Outcome of the active rule.
enum class PairSelectionStatus {
  kSelected,  ///< Ask for a demonstration of `pair`.
  kStop,      ///< Every served pair's spread is below the tolerance; `pair` is still the widest.
};

/// "selected" or "stop".
const char* ToString(PairSelectionStatus status);

/// Result of SelectNextPair.
struct PairSelectionResult {
  PairSelectionStatus status = PairSelectionStatus::kSelected;  ///< Whether to go on.
  PairUncertainty choice;                                       ///< The least determined served pair.
  std::vector<PairUncertainty> served;                          ///< Every served pair, in the order of `served_pairs`.
};

/// The active rule: among `served_pairs` (the pairs the task generator can make tasks for), the
/// one of largest spread; ties (exact, e.g. two +inf) go to the fewest demonstrations, then to
/// the smallest pair. kStop when every served spread is < params.tolerance.
/// @throws std::invalid_argument as ComputePairUncertainty, and for an empty or repeated served
///         list or a served pair naming an id not in object_ids.
PairSelectionResult SelectNextPair(const Eigen::MatrixXd& replicas, const std::vector<std::uint32_t>& object_ids,
                                   const std::vector<ObjectPair>& served_pairs,
                                   const std::vector<ObjectPair>& demonstrated, const PairSelectionParams& params = {});

/// The baseline rule: a served pair uniformly at random (one UniformInt draw).
/// @throws std::invalid_argument for an empty list.
ObjectPair SelectRandomPair(const std::vector<ObjectPair>& served_pairs, core::Rng& rng);

}  // namespace pliant::learning
