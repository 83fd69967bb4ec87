// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL optimization objectives from the deformation cost of Phillips-Grafflin 2017: the state
/// cost c(s) = Σ pair costs (Eq. 3.1, §3.2.2), integrated, as mechanical work for T-RRT, and in
/// the Pareto-weighted form (1 − p)·length + p·deformation of the thesis' A* (§3.2.3, Alg. 1).
/// Written once over the cost-model seam (StateCostModel): rigid bodies and arms alike.
///
/// Every motion is evaluated at the sub-states of MotionSampler (the grid resolution), the same
/// states the DeformationMotionValidator checks. An infeasible state anywhere on a motion gives
/// infiniteCost(), never NaN. All objectives are immutable after construction and their const
/// methods are safe from many threads (scratch states are allocated per call).
#pragma once

#include <memory>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/deform/path_cost.h>
#include <pliant/ompl_bridge/motion_sampler.h>

namespace pliant::ompl_bridge {

namespace internal {
class MotionCostCache;  // internal/motion_cost_cache.h
}  // namespace internal

/// ∫ c(s) ds along each motion, for RRT*, PRM* and other cost-integral planners.
///
/// stateCost(s) = c(s) (infinite if infeasible). motionCost(a, b) = Σ_k ½(c_k + c_{k+1})·d/n
/// over the n steps of MotionSampler, d = si->distance(a, b) (the trapezoid rule of OMPL's
/// StateCostIntegralObjective, at the grid resolution instead of OMPL's segment count).
class DeformationIntegralObjective final : public ompl::base::StateCostIntegralObjective {
 public:
  /// @param resolution sampling step (metres), 0 = grid resolution.
  /// @throws std::invalid_argument for a null si, an incompatible space or a bad resolution.
  DeformationIntegralObjective(const ompl::base::SpaceInformationPtr& si, StateCostModel cost,
                               double resolution = 0.0);
  /// A rigid body: StateCostModel(model, map).
  DeformationIntegralObjective(const ompl::base::SpaceInformationPtr& si,
                               std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map,
                               double resolution = 0.0)
      : DeformationIntegralObjective(si, StateCostModel(std::move(model), map), resolution) {}

  /// c(s), or infiniteCost() if s is infeasible.
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /// Trapezoid integral of c along s1 → s2 (see the class comment).
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;

  /// The sub-state generator.
  const MotionSampler& sampler() const { return sampler_; }

 private:
  MotionSampler sampler_;
  std::shared_ptr<internal::MotionCostCache> cache_;  // motion costs by state values (FMT* asks again and again)
};

/// How DeformationWorkObjective measures the cost it climbs.
enum class WorkScale {
  kLinear,    ///< The state cost c itself (the cost model's units).
  kRelative,  ///< ln(1 + c/u), u = model::SmallestPointCost: unit-free, climbs counted as ratios.
};

/// Mechanical work, the objective stock T-RRT and BiTRRT need.
///
/// With the scaled state cost g(s) (g = c for WorkScale::kLinear, g = ln(1 + c/u) for
/// kRelative): stateCost(s) = g(s), motionCost(a, b) = Σ_k max(g_{k+1} − g_k, 0) + w·si->distance(a, b):
/// the positive increments between consecutive sub-states plus a small length weight w.
///
/// Why not the integral: OMPL 1.5.2's T-RRT transition test treats motionCost(near, new) as
/// the uphill cost increment and accepts only Δ < T·ln 2; an integral is positive on every
/// edge, so every extension looks uphill, the temperature never settles and T-RRT stalls
/// (measured; docs/decisions.md). OMPL's MechanicalWorkOptimizationObjective uses the
/// endpoints only, so a long edge over a ridge would cost nothing; this one interpolates.
/// Why kRelative (Jaillet et al. 2010 normalise T-RRT's cost variations; OMPL does not): one
/// global temperature serves every climb, and with linear costs a step into material that
/// adds hundreds of points costs hundreds of times a point grazing it, so the grazes keep T
/// far below the climb a deep goal needs. Ratios put both within a small factor and do not
/// depend on the cost's unit. BiTRRT, whose goal tree must leave the material, does better with
/// kLinear (docs/decisions.md, "Stock T-RRT on the Panda: relative work").
/// The cost is asymmetric (downhill is free): isSymmetric() is false, so RRT* rewiring does not
/// reuse a → b costs for b → a.
class DeformationWorkObjective final : public ompl::base::MechanicalWorkOptimizationObjective {
 public:
  /// @param path_length_weight w >= 0 (OMPL's default 1e-5); @param resolution as above;
  /// @param scale the scaled state cost g.
  /// @throws std::invalid_argument for a null si, an incompatible space, w < 0 or non-finite,
  ///         a bad resolution or an invalid scale.
  DeformationWorkObjective(const ompl::base::SpaceInformationPtr& si, StateCostModel cost,
                           double path_length_weight = 1e-5, double resolution = 0.0,
                           WorkScale scale = WorkScale::kLinear);
  /// A rigid body: StateCostModel(model, map).
  DeformationWorkObjective(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map,
                           double path_length_weight = 1e-5, double resolution = 0.0,
                           WorkScale scale = WorkScale::kLinear)
      : DeformationWorkObjective(si, StateCostModel(std::move(model), map), path_length_weight, resolution, scale) {}

