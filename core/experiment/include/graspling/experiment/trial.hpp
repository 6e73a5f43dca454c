#pragma once
/// One trial of the experiment (paper §5): a target is presented at a sampled location, the
/// retina reads its location, a goal provider (the reach network plus annealed noise, or a
/// fixed goal in tests) turns that into a goal arm state, the PID reaches for it, and touch is
/// read every frame until the arm settles, the trial times out, or a short window after the
/// first touch has passed. The frame with the highest non-zero reward is kept: its joint
/// angles become the training item. Each trial builds a fresh world, so a trial is a pure
/// function of (setup, target, goal) on one build and backend.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "graspling/body/arm_model.hpp"
#include "graspling/body/finger_pads.hpp"
#include "graspling/body/pad_spec.hpp"
#include "graspling/common/schema.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/physics/registry.hpp"
#include "graspling/physics/world.hpp"
#include "graspling/scene/presenter.hpp"
#include "graspling/scene/target.hpp"
#include "graspling/scene/target_sampler.hpp"
#include "graspling/touch/tactile_reward.hpp"
#include "graspling/touch/touch_system.hpp"
#include "graspling/vision/retina.hpp"

namespace graspling::experiment {

/// The constraint-solver iterations a trial's world gets on `backend` when
/// TrialConfig::world.solver_iterations is 0: what the backend declares
/// (BackendDefaults::solver_iterations: Bullet 30, ODE 20), or WorldConfig's default (20) for a
/// backend that declares none. BackendError for a name `registry` does not have.
int default_solver_iterations(const physics::BackendRegistry& registry, const std::string& backend);

/// The check of a trial's final state, after its last step (TrialRig): a state that fails it
/// is a blow-up the step checks missed, and the trial ends failed (never learnt from) with
/// TrialResult::state_problem saying what was wrong.
struct StateCheckConfig {
  /// m: the largest distance of any arm link's body from where the forward kinematics of the
  /// measured joint angles puts it: a hinge pulled apart. Measured at most 15 mm (Bullet, the
  /// arm held at a joint stop; docs/experiment.md); a chain that came apart is off by more.
  double max_chain_gap = 0.03;
  /// m: the deepest contact allowed: a body through another. The pad cubes are 3 mm across.
  double max_depth = 0.02;
  /// rad: how far past its range a joint may be (the engines' soft stops give a little).
  double joint_slack = 0.2;
};

template <class V>
void fields(V& v, schema::Tag<StateCheckConfig>) {
  v.field("max_chain_gap", &StateCheckConfig::max_chain_gap,
          {"m", schema::above(0), "largest gap of an arm link from its forward kinematics"});
  v.field("max_depth", &StateCheckConfig::max_depth,
          {"m", schema::above(0), "deepest contact allowed"});
  v.field("joint_slack", &StateCheckConfig::joint_slack,
          {"rad", schema::at_least(0), "how far past its range a joint may be"});
}

/// How one trial runs. Units: s, rad, rad/s. docs/experiment.md gives the reasons.
struct TrialConfig {
  /// The engine's step (1 ms: the pads' stable step, 3x margin); its solver_iterations 0 (the
  /// default here) means default_solver_iterations(registry, backend), set when the TrialSetup is
  /// made.
  physics::WorldConfig world = default_world();
  /// s of simulated time before the reach is given up: the tuned PID settles a reach in
  /// 2.2 s on average (docs/control.md), so 3 s lets nearly every reach finish.
  double timeout = 3.0;
  /// rad and rad/s: the reach has settled when the three arm joints that the goal sets are
  /// this close to it and this slow...
  double settle_tolerance = 0.01;
  double settle_velocity = 0.05;
  /// s: ...for this long. Looser than ReachOptions' 0.005 rad / 0.2 s: Stage 1 needs where
  /// the hand ended, not the last millirad.
  double settle_hold = 0.1;
  /// s: the PID's goal moves from the start pose to the trial's goal along a minimum-jerk
  /// profile over this time (then stays), instead of jumping there at once (0). A gradual
  /// goal brings the hand to the target slowly, with little overshoot: a jump makes the tuned
  /// PID strike the target at metres per second, which tears the finger pads.
  double reach_time = 1.0;
  /// s of frames still read after the first touch, for the best frame (the hand usually
  /// presses on for a few tens of ms after first contact); then the trial ends. Stage 1's
  /// end: a Stage 2 trial ends on its grasp reflex instead (GraspTrialConfig::close_time after
  /// it triggers), since the first touch there is often a digit's back on the way in (a third
  /// of a ceiling study's grasps closed more than 0.1 s after it, docs/experiment.md).
  double touch_window = 0.1;
  /// m: the closest-approach point, in the palm frame: the sampler's touch point (where a
  /// held cylinder's axis lies in the open hand), so 0 means the target is exactly in hand.
  physics::Vec3 hand_point{0.01, 0.0, -0.04};
  /// The caregiver's hold: PresenterConfig's defaults but a 2 N corrective force (not 5):
  /// against a 5 N hold the pressing hand tore the pads (Bullet, 23-40 of 100 reaches).
  scene::PresenterConfig presenter = default_presenter();
  body::PadSpec pads;                 ///< the finger pads
  body::PadSleepConfig pad_sleep;     ///< pads sleep while the target is far
  touch::TouchConfig touch;           ///< sensor thresholds
  touch::TactileRewardConfig reward;  ///< the touch reward's scale
  /// s: the best frame is that of the highest reward low-passed with this time constant
  /// (0: the raw frame reward). A sustained press then outranks the brief force spike of the
  /// hand striking the target, whose frame is the first contact.
  double reward_time_constant = 0.0;
  /// rad: the PID's goal lies this far beyond the goal provider's, along the line in joint
  /// space (shoulder yaw, pitch, elbow) from the rest pose through it, so the reach carries
  /// on past the arm state it was aimed at (then clamped to the joints' ranges). The reach
  /// network learns the joints of the first touching frame, on the near side of the target;
  /// a reach that stops there touches about half the time. 0: the goal as given.
  double goal_extension = 0.0;
  /// The final-state check (StateCheckConfig).
  StateCheckConfig state_check;

