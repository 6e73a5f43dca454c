#include "graspling/experiment/grasp_trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "graspling/body/hand_arm.hpp"
#include "graspling/physics/errors.hpp"

namespace graspling::experiment {

using namespace physics;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void validate(const GraspTrialConfig& c) {
  auto positive = [](double v, const char* field, const char* unit) {
    if (!(v > 0) || !std::isfinite(v))
      throw ConfigError(field, std::string("must be > 0 ") + unit + ", got " + std::to_string(v));
  };
  positive(c.removal_distance, "GraspTrialConfig.removal_distance", "m");
  positive(c.removal_timeout, "GraspTrialConfig.removal_timeout", "s");
  positive(c.close_time, "GraspTrialConfig.close_time", "s");
  scene::validate(c.presenter);
  touch::validate(c.reflex);
  touch::validate(c.test);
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
                                 const PerturbationProvider& perturb_of) {
  const auto t0 = std::chrono::steady_clock::now();
  const TrialConfig& cfg = setup.config;
  GraspTrialResult out;
  TrialResult& r = out.reach;
  r.target_position = where.position;

  std::unique_ptr<World> world = setup.registry->create(setup.backend, cfg.world);
  const body::MotorState rest = setup.arm->spec().rest;
  const body::HandArm arm = body::HandArm::build(*world, setup.arm, rest);
  body::FingerPads pads = body::FingerPads::build(*world, arm, cfg.pads, cfg.pad_sleep);
  scene::Presenter presenter = scene::Presenter::create(gc.presenter);
  const BodyId target =
      presenter.present(*world, setup.target, {where.position, where.orientation});
  pads.watch(target, setup.target.bounding_radius());
  touch::TouchSystem touch(&arm, pads, cfg.touch);
  control::ArmController controller(arm, setup.pid);
  controller.set_goal(rest);
  touch::GraspReflex reflex(gc.reflex);
  std::vector<double> torques(world->joint_slot_count(), 0.0);
  JointStates js;
  world->read_joint_states(js);
  touch.read(*world);
  r.build_time = seconds_since(t0);

  vision::RetinaFrame frame;
  setup.retina.look(setup.target.surface(), touch.body_states().pose_of(target.index), frame);
  r.seen = frame.seen();
  const BodyId palm = arm.palm_body();
  auto hand_point = [&] {
    return touch.body_states().pose_of(palm.index).transform_point(cfg.hand_point);
  };
  r.closest_distance = (hand_point() - where.position).norm();
  r.closest_joints = arm.motor_state(js).head<3>();
  r.final_hand = hand_point();
  if (!r.seen) {
    r.end = TrialEnd::unseen;
    r.wall_time = seconds_since(t0);
    return out;
  }
  r.retina_location = *frame.location();
  r.goal = goal_of(r.retina_location);
  body::MotorState goal = rest;
  goal.head<3>() = r.goal;
  controller.set_goal_clamped(goal);
  r.goal = controller.goal().head<3>();
  goal = controller.goal();
  out.perturbation = perturb_of(r.goal);
  body::MotorState perturbed = goal;
  perturbed.head<3>() += out.perturbation;
  controller.set_goal_clamped(perturbed);
  bool perturbing = true;
  auto remove_perturbation = [&](double t) {
    if (!perturbing) return;
    perturbing = false;
    out.removal_time = t;
    body::MotorState g = goal;
    g[4] = controller.goal()[4];  // the reflex owns the closure
    controller.set_goal_clamped(g);
  };

  std::vector<std::pair<std::size_t, std::uint32_t>> arm_joints;  // (joint index, slot)
  {
    const auto& links = setup.arm->links();
    const auto& jl = setup.arm->jointed_links();
    for (std::size_t j = 0; j < arm.joints().size(); ++j)
      if (links[jl[j]].dof >= 0 && links[jl[j]].dof < 3)
        arm_joints.emplace_back(j, arm.joints()[j].index);
  }

  const double dt = world->config().time_step;
  const std::uint64_t max_steps = std::uint64_t(std::ceil(cfg.timeout / dt - 1e-9));
  const std::uint64_t hold_steps = std::uint64_t(std::ceil(cfg.settle_hold / dt - 1e-9));
  const auto& joint_goals = controller.joint_goals();
  std::uint64_t inside_since = 0;
  bool inside = false, closed = false;
  touch::TactileReward last;
  r.end = TrialEnd::timeout;
  std::uint64_t step = 0;
  // The reach: until the reflex has closed the hand, or the arm settles / times out untouched.
  while (true) {
    if (!reflex.triggered() && step >= max_steps) break;
    controller.update(js, dt, torques);
    world->set_joint_torques(torques);
    presenter.apply(*world, touch.body_states());
    const StepStatus st = touch.step(*world, pads);
    ++step;
    world->read_joint_states(js);
    const auto& rd = touch.readings();
    out.max_deviation = std::max(out.max_deviation, rd.max_deviation);
    if (!st.ok() || !rd.intact) {
      r.end = TrialEnd::failed;
      r.status = st;
      r.failed_step = int(step);
      r.pads_intact = rd.intact;
      r.touched_before_failure = r.touched;
      break;
    }
    const double t = double(step) * dt;
    const body::MotorState q = arm.motor_state(js);
    const double d = (hand_point() - where.position).norm();
    if (d < r.closest_distance) {
      r.closest_distance = d;
      r.closest_joints = q.head<3>();
    }
    if (d < gc.removal_distance || t >= gc.removal_timeout) remove_perturbation(t);
    last = touch::tactile_reward(touch, cfg.reward);
    if (last.grade == touch::TouchGrade::opposition) out.opposition = true;
    if (last.value > r.best_reward) {
      r.best_reward = last.value;
      r.best_joints = q.head<3>();
      r.best_time = t;
      r.best_total_touch = rd.total_touch;
      out.grade = last.grade;
    }
    if (last.value > 0) r.touched = true;
    reflex.update(touch, dt, controller);
    if (reflex.triggered()) {
      if (!out.reflex_triggered) {
        out.reflex_triggered = true;
        out.reflex_time = t;
        remove_perturbation(t);  // the hand has arrived
      }
      if (reflex.time_since_trigger() >= gc.close_time) {
        closed = true;
        break;
      }
      continue;
    }
    bool ok = !perturbing;
    for (const auto& [j, slot] : arm_joints)
      ok = ok && std::abs(joint_goals[j] - js.angle[slot]) < cfg.settle_tolerance &&
           std::abs(js.velocity[slot]) < cfg.settle_velocity;
    if (ok && !inside) inside_since = step;
    inside = ok;
    if (inside && step - inside_since >= hold_steps) {
      r.end = TrialEnd::settled;
      break;
    }
  }
  if (r.end != TrialEnd::failed && r.touched) r.end = TrialEnd::touched;

  if (closed) {
    for (int p = 0; p < touch.pad_count(); ++p) {
      double& side = touch.is_thumb_pad(p) ? out.thumb_touch_closed : out.finger_touch_closed;
      side = std::max(side, touch.pad_touch(p));
    }
    out.target_shift_closed =
        (touch.body_states().position_of(target.index) - where.position).norm();
  }
  // The grasp: with the thumb and a finger pad on the target, let go of it and lift.
  if (closed && last.grade == touch::TouchGrade::opposition) {
    const body::MotorState q = arm.motor_state(js);
    out.tested = true;
    out.test = touch::run_grasp_test(
        *world, arm, controller, pads, touch, target, [&] { presenter.release(); }, gc.test,
        &reflex);
    step += std::uint64_t(std::lround(gc.test.settle_time / dt)) +
            std::uint64_t(std::lround(gc.test.lift_time / dt)) +
            std::uint64_t(std::lround(gc.test.hold_time / dt));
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
      r.best_time = double(step) * dt;
    }
  }
  if (r.end == TrialEnd::failed) {
    r.touched = false;
    out.opposition = false;
    r.best_reward = 0;  // never learnt from
    out.grade = touch::TouchGrade::none;
    out.grasped = false;
  }
  if (!perturbing && out.removal_time < 0) out.removal_time = 0;
  out.reward = r.best_reward;
  r.steps = step;
  r.duration = double(step) * dt;
  r.final_hand = hand_point();
  r.wall_time = seconds_since(t0);
  return out;
}

}  // namespace graspling::experiment
