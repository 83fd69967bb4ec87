// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// GradienT-RRT: T-RRT whose new states are first pushed down the C-space cost gradient.
///
/// Phillips-Grafflin 2017 (WPI PhD thesis) §3.2.4: a T-RRT (Jaillet, Cortés, Siméon, IEEE TRO
/// 26(4), 2010) in which a new state that pays for deformation is moved along the gradient of
/// Eq. 3.2 — each contact point's workspace SDF gradient, weighted by its cost, mapped through
/// the point's Jacobian — before the transition test sees it. The thesis gives only this outline
/// (no pseudo-code); every choice below beyond it is ours, and the experiments behind them are in
/// docs/decisions.md:
///
/// Iteration (the loop of OMPL 1.5.2's og::TRRT::solve, plus step 4):
///  1. sample: with probability goal_bias a goal sample (if the space can sample the goal),
///     else a uniform sample;
///  2. nearest tree node q_near (RrtTree, any NearestNeighborIndex);
///  3. steer: q_new = Interpolate(q_near, sample, range / d) when d > range;
///  4. the push, by `push` (GradientPush):
///     - kRejected (the default, the thesis' reading of §3.2.4): nothing here; an extension that
///       passes steps 5–6 but that the transition test (7) refuses, and that pays (c > 0), is
///       pushed down the gradient (Descend(), below) and added if its cost dropped and the
///       motion to it is valid — without a second transition test;
///     - kEvery ([ours], the variant of earlier versions): if c(q_new) > 0 or q_new is invalid
///       (c = +inf) and gradient_steps > 0, Descend() before the checks; a state still invalid
///       after the push is dropped.
///     Either way a state that moved is reconnected to its own nearest node when
///     reconnect_after_push is set (the push may carry it closer to another branch, and a
///     shorter motion is cheaper to check).
///     [ours] An extension toward a goal sample is not pushed unless push_goal_extensions is
///     set: it is T-RRT's greedy step along the line to the goal, which has to cross whatever
///     material lies on it, and the push (mostly back out of that material) would only move it
///     off the line. Pushing the other extensions keeps them at zero cost, so the tree's worst
///     cost and with it T-RRT's cooling stay small, and the goal steps still pass the
///     transition test.
///  5. motion check q_near → q_new; 6. minimum-expansion control on d(q_near, q_new);
///  7. transition test on MotionCost(q_near, q_new) against the tree's best/worst state costs;
///  8. add the node (payload: its state cost); update best/worst; stop at the first node that
///     satisfies the goal (no further optimisation, like T-RRT); otherwise remember the node
///     closest to the goal for an approximate answer (over the tree's life: og::TRRT forgets
///     it between solve() calls).
///
/// Descent (our reading of §3.2.4). Up to gradient_steps iterations, each one cost evaluation:
///  - stop when c = 0 (nothing left to push out of) or the gradient is zero or not finite;
///  - step = −α·g/|g| in the tangent space (α starts at gradient_step, metres/radians; the
///    direction is normalised because the surrogate's magnitude is in cost·metre units and
///    varies by orders of magnitude between one and many contact points);
///  - from a valid state the step is kept iff the cost does not increase (c' <= c: the voxel
///    cost is piecewise constant, so a strict decrease would stop on every plateau the smooth
///    surrogate still descends); otherwise α is halved (backtracking) and the step retried;
///  - from an invalid state there is no merit to compare (c = +inf), so the step is always
///    kept; the push continues from the first valid state as above.
/// The gradient is the one the space provides; for the deformation model it is the gradient of
/// the penetration-energy surrogate (DeformationCostModel::ComputeCostGradient), not of the
/// piecewise-constant state cost itself, hence the cost check after each step.
///
/// Space concept (a class passed by value; the core calls only these members):
/// @code
///   using State = ...;    // copyable value, never mutated once made (a handle is fine)
///   using Tangent = ...;  // Eigen vector: norm(), scalar multiplication
///   State SampleUniform(core::Rng& rng);
///   std::optional<State> SampleGoal(core::Rng& rng);  // nullopt: the goal cannot be sampled
///   double Distance(const State& a, const State& b);  // a metric
///   State Interpolate(const State& from, const State& to, double t);  // t in [0, 1]
///   double StateCost(const State& s);       // >= 0; +inf iff s is invalid
///   Tangent CostGradient(const State& s);   // ∂cost/∂tangent at s (zero if none)
///   State Retract(const State& s, const Tangent& step);  // s ⊕ step
///   bool CheckMotion(const State& a, const State& b);
///   double MotionCost(const State& a, const State& b);  // the T-RRT cost increment, >= 0
///   bool IsGoal(const State& s, double* distance);      // distance to the goal region
/// @endcode
/// Not thread safe; one instance per thread.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <pliant/core/error.h>
#include <pliant/core/random.h>
#include <pliant/planning/rrt_tree.h>
#include <pliant/planning/transition_test.h>

