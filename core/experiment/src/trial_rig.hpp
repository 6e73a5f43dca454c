#pragma once
// Private: what every trial builds and does, shared by run_trial (Stage 1) and
// run_grasp_trial (Stage 2): a fresh world with the hand/arm, sleeping pads, the presented
// target, touch and the PID; the retina's look; one controlled step; the hand point and the
// hand-target gap; the settle test; the minimum-jerk goal ramp.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "detail.hpp"
#include "goal_ramp.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/experiment/hand_gap.hpp"
#include "graspling/experiment/trial.hpp"
#include "state_check.hpp"

namespace graspling::experiment::detail {

// `goal` carried `extension` rad further along the joint-space line (shoulder yaw, pitch,
// elbow) from `rest` through it (TrialConfig::goal_extension); unchanged at 0 or at rest.
inline body::MotorState extended_goal(const body::MotorState& rest, body::MotorState goal,
                                      double extension) {
  const Eigen::Vector3d from_rest = goal.head<3>() - rest.head<3>();
  if (extension > 0 && from_rest.norm() > 1e-9)
    goal.head<3>() += extension * from_rest.normalized();
  return goal;
}

// The inverse of extended_goal for the arm DOFs: the goal whose extension is `arm` (shoulder
// yaw, pitch, elbow), `extension` rad back along the line from `rest`; `arm` itself when it
// lies within `extension` of rest, where no goal extends to it.
inline Eigen::Vector3d unextended_goal(const body::MotorState& rest, Eigen::Vector3d arm,
                                       double extension) {
  const Eigen::Vector3d from_rest = arm - rest.head<3>();
  if (extension > 0 && from_rest.norm() > extension) arm -= extension * from_rest.normalized();
  return arm;
}

// Splits a trial's wall clock into its phases (TrialCost): each charge() gives the wall time,
// the engine's time and the steps since the one before (or since t0) to a phase.
class CostClock {
 public:
  explicit CostClock(std::chrono::steady_clock::time_point t0) : last_(t0) {}
  void charge(PhaseCost& phase, const physics::World& world) {
    const auto now = std::chrono::steady_clock::now();
    phase.wall += std::chrono::duration<double>(now - last_).count();
    phase.engine += world.engine_time() - engine_;
    phase.steps += world.step_count() - steps_;
    last_ = now;
    engine_ = world.engine_time();
    steps_ = world.step_count();
  }

 private:
  std::chrono::steady_clock::time_point last_;
  double engine_ = 0;
  std::uint64_t steps_ = 0;
};

// One trial's world and everything in it. Not movable: the touch system and the controller
// refer to the arm and pads it owns.
class TrialRig {
 public:
  TrialRig(const TrialSetup& setup, const scene::TargetSample& where,
           const scene::PresenterConfig& hold)
      : setup_(setup),
        where_(where),
        world_(setup.registry->create(setup.backend, setup.config.world)),
        rest_(setup.arm->spec().rest),
        arm_(body::HandArm::build(*world_, setup.arm, rest_)),
        pads_(body::FingerPads::build(*world_, arm_, setup.config.pads, setup.config.pad_sleep)),
        presenter_(scene::Presenter::create(hold)),
        target_(presenter_.present(*world_, setup.target, {where.position, where.orientation})),
        touch_(&arm_, pads_, setup.config.touch),
        controller_(arm_, setup.pid),
        gap_(HandGap::create(arm_, pads_, setup.target.shape())),
        presented_{where.position, where.orientation} {
    pads_.watch(target_, {setup.target.bounding_radius(), setup.target.capsule_half_length(),
                          setup.target.capsule_radius()});
    controller_.set_goal(rest_);
    torques_.assign(world_->joint_slot_count(), 0.0);
    world_->read_joint_states(js_);
    touch_.read(*world_);
    const auto& links = setup.arm->links();
    const auto& jl = setup.arm->jointed_links();
    for (std::size_t j = 0; j < arm_.joints().size(); ++j)
      if (links[jl[j]].dof >= 0 && links[jl[j]].dof < 3)
        arm_joints_.emplace_back(j, arm_.joints()[j].index);
  }
  TrialRig(const TrialRig&) = delete;
  TrialRig& operator=(const TrialRig&) = delete;

