// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What a body point outside the environment grid means.
#pragma once

#include <string>

#include <pliant/core/error.h>

namespace pliant::deform {

/// Explicit treatment of body points outside the environment grid (never "whatever memory is
/// next to the array"). The thesis' A* made such states infeasible; its OMPL planner treated
/// outside as empty space and bounded the workspace separately.
enum class OutOfBoundsPolicy {
  kFree,        ///< Outside is empty space: cost 0, feasible.
  kRigid,       ///< Outside is rigid material DeformationVoxel::Rigid(1): a rigid point there is
                ///< infeasible, a soft point pays its own sensitivity (Eq. 3.1 with D_e = 0).
  kInfeasible,  ///< Any point outside makes the state infeasible.
};

/// Name used in scenario files: "free", "rigid", "infeasible".
inline const char* ToString(OutOfBoundsPolicy p) {
  switch (p) {
    case OutOfBoundsPolicy::kFree: return "free";
    case OutOfBoundsPolicy::kRigid: return "rigid";
    case OutOfBoundsPolicy::kInfeasible: return "infeasible";
  }
  return "?";
}

/// Parses "free", "rigid" or "infeasible". @throws ArgumentError (a std::invalid_argument) otherwise.
inline OutOfBoundsPolicy ParseOutOfBoundsPolicy(const std::string& s) {
  if (s == "free") return OutOfBoundsPolicy::kFree;
  if (s == "rigid") return OutOfBoundsPolicy::kRigid;
  if (s == "infeasible") return OutOfBoundsPolicy::kInfeasible;
  throw ArgumentError("out-of-bounds policy must be free, rigid or infeasible, got '" + s + "'");
}

}  // namespace pliant::deform
