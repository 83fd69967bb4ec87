// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Uncertainty of PIIRL's weights by the bootstrap over demonstrations (Efron 1979; our choice for
/// the "uncertainty per object" the active demonstration generator of Phillips-Grafflin 2017
/// §4.4 needs, research/algorithms.md §2.4): resample the demonstrations with replacement, solve
/// each replica, and read the spread of the normalised weights and of their ratios.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <pliant/learning/piirl.h>

namespace pliant::learning {

/// The replicas of BootstrapPiirl.
struct PiirlBootstrapResult {
  Eigen::MatrixXd weights;          ///< B × F: row b the normalised weights of replica b.
  Eigen::VectorXd mean;             ///< Per feature, the mean over replicas.
  Eigen::VectorXd stddev;           ///< Per feature, the sample standard deviation over replicas.
  std::vector<PiirlStatus> status;  ///< Per replica, how its solve ended.
  /// Per replica, how its row was normalised. Rows normalised by ‖w‖₁ (the reference weight was
  /// 0 in that replica) are on another scale than the others, which inflates `stddev`; ratios
  /// (WeightRatioReplicas, pair_selection.h's MeasureLogRatioSpread) are scale-free and unaffected.
  std::vector<PiirlNormalization> normalization;
  int num_converged = 0;  ///< Replicas whose solve converged.
};

/// Solves `replicas` PIIRL problems, each on N demonstrations drawn with replacement from the N
/// given ones (replica b draws with core::Rng(core::DeriveSeed(seed, b)), so a replica's draw
/// does not depend on the others). Every replica counts, converged or not (see `status`).
/// @throws std::invalid_argument for invalid demonstrations or params (SolvePiirl's checks) or
///         replicas < 2.
PiirlBootstrapResult BootstrapPiirl(const std::vector<PiirlDemonstration>& demos, const PiirlParams& params,
                                    int replicas, std::uint64_t seed);

/// Per replica, the ratio w_a / w_b of normalised weights (+inf or NaN where w_b = 0).
/// @throws std::invalid_argument for a or b not a column of `bootstrap.weights`.
Eigen::VectorXd WeightRatioReplicas(const PiirlBootstrapResult& bootstrap, int a, int b);


}  // namespace pliant::learning