  /// g(s), or infiniteCost() if s is infeasible.
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /// Interpolated positive increments of g along s1 → s2 plus w·distance.
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// False: uphill and downhill motions cost differently.
  bool isSymmetric() const override { return false; }

  /// The sub-state generator.
  const MotionSampler& sampler() const { return sampler_; }
  /// The scaled state cost.
  WorkScale scale() const { return scale_; }
  /// u of kRelative: model::SmallestPointCost of the cost model, or 1 when that is 0 (every
  /// state then costs 0).
  double cost_unit() const { return cost_unit_; }

 private:
  double Scaled(double c) const;  // g(c); +inf stays +inf

  MotionSampler sampler_;
  std::shared_ptr<internal::MotionCostCache> cache_;  // motion costs by state values (FMT* asks again and again)
  WorkScale scale_;
  double cost_unit_;
};

/// The Pareto-weighted objective (1 − p)·length + p·deformation (thesis §3.2.3).
///
/// stateCost(s) = p·c(s). motionCost(a, b) = (1 − p)·si->distance(a, b) + p·D(a, b), where D is
/// model::CostModel::EvaluatePathCost over the MotionSampler configurations with
/// charge_first_state = false (a's cost was paid by the motion that reached a): kPerState sums
/// the costs of the sub-states after a; kSweptOnce charges each environment cell once per
/// motion. motionCostHeuristic(a, b) = (1 − p)·distance (admissible: D >= 0). The cost is
/// symmetric only for p = 0.
class WeightedDeformationObjective final : public ompl::base::OptimizationObjective {
 public:
  /// @param p Pareto weight in [0, 1]; @param variant path-cost variant; @param resolution as above.
  /// @throws std::invalid_argument for a null si, an incompatible space, p outside [0, 1]
  ///         or a bad resolution.
  WeightedDeformationObjective(const ompl::base::SpaceInformationPtr& si, StateCostModel cost, double p,
                               deform::PathCostVariant variant = deform::PathCostVariant::kPerState,
                               double resolution = 0.0);
  /// A rigid body: StateCostModel(model, map).
  WeightedDeformationObjective(const ompl::base::SpaceInformationPtr& si,
                               std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map,
                               double p, deform::PathCostVariant variant = deform::PathCostVariant::kPerState,
                               double resolution = 0.0)
      : WeightedDeformationObjective(si, StateCostModel(std::move(model), map), p, variant, resolution) {}

  /// p·c(s), or infiniteCost() if s is infeasible.
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /// (1 − p)·distance + p·D(s1, s2) (see the class comment).
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// (1 − p)·distance, a lower bound of motionCost.
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// True only for p = 0 (then the cost is the symmetric path length).
  bool isSymmetric() const override;

  /// Pareto weight p.
  double p() const { return p_; }
  /// Path-cost variant.
  deform::PathCostVariant variant() const { return variant_; }
  /// The sub-state generator.
  const MotionSampler& sampler() const { return sampler_; }

 private:
  MotionSampler sampler_;
  std::shared_ptr<internal::MotionCostCache> cache_;  // motion costs by state values (FMT* asks again and again)
  double p_;
  deform::PathCostVariant variant_;
};

}  // namespace pliant::ompl_bridge
