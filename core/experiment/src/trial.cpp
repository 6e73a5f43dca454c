#include "graspling/experiment/trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "graspling/body/hand_arm.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/hand_gap.hpp"
#include "reach_loop.hpp"

namespace graspling::experiment {

using namespace physics;
using detail::seconds_since;

namespace {

void require_positive(double v, const char* field, const char* unit) {
  if (!(v > 0) || !std::isfinite(v))
    throw ConfigError(field, std::string("must be > 0 ") + unit + ", got " + std::to_string(v));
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

int default_solver_iterations(const physics::BackendRegistry& registry,
                              const std::string& backend) {
  const int n = registry.info(backend).defaults.solver_iterations;
  return n > 0 ? n : physics::WorldConfig{}.solver_iterations;
}

physics::WorldConfig TrialConfig::default_world() {
  physics::WorldConfig w;
  w.solver_iterations = 0;  // the backend's: default_solver_iterations
  return w;
}

scene::PresenterConfig TrialConfig::default_presenter() {
  scene::PresenterConfig p;
  p.max_force = 2.0;
  return p;
}

void validate(const TrialConfig& c) {
  require_positive(c.world.time_step, "TrialConfig.world.time_step", "s");
  if (c.world.solver_iterations < 0 || c.world.solver_iterations > 1000)
    throw ConfigError("TrialConfig.world.solver_iterations",
                      "must be in [0, 1000] (0: the backend's default), got " +
                          std::to_string(c.world.solver_iterations));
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
  require_steps(c.timeout, c.world.time_step, "TrialConfig.timeout");
  require_steps(c.settle_hold, c.world.time_step, "TrialConfig.settle_hold");
  require_steps(c.touch_window, c.world.time_step, "TrialConfig.touch_window");
  scene::validate(c.presenter);
  body::validate(c.pads);
  body::validate(c.pad_sleep);
  touch::validate(c.touch);
  touch::validate(c.reward);
  require_positive(c.state_check.max_chain_gap, "TrialConfig.state_check.max_chain_gap", "m");
  require_positive(c.state_check.max_depth, "TrialConfig.state_check.max_depth", "m");
  if (!(c.state_check.joint_slack >= 0) || !std::isfinite(c.state_check.joint_slack))
    throw ConfigError("TrialConfig.state_check.joint_slack",
                      "must be >= 0 rad, got " + std::to_string(c.state_check.joint_slack));
  if (!(c.goal_extension >= 0 && c.goal_extension <= 1))
    throw ConfigError("TrialConfig.goal_extension",
                      "must be in [0, 1] rad, got " + std::to_string(c.goal_extension));
  if (!(c.reward_time_constant >= 0) || !std::isfinite(c.reward_time_constant))
    throw ConfigError("TrialConfig.reward_time_constant",
                      "must be >= 0 s, got " + std::to_string(c.reward_time_constant));
}

TrialSetup TrialSetup::create(const BackendRegistry& registry, const std::string& backend,
                              std::shared_ptr<const body::ArmModel> arm,
                              const scene::TargetSpec& target, const vision::RetinaSpec& retina,
                              const TrialConfig& config) {
  return create(registry, backend, std::move(arm),
                control::ArmControllerConfig::for_backend(registry.info(backend)), target, retina,
                config);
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
  if (s.config.world.solver_iterations == 0)
    s.config.world.solver_iterations = default_solver_iterations(registry, backend);
  return s;
}

TrialResult run_trial(const TrialSetup& setup, const scene::TargetSample& where,
                      const GoalProvider& goal_of, const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  const TrialConfig& cfg = setup.config;
  TrialResult r;
  r.target_position = where.position;

  // A fresh world per trial: every trial starts from the same state, bit for bit.
  detail::CostClock clock(t0);
  detail::TrialRig rig(setup, where, cfg.presenter);
  r.build_time = seconds_since(t0);
  clock.charge(r.cost.build, rig.world());
  if (!rig.begin(r)) {
    clock.charge(r.cost.reach, rig.world());
    r.wall_time = seconds_since(t0);
    return r;
  }
  detail::ReachLoop loop(rig, r);
  // Carried on past the goal along the line from rest through it (goal_extension); the PID's
  // goal moves there along a minimum-jerk ramp from rest over reach_time.
  loop.ramp_to(loop.aim(goal_of(r.retina_location)));
  while (!loop.out_of_time()) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return r;
    if (!loop.step()) break;
    // Stage 1's reward: the touch of the whole hand, every part summed (paper §5; the backs
    // weighted by TactileRewardConfig::back_weight), graded as a touch (no opposition bonus:
    // the fingers do not move).
    const double raw = touch::tactile_reward(touch::whole_hand_touch(rig.touch(), cfg.reward), 0.0,
                                             0.0, cfg.touch.contact_threshold, cfg.reward)
                           .value;
    loop.score(raw, [] {});
    if (loop.touched()) {
      if (loop.touch_window_over()) break;
      continue;
    }
    if (loop.settled(true)) {
      r.end = TrialEnd::settled;
      break;
    }
  }
  rig.check_state(r);
  loop.finish();
  clock.charge(r.cost.reach, rig.world());
  rig.finish(r, loop.steps(), t0);
  return r;
}

}  // namespace graspling::experiment
