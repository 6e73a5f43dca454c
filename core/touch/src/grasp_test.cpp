#include "graspling/touch/grasp_test.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "graspling/common/errors.hpp"

namespace graspling::touch {

using namespace physics;

void validate(const GraspTestConfig& c) {
  schema::check(c, "GraspTestConfig");
}

GraspTestResult run_grasp_test(World& world, const body::HandArm& arm,
                               control::ArmController& controller, body::FingerPads& pads,
                               TouchSystem& touch, BodyId target,
                               const std::function<void()>& release, const GraspTestConfig& cfg,
                               GraspReflex* reflex, const std::atomic<bool>* cancel) {
  validate(cfg);
  GraspTestResult r;
  const double dt = world.config().time_step;
  // Whole numbers of steps below 2^31 for the phases (10^9 each at most).
  const std::pair<double, const char*> phases[] = {{cfg.settle_time, "GraspTestConfig.settle_time"},
                                                   {cfg.lift_time, "GraspTestConfig.lift_time"},
                                                   {cfg.hold_time, "GraspTestConfig.hold_time"}};
  for (const auto& [seconds, field] : phases) physics::require_steps(seconds, dt, field);
  JointStates js;
  std::vector<double> torques(world.joint_slot_count(), 0.0);
  if (release) release();
  touch.read(world);
  world.read_joint_states(js);
  auto one_step = [&]() {
    ++r.steps;  // counted before the step, as World::step_count counts a failed step too
    controller.update(js, dt, torques);
    world.set_joint_torques(torques);
    const StepStatus s = touch.step(world, pads);
    world.read_joint_states(js);
    if (reflex) reflex->update(touch, dt, controller);
    return s;
  };
  const int settle = int(std::lround(cfg.settle_time / dt));
  const auto cancelled = [&] {
    if (!cancel || !cancel->load(std::memory_order_relaxed)) return false;
    r.reason = "cancelled";
    return true;
  };
  for (int i = 0; i < settle; ++i)
    if (cancelled())
      return r;
    else if (StepStatus s = one_step(); !s.ok()) {
      r.status = s;
      r.reason = "the simulation failed while settling";
      return r;
    }
  const body::MotorState start_goal = controller.goal();
  const Pose palm0 = touch.body_states().pose_of(arm.palm_body().index);
  const Vec3 target0 = touch.body_states().position_of(target.index);
  const Vec3 in_palm0 = palm0.inverse().transform_point(target0);
  const int lift = int(std::lround(cfg.lift_time / dt));
  const int total = lift + int(std::lround(cfg.hold_time / dt));
  const long grace = std::lround(cfg.grace_time / dt);
  const double contact = touch.config().contact_threshold;
  r.contact_kept = true;
  std::vector<double> filtered(touch.readings().slip.size(), 0.0);
  const double alpha =
      cfg.slip_time_constant > 0 ? std::min(1.0, dt / cfg.slip_time_constant) : 1.0;
  r.min_thumb_touch = r.min_finger_touch = 1e300;
  const double slip_threshold = touch.config().slip_threshold;
  for (int i = 0; i < total; ++i) {
    if (cancelled()) return r;
    body::MotorState g = controller.goal();
    const double f = std::min(1.0, double(i + 1) / lift);
    g[int(body::Dof::shoulder_pitch)] =
        start_goal[int(body::Dof::shoulder_pitch)] - f * cfg.lift_angle;
    controller.set_goal_clamped(g);
    if (StepStatus s = one_step(); !s.ok()) {
      r.status = s;
      r.reason = "the simulation failed during the lift";
      return r;
    }
    const TouchReadings& tr = touch.readings();
    r.max_deviation = std::max(r.max_deviation, tr.max_deviation);
    for (std::size_t k = 0; k < filtered.size(); ++k)
      filtered[k] += alpha * (tr.slip[k] - filtered[k]);
    if (i < grace) continue;
    double thumb = 0, finger = 0;
    for (int p = 0; p < touch.pad_count(); ++p)
      (touch.is_thumb_pad(p) ? thumb : finger) =
          std::max(touch.is_thumb_pad(p) ? thumb : finger, touch.pad_touch(p));
    r.min_thumb_touch = std::min(r.min_thumb_touch, thumb);
    r.min_finger_touch = std::min(r.min_finger_touch, finger);
    if (thumb <= contact || finger <= contact) r.contact_kept = false;
    r.max_raw_slip = std::max(r.max_raw_slip, tr.max_slip);
    for (double f : filtered) r.max_slip = std::max(r.max_slip, f);
    if (cfg.stop_when_decided && (!r.contact_kept || r.max_slip > slip_threshold) &&
        i + 1 < total) {
      r.stopped_early = true;  // the rest cannot make it stable
      break;
    }
  }
  const Pose palm1 = touch.body_states().pose_of(arm.palm_body().index);
  const Vec3 target1 = touch.body_states().position_of(target.index);
  r.drift = (palm1.inverse().transform_point(target1) - in_palm0).norm();
  r.target_rise = target1.z() - target0.z();
  r.hand_rise = palm1.position.z() - palm0.position.z();
  r.no_slip = r.max_slip <= slip_threshold;
  r.stayed = r.drift <= cfg.max_drift && r.target_rise > 0.5 * r.hand_rise;
  r.stable = r.contact_kept && r.no_slip && r.stayed;
  if (r.stable)
    r.reason = "stable";
  else if (!r.stayed)
    r.reason = "the target left the hand";
  else if (!r.contact_kept)
    r.reason = "thumb or finger pads lost contact";
  else
    r.reason = "slip above the threshold";
  return r;
}

}  // namespace graspling::touch
