// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of articulated_validity_checker.h and articulated_objectives.h.
#include <pliant/ompl_bridge/articulated_validity_checker.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/articulated_objectives.h>
#include <pliant/ompl_bridge/internal/sub_state_costs.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;

namespace {

const ob::SpaceInformation* Checked(const ob::SpaceInformationPtr& si, const char* who) {
  PLIANT_THROW_UNLESS(si != nullptr, who << ": space information is null");
  return si.get();
}

// Largest |p_L| over the body points of link l (0 without a body).
double LinkRadius(const model::ArticulatedCostModel& model, int l) {
  const deform::DeformationCostModel* m = model.link_model(l);
  return m ? m->body().radius() : 0.0;
}

}  // namespace

// ----------------------------------------------------------------------------------------------
ArticulatedStateCost::ArticulatedStateCost(std::shared_ptr<const model::ArticulatedCostModel> model,
                                           const JointStateMap& map)
    : model_(std::move(model)), map_(map) {
  PLIANT_THROW_UNLESS(model_ != nullptr, "ArticulatedStateCost: model is null");
  PLIANT_THROW_UNLESS(map_.num_positions() == model_->tree().num_positions(),
                      "ArticulatedStateCost: the map has " << map_.num_positions() << " coordinates, tree '"
                                                           << model_->tree().name() << "' has "
                                                           << model_->tree().num_positions());
}

deform::StateCost ArticulatedStateCost::Evaluate(const ob::State* state) const {
  model::KinematicData data(model_->tree());
  const Eigen::VectorXd q = map_.ToConfiguration(state);
  model::ForwardKinematics(model_->tree(), q, &data);
  return model_->EvaluateState(data);
}

double ArticulatedStateCost::operator()(const ob::State* state) const {
  const deform::StateCost c = Evaluate(state);
  return c.feasible ? c.cost : std::numeric_limits<double>::infinity();
}

// ----------------------------------------------------------------------------------------------
std::vector<double> JointLeverArms(const model::ArticulatedCostModel& model) {
  const model::KinematicTree& tree = model.tree();
  // reach[l]: upper bound on |o_l − o_a| for every ancestor joint frame o_a (accumulated from
  // the root; differences give the bound below a joint), configuration independent.
  std::vector<double> reach(static_cast<std::size_t>(tree.num_links()), 0.0);
  for (const model::Joint& j : tree.joints()) {  // topological: parent before child
    double travel = 0.0;
    if (j.type == model::JointType::kPrismatic)
      travel = std::abs(j.mimic_multiplier) * std::max(std::abs(j.limits.lower), std::abs(j.limits.upper)) +
               std::abs(j.mimic_offset);
    reach[static_cast<std::size_t>(j.child_link)] =
        reach[static_cast<std::size_t>(j.parent_link)] + j.X_PJ.translation().norm() + travel;
  }
  std::vector<double> arms(static_cast<std::size_t>(tree.num_positions()), 0.0);
  for (const model::Joint& j : tree.joints()) {
    if (j.q_index < 0) continue;
    double r = 1.0;  // prismatic: every point below moves by |Δθ|
    if (j.type != model::JointType::kPrismatic) {
      // Max over links below j of (reach below j's child frame) + link radius.
      r = 0.0;
      std::vector<int> stack{j.child_link};
      const double base = reach[static_cast<std::size_t>(j.child_link)];
      while (!stack.empty()) {
        const int l = stack.back();
        stack.pop_back();
        r = std::max(r, reach[static_cast<std::size_t>(l)] - base + LinkRadius(model, l));
        for (int c : tree.link(l).child_joints) stack.push_back(tree.joint(c).child_link);
      }
    }
    arms[static_cast<std::size_t>(j.q_index)] += std::abs(j.mimic_multiplier) * r;
  }
  return arms;
}

ArticulatedMotionSampler::ArticulatedMotionSampler(const ob::SpaceInformation* si,
                                                   const model::ArticulatedCostModel& model, const JointStateMap& map,
                                                   double resolution)
    : si_(si), map_(map), lever_arms_(JointLeverArms(model)), resolution_(resolution) {
  PLIANT_THROW_UNLESS(si_ != nullptr, "ArticulatedMotionSampler: space information is null");
  map_.CheckCompatible(*si_->getStateSpace());
  PLIANT_THROW_UNLESS(
      std::isfinite(resolution) && resolution >= 0.0,
      "ArticulatedMotionSampler: resolution must be finite and >= 0 (0 = grid resolution), got " << resolution);
  if (resolution_ == 0.0) {
    for (int l = 0; l < model.tree().num_links() && resolution_ == 0.0; ++l)
      if (const deform::DeformationCostModel* m = model.link_model(l))
        resolution_ = m->environment().geometry().resolution();
  }
}

double ArticulatedMotionSampler::DisplacementBound(const ob::State* a, const ob::State* b) const {
  const Eigen::VectorXd qa = map_.ToConfiguration(a), qb = map_.ToConfiguration(b);
  double bound = 0.0;
  for (int k = 0; k < qa.size(); ++k) {
    double d = std::abs(qb[k] - qa[k]);
    if (map_.is_continuous(k)) d = std::min(d, 2.0 * M_PI - d);  // SO(2) takes the shorter arc
    bound += d * lever_arms_[static_cast<std::size_t>(k)];
  }
  return bound;
}