namespace pliant::planning {

/// Parameters of GradientTrrt (T-RRT's as in og::TRRT, plus the descent).
/// Which extensions GradienT-RRT pushes down the cost gradient (see the file comment).
enum class GradientPush {
  kRejected,  ///< Those the transition test refuses (the thesis, §3.2.4). The default.
  kEvery,     ///< Every extension that pays, before any check ([ours]).
};

struct GradientTrrtParams {
  /// Largest steering distance (> 0, finite; og::TRRT's `range`).
  double range = 0.1;
  /// Probability of a goal sample (in [0, 1]).
  double goal_bias = 0.05;
  /// Transition test: init_temperature, temp_change_factor, cost_threshold.
  TransitionTestParams transition;
  /// Minimum-expansion control: frontier_threshold, frontier_node_ratio.
  MinExpansionControlParams expansion;
  /// Largest number of descent steps per new state (>= 0; 0 = plain T-RRT).
  int gradient_steps = 8;
  /// First descent step length in the tangent space (> 0, finite; metres/radians).
  double gradient_step = 0.02;
  /// Reconnect a pushed state to its own nearest node (see the file comment).
  bool reconnect_after_push = true;
  /// Also push the extensions toward goal samples (see the file comment; default off).
  bool push_goal_extensions = false;
  /// Which extensions are pushed.
  GradientPush push = GradientPush::kRejected;
};

/// @throws std::invalid_argument naming the first bad field and its value.
inline void Validate(const GradientTrrtParams& p) {
  PLIANT_THROW_UNLESS(std::isfinite(p.range) && p.range > 0.0,
                      "GradientTrrtParams: range must be finite and > 0, got " << p.range);
  PLIANT_THROW_UNLESS(p.goal_bias >= 0.0 && p.goal_bias <= 1.0,
                      "GradientTrrtParams: goal_bias must be in [0, 1], got " << p.goal_bias);
  Validate(p.transition);
  Validate(p.expansion);
  PLIANT_THROW_UNLESS(p.gradient_steps >= 0, "GradientTrrtParams: gradient_steps must be >= 0, got " << p.gradient_steps);
  PLIANT_THROW_UNLESS(std::isfinite(p.gradient_step) && p.gradient_step > 0.0,
                      "GradientTrrtParams: gradient_step must be finite and > 0, got " << p.gradient_step);
}

/// Counters of a GradientTrrt since construction or Clear().
struct GradientTrrtStats {
  long long iterations = 0;                      ///< Loop iterations (samples drawn).
  long long gradient_pushes = 0;                 ///< New states that were descended.
  long long pushes_to_zero_cost = 0;             ///< Pushes that ended at cost 0.
  long long pushes_to_valid = 0;                 ///< Pushes that started invalid and ended valid.
  long long descent_steps = 0;                   ///< Descent steps kept, over all pushes.
  long long rejected_invalid_after_push = 0;     ///< Pushed states still invalid (dropped).
  long long rejected_by_motion_check = 0;        ///< Motions CheckMotion refused.
  long long rejected_by_expansion_control = 0;   ///< Refinement motions over the ratio.
  long long rejected_by_transition_test = 0;     ///< Motions the transition test refused.
  long long added_after_push = 0;                ///< Refused extensions added once pushed (kRejected).
};

/// Outcome of GradientTrrt::Grow.
template <typename State>
struct GradientTrrtResult {
  bool solved = false;                 ///< The last path state satisfies the goal.
  std::vector<State> path;             ///< Root → goal node, or → the node closest to the goal.
  NodeIndex last_node = kNoParent;     ///< Tree node at the end of `path` (kNoParent if empty).
  double goal_distance = std::numeric_limits<double>::infinity();  ///< IsGoal distance of it.
  GradientTrrtStats stats;             ///< Counters since construction / Clear().
  std::size_t nodes = 0;               ///< Tree size.
  double temperature = 0.0;            ///< Temperature at return.
};

/// One descent (GradientTrrt::Descend).
template <typename State>
struct GradientDescent {
  State state;          ///< Where the push ended.
  double cost = 0.0;    ///< Its state cost (+inf if still invalid).
  int steps_kept = 0;   ///< Steps that moved the state.
  int evaluations = 0;  ///< Cost evaluations spent (<= gradient_steps).
};

/// The GradienT-RRT core over a Space (see the file comment). Grow() may be called again and
/// continues the same tree, temperature and counters, as OMPL's solve() contract asks.
template <typename Space>
class GradientTrrt final {
 public:
  /// Space state type.
  using State = typename Space::State;
  /// Space tangent type.
  using Tangent = typename Space::Tangent;
  /// The tree; the payload is the node's state cost.
  using Tree = RrtTree<State, double>;

