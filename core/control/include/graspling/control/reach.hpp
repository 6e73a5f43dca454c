#pragma once
/// One reach: drive the hand/arm from its current state to a goal motor state with the PID,
/// stepping the world, until it settles or times out; measures settle time and overshoot.

#include <array>
#include <cstdint>
#include <vector>

#include "graspling/body/hand_arm.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/physics/world.hpp"

namespace graspling::control {

struct ReachOptions {
  double timeout = 4.0;      ///< s of simulated time
  double tolerance = 0.005;  ///< rad: every arm joint and the mean digit joint this close...
  double velocity_tolerance = 0.05;  ///< rad/s: ...and slower than this...
  double hold_time = 0.2;            ///< s: ...for this long, to count as settled
};

/// Throws ConfigError naming the field.
void validate(const ReachOptions& options);

struct ReachResult {
  body::MotorState goal;
  body::MotorState final_state;  ///< measured motor state at the end
  body::MotorState final_error;  ///< goal − final_state
  /// Largest |goal − angle| over every hinge of the arm at the end (rad).
  double max_joint_error = 0;
  bool settled = false;
  /// Time (s) from the start after which every joint stayed within tolerance; the full
  /// duration if it never settled.
  double settle_time = 0;
  /// Largest excursion past the goal (rad, >= 0) per motor DOF (closure: mean of its joints).
  std::array<double, body::kDofs> overshoot{};
  physics::Vec3 hand_position = physics::Vec3::Zero();     ///< palm centre (m), simulated
  physics::Vec3 hand_position_fk = physics::Vec3::Zero();  ///< the same from the core's FK
  std::uint64_t steps = 0;
  double duration = 0;         ///< s simulated
  physics::StepStatus status;  ///< the first non-ok step, if any (the reach stops there)
};

/// Runs one reach, holding the world for its whole duration (World::Claim). StaleIdError when
/// `arm` was not built in `world` or lost a body or joint there; ConfigError when
/// `controller` drives another arm; ConcurrentUseError when another thread uses `world`.
ReachResult run_reach(physics::World& world, const body::HandArm& arm, ArmController& controller,
                      const body::MotorState& goal, const ReachOptions& options = {});

}  // namespace graspling::control