unsigned ArticulatedMotionSampler::SegmentCount(const ob::State* a, const ob::State* b) const {
  const double steps = std::ceil(DisplacementBound(a, b) / resolution_);
  if (!std::isfinite(steps) || steps <= 1.0) return 1u;
  if (steps >= static_cast<double>(kMaxSegments)) return kMaxSegments;
  return static_cast<unsigned>(steps);
}

double ArticulatedMotionSampler::max_lever_arm() const {
  return lever_arms_.empty() ? 0.0 : *std::max_element(lever_arms_.begin(), lever_arms_.end());
}

// ----------------------------------------------------------------------------------------------
ArticulatedValidityChecker::ArticulatedValidityChecker(const ob::SpaceInformationPtr& si, ArticulatedStateCost cost)
    : ArticulatedValidityChecker(si, std::move(cost), nullptr) {}

ArticulatedValidityChecker::ArticulatedValidityChecker(
    const ob::SpaceInformationPtr& si, ArticulatedStateCost cost,
    std::shared_ptr<const collision::ArticulatedCollisionChecker> rigid)
    : StateValidityChecker(si), cost_(std::move(cost)), rigid_(std::move(rigid)) {
  Checked(si, "ArticulatedValidityChecker");
  cost_.map().CheckCompatible(*si->getStateSpace());
  PLIANT_THROW_UNLESS(!rigid_ || rigid_->num_links() == cost_.model().tree().num_links(),
                      "ArticulatedValidityChecker: the rigid checker has " << rigid_->num_links() << " links, tree '"
                                                                           << cost_.model().tree().name() << "' has "
                                                                           << cost_.model().tree().num_links());
}

bool ArticulatedValidityChecker::isValid(const ob::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  const model::KinematicTree& tree = cost_.model().tree();
  model::KinematicData data(tree);
  model::ForwardKinematics(tree, cost_.map().ToConfiguration(state), &data);
  if (rigid_ && rigid_->Collides(data.X_WL)) return false;
  return cost_.model().EvaluateState(data).feasible;
}

ArticulatedMotionValidator::ArticulatedMotionValidator(const ob::SpaceInformationPtr& si,
                                                       const model::ArticulatedCostModel& model,
                                                       const JointStateMap& map, double resolution)
    : SubStateMotionValidator(si,
                              ArticulatedMotionSampler(Checked(si, "ArticulatedMotionValidator"), model, map, resolution)) {}

// ----------------------------------------------------------------------------------------------
ArticulatedIntegralObjective::ArticulatedIntegralObjective(const ob::SpaceInformationPtr& si, ArticulatedStateCost cost,
                                                           double resolution)
    : StateCostIntegralObjective(si, /*enableMotionCostInterpolation=*/true),
      cost_(std::move(cost)),
      sampler_(Checked(si, "ArticulatedIntegralObjective"), cost_.model(), cost_.map(), resolution) {
  description_ = "Articulated Deformation Integral";
}

ob::Cost ArticulatedIntegralObjective::stateCost(const ob::State* s) const { return ob::Cost(cost_(s)); }

ob::Cost ArticulatedIntegralObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const auto c = internal::TrapezoidIntegral(sampler_, s1, s2, si_->distance(s1, s2), cost_);
  return c ? ob::Cost(*c) : infiniteCost();
}

ArticulatedWorkObjective::ArticulatedWorkObjective(const ob::SpaceInformationPtr& si, ArticulatedStateCost cost,
                                                   double path_length_weight, double resolution)
    : MechanicalWorkOptimizationObjective(si, path_length_weight),
      cost_(std::move(cost)),
      sampler_(Checked(si, "ArticulatedWorkObjective"), cost_.model(), cost_.map(), resolution) {
  PLIANT_THROW_UNLESS(
      std::isfinite(path_length_weight) && path_length_weight >= 0.0,
      "ArticulatedWorkObjective: path_length_weight must be finite and >= 0, got " << path_length_weight);
  description_ = "Articulated Deformation Work";
}

ob::Cost ArticulatedWorkObjective::stateCost(const ob::State* s) const { return ob::Cost(cost_(s)); }

ob::Cost ArticulatedWorkObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const auto work = internal::PositiveIncrements(sampler_, s1, s2, cost_);
  return work ? ob::Cost(*work + pathLengthWeight_ * si_->distance(s1, s2)) : infiniteCost();
}

ArticulatedWeightedObjective::ArticulatedWeightedObjective(const ob::SpaceInformationPtr& si, ArticulatedStateCost cost,
                                                           double p, double resolution)
    : OptimizationObjective(si),
      cost_(std::move(cost)),
      sampler_(Checked(si, "ArticulatedWeightedObjective"), cost_.model(), cost_.map(), resolution),
      p_(p) {
  PLIANT_THROW_UNLESS(p >= 0.0 && p <= 1.0, "ArticulatedWeightedObjective: p must be in [0, 1], got " << p);
  description_ = "Articulated Weighted Deformation";
}

ob::Cost ArticulatedWeightedObjective::stateCost(const ob::State* s) const {
  const double c = cost_(s);
  return std::isinf(c) ? infiniteCost() : ob::Cost(p_ * c);
}

ob::Cost ArticulatedWeightedObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const auto d = internal::SumAfterFirst(sampler_, s1, s2, cost_);
  return d ? ob::Cost((1.0 - p_) * si_->distance(s1, s2) + p_ * *d) : infiniteCost();
}

ob::Cost ArticulatedWeightedObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost((1.0 - p_) * si_->distance(s1, s2));
}

}  // namespace pliant::ompl_bridge
