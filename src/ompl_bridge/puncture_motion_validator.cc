// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of puncture_motion_validator.h.
#include <pliant/ompl_bridge/puncture_motion_validator.h>

#include <cmath>
#include <sstream>

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>
#include <pliant/ompl_bridge/puncture_validity_checker.h>

#include "checked_space_information.h"

namespace pliant::ompl_bridge {
namespace ob = ompl::base;
namespace og = ompl::geometric;

void PunctureMotionValidatorParams::Validate() const {
  PLIANT_THROW_UNLESS(std::isfinite(resolution) && resolution >= 0.0,
                      "PunctureMotionValidatorParams: resolution must be finite and >= 0, got " << resolution);
  PLIANT_THROW_UNLESS(store_capacity > 0, "PunctureMotionValidatorParams: store_capacity must be > 0, got 0");
}

// One motion walked: where it failed and why.
struct PunctureMotionValidator::Walk {
  bool valid = true;
  unsigned failed = 0;    // first bad sub-state k (1 .. n)
  unsigned segments = 1;  // n
  ProbeViolation violation = ProbeViolation::kNone;
  bool located = true;  // false: a puncture found only at the end of the motion
};

PunctureMotionValidator::PunctureMotionValidator(const ob::SpaceInformationPtr& si, ProbeModel model,
                                                 PunctureMotionValidatorParams params)
    : MotionValidator(internal::CheckedSpaceInformation(si, "PunctureMotionValidator")),
      model_(std::move(model)),
      params_((params.Validate(), params)),
      sampler_(si.get(), model_.checked(), params_.resolution),
      store_(params_.store_capacity) {
  model_.map().CheckCompatible(*si->getStateSpace());
}

ProbeViolation PunctureMotionValidator::SubStateViolation(const ob::State* state) const {
  // si's checker may be replaced after construction: ask it each time.
  const ob::StateValidityCheckerPtr& checker = si_->getStateValidityChecker();
  if (const auto* probe = dynamic_cast<const PunctureValidityChecker*>(checker.get())) return probe->Violation(state);
  return si_->isValid(state) ? ProbeViolation::kNone : ProbeViolation::kInfeasible;
}

deform::ObjectSurfaces PunctureMotionValidator::StartSurfaces(const ob::State* s1) const {
  if (const SurfaceStore::Surfaces stored = store_.Find(MakeStateKey(*si_->getStateSpace(), s1))) return *stored;
  deform::ObjectSurfaces surfaces = model_.intact();
  model_.Carve(s1, &surfaces);
  return surfaces;
}

PunctureMotionValidator::Walk PunctureMotionValidator::WalkMotion(const ob::State* s1, const ob::State* s2,
                                                                  deform::ObjectSurfaces* surfaces,
                                                                  bool every_sub_state) const {
  Walk walk;
  walk.valid = sampler_.VisitSubStates(s1, s2, [&](unsigned k, unsigned n, const ob::State* s) {
    walk.segments = n;
    if (k == 0) return true;  // s1: assumed valid, already carved
    walk.violation = SubStateViolation(s);
    if (walk.violation == ProbeViolation::kNone) {
      model_.Carve(s, surfaces);
      if (!every_sub_state) return true;
      surfaces->UpdateTopology();
      if (!surfaces->Punctured()) return true;
      walk.violation = ProbeViolation::kPuncture;
    }
    walk.failed = k;
    return false;
  });
  if (walk.valid) {
    surfaces->UpdateTopology();  // copies of the stored surfaces start with a filled cache
    if (!every_sub_state && surfaces->Punctured()) {
      walk = Walk{false, walk.segments, walk.segments, ProbeViolation::kPuncture, false};
    }
  }
  return walk;
}

PunctureMotionValidator::Walk PunctureMotionValidator::LocatedWalk(const ob::State* s1, const ob::State* s2,
                                                                   deform::ObjectSurfaces* surfaces) const {
  const deform::ObjectSurfaces before = *surfaces;
  Walk walk = WalkMotion(s1, s2, surfaces, params_.check_every_sub_state);
  if (walk.located) return walk;
  *surfaces = before;  // the second pass finds the first puncturing sub-state
  return WalkMotion(s1, s2, surfaces, true);
}

bool PunctureMotionValidator::Count(bool valid) const {
  const std::lock_guard<std::mutex> lock(counter_mutex_);
  ++(valid ? valid_ : invalid_);
  return valid;
}

bool PunctureMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  auto surfaces = std::make_shared<deform::ObjectSurfaces>(StartSurfaces(s1));
  const Walk walk = WalkMotion(s1, s2, surfaces.get(), params_.check_every_sub_state);
  if (walk.valid) store_.Insert(MakeStateKey(*si_->getStateSpace(), s2), std::move(surfaces));
  return Count(walk.valid);
}

