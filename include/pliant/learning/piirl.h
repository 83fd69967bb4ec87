// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// PIIRL, path-integral inverse reinforcement learning (Kalakrishnan, Pastor, Righetti & Schaal,
/// ICRA 2013, "Learning objective functions for manipulation"), as Phillips-Grafflin 2017 §4.3
/// uses it to recover object sensitivities from demonstrations (our notes:
/// research/algorithms.md §2.2–2.3; what is confirmed and what is reconstructed: docs/decisions.md
/// "PIIRL").
///
/// **Model.** A trajectory's cost is linear in per-step features φ_t (rows of
/// TrajectoryFeatures::increments): q_t = wᵀφ_t. At time step i, path-integral optimal control
/// makes the trajectories from there on distributed as p(τ) ∝ exp(−wᵀΦ_i(τ)), with the
/// cost-to-go features Φ_i = Σ_{t≥i} φ_t (the temperature is absorbed into w). Each
/// demonstration τ* is assumed locally optimal and the partition function is approximated by K
/// perturbed samples τ_1..τ_K of it (same number of steps). PIIRL minimises the negative
/// log-likelihood of the demonstrations among {τ*, τ_1..τ_K}, summed over demonstrations d and
/// time steps i, plus an L1 penalty:
///
///   f(w) = Σ_d Σ_i [ wᵀΦ_i(τ*_d) + log Σ_{j ∈ {*, 1..K}} exp(−wᵀΦ_i(τ_{d,j})) ] + λ‖w‖₁,
///
/// which is convex (linear minus log-sum-exp of linear). With a rigid probe the weights are
/// (1−p, p·S_1, …, p·S_K) up to a common scale (trajectory_features.h), so sensitivity ratios
/// are weight ratios. The common scale is an inverse temperature that f itself fixes (the L1 term
/// stops it growing without bound when the demonstrations beat every sample); PiirlResult also
/// reports the weights normalised to a reference feature.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace pliant::learning {

/// One demonstration and its perturbed samples, as per-step feature increments (T × F: row t is
/// φ_t, column f a feature, e.g. TrajectoryFeatures::increments). Every sample has the
/// demonstration's T and F; different demonstrations may have different T but share F.
struct PiirlDemonstration {
  Eigen::MatrixXd demo;                  ///< T × F increments of the demonstration.
  std::vector<Eigen::MatrixXd> samples;  ///< K ≥ 1 perturbed samples of it, each T × F.
};

/// Value and gradient of the PIIRL objective at one weight vector.
struct PiirlObjectiveValue {
  double value = 0.0;        ///< f(w), the L1 term included.
  Eigen::VectorXd gradient;  ///< ∇f(w) (F entries); the L1 term contributes λ·sign(w), sign(0) = +1.
};

/// The PIIRL objective f(w) of the file comment and its gradient, on the features as given (no
/// standardisation). The log-sum-exp is evaluated stably (shifted by its largest exponent), so
/// any finite w gives a finite value. The L1 term is λ·Σ|w_f|; on the orthant w ≥ 0 it is the
/// linear λ·Σw_f, and its gradient there is exact (sign(0) = +1 is the derivative from inside).
/// @throws std::invalid_argument for invalid demonstrations (ValidatePiirlDemonstrations), a w
///         whose size is not F or that is not finite, or λ not finite and ≥ 0.
PiirlObjectiveValue EvaluatePiirlObjective(const std::vector<PiirlDemonstration>& demos, const Eigen::VectorXd& w,
                                           double l1_weight);

/// Checks PIIRL's input: at least one demonstration; each with T ≥ 1 rows and F ≥ 1 columns, F
/// the same for all; K ≥ 1 samples, each T × F like its demonstration; every entry finite.
/// @throws std::invalid_argument naming the demonstration index, sample index, row and column.
void ValidatePiirlDemonstrations(const std::vector<PiirlDemonstration>& demos);

