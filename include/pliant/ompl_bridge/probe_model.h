// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The probe-insertion task of Phillips-Grafflin 2017, ch. 4 (ISRR 2015; research/algorithms.md
/// §2.1, §2.5) seen through the states of an OMPL rigid-body state space: what the probe goal
/// region, the puncture validity checker and the puncture motion validator share — the cost
/// model, the task's constraints, and the intact object surfaces a probe state carves.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/deform/object_surfaces.h>
#include <pliant/learning/probe_task.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::ompl_bridge {

/// Why a probe state or motion is invalid, cheapest test first.
enum class ProbeViolation {
  kNone,        ///< Valid.
  kBounds,      ///< Outside the state space bounds.
  kInfeasible,  ///< The cost model finds the state infeasible (rigid contact, outside the grid).
  kConstraint,  ///< A task constraint: position bounds, mount sphere or a collision plane.
  kPuncture,    ///< The carved surfaces changed an object's topology (§2.5).
};

/// Lowercase name of a violation ("none", "bounds", "infeasible", "constraint", "puncture").
const char* ToString(ProbeViolation violation);

/// The probe task over a rigid-body state space. A cheap value (shared pointers to immutable
/// objects); thread safe.
///
/// The probe that carves is the deformation model's body (the scenario's `[pliant.body]`), so
/// the points that carve are the points the cost model charges; the task's probe_length,
/// probe_radius and point_spacing describe the same probe (a scenario test checks they agree).
class ProbeModel final {
 public:
  /// @param checked the validity checker's model (may hold exact rigid checks); @param deformation
  ///        the environment whose soft objects are carved and the body that carves them;
  /// @param map state ↔ probe pose; @param task constraints and goal region.
  /// @throws std::invalid_argument for a null deformation model or task, or a `checked` model
  ///         whose configurations are not the map's.
  ProbeModel(StateCostModel checked, std::shared_ptr<const deform::DeformationCostModel> deformation,
             const RigidBodyStateMap& map, std::shared_ptr<const learning::ProbeTask> task);
  /// `checked` = the deformation model as a rigid body.
  ProbeModel(std::shared_ptr<const deform::DeformationCostModel> deformation, const RigidBodyStateMap& map,
             std::shared_ptr<const learning::ProbeTask> task);

  /// Probe pose X_WB of a state.
  Eigen::Isometry3d Pose(const ompl::base::State* state) const { return map_.ToPose(state); }
  /// Carves the probe at `state` into `surfaces`.
  void Carve(const ompl::base::State* state, deform::ObjectSurfaces* surfaces) const;

  /// The first violation of `state` alone: si's bounds, the cost model's feasibility, the task
  /// constraints, and puncture by carving this state alone from the intact surfaces.
  ProbeViolation Check(const ompl::base::SpaceInformation& si, const ompl::base::State* state) const;
  /// Why `state` is invalid, as Check finds it, in words; nullopt if it is valid.
  std::optional<std::string> Explain(const ompl::base::SpaceInformation& si, const ompl::base::State* state) const;

  /// The validity checker's model.
  const StateCostModel& checked() const { return checked_; }
  /// The state map.
  const RigidBodyStateMap& map() const { return map_; }
  /// The task.
  const learning::ProbeTask& task() const { return *task_; }
  /// Shared pointer to the task.
  const std::shared_ptr<const learning::ProbeTask>& task_ptr() const { return task_; }
  /// The deformation model (environment and probe body).
  const deform::DeformationCostModel& deformation() const { return *deformation_; }
  /// The objects before any carving; copy it to start a path.
  const deform::ObjectSurfaces& intact() const { return *intact_; }

 private:
  StateCostModel checked_;
  std::shared_ptr<const deform::DeformationCostModel> deformation_;
  RigidBodyStateMap map_;
  std::shared_ptr<const learning::ProbeTask> task_;
  std::shared_ptr<const deform::ObjectSurfaces> intact_;
};

/// Ids of the punctured objects of `surfaces` (ascending; empty if none is punctured).
std::vector<std::uint32_t> PuncturedObjects(const deform::ObjectSurfaces& surfaces);
/// "punctures object 3" / "punctures objects 3, 5".
std::string DescribePuncture(const std::vector<std::uint32_t>& object_ids);

}  // namespace pliant::ompl_bridge
