// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Eigen helpers for tests: matrix comparison with a readable failure, random rotations and poses.
#pragma once

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <pliant/core/random.h>

namespace pliant::test {

/// Success if max |a − b| <= tolerance (element-wise); the failure prints both matrices.
template <typename DerivedA, typename DerivedB>
::testing::AssertionResult MatrixNear(const Eigen::MatrixBase<DerivedA>& a, const Eigen::MatrixBase<DerivedB>& b,
                                      double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "size " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x"
                                         << b.cols();
  const double error = (a - b).cwiseAbs().maxCoeff();
  if (error <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max |a - b| = " << error << " > " << tolerance << "\na =\n"
                                       << a << "\nb =\n"
                                       << b;
}

/// A rotation drawn uniformly from SO(3) (normalised Gaussian quaternion).
inline Eigen::Matrix3d RandomRotation(core::Rng* rng) {
  Eigen::Quaterniond q(rng->Normal(0, 1), rng->Normal(0, 1), rng->Normal(0, 1), rng->Normal(0, 1));
  q.normalize();
  return q.toRotationMatrix();
}

/// A pose with a uniform rotation and a translation uniform in the box [lo, hi).
inline Eigen::Isometry3d RandomPose(core::Rng* rng, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = RandomRotation(rng);
  for (int a = 0; a < 3; ++a) X.translation()[a] = rng->Uniform(lo[a], hi[a]);
  return X;
}

/// Rotation by `angle` radians about `axis` (normalised here).
inline Eigen::Matrix3d AxisRotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

}  // namespace pliant::test
