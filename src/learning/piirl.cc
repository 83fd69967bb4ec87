// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of piirl.h: the objective on cost-to-go differences, standardisation, and the
/// NLopt L-BFGS solve with bounds.
#include <pliant/learning/piirl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <nlopt.h>

#include <pliant/core/error.h>

namespace pliant::learning {
namespace {

// The cost-to-go differences of one demonstration: row i·K + j is Φ_i(τ_j) − Φ_i(τ*), so the
// term of step i is log(1 + Σ_j exp(−wᵀ row)) — the demonstration's own exponent is 0.
struct DifferenceBlock {
  Eigen::MatrixXd rows;      // (T·K) × F
  Eigen::Index samples = 0;  // K
};

// Suffix sums Φ_i = Σ_{t≥i} φ_t of an increments matrix.
Eigen::MatrixXd CostToGo(const Eigen::MatrixXd& increments) {
  Eigen::MatrixXd phi = increments;
  for (Eigen::Index i = phi.rows() - 2; i >= 0; --i) phi.row(i) += phi.row(i + 1);
  return phi;
}

std::vector<DifferenceBlock> BuildDifferences(const std::vector<PiirlDemonstration>& demos,
                                              Eigen::VectorXd* max_abs_cost_to_go) {
  const Eigen::Index num_features = demos.front().demo.cols();
  max_abs_cost_to_go->setZero(num_features);
  std::vector<DifferenceBlock> blocks;
  blocks.reserve(demos.size());
  for (const PiirlDemonstration& d : demos) {
    const Eigen::Index steps = d.demo.rows();
    const auto samples = static_cast<Eigen::Index>(d.samples.size());
    const Eigen::MatrixXd demo_phi = CostToGo(d.demo);
    *max_abs_cost_to_go = max_abs_cost_to_go->cwiseMax(demo_phi.cwiseAbs().colwise().maxCoeff().transpose());
    DifferenceBlock block{Eigen::MatrixXd(steps * samples, num_features), samples};
    for (Eigen::Index j = 0; j < samples; ++j) {
      const Eigen::MatrixXd sample_phi = CostToGo(d.samples[static_cast<std::size_t>(j)]);
      *max_abs_cost_to_go = max_abs_cost_to_go->cwiseMax(sample_phi.cwiseAbs().colwise().maxCoeff().transpose());
      for (Eigen::Index i = 0; i < steps; ++i) block.rows.row(i * samples + j) = sample_phi.row(i) - demo_phi.row(i);
    }
    blocks.push_back(std::move(block));
  }
  return blocks;
}

// The likelihood part Σ_d Σ_i log(1 + Σ_j exp(−wᵀΔ_{d,i,j})) and, if `gradient`, its gradient
// −Σ π_{d,i,j} Δ_{d,i,j} (π the softmax weights of the samples; the demonstration's row is 0).
double NegativeLogLikelihood(const std::vector<DifferenceBlock>& blocks, const Eigen::VectorXd& w,
                             Eigen::VectorXd* gradient) {
  double value = 0.0;
  if (gradient != nullptr) gradient->setZero(w.size());
  Eigen::VectorXd exponents, weights;
  for (const DifferenceBlock& block : blocks) {
    exponents.noalias() = -(block.rows * w);
    weights.resize(exponents.size());
    const Eigen::Index steps = exponents.size() / block.samples;
    for (Eigen::Index i = 0; i < steps; ++i) {
      const auto a = exponents.segment(i * block.samples, block.samples);
      const double shift = std::max(0.0, a.maxCoeff());  // the demonstration's exponent is 0
      auto p = weights.segment(i * block.samples, block.samples);
      p = (a.array() - shift).exp().matrix();
      const double sum = std::exp(-shift) + p.sum();
      value += shift + std::log(sum);
      p /= sum;
    }
    if (gradient != nullptr) gradient->noalias() -= block.rows.transpose() * weights;
  }
  return value;
}

// The solver's problem: standardised, constant columns dropped, unconstrained columns split.
// x (NLopt's variables, all ≥ 0) → v (kept columns' standardised weights): v_c = x[plus_c] − x[minus_c].
struct SolverProblem {
  std::vector<DifferenceBlock> blocks;  // columns: the kept ones, divided by their scales
  std::vector<int> plus;                // per kept column, its x index
  std::vector<int> minus;               // per kept column, its x index for w⁻, or −1
  double l1_weight = 0.0;
  int num_variables = 0;
  int evaluations = 0;

