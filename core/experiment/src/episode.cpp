#include "graspling/experiment/episode.hpp"

#include <chrono>
#include <string>
#include <utility>

#include "graspling/common/errors.hpp"
#include "trial_runs.hpp"

namespace graspling::experiment {

namespace {
enum class State { fresh, stepping, over };
}  // namespace

struct Episode::Impl {
  Impl(std::shared_ptr<const TrialSetup> s, const scene::TargetSample& w,
       const scene::PresenterConfig& hold)
      : t0(std::chrono::steady_clock::now()),
        clock(t0),
        setup(std::move(s)),
        where(w),
        rig(*setup, where, hold) {
    begun.target_position = where.position;
    begun.build_time = detail::seconds_since(t0);
    clock.charge(begun.cost.build, rig.world());
    seen = rig.begin(begun).has_value();
  }

  // Refuses `what` unless the episode is still as it was built.
  void require_fresh(const char* what) const {
    if (state != State::fresh)
      throw Error(std::string("Episode.") + what +
                  ": only on an episode not yet stepped or finished (make a new Episode)");
  }
  void require_live(const char* what) const {
    if (state == State::over)
      throw Error(std::string("Episode.") + what +
                  (failed ? ": the episode failed (its last step's status says why)"
                          : ": the episode is over (make a new Episode)"));
  }