  static scene::PresenterConfig default_presenter();
  static physics::WorldConfig default_world();  ///< WorldConfig{} with solver_iterations 0
};

template <class V>
void fields(V& v, schema::Tag<TrialConfig>) {
  v.section("world", &TrialConfig::world, "the physics world (time step at most 0.01 s)");
  v.field("timeout", &TrialConfig::timeout,
          {"s", schema::above(0), "simulated time before the reach is given up"});
  v.field("settle_tolerance", &TrialConfig::settle_tolerance,
          {"rad", schema::above(0), "the reach has settled when the arm joints are this close..."});
  v.field("settle_velocity", &TrialConfig::settle_velocity,
          {"rad/s", schema::above(0), "...and this slow..."});
  v.field("settle_hold", &TrialConfig::settle_hold, {"s", schema::at_least(0), "...for this long"});
  v.field(
      "reach_time", &TrialConfig::reach_time,
      {"s", schema::at_least(0), "the goal's minimum-jerk ramp from the start pose (0: a jump)"});
  v.field("touch_window", &TrialConfig::touch_window,
          {"s", schema::at_least(0), "frames still read after the first touch"});
  v.field("hand_point", &TrialConfig::hand_point,
          {"m", schema::between(-0.5, 0.5), "the closest-approach point, in the palm frame"});
  v.field("reward_time_constant", &TrialConfig::reward_time_constant,
          {"s", schema::at_least(0), "the best frame's reward is low-passed with this (0: raw)"});
  v.field("goal_extension", &TrialConfig::goal_extension,
          {"rad", schema::between(0, 1),
           "the PID's goal lies this far past the provider's, along the line from rest"});
  v.section("state_check", &TrialConfig::state_check, "the final-state check");
  v.section("presenter", &TrialConfig::presenter, "the caregiver's hold of the target");
  v.section("pads", &TrialConfig::pads, "the finger pads");
  v.section("pad_sleep", &TrialConfig::pad_sleep, "pads sleep while the target is far");
  v.section("touch", &TrialConfig::touch, "the touch sensors' thresholds");
  v.section("reward", &TrialConfig::reward, "the touch reward");
}

/// Checks every field; throws ConfigError naming it ("TrialConfig.timeout", ...). A duration
/// a trial counts in steps (timeout, settle_hold, touch_window) must be at most
/// physics::kMaxPhaseSteps steps of world.time_step (physics::require_steps): a longer one is
/// no step count a run can reach.
void validate(const TrialConfig& config);

using physics::require_steps;

/// What every trial of a run shares: immutable after creation, so trials may run on several
/// threads at once.
struct TrialSetup {
  const physics::BackendRegistry* registry = nullptr;  ///< where worlds come from
  std::string backend;                                 ///< registry key ("bullet", "ode")
  std::shared_ptr<const body::ArmModel> arm;           ///< the hand/arm (ArmSpec)
  scene::Target target;                                ///< the presented object
  vision::Retina retina;                               ///< the camera
  control::ArmControllerConfig pid;                    ///< PID gains (tuned for the backend)
  TrialConfig config;

