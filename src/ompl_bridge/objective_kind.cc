// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of objective_kind.h.
#include <pliant/ompl_bridge/objective_kind.h>

#include <memory>

#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/deformation_objectives.h>

namespace ob = ompl::base;

namespace pliant::ompl_bridge {

ObjectiveKind ParseObjectiveKind(const std::string& name) {
  if (name == "auto") return ObjectiveKind::kAuto;
  if (name == "weighted") return ObjectiveKind::kWeighted;
  if (name == "work") return ObjectiveKind::kWork;
  if (name == "relative_work") return ObjectiveKind::kRelativeWork;
  if (name == "integral") return ObjectiveKind::kIntegral;
  if (name == "length") return ObjectiveKind::kLength;
  if (name == "max min clearance" || name == "max_min_clearance") return ObjectiveKind::kMaxMinClearance;
  if (name == "mechanical work" || name == "mechanical_work") return ObjectiveKind::kMechanicalWork;
  throw ArgumentError("objective must be auto, weighted, work, relative_work, integral, length, max min clearance "
                      "or mechanical work, got '" + name + "'");
}

std::string ToString(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::kAuto: return "auto";
    case ObjectiveKind::kWeighted: return "weighted";
    case ObjectiveKind::kWork: return "work";
    case ObjectiveKind::kRelativeWork:
      return "relative_work";
    case ObjectiveKind::kIntegral: return "integral";
    case ObjectiveKind::kLength: return "length";
    case ObjectiveKind::kMaxMinClearance: return "max_min_clearance";
    case ObjectiveKind::kMechanicalWork: return "mechanical_work";
  }
  return "?";
}

ObjectiveKind ResolveObjective(ObjectiveKind kind, const std::string& planner_name) {
  if (kind != ObjectiveKind::kAuto) return kind;
  // Stock T-RRT climbs into deep material only with ratios; BiTRRT, whose goal tree must leave
  // the material, does worse with them (measured, docs/decisions.md): it keeps the linear work.
  if (planner_name == "trrt") return ObjectiveKind::kRelativeWork;
  const bool trrt_family = planner_name == "bitrrt" || planner_name == "lbtrrt" || planner_name == "gradienttrrt";
  return trrt_family ? ObjectiveKind::kWork : ObjectiveKind::kWeighted;
}

ob::OptimizationObjectivePtr MakeDeformationObjective(ObjectiveKind kind, const ob::SpaceInformationPtr& si,
                                                      const StateCostModel& cost, double p,
                                                      deform::PathCostVariant variant) {
  PLIANT_THROW_UNLESS(p >= 0.0 && p <= 1.0, "Pareto weight p must be in [0, 1], got " << p);
  switch (kind) {
    case ObjectiveKind::kWeighted: return std::make_shared<WeightedDeformationObjective>(si, cost, p, variant);
    case ObjectiveKind::kWork: return std::make_shared<DeformationWorkObjective>(si, cost);
    case ObjectiveKind::kRelativeWork:
      return std::make_shared<DeformationWorkObjective>(si, cost, 1e-5, 0.0, WorkScale::kRelative);
    case ObjectiveKind::kIntegral: return std::make_shared<DeformationIntegralObjective>(si, cost);
    case ObjectiveKind::kLength: return std::make_shared<ob::PathLengthOptimizationObjective>(si);
    case ObjectiveKind::kMaxMinClearance: return std::make_shared<ob::MaximizeMinClearanceObjective>(si);
    case ObjectiveKind::kMechanicalWork: return std::make_shared<ob::MechanicalWorkOptimizationObjective>(si);
    case ObjectiveKind::kAuto: break;
  }
  throw ArgumentError("MakeDeformationObjective: resolve ObjectiveKind::kAuto first (ResolveObjective)");
}

}  // namespace pliant::ompl_bridge
