// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_astar_planner.h.
#include <pliant/ompl_bridge/deformation_astar_planner.h>

#include <cmath>
#include <string>
#include <utility>

#include <ompl/base/Goal.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <pliant/core/error.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/ompl_bridge/deformation_objectives.h>
#include <pliant/ompl_bridge/deformation_validity_checker.h>

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

planning::LatticeKind LatticeOf(const RigidBodyStateMap& map) {
  PLIANT_THROW_UNLESS(map.space() != RigidBodySpace::kSE3,
                      "DeformationAStarPlanner: state space 'se3' is not supported (use r3 or se2)");
  return map.space() == RigidBodySpace::kSE2 ? planning::LatticeKind::kSE2 : planning::LatticeKind::kTranslation3;
}

}  // namespace

DeformationAStarPlanner::DeformationAStarPlanner(const ob::SpaceInformationPtr& si,
                                                 std::shared_ptr<const deform::DeformationCostModel> model,
                                                 const RigidBodyStateMap& map)
    : Planner(si, "DeformationAStar"), model_(std::move(model)), map_(map) {
  PLIANT_THROW_UNLESS(model_ != nullptr, "DeformationAStarPlanner: model is null");
  map_.CheckCompatible(*si->getStateSpace());
  params_.lattice = LatticeOf(map_);
  params_.orientation = map_.fixed_orientation();
  static_cast<void>(planning::DeformationAStar(model_, params_));  // validates the defaults on this model
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = true;
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  declareParam<double>("pareto_weight", this, &DeformationAStarPlanner::setParetoWeight,
                       &DeformationAStarPlanner::getParetoWeight, "0.:0.01:1.");
  declareParam<double>("yaw_step", this, &DeformationAStarPlanner::setYawStep, &DeformationAStarPlanner::getYawStep,
                       "0.01:0.01:1.58");
  declareParam<int>("neighbourhood", this, &DeformationAStarPlanner::setNeighbourhood,
                    &DeformationAStarPlanner::getNeighbourhood, params_.lattice == planning::LatticeKind::kSE2 ? "0,4,8" : "0,6,26");
  addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions_.load()); });
}

ob::PlannerPtr DeformationAStarPlanner::Allocate(const ob::SpaceInformationPtr& si) {
  PLIANT_THROW_UNLESS(si != nullptr, "DeformationAStarPlanner: space information is null");
  const auto checker = std::dynamic_pointer_cast<const DeformationValidityChecker>(si->getStateValidityChecker());
  PLIANT_THROW_UNLESS(checker != nullptr,
                      "DeformationAStarPlanner: the state validity checker of the space information is not a "
                      "pliant::ompl_bridge::DeformationValidityChecker, so there is no deformation cost model; "
                      "construct the planner with (si, model, map) instead");
  // The lattice applies to one rigid body on the grid (not to arms, nor to hybrid FCL checks).
  const auto* rigid = dynamic_cast<const model::RigidBodyCostModel*>(&checker->cost().model());
  const auto* map = dynamic_cast<const RigidBodyStateMap*>(&checker->cost().map());
  PLIANT_THROW_UNLESS(rigid != nullptr && map != nullptr,
                      "DeformationAStarPlanner: the lattice A* plans one rigid body on the grid; the validity "
                      "checker's cost model is not a model::RigidBodyCostModel over a RigidBodyStateMap");
  return std::make_shared<DeformationAStarPlanner>(si, rigid->model_ptr(), *map);
}

void DeformationAStarPlanner::setParetoWeight(double p) {
  PLIANT_THROW_UNLESS(p >= 0.0 && p <= 1.0, "DeformationAStarPlanner: pareto_weight must be in [0, 1], got " << p);
  params_.pareto_weight = p;
  pareto_weight_set_ = true;
}

void DeformationAStarPlanner::setup() {
  Planner::setup();
  // The weighted objective's p is the problem's p; a pareto_weight set on the planner wins.
  if (pareto_weight_set_ || !pdef_ || !pdef_->hasOptimizationObjective()) return;
  if (const auto* weighted =
          dynamic_cast<const WeightedDeformationObjective*>(pdef_->getOptimizationObjective().get()))
    params_.pareto_weight = weighted->p();
}

void DeformationAStarPlanner::setYawStep(double yaw_step) {
  PLIANT_THROW_UNLESS(std::isfinite(yaw_step) && yaw_step > 0.0,
                      "DeformationAStarPlanner: yaw_step must be finite and > 0, got " << yaw_step);
  params_.yaw_step = yaw_step;
}

void DeformationAStarPlanner::setNeighbourhood(int n) {
  const bool se2 = params_.lattice == planning::LatticeKind::kSE2;
  PLIANT_THROW_UNLESS(n == 0 || (se2 ? (n == 8 || n == 4) : (n == 26 || n == 6)),
                      "DeformationAStarPlanner: neighbourhood must be " << (se2 ? "0, 8 or 4 (se2)" : "0, 26 or 6 (r3)")
                                                                        << ", got " << n);
  params_.neighbourhood = n;
}