  Eigen::VectorXd ToWeights(const double* x) const {
    Eigen::VectorXd v(static_cast<Eigen::Index>(plus.size()));
    for (std::size_t c = 0; c < plus.size(); ++c)
      v(static_cast<Eigen::Index>(c)) = x[plus[c]] - (minus[c] >= 0 ? x[minus[c]] : 0.0);
    return v;
  }

  // f(x) = NLL(v(x)) + λ·Σx; fills `grad` (may be null) with ∂f/∂x.
  double Evaluate(const double* x, double* grad) {
    ++evaluations;
    const Eigen::VectorXd v = ToWeights(x);
    Eigen::VectorXd g_v;
    double value = NegativeLogLikelihood(blocks, v, grad != nullptr ? &g_v : nullptr);
    for (int k = 0; k < num_variables; ++k) value += l1_weight * x[k];
    if (grad != nullptr) {
      for (std::size_t c = 0; c < plus.size(); ++c) {
        const double g = g_v(static_cast<Eigen::Index>(c));
        grad[plus[c]] = g + l1_weight;
        if (minus[c] >= 0) grad[minus[c]] = -g + l1_weight;
      }
    }
    return value;
  }
};

double NloptObjective(unsigned /*n*/, const double* x, double* grad, void* data) {
  return static_cast<SolverProblem*>(data)->Evaluate(x, grad);
}

// Largest violation of the KKT conditions of min f(x), x ≥ 0: |g_k| where x_k > 0, max(0, −g_k)
// where x_k = 0.
double KktResidual(SolverProblem& problem, const std::vector<double>& x) {
  std::vector<double> grad(x.size());
  problem.Evaluate(x.data(), grad.data());
  double residual = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k)
    residual = std::max(residual, x[k] > 0.0 ? std::abs(grad[k]) : std::max(0.0, -grad[k]));
  return residual;
}

// Owns an nlopt_opt (the C API's handle).
class NloptHandle final {
 public:
  explicit NloptHandle(unsigned n) : opt_(nlopt_create(NLOPT_LD_LBFGS, n)) {}
  ~NloptHandle() { nlopt_destroy(opt_); }
  NloptHandle(const NloptHandle&) = delete;
  NloptHandle& operator=(const NloptHandle&) = delete;
  nlopt_opt get() const { return opt_; }

 private:
  nlopt_opt opt_;
};

double Median(std::vector<double> values) {
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid)));
}

}  // namespace

const char* ToString(PiirlStatus status) {
  switch (status) {
    case PiirlStatus::kConverged:
      return "converged";
    case PiirlStatus::kMaxEvaluations:
      return "max evaluations";
    case PiirlStatus::kRoundoffLimited:
      return "roundoff limited";
    case PiirlStatus::kFailed:
      break;
  }
  return "failed";
}

void ValidatePiirlDemonstrations(const std::vector<PiirlDemonstration>& demos) {
  PLIANT_THROW_UNLESS(!demos.empty(), "PIIRL: no demonstrations");
  const Eigen::Index num_features = demos.front().demo.cols();
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const PiirlDemonstration& demo = demos[d];
    PLIANT_THROW_UNLESS(demo.demo.rows() >= 1 && demo.demo.cols() >= 1,
                        "PIIRL: demonstration " << d << " has an empty feature matrix (" << demo.demo.rows() << " × "
                                                << demo.demo.cols() << ")");
    PLIANT_THROW_UNLESS(demo.demo.cols() == num_features,
                        "PIIRL: demonstration " << d << " has " << demo.demo.cols()
                                                << " feature columns, demonstration 0 has " << num_features);
    PLIANT_THROW_UNLESS(!demo.samples.empty(), "PIIRL: demonstration " << d << " has no samples (K = 0)");
    for (Eigen::Index t = 0; t < demo.demo.rows(); ++t)
      for (Eigen::Index f = 0; f < num_features; ++f)
        PLIANT_THROW_UNLESS(std::isfinite(demo.demo(t, f)), "PIIRL: demonstration "
                                                                << d << " feature (" << t << ", " << f
                                                                << ") is not finite: " << demo.demo(t, f));
    for (std::size_t k = 0; k < demo.samples.size(); ++k) {
      const Eigen::MatrixXd& sample = demo.samples[k];
      PLIANT_THROW_UNLESS(sample.rows() == demo.demo.rows() && sample.cols() == num_features,
                          "PIIRL: demonstration " << d << " sample " << k << " is " << sample.rows() << " × "
                                                  << sample.cols() << ", the demonstration is " << demo.demo.rows()
                                                  << " × " << num_features);
      for (Eigen::Index t = 0; t < sample.rows(); ++t)
        for (Eigen::Index f = 0; f < num_features; ++f)
          PLIANT_THROW_UNLESS(std::isfinite(sample(t, f)), "PIIRL: demonstration "
                                                               << d << " sample " << k << " feature (" << t << ", " << f
                                                               << ") is not finite: " << sample(t, f));
    }
  }
}

