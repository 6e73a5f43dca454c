#include "graspling/experiment/trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "graspling/body/hand_arm.hpp"
#include "graspling/experiment/hand_gap.hpp"
#include "graspling/physics/errors.hpp"

namespace graspling::experiment {

using namespace physics;

namespace {

void require_positive(double v, const char* field, const char* unit) {
  if (!(v > 0) || !std::isfinite(v))
    throw ConfigError(field, std::string("must be > 0 ") + unit + ", got " + std::to_string(v));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

const char* to_string(TrialEnd end) {
  switch (end) {
    case TrialEnd::settled:
      return "settled";
    case TrialEnd::timeout:
      return "timeout";
    case TrialEnd::touched:
      return "touched";
    case TrialEnd::unseen:
      return "unseen";
    case TrialEnd::failed:
      return "failed";
  }
  return "?";
}

scene::PresenterConfig TrialConfig::default_presenter() {
  scene::PresenterConfig p;
  p.max_force = 2.0;
  return p;
}

void validate(const TrialConfig& c) {
  require_positive(c.world.time_step, "TrialConfig.world.time_step", "s");
  require_positive(c.timeout, "TrialConfig.timeout", "s");
  require_positive(c.settle_tolerance, "TrialConfig.settle_tolerance", "rad");
  require_positive(c.settle_velocity, "TrialConfig.settle_velocity", "rad/s");
  if (!(c.settle_hold >= 0) || !std::isfinite(c.settle_hold))
    throw ConfigError("TrialConfig.settle_hold",
                      "must be >= 0 s, got " + std::to_string(c.settle_hold));
  if (!(c.reach_time >= 0) || !std::isfinite(c.reach_time))
    throw ConfigError("TrialConfig.reach_time",
                      "must be >= 0 s, got " + std::to_string(c.reach_time));
  if (!(c.touch_window >= 0) || !std::isfinite(c.touch_window))
    throw ConfigError("TrialConfig.touch_window",
                      "must be >= 0 s, got " + std::to_string(c.touch_window));
  if (!c.hand_point.allFinite())
    throw ConfigError("TrialConfig.hand_point", "must be finite (m, palm frame)");
  scene::validate(c.presenter);
  body::validate(c.pads);
  body::validate(c.pad_sleep);
  touch::validate(c.touch);
  touch::validate(c.reward);
}

TrialSetup TrialSetup::create(const BackendRegistry& registry, const std::string& backend,
                              std::shared_ptr<const body::ArmModel> arm,
                              const scene::TargetSpec& target, const vision::RetinaSpec& retina,
                              const TrialConfig& config) {
  return create(registry, backend, std::move(arm),
                control::ArmControllerConfig::for_backend(backend), target, retina, config);
}

TrialSetup TrialSetup::create(const BackendRegistry& registry, const std::string& backend,
                              std::shared_ptr<const body::ArmModel> arm,
                              const control::ArmControllerConfig& pid,
                              const scene::TargetSpec& target, const vision::RetinaSpec& retina,
                              const TrialConfig& config) {
  validate(config);
  control::validate(pid);
  if (!arm) throw ConfigError("TrialSetup.arm", "must be an arm model, got none");
  (void)registry.info(backend);  // BackendError naming it and listing the others
  TrialSetup s{&registry,
               backend,
               std::move(arm),
               scene::Target::create(target),
               vision::Retina::create(retina),
               pid,
               config};
  return s;
}

TrialResult run_trial(const TrialSetup& setup, const scene::TargetSample& where,
                      const GoalProvider& goal_of) {
  const auto t0 = std::chrono::steady_clock::now();
  const TrialConfig& cfg = setup.config;
  TrialResult r;
  r.target_position = where.position;

  // A fresh world per trial: every trial starts from the same state, bit for bit.
  std::unique_ptr<World> world = setup.registry->create(setup.backend, cfg.world);
  const body::MotorState rest = setup.arm->spec().rest;
  const body::HandArm arm = body::HandArm::build(*world, setup.arm, rest);
  body::FingerPads pads = body::FingerPads::build(*world, arm, cfg.pads, cfg.pad_sleep);
  scene::Presenter presenter = scene::Presenter::create(cfg.presenter);
  const BodyId target =
      presenter.present(*world, setup.target, {where.position, where.orientation});
  pads.watch(target, setup.target.bounding_radius());
  touch::TouchSystem touch(&arm, pads, cfg.touch);
  control::ArmController controller(arm, setup.pid);
  controller.set_goal(rest);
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
  // The gap is measured to the target where it was presented: what the retina saw and the
  // network aims at; a shove by the arm neither shrinks nor grows a miss (docs/experiment.md).
  const HandGap gap = HandGap::create(arm, pads, setup.target.shape());
  const Pose presented{where.position, where.orientation};
  r.closest_distance = gap.distance(touch.body_states(), presented);
  r.closest_point_distance = (hand_point() - where.position).norm();
  r.final_hand = hand_point();
  {
    const body::MotorState q = arm.motor_state(js);
    r.closest_joints = q.head<3>();
  }
  if (!r.seen) {
    r.end = TrialEnd::unseen;
    r.wall_time = seconds_since(t0);
    return r;
  }
  r.retina_location = *frame.location();
  r.goal = goal_of(r.retina_location);
  body::MotorState goal = rest;
  goal.head<3>() = r.goal;
  controller.set_goal_clamped(goal);
  r.goal = controller.goal().head<3>();
  goal = controller.goal();
  // The PID's goal along the way: a minimum-jerk blend from rest to the goal over reach_time.
  auto goal_at = [&](double t) {
    const double u = std::min(1.0, t / cfg.reach_time);
    const double blend = u * u * u * (10 + u * (-15 + 6 * u));
    body::MotorState g = rest + blend * (goal - rest);
    return g;
  };
  if (cfg.reach_time > 0) controller.set_goal(goal_at(0));

  // The hinges the goal sets (shoulder yaw, pitch, elbow), for the settle test.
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
  const std::uint64_t window_steps = std::uint64_t(std::ceil(cfg.touch_window / dt - 1e-9));
  const std::uint64_t ramp_steps = std::uint64_t(std::ceil(cfg.reach_time / dt - 1e-9));
  const auto& joint_goals = controller.joint_goals();
  std::uint64_t inside_since = 0, first_touch = 0;
  bool inside = false, touched = false;
  r.end = TrialEnd::timeout;
  std::uint64_t step = 0;
  while (step < max_steps) {
    if (step < ramp_steps) controller.set_goal(goal_at(double(step + 1) * dt));
    controller.update(js, dt, torques);
    world->set_joint_torques(torques);
    presenter.apply(*world, touch.body_states());
    const StepStatus st = touch.step(*world, pads);
    ++step;
    world->read_joint_states(js);
    const auto& rd = touch.readings();
    if (!st.ok() || !rd.intact) {
      r.end = TrialEnd::failed;
      r.status = st;
      r.failed_step = int(step);
      r.pads_intact = rd.intact;
      r.touched_before_failure = touched;
      break;
    }
    const body::MotorState q = arm.motor_state(js);
    r.closest_point_distance =
        std::min(r.closest_point_distance, (hand_point() - where.position).norm());
    r.target_max_shift =
        std::max(r.target_max_shift,
                 (touch.body_states().position_of(target.index) - where.position).norm());
    // Stage 1's reward: the touch of the whole hand, every part summed (paper §5), graded
    // as a touch (no opposition bonus: the fingers do not move).
    const double reward =
        touch::tactile_reward(rd.total_touch, 0.0, 0.0, cfg.touch.contact_threshold, cfg.reward)
            .value;
    if (reward > r.best_reward) {
      r.best_reward = reward;
      r.best_joints = q.head<3>();
      r.best_time = double(step) * dt;
      r.best_total_touch = rd.total_touch;
    }
    if (reward > 0 && !touched) {
      touched = true;
      first_touch = step;
      r.first_touch_time = double(step) * dt;
    }
    if (touched) {
      if (r.closest_distance > 0) r.closest_joints = q.head<3>();
      r.closest_distance = 0;  // touching: no gap, whatever the shove
    } else if (r.closest_distance > 0) {
      const double d = gap.distance(touch.body_states(), presented, r.closest_distance);
      if (d < r.closest_distance) {
        r.closest_distance = d;
        r.closest_joints = q.head<3>();
      }
    }
    if (touched) {
      if (step - first_touch >= window_steps) {
        r.end = TrialEnd::touched;
        break;
      }
      continue;
    }
    bool ok = true;
    for (const auto& [j, slot] : arm_joints)
      ok = ok && std::abs(joint_goals[j] - js.angle[slot]) < cfg.settle_tolerance &&
           std::abs(js.velocity[slot]) < cfg.settle_velocity;
    ok = ok && step >= ramp_steps;  // settled only at the final goal
    if (ok && !inside) inside_since = step;
    inside = ok;
    if (inside && step - inside_since >= hold_steps) {
      r.end = TrialEnd::settled;
      break;
    }
  }
  if (touched && r.end != TrialEnd::failed) r.end = TrialEnd::touched;
  r.touched = touched && r.end != TrialEnd::failed;
  if (r.end == TrialEnd::failed) r.best_reward = 0;  // never learnt from
  r.steps = step;
  r.duration = double(step) * dt;
  r.final_hand = hand_point();
  r.wall_time = seconds_since(t0);
  return r;
}

}  // namespace graspling::experiment
