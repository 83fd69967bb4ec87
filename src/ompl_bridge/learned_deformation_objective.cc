// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of learned_deformation_objective.h.
#include <pliant/ompl_bridge/learned_deformation_objective.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>
#include <pliant/deform/object_sensitivities.h>
#include <pliant/deform/path_cost.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/ompl_bridge/internal/motion_cost_cache.h>

#include "checked_space_information.h"

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

const model::RigidBodyCostModel& RigidBodyOf(const StateCostModel& cost) {
  const auto* rigid = dynamic_cast<const model::RigidBodyCostModel*>(&cost.model());
  PLIANT_THROW_UNLESS(rigid != nullptr,
                      "LearnedDeformationObjective: the cost model must be a rigid body's (model::RigidBodyCostModel)");
  const deform::PointBody& body = rigid->model().body();
  for (int i = 0; i < body.size(); ++i)
    PLIANT_THROW_UNLESS(!body.material(i).is_material() || body.material(i).is_rigid(),
                        "LearnedDeformationObjective: body point "
                            << i << " has deformability " << body.material(i).deformability
                            << "; the learned cost is linear in S only for a rigid body (every material point D 0)");
  return *rigid;
}

void CheckEnsemble(const SensitivityEnsemble& e) {
  PLIANT_THROW_UNLESS(e.replicas.rows() > 0 && e.replicas.cols() > 0,
                      "LearnedDeformationObjective: the ensemble is empty (" << e.replicas.rows() << " replicas × "
                                                                             << e.replicas.cols() << " objects)");
  PLIANT_THROW_UNLESS(static_cast<Eigen::Index>(e.object_ids.size()) == e.replicas.cols(),
                      "LearnedDeformationObjective: " << e.object_ids.size() << " object ids for " << e.replicas.cols()
                                                      << " ensemble columns");
  PLIANT_THROW_UNLESS(std::set<std::uint32_t>(e.object_ids.begin(), e.object_ids.end()).size() == e.object_ids.size(),
                      "LearnedDeformationObjective: the ensemble's object ids are not distinct");
  for (Eigen::Index b = 0; b < e.replicas.rows(); ++b)
    for (Eigen::Index k = 0; k < e.replicas.cols(); ++k) {
      const double s = e.replicas(b, k);
      PLIANT_THROW_UNLESS(!std::isnan(s) && s >= 0.0, "LearnedDeformationObjective: sensitivity of object "
                                                          << e.object_ids[static_cast<std::size_t>(k)] << " in replica "
                                                          << b << " must be >= 0 (or +inf), got " << s);
    }
}

// The environment with every ensemble object at S 1 (WithObjectSensitivities names unknown ids).
std::shared_ptr<const deform::DeformationCostModel> CountingModel(const model::RigidBodyCostModel& rigid,
                                                                  const SensitivityEnsemble& e) {
  std::map<std::uint32_t, double> ones;
  for (const std::uint32_t id : e.object_ids) ones[id] = 1.0;
  const deform::DeformationCostModel& m = rigid.model();
  try {
    return std::make_shared<const deform::DeformationCostModel>(
        std::make_shared<const grid::VoxelGrid<deform::DeformationVoxel>>(
            deform::WithObjectSensitivities(m.environment(), ones)),
        std::make_shared<const deform::PointBody>(m.body()), m.params());
  } catch (const std::invalid_argument& error) {
    throw ArgumentError(std::string("LearnedDeformationObjective: ensemble: ") + error.what());
  }
}

std::string DescribeObjective(const LearnedDeformationObjectiveParams& params, Eigen::Index replicas) {
  std::ostringstream d;
  d << "Learned Deformation (p " << params.p << ", " << replicas << " replicas, ";
  switch (params.risk) {
    case SensitivityRisk::kMean:
      d << "mean)";
      break;
    case SensitivityRisk::kWorstCase:
      d << "worst case)";
      break;
    case SensitivityRisk::kCvar:
      d << "CVaR " << params.cvar_alpha << ")";
      break;
  }
  return d.str();
}

}  // namespace

LearnedDeformationObjective::LearnedDeformationObjective(const ob::SpaceInformationPtr& si, StateCostModel cost,
                                                         SensitivityEnsemble ensemble,
                                                         const LearnedDeformationObjectiveParams& params)
    : OptimizationObjective(si),
      sampler_(internal::CheckedSpaceInformation(si, "LearnedDeformationObjective").get(), std::move(cost),
               params.resolution),
      ensemble_(std::move(ensemble)),
      params_(params),
      rigid_(&RigidBodyOf(sampler_.cost())) {
  PLIANT_THROW_UNLESS(params.p >= 0.0 && params.p <= 1.0,
                      "LearnedDeformationObjective: p must be in [0, 1], got " << params.p);
  PLIANT_THROW_UNLESS(params.risk == SensitivityRisk::kMean || params.risk == SensitivityRisk::kWorstCase ||
                          params.risk == SensitivityRisk::kCvar,
                      "LearnedDeformationObjective: invalid risk " << static_cast<int>(params.risk));
  PLIANT_THROW_UNLESS(params.cvar_alpha > 0.0 && params.cvar_alpha <= 1.0,
                      "LearnedDeformationObjective: cvar_alpha must be in (0, 1], got " << params.cvar_alpha);
  CheckEnsemble(ensemble_);
  counting_ = CountingModel(*rigid_, ensemble_);
  mean_ = ensemble_.replicas.colwise().mean();
  cache_ = std::make_shared<internal::MotionCostCache>(si->getStateSpace());
  description_ = DescribeObjective(params_, ensemble_.replicas.rows());
}