PiirlObjectiveValue EvaluatePiirlObjective(const std::vector<PiirlDemonstration>& demos, const Eigen::VectorXd& w,
                                           double l1_weight) {
  ValidatePiirlDemonstrations(demos);
  const Eigen::Index num_features = demos.front().demo.cols();
  PLIANT_THROW_UNLESS(w.size() == num_features,
                      "EvaluatePiirlObjective: w has " << w.size() << " entries, the features " << num_features);
  PLIANT_THROW_UNLESS(w.allFinite(), "EvaluatePiirlObjective: w is not finite");
  PLIANT_THROW_UNLESS(std::isfinite(l1_weight) && l1_weight >= 0.0,
                      "EvaluatePiirlObjective: l1_weight must be finite and >= 0, got " << l1_weight);
  Eigen::VectorXd max_abs;
  const std::vector<DifferenceBlock> blocks = BuildDifferences(demos, &max_abs);
  PiirlObjectiveValue out;
  out.value = NegativeLogLikelihood(blocks, w, &out.gradient) + l1_weight * w.cwiseAbs().sum();
  for (Eigen::Index f = 0; f < num_features; ++f) out.gradient(f) += w(f) < 0.0 ? -l1_weight : l1_weight;
  return out;
}

void PiirlParams::Validate() const {
  PLIANT_THROW_UNLESS(std::isfinite(l1_weight) && l1_weight >= 0.0,
                      "PiirlParams: l1_weight must be finite and >= 0, got " << l1_weight);
  PLIANT_THROW_UNLESS(reference_feature >= 0, "PiirlParams: reference_feature must be >= 0, got " << reference_feature);
  PLIANT_THROW_UNLESS(std::isfinite(tolerance) && tolerance > 0.0,
                      "PiirlParams: tolerance must be finite and > 0, got " << tolerance);
  PLIANT_THROW_UNLESS(max_evaluations >= 1, "PiirlParams: max_evaluations must be >= 1, got " << max_evaluations);
}