bool PunctureMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                          std::pair<ob::State*, double>& lastValid) const {
  auto surfaces = std::make_shared<deform::ObjectSurfaces>(StartSurfaces(s1));
  const Walk walk = LocatedWalk(s1, s2, surfaces.get());
  if (walk.valid) {
    store_.Insert(MakeStateKey(*si_->getStateSpace(), s2), std::move(surfaces));
  } else {
    lastValid.second = static_cast<double>(walk.failed - 1) / walk.segments;
    if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
  }
  return Count(walk.valid);
}

PathCheckResult PunctureMotionValidator::CheckPath(const std::vector<const ob::State*>& states) const {
  PathCheckResult result;
  if (states.empty()) return result;
  std::ostringstream reason;
  const ProbeViolation first = SubStateViolation(states.front());
  deform::ObjectSurfaces surfaces = model_.intact();
  if (first != ProbeViolation::kNone) {
    result.valid = false;
    result.violation = first;
    model_.Carve(states.front(), &surfaces);
  } else {
    model_.Carve(states.front(), &surfaces);
    for (std::size_t i = 0; i + 1 < states.size(); ++i) {
      const Walk walk = LocatedWalk(states[i], states[i + 1], &surfaces);
      if (walk.valid) continue;
      result.valid = false;
      result.segment = i;
      result.fraction = static_cast<double>(walk.failed) / walk.segments;
      result.violation = walk.violation;
      break;
    }
    if (result.valid) return result;
  }
  if (result.violation == ProbeViolation::kPuncture) result.punctured_objects = PuncturedObjects(surfaces);
  reason << "segment " << result.segment << " at " << result.fraction << ": ";
  if (result.violation == ProbeViolation::kPuncture) {
    reason << DescribePuncture(result.punctured_objects);
  } else {
    // The checker's own words for the first bad sub-state, when it has them.
    ob::State* bad = si_->allocState();
    if (states.size() == 1 || result.fraction == 0.0)
      si_->copyState(bad, states[result.segment]);
    else
      si_->getStateSpace()->interpolate(states[result.segment], states[result.segment + 1], result.fraction, bad);
    const auto* probe = dynamic_cast<const PunctureValidityChecker*>(si_->getStateValidityChecker().get());
    const std::optional<std::string> why = probe ? probe->InvalidReason(bad) : std::nullopt;
    si_->freeState(bad);
    reason << "a sub-state " << why.value_or(std::string("is invalid (") + ToString(result.violation) + ")");
  }
  result.reason = reason.str();
  return result;
}

PathCheckResult PunctureMotionValidator::CheckPath(const og::PathGeometric& path) const {
  std::vector<const ob::State*> states;
  states.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) states.push_back(path.getState(i));
  return CheckPath(states);
}

SurfaceStore::Surfaces PunctureMotionValidator::StoredSurfaces(const ob::State* state) const {
  return store_.Find(MakeStateKey(*si_->getStateSpace(), state));
}

}  // namespace pliant::ompl_bridge