  std::chrono::steady_clock::time_point t0;
  detail::CostClock clock;
  std::shared_ptr<const TrialSetup> setup;  // before rig: the rig refers to it
  scene::TargetSample where;
  detail::TrialRig rig;
  TrialResult begun;  // what the trial recorded before its reach
  bool seen = false;
  State state = State::fresh;
  bool failed = false;
  std::uint64_t steps = 0;
};

Episode::Episode(std::shared_ptr<const TrialSetup> setup, const scene::TargetSample& where,
                 const scene::PresenterConfig* presenter) {
  if (!setup) throw ConfigError("Episode.setup", "must be a trial setup, got none");
  const scene::PresenterConfig hold = presenter ? *presenter : setup->config.presenter;
  impl_ = std::make_unique<Impl>(std::move(setup), where, hold);
}
Episode::~Episode() = default;
Episode::Episode(Episode&&) noexcept = default;
Episode& Episode::operator=(Episode&&) noexcept = default;

const TrialSetup& Episode::setup() const {
  return *impl_->setup;
}
const scene::TargetSample& Episode::where() const {
  return impl_->where;
}
bool Episode::seen() const {
  return impl_->seen;
}
const Eigen::Vector3d& Episode::retina_location() const {
  return impl_->begun.retina_location;
}

TrialResult Episode::reach_to_touch(const Eigen::Vector3d& goal) {
  Impl& e = *impl_;
  e.require_fresh("reach_to_touch");
  e.state = State::over;
  TrialResult r = e.begun;
  if (!e.seen) {
    e.clock.charge(r.cost.reach, e.rig.world());
    r.wall_time = detail::seconds_since(e.t0);
    return r;
  }
  detail::reach_to_touch(
      e.rig, r, [&goal](const Eigen::Vector3d&) { return goal; }, e.clock, e.t0, nullptr);
  e.steps = r.steps;
  return r;
}

GraspTrialResult Episode::reach_to_grasp(const GraspTrialConfig& config,
                                         const Eigen::Vector3d& goal,
                                         const Eigen::Vector3d& perturbation) {
  Impl& e = *impl_;
  e.require_fresh("reach_to_grasp");
  validate(config);
  e.state = State::over;
  GraspTrialResult out;
  out.reach = e.begun;
  if (!e.seen) {
    e.clock.charge(out.reach.cost.reach, e.rig.world());
    out.reach.wall_time = detail::seconds_since(e.t0);
    return out;
  }
  detail::reach_to_grasp(
      e.rig, out, config, [&goal](const Eigen::Vector3d&) { return goal; },
      [&perturbation](const Eigen::Vector3d&) { return perturbation; }, e.clock, e.t0, nullptr);
  e.steps = out.reach.steps;
  return out;
}

void Episode::set_goal(const body::MotorState& goal) {
  Impl& e = *impl_;
  e.require_live("set_goal");
  if (!goal.allFinite()) throw ConfigError("Episode.set_goal", "the goal must be finite");
  e.rig.controller().set_goal_clamped(goal);
}

// The controller's own goal: what the trial's ramps and the grasp test set, not only set_goal.
const body::MotorState& Episode::goal() const {
  return impl_->rig.controller().goal();
}

physics::StepStatus Episode::step() {
  Impl& e = *impl_;
  e.require_live("step");
  e.state = State::stepping;
  const physics::StepStatus st = e.rig.step();
  ++e.steps;
  if (!st.ok() || !e.rig.touch().readings().intact) {
    e.failed = true;
    e.state = State::over;
  }
  return st;
}

bool Episode::failed() const {
  return impl_->failed;
}
bool Episode::over() const {
  return impl_->state == State::over;
}
std::uint64_t Episode::steps() const {
  return impl_->steps;
}
double Episode::time() const {
  return double(impl_->steps) * impl_->rig.dt();
}
double Episode::time_step() const {
  return impl_->rig.dt();
}
body::MotorState Episode::motor_state() const {
  return impl_->rig.motor_state();
}

body::MotorState Episode::motor_rate() const {
  Impl& e = *impl_;
  physics::JointStates js;
  e.rig.world().read_joint_states(js);
  return e.rig.arm().motor_rate(js);
}

const touch::TouchSystem& Episode::touch() const {
  return impl_->rig.touch();
}

touch::TactileReward Episode::reward() const {
  return touch::tactile_reward(impl_->rig.touch(), impl_->setup->config.reward);
}

double Episode::whole_hand_reward() const {
  const TrialConfig& cfg = impl_->setup->config;
  return touch::tactile_reward(touch::whole_hand_touch(impl_->rig.touch(), cfg.reward), 0.0, 0.0,
                               cfg.touch.contact_threshold, cfg.reward)
      .value;
}

physics::Pose Episode::target_pose() const {
  return impl_->rig.target_pose();
}
physics::Vec3 Episode::hand_point() const {
  return impl_->rig.hand_point();
}
double Episode::target_shift() const {
  return impl_->rig.target_shift();
}

touch::GraspTestResult Episode::test_grasp(const touch::GraspTestConfig& config) {
  Impl& e = *impl_;
  e.require_live("test_grasp");
  touch::validate(config);
  e.state = State::over;
  detail::TrialRig& rig = e.rig;
  touch::GraspTestResult res = touch::run_grasp_test(
      rig.world(), rig.arm(), rig.controller(), rig.pads(), rig.touch(), rig.target(),
      [&rig] { rig.presenter().release(); }, config);
  e.steps += std::uint64_t(res.steps);
  if (!res.status.ok()) e.failed = true;
  return res;
}

const physics::World& Episode::world() const {
  return impl_->rig.world();
}

std::vector<Episode::Body> Episode::bodies() const {
  const physics::World& w = impl_->rig.world();
  std::vector<Body> out;
  out.reserve(w.body_count());
  for (std::uint32_t slot = 0; slot < w.body_slot_count(); ++slot) {
    const physics::BodyId id = w.body_at(slot);
    if (id.is_null()) continue;
    out.push_back({id, slot, w.body_name(id), w.body_shape(id), w.body_motion(id)});
  }
  return out;
}

const physics::BodyStates& Episode::body_states() const {
  return impl_->rig.touch().body_states();
}

void Episode::watch(std::function<void()> observer, int every_steps) {
  if (every_steps < 1)
    throw ConfigError("Episode.watch.every_steps",
                      "must be at least 1, got " + std::to_string(every_steps));
  touch::TouchSystem& touch = impl_->rig.touch();
  if (!observer) {
    touch.set_step_hook({});
    return;
  }
  touch.set_step_hook([f = std::move(observer), every_steps, n = 0]() mutable {
    if (++n == every_steps) {
      n = 0;
      f();
    }
  });
}

}  // namespace graspling::experiment
