// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The PID controller's terms, its clamp, and a P controller closing the loop on a 1-D axis.
#include <pliant/sim/pid_controller.h>

#include <gtest/gtest.h>

#include <support/expect_throws_message.h>

namespace pliant::sim {
namespace {

PidParams Params(double kp, double ki, double kd, double limit, int axes = 2) {
  return {Eigen::VectorXd::Constant(axes, kp), Eigen::VectorXd::Constant(axes, ki), Eigen::VectorXd::Constant(axes, kd),
          Eigen::VectorXd::Constant(axes, limit)};
}

TEST(PidController, TermsAndClamp) {
  PidController pid(Params(0.5, 0.1, 0.2, 1.0));
  // First call: P + I, no derivative.
  Eigen::VectorXd u = pid.Control(Eigen::Vector2d(1.0, -0.4), 0.1);
  EXPECT_NEAR(u[0], 0.5 * 1.0 + 0.1 * 0.1, 1e-15);
  EXPECT_NEAR(u[1], 0.5 * -0.4 + 0.1 * -0.04, 1e-15);
  // Second call: the derivative of the error change.
  u = pid.Control(Eigen::Vector2d(0.8, -0.4), 0.1);
  EXPECT_NEAR(u[0], 0.5 * 0.8 + 0.1 * 0.18 + 0.2 * (0.8 - 1.0) / 0.1, 1e-12);
  // Large errors are clamped to the velocity limit, per axis.
  pid.Reset();
  u = pid.Control(Eigen::Vector2d(10.0, -10.0), 0.1);
  EXPECT_EQ(u[0], 1.0);
  EXPECT_EQ(u[1], -1.0);
}

TEST(PidController, ProportionalLoopConvergesWithoutOvershoot) {
  PidController pid(Params(1.0, 0.0, 0.0, 0.5, 1));
  double x = 0.0;
  const double target = 2.0, dt = 0.1;
  for (int step = 0; step < 200; ++step) {
    x += pid.Control(Eigen::VectorXd::Constant(1, target - x), dt)[0] * dt;
    EXPECT_LE(x, target);
  }
  EXPECT_NEAR(x, target, 1e-6);
}

TEST(PidController, BadInputsAreClearErrors) {
  PLIANT_EXPECT_INVALID_ARGUMENT(PidController(Params(1, 0, 0, 0.0)), "velocity_limit[0] must be finite and > 0, got 0");
  PLIANT_EXPECT_INVALID_ARGUMENT(PidController(Params(-1, 0, 0, 1.0)), "kp[0] must be finite and >= 0, got -1");
  PidParams p = Params(1, 0, 0, 1.0);
  p.kd.resize(1);
  PLIANT_EXPECT_INVALID_ARGUMENT(PidController{p}, "one entry per axis, got 2, 2, 1 and 2");
  PidController pid(Params(1, 0, 0, 1.0));
  PLIANT_EXPECT_INVALID_ARGUMENT(pid.Control(Eigen::Vector3d::Zero(), 0.1), "error has 3 axes, the controller 2");
  PLIANT_EXPECT_INVALID_ARGUMENT(pid.Control(Eigen::Vector2d(NAN, 0), 0.1), "the error is not finite");
  PLIANT_EXPECT_INVALID_ARGUMENT(pid.Control(Eigen::Vector2d::Zero(), 0.0), "dt must be finite and > 0, got 0");
}

}  // namespace
}  // namespace pliant::sim
