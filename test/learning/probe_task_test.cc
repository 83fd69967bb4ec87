// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The probe-insertion task (research/algorithms.md §2.1): the probe's points, the constraints,
/// goal sampling and presampling, parameter checks.
#include <pliant/learning/probe_task.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace pliant::learning {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Pose with centre p and the probe's axis (body +z) rotated by `angle` about `axis`.
Eigen::Isometry3d Pose(const Eigen::Vector3d& p, double angle = 0.0,
                       const Eigen::Vector3d& axis = Eigen::Vector3d::UnitX()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

ProbeTaskParams TableParams() {
  ProbeTaskParams p;
  p.collision_planes.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2)});  // table z >= 0
  p.target = Eigen::Vector3d(0.01, -0.02, 0.03);
  p.target_tolerance = 0.005;
  return p;
}

std::string Message(const ProbeTaskParams& p) {
  try {
    p.Validate();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(ProbeTask, BodyPointsLieInTheCylinderAndSpanTipToTail) {
  const ProbeTaskParams p;
  const deform::PointBody body = MakeProbeBody(p);
  ASSERT_GT(body.size(), 0);
  double z_min = 1e9, z_max = -1e9, r_max = 0.0;
  for (int i = 0; i < body.size(); ++i) {
    const Eigen::Vector3d q = body.point(i);
    EXPECT_LE(std::hypot(q.x(), q.y()), p.probe_radius + 1e-6) << i;
    EXPECT_LE(std::abs(q.z()), 0.5 * p.probe_length + 1e-6) << i;
    EXPECT_EQ(body.material(i), deform::DeformationVoxel::Rigid(1.0f, 0u));
    z_min = std::min(z_min, q.z());
    z_max = std::max(z_max, q.z());
    r_max = std::max(r_max, std::hypot(q.x(), q.y()));
  }
  // 0.05 is a whole number of 1.25 mm steps: the lattice reaches tip and tail (float points).
  EXPECT_NEAR(z_max, 0.5 * p.probe_length, 1e-6);
  EXPECT_NEAR(z_min, -0.5 * p.probe_length, 1e-6);
  EXPECT_NEAR(r_max, p.probe_radius, 1e-6);
  // 81 slices of the 13 lattice points within 2 spacings of the axis.
  EXPECT_EQ(body.size(), 81 * 13);
}

TEST(ProbeTask, TipAndTailAreHalfALengthAlongTheAxis) {
  const ProbeTask task(TableParams());
  const Eigen::Isometry3d X = Pose(Eigen::Vector3d(0.01, 0.02, 0.06), kPi / 2);  // +z → −y
  EXPECT_LT((task.Tip(X) - Eigen::Vector3d(0.01, -0.03, 0.06)).norm(), 1e-12);
  EXPECT_LT((task.Tail(X) - Eigen::Vector3d(0.01, 0.07, 0.06)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(task.params().collision_planes[0].normal.norm(), 1.0);  // normalised
}

TEST(ProbeTask, ConstraintsRejectEachViolatedCondition) {
  ProbeTaskParams p = TableParams();
  p.mount_radius = 0.1;  // inside the ±0.12 bounds, so the sphere is tested on its own
  const ProbeTask task(p);
  const Eigen::Isometry3d ok = Pose(Eigen::Vector3d(0, 0, 0.06));
  EXPECT_TRUE(task.SatisfiesConstraints(ok)) << *task.ConstraintViolation(ok);

  const Eigen::Isometry3d out_of_bounds = Pose(Eigen::Vector3d(0, 0, 0.13));
  ASSERT_FALSE(task.SatisfiesConstraints(out_of_bounds));
  EXPECT_NE(task.ConstraintViolation(out_of_bounds)->find("position bounds"), std::string::npos);

  const Eigen::Isometry3d outside_mount = Pose(Eigen::Vector3d(0.08, 0.08, 0.06));  // in bounds, |p| > 0.1
  ASSERT_FALSE(task.SatisfiesConstraints(outside_mount));
  EXPECT_NE(task.ConstraintViolation(outside_mount)->find("mount radius"), std::string::npos);

  const Eigen::Isometry3d tip_below = Pose(Eigen::Vector3d(0, 0, 0.04), kPi);  // tip at z = −0.01
  ASSERT_FALSE(task.SatisfiesConstraints(tip_below));
  EXPECT_NE(task.ConstraintViolation(tip_below)->find("tip"), std::string::npos);

  const Eigen::Isometry3d tail_below = Pose(Eigen::Vector3d(0, 0, 0.04));  // tail at z = −0.01
  ASSERT_FALSE(task.SatisfiesConstraints(tail_below));
  EXPECT_NE(task.ConstraintViolation(tail_below)->find("tail"), std::string::npos);

  // On the plane is allowed: tail exactly at z = 0.
  EXPECT_TRUE(task.SatisfiesConstraints(Pose(Eigen::Vector3d(0, 0, 0.05))));
  ASSERT_TRUE(task.ViolatedPlane(Eigen::Vector3d(0, 0, -1e-9)).has_value());
  EXPECT_EQ(*task.ViolatedPlane(Eigen::Vector3d(0, 0, -1e-9)), 0);
}

TEST(ProbeTask, InGoalIsTipWithinTolerance) {
  const ProbeTask task(TableParams());
  const Eigen::Vector3d target = task.params().target;
  // Probe pointing down with its tip on the target, then shifted.
  const Eigen::Isometry3d on = Pose(target + Eigen::Vector3d(0, 0, 0.05), kPi);
  EXPECT_TRUE(task.InGoal(on));
  EXPECT_TRUE(task.InGoal(Pose(on.translation() + Eigen::Vector3d(0.0049, 0, 0), kPi)));
  EXPECT_FALSE(task.InGoal(Pose(on.translation() + Eigen::Vector3d(0.0051, 0, 0), kPi)));
  // The centre on the target is not the tip on it.
  EXPECT_FALSE(task.InGoal(Pose(target, kPi)));
}

TEST(ProbeTask, GoalSamplesAreInTheGoalInFrontOfThePlanesAndSpreadOverTheBall) {
  const ProbeTask task(TableParams());
  const Eigen::Vector3d target = task.params().target;
  const double tol = task.params().target_tolerance;
  core::Rng rng(12);
  const int n = 4000;
  Eigen::Vector3d mean_tip = Eigen::Vector3d::Zero(), mean_axis = Eigen::Vector3d::Zero();
  double mean_r3 = 0.0, max_r = 0.0, max_axis_z = -1.0, min_axis_z = 1.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d X = task.SampleGoal(rng);
    ASSERT_TRUE(task.InGoal(X));
    ASSERT_FALSE(task.ViolatedPlane(task.Tip(X)).has_value());
    ASSERT_FALSE(task.ViolatedPlane(task.Tail(X)).has_value());
    ASSERT_NEAR(X.linear().determinant(), 1.0, 1e-9);
    const Eigen::Vector3d d = task.Tip(X) - target;
    mean_tip += d / n;
    mean_r3 += std::pow(d.norm() / tol, 3) / n;
    max_r = std::max(max_r, d.norm());
    const Eigen::Vector3d axis = X.linear().col(2);
    mean_axis += axis / n;
    max_axis_z = std::max(max_axis_z, axis.z());
    min_axis_z = std::min(min_axis_z, axis.z());
  }
  // Uniform in the ball: mean at the centre, (r/tol)^3 uniform on [0, 1] (mean 1/2).
  EXPECT_LT(mean_tip.norm(), 0.05 * tol);
  EXPECT_NEAR(mean_r3, 0.5, 0.03);
  EXPECT_GT(max_r, 0.95 * tol);
  // The tip is 3 cm (± tol) above the table, so the tail (10 cm back along the axis) clears
  // it only for axis.z <= 0.35: the table cuts the sphere of directions there, and the rest
  // stays covered (down to straight down, x and y balanced).
  EXPECT_LE(max_axis_z, 0.35 + 1e-9);
  EXPECT_GT(max_axis_z, 0.25);
  EXPECT_LT(min_axis_z, -0.95);
  EXPECT_LT(std::abs(mean_axis.x()), 0.05);
  EXPECT_LT(std::abs(mean_axis.y()), 0.05);
}

TEST(ProbeTask, OrientationsAreUniformWithoutPlanes) {
  ProbeTaskParams p;
  const ProbeTask task(p);
  core::Rng rng(3);
  const int n = 6000;
  Eigen::Vector3d mean_axis = Eigen::Vector3d::Zero();
  double mean_z2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d axis = task.SampleGoal(rng).linear().col(2);
    mean_axis += axis / n;
    mean_z2 += axis.z() * axis.z() / n;
  }
  EXPECT_LT(mean_axis.norm(), 0.05);
  EXPECT_NEAR(mean_z2, 1.0 / 3.0, 0.02);  // E[z²] = 1/3 on the unit sphere
}

TEST(ProbeTask, SampleGoalFailsClearlyWhenThePlanesLeaveNoRoom) {
  ProbeTaskParams p = TableParams();
  p.target = Eigen::Vector3d(0, 0, -0.02);  // below the table
  p.max_goal_attempts = 50;
  const ProbeTask task(p);
  core::Rng rng(1);
  try {
    (void)task.SampleGoal(rng);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("50 attempts"), std::string::npos) << error.what();
  }
}

TEST(ProbeTask, PresampleKeepsTheLowestCostSample) {
  const ProbeTask task(TableParams());
  // Cost: the tail's height (prefer probes that lean) — recomputed here to check the minimum.
  const auto cost = [&task](const Eigen::Isometry3d& X) { return task.Tail(X).z(); };
  core::Rng rng(7), replay(7);
  const ProbeGoal best = task.PresampleGoal(rng, 64, cost);
  double lowest = 1e9;
  for (int i = 0; i < 64; ++i) lowest = std::min(lowest, cost(task.SampleGoal(replay)));
  EXPECT_DOUBLE_EQ(best.cost, lowest);
  EXPECT_DOUBLE_EQ(cost(best.X_WB), lowest);
  EXPECT_TRUE(task.InGoal(best.X_WB));

  // NaN never wins; n = 1 returns the one sample.
  int calls = 0;
  const auto nan_first = [&calls](const Eigen::Isometry3d&) { return calls++ == 0 ? std::nan("") : 1.0; };
  EXPECT_DOUBLE_EQ(task.PresampleGoal(rng, 3, nan_first).cost, 1.0);
  EXPECT_NO_THROW((void)task.PresampleGoal(rng, 1, cost));
  EXPECT_THROW((void)task.PresampleGoal(rng, 0, cost), std::invalid_argument);
  EXPECT_THROW((void)task.PresampleGoal(rng, 2, {}), std::invalid_argument);
}

TEST(ProbeTask, BadParamsThrowNamingTheField) {
  const auto expect_names = [](const char* field, auto&& mutate) {
    ProbeTaskParams p;
    mutate(p);
    const std::string what = Message(p);
    EXPECT_NE(what.find(field), std::string::npos) << field << ": '" << what << "'";
    EXPECT_THROW((void)ProbeTask(p), std::invalid_argument) << field;
  };
  expect_names("probe_length", [](ProbeTaskParams& p) { p.probe_length = 0; });
  expect_names("probe_length", [](ProbeTaskParams& p) { p.probe_length = std::nan(""); });
  expect_names("probe_radius", [](ProbeTaskParams& p) { p.probe_radius = -1; });
  expect_names("point_spacing", [](ProbeTaskParams& p) { p.point_spacing = 0; });
  expect_names("point_spacing", [](ProbeTaskParams& p) { p.point_spacing = 1.0; });  // longer than the probe
  expect_names("mount_radius", [](ProbeTaskParams& p) { p.mount_radius = 0; });
  expect_names("mount_center", [](ProbeTaskParams& p) { p.mount_center.x() = INFINITY; });
  expect_names("position_bounds", [](ProbeTaskParams& p) { p.position_bounds.max().z() = -1; });
  expect_names("collision_planes[0].normal", [](ProbeTaskParams& p) {
    p.collision_planes.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  });
  expect_names("collision_planes[0].point", [](ProbeTaskParams& p) {
    p.collision_planes.push_back({Eigen::Vector3d::Constant(NAN), Eigen::Vector3d::UnitZ()});
  });
  expect_names("target_tolerance", [](ProbeTaskParams& p) { p.target_tolerance = 0; });
  expect_names("target", [](ProbeTaskParams& p) { p.target.y() = NAN; });
  expect_names("max_goal_attempts", [](ProbeTaskParams& p) { p.max_goal_attempts = 0; });
  EXPECT_NE(Message([] {
              ProbeTaskParams p;
              p.probe_radius = -1;
              return p;
            }())
                .find("-1"),
            std::string::npos);
  EXPECT_THROW((void)MakeProbeBody([] {
                 ProbeTaskParams p;
                 p.probe_length = -1;
                 return p;
               }()),
               std::invalid_argument);
}

}  // namespace
}  // namespace pliant::learning
