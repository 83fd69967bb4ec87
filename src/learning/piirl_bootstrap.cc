// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of piirl_bootstrap.h.
#include <pliant/learning/piirl_bootstrap.h>

#include <cmath>
#include <limits>

#include <pliant/core/error.h>
#include <pliant/core/random.h>

namespace pliant::learning {
namespace {

void CheckColumns(const PiirlBootstrapResult& bootstrap, int a, int b, const char* who) {
  const Eigen::Index columns = bootstrap.weights.cols();
  PLIANT_THROW_UNLESS(a >= 0 && a < columns, who << ": feature a = " << a << " is not a column of " << columns);
  PLIANT_THROW_UNLESS(b >= 0 && b < columns, who << ": feature b = " << b << " is not a column of " << columns);
}

}  // namespace

PiirlBootstrapResult BootstrapPiirl(const std::vector<PiirlDemonstration>& demos, const PiirlParams& params,
                                    int replicas, std::uint64_t seed) {
  PLIANT_THROW_UNLESS(replicas >= 2, "BootstrapPiirl: replicas must be >= 2, got " << replicas);
  params.Validate();
  ValidatePiirlDemonstrations(demos);  // once here; each replica's SolvePiirl checks its copy again
  const auto n = static_cast<std::int64_t>(demos.size());
  PiirlBootstrapResult out;
  out.weights.resize(replicas, demos.front().demo.cols());
  std::vector<PiirlDemonstration> drawn(demos.size());
  for (int b = 0; b < replicas; ++b) {
    core::Rng rng(core::DeriveSeed(seed, static_cast<std::uint64_t>(b)));
    for (PiirlDemonstration& d : drawn) d = demos[static_cast<std::size_t>(rng.UniformInt(0, n - 1))];
    const PiirlResult result = SolvePiirl(drawn, params);
    out.weights.row(b) = result.normalized_weights.transpose();
    out.status.push_back(result.status);
    out.normalization.push_back(result.normalization);
    if (result.converged) ++out.num_converged;
  }
  out.mean = out.weights.colwise().mean().transpose();
  out.stddev = ((out.weights.rowwise() - out.mean.transpose()).colwise().squaredNorm() / (replicas - 1.0))
                   .cwiseSqrt()
                   .transpose();
  return out;
}

Eigen::VectorXd WeightRatioReplicas(const PiirlBootstrapResult& bootstrap, int a, int b) {
  CheckColumns(bootstrap, a, b, "WeightRatioReplicas");
  return bootstrap.weights.col(a).cwiseQuotient(bootstrap.weights.col(b));
}


}  // namespace pliant::learning
