// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of weighted_real_vector_state_space.h.
#include <pliant/ompl_bridge/weighted_real_vector_state_space.h>

#include <cmath>
#include <utility>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

namespace {

const std::vector<double>& CheckedWeights(const std::vector<double>& weights) {
  PLIANT_THROW_UNLESS(!weights.empty(), "WeightedRealVectorStateSpace: weights is empty");
  for (std::size_t k = 0; k < weights.size(); ++k)
    PLIANT_THROW_UNLESS(std::isfinite(weights[k]) && weights[k] > 0.0, "WeightedRealVectorStateSpace: weights["
                                                                           << k << "] must be finite and > 0, got "
                                                                           << weights[k]);
  return weights;
}

}  // namespace

WeightedRealVectorStateSpace::WeightedRealVectorStateSpace(std::vector<double> weights)
    : ob::RealVectorStateSpace(static_cast<unsigned>(CheckedWeights(weights).size())), weights_(std::move(weights)) {}

double WeightedRealVectorStateSpace::distance(const ob::State* a, const ob::State* b) const {
  const double* va = a->as<StateType>()->values;
  const double* vb = b->as<StateType>()->values;
  double d = 0.0;
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    const double x = weights_[k] * (vb[k] - va[k]);
    d += x * x;
  }
  return std::sqrt(d);
}

double WeightedRealVectorStateSpace::getMaximumExtent() const {
  double e = 0.0;
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    const double x = weights_[k] * (bounds_.high[k] - bounds_.low[k]);
    e += x * x;
  }
  return std::sqrt(e);
}

}  // namespace pliant::ompl_bridge
