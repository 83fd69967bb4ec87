// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of probe_model.h.
#include <pliant/ompl_bridge/probe_model.h>

#include <sstream>
#include <utility>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

const char* ToString(ProbeViolation violation) {
  switch (violation) {
    case ProbeViolation::kNone:
      return "none";
    case ProbeViolation::kBounds:
      return "bounds";
    case ProbeViolation::kInfeasible:
      return "infeasible";
    case ProbeViolation::kConstraint:
      return "constraint";
    case ProbeViolation::kPuncture:
      return "puncture";
  }
  return "unknown";
}

ProbeModel::ProbeModel(StateCostModel checked, std::shared_ptr<const deform::DeformationCostModel> deformation,
                       const RigidBodyStateMap& map, std::shared_ptr<const learning::ProbeTask> task)
    : checked_(std::move(checked)), deformation_(std::move(deformation)), map_(map), task_(std::move(task)) {
  PLIANT_THROW_UNLESS(deformation_ != nullptr, "ProbeModel: deformation model is null");
  PLIANT_THROW_UNLESS(task_ != nullptr, "ProbeModel: probe task is null");
  PLIANT_THROW_UNLESS(checked_.map().num_positions() == map_.num_positions(),
                      "ProbeModel: the checked model has " << checked_.map().num_positions()
                                                           << " coordinates, the probe's map " << map_.num_positions());
  // Aliasing pointer: the surfaces keep the deformation model (which owns the grid) alive.
  intact_ = std::make_shared<const deform::ObjectSurfaces>(
      std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>>(deformation_, &deformation_->environment()));
}

ProbeModel::ProbeModel(std::shared_ptr<const deform::DeformationCostModel> deformation, const RigidBodyStateMap& map,
                       std::shared_ptr<const learning::ProbeTask> task)
    : ProbeModel(StateCostModel(deformation, map), deformation, map, std::move(task)) {}

void ProbeModel::Carve(const ob::State* state, deform::ObjectSurfaces* surfaces) const {
  surfaces->Carve(deformation_->body(), Pose(state));
}

ProbeViolation ProbeModel::Check(const ob::SpaceInformation& si, const ob::State* state) const {
  if (!si.satisfiesBounds(state)) return ProbeViolation::kBounds;
  const Eigen::Isometry3d X_WB = Pose(state);
  if (!X_WB.matrix().allFinite() || !checked_.Evaluate(state).feasible) return ProbeViolation::kInfeasible;
  if (!task_->SatisfiesConstraints(X_WB)) return ProbeViolation::kConstraint;
  deform::ObjectSurfaces alone = *intact_;
  alone.Carve(deformation_->body(), X_WB);
  return alone.Punctured() ? ProbeViolation::kPuncture : ProbeViolation::kNone;
}

std::optional<std::string> ProbeModel::Explain(const ob::SpaceInformation& si, const ob::State* state) const {
  const ProbeViolation violation = Check(si, state);
  const Eigen::Isometry3d X_WB = Pose(state);
  std::ostringstream os;
  switch (violation) {
    case ProbeViolation::kNone:
      return std::nullopt;
    case ProbeViolation::kBounds:
      return std::string("is outside the state space bounds");
    case ProbeViolation::kInfeasible:
      os << "is infeasible: the cost model rejects the probe at (" << X_WB.translation().transpose() << ")";
      return os.str();
    case ProbeViolation::kConstraint:
      return "violates the probe task: " + task_->ConstraintViolation(X_WB).value_or("a constraint");
    case ProbeViolation::kPuncture: {
      deform::ObjectSurfaces alone = *intact_;
      alone.Carve(deformation_->body(), X_WB);
      return DescribePuncture(PuncturedObjects(alone));
    }
  }
  return std::string("is invalid");
}

std::vector<std::uint32_t> PuncturedObjects(const deform::ObjectSurfaces& surfaces) {
  std::vector<std::uint32_t> ids;
  for (const deform::ObjectPuncture& object : surfaces.CarvedObjects())
    if (object.punctured()) ids.push_back(object.object_id);
  return ids;
}

std::string DescribePuncture(const std::vector<std::uint32_t>& object_ids) {
  std::ostringstream os;
  os << "punctures object" << (object_ids.size() == 1 ? "" : "s") << ' ';
  for (std::size_t i = 0; i < object_ids.size(); ++i) os << (i > 0 ? ", " : "") << object_ids[i];
  return os.str();
}

}  // namespace pliant::ompl_bridge