/// Options of SolvePiirl.
struct PiirlParams {
  /// λ ≥ 0 of the L1 term, applied to the standardised weights when `standardize` is on (so it is
  /// unit-free). λ > 0 is what bounds the scale when every demonstration beats all its samples.
  double l1_weight = 0.1;
  /// Which feature columns are constrained to w_f ≥ 0: empty = all (sensitivities and the length
  /// weight are costs), else one flag per column. An unconstrained column pays λ|w_f|.
  std::vector<bool> nonnegative;
  /// Column whose normalised weight is 1 (default 0, path length); see PiirlResult.
  int reference_feature = 0;
  /// Divide each column by a robust spread of its cost-to-go differences before solving (and
  /// the weights by it afterwards), so λ and the solver see unit-free, comparable columns.
  bool standardize = true;
  /// Relative change of f (NLopt's ftol_rel) and of w (xtol_rel) at which the solver stops, > 0.
  double tolerance = 1e-10;
  /// Objective evaluations the solver may make (NLopt's maxeval), ≥ 1.
  int max_evaluations = 2000;

  /// @throws std::invalid_argument naming the field and value for λ not finite and ≥ 0, a
  ///         negative reference feature, a tolerance not finite and > 0, or max_evaluations < 1.
  ///         (Sizes against the feature count are checked by SolvePiirl.)
  void Validate() const;
};

/// How SolvePiirl's run ended.
enum class PiirlStatus {
  kConverged,        ///< A stopping tolerance was met (or NLopt hit round-off at a KKT point).
  kMaxEvaluations,   ///< max_evaluations ran out first; the weights are the best found.
  kRoundoffLimited,  ///< NLopt stopped on round-off away from a KKT point; the weights are the best found.
  kFailed,           ///< NLopt reported a failure; the weights are where it stopped.
};

/// "converged", "max evaluations", "roundoff limited" or "failed".
const char* ToString(PiirlStatus status);

/// How PiirlResult::normalized_weights were scaled.
enum class PiirlNormalization {
  kReference,  ///< Divided by the reference feature's weight (> 0): that entry is 1.
  kL1Norm,     ///< The reference weight is 0 (or < 0): divided by ‖w‖₁.
  kNone,       ///< All weights are 0 (λ too large for the data): left as zeros.
};

/// Outcome of SolvePiirl. Weights are in the units of the given features (standardisation
/// undone).
struct PiirlResult {
  Eigen::VectorXd weights;             ///< The minimiser of f (its scale is the inverse temperature).
  Eigen::VectorXd normalized_weights;  ///< `weights` scaled as `normalization` says.
  PiirlNormalization normalization = PiirlNormalization::kNone;  ///< How `normalized_weights` were scaled.
  Eigen::VectorXd feature_scales;      ///< Per column, what it was divided by (1 when not standardised).
  std::vector<int> constant_features;  ///< Columns with no cost-to-go difference anywhere: weight fixed at 0.
  double objective = 0.0;              ///< f at the solution; its L1 term on the standardised weights if standardising.
  double kkt_residual = 0.0;           ///< Largest violation of the optimality conditions (standardised problem).
  int evaluations = 0;                 ///< Objective evaluations made.
  bool converged = false;              ///< status == kConverged.
  PiirlStatus status = PiirlStatus::kFailed;  ///< How the run ended.
  std::string status_text;                    ///< Human-readable detail (NLopt's code, the normalisation used).
};

/// Minimises the PIIRL objective over w with NLopt's bound-constrained L-BFGS: constrained
/// columns have the bound w_f ≥ 0, unconstrained ones are split w_f = w⁺ − w⁻ (both ≥ 0) so the
/// L1 term stays linear and smooth. Non-success of the solver is a returned status, not an
/// exception.
/// @throws std::invalid_argument for invalid demonstrations (ValidatePiirlDemonstrations) or
///         params (PiirlParams::Validate), `nonnegative` of neither size 0 nor F, or
///         reference_feature ≥ F.
PiirlResult SolvePiirl(const std::vector<PiirlDemonstration>& demos, const PiirlParams& params = {});

}  // namespace pliant::learning
