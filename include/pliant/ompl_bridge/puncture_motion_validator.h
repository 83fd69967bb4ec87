// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Path-dependent motion validity of the probe-insertion task (Phillips-Grafflin 2017, ch. 4;
/// research/algorithms.md §2.5 "Integration in the motion validator"): the object surfaces the
/// probe carved are carried from parent to child, so a motion is invalid when, added to what
/// the path before it carved, it cuts through an object (a tunnel or a separated piece).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/geometric/PathGeometric.h>

#include <pliant/ompl_bridge/motion_sampler.h>
#include <pliant/ompl_bridge/probe_model.h>
#include <pliant/ompl_bridge/surface_store.h>

namespace pliant::ompl_bridge {

/// Options of PunctureMotionValidator.
struct PunctureMotionValidatorParams {
  /// Longest point displacement between checked sub-states (metres), 0 = grid resolution (as
  /// DeformationMotionValidator).
  double resolution = 0.0;
  /// Test puncture after every sub-state instead of once at the end of the motion (the thesis'
  /// optional intermediate checks; slower, and only matters for motions that cut through and
  /// then "heal" — which carving, never undone, cannot do — or for locating the puncture).
  bool check_every_sub_state = false;
  /// Largest number of states whose surfaces are kept (SurfaceStore's LRU policy), ≥ 1.
  std::size_t store_capacity = 1u << 14;

  /// @throws std::invalid_argument for a negative or non-finite resolution or capacity 0.
  void Validate() const;
};

/// What CheckPath found.
struct PathCheckResult {
  /// Every state and motion is valid and the path's carving punctures nothing.
  bool valid = true;
  /// First bad segment: the motion states[segment] → states[segment + 1] (0 when the first
  /// state itself is invalid). Meaningless when valid.
  std::size_t segment = 0;
  /// Fraction along that motion of the first bad sub-state (0 = the path's first state).
  double fraction = 0.0;
  /// What failed: kBounds, kInfeasible or kConstraint for a sub-state si's checker rejects
  /// (kInfeasible when the checker is not a PunctureValidityChecker and gives no reason), kPuncture
  /// when the carving up to there punctures.
  ProbeViolation violation = ProbeViolation::kNone;
  /// Objects punctured (violation kPuncture).
  std::vector<std::uint32_t> punctured_objects;
  /// The failure in words ("segment 3 at 0.5: punctures object 2"); empty when valid.
  std::string reason;
};

/// Checks each motion s1 → s2 at the MotionSampler's sub-states (grid-resolution steps):
///
/// 1. start from the surfaces stored for s1 — or, if s1 is unknown (the start, a state of the
///    other tree of a bidirectional planner, an evicted state), from the intact surfaces with s1
///    carved;
/// 2. every sub-state after s1 must be valid with si->isValid (OMPL's contract: s1 is assumed
///    valid) and is carved into the surfaces;
/// 3. puncture is tested once at the end of the motion (or after every sub-state, see params);
/// 4. on success the carved surfaces are stored for s2.
///
/// The store is keyed by StateKey (exact bits; the original's decimal keys collided), bounded and
/// LRU (SurfaceStore). Validity is path dependent and checkMotion has a side effect on the store;
/// planners that rewire (RRT*) or connect two trees (RRT-Connect) check motions whose s1 holds
/// another path's carving, so a final path must be re-checked from scratch: CheckPath.
///
/// Thread safe: the store and the motion counters are guarded by mutexes and each check carves
/// its own copy of the surfaces (pRRT, CForest call checkMotion concurrently).
class PunctureMotionValidator final : public ompl::base::MotionValidator {
 public:
  /// @throws std::invalid_argument for a null si, a state space the model's map does not fit or
  ///         invalid params.
  PunctureMotionValidator(const ompl::base::SpaceInformationPtr& si, ProbeModel model,
                          PunctureMotionValidatorParams params = {});

  /// True iff the motion is valid (steps 1–3); stores s2's surfaces when it is.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// As above; on failure sets lastValid.second to the fraction of the last valid sub-state
  /// (before the first invalid or puncturing one: an end-of-motion puncture is located by a
  /// second pass with per-sub-state tests) and, if lastValid.first is not null, writes that state.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  /// Re-checks a whole path from scratch: the intact surfaces with states[0] carved (states[0]
  /// is checked with si->isValid too), then every motion as checkMotion does, carrying the
  /// surfaces along the path. Neither reads nor writes the store.
  PathCheckResult CheckPath(const std::vector<const ompl::base::State*>& states) const;
  /// CheckPath over the states of `path`.
  PathCheckResult CheckPath(const ompl::geometric::PathGeometric& path) const;

  /// The surfaces stored for `state` (null if unknown).
  SurfaceStore::Surfaces StoredSurfaces(const ompl::base::State* state) const;
  /// Forgets every stored state (a planner's clear()).
  void ClearStore() const { store_.Clear(); }
  /// The store (size, evictions).
  const SurfaceStore& store() const { return store_; }

  /// The probe model.
  const ProbeModel& model() const { return model_; }
  /// The sub-state generator.
  const MotionSampler& sampler() const { return sampler_; }
  /// The params.
  const PunctureMotionValidatorParams& params() const { return params_; }

 private:
  struct Walk;
  Walk WalkMotion(const ompl::base::State* s1, const ompl::base::State* s2, deform::ObjectSurfaces* surfaces,
                  bool every_sub_state) const;
  Walk LocatedWalk(const ompl::base::State* s1, const ompl::base::State* s2, deform::ObjectSurfaces* surfaces) const;
  ProbeViolation SubStateViolation(const ompl::base::State* state) const;
  deform::ObjectSurfaces StartSurfaces(const ompl::base::State* s1) const;
  bool Count(bool valid) const;

  ProbeModel model_;
  PunctureMotionValidatorParams params_;
  MotionSampler sampler_;
  mutable SurfaceStore store_;
  mutable std::mutex counter_mutex_;
};

}  // namespace pliant::ompl_bridge
