// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of path_report.h.
#include <pliant/ompl_bridge/path_report.h>

#include <algorithm>
#include <limits>

#include <pliant/ompl_bridge/motion_sampler.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pliant::ompl_bridge {

PathReport EvaluatePath(const ob::SpaceInformationPtr& si, const StateCostModel& checked, const StateCostModel& cost,
                        const og::PathGeometric& path) {
  PathReport report;
  report.states = path.getStateCount();
  report.length = path.length();
  const MotionSampler sampler(si.get(), cost);
  std::vector<double> steps;  // steps[k]: length of the sub-step that ends at configurations[k + 1]
  for (std::size_t i = 0; i + 1 < report.states; ++i) {
    std::vector<Eigen::VectorXd> motion = sampler.Configurations(path.getState(i), path.getState(i + 1));
    const double step = si->distance(path.getState(i), path.getState(i + 1)) / static_cast<double>(motion.size() - 1);
    steps.insert(steps.end(), motion.size() - 1, step);
    report.configurations.insert(report.configurations.end(), motion.begin() + (i == 0 ? 0 : 1), motion.end());
  }
  if (report.states == 1) report.configurations.push_back(cost.Configuration(path.getState(0)));
  for (std::size_t i = 0; i < report.states; ++i) {
    report.feasible = report.feasible && si->satisfiesBounds(path.getState(i));
    const deform::StateCost c = cost.model().EvaluateState(cost.Configuration(path.getState(i)));
    report.feasible = report.feasible && c.feasible;
    report.path_state_cost += c.feasible ? c.cost : 0.0;
  }
  double previous = 0.0;
  for (std::size_t k = 0; k < report.configurations.size(); ++k) {
    const Eigen::VectorXd& q = report.configurations[k];
    report.feasible = report.feasible && checked.model().IsFeasible(q);
    const deform::StateCost c = cost.model().EvaluateState(q);
    if (c.feasible) report.max_state_cost = std::max(report.max_state_cost, c.cost);
    // The integral objective's trapezoid rule over the same sub-states (DeformationIntegralObjective).
    const double value = c.feasible ? c.cost : std::numeric_limits<double>::infinity();
    if (k > 0) report.integral_cost += 0.5 * (previous + value) * steps[k - 1];
    previous = value;
  }
  const deform::PathCost swept = cost.model().EvaluatePathCost(report.configurations, deform::PathCostVariant::kSweptOnce);
  const deform::PathCost per_state =
      cost.model().EvaluatePathCost(report.configurations, deform::PathCostVariant::kPerState);
  report.feasible = report.feasible && swept.feasible && per_state.feasible;
  report.deformation_cost = swept.cost;
  report.deformation_cost_per_state = per_state.cost;
  return report;
}

}  // namespace pliant::ompl_bridge
