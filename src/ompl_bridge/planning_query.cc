// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of planning_query.h.
#include <pliant/ompl_bridge/planning_query.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/deformation_motion_validator.h>
#include <pliant/ompl_bridge/deformation_validity_checker.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pliant::ompl_bridge {
namespace {

// OMPL.app's CFGBenchmark::allocValidStateSampler, by name. @throws ArgumentError for another name.
ob::ValidStateSamplerAllocator ValidStateSamplerAllocator(const PlanningQuery& query) {
  const std::string& kind = query.valid_state_sampler;
  if (kind == "uniform")
    return [](const ob::SpaceInformation* si) { return std::make_shared<ob::UniformValidStateSampler>(si); };
  if (kind == "gaussian")
    return [](const ob::SpaceInformation* si) { return std::make_shared<ob::GaussianValidStateSampler>(si); };
  if (kind == "obstacle_based")
    return [](const ob::SpaceInformation* si) { return std::make_shared<ob::ObstacleBasedValidStateSampler>(si); };
  if (kind == "max_clearance")
    return [](const ob::SpaceInformation* si) { return std::make_shared<ob::MaximizeClearanceValidStateSampler>(si); };
  if (kind == "bridge_test")
    return [](const ob::SpaceInformation* si) { return std::make_shared<ob::BridgeTestValidStateSampler>(si); };
  throw ArgumentError(query.name + ": sampler = " + kind +
                      ": unknown (uniform, gaussian, obstacle_based, max_clearance or bridge_test)");
}

}  // namespace

std::shared_ptr<og::SimpleSetup> MakeSimpleSetup(const PlanningQuery& query, const ObjectiveOptions& options) {
  PLIANT_THROW_UNLESS(query.space != nullptr, query.name << ": MakeSimpleSetup: null state space");
  PLIANT_THROW_UNLESS(options.p >= 0.0 && options.p <= 1.0,
                      query.name << ": Pareto weight p must be in [0, 1], got " << options.p);
  auto setup = std::make_shared<og::SimpleSetup>(query.space);
  const ob::SpaceInformationPtr& si = setup->getSpaceInformation();
  for (const auto& [key, value] : query.space_params) {
    PLIANT_THROW_UNLESS(si->params().hasParam(key),
                        query.name << ": " << key << " = " << value << ": not a parameter of OMPL's SpaceInformation");
    PLIANT_THROW_UNLESS(si->params().setParam(key, value),
                        query.name << ": " << key << " = " << value << ": OMPL rejected the value");
  }
  if (!query.valid_state_sampler.empty()) si->setValidStateSamplerAllocator(ValidStateSamplerAllocator(query));
  setup->setStateValidityChecker(std::make_shared<DeformationValidityChecker>(si, query.checked));
  si->setMotionValidator(std::make_shared<DeformationMotionValidator>(si, query.checked));

  ob::ScopedState<> start(query.space), goal(query.space);
  const std::pair<const Eigen::VectorXd*, const std::string*> ends[2] = {{&query.start, &query.start_name},
                                                                         {&query.goal, &query.goal_name}};
  ob::State* states[2] = {start.get(), goal.get()};
  for (int i = 0; i < 2; ++i) {
    const Eigen::VectorXd& q = *ends[i].first;
    const std::string& what = *ends[i].second;
    PLIANT_THROW_UNLESS(q.size() == query.checked.model().num_positions(),
                        query.name << ": " << what << " has " << q.size() << " coordinates, expected "
                                   << query.checked.model().num_positions());
    query.checked.map().FromConfiguration(q, states[i]);
    if (!query.check_start_and_goal) continue;
    PLIANT_THROW_UNLESS(si->satisfiesBounds(states[i]), query.name << ": " << what << " lies outside "
                                                                   << query.bounds_name);
    if (!query.checked.model().IsFeasible(q)) {
      throw ArgumentError(query.name + ": " + what + " " +
                          (query.explain_invalid ? query.explain_invalid(q) : std::string("is infeasible")));
    }
  }
  setup->setStartAndGoalStates(start, goal, query.threshold);
  setup->setOptimizationObjective(MakeDeformationObjective(ResolveObjective(options.objective, options.planner_name),
                                                           si, query.cost, options.p, options.variant));
  return setup;
}

}  // namespace pliant::ompl_bridge
