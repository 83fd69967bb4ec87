// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Objects grouped into classes of equal sensitivity, and a path's deformation cost split by
/// class: the per-class costs (low, medium, high sensitivity) that Phillips-Grafflin 2017,
/// Table 4.1 compares between demonstrated paths and paths planned with the recovered
/// sensitivities. With a rigid probe the swept-once cost of class c is S_c · Σ_{k∈c} n_k (n_k the
/// voxels of object k swept, trajectory_features.h), so the split needs only the features.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

#include <pliant/learning/trajectory_features.h>

namespace pliant::learning {

/// Objects that share one sensitivity (the thesis' "L", "M" or "H": two boxes each).
struct SensitivityClass {
  double sensitivity = 0.0;               ///< Their common S.
  std::vector<std::uint32_t> object_ids;  ///< The objects, ascending.
};

/// The classes of `sensitivities` (object id → S): one per distinct value, ascending S (exact
/// equality: the values come from a grid or a scenario, not from arithmetic).
/// @throws std::invalid_argument if `sensitivities` is empty or holds an S that is not finite
///         and >= 0 (naming the object and the value).
std::vector<SensitivityClass> GroupBySensitivity(const std::map<std::uint32_t, double>& sensitivities);

/// Per class (in the order of `classes`), the deformation cost its objects are charged on the
/// trajectory of `features`: sensitivity · Σ of the class's swept-voxel totals. Objects of the
/// features outside every class are not charged.
/// @throws std::invalid_argument if a class object is not a column of `features` or appears in
///         two classes, if `features.totals` does not have 1 + object_ids.size() entries, or if
///         a class sensitivity is not finite and >= 0.
Eigen::VectorXd ClassDeformationCosts(const TrajectoryFeatures& features, const std::vector<SensitivityClass>& classes);

}  // namespace pliant::learning
