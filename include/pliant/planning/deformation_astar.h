// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Pareto-weighted lattice A* over grid cell centres (R^3 translation or SE(2)).
///
/// Phillips-Grafflin 2017 (WPI PhD thesis), Algorithm 1 / ICRA 2014: A* on the lattice of cell
/// centres with priority f = (1−p)·(g_len + h) + p·g_def, p ∈ [0, 1] the "Pareto weight",
/// g_len the path length, h the Euclidean distance to the goal and g_def the sum of the state
/// costs (§3.2.2, Eq. 3.1 summed over the body) of every state on the path, start and goal
/// included (deform::PathCostVariant::kPerState, the ICRA 2014 variant). Infeasible states are never
/// entered.
///
/// Units. Lengths inside the objective are measured in cells (one face step = 1), as in the
/// thesis, so p trades cells against summed voxel costs independently of the resolution. The
/// Result reports the length both in cells and in metres (cells × resolution).
///
/// SE(2) metric (our design of the thesis's "yaw difference added into the step length and the
/// heuristic"): a step changes (i, j) by one of the 8 (or 4) neighbour offsets or not at all,
/// and the yaw index by −1, 0 or +1 (not both zero); its length is |Δ(i,j)| + c·|Δk|, with c =
/// yaw_step_length cells per yaw step. The heuristic is |(i,j) − (i,j)_goal| + c·|k − k_goal|:
/// both terms are lower bounds of what any path still has to pay (yaw is bounded to
/// [−max_abs_yaw, max_abs_yaw] and never wraps), and the sum is consistent.
///
/// Exactness. The heuristic is consistent for the (1−p)·length part (Euclidean distance obeys
/// the triangle inequality and every step is at least as long as the distance it covers) and
/// deformation costs are >= 0, so A* with a closed set that is never reopened returns an exact
/// minimiser of (1−p)·length + p·deformation over lattice paths. Duplicates are lazy: a better
/// label pushes a new heap entry, stale entries are skipped when popped.
///
/// Ties (deterministic). Labels are compared lexicographically by (objective, length): among
/// paths of equal objective the shorter one wins. Heap entries are ordered by (f, g_len + h,
/// insertion order), first pushed first popped. With p = 1 the heuristic has zero weight, so
/// the search is a uniform-cost search on deformation with ties broken by length (A* on the
/// length with h); this is the thesis's degenerate case, where paths may wander.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/error.h>
#include <pliant/deform/deformation_cost_model.h>

namespace pliant::planning {

/// Which lattice the search runs on.
enum class LatticeKind {
  kTranslation3,  ///< Cell centres of the environment, fixed orientation (26 or 6 neighbours).
  kSE2,           ///< Cell centres of one z layer × yaw indices (8 or 4 neighbours, ±1 yaw step).
};

/// A lattice state: an environment cell and (SE(2) only) a yaw index, yaw = yaw_index·yaw_step.
struct LatticeState {
  grid::GridIndex cell = grid::GridIndex::Zero();  ///< Environment cell whose centre is the body origin.
  int yaw_index = 0;                               ///< Yaw in steps (always 0 for kTranslation3).

