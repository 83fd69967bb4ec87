// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The Pareto sweep of the lattice A*: one exact weighted-sum optimum per Pareto weight p, the
/// path classes of the results and their (length, deformation) Pareto front.
///
/// Phillips-Grafflin 2017 (WPI PhD thesis), chapter 3, Figures 3.5/3.6 (ICRA 2014): Algorithm 1
/// is run for a list of p ∈ [0, 1] on one scene; each run minimises
/// J_p = (1−p)·length + p·deformation (lengths in cells, deformation = Σ state costs). Path
/// classes are defined in passage_map.h.
///
/// What the sweep guarantees (DeformationAStar returns an exact minimiser of J_p):
/// - weighted optimality: J_p(run p) <= J_p(run q) for every pair of runs;
/// - hence monotonicity: for p < q, length(p) <= length(q) and deformation(p) >= deformation(q)
///   (add the two optimality inequalities; holds for any exact minimisers, ties included);
/// - every run with 0 < p < 1 is Pareto-optimal among lattice paths, so it is on the front of
///   the sweep. The run at p = 0 (deformation ignored) and at p = 1 (length ignored; ties go to
///   the shorter path) can be weakly dominated.
/// The front is computed from the results, not assumed: a solved run is on the front unless
/// another solved run is no worse in both and better in one (values within 1e-9 relative count
/// as equal).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <pliant/core/error.h>
#include <pliant/planning/deformation_astar.h>
#include <pliant/planning/passage_map.h>

namespace pliant::planning {

/// Parameters of RunParetoSweep.
struct ParetoSweepParams {
  /// The weights p, in the order they are run (each in [0, 1]; duplicates allowed).
  std::vector<double> pareto_weights;
  /// A* parameters; pareto_weight is replaced by each p.
  DeformationAStarParams astar;
  /// Hooks passed to every Plan (e.g. a pose filter for the planning volume).
  DeformationAStarCallbacks callbacks;
  /// Connectivity of the material components that form obstacles (passage_map.h).
  grid::Connectivity obstacle_connectivity = grid::Connectivity::kFace;
};

/// One run of the sweep.
struct ParetoSweepRun {
  double p = 0.0;                  ///< Pareto weight.
  DeformationAStarResult result;   ///< The A* result (path, length, deformation, objective, counts).
  double time_s = 0.0;             ///< Wall-clock time of Plan, seconds.
  int path_class = -1;             ///< Index into ParetoSweepResult::classes; −1 if not solved.
  std::vector<Passage> passages;   ///< The path's obstacle visits (empty if not solved).
  bool on_front = false;           ///< Solved and not dominated by another solved run.
};

/// A path class of the sweep (passage_map.h).
struct ParetoPathClass {
  PathClassKey key;                  ///< (obstacle, region) visits.
  std::string signature;             ///< PassageMap::Signature(key).
  std::vector<std::size_t> runs;     ///< Runs of this class, in sweep order.
  double min_p = 0.0;                ///< Smallest p of the class's runs.
  double max_p = 0.0;                ///< Largest p of the class's runs.
};

/// Result of RunParetoSweep.
struct ParetoSweepResult {
  std::vector<ParetoSweepRun> runs;        ///< One per weight, in the order given.
  std::vector<ParetoPathClass> classes;    ///< In order of first appearance in the sweep.
  std::vector<std::size_t> front;          ///< Runs on the front, by length then p.
  std::shared_ptr<const PassageMap> passages;  ///< Obstacles and regions of the environment.
  double total_time_s = 0.0;               ///< Σ run times.
  std::int64_t total_expansions = 0;       ///< Σ expansions.
  std::int64_t total_evaluated_states = 0; ///< Σ evaluated states.
};

/// True if (la, da) dominates (lb, db): no worse in both, better in one (1e-9 relative ties).
inline bool ParetoDominates(double la, double da, double lb, double db) {
  const auto less = [](double a, double b) { return a < b - 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); };
  const auto less_equal = [&](double a, double b) { return !less(b, a); };
  return less_equal(la, lb) && less_equal(da, db) && (less(la, lb) || less(da, db));
}