  /// @param index nearest-neighbour strategy (null: ClusterNearestNeighbors over Distance).
  /// @throws std::invalid_argument for bad parameters (Validate) or a non-empty index.
  GradientTrrt(Space space, const GradientTrrtParams& params,
               std::unique_ptr<NearestNeighborIndex<State>> index = nullptr)
      : space_(std::move(space)),
        params_((Validate(params), params)),
        tree_(index ? std::move(index) : DefaultIndex()),
        transition_(params_.transition),
        expansion_(params_.expansion) {}

  /// Not copyable or movable (the default index refers to this object's space).
  GradientTrrt(const GradientTrrt&) = delete;
  /// Not copyable or movable.
  GradientTrrt& operator=(const GradientTrrt&) = delete;

  /// Adds a root. Returns false (and adds nothing) if `start` is invalid.
  bool AddStart(const State& start) {
    const double cost = space_.StateCost(start);
    if (std::isinf(cost)) return false;
    if (tree_.empty()) best_cost_ = worst_cost_ = cost;  // og::TRRT keeps them across solves
    const NodeIndex i = tree_.AddRoot(start, cost);
    TrackGoal(i);
    return true;
  }

  /// Grows the tree until a node satisfies the goal or `should_stop()` (polled once per
  /// iteration) returns true. @throws std::invalid_argument if there is no start.
  GradientTrrtResult<State> Grow(const std::function<bool()>& should_stop, core::Rng& rng) {
    PLIANT_THROW_UNLESS(!tree_.empty(), "GradientTrrt::Grow: no start state (AddStart first)");
    while (!solved_node_ && !(should_stop && should_stop())) Iterate(rng);
    GradientTrrtResult<State> result;
    result.solved = solved_node_.has_value();
    result.last_node = solved_node_ ? *solved_node_ : closest_node_;
    result.goal_distance = solved_node_ ? solved_distance_ : closest_distance_;
    if (result.last_node != kNoParent) result.path = tree_.StatesFromRoot(result.last_node);
    result.stats = stats_;
    result.nodes = tree_.size();
    result.temperature = transition_.temperature();
    return result;
  }

  /// Pushes `state` (of cost `cost`) down the cost gradient (see the file comment).
  GradientDescent<State> Descend(State state, double cost) {
    GradientDescent<State> out{std::move(state), cost, 0, 0};
    double alpha = params_.gradient_step;
    Tangent gradient = space_.CostGradient(out.state);
    while (out.evaluations < params_.gradient_steps && out.cost > 0.0) {
      const double norm = gradient.norm();
      if (!(norm > 0.0) || !std::isfinite(norm)) break;
      State next = space_.Retract(out.state, gradient * (-alpha / norm));
      const double next_cost = space_.StateCost(next);
      ++out.evaluations;
      if (std::isinf(out.cost) || next_cost <= out.cost) {
        out.state = std::move(next);
        out.cost = next_cost;
        ++out.steps_kept;
        if (out.cost > 0.0 && out.evaluations < params_.gradient_steps) gradient = space_.CostGradient(out.state);
      } else {
        alpha *= 0.5;
      }
    }
    return out;
  }

  /// Empties the tree and resets temperature, expansion counts, best/worst costs and counters.
  void Clear() {
    tree_.Clear();
    transition_.Reset();
    expansion_.Reset();
    stats_ = GradientTrrtStats{};
    best_cost_ = worst_cost_ = 0.0;
    solved_node_.reset();
    closest_node_ = kNoParent;
    closest_distance_ = solved_distance_ = std::numeric_limits<double>::infinity();
  }

  /// Forgets a found goal node so that Grow() searches again (the tree is kept).
  void ForgetSolution() { solved_node_.reset(); }

  /// The tree.
  const Tree& tree() const { return tree_; }
  /// Parameters.
  const GradientTrrtParams& params() const { return params_; }
  /// Counters since construction / Clear().
  const GradientTrrtStats& stats() const { return stats_; }
  /// Current temperature.
  double temperature() const { return transition_.temperature(); }
  /// Lowest and highest state cost in the tree.
  std::pair<double, double> cost_range() const { return {best_cost_, worst_cost_}; }
  /// The space.
  Space& space() { return space_; }

