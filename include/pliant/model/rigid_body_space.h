// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The configuration spaces of a rigid body that pliant plans in, named once for every layer
/// (scenario files, OMPL state spaces, lattice planners).
#pragma once

#include <cctype>
#include <stdexcept>
#include <string>

#include <pliant/core/error.h>

namespace pliant::model {

/// Configuration space of a rigid body.
enum class RigidBodySpace {
  kTranslation3,  ///< R^3: translation only, orientation fixed ("r3").
  kSE2,           ///< SE(2): (x, y, yaw) in a horizontal plane at a fixed height ("se2").
  kSE3,           ///< SE(3): translation and unit quaternion ("se3").
};

/// "r3", "se2" or "se3".
inline std::string ToString(RigidBodySpace space) {
  switch (space) {
    case RigidBodySpace::kTranslation3: return "r3";
    case RigidBodySpace::kSE2: return "se2";
    case RigidBodySpace::kSE3: return "se3";
  }
  return "unknown";
}

/// Inverse of ToString (case-insensitive, surrounding blanks ignored).
/// @throws std::invalid_argument naming the value and the accepted names.
inline RigidBodySpace ParseRigidBodySpace(const std::string& name) {
  std::string s;
  for (char c : name)
    if (!std::isspace(static_cast<unsigned char>(c))) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "r3") return RigidBodySpace::kTranslation3;
  if (s == "se2") return RigidBodySpace::kSE2;
  if (s == "se3") return RigidBodySpace::kSE3;
  throw ArgumentError("unknown state space '" + name + "' (known: r3, se2, se3)");
}

}  // namespace pliant::model