std::optional<planning::LatticeState> DeformationAStarPlanner::Snap(const ob::State* state) const {
  const planning::DeformationAStar core(model_, params_);
  const Eigen::Isometry3d X = map_.ToPose(state);
  const std::optional<grid::GridIndex> cell = model_->environment().geometry().WorldToIndex(X.translation());
  if (!cell) return std::nullopt;
  planning::LatticeState s{*cell, 0};
  if (params_.lattice == planning::LatticeKind::kSE2) {
    const double yaw = state->as<ob::SE2StateSpace::StateType>()->getYaw();
    s.yaw_index = static_cast<int>(std::lround(yaw / params_.yaw_step));
    if (!core.IsLatticeState(s)) return std::nullopt;
  }
  // The lattice pose must be representable in the space (SE(2): plane at a cell-centre height).
  ob::State* scratch = si_->allocState();
  map_.FromPose(core.Pose(s), scratch);
  const Eigen::Isometry3d back = map_.ToPose(scratch);
  si_->freeState(scratch);
  const double tolerance = 1e-9 * model_->environment().geometry().resolution();
  if (!back.isApprox(core.Pose(s), 1e-12) ||
      (back.translation() - core.Pose(s).translation()).cwiseAbs().maxCoeff() > tolerance) {
    return std::nullopt;
  }
  return s;
}

ob::PlannerStatus DeformationAStarPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  const ob::State* start = pis_.nextStart();
  if (start == nullptr) {
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  const ob::State* goal = pis_.nextGoal(ptc);
  if (goal == nullptr) {
    OMPL_ERROR("%s: no valid goal state", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }
  const std::optional<planning::LatticeState> s = Snap(start), g = Snap(goal);
  if (!s) {
    OMPL_ERROR("%s: the start is not within half a cell of a lattice state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  if (!g) {
    OMPL_ERROR("%s: the goal is not within half a cell of a lattice state", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }
  const planning::DeformationAStar core(model_, params_);
  ob::State* scratch = si_->allocState();
  planning::DeformationAStarCallbacks callbacks;
  callbacks.should_stop = [&ptc] { return static_cast<bool>(ptc); };
  callbacks.accept_pose = [&](const Eigen::Isometry3d& X) {
    map_.FromPose(X, scratch);
    return si_->satisfiesBounds(scratch);
  };
  last_result_ = core.Plan(*s, *g, callbacks);
  si_->freeState(scratch);
  expansions_ = last_result_.expansions;
  using Status = planning::DeformationAStarStatus;
  switch (last_result_.status) {
    case Status::kStartInfeasible:
      OMPL_ERROR("%s: the start cell is infeasible", getName().c_str());
      return ob::PlannerStatus::INVALID_START;
    case Status::kGoalInfeasible:
      OMPL_ERROR("%s: the goal cell is infeasible", getName().c_str());
      return ob::PlannerStatus::INVALID_GOAL;
    case Status::kTerminated:
      return ob::PlannerStatus::TIMEOUT;
    case Status::kNoPath:
      OMPL_WARN("%s: no lattice path exists (%lld expansions)", getName().c_str(),
                static_cast<long long>(last_result_.expansions));
      return ob::PlannerStatus::ABORT;
    case Status::kSolved:
      break;
  }
  // Cell-centre states; the exact start and goal are joined when they are off-centre (and the
  // joining motion is valid), so the path runs from the start to the goal.
  last_path_ = std::make_shared<og::PathGeometric>(si_);
  ob::State* state = si_->allocState();
  for (const Eigen::Isometry3d& X : last_result_.poses) {
    map_.FromPose(X, state);
    last_path_->append(state);
  }
  si_->freeState(state);
  constexpr double kSame = 1e-12;
  if (si_->distance(start, last_path_->getState(0)) > kSame) {
    if (!si_->checkMotion(start, last_path_->getState(0))) {
      OMPL_ERROR("%s: the motion from the start to its cell centre is invalid", getName().c_str());
      last_path_.reset();
      return ob::PlannerStatus::INVALID_START;
    }
    og::PathGeometric joined(si_, start);
    joined.append(*last_path_);
    *last_path_ = joined;
  }
  const ob::State* last = last_path_->getState(last_path_->getStateCount() - 1);
  if (si_->distance(last, goal) > kSame && si_->checkMotion(last, goal)) last_path_->append(goal);
  double distance = 0.0;
  const bool satisfied = pdef_->getGoal()->isSatisfied(last_path_->getState(last_path_->getStateCount() - 1), &distance);
  pdef_->addSolutionPath(last_path_, !satisfied, satisfied ? 0.0 : distance, getName());
  return satisfied ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

void DeformationAStarPlanner::clear() {
  Planner::clear();
  last_result_ = planning::DeformationAStarResult{};
  last_path_.reset();
  expansions_ = 0;
}

void DeformationAStarPlanner::getPlannerData(ob::PlannerData& data) const {
  Planner::getPlannerData(data);
  if (!last_path_ || last_path_->getStateCount() == 0) return;
  const std::size_t n = last_path_->getStateCount();
  data.addStartVertex(ob::PlannerDataVertex(last_path_->getState(0)));
  for (std::size_t i = 1; i < n; ++i) {
    const ob::PlannerDataVertex v(last_path_->getState(i));
    if (i + 1 == n) data.addGoalVertex(v);
    data.addEdge(ob::PlannerDataVertex(last_path_->getState(i - 1)), v);
  }
}

}  // namespace pliant::ompl_bridge