  /// Validates everything; `pid` defaults to ArmControllerConfig::for_backend(the backend's
  /// info), and a config's solver_iterations of 0 becomes default_solver_iterations.
  /// BackendError for an unknown backend, ConfigError for a bad field.
  static TrialSetup create(const physics::BackendRegistry& registry, const std::string& backend,
                           std::shared_ptr<const body::ArmModel> arm,
                           const scene::TargetSpec& target = {},
                           const vision::RetinaSpec& retina = {}, const TrialConfig& config = {});
  static TrialSetup create(const physics::BackendRegistry& registry, const std::string& backend,
                           std::shared_ptr<const body::ArmModel> arm,
                           const control::ArmControllerConfig& pid,
                           const scene::TargetSpec& target = {},
                           const vision::RetinaSpec& retina = {}, const TrialConfig& config = {});
};

/// Turns the retina-centred location (x, y normalised, z in m) into a goal arm state
/// (shoulder yaw, shoulder pitch, elbow; rad). Must not throw.
using GoalProvider = std::function<Eigen::Vector3d(const Eigen::Vector3d& retina_location)>;

/// How a trial ended.
enum class TrialEnd {
  settled,  ///< the arm came to rest at its goal without a touch
  timeout,  ///< neither settled nor touched within TrialConfig::timeout
  touched,  ///< touch_window after the first touch
  unseen,   ///< the retina did not see the target: no reach was made
  failed,   ///< the simulation blew up (non-finite, runaway, torn pads): never learnt from
};
const char* to_string(TrialEnd end);

/// One phase of a trial's wall clock: s in all, s of it inside the backend's step
/// (physics::World::engine_time), and the steps it simulated. The rest of `wall` is
/// graspling's own code: control, touch, the retina, the trial's bookkeeping.
struct PhaseCost {
  double wall = 0;
  double engine = 0;
  std::uint64_t steps = 0;
};

/// Where a trial's wall clock went, by phase: `build`, the fresh world with the hand/arm, pads
/// and target; `reach`, Stage 1's whole reach, or a Stage 2 reach until its grasp reflex
/// triggers; `close`, the hand closing until the test (or the end); `test`, the stable-grasp
/// test. The phases a trial does not have stay 0.
struct TrialCost {
  PhaseCost build, reach, close, test;
};

/// One trial's outcome. Joint triples are (shoulder yaw, shoulder pitch, elbow), rad.
struct TrialResult {
  physics::Vec3 target_position = physics::Vec3::Zero();      ///< m, where it was presented
  Eigen::Vector3d retina_location = Eigen::Vector3d::Zero();  ///< the network's input
  bool seen = false;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  ///< the goal provider's goal (clamped)
  /// The PID's final goal: `goal` carried on by TrialConfig::goal_extension (clamped; in
  /// Stage 2 the goal the perturbation is removed to).
  Eigen::Vector3d reach_goal = Eigen::Vector3d::Zero();
  TrialEnd end = TrialEnd::timeout;
  bool touched = false;    ///< some frame had a non-zero reward
  double best_reward = 0;  ///< the highest reward of any frame (0: no touch)
  Eigen::Vector3d best_joints = Eigen::Vector3d::Zero();  ///< joint angles in that frame
  double best_time = 0;                                   ///< s, when that frame was
  double best_total_touch = 0;                            ///< N, whole-hand touch in that frame
  /// m: where the target's centre was in that frame (pushed by the hand; 0 without a touch).
  physics::Vec3 best_target_position = physics::Vec3::Zero();
  /// The retina's location of the target there (0 without a touch; as presented when the
  /// target was out of view): the other half of a consistent (location, joints) pair.
  Eigen::Vector3d best_retina_location = Eigen::Vector3d::Zero();
  double first_touch_time = -1;  ///< s, the first touching frame (-1: no touch)
  /// m: the hand–target gap: the smallest distance over the trial between the hand's
  /// surface (palm, phalanges, pad cubes; HandGap) and the target's surface at its presented
  /// pose; 0 from the first touching frame on. The miss distance of Stage 1.
  double closest_distance = 0;
  Eigen::Vector3d closest_joints = Eigen::Vector3d::Zero();  ///< joint angles there
  /// m: the smallest distance over the trial between the hand point (TrialConfig::hand_point,
  /// read from the simulated palm) and the presented target position (the sampler's terms).
  double closest_point_distance = 0;
  /// m: the largest distance the target's centre moved from where it was presented (the
  /// hand or arm shoving the softly held target).
  double target_max_shift = 0;
  physics::Vec3 final_hand = physics::Vec3::Zero();        ///< m, hand point at the end
  Eigen::Vector3d final_joints = Eigen::Vector3d::Zero();  ///< rad, yaw, pitch, elbow at the end
  std::uint64_t steps = 0;
  /// physics::state_hash of the trial's world at its end (after the stable-grasp test of a
  /// grasp trial): a re-run of the trial from its target, goal and perturbation on the same
  /// build gives the same number. 0 when no trial ran (the target unseen).
  std::uint64_t final_state_hash = 0;
  double duration = 0;         ///< s simulated
  physics::StepStatus status;  ///< the first failed step, when end == failed
  int failed_step = -1;        ///< its index, or -1
  bool pads_intact = true;     ///< false when the pad lattice tore
  /// What the final-state check found wrong (StateCheckConfig), empty when it passed or did
  /// not run (a trial that had failed already). Non-empty: end == failed.
  std::string state_problem;
  /// A failed trial that had touched before it failed (a fast hand's impact that then tore
  /// the pads): reported, still never learnt from, and not counted as a touch.
  bool touched_before_failure = false;
  double exploration_noise = 0;  ///< rad sd added to the goal (Stage 1 training trials)
  double wall_time = 0;          ///< s of wall clock, world building included
  double build_time = 0;         ///< s of wall clock spent building the world
  TrialCost cost;                ///< wall_time by phase, and the engine's part of each
};

/// Runs one trial on a fresh world: presents the target at `where` (position and the
/// sampler's presentation orientation), reads the retina, asks `goal_of` for the arm goal
/// (twist and closure stay at the rest pose: fingers are not moved in Stage 1), reaches,
/// reads touch every frame, and keeps the best frame. Never throws for engine trouble (it is
/// reported in `end`/`status`); `goal_of` must not throw. When `cancel` is given and becomes
/// true the trial stops at its next step and returns what it has: a result to throw away.
TrialResult run_trial(const TrialSetup& setup, const scene::TargetSample& where,
                      const GoalProvider& goal_of, const std::atomic<bool>* cancel = nullptr);

}  // namespace graspling::experiment
