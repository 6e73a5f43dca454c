#pragma once
/// A joint-space PID controller (paper §4.4): u = Kp e + Ki ∫e dt − Kd dθ/dt, with the
/// derivative taken on the measurement (no kick when the goal jumps), the integral clamped
/// (anti-windup), and the output saturated. Gains are configuration; integrators are state.

#include <array>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace graspling::control {

/// Gains of one joint.
struct PidGains {
  double kp = 0.0;  ///< N m / rad
  double ki = 0.0;  ///< N m / (rad s)
  double kd = 0.0;  ///< N m s / rad
  /// Largest |∫e dt| kept (rad s); bounds the integral's contribution to ki * limit.
  double integral_limit = std::numeric_limits<double>::infinity();
  /// Largest |u| (N m); the actuator's own torque limit applies on top.
  double max_output = std::numeric_limits<double>::infinity();
};

/// Throws ConfigError naming `field` for a negative or non-finite gain.
void validate(const PidGains& gains, const std::string& field);

/// One PID update for one joint: returns the torque (N m) and advances `integral` (unless
/// `integrate` is false: anti-windup holds it). `error` = goal − angle (rad), `rate` = the
/// measured joint velocity (rad/s), `dt` in s.
double pid_update(const PidGains& g, double& integral, double error, double rate, double dt,
                  bool integrate = true);

}  // namespace graspling::control