  /// Equality of cell and yaw index.
  bool operator==(const LatticeState& other) const { return cell == other.cell && yaw_index == other.yaw_index; }
  /// Inequality.
  bool operator!=(const LatticeState& other) const { return !(*this == other); }
};

/// Parameters of DeformationAStar.
struct DeformationAStarParams {
  /// p ∈ [0, 1]: weight of deformation against length (cells).
  double pareto_weight = 0.5;
  /// Lattice kind.
  LatticeKind lattice = LatticeKind::kTranslation3;
  /// Neighbours: 26 or 6 (kTranslation3), 8 or 4 (kSE2); 0 = the full set (26 resp. 8).
  int neighbourhood = 0;
  /// Body orientation R_WB used on the kTranslation3 lattice.
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  /// SE(2) yaw step, radians (default π/8).
  double yaw_step = 3.14159265358979323846 / 8.0;
  /// SE(2) yaw limit: yaw indices k with |k·yaw_step| <= max_abs_yaw (default π/2).
  double max_abs_yaw = 3.14159265358979323846 / 2.0;
  /// SE(2) length charged per yaw step, in cells (also used by the heuristic).
  double yaw_step_length = 1.0;
  /// The termination callback is polled every this many expansions.
  int termination_check_interval = 64;
};

/// Outcome of DeformationAStar::Plan.
enum class DeformationAStarStatus {
  kSolved,           ///< An optimal path was found.
  kNoPath,           ///< The feasible part of the lattice reachable from the start misses the goal.
  kStartInfeasible,  ///< The start state is infeasible (or rejected by the pose filter).
  kGoalInfeasible,   ///< The goal state is infeasible (or rejected by the pose filter).
  kTerminated,       ///< The termination callback returned true.
};

/// Result of DeformationAStar::Plan. Path fields are empty unless status == kSolved.
struct DeformationAStarResult {
  DeformationAStarStatus status = DeformationAStarStatus::kNoPath;  ///< Outcome.
  std::vector<LatticeState> path;                  ///< Lattice states, start and goal included.
  std::vector<Eigen::Isometry3d> poses;            ///< Body pose X_WB of every path state.
  double length_cells = 0.0;                       ///< Path length in cells (SE(2): with yaw term).
  double length = 0.0;                             ///< length_cells × resolution, metres.
  double deformation_cost = 0.0;                   ///< Σ state costs over the path, start and goal included.
  double objective = 0.0;                          ///< (1−p)·length_cells + p·deformation_cost.
  std::int64_t expansions = 0;                     ///< States popped and expanded.
  std::int64_t evaluated_states = 0;               ///< States whose cost was evaluated.

  /// status == kSolved.
  bool solved() const { return status == DeformationAStarStatus::kSolved; }
};

/// Optional hooks of DeformationAStar::Plan.
struct DeformationAStarCallbacks {
  /// Polled every termination_check_interval expansions; true stops the search (kTerminated).
  std::function<bool()> should_stop;
  /// Extra admissibility test of a lattice pose (e.g. OMPL state bounds); false = not entered.
  std::function<bool(const Eigen::Isometry3d&)> accept_pose;
};

/// The lattice A* of Algorithm 1. Immutable after construction; Plan() keeps all search data
/// local, so one planner may be used from several threads.
class DeformationAStar final {
 public:
  /// @throws std::invalid_argument for a null model or invalid parameters (naming the value).
  explicit DeformationAStar(std::shared_ptr<const deform::DeformationCostModel> model,
                            const DeformationAStarParams& params = {})
      : model_(std::move(model)), params_(params) {
    PLIANT_THROW_UNLESS(model_ != nullptr, "DeformationAStar: model is null");
    const double p = params_.pareto_weight;
    PLIANT_THROW_UNLESS(p >= 0.0 && p <= 1.0, "DeformationAStar: pareto_weight must be in [0, 1], got " << p);
    PLIANT_THROW_UNLESS(params_.termination_check_interval >= 1,
                        "DeformationAStar: termination_check_interval must be >= 1, got "
                            << params_.termination_check_interval);
    const bool se2 = params_.lattice == LatticeKind::kSE2;
    int n = params_.neighbourhood == 0 ? (se2 ? 8 : 26) : params_.neighbourhood;
    PLIANT_THROW_UNLESS(se2 ? (n == 8 || n == 4) : (n == 26 || n == 6),
                        "DeformationAStar: neighbourhood must be " << (se2 ? "8 or 4 (SE(2))" : "26 or 6 (R^3)")
                                                                   << ", got " << params_.neighbourhood);
    PLIANT_THROW_UNLESS(std::abs(params_.orientation.norm() - 1.0) < 1e-6,
                        "DeformationAStar: orientation must be a unit quaternion, norm " << params_.orientation.norm());
    if (se2) {
      PLIANT_THROW_UNLESS(std::isfinite(params_.yaw_step) && params_.yaw_step > 0.0,
                          "DeformationAStar: yaw_step must be finite and > 0, got " << params_.yaw_step);
      PLIANT_THROW_UNLESS(std::isfinite(params_.max_abs_yaw) && params_.max_abs_yaw >= 0.0,
                          "DeformationAStar: max_abs_yaw must be finite and >= 0, got " << params_.max_abs_yaw);
      PLIANT_THROW_UNLESS(std::isfinite(params_.yaw_step_length) && params_.yaw_step_length >= 0.0,
                          "DeformationAStar: yaw_step_length must be finite and >= 0, got "
                              << params_.yaw_step_length);
      max_yaw_index_ = static_cast<int>(std::floor(params_.max_abs_yaw / params_.yaw_step + 1e-9));
    }
    BuildSteps(se2, n);
  }

