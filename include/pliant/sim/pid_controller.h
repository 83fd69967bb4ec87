// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The compliant controller of the fast kinematic simulator: per-axis PID on the configuration
/// error, clamped to the axis' velocity limit (Phillips-Grafflin 2017 App. B; research notes
/// §3.1, §4.3).
///
/// u_i = clamp(kp_i·e_i + ki_i·Σ e_i·dt + kd_i·(e_i − e_i,prev)/dt, −v_max,i, v_max,i), where e is
/// the tangent-space error target ⊖ current the robot model gives (for SE(3) the twist error).
/// The first call after construction or Reset() has no derivative term. There is no anti-windup:
/// the thesis' configurations use ki = 0 (research notes §3.7).
#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

#include <pliant/core/error.h>

namespace pliant::sim {

/// Gains and limits, one entry per axis of the robot's tangent space.
struct PidParams {
  Eigen::VectorXd kp;              ///< Proportional gains, finite, >= 0.
  Eigen::VectorXd ki;              ///< Integral gains, finite, >= 0.
  Eigen::VectorXd kd;              ///< Derivative gains, finite, >= 0.
  Eigen::VectorXd velocity_limit;  ///< v_max per axis, finite, > 0.
};

/// @throws std::invalid_argument for sizes that differ or are 0, or a bad entry (axis and value).
inline void Validate(const PidParams& p) {
  const Eigen::Index n = p.velocity_limit.size();
  PLIANT_THROW_UNLESS(n > 0, "PidParams: velocity_limit is empty");
  PLIANT_THROW_UNLESS(p.kp.size() == n && p.ki.size() == n && p.kd.size() == n,
                      "PidParams: kp, ki, kd and velocity_limit must have one entry per axis, got "
                          << p.kp.size() << ", " << p.ki.size() << ", " << p.kd.size() << " and " << n);
  for (Eigen::Index i = 0; i < n; ++i) {
    PLIANT_THROW_UNLESS(std::isfinite(p.velocity_limit[i]) && p.velocity_limit[i] > 0.0,
                        "PidParams: velocity_limit[" << i << "] must be finite and > 0, got " << p.velocity_limit[i]);
    for (const auto& [name, g] : {std::pair<const char*, double>{"kp", p.kp[i]}, {"ki", p.ki[i]}, {"kd", p.kd[i]}})
      PLIANT_THROW_UNLESS(std::isfinite(g) && g >= 0.0,
                          "PidParams: " << name << "[" << i << "] must be finite and >= 0, got " << g);
  }
}

/// Per-axis PID with velocity clamping; holds the integral and the previous error.
class PidController final {
 public:
  /// @throws std::invalid_argument for bad parameters (Validate).
  explicit PidController(PidParams params) : params_(std::move(params)) {
    Validate(params_);
    Reset();
  }

  /// The clamped velocity command for tangent-space error `error` over a control interval dt.
  /// @throws std::invalid_argument for a wrong size, a non-finite error or dt <= 0.
  Eigen::VectorXd Control(const Eigen::VectorXd& error, double dt) {
    PLIANT_THROW_UNLESS(error.size() == params_.velocity_limit.size(),
                        "PidController: error has " << error.size() << " axes, the controller "
                                                    << params_.velocity_limit.size());
    PLIANT_THROW_UNLESS(error.allFinite(), "PidController: the error is not finite");
    PLIANT_THROW_UNLESS(std::isfinite(dt) && dt > 0.0, "PidController: dt must be finite and > 0, got " << dt);
    integral_ += error * dt;
    Eigen::VectorXd u = params_.kp.cwiseProduct(error) + params_.ki.cwiseProduct(integral_);
    if (has_previous_) u += params_.kd.cwiseProduct(error - previous_) / dt;
    previous_ = error;
    has_previous_ = true;
    return u.cwiseMax(-params_.velocity_limit).cwiseMin(params_.velocity_limit);
  }

  /// Forgets the integral and the previous error.
  void Reset() {
    integral_ = Eigen::VectorXd::Zero(params_.velocity_limit.size());
    previous_ = integral_;
    has_previous_ = false;
  }

  const PidParams& params() const { return params_; }

 private:
  PidParams params_;
  Eigen::VectorXd integral_, previous_;
  bool has_previous_ = false;
};

}  // namespace pliant::sim