LearnedDeformationObjective::LearnedDeformationObjective(const ob::SpaceInformationPtr& si,
                                                         std::shared_ptr<const deform::DeformationCostModel> model,
                                                         const RigidBodyStateMap& map, SensitivityEnsemble ensemble,
                                                         const LearnedDeformationObjectiveParams& params)
    : LearnedDeformationObjective(si, StateCostModel(std::move(model), map), std::move(ensemble), params) {}

LearnedDeformationObjective::~LearnedDeformationObjective() = default;

LearnedMotionCharges LearnedDeformationObjective::ChargesOf(const std::vector<Eigen::Isometry3d>& poses,
                                                            bool charge_first_state) const {
  const deform::SweptObjectCounts counted = deform::CountSweptObjects(*counting_, poses, charge_first_state);
  LearnedMotionCharges charges;
  charges.counts = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ensemble_.object_ids.size()));
  if (!counted.feasible) {
    charges.feasible = false;
    return charges;
  }
  // Every ensemble charge cost 1 in the counting grid: the rest of the cost is the other objects'.
  double ensemble_charges = 0.0;
  for (std::size_t i = 0; i < counted.object_ids.size(); ++i) {
    const auto it = std::find(ensemble_.object_ids.begin(), ensemble_.object_ids.end(), counted.object_ids[i]);
    if (it == ensemble_.object_ids.end()) continue;
    const auto n = static_cast<double>(counted.counts[i]);
    charges.counts[it - ensemble_.object_ids.begin()] = n;
    ensemble_charges += n;
  }
  charges.fixed_cost = std::max(0.0, counted.cost - ensemble_charges);
  return charges;
}

LearnedMotionCharges LearnedDeformationObjective::Charges(const ob::State* s1, const ob::State* s2) const {
  std::vector<Eigen::Isometry3d> poses;
  sampler_.VisitSubStates(s1, s2, [&](unsigned k, unsigned n, const ob::State* s) {
    if (k == 0) poses.reserve(n + 1);
    poses.push_back(rigid_->ToPose(sampler_.cost().Configuration(s)));
    return true;
  });
  return ChargesOf(poses, /*charge_first_state=*/false);
}

Eigen::VectorXd LearnedDeformationObjective::ReplicaDeformation(const LearnedMotionCharges& charges) const {
  const Eigen::Index replicas = ensemble_.replicas.rows();
  if (!charges.feasible) return Eigen::VectorXd::Constant(replicas, kUnbounded);
  Eigen::VectorXd c = Eigen::VectorXd::Constant(replicas, charges.fixed_cost);
  // Only the objects charged: an S of +inf times a count of 0 must add 0, not NaN.
  for (Eigen::Index k = 0; k < charges.counts.size(); ++k)
    if (charges.counts[k] > 0.0) c += charges.counts[k] * ensemble_.replicas.col(k);
  return c;
}

double LearnedDeformationObjective::Risk(const LearnedMotionCharges& charges) const {
  if (!charges.feasible) return kUnbounded;
  switch (params_.risk) {
    case SensitivityRisk::kMean: {
      double c = charges.fixed_cost;
      for (Eigen::Index k = 0; k < charges.counts.size(); ++k)
        if (charges.counts[k] > 0.0) c += charges.counts[k] * mean_[k];
      return c;
    }
    case SensitivityRisk::kWorstCase:
      return ReplicaDeformation(charges).maxCoeff();
    case SensitivityRisk::kCvar: {
      Eigen::VectorXd c = ReplicaDeformation(charges);
      const auto tail = std::max<Eigen::Index>(
          1, std::min<Eigen::Index>(c.size(), static_cast<Eigen::Index>(std::ceil(
                                                  params_.cvar_alpha * static_cast<double>(c.size()) - 1e-9))));
      std::nth_element(c.data(), c.data() + (c.size() - tail), c.data() + c.size());
      return c.tail(tail).mean();
    }
  }
  return kUnbounded;
}

ob::Cost LearnedDeformationObjective::stateCost(const ob::State* s) const {
  const double c = Risk(ChargesOf({rigid_->ToPose(sampler_.cost().Configuration(s))}, /*charge_first_state=*/true));
  return std::isinf(c) ? infiniteCost() : ob::Cost(params_.p * c);
}

ob::Cost LearnedDeformationObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(cache_->Get(s1, s2, [&] {
    const double c = Risk(Charges(s1, s2));
    if (std::isinf(c)) return infiniteCost().value();
    return (1.0 - params_.p) * si_->distance(s1, s2) + params_.p * c;
  }));
}

Eigen::VectorXd LearnedDeformationObjective::ReplicaMotionCosts(const ob::State* s1, const ob::State* s2) const {
  const Eigen::VectorXd c = ReplicaDeformation(Charges(s1, s2));
  const double length = (1.0 - params_.p) * si_->distance(s1, s2);
  Eigen::VectorXd out(c.size());
  for (Eigen::Index b = 0; b < c.size(); ++b) out[b] = std::isinf(c[b]) ? kUnbounded : length + params_.p * c[b];
  return out;
}

ob::Cost LearnedDeformationObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost((1.0 - params_.p) * si_->distance(s1, s2));
}

bool LearnedDeformationObjective::isSymmetric() const {
  return params_.p == 0.0 && OptimizationObjective::isSymmetric();
}

}  // namespace pliant::ompl_bridge
