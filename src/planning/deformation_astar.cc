// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// DeformationAStar::Plan, the search loop of Algorithm 1 (deformation_astar.h).

#include <pliant/planning/deformation_astar.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>
#include <unordered_map>

namespace pliant::planning {

DeformationAStarResult DeformationAStar::Plan(const LatticeState& start, const LatticeState& goal,
                                              const DeformationAStarCallbacks& callbacks) const {
  const auto describe = [](const LatticeState& s) {
    std::ostringstream out;
    out << "cell (" << s.cell.x() << ", " << s.cell.y() << ", " << s.cell.z() << ") yaw index " << s.yaw_index;
    return out.str();
  };
  PLIANT_THROW_UNLESS(IsLatticeState(start), "DeformationAStar::Plan: start " << describe(start)
                                                                              << " is not on the lattice");
  PLIANT_THROW_UNLESS(IsLatticeState(goal), "DeformationAStar::Plan: goal " << describe(goal)
                                                                            << " is not on the lattice");
  PLIANT_THROW_UNLESS(params_.lattice != LatticeKind::kSE2 || start.cell.z() == goal.cell.z(),
                      "DeformationAStar::Plan: SE(2) start and goal must share the z layer, got "
                          << start.cell.z() << " and " << goal.cell.z());
  const double p = params_.pareto_weight;
  const double q = 1.0 - p;
  DeformationAStarResult result;

  std::unordered_map<std::int64_t, Node> nodes;
  nodes.reserve(1 << 16);
  // Evaluates a state once; returns its node (feasible or not).
  const auto touch = [&](const LatticeState& s, std::int64_t id) -> Node& {
    auto [it, inserted] = nodes.try_emplace(id);
    if (inserted) {
      const Eigen::Isometry3d X = Pose(s);
      ++result.evaluated_states;
      const deform::StateCost c = model_->EvaluateState(X);
      it->second.feasible = c.feasible && std::isfinite(c.cost) && (!callbacks.accept_pose || callbacks.accept_pose(X));
      it->second.cost = c.cost;
    }
    return it->second;
  };

  const std::int64_t start_id = Id(start), goal_id = Id(goal);
  Node& start_node = touch(start, start_id);
  if (!start_node.feasible) {
    result.status = DeformationAStarStatus::kStartInfeasible;
    return result;
  }
  if (!touch(goal, goal_id).feasible) {
    result.status = DeformationAStarStatus::kGoalInfeasible;
    return result;
  }

  std::priority_queue<Entry, std::vector<Entry>, EntryAfter> open;
  std::uint64_t sequence = 0;
  {
    Node& n = nodes[start_id];
    n.g_len = 0.0;
    n.g_def = n.cost;
    const double h = Heuristic(start, goal);
    open.push({q * h + p * n.g_def, h, sequence++, start_id, 0.0, n.g_def});
  }
  const grid::GridGeometry& geometry = model_->environment().geometry();
  bool found = false;
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    Node& node = nodes[top.id];
    if (node.closed || top.g_len != node.g_len || top.g_def != node.g_def) continue;  // stale entry
    if (top.id == goal_id) {
      found = true;
      break;
    }
    node.closed = true;
    ++result.expansions;
    if (callbacks.should_stop && result.expansions % params_.termination_check_interval == 0 &&
        callbacks.should_stop()) {
      result.status = DeformationAStarStatus::kTerminated;
      return result;
    }
    const LatticeState s = StateOf(top.id);
    const double g_len = node.g_len, g_def = node.g_def;
    for (const Step& step : steps_) {
      const LatticeState t{s.cell + step.offset, s.yaw_index + step.dyaw};
      if (!geometry.Contains(t.cell) || std::abs(t.yaw_index) > max_yaw_index_) continue;
      const std::int64_t id = Id(t);
      Node& child = touch(t, id);  // unordered_map references survive rehashing
      if (!child.feasible || child.closed) continue;
      const double len = g_len + step.length;
      const double def = g_def + child.cost;
      const double obj = q * len + p * def;
      const double old_obj = q * child.g_len + p * child.g_def;
      if (std::isfinite(child.g_len) && (obj > old_obj || (obj == old_obj && len >= child.g_len))) continue;
      child.g_len = len;
      child.g_def = def;
      child.parent = top.id;
      const double h = Heuristic(t, goal);
      open.push({q * (len + h) + p * def, len + h, sequence++, id, len, def});
    }
  }
  if (!found) {
    result.status = DeformationAStarStatus::kNoPath;
    return result;
  }
  for (std::int64_t id = goal_id; id != -1; id = nodes[id].parent) result.path.push_back(StateOf(id));
  std::reverse(result.path.begin(), result.path.end());
  const Node& g = nodes[goal_id];
  result.status = DeformationAStarStatus::kSolved;
  result.length_cells = g.g_len;
  result.length = g.g_len * geometry.resolution();
  result.deformation_cost = g.g_def;
  result.objective = q * g.g_len + p * g.g_def;
  result.poses.reserve(result.path.size());
  for (const LatticeState& s : result.path) result.poses.push_back(Pose(s));
  return result;
}

}  // namespace pliant::planning
