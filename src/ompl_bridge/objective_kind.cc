// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of objective_kind.h.
#include <pliant/ompl_bridge/objective_kind.h>

#include <memory>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/deformation_objectives.h>

namespace ob = ompl::base;

namespace pliant::ompl_bridge {

ObjectiveKind ParseObjectiveKind(const std::string& name) {
  if (name == "auto") return ObjectiveKind::kAuto;
  if (name == "weighted") return ObjectiveKind::kWeighted;
  if (name == "work") return ObjectiveKind::kWork;
  if (name == "integral") return ObjectiveKind::kIntegral;
  throw ArgumentError("objective must be auto, weighted, work or integral, got '" + name + "'");
}

std::string ToString(ObjectiveKind kind) {
  switch (kind) {
    case ObjectiveKind::kAuto: return "auto";
    case ObjectiveKind::kWeighted: return "weighted";
    case ObjectiveKind::kWork: return "work";
    case ObjectiveKind::kIntegral: return "integral";
  }
  return "?";
}

ObjectiveKind ResolveObjective(ObjectiveKind kind, const std::string& planner_name) {
  if (kind != ObjectiveKind::kAuto) return kind;
  const bool trrt_family = planner_name == "trrt" || planner_name == "bitrrt" || planner_name == "lbtrrt" ||
                           planner_name == "gradienttrrt";
  return trrt_family ? ObjectiveKind::kWork : ObjectiveKind::kWeighted;
}

ob::OptimizationObjectivePtr MakeDeformationObjective(ObjectiveKind kind, const ob::SpaceInformationPtr& si,
                                                      const StateCostModel& cost, double p,
                                                      deform::PathCostVariant variant) {
  PLIANT_THROW_UNLESS(p >= 0.0 && p <= 1.0, "Pareto weight p must be in [0, 1], got " << p);
  switch (kind) {
    case ObjectiveKind::kWeighted: return std::make_shared<WeightedDeformationObjective>(si, cost, p, variant);
    case ObjectiveKind::kWork: return std::make_shared<DeformationWorkObjective>(si, cost);
    case ObjectiveKind::kIntegral: return std::make_shared<DeformationIntegralObjective>(si, cost);
    case ObjectiveKind::kAuto: break;
  }
  throw ArgumentError("MakeDeformationObjective: resolve ObjectiveKind::kAuto first (ResolveObjective)");
}

}  // namespace pliant::ompl_bridge
