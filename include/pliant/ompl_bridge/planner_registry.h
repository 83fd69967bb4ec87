// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Planner names → OMPL planner allocators, with string parameters applied and checked
/// (OMPL's own ParamSet skips unknown names and throws std::runtime_error on bad doubles).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

namespace pliant::ompl_bridge {

/// Maps lowercase planner names ("trrt", "rrtstar", …) to allocators. A value type: copy the
/// Default() registry and Register() your own planners on the copy. Allocate() is const and
/// may be called from several threads once registration is done.
class PlannerRegistry final {
 public:
  /// An empty registry.
  PlannerRegistry() = default;

  /// The stock OMPL geometric planners: trrt, bitrrt, lbtrrt, rrtstar, informedrrtstar,
  /// sorrtstar, rrtsharp, rrtxstatic, prmstar, prm, lazyprm, lazyprmstar, rrtconnect, rrt,
  /// lazyrrt, est, biest, projest, kpiece, bkpiece, lbkpiece, sbl, stride, pdst, fmt, bfmt,
  /// bitstar, abitstar, aitstar, sst, spars, spars2, prrt, psbl, cforest; plus aps and pliant's
  /// deformationastar, gradienttrrt and probeinsertion (ProbeInsertionPlanner).
  static PlannerRegistry Default();

  /// Adds `allocator` under `name` (stored lowercase).
  /// @throws std::invalid_argument for an empty name or allocator, or a name already present.
  void Register(const std::string& name, ompl::base::PlannerAllocator allocator);

  /// True if `name` (any case) is registered.
  bool Contains(const std::string& name) const;

  /// Allocates planner `name` (any case) on `si` and sets each parameter (key and value are
  /// trimmed of blanks). Does not call setup().
  /// @throws std::invalid_argument for an unknown planner (listing the known names), an
  ///         unknown parameter (listing the planner's parameters), or a value OMPL rejects
  ///         (naming planner, key and value).
  ompl::base::PlannerPtr Allocate(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                  const std::map<std::string, std::string>& params = {}) const;

  /// Registered names, sorted.
  std::vector<std::string> Names() const;

 private:
  std::map<std::string, ompl::base::PlannerAllocator> allocators_;
};

}  // namespace pliant::ompl_bridge
