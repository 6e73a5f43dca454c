#pragma once
// Private: the minimum-jerk ramp the trials move the PID's goal along (TrialConfig::reach_time).

#include <algorithm>

#include "graspling/body/arm_spec.hpp"

namespace graspling::experiment::detail {

// The PID's goal moving from `from` to `to` along a minimum-jerk profile over `duration`
// seconds from `start` (a jump when duration is 0). Rounding can put a value an ulp past an
// end (`from + 1 * (to - from)` is not always `to`), outside a joint's range when `to` lies
// on its end, which ArmController::set_goal refuses: give ramp values to set_goal_clamped,
// which changes nothing else (an in-range goal is kept bit for bit).
struct GoalRamp {
  body::MotorState from = body::MotorState::Zero();
  body::MotorState to = body::MotorState::Zero();
  double start = 0;
  double duration = 0;
  body::MotorState at(double t) const {
    if (!(duration > 0)) return to;
    const double u = std::clamp((t - start) / duration, 0.0, 1.0);
    const double blend = u * u * u * (10 + u * (-15 + 6 * u));
    return from + blend * (to - from);
  }
  bool done(double t) const { return !(duration > 0) || t >= start + duration; }
};

}  // namespace graspling::experiment::detail