  /// Searches from start to goal. @throws std::invalid_argument if start or goal is not a
  /// lattice state (cell outside the grid, yaw index out of range, SE(2) layers differ).
  /// Compiled (src/planning/deformation_astar.cc).
  DeformationAStarResult Plan(const LatticeState& start, const LatticeState& goal,
                              const DeformationAStarCallbacks& callbacks = {}) const;

  /// Body pose X_WB of a lattice state: the cell centre, with the fixed orientation (R^3) or
  /// Rz(yaw_index·yaw_step) about the world z axis (SE(2)).
  Eigen::Isometry3d Pose(const LatticeState& s) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = model_->environment().geometry().CellCenter(s.cell);
    if (params_.lattice == LatticeKind::kSE2) {
      X.linear() = Eigen::AngleAxisd(s.yaw_index * params_.yaw_step, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    } else {
      X.linear() = params_.orientation.normalized().toRotationMatrix();
    }
    return X;
  }

  /// True if `s` lies on the lattice (cell inside the grid, yaw index in range, 0 for R^3).
  bool IsLatticeState(const LatticeState& s) const {
    const int k = params_.lattice == LatticeKind::kSE2 ? max_yaw_index_ : 0;
    return model_->environment().geometry().Contains(s.cell) && std::abs(s.yaw_index) <= k;
  }

  /// Largest yaw index magnitude (0 for R^3).
  int max_yaw_index() const { return max_yaw_index_; }
  /// The cost model.
  const deform::DeformationCostModel& model() const { return *model_; }
  /// Parameters.
  const DeformationAStarParams& params() const { return params_; }

 private:
  struct Step {
    Eigen::Vector3i offset;
    int dyaw;
    double length;  // cells
  };
  struct Node {
    double g_len = INFINITY;
    double g_def = INFINITY;
    std::int64_t parent = -1;
    double cost = 0.0;  // state cost (valid if feasible)
    bool feasible = false;
    bool closed = false;
  };
  struct Entry {
    double f;
    double f_len;
    std::uint64_t sequence;
    std::int64_t id;
    double g_len;
    double g_def;
  };
  struct EntryAfter {  // std::priority_queue pops the greatest: "after" = later in pop order
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.f_len != b.f_len) return a.f_len > b.f_len;
      return a.sequence > b.sequence;
    }
  };

  void BuildSteps(bool se2, int n) {
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
          if (se2) {
            if (dz != 0) continue;
            if (n == 4 && nonzero > 1) continue;
            for (int dk = -1; dk <= 1; ++dk) {
              if (nonzero == 0 && dk == 0) continue;
              if (max_yaw_index_ == 0 && dk != 0) continue;
              steps_.push_back({Eigen::Vector3i(dx, dy, 0), dk,
                                std::sqrt(static_cast<double>(nonzero)) + params_.yaw_step_length * std::abs(dk)});
            }
          } else {
            if (nonzero == 0 || (n == 6 && nonzero > 1)) continue;
            steps_.push_back({Eigen::Vector3i(dx, dy, dz), 0, std::sqrt(static_cast<double>(nonzero))});
          }
        }
      }
    }
  }

  // Heuristic in cells (Euclidean; SE(2) adds the yaw term).
  double Heuristic(const LatticeState& s, const LatticeState& goal) const {
    const Eigen::Vector3d d = (s.cell - goal.cell).cast<double>();
    return d.norm() + params_.yaw_step_length * std::abs(s.yaw_index - goal.yaw_index);
  }

  std::int64_t Id(const LatticeState& s) const {
    const grid::GridGeometry& g = model_->environment().geometry();
    return g.LinearIndex(s.cell) * (2 * max_yaw_index_ + 1) + (s.yaw_index + max_yaw_index_);
  }
  LatticeState StateOf(std::int64_t id) const {
    const std::int64_t yaws = 2 * max_yaw_index_ + 1;
    return {model_->environment().geometry().IndexOf(id / yaws), static_cast<int>(id % yaws) - max_yaw_index_};
  }

  std::shared_ptr<const deform::DeformationCostModel> model_;
  DeformationAStarParams params_;
  int max_yaw_index_ = 0;
  std::vector<Step> steps_;
};

}  // namespace pliant::planning