PiirlResult SolvePiirl(const std::vector<PiirlDemonstration>& demos, const PiirlParams& params) {
  params.Validate();
  ValidatePiirlDemonstrations(demos);
  const Eigen::Index num_features = demos.front().demo.cols();
  PLIANT_THROW_UNLESS(
      params.nonnegative.empty() || static_cast<Eigen::Index>(params.nonnegative.size()) == num_features,
      "PiirlParams: nonnegative has " << params.nonnegative.size() << " flags, the features " << num_features
                                      << " columns (or give none)");
  PLIANT_THROW_UNLESS(params.reference_feature < num_features, "PiirlParams: reference_feature "
                                                                   << params.reference_feature << " is not a column of "
                                                                   << num_features << " features");

  // Standardisation: the objective sees only cost-to-go differences, so their spread is the scale.
  Eigen::VectorXd max_abs;
  std::vector<DifferenceBlock> full = BuildDifferences(demos, &max_abs);
  PiirlResult result;
  result.feature_scales.setOnes(num_features);
  std::vector<Eigen::Index> kept;
  for (Eigen::Index f = 0; f < num_features; ++f) {
    const double zero = 1e-12 * max_abs(f);  // differences this small are round-off of equal sums
    std::vector<double> spread;
    for (const DifferenceBlock& block : full)
      for (Eigen::Index r = 0; r < block.rows.rows(); ++r)
        if (std::abs(block.rows(r, f)) > zero) spread.push_back(std::abs(block.rows(r, f)));
    if (spread.empty()) {
      result.constant_features.push_back(static_cast<int>(f));
      continue;
    }
    if (params.standardize) result.feature_scales(f) = Median(std::move(spread));
    kept.push_back(f);
  }

  SolverProblem problem;
  problem.l1_weight = params.l1_weight;
  for (DifferenceBlock& block : full) {
    DifferenceBlock reduced{Eigen::MatrixXd(block.rows.rows(), static_cast<Eigen::Index>(kept.size())), block.samples};
    for (std::size_t c = 0; c < kept.size(); ++c)
      reduced.rows.col(static_cast<Eigen::Index>(c)) = block.rows.col(kept[c]) / result.feature_scales(kept[c]);
    problem.blocks.push_back(std::move(reduced));
  }
  full.clear();
  std::vector<double> x;
  for (const Eigen::Index f : kept) {
    const bool constrained = params.nonnegative.empty() || params.nonnegative[static_cast<std::size_t>(f)];
    problem.plus.push_back(problem.num_variables++);
    x.push_back(1.0);  // a unit weight on every standardised column
    problem.minus.push_back(constrained ? -1 : problem.num_variables++);
    if (!constrained) x.push_back(0.0);
  }

  std::ostringstream text;
  if (problem.num_variables == 0) {
    result.status = PiirlStatus::kConverged;
    text << "every feature column is constant: nothing to learn";
    problem.blocks.clear();
  } else {
    NloptHandle opt(static_cast<unsigned>(problem.num_variables));
    nlopt_result code = opt.get() == nullptr ? NLOPT_OUT_OF_MEMORY : NLOPT_SUCCESS;
    if (code > 0) code = nlopt_set_lower_bounds1(opt.get(), 0.0);
    if (code > 0) code = nlopt_set_min_objective(opt.get(), NloptObjective, &problem);
    if (code > 0) code = nlopt_set_ftol_rel(opt.get(), params.tolerance);
    if (code > 0) code = nlopt_set_xtol_rel(opt.get(), params.tolerance);
    if (code > 0) code = nlopt_set_maxeval(opt.get(), params.max_evaluations);
    double value = 0.0;
    if (code > 0) code = nlopt_optimize(opt.get(), x.data(), &value);
    result.kkt_residual = KktResidual(problem, x);
    --problem.evaluations;  // the KKT check is not the solver's
    result.objective = problem.Evaluate(x.data(), nullptr);
    --problem.evaluations;
    const bool kkt_point = result.kkt_residual <= std::sqrt(params.tolerance) * (1.0 + std::abs(result.objective));
    switch (code) {
      case NLOPT_SUCCESS:
      case NLOPT_STOPVAL_REACHED:
      case NLOPT_FTOL_REACHED:
      case NLOPT_XTOL_REACHED:
        result.status = PiirlStatus::kConverged;
        break;
      case NLOPT_MAXEVAL_REACHED:
      case NLOPT_MAXTIME_REACHED:
        result.status = PiirlStatus::kMaxEvaluations;
        break;
      case NLOPT_ROUNDOFF_LIMITED:
        result.status = kkt_point ? PiirlStatus::kConverged : PiirlStatus::kRoundoffLimited;
        break;
      default:
        result.status = PiirlStatus::kFailed;
        break;
    }
    text << "NLopt L-BFGS: " << nlopt_result_to_string(code) << " after " << problem.evaluations
         << " evaluations, KKT residual " << result.kkt_residual;
  }
  result.converged = result.status == PiirlStatus::kConverged;
  result.evaluations = problem.evaluations;

  // Undo the standardisation: wᵀΦ = vᵀ(Φ/s), so w_f = v_f / s_f.
  const Eigen::VectorXd v = problem.num_variables > 0 ? problem.ToWeights(x.data()) : Eigen::VectorXd();
  result.weights.setZero(num_features);
  Eigen::VectorXd standardized = Eigen::VectorXd::Zero(num_features);
  for (std::size_t c = 0; c < kept.size(); ++c) {
    standardized(kept[c]) = v(static_cast<Eigen::Index>(c));
    result.weights(kept[c]) = standardized(kept[c]) / result.feature_scales(kept[c]);
  }
  // The reference decides in the standardised units, where "0" means the same for every column.
  const double l1 = standardized.cwiseAbs().sum();
  const double reference = result.weights(params.reference_feature);
  if (l1 > 0.0 && standardized(params.reference_feature) > 1e-9 * l1) {
    result.normalization = PiirlNormalization::kReference;
    result.normalized_weights = result.weights / reference;
    text << "; normalised by feature " << params.reference_feature;
  } else if (l1 > 0.0) {
    result.normalization = PiirlNormalization::kL1Norm;
    result.normalized_weights = result.weights / result.weights.cwiseAbs().sum();
    text << "; reference feature " << params.reference_feature << " has weight " << reference
         << ", normalised by the L1 norm";
  } else {
    result.normalization = PiirlNormalization::kNone;
    result.normalized_weights.setZero(num_features);
    if (problem.num_variables > 0) text << "; all weights are 0 (l1_weight " << params.l1_weight << " too large?)";
  }
  if (!result.constant_features.empty()) {
    text << "; constant feature columns (weight 0):";
    for (const int f : result.constant_features) text << ' ' << f;
  }
  result.status_text = text.str();
  return result;
}

}  // namespace pliant::learning