 private:
  std::unique_ptr<NearestNeighborIndex<State>> DefaultIndex() {
    return std::make_unique<ClusterNearestNeighbors<State>>(
        [this](const State& a, const State& b) { return space_.Distance(a, b); });
  }

  void Iterate(core::Rng& rng) {
    ++stats_.iterations;
    std::optional<State> sample;
    if (params_.goal_bias > 0.0 && rng.Uniform(0.0, 1.0) < params_.goal_bias) sample = space_.SampleGoal(rng);
    const bool goal_sample = sample.has_value();
    if (!sample) sample = space_.SampleUniform(rng);
    NodeIndex near = tree_.Nearest(*sample);
    const State& near_state = tree_.node(near).state;
    const double d = space_.Distance(near_state, *sample);
    State next = d > params_.range ? space_.Interpolate(near_state, *sample, params_.range / d) : *sample;
    double cost = space_.StateCost(next);
    const bool pushable = cost > 0.0 && params_.gradient_steps > 0 && (params_.push_goal_extensions || !goal_sample);
    if (pushable && params_.push == GradientPush::kEvery && !Push(&next, &cost, &near)) return;
    if (!space_.CheckMotion(tree_.node(near).state, next)) {
      ++stats_.rejected_by_motion_check;
      return;
    }
    if (!expansion_.Accept(space_.Distance(tree_.node(near).state, next))) {
      ++stats_.rejected_by_expansion_control;
      return;
    }
    if (!transition_.Accept(space_.MotionCost(tree_.node(near).state, next), best_cost_, worst_cost_)) {
      // The thesis' GradienT-RRT: push the refused extension and keep it if it got cheaper.
      // Each iteration ends in one counted outcome (a node or one rejection counter).
      if (!pushable || params_.push != GradientPush::kRejected) {
        ++stats_.rejected_by_transition_test;
        return;
      }
      const double before = cost;
      if (!Push(&next, &cost, &near)) return;  // counted as rejected_invalid_after_push
      if (!(cost < before)) {
        ++stats_.rejected_by_transition_test;
        return;
      }
      if (!space_.CheckMotion(tree_.node(near).state, next)) {
        ++stats_.rejected_by_motion_check;
        return;
      }
      ++stats_.added_after_push;
    }
    const NodeIndex added = tree_.AddChild(near, std::move(next), cost);
    best_cost_ = std::min(best_cost_, cost);
    worst_cost_ = std::max(worst_cost_, cost);
    TrackGoal(added);
  }

  // Descends *state (of cost *cost) and, if it moved and reconnect_after_push is set, finds its
  // own nearest node. Returns false (counted) if the state is still invalid after the push.
  bool Push(State* state, double* cost, NodeIndex* near) {
    const bool was_invalid = std::isinf(*cost);
    ++stats_.gradient_pushes;
    GradientDescent<State> pushed = Descend(std::move(*state), *cost);
    stats_.descent_steps += pushed.steps_kept;
    *state = std::move(pushed.state);
    *cost = pushed.cost;
    if (std::isinf(*cost)) {
      ++stats_.rejected_invalid_after_push;
      return false;
    }
    if (was_invalid) ++stats_.pushes_to_valid;
    if (*cost == 0.0) ++stats_.pushes_to_zero_cost;
    if (params_.reconnect_after_push && pushed.steps_kept > 0) *near = tree_.Nearest(*state);
    return true;
  }

  void TrackGoal(NodeIndex i) {
    double distance = std::numeric_limits<double>::infinity();
    if (space_.IsGoal(tree_.node(i).state, &distance)) {
      solved_node_ = i;
      solved_distance_ = distance;
    } else if (distance < closest_distance_) {
      closest_distance_ = distance;
      closest_node_ = i;
    }
  }

  Space space_;
  GradientTrrtParams params_;
  Tree tree_;
  TransitionTest transition_;
  MinExpansionControl expansion_;
  GradientTrrtStats stats_;
  double best_cost_ = 0.0;
  double worst_cost_ = 0.0;
  std::optional<NodeIndex> solved_node_;
  double solved_distance_ = std::numeric_limits<double>::infinity();
  NodeIndex closest_node_ = kNoParent;
  double closest_distance_ = std::numeric_limits<double>::infinity();
};

}  // namespace pliant::planning