  const TrialConfig& config() const { return setup_.config; }
  physics::World& world() { return *world_; }
  const body::HandArm& arm() const { return arm_; }
  body::FingerPads& pads() { return pads_; }
  scene::Presenter& presenter() { return presenter_; }
  physics::BodyId target() const { return target_; }
  touch::TouchSystem& touch() { return touch_; }
  control::ArmController& controller() { return controller_; }
  const body::MotorState& rest() const { return rest_; }
  double dt() const { return world_->config().time_step; }
  body::MotorState motor_state() const { return arm_.motor_state(js_); }

  // What the retina sees of the presented target: its location, or nothing.
  std::optional<Eigen::Vector3d> look() const { return look_at(target_pose()); }
  // What the retina would see of the target at `pose`.
  std::optional<Eigen::Vector3d> look_at(const physics::Pose& pose) const {
    vision::RetinaFrame frame;
    setup_.retina.look(setup_.target.surface(), pose, frame);
    if (!frame.seen()) return std::nullopt;
    return *frame.location();
  }
  // The target's current pose (as the touch system last read it).
  physics::Pose target_pose() const { return touch_.body_states().pose_of(target_.index); }

  // One controlled step: PID torques, the presenter's hold, pads + step + touch readout.
  physics::StepStatus step() {
    controller_.update(js_, dt(), torques_);
    world_->set_joint_torques(torques_);
    presenter_.apply(*world_, touch_.body_states());
    const physics::StepStatus st = touch_.step(*world_, pads_);
    world_->read_joint_states(js_);
    return st;
  }

  // m: the hand point (TrialConfig::hand_point on the palm) to the presented position.
  physics::Vec3 hand_point() const {
    return touch_.body_states()
        .pose_of(arm_.palm_body().index)
        .transform_point(setup_.config.hand_point);
  }
  double hand_point_distance() const { return (hand_point() - where_.position).norm(); }
  // m: the hand-target surface gap to the target as presented (HandGap); `limit` as there.
  // Tracked (HandGap::track): the same value, with the parts that cannot have come nearer
  // than `limit` since they were last measured skipped.
  double gap(double limit = std::numeric_limits<double>::infinity()) {
    return gap_.track(touch_.body_states(), presented_, limit);
  }
  // m: from the hand point to the target's bounding-capsule axis (its body x, clamped to the
  // capsule's half length) where the target now is: about the target's radius when it lies
  // in the hand as the sampler places it, wherever along its length the hand holds it.
  double hand_point_to_target_axis() const {
    const physics::Vec3 local = target_pose().inverse().transform_point(hand_point());
    const double h = setup_.target.capsule_half_length();
    const physics::Vec3 on_axis(std::clamp(local.x(), -h, h), 0.0, 0.0);
    return (local - on_axis).norm();
  }
  // m: how far the target's centre now is from where it was presented.
  double target_shift() const {
    return (touch_.body_states().position_of(target_.index) - where_.position).norm();
  }

  // What every trial records before its reach: whether the retina sees the target (its
  // location, or nothing: then the trial ends unseen), the first gap and hand-point
  // distance, the joints, the hand. The gap is to the target where it was presented: what
  // the retina saw and the network aims at; a shove by the arm neither shrinks nor grows a
  // miss (docs/experiment.md).
  std::optional<Eigen::Vector3d> begin(TrialResult& r) {
    const auto seen = look();
    r.seen = seen.has_value();
    r.closest_distance = gap();
    r.closest_point_distance = hand_point_distance();
    r.closest_joints = motor_state().head<3>();
    r.final_hand = hand_point();
    if (seen)
      r.retina_location = *seen;
    else
      r.end = TrialEnd::unseen;
    return seen;
  }

