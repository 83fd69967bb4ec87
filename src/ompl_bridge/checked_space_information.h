// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The null check every OMPL seam's constructor starts with (one definition: the libraries are
/// unity-built in the sanitizer job, where per-file copies would collide). Not installed.
#pragma once

#include <ompl/base/SpaceInformation.h>

#include <pliant/core/error.h>

namespace pliant::ompl_bridge::internal {

/// `si`, or an ArgumentError "WHO: space information is null".
inline const ompl::base::SpaceInformationPtr& CheckedSpaceInformation(const ompl::base::SpaceInformationPtr& si,
                                                                      const char* who) {
  PLIANT_THROW_UNLESS(si != nullptr, who << ": space information is null");
  return si;
}

}  // namespace pliant::ompl_bridge::internal
