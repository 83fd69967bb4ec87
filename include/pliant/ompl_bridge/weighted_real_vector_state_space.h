// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A bounded R^n whose distance weighs each coordinate: d(a, b) = sqrt(Σ_k (w_k·(b_k − a_k))²),
/// the metric of the reach-weighted joint space (MakeJointStateSpace with weights).
#pragma once

#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace pliant::ompl_bridge {

/// RealVectorStateSpace whose distance is OMPL's Euclidean one in coordinates scaled by w_k,
/// sqrt(Σ_k (w_k·Δq_k)²), with the matching extent sqrt(Σ_k (w_k·(high_k − low_k))²).
/// Interpolation, sampling, bounds and the state layout are RealVectorStateSpace's, so code
/// that reads RealVectorStateSpace states reads these. With w_k the lever arms of
/// model::ArticulatedCostModel, d <= model::CostModel::DisplacementBound = Σ_k w_k·|Δq_k|
/// <= sqrt(n)·d (Cauchy–Schwarz), so a unit of distance moves no body point more than sqrt(n)
/// units of length. OMPL derives its step lengths from getMaximumExtent() (planner ranges, the
/// longest valid segment), so they are lengths in the same unit.
class WeightedRealVectorStateSpace final : public ompl::base::RealVectorStateSpace {
 public:
  /// @throws std::invalid_argument if `weights` is empty or a weight is not finite and > 0
  ///         (naming its index and value).
  explicit WeightedRealVectorStateSpace(std::vector<double> weights);

  /// sqrt(Σ_k (w_k·(b_k − a_k))²).
  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  /// sqrt(Σ_k (w_k·(high_k − low_k))²): the largest distance between two states within the bounds.
  double getMaximumExtent() const override;

  /// The weights, one per coordinate.
  const std::vector<double>& weights() const { return weights_; }

 private:
  std::vector<double> weights_;
};

}  // namespace pliant::ompl_bridge
