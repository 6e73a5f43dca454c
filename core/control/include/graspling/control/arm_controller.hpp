#pragma once
/// The hardwired feedback controller of the hand/arm: one PID per hinge, driving the arm to
/// a goal motor state. The four arm joints follow their goal angles; every digit joint
/// follows closure × its max_flexion (the paper's single finger-closure parameter).

#include <array>
#include <span>
#include <string>
#include <vector>

#include "graspling/body/hand_arm.hpp"
#include "graspling/control/pid.hpp"
#include "graspling/physics/registry.hpp"

namespace graspling::control {

/// Gains per motor DOF (digit joints share the closure's). docs/control.md gives the reasons.
struct ArmControllerConfig {
  std::array<PidGains, body::kDofs> gains = default_gains();
  static std::array<PidGains, body::kDofs> default_gains();
  /// The gains `graspling tune-pid` found for a backend, as the backend declares them
  /// (BackendDefaults::tuned, "pid.<dof>"); default_gains() for each DOF it leaves out.
  /// ConfigError naming the key when one does not hold 4 numbers or holds a bad gain.
  static ArmControllerConfig for_backend(const physics::BackendInfo& backend);
};

/// Validates every gain; ConfigError names e.g. "ArmControllerConfig.gains[elbow].kp".
void validate(const ArmControllerConfig& config);

/// The controller's mutable state: one integrator per hinge of the arm.
struct ArmControllerState {
  std::vector<double> integral;  ///< rad s, jointed-link order
};

class ArmController {
 public:
  /// ConfigError for bad gains.
  ArmController(const body::HandArm& arm, const ArmControllerConfig& config = {});

  /// Sets the goal motor state; ConfigError naming the DOF when one is out of its range.
  void set_goal(const body::MotorState& goal);
  /// Sets the goal, clamping each DOF into its range (for noisy exploration goals).
  void set_goal_clamped(const body::MotorState& goal);
  const body::MotorState& goal() const { return goal_; }
  /// Per-joint goal angles (rad), jointed-link order.
  const std::vector<double>& joint_goals() const { return joint_goals_; }
  /// Computes this arm's joint torques (N m) from the world's joint readout, writing them at
  /// the arm's joint slots of `torques` (sized World::joint_slot_count()); other entries are
  /// left as they are. ConfigError, before anything is written, for a `dt` that is not finite
  /// and > 0, a readout or a torque array too short for the arm's joint slots, or a NaN or
  /// infinite angle or rate of one of the arm's joints.
  void update(const physics::JointStates& js, double dt, std::span<double> torques);
  /// Zeroes the integrators.
  void reset();

  const ArmControllerConfig& config() const { return config_; }
  const ArmControllerState& state() const { return state_; }
  /// ConfigError unless `s` has one finite integral per hinge of the arm.
  void set_state(const ArmControllerState& s);
  /// The arm this controller drives.
  const body::HandArm& arm() const { return *arm_; }

 private:
  const body::HandArm* arm_;
  ArmControllerConfig config_;
  ArmControllerState state_;
  body::MotorState goal_;
  std::vector<double> joint_goals_;
  std::vector<PidGains> joint_gains_;  // effective per joint, with the torque limit
};

}  // namespace graspling::control
