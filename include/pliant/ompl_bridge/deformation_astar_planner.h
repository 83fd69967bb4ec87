// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// OMPL planner wrapping the Pareto-weighted lattice A* (planning::DeformationAStar;
/// Phillips-Grafflin 2017, Algorithm 1, f = (1−p)·(g_len + h) + p·g_def).
#pragma once

#include <atomic>
#include <memory>
#include <optional>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/planning/deformation_astar.h>

namespace pliant::ompl_bridge {

/// `ompl::base::Planner` named "DeformationAStar": snaps start and goal to the lattice of
/// environment cell centres (R^3, or SE(2) with yaw steps), runs planning::DeformationAStar
/// polling the termination condition, and adds the path of cell-centre states. An off-centre
/// start (goal) is joined to its cell centre by one extra motion if si->checkMotion accepts it.
///
/// Declared parameters: `pareto_weight` (p, "0.:0.01:1."; unless set, setup() takes it from the
/// problem's WeightedDeformationObjective, so the objective's p and the search's agree), `yaw_step` (SE(2) radians),
/// `neighbourhood` (26 or 6 for R^3, 8 or 4 for SE(2); 0 = the full set). Lattice states must
/// also satisfy the state space bounds. SE(3) spaces are not supported.
///
/// Status: EXACT_SOLUTION when the last path state satisfies the goal (APPROXIMATE_SOLUTION
/// when the goal could not be joined and the goal cell's centre misses the goal region), TIMEOUT when the condition stopped the search,
/// INVALID_START / INVALID_GOAL when an end is off the lattice (more than half a cell from a
/// cell centre, SE(2) plane not at a cell-centre height, yaw beyond the limit) or infeasible,
/// ABORT when no lattice path exists. Each solve() runs a fresh search (the search is one-shot).
class DeformationAStarPlanner final : public ompl::base::Planner {
 public:
  /// @throws std::invalid_argument for a null si or model, an SE(3) map, or a state space the
  ///         map does not fit.
  DeformationAStarPlanner(const ompl::base::SpaceInformationPtr& si,
                          std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map);

  /// Allocator for the planner registry: takes the model and map from si's validity checker.
  /// @throws std::invalid_argument unless si's checker is a DeformationValidityChecker.
  static ompl::base::PlannerPtr Allocate(const ompl::base::SpaceInformationPtr& si);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  /// Takes p from a WeightedDeformationObjective of the problem unless setParetoWeight was called.
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Sets p ∈ [0, 1] (it then wins over the objective's). @throws std::invalid_argument outside [0, 1].
  void setParetoWeight(double p);
  /// p.
  double getParetoWeight() const { return params_.pareto_weight; }
  /// Sets the SE(2) yaw step (radians, > 0). @throws std::invalid_argument otherwise.
  void setYawStep(double yaw_step);
  /// SE(2) yaw step.
  double getYawStep() const { return params_.yaw_step; }
  /// Sets the neighbourhood (26/6 for R^3, 8/4 for SE(2), 0 = full). @throws std::invalid_argument otherwise.
  void setNeighbourhood(int n);
  /// Neighbourhood (0 = full).
  int getNeighbourhood() const { return params_.neighbourhood; }

  /// Lattice state of `state` (nullopt if it is not within half a cell of a lattice state).
  std::optional<planning::LatticeState> Snap(const ompl::base::State* state) const;
  /// Core parameters (the lattice kind follows the map).
  const planning::DeformationAStarParams& core_params() const { return params_; }
  /// Result of the last solve() (default-constructed before the first and after clear()).
  const planning::DeformationAStarResult& last_result() const { return last_result_; }

 private:
  std::shared_ptr<const deform::DeformationCostModel> model_;
  RigidBodyStateMap map_;
  planning::DeformationAStarParams params_;
  planning::DeformationAStarResult last_result_;
  std::shared_ptr<ompl::geometric::PathGeometric> last_path_;
  std::atomic<long long> expansions_{0};
  bool pareto_weight_set_ = false;
};

}  // namespace pliant::ompl_bridge
