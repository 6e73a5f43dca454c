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
#include "trial_runs.hpp"

namespace graspling::experiment {

using namespace physics;
using detail::seconds_since;

namespace {}  // namespace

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
  schema::check(c, "TrialConfig");  // every field's range, its sections' too
  // A trial's step is shorter than a world's may be: the pads' springs are stable at 1 ms
  // with a 3x margin, and a step under 10 us makes a trial of hundreds of thousands of steps.
  if (!(c.world.time_step >= 1e-5 && c.world.time_step <= 0.01))
    throw ConfigError(
        "TrialConfig.world.time_step",
        "must be in [1e-05, 0.01] s for a trial, got " + std::to_string(c.world.time_step));
  require_steps(c.timeout, c.world.time_step, "TrialConfig.timeout");
  require_steps(c.settle_hold, c.world.time_step, "TrialConfig.settle_hold");
  require_steps(c.touch_window, c.world.time_step, "TrialConfig.touch_window");
  body::validate(c.pads);       // the lattice's shape
  body::validate(c.pad_sleep);  // its distances' order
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
  TrialResult r;
  r.target_position = where.position;

  // A fresh world per trial: every trial starts from the same state, bit for bit.
  detail::CostClock clock(t0);
  detail::TrialRig rig(setup, where, setup.config.presenter);
  r.build_time = seconds_since(t0);
  clock.charge(r.cost.build, rig.world());
  if (!rig.begin(r)) {
    clock.charge(r.cost.reach, rig.world());
    r.wall_time = seconds_since(t0);
    return r;
  }
  detail::reach_to_touch(rig, r, goal_of, clock, t0, cancel);
  return r;
}

namespace detail {

void reach_to_touch(TrialRig& rig, TrialResult& r, const GoalProvider& goal_of, CostClock& clock,
                    std::chrono::steady_clock::time_point t0, const std::atomic<bool>* cancel) {
  const TrialConfig& cfg = rig.config();
  ReachLoop loop(rig, r);
  // Carried on past the goal along the line from rest through it (goal_extension); the PID's
  // goal moves there along a minimum-jerk ramp from rest over reach_time.
  loop.ramp_to(loop.aim(goal_of(r.retina_location)));
  while (!loop.out_of_time()) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return;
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
}

}  // namespace detail

}  // namespace graspling::experiment