  // After a step: the closest approach so far (the gap, 0 from the first touch on, with the
  // joints where it was reached) and the hand point's.
  void track_closest(TrialResult& r, bool touched) {
    const body::MotorState q = motor_state();
    r.closest_point_distance = std::min(r.closest_point_distance, hand_point_distance());
    r.target_max_shift = std::max(r.target_max_shift, target_shift());
    if (touched) {
      if (r.closest_distance > 0) r.closest_joints = q.head<3>();
      r.closest_distance = 0;  // touching: no gap, whatever the shove
    } else if (r.closest_distance > 0) {
      const double d = gap(r.closest_distance);
      if (d < r.closest_distance) {
        r.closest_distance = d;
        r.closest_joints = q.head<3>();
      }
    }
  }

  // A step that failed (engine trouble, or a torn pad lattice): records it and returns true.
  bool failed(TrialResult& r, const physics::StepStatus& st, std::uint64_t step,
              bool touched) const {
    const bool intact = touch_.readings().intact;
    if (st.ok() && intact) return false;
    r.end = TrialEnd::failed;
    r.status = st;
    r.failed_step = int(step);
    r.pads_intact = intact;
    r.touched_before_failure = touched;
    return true;
  }

  // After the trial's last step: the final-state check (StateCheckConfig) of a trial that
  // has not failed already. A state that fails it (non-finite, an arm chain pulled apart, a
  // body through another, a joint far past its stop) ends the trial failed, the problem in
  // r.state_problem. Returns true when it failed the trial.
  bool check_state(TrialResult& r) const {
    if (r.end == TrialEnd::failed) return false;
    std::string problem = state_problem();
    if (problem.empty()) return false;
    r.end = TrialEnd::failed;
    r.state_problem = std::move(problem);
    r.touched_before_failure = r.touched || r.best_reward > 0;  // (Stage 1's before finish)
    r.touched = false;
    r.best_reward = 0;  // never learnt from
    return true;
  }

  // What every trial records at its end.
  void finish(TrialResult& r, std::uint64_t steps, std::chrono::steady_clock::time_point t0) const {
    r.steps = steps;
    r.duration = double(steps) * dt();
    r.final_hand = hand_point();
    r.final_joints = motor_state().head<3>();
    r.final_state_hash = physics::state_hash(*world_);
    r.wall_time = seconds_since(t0);
  }

  // Whether the three goal joints are within `tolerance` of their goals and slower than
  // `velocity` (TrialConfig's settle test, one step of it).
  bool arm_at_goal() const {
    const auto& goals = controller_.joint_goals();
    for (const auto& [j, slot] : arm_joints_)
      if (!(std::abs(goals[j] - js_.angle[slot]) < setup_.config.settle_tolerance &&
            std::abs(js_.velocity[slot]) < setup_.config.settle_velocity))
        return false;
    return true;
  }

 private:
  // The final-state check's verdict (state_check.hpp): empty, or what is wrong.
  std::string state_problem() const {
    physics::BodyStates bs;
    world_->read_body_states(bs);
    physics::JointStates js;
    world_->read_joint_states(js);
    std::vector<double> angles;
    arm_.joint_angles(js, angles);
    std::vector<physics::Contact> contacts;
    world_->read_contacts(contacts);
    return detail::state_problem(*setup_.arm, setup_.config.state_check, bs, angles, arm_.bodies(),
                                 contacts);
  }

  const TrialSetup& setup_;
  scene::TargetSample where_;
  std::unique_ptr<physics::World> world_;
  body::MotorState rest_;
  body::HandArm arm_;
  body::FingerPads pads_;
  scene::Presenter presenter_;
  physics::BodyId target_;
  touch::TouchSystem touch_;
  control::ArmController controller_;
  HandGap gap_;
  physics::Pose presented_;
  std::vector<double> torques_;
  physics::JointStates js_;
  std::vector<std::pair<std::size_t, std::uint32_t>> arm_joints_;  // (joint index, slot)
};

// Steps needed to cover `seconds` at `dt` (rounding a whole number of steps down exactly).
inline std::uint64_t steps_for(double seconds, double dt) {
  return std::uint64_t(std::ceil(seconds / dt - 1e-9));
}

}  // namespace graspling::experiment::detail