/// Marks run.on_front and fills result.front (see the file comment).
inline void ComputeParetoFront(ParetoSweepResult* result) {
  PLIANT_THROW_UNLESS(result != nullptr, "ComputeParetoFront: result is null");
  std::vector<ParetoSweepRun>& runs = result->runs;
  result->front.clear();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].on_front = runs[i].result.solved();
    for (std::size_t j = 0; j < runs.size() && runs[i].on_front; ++j) {
      if (j == i || !runs[j].result.solved()) continue;
      if (ParetoDominates(runs[j].result.length_cells, runs[j].result.deformation_cost, runs[i].result.length_cells,
                          runs[i].result.deformation_cost))
        runs[i].on_front = false;
    }
    if (runs[i].on_front) result->front.push_back(i);
  }
  std::stable_sort(result->front.begin(), result->front.end(), [&](std::size_t a, std::size_t b) {
    const double la = runs[a].result.length_cells, lb = runs[b].result.length_cells;
    return la != lb ? la < lb : runs[a].p < runs[b].p;
  });
}

/// Runs DeformationAStar for every weight in params.pareto_weights from start to goal, then
/// classifies the paths and computes the front.
/// @throws std::invalid_argument for a null model, an empty weight list, a weight outside
///         [0, 1], invalid A* parameters, or start/goal off the lattice (as DeformationAStar).
inline ParetoSweepResult RunParetoSweep(std::shared_ptr<const deform::DeformationCostModel> model,
                                        const LatticeState& start, const LatticeState& goal,
                                        const ParetoSweepParams& params) {
  PLIANT_THROW_UNLESS(model != nullptr, "RunParetoSweep: model is null");
  PLIANT_THROW_UNLESS(!params.pareto_weights.empty(), "RunParetoSweep: pareto_weights is empty");
  for (double p : params.pareto_weights)
    PLIANT_THROW_UNLESS(p >= 0.0 && p <= 1.0, "RunParetoSweep: Pareto weight " << p << " is outside [0, 1]");
  ParetoSweepResult result;
  result.passages = std::make_shared<const PassageMap>(model->environment(), params.obstacle_connectivity);
  std::map<PathClassKey, std::size_t> class_of_key;
  for (double p : params.pareto_weights) {
    DeformationAStarParams astar_params = params.astar;
    astar_params.pareto_weight = p;
    const DeformationAStar astar(model, astar_params);
    ParetoSweepRun run;
    run.p = p;
    const auto t0 = std::chrono::steady_clock::now();
    run.result = astar.Plan(start, goal, params.callbacks);
    run.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.total_time_s += run.time_s;
    result.total_expansions += run.result.expansions;
    result.total_evaluated_states += run.result.evaluated_states;
    if (run.result.solved()) {
      std::vector<double> costs;
      costs.reserve(run.result.poses.size());
      for (const Eigen::Isometry3d& X : run.result.poses) costs.push_back(model->EvaluateState(X).cost);
      run.passages = result.passages->Classify(run.result.path, costs);
      PathClassKey key = PassageMap::Key(run.passages);
      auto [it, inserted] = class_of_key.try_emplace(key, result.classes.size());
      if (inserted) {
        ParetoPathClass c;
        c.signature = PassageMap::Signature(key);
        c.key = std::move(key);
        c.min_p = c.max_p = p;
        result.classes.push_back(std::move(c));
      }
      ParetoPathClass& c = result.classes[it->second];
      c.runs.push_back(result.runs.size());
      c.min_p = std::min(c.min_p, p);
      c.max_p = std::max(c.max_p, p);
      run.path_class = static_cast<int>(it->second);
    }
    result.runs.push_back(std::move(run));
  }
  ComputeParetoFront(&result);
  return result;
}

}  // namespace pliant::planning
