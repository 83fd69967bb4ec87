// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Which deformation objective a problem installs, chosen by name (`pliant plan --objective`,
/// `[benchmark] pliant.objective`) and built over the cost-model seam for any robot.
#pragma once

#include <string>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>

#include <pliant/deform/path_cost.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::ompl_bridge {

/// Which optimization objective the problem installs.
enum class ObjectiveKind {
  kAuto,          ///< kRelativeWork for trrt, kWork for bitrrt, lbtrrt, gradienttrrt, kWeighted otherwise.
  kWeighted,      ///< WeightedDeformationObjective: (1−p)·length + p·deformation.
  kWork,          ///< DeformationWorkObjective over the linear cost (T-RRT compatible).
  kRelativeWork,  ///< DeformationWorkObjective over ln(1 + c/u) (WorkScale::kRelative): unit-free climbs.
  kIntegral,      ///< DeformationIntegralObjective (∫ c ds).
  // OMPL.app's `[problem] objective` values: OMPL's stock objectives, blind to deformation.
  kLength,           ///< "length": ompl::base::PathLengthOptimizationObjective.
  kMaxMinClearance,  ///< "max min clearance": MaximizeMinClearanceObjective (the checker's clearance).
  kMechanicalWork,   ///< "mechanical work": MechanicalWorkOptimizationObjective (OMPL's, unit state cost).
};

/// "auto", "weighted", "work", "relative_work", "integral", and OMPL.app's "length", "max min clearance" and
/// "mechanical work" (also with underscores, as OMPL.app's CFGBenchmark spells them).
/// @throws ArgumentError otherwise.
ObjectiveKind ParseObjectiveKind(const std::string& name);
/// Inverse of ParseObjectiveKind.
std::string ToString(ObjectiveKind kind);
/// kAuto resolved for a planner name.
ObjectiveKind ResolveObjective(ObjectiveKind kind, const std::string& planner_name);

/// The objective of a problem.
struct ObjectiveOptions {
  ObjectiveKind objective = ObjectiveKind::kAuto;  ///< Resolved against `planner_name`.
  std::string planner_name;                        ///< Only used to resolve kAuto.
  double p = 0.5;                                  ///< Pareto weight of kWeighted, in [0, 1].
  deform::PathCostVariant variant = deform::PathCostVariant::kSweptOnce;  ///< Deformation term of kWeighted.
};

/// Deformation objective of `kind` (not kAuto) over `cost` (rigid bodies and arms alike).
/// @throws ArgumentError for kAuto or p outside [0, 1].
ompl::base::OptimizationObjectivePtr MakeDeformationObjective(ObjectiveKind kind,
                                                              const ompl::base::SpaceInformationPtr& si,
                                                              const StateCostModel& cost, double p,
                                                              deform::PathCostVariant variant);

}  // namespace pliant::ompl_bridge
