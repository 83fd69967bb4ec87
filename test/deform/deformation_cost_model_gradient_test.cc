// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Tests of DeformationCostModel's C-space gradient (Eq. 3.2): ComputeCostGradient against
/// finite differences of PenetrationEnergy with frozen weights, in SE(3) and SE(2).
#include <pliant/deform/deformation_cost_model.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include <pliant/core/random.h>

#include "support/eigen_test_helpers.h"
#include "support/test_scenes.h"

namespace pliant::deform {
namespace {

using grid::GridGeometry;
using test::MatrixNear;

using test::At;
using test::MakeModel;

// X(δ) for component k of the world twist: translation along world axis k (k < 3), or
// rotation exp([δ e_{k−3}]×) · R_WB about the body origin.
Eigen::Isometry3d Perturb(const Eigen::Isometry3d& X, int k, double delta) {
  Eigen::Isometry3d Y = X;
  if (k < 3) Y.translation()[k] += delta;
  else Y.linear() = test::AxisRotation(delta, Eigen::Vector3d::Unit(k - 3)) * X.linear();
  return Y;
}

// True if a contact point lies within `margin` cells of a plane through SDF cell centres,
// where the trilinear interpolant has a kink and finite differences are not meaningful.
bool NearKink(const DeformationCostModel& model, const Eigen::Isometry3d& X, double margin) {
  const GridGeometry& g = model.sdf().geometry();
  for (const PointContact& c : model.ComputeContacts(X)) {
    const Eigen::Vector3d u = g.X_GW() * c.p_W / g.resolution() - Eigen::Vector3d::Constant(0.5);
    for (int a = 0; a < 3; ++a)
      if (std::abs(u[a] - std::round(u[a])) < margin) return true;
  }
  return false;
}

// Poses of the deformable cube squeezing through hole A (shell points in the rigid wall).
std::vector<Eigen::Isometry3d> CubeContactPoses(const DeformationCostModel& model, int count, std::uint64_t seed) {
  core::Rng rng(seed);
  std::vector<Eigen::Isometry3d> poses;
  while (static_cast<int>(poses.size()) < count) {
    const Eigen::Vector3d t(0.16 + rng.Uniform(-0.015, 0.015), 0.24 + rng.Uniform(-0.015, 0.015), rng.Uniform(0.18, 0.30));
    const Eigen::Vector3d axis(rng.Normal(0, 1), rng.Normal(0, 1), rng.Normal(0, 1));
    const Eigen::Isometry3d X = At(t, test::AxisRotation(rng.Uniform(-0.4, 0.4), axis));
    if (model.ComputeContacts(X).size() < 5 || NearKink(model, X, 1e-3)) continue;
    poses.push_back(X);
  }
  return poses;
}

TEST(DeformationCostModel, GradientMatchesFiniteDifferencesOfPenetrationEnergyInSE3) {
  const test::TestScene scene = test::CubeWall(false);
  for (const double infeasible_weight : {1.0, 3.0}) {
    const DeformationCostModel model = MakeModel(scene, OutOfBoundsPolicy::kInfeasible, infeasible_weight);
    for (const Eigen::Isometry3d& X : CubeContactPoses(model, 12, 61)) {
      const SpatialGradient gradient = model.ComputeCostGradient(X);
      ASSERT_GT(gradient.norm(), 0.0);
      SpatialGradient fd;
      const double h = 1e-7;
      for (int k = 0; k < 6; ++k)
        fd[k] = (model.PenetrationEnergy(Perturb(X, k, h), X) - model.PenetrationEnergy(Perturb(X, k, -h), X)) / (2 * h);
      EXPECT_TRUE(MatrixNear(gradient, fd, 1e-5 * std::max(1.0, gradient.norm())));
    }
  }
}

TEST(DeformationCostModel, SE2GradientMatchesFiniteDifferencesOfAPlanarParametrisation) {
  // X(x, y, θ) = [R_z(θ) · R0, (x, y, z0)]: yaw about the world z axis through the body origin.
  auto pose = [](double x, double y, double yaw, double z0, const Eigen::Matrix3d& R0) {
    return At(Eigen::Vector3d(x, y, z0), test::AxisRotation(yaw, Eigen::Vector3d::UnitZ()) * R0);
  };
  struct Case {
    test::TestScene scene;
    Eigen::Vector3d lo, hi;  // ranges of (x, y, z0)
    bool tilted;
  };
  const Case cases[] = {
      // Puck in the first soft wall (y ∈ [0.096, 0.144)), away from its holes.
      {test::TripleWall(1), Eigen::Vector3d(0.06, 0.09, 0.195), Eigen::Vector3d(0.18, 0.15, 0.2), false},
      {test::TripleWall(3), Eigen::Vector3d(0.06, 0.09, 0.195), Eigen::Vector3d(0.18, 0.15, 0.2), false},
      // Tilted deformable cube at hole A.
      {test::CubeWall(false), Eigen::Vector3d(0.145, 0.225, 0.2), Eigen::Vector3d(0.175, 0.255, 0.28), true},
  };
  core::Rng rng(71);
  for (const Case& c : cases) {
    const DeformationCostModel model = MakeModel(c.scene, OutOfBoundsPolicy::kInfeasible);
    int tested = 0;
    while (tested < 10) {
      const double x = rng.Uniform(c.lo.x(), c.hi.x()), y = rng.Uniform(c.lo.y(), c.hi.y());
      const double z0 = rng.Uniform(c.lo.z(), c.hi.z()), yaw = rng.Uniform(-M_PI, M_PI);
      const Eigen::Matrix3d R0 = c.tilted ? test::AxisRotation(0.3, Eigen::Vector3d(1, 1, 0)) : Eigen::Matrix3d::Identity();
      const Eigen::Isometry3d X = pose(x, y, yaw, z0, R0);
      if (model.ComputeContacts(X).size() < 5 || NearKink(model, X, 1e-3)) continue;
      const Eigen::Vector3d gradient = ToSE2Gradient(model.ComputeCostGradient(X));
      const double h = 1e-7;
      auto energy = [&](double dx, double dy, double dyaw) {
        return model.PenetrationEnergy(pose(x + dx, y + dy, yaw + dyaw, z0, R0), X);
      };
      const Eigen::Vector3d fd((energy(h, 0, 0) - energy(-h, 0, 0)) / (2 * h), (energy(0, h, 0) - energy(0, -h, 0)) / (2 * h),
                               (energy(0, 0, h) - energy(0, 0, -h)) / (2 * h));
      EXPECT_TRUE(MatrixNear(gradient, fd, 1e-5 * std::max(1.0, gradient.norm())));
      ++tested;
    }
  }
}

TEST(DeformationCostModel, SteppingAgainstTheGradientReducesTheEnergy) {
  const test::TestScene scene = test::CubeWall(false);
  const DeformationCostModel model = MakeModel(scene, OutOfBoundsPolicy::kInfeasible);
  for (const Eigen::Isometry3d& X : CubeContactPoses(model, 20, 81)) {
    const SpatialGradient g = model.ComputeCostGradient(X);
    const double alpha = 1e-6 / g.norm();  // moves points by ~1e-4 cell: no kink is crossed
    Eigen::Isometry3d step = X;
    step.translation() -= alpha * g.head<3>();
    const Eigen::Vector3d w = -alpha * g.tail<3>();
    step.linear() = test::AxisRotation(w.norm(), w) * X.linear();
    const double before = model.PenetrationEnergy(X, X), after = model.PenetrationEnergy(step, X);
    EXPECT_LT(after, before);
    EXPECT_NEAR(before - after, alpha * g.squaredNorm(), 1e-3 * alpha * g.squaredNorm());  // first order
  }
}

TEST(DeformationCostModel, GradientAndEnergyAreZeroWithoutContacts) {
  const test::TestScene scene = test::CubeWall(false);
  const DeformationCostModel model = MakeModel(scene, OutOfBoundsPolicy::kInfeasible);
  const Eigen::Isometry3d X = At(scene.start);
  EXPECT_TRUE(model.ComputeContacts(X).empty());
  EXPECT_EQ(model.ComputeCostGradient(X), SpatialGradient::Zero());
  EXPECT_EQ(model.PenetrationEnergy(X, X), 0.0);
}

TEST(DeformationCostModel, ToSE2GradientPicksXYAndYaw) {
  SpatialGradient g;
  g << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(ToSE2Gradient(g), Eigen::Vector3d(1, 2, 6));
}

}  // namespace
}  // namespace pliant::deform
