#include "graspling/experiment/grasp_trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "graspling/common/errors.hpp"
#include "reach_loop.hpp"
#include "trial_runs.hpp"

namespace graspling::experiment {

using namespace physics;
using detail::seconds_since;

void validate(const GraspTrialConfig& c) {
  schema::check(c, "GraspTrialConfig");  // its presenter, reflex and test too
}

const char* to_string(ArmAtReflex mode) {
  switch (mode) {
    case ArmAtReflex::reach_on:
      return "reach_on";
    case ArmAtReflex::stop:
      return "stop";
    case ArmAtReflex::until_palm:
      return "until_palm";
  }
  return "?";
}

const char* outcome(const GraspTrialResult& r) {
  if (r.reach.end == TrialEnd::failed) return "failed";
  if (r.reach.end == TrialEnd::unseen) return "unseen";
  if (r.grasped) return "grasped";
  if (r.tested) return "dropped";
  if (r.reflex_triggered) return "no_opposition";
  if (r.reach.touched) return "touched";
  return to_string(r.reach.end);
}

GraspTrialResult run_grasp_trial(const TrialSetup& setup, const GraspTrialConfig& gc,
                                 const scene::TargetSample& where, const GoalProvider& goal_of,
                                 const PerturbationProvider& perturb_of,
                                 const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  GraspTrialResult out;
  TrialResult& r = out.reach;
  r.target_position = where.position;

  detail::CostClock clock(t0);
  detail::TrialRig rig(setup, where, gc.presenter);
  r.build_time = seconds_since(t0);
  clock.charge(r.cost.build, rig.world());
  if (!rig.begin(r)) {
    clock.charge(r.cost.reach, rig.world());
    r.wall_time = seconds_since(t0);
    return out;
  }
  detail::reach_to_grasp(rig, out, gc, goal_of, perturb_of, clock, t0, cancel);
  return out;
}

namespace detail {

void reach_to_grasp(TrialRig& rig, GraspTrialResult& out, const GraspTrialConfig& gc,
                    const GoalProvider& goal_of, const PerturbationProvider& perturb_of,
                    CostClock& clock, std::chrono::steady_clock::time_point t0,
                    const std::atomic<bool>* cancel) {
  const auto cancelled = [cancel] { return cancel && cancel->load(std::memory_order_relaxed); };
  const TrialConfig& cfg = rig.config();
  TrialResult& r = out.reach;
  PhaseCost* phase = &r.cost.reach;  // the phase under way
  control::ArmController& controller = rig.controller();
  touch::TouchSystem& touch = rig.touch();
  detail::ReachLoop loop(rig, r);
  // The reach carried on past the goal as in Stage 1 (TrialConfig::goal_extension).
  const body::MotorState goal = loop.aim(goal_of(r.retina_location));
  out.perturbation = perturb_of(r.goal);
  body::MotorState perturbed = goal;
  perturbed.head<3>() += out.perturbation;
  controller.set_goal_clamped(perturbed);
  perturbed = controller.goal();
  // The goal moves along minimum-jerk ramps (TrialConfig::reach_time): from rest to the
  // perturbed goal, and on removal from where the ramp is to the plain goal. The arm DOFs
  // only: the reflex owns the closure.
  loop.ramp_to(perturbed);
  bool perturbing = true;
  auto remove_perturbation = [&] {
    if (!perturbing) return;
    perturbing = false;
    out.removal_time = loop.time();
    loop.reramp_to(goal);
  };

  bool closed = false;
  touch::TactileReward last;
  touch::GraspReflex reflex(gc.reflex);
  // The palm's hand part, for the seated frame and ArmAtReflex::until_palm (-1: none).
  const auto& parts = touch.part_names();
  const auto palm_it = std::find(parts.begin(), parts.end(), "palm");
  const int palm = palm_it == parts.end() ? -1 : int(palm_it - parts.begin());
  bool arm_held = false;
  // The reach: until the reflex has closed the hand, or the arm settles / times out untouched.
  while (reflex.triggered() || !loop.out_of_time()) {
    if (cancelled()) return;
    const bool ok = loop.step();
    const auto& rd = touch.readings();
    out.max_deviation = std::max(out.max_deviation, rd.max_deviation);
    if (!ok) break;
    const double t = loop.time();
    if (rig.hand_point_distance() < gc.removal_distance || t >= gc.removal_timeout)
      remove_perturbation();
    if (!out.seated && palm >= 0 && rd.part_touch[std::size_t(palm)] > gc.reflex.threshold) {
      out.seated = true;
      out.seated_time = t;
      out.seated_joints = rig.motor_state().head<3>();
      out.seated_location = rig.look().value_or(r.retina_location);
    }
    last = touch::tactile_reward(touch, cfg.reward);
    if (last.grade == touch::TouchGrade::opposition) out.opposition = true;
    loop.score(last.value, [&] { out.grade = last.grade; });
    reflex.update(touch, rig.dt(), controller);
    if (reflex.triggered()) {
      if (!out.reflex_triggered) {
        out.reflex_triggered = true;
        clock.charge(*phase, rig.world());
        phase = &r.cost.close;
        out.reflex_time = t;
        out.reflex_joints = rig.motor_state().head<3>();
        out.reflex_location = rig.look().value_or(r.retina_location);
        const auto& felt = rd.part_touch;
        if (!felt.empty())
          out.reflex_part =
              parts[std::size_t(std::max_element(felt.begin(), felt.end()) - felt.begin())];
        remove_perturbation();  // the hand has arrived
        if (gc.arm_at_reflex == ArmAtReflex::stop) {
          loop.hold();  // hold where it is
          arm_held = true;
        }
      }
      if (gc.arm_at_reflex == ArmAtReflex::until_palm && !arm_held && palm >= 0 &&
          rd.part_touch[std::size_t(palm)] > gc.reflex.threshold) {
        loop.hold();  // seated: hold where it is
        arm_held = true;
      }
      if (reflex.time_since_trigger() >= gc.close_time) {
        closed = true;
        break;
      }
      continue;
    }
    if (loop.settled(!perturbing)) {
      r.end = TrialEnd::settled;
      break;
    }
  }
  loop.finish();
  std::uint64_t step = loop.steps();
  const std::uint64_t closed_step = step;  // the frame the hand had closed in, if it did
  const double dt = rig.dt();

  if (closed) {
    for (int p = 0; p < touch.pad_count(); ++p) {
      double& side = touch.is_thumb_pad(p) ? out.thumb_touch_closed : out.finger_touch_closed;
      side = std::max(side, touch.pad_touch(p));
    }
    out.target_shift_closed = rig.target_shift();
    out.hand_to_axis_closed = rig.hand_point_to_target_axis();
  }
  // The grasp: with the thumb and a finger pad on the target, let go of it and lift.
  if (closed && last.grade == touch::TouchGrade::opposition) {
    const body::MotorState q = rig.motor_state();
    const physics::Pose held = rig.target_pose();
    clock.charge(*phase, rig.world());
    phase = &r.cost.test;
    out.tested = true;
    out.test = touch::run_grasp_test(
        rig.world(), rig.arm(), controller, rig.pads(), touch, rig.target(),
        [&] { rig.presenter().release(); }, gc.test, &reflex, cancel);
    if (cancelled()) return;
    step += std::uint64_t(out.test.steps);
    if (!out.test.status.ok() || out.test.max_deviation > cfg.touch.tear_deviation) {
      r.end = TrialEnd::failed;
      r.status = out.test.status;
      r.pads_intact = out.test.max_deviation <= cfg.touch.tear_deviation;
      r.touched_before_failure = r.touched;
    } else if (out.test.stable) {
      out.grasped = true;
      out.grade = touch::TouchGrade::stable;
      r.best_reward = cfg.reward.stable_reward;
      r.best_joints = q.head<3>();  // the arm state that holds the target
      r.best_target_position = held.position;
      r.best_retina_location = rig.look_at(held).value_or(r.retina_location);
      r.best_time = double(closed_step) * dt;  // that frame's, not the test's end
    }
  }
  rig.check_state(r);
  if (r.end == TrialEnd::failed) {
    r.touched = false;
    out.opposition = false;
    r.best_reward = 0;  // never learnt from
    out.grade = touch::TouchGrade::none;
    out.grasped = false;
  }
  out.reward = r.best_reward;
  clock.charge(*phase, rig.world());
  rig.finish(r, step, t0);
}

}  // namespace detail

}  // namespace graspling::experiment
