#pragma once
// Private: the reach both trial kinds make (Stage 1's run_trial, Stage 2's run_grasp_trial),
// one step at a time: the goal clamped and carried on (TrialConfig::goal_extension), the
// minimum-jerk goal ramp (reach_time) on the arm DOFs, the step and its failure check, the
// frame's reward low-passed (reward_time_constant) into the best frame, the first touch and the
// touch window, the closest approach, and the settle hold. How a frame is scored and what else
// ends a trial stay with each kind.

#include <cmath>
#include <cstdint>

#include "trial_rig.hpp"

namespace graspling::experiment::detail {

class ReachLoop {
 public:
  ReachLoop(TrialRig& rig, TrialResult& r)
      : rig_(rig),
        r_(r),
        cfg_(rig.config()),
        dt_(rig.dt()),
        max_steps_(steps_for(cfg_.timeout, dt_)),
        hold_steps_(steps_for(cfg_.settle_hold, dt_)),
        window_steps_(steps_for(cfg_.touch_window, dt_)),
        filter_gain_(cfg_.reward_time_constant > 0
                         ? 1.0 - std::exp(-dt_ / cfg_.reward_time_constant)
                         : 1.0) {
    r_.end = TrialEnd::timeout;
  }

  // The goal for shoulder yaw, pitch and elbow (the rest pose's twist and closure), clamped
  // into the joints' ranges: r.goal; then carried on by goal_extension (clamped again):
  // r.reach_goal, which is returned.
  body::MotorState aim(const Eigen::Vector3d& goal) {
    control::ArmController& c = rig_.controller();
    body::MotorState g = rig_.rest();
    g.head<3>() = goal;
    c.set_goal_clamped(g);
    r_.goal = c.goal().head<3>();
    c.set_goal_clamped(extended_goal(rig_.rest(), c.goal(), cfg_.goal_extension));
    r_.reach_goal = c.goal().head<3>();
    return c.goal();
  }

  // The PID's goal ramps from rest to `to` over reach_time from now on.
  void ramp_to(const body::MotorState& to) {
    ramp_ = {rig_.rest(), to, 0.0, cfg_.reach_time};
    follow(0);
  }
  // ...or from where the ramp is now to `to` (Stage 2 removing its perturbation).
  void reramp_to(const body::MotorState& to) {
    ramp_ = {ramp_.at(time()), to, time(), cfg_.reach_time};
  }
  // The arm holds where it is now.
  void hold() {
    const body::MotorState q = rig_.motor_state();
    ramp_ = {q, q, time(), 0.0};
  }

  bool out_of_time() const { return step_ >= max_steps_; }
  std::uint64_t steps() const { return step_; }
  double time() const { return double(step_) * dt_; }

  // One step with the PID's goal on the ramp (the arm DOFs: the closure stays where the
  // controller has it). False when the step failed (recorded in r: the trial ends).
  bool step() {
    follow(double(step_ + 1) * dt_);
    const physics::StepStatus st = rig_.step();
    ++step_;
    return !rig_.failed(r_, st, step_, touched_);
  }

  // Scores this frame with its `raw` reward: the low-pass (reward_time_constant, 0 for no
  // frame touching), the best frame (`on_best` called when it is this one), the first touch,
  // the closest approach.
  template <class OnBest>
  void score(double raw, OnBest&& on_best) {
    filtered_ += filter_gain_ * (raw - filtered_);
    const double reward = raw > 0 ? (cfg_.reward_time_constant > 0 ? filtered_ : raw) : 0.0;
    if (reward > r_.best_reward) {
      r_.best_reward = reward;
      r_.best_joints = rig_.motor_state().head<3>();
      r_.best_time = time();
      r_.best_total_touch = rig_.touch().readings().total_touch;
      best_target_ = rig_.target_pose();
      on_best();
    }
    if (reward > 0 && !touched_) {
      touched_ = true;
      first_touch_ = step_;
      r_.first_touch_time = time();
    }
    rig_.track_closest(r_, touched_);
  }

  bool touched() const { return touched_; }
  // Whether touch_window has passed since the first touch.
  bool touch_window_over() const { return touched_ && step_ - first_touch_ >= window_steps_; }

  // The settle test, once a step: true when the arm has been at its goal, with the ramp done
  // and `may_settle`, for settle_hold.
  bool settled(bool may_settle) {
    const bool ok = may_settle && ramp_.done(time()) && rig_.arm_at_goal();
    if (ok && !inside_) inside_since_ = step_;
    inside_ = ok;
    return inside_ && step_ - inside_since_ >= hold_steps_;
  }

  // The end of the reach: touched (unless failed), the best frame's target and where the
  // retina would have seen it there.
  void finish() {
    if (touched_ && r_.end != TrialEnd::failed) r_.end = TrialEnd::touched;
    r_.touched = touched_ && r_.end != TrialEnd::failed;
    if (r_.end == TrialEnd::failed) r_.best_reward = 0;  // never learnt from
    if (r_.best_reward > 0) {
      r_.best_target_position = best_target_.position;
      r_.best_retina_location = rig_.look_at(best_target_).value_or(r_.retina_location);
    }
  }

 private:
  // The arm DOFs from the ramp at `t`; set_goal_clamped: it can round an ulp past a joint's
  // end (goal_ramp.hpp).
  void follow(double t) {
    control::ArmController& c = rig_.controller();
    body::MotorState g = ramp_.at(t);
    constexpr int closure = int(body::Dof::closure);
    g[closure] = c.goal()[closure];
    c.set_goal_clamped(g);
  }

  TrialRig& rig_;
  TrialResult& r_;
  const TrialConfig& cfg_;
  const double dt_;
  const std::uint64_t max_steps_, hold_steps_, window_steps_;
  const double filter_gain_;
  GoalRamp ramp_;
  std::uint64_t step_ = 0, first_touch_ = 0, inside_since_ = 0;
  bool touched_ = false, inside_ = false;
  double filtered_ = 0;
  physics::Pose best_target_;
};

}  // namespace graspling::experiment::detail
