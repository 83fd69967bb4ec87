// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A demonstration of a task: the trajectory of a rigid body's pose with what is known about
/// where it came from (Phillips-Grafflin 2017, §4.2: demonstrations of the probe-insertion task,
/// given by a planner that knows the true sensitivities or by a person).
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/error.h>

namespace pliant::learning {

/// Who produced a demonstration.
enum class DemonstrationSource {
  kPlanner,  ///< A planner, under sensitivities hidden from the learner (a synthetic study).
  kPerson,   ///< A person (a teleoperated or hand-guided probe).
};

/// "planner" or "person".
inline const char* ToString(DemonstrationSource source) {
  return source == DemonstrationSource::kPlanner ? "planner" : "person";
}

/// One demonstrated trajectory and its metadata: a plain value.
///
/// Invariants (checked by Validate, not by construction): at least 2 poses, all finite with a
/// proper rotation; a finite target and tolerance >= 0; a non-empty task id; single-line
/// strings; a planner demonstration names its planner, a person's has neither planner nor
/// sensitivities.
struct Demonstration {
  std::string task_id;                               ///< Short identifier of the task (no blanks), e.g. "target-03".
  std::string task_name;                             ///< Optional human-readable name.
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< Target point of the task (world, m).
  double tolerance = 0.0;                            ///< Goal tolerance around the target, m.
  DemonstrationSource source = DemonstrationSource::kPlanner;  ///< Who demonstrated.
  std::string planner;                                         ///< Planner name (kPlanner only), e.g. "rrtstar".
  /// The sensitivities the planner planned under, by environment object id (kPlanner only;
  /// may be empty if unknown). The learner must not read them; studies compare against them.
  std::map<std::uint32_t, double> true_sensitivities;
  std::string notes;  ///< Free-form, one line.
  /// The body's pose X_WB at each state, in order.
  std::vector<Eigen::Isometry3d> poses;
};

namespace internal {
inline bool SingleLine(const std::string& s) { return s.find_first_of("\r\n") == std::string::npos; }
}  // namespace internal

/// Checks the invariants of Demonstration.
/// @throws std::invalid_argument (ArgumentError) naming the field (and pose index) at fault.
inline void Validate(const Demonstration& d) {
  PLIANT_THROW_UNLESS(!d.task_id.empty(), "Demonstration: task_id must not be empty");
  PLIANT_THROW_UNLESS(d.task_id.find_first_of(" \t\r\n") == std::string::npos,
                      "Demonstration: task_id '" << d.task_id << "' must not contain blanks");
  PLIANT_THROW_UNLESS(internal::SingleLine(d.task_name), "Demonstration: task_name must be one line");
  PLIANT_THROW_UNLESS(internal::SingleLine(d.planner), "Demonstration: planner must be one line");
  PLIANT_THROW_UNLESS(internal::SingleLine(d.notes), "Demonstration: notes must be one line");
  PLIANT_THROW_UNLESS(d.target.allFinite(), "Demonstration: target must be finite, got " << d.target.transpose());
  PLIANT_THROW_UNLESS(std::isfinite(d.tolerance) && d.tolerance >= 0.0,
                      "Demonstration: tolerance must be finite and >= 0, got " << d.tolerance);
  if (d.source == DemonstrationSource::kPlanner) {
    PLIANT_THROW_UNLESS(
        !d.planner.empty() && d.planner.find_first_of(" \t") == std::string::npos,
        "Demonstration: a planner demonstration needs a planner name without blanks, got '" << d.planner << "'");
  } else {
    PLIANT_THROW_UNLESS(d.planner.empty(),
                        "Demonstration: a person's demonstration has no planner, got '" << d.planner << "'");
    PLIANT_THROW_UNLESS(d.true_sensitivities.empty(),
                        "Demonstration: a person's demonstration has no true sensitivities");
  }
  for (const auto& [id, s] : d.true_sensitivities)
    PLIANT_THROW_UNLESS(std::isfinite(s) && s >= 0.0,
                        "Demonstration: true sensitivity of object " << id << " must be finite and >= 0, got " << s);
  PLIANT_THROW_UNLESS(d.poses.size() >= 2, "Demonstration: needs at least 2 poses, got " << d.poses.size());
  for (std::size_t i = 0; i < d.poses.size(); ++i) {
    const Eigen::Isometry3d& X = d.poses[i];
    PLIANT_THROW_UNLESS(X.matrix().allFinite(), "Demonstration: pose " << i << " is not finite");
    PLIANT_THROW_UNLESS(X.matrix().row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)),
                        "Demonstration: pose " << i << " has a bottom row other than (0 0 0 1)");
    const Eigen::Matrix3d R = X.linear();
    // A unit quaternion's matrix: orthonormal with determinant +1 (within rounding).
    PLIANT_THROW_UNLESS(
        (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-6 && R.determinant() > 0.0,
        "Demonstration: pose " << i << " has a rotation that is not a unit quaternion's");
  }
}

}  // namespace pliant::learning
